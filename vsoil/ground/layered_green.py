"""The point-load Green's function of the layered half-space: per pair, on tables, on receiver grids.

The vertical surface displacement per unit vertical harmonic point force, the layered
counterpart of Lamb's problem [1]_ (:func:`vsoil.ground.lamb.point_load_displacement`): the
order-0 Hankel transform of the surface flexibility F(k) of
:mod:`vsoil.ground.layered_stiffness`,

.. math::
   u_z(r) = \\int_0^\\infty F(k)\\,\\hat p(k)\\,J_0(kr)\\,k\\,dk,\\qquad
   \\hat p(k) = \\int_0^\\infty p(r) J_0(kr)\\,r\\,dr ,

integrated on the wavenumber paths of :mod:`vsoil.ground.layered_paths` and, beyond the
layers' reach, on the two vertical rays where H_0^{(1)} and H_0^{(2)} decay (Apsel & Luco
[2]_). Accuracy against the homogeneous closed forms is measured in
``tests/test_layered.py`` and ``docs/layered.md``.

References
----------
.. [1] H. Lamb, Phil. Trans. R. Soc. Lond. A 203 (1904) 1-42 (surface point load).
.. [2] R. J. Apsel, J. E. Luco, "On the Green's functions for a layered half-space.
   Part II", Bull. Seismol. Soc. Am. 73 (1983) 931-951 (wavenumber integration,
   path deformation).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse, special

from vsoil.checks import finite, nonnegative, positive, positive_scalar
from vsoil.ground.passage_field import lagrange4_stencil
from vsoil.ground.layered_paths import (
    _CHUNK,
    _N_GL,
    _composite,
    _graded_edges,
    _path_for,
    _ray_nodes,
    _singular_scales,
    _static_asymptote,
    _top_remainder,
)
from vsoil.ground.layered_stiffness import _check_profile, _flex, _frequencies

__all__ = ["point_load_displacement", "point_load_table", "displacement_map"]

_TABLE_OSC = 2.0  # point_load_table: panel width in units of pi / max(r) (one period of J_0)
_TABLE_DEEP = 12.0  # point_load_table: real axis up to 12 / h_1 (e^{-24} of the layers neglected)
_DEEP = 20.0  # e^{-2 k h_1} < 1e-17 beyond k = _DEEP / h_1: F is the top layer's there


def _green_core(r, omega, profile, n=_N_GL, osc=0.5, deep=None):
    """u_z / P at distances r (1-D) and angular frequencies omega (1-D), one common path.

    u_z/P = (1/2 pi) int_0^inf F(k) J_0(kr) k dk
          = (1/2 pi) [f_inf / r + int_0^inf g(k) J_0(kr) dk],  g = (F - f_inf/k) k:
    0 -> T on the lifted path (J_0), T -> K_F on the real axis (J_0; the layers still
    matter there), then K_F -> K_F + i inf with H_0^(1)/2 and K_F -> K_F - i inf with
    H_0^(2)/2, where each Hankel function decays and F is the top layer's half-space
    flexibility (no singularity for Re k >= K_F; g = d/k^2 in closed form). One path
    for all omega: T from the largest omega, the rise from the smallest, so the Bessel
    values form one matrix shared by all frequencies (one matrix product).
    """
    r = np.asarray(r, dtype=float)
    omega = np.asarray(omega)
    f_inf = _static_asymptote(profile)
    T, _ = _singular_scales(profile, omega.real.max())
    _, k_lo = _singular_scales(profile, omega.real.min())
    r_lo, r_hi = float(r.min()), float(r.max())
    h1 = profile.thickness[0] if profile.n_layers else 0.0
    k1, w1 = _path_for(T, k_lo, r_hi, n, osc)
    K_F = max(T, (_DEEP if deep is None else deep) / h1) if h1 else T
    if K_F > T:
        e2 = _graded_edges(T, K_F, 0.25 * T, min(osc * np.pi / r_hi, 2.0 / h1), both=False)
        k2, w2 = _composite(e2, n)
    else:
        k2, w2 = np.zeros(0), np.zeros(0)
    tau, wt = _ray_nodes(r_lo, r_hi, K_F)
    kp, km = K_F + 1j * tau, K_F - 1j * tau
    B1 = np.concatenate([special.jv(0, np.outer(r, k1)) * w1,
                         special.j0(np.outer(r, k2)) * w2], axis=1)
    B2 = np.concatenate([0.5j * special.hankel1(0, np.outer(r, kp)) * wt,
                         -0.5j * special.hankel2(0, np.outer(r, km)) * wt], axis=1)
    kn = np.concatenate([k1, k2 + 0j])
    g1 = np.empty((kn.size, omega.size), dtype=complex)
    for i0 in range(0, omega.size, _CHUNK):
        om = omega[i0:i0 + _CHUNK]
        g1[:, i0:i0 + _CHUNK] = ((_flex(kn[None, :], om[:, None], profile) - f_inf / kn) * kn).T
    kr = np.concatenate([kp, km])
    g2 = (_top_remainder(kr[None, :], omega[:, None], profile) / kr**2).T
    return (f_inf / r[:, None] + B1 @ g1 + B2 @ g2) / (2.0 * np.pi)


def point_load_displacement(distance, frequency, profile, *, decay=0.0):
    """Compute the vertical surface displacement per unit vertical harmonic point force.

    The layered counterpart of :func:`vsoil.ground.farfield.point_load_displacement` (same
    convention: e^{+i omega t}, displacement along the force, static limit
    (1 - nu)/(2 pi G r) for one medium):

    .. math::
       \\frac{u_z(r)}{P} = \\frac{1}{2\\pi}\\int_0^\\infty F(k)\\,J_0(kr)\\,k\\,dk
       = \\frac{1}{2\\pi}\\Big[\\frac{f_\\infty}{r}
       + \\int_0^\\infty\\Big(F - \\frac{f_\\infty}{k}\\Big)k\\,J_0(kr)\\,dk\\Big].

    The remainder is integrated on a path lifted into the first quadrant (height
    min(0.04 T, 1/r)) from 0 to T = 1.5 omega/min(c_s), on the real axis up to
    K_F = 20/h_1, then on the rays K_F + i tau (with H_0^{(1)}/2) and K_F - i tau
    (with H_0^{(2)}/2), where the Hankel functions decay like e^{-tau r} and F is the
    top layer's half-space flexibility in closed form. Each (distance, frequency) pair gets its own path; for many
    receivers use :func:`point_load_table`.

    Parameters
    ----------
    distance : array_like
        Horizontal distance r from the load, > 0 [m].
    frequency : array_like
        Frequency f > 0, broadcast against ``distance`` [Hz].
    profile : LayeredHalfSpace
        The ground.
    decay : float, optional
        Evaluate at the complex angular frequency omega - i decay, i.e. the spectrum
        of u_z(t) e^{-decay t} (as wavenumber-integration codes for seismograms do);
        0 gives the harmonic response [1/s].

    Returns
    -------
    numpy.ndarray
        Green's function u_z/P, complex, broadcast shape [m/N].
    """
    profile = _check_profile(profile)
    r = positive("distance", distance)
    f = _frequencies(frequency)
    eps = float(nonnegative("decay", decay))
    r, f = np.broadcast_arrays(r, f)
    out = np.empty(r.shape, dtype=complex)
    for idx in np.ndindex(r.shape):
        om = np.array([2.0 * np.pi * f[idx] - 1j * eps])
        out[idx] = _green_core(np.array([r[idx]]), om, profile)[0, 0]
    return out


def point_load_table(distance, frequency, profile, *, decay=0.0):
    """Compute the point-load Green's function on a table of distances x frequencies (fast).

    The method of :func:`point_load_displacement` with one wavenumber path shared by
    all distances and frequencies (height 1/max(r), T from the highest frequency,
    rise from the lowest; 12 Gauss-Legendre nodes per period of J_0(k max(r)); real
    axis up to 12/h_1), so the Bessel and Hankel values form one matrix computed once
    and the table is one matrix product with the flexibilities. Less accurate than the per-pair paths; the difference is measured
    in ``benchmarks/bench_layered.py`` and ``tests/test_layered.py``.

    Parameters
    ----------
    distance : array_like
        Distances r > 0 (1-D) [m].
    frequency : array_like
        Frequencies f > 0 (1-D) [Hz].
    profile : LayeredHalfSpace
        The ground.
    decay : float, optional
        Evaluate at omega - i decay (see :func:`point_load_displacement`) [1/s].

    Returns
    -------
    numpy.ndarray
        Green's function u_z/P, complex, shape (len(distance), len(frequency)) [m/N].
    """
    profile = _check_profile(profile)
    r = positive("distance", distance).ravel()
    f = _frequencies(frequency).ravel()
    eps = float(nonnegative("decay", decay))
    if r.size == 0 or f.size == 0:
        raise ValueError("distance and frequency must be non-empty")
    return _green_core(r, 2.0 * np.pi * f - 1j * eps, profile, osc=_TABLE_OSC, deep=_TABLE_DEEP)


# ---------------------------------------------------------------------------
# displacement maps
# ---------------------------------------------------------------------------


def displacement_map(x, y, frequency, profile, *, source=(0.0, 0.0), min_distance=0.178,
                     points_per_wavelength=16.0):
    """Compute the vertical surface displacement per unit point force on a receiver grid.

    Receivers on a grid share their distances to the source, so the Green's function
    is computed once on a uniform 1-D table of distances (:func:`point_load_table`,
    ``points_per_wavelength`` nodes per shortest wavelength 2 pi min(c_s)/omega_max)
    and interpolated to the receivers with 4-point Lagrange interpolation of r u_z
    (smooth at the source). Its accuracy is measured in ``benchmarks/bench_layered.py``.

    Parameters
    ----------
    x : array_like
        Receiver x coordinates (1-D); the grid is ``meshgrid(x, y, indexing="ij")`` [m].
    y : array_like
        Receiver y coordinates (1-D) [m].
    frequency : array_like
        Frequencies f > 0 (1-D) [Hz].
    profile : LayeredHalfSpace
        The ground.
    source : tuple of float, optional
        Source position (x, y) [m].
    min_distance : float, optional
        Distances below this are clamped to it (the point-load field is singular at
        r = 0; default the paper's contact radius) [m].
    points_per_wavelength : float, optional
        Table nodes per shortest shear wavelength [-].

    Returns
    -------
    numpy.ndarray
        Green's function u_z/P, complex, shape (len(x), len(y), len(frequency)) [m/N].
    """
    profile = _check_profile(profile)
    gx = finite("x", x).ravel()
    gy = finite("y", y).ravel()
    f = _frequencies(frequency).ravel()
    if gx.size == 0 or gy.size == 0 or f.size == 0:
        raise ValueError("x, y and frequency must be non-empty")
    sx, sy = (float(v) for v in finite("source", source))
    r_min = positive_scalar("min_distance", min_distance)
    ppw = positive_scalar("points_per_wavelength", points_per_wavelength)
    R = np.maximum(np.hypot(gx[:, None] - sx, gy[None, :] - sy), r_min)
    r_max = float(R.max())
    lam = 2.0 * np.pi * min(profile.c_s) / (2.0 * np.pi * f.max())
    dr = min(lam / ppw, max(r_max - r_min, 1e-3) / 8.0)
    nr = int(np.ceil((r_max - r_min) / dr)) + 4
    rg = r_min + (np.arange(nr) - 1) * dr
    rg[0] = max(rg[0], 0.5 * r_min)
    Q = point_load_table(rg, f, profile) * rg[:, None]  # r u_z, smooth in r
    return _interpolate_table(R, rg, Q)


def _interpolate_table(R, rg, Q):
    """u at distances R from the table Q = r u on the uniform grid rg (4-point Lagrange, sparse product)."""
    dr = rg[2] - rg[1]
    nr = rg.size
    i, w = lagrange4_stencil((R - (rg[1] - dr)) / dr, nr)
    n_rec = R.size
    rows = np.repeat(np.arange(n_rec), 4)
    cols = (i.ravel()[:, None] + np.arange(4)[None, :]).ravel()
    vals = (w.reshape(n_rec, 4) / R.reshape(n_rec, 1)).ravel()
    W = sparse.csr_matrix((vals, (rows, cols)), shape=(n_rec, nr))
    out = np.empty((n_rec, Q.shape[1]), dtype=complex)
    out.real = W @ Q.real
    out.imag = W @ Q.imag
    return out.reshape(R.shape + (Q.shape[1],))
