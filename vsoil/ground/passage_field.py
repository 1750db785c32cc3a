"""The surface velocity field during a time-domain passage: one contact or all contacts of a machine.

The contact-force histories of a passage (:mod:`vsoil.interaction.passage`), written as
harmonics, radiate from the contacts' current positions through the hybrid point load of
:mod:`vsoil.ground.lamb` (Lamb's problem [1]_ near, the Rayleigh wave far) and add with
their phases on a receiver grid at given frame times (:func:`wayside_field`,
:func:`moving_sources_field`); the Green's function is tabulated once in r, and the
receivers interpolated with the 4-point Lagrange stencil of :func:`lagrange4_stencil`
(Abramowitz & Stegun [2]_). Time convention e^{+i omega t}.

References
----------
.. [1] H. Lamb, "On the propagation of tremors over the surface of an
   elastic solid", Phil. Trans. R. Soc. Lond. A 203 (1904) 1-42.
.. [2] M. Abramowitz, I. A. Stegun, *Handbook of Mathematical Functions*, Dover,
   1964, 25.2.13 (four-point Lagrange interpolation).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.interpolate import CubicSpline

from vsoil._docstrings import expand_module
from vsoil.checks import finite, positive_scalar
from vsoil.ground.lamb import _DOCS, hybrid_point_load
from vsoil.ground.soil import rayleigh_speed

__all__ = ["lagrange4_stencil", "moving_sources_field", "wayside_field"]


def _green_table(c_p, c_s, rho, r0_max, step=0.05, switch_wavelengths=None):
    """Cubic spline of g(r0) = mu r u_z/P (hybrid point load) on [0, r0_max] [-]."""
    n = int(math.ceil(r0_max / step)) + 4
    r0 = np.arange(n) * step
    f_ref = 1.0
    dist = np.maximum(r0, 1e-6) * c_s / (2.0 * np.pi * f_ref)
    G = hybrid_point_load(dist, f_ref, c_p=c_p, c_s=c_s, rho=rho,
                          switch_wavelengths=switch_wavelengths)
    g = G * rho * c_s**2 * dist
    return CubicSpline(r0, g)



def lagrange4_stencil(position, size):
    """Compute the 4-node Lagrange stencil of points on a uniform grid.

    The four-point interpolation formula (Abramowitz & Stegun 1964, 25.2.13): a
    point at fractional index i + 1 + s between nodes i + 1 and i + 2 takes
    f ~ w_0 f_i + w_1 f_{i+1} + w_2 f_{i+2} + w_3 f_{i+3} with
    w_0 = -s(s-1)(s-2)/6, w_1 = (s+1)(s-1)(s-2)/2, w_2 = -(s+1)s(s-2)/2,
    w_3 = (s+1)s(s-1)/6, exact for cubics. Near the ends of the grid the stencil
    is clipped to the first or last four nodes (off-centre; beyond the end nodes
    it extrapolates, still exact for cubics).

    Parameters
    ----------
    position : array_like
        Fractional index of each point on the grid, node j at j [-].
    size : int
        Number of grid nodes, at least 4.

    Returns
    -------
    start : numpy.ndarray of int
        First node i of each point's stencil, in [0, size - 4], shape of ``position``.
    weights : numpy.ndarray
        Weights of nodes i .. i + 3, shape ``position.shape + (4,)`` [-].
    """
    pos = finite("position", position)
    if int(size) != size or size < 4:
        raise ValueError(f"size must be an integer >= 4, got {size!r}")
    i = np.clip(np.floor(pos).astype(int) - 1, 0, int(size) - 4)
    s = pos - (i + 1)
    w0 = -s * (s - 1.0) * (s - 2.0) / 6.0
    w1 = (s + 1.0) * (s - 1.0) * (s - 2.0) / 2.0
    w2 = -(s + 1.0) * s * (s - 2.0) / 2.0
    w3 = (s + 1.0) * s * (s - 1.0) / 6.0
    return i, np.stack([w0, w1, w2, w3], axis=-1)


def wayside_field(result, grid_x, grid_y, frame_times, *, c_p, c_s, rho, band=None,
                  r_min=None, chunk=512, switch_wavelengths=None):
    r"""Vertical particle velocity on the ground surface during the passage [m/s].

    The contact-force history (dynamic part, over the record duration T, taken as
    periodic) is written as harmonics :math:`F(t)=\sum_k\mathrm{Re}[F_k e^{i\omega_k t}]`
    (one-sided rfft). Each radiates from the vehicle's *current* position
    (quasi-static source position, Doppler shift neglected: V/c_R = 0.1 for the
    paper's clay at 5.56 m/s):

    .. math::
       v(x,y,t) = \sum_k \mathrm{Re}\big[i\omega_k F_k\,G(r(t),f_k)\,e^{i\omega_k t}\big],
       \qquad r(t) = \sqrt{(x - x_{veh}(t))^2 + y^2},

    G = :func:`vsoil.ground.lamb.hybrid_point_load` [m/N] (Lamb's point load, exact near,
    Rayleigh-only far). G(r, f) = g(2 pi f r/c_S)/(mu r) with g tabulated once on a
    1-D grid in r0 = k_S r (cubic spline, 0.05 step); then for each frequency
    chunk the matrix :math:`r\,u` on a uniform r grid (10 points per shortest
    Rayleigh wavelength) times the frame phasors is one matrix product, and the
    receivers are interpolated in r (4-point Lagrange on r u, then / r).

    Parameters
    ----------
    result : PassageResult
        A passage (:mod:`vsoil.interaction.passage`); needs ``time`` [s], ``vehicle_x`` [m],
        ``contact_force`` [N] (uniform time grid) and ``radius`` [m]. Several
        contacts (a whole machine) are :func:`moving_sources_field`.
    grid_x : 1-D array
        Receiver coordinates along the path [m] (the vehicle drives along y = 0
        from x = 0).
    grid_y : 1-D array
        Receiver offsets from the path [m].
    {field_frames_ground}
    band : (f_lo, f_hi), optional
        Frequencies kept [Hz] (default all but DC, up to the Nyquist frequency).
    r_min : float, optional
        Smallest source distance [m] (default the contact radius; the point-load
        field is singular at r = 0).
    {field_numerics}

    Returns
    -------
    ndarray, shape (frame, y, x)
        Vertical particle velocity [m/s], positive **downward** (the sign of u_z
        of :func:`vsoil.ground.lamb.point_load_displacement`, compression force positive).
    """
    return moving_sources_field(result.time, np.asarray(result.vehicle_x, float)[None, :], [0.0],
                                np.asarray(result.contact_force, float)[None, :], grid_x, grid_y,
                                frame_times, c_p=c_p, c_s=c_s, rho=rho, band=band,
                                r_min=float(result.radius) if r_min is None else r_min, chunk=chunk,
                                switch_wavelengths=switch_wavelengths)


def moving_sources_field(time, source_x, source_y, contact_force, grid_x, grid_y, frame_times, *,
                         c_p, c_s, rho, r_min, band=None, chunk=512, switch_wavelengths=None):
    r"""Vertical surface particle velocity of several moving contacts, summed coherently [m/s].

    The field of :func:`wayside_field` for N contact patches (the wheels of a machine,
    :mod:`vsoil.vehicle.machine`): contact s at :math:`(x_s(t), y_s)` with the dynamic force
    history :math:`F_s(t)` radiates as a quasi-static point source (Doppler shift
    neglected) and the velocities add with their phases,

    .. math::
       v(x,y,t) = \sum_s\sum_k \mathrm{Re}\big[i\omega_k F_{s,k}\,G(r_s(t),f_k)\,e^{i\omega_k t}\big],
       \qquad r_s(t) = \sqrt{(x - x_s(t))^2 + (y - y_s)^2},

    which is exact superposition for the linear elastic half-space (the ground
    cross-coupling of the patches is already in the forces). Same numerics as
    :func:`wayside_field` (one Green's table and one r grid for all sources).

    Parameters
    ----------
    time : 1-D array
        Uniform times of the record [s].
    source_x : array_like, shape (n_sources, n_time)
        Position of each contact along the path [m].
    source_y : array_like, shape (n_sources,)
        Lateral position of each contact [m] (the receivers' y axis).
    contact_force : array_like, shape (n_sources, n_time)
        Dynamic contact force of each contact, compression positive [N] (its mean
        over the record is removed).
    grid_x : 1-D array
        Receiver coordinates along the path [m].
    grid_y : 1-D array
        Receiver lateral coordinates [m].
    {field_frames_ground}
    r_min : float
        Smallest source distance [m] (the contact radius: the point-load field is
        singular at r = 0).
    band : (f_lo, f_hi), optional
        Frequencies kept [Hz] (default all but DC, up to the Nyquist frequency).
    {field_numerics}

    Returns
    -------
    ndarray, shape (frame, y, x)
        Vertical particle velocity [m/s], positive **downward** (compression force
        positive).
    """
    gx = np.asarray(grid_x, float).ravel()
    gy = np.asarray(grid_y, float).ravel()
    ft = np.asarray(frame_times, float).ravel()
    if gx.size == 0 or gy.size == 0 or ft.size == 0:
        raise ValueError("grid_x, grid_y and frame_times must be non-empty")
    if not (np.all(np.isfinite(gx)) and np.all(np.isfinite(gy)) and np.all(np.isfinite(ft))):
        raise ValueError("grid_x, grid_y and frame_times must be finite")
    c_p, c_s, rho = positive_scalar("c_p", c_p), positive_scalar("c_s", c_s), positive_scalar("rho", rho)
    r_min = positive_scalar("r_min", r_min)
    t = np.asarray(time, float).ravel()
    F = np.atleast_2d(np.asarray(contact_force, float))
    XS = np.atleast_2d(np.asarray(source_x, float))
    YS = np.asarray(source_y, float).ravel()
    N = t.size
    if N < 2 or F.shape != (YS.size, N) or XS.shape != F.shape:
        raise ValueError(f"contact_force and source_x must have shape (n_sources, n_time) = "
                         f"({YS.size}, {N}); got {F.shape} and {XS.shape}")
    if not (np.all(np.isfinite(F)) and np.all(np.isfinite(XS)) and np.all(np.isfinite(YS))):
        raise ValueError("contact_force, source_x and source_y must be finite")
    dt = t[1] - t[0]
    if ft.min() < t[0] - 1e-9 or ft.max() > t[-1] + dt:
        raise ValueError("frame_times must lie within the record")
    f = np.fft.rfftfreq(N, dt)
    Fk = np.fft.rfft(F - F.mean(axis=1, keepdims=True), axis=1) * (2.0 / N)
    lo, hi = (f[1], f[-1]) if band is None else (float(band[0]), float(band[1]))
    keep = (f >= lo) & (f <= hi) & (f > 0)
    if N % 2 == 0:
        keep[-1] = False  # Nyquist bin (its 2/N weight would double it)
    f, Fk = f[keep], Fk[:, keep]
    if f.size == 0:
        raise ValueError("no frequency of the record lies in the band")
    mu = rho * c_s**2
    R = []  # per source: (frame, y, x)
    for xs_t, ys in zip(XS, YS):
        xv = np.interp(ft, t, xs_t)
        dxr = gx[None, None, :] - xv[:, None, None]
        R.append(np.maximum(np.sqrt(dxr**2 + (gy[None, :, None] - ys) ** 2), r_min))
    r_max = max(float(Rs.max()) for Rs in R)
    c_r = float(rayleigh_speed(c_p, c_s))
    dr = min(c_r / f.max() / 10.0, max(r_max - r_min, 1e-3) / 8.0)
    nr = int(math.ceil((r_max - r_min) / dr)) + 4
    # one node below r_min for a centred 4-point stencil where the grid leaves room for it; else
    # the grid starts at r_min and the stencil is one-sided there (it stays uniform either way)
    r0 = r_min - dr if r_min - dr >= 1e-3 * r_min else r_min
    rg = r0 + np.arange(nr) * dr
    spline = _green_table(c_p, c_s, rho, 2.0 * np.pi * f.max() * rg[-1] / c_s,
                          switch_wavelengths=switch_wavelengths)
    Q = np.zeros((YS.size, nr, ft.size))  # r u on the r grid, per source and frame
    for i0 in range(0, f.size, int(chunk)):
        fc = f[i0:i0 + int(chunk)]
        wc = 2.0 * np.pi * fc
        g = spline(np.outer(rg, wc / c_s)) / mu  # r G(r, f)  [m^2/N]
        frame_phase = np.exp(1j * np.outer(wc, ft))
        for s in range(YS.size):
            ph = (1j * wc * Fk[s, i0:i0 + int(chunk)])[:, None] * frame_phase
            Q[s] += (g @ ph).real
    # 4-point Lagrange interpolation of r u in r, per source and frame
    fr = np.arange(ft.size)[:, None, None]
    out = np.zeros((ft.size, gy.size, gx.size))
    for s, Rs in enumerate(R):
        i, w = lagrange4_stencil((Rs - rg[0]) / dr, nr)
        Qt = Q[s].T  # (frame, nr)
        out += (w[..., 0] * Qt[fr, i] + w[..., 1] * Qt[fr, i + 1] + w[..., 2] * Qt[fr, i + 2]
                + w[..., 3] * Qt[fr, i + 3]) / Rs
    return out


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
