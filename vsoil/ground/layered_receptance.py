"""The vertical receptance of a uniformly loaded disk on the layered half-space (Miller & Pursey weighting).

The load-weighted displacement of a uniform disk pressure per unit force [1]_, the layered
counterpart of :func:`vsoil.ground.halfspace.receptance`: a Hankel-transform integral of the
surface flexibility F(k) of :mod:`vsoil.ground.layered_stiffness` against J_1^2(ka)/k, on
the wavenumber paths of :mod:`vsoil.ground.layered_paths`. Accuracy against the homogeneous
closed form is measured in ``tests/test_layered.py`` and ``docs/layered.md``.

References
----------
.. [1] G. F. Miller, H. Pursey, Proc. R. Soc. Lond. A 223 (1954) 521-541 (uniform
   disk load, load-weighted displacement).
"""

from __future__ import annotations

import numpy as np
from scipy import special

from vsoil.checks import positive_scalar
from vsoil.ground.layered_paths import (
    _N_GL,
    _composite,
    _frequency_groups,
    _graded_edges,
    _path_for,
    _singular_scales,
    _static_asymptote,
    _top_remainder,
)
from vsoil.ground.layered_stiffness import _check_profile, _flex, _frequencies

__all__ = ["receptance"]

_TAIL_LENGTH = 80.0  # real-axis tail of the receptance, in k a [-]
_N_LIFT = 10  # receptance: Gauss-Legendre nodes per panel on the lifted path
_N_REAL = 8  # receptance: Gauss-Legendre nodes per panel on the real axis T -> K_F
_DEEP_RECEPTANCE = 14.0  # receptance: e^{-28} of the layers neglected beyond 14 / h_1
_TAIL_PANEL = 1.0  # panel width on the real-axis tail, in units of pi / a
_N_TAIL_CHEB = 20  # receptance: Chebyshev points in 1/k^2 for the top layer's remainder beyond K_F
_GROUP_RATIO = 2.0  # highest / lowest frequency of a group sharing one path


def receptance(frequency, profile, *, radius):
    """Compute the vertical receptance of a uniformly loaded disk on the layered half-space.

    Same definition as :func:`vsoil.ground.halfspace.receptance` (Miller & Pursey): the
    vertical displacement weighted by the uniform pressure p = P/(pi a^2) over the disk,
    per unit force,

    .. math::
       \\alpha = \\frac{1}{P^2}\\int u_z\\,p\\,dA
       = \\frac{2}{\\pi a^2}\\int_0^\\infty F(k)\\,\\frac{J_1^2(ka)}{k}\\,dk
       = \\frac{2}{\\pi a^2}\\Big[f_\\infty\\frac{4a}{3\\pi}
       + \\int_0^\\infty\\Big(F - \\frac{f_\\infty}{k}\\Big)\\frac{J_1^2(ka)}{k}\\,dk\\Big],

    with f_inf = (1 - nu_1)/G_1* the static asymptote of the top layer
    (int_0^inf J_1^2(ka)/k^2 dk = 4a/(3 pi)). The remainder is integrated on a path
    lifted into the first quadrant (height min(0.04 T, 1/a): below the complex poles
    that layered profiles have in the first quadrant, and |J_1^2| stays bounded)
    from 0 to T = 1.5 omega/min(c_s), beyond every pole and branch point (10-point
    Gauss-Legendre panels), then on the
    real axis: up to K_F = 14/h_1 (beyond which e^{-2 k h_1} < 1e-12 and F is the
    top layer's half-space flexibility) with the stiffness matrices (8-point
    Gauss-Legendre panels), then up to K = K_F + 80/a with the top
    layer's remainder (F - f_inf/k) k^3 in a closed form free of cancellation; beyond
    K, F - f_inf/k = c_3/k^3 + c_5/k^5 and J_1^2(s) ~ (1 - sin 2s)/(pi s). The
    frequencies are grouped by octaves (highest/lowest <= 2), each group sharing one path
    (built for its highest frequency), so the flexibilities are evaluated on one array per group.

    Parameters
    ----------
    frequency : float or array_like
        Frequency f > 0 [Hz].
    profile : LayeredHalfSpace
        The ground.
    radius : float
        Contact-disk radius a [m].

    Returns
    -------
    numpy.ndarray
        Receptance alpha, complex, shape of ``frequency`` [m/N]; Im alpha <= 0 for a
        passive ground (e^{+i omega t}).

    Raises
    ------
    ValueError
        Where the result is not finite: at very low frequency (about 1e-3 Hz on a soft
        metre over stiffer ground) the stiffness matrices degenerate; below about 0.05 Hz
        they lose accuracy there before they fail.
    """
    profile = _check_profile(profile)
    a = positive_scalar("radius", radius)
    f = _frequencies(frequency)
    fr = f.ravel()
    f_inf = _static_asymptote(profile)
    h1 = profile.thickness[0] if profile.n_layers else 0.0
    out = np.empty(fr.size, dtype=complex)
    for idx in _frequency_groups(fr, ratio=_GROUP_RATIO):
        omega = 2.0 * np.pi * fr[idx]
        # one path for the group, built for its highest frequency (T) and, for the
        # rise from k = 0, its lowest (k_lo); every member's singularities lie below it
        T, _ = _singular_scales(profile, omega.max())
        _, k_lo = _singular_scales(profile, omega.min())
        k1, w1 = _path_for(T, k_lo, a, _N_LIFT)
        # real axis T -> K_F: the layers still matter, F from the stiffness matrices
        K_F = max(T, _DEEP_RECEPTANCE / h1) if h1 else T
        if K_F > T:
            e2 = _graded_edges(T, K_F, 0.25 * T, min(_TAIL_PANEL * np.pi / a, 4.0 / h1), both=False)
            k2, w2 = _composite(e2, _N_REAL)
        else:
            k2, w2 = np.zeros(0), np.zeros(0)
        kn = np.concatenate([k1, k2 + 0j])
        wn = np.concatenate([w1, w2 + 0j])
        q = _j1(kn * a) ** 2 / kn * wn
        # (einsum: a plain loop, no BLAS threads for a matrix-vector product)
        near = np.einsum("ij,j->i", _flex(kn[None, :], omega[:, None], profile), q) - f_inf * np.sum(q / kn)
        # K_F -> K: F is the top layer's half-space flexibility; its remainder
        # d = (F - f_inf/k) k^3 in closed form (no cancellation)
        K = K_F + _TAIL_LENGTH / a
        e3 = _graded_edges(K_F, K, 0.25 * K_F, _TAIL_PANEL * np.pi / a, both=False)
        k3, w3 = _composite(e3, _N_GL)
        # d is smooth in x = 1/k^2 there (its singularities, x = 1/k_S^2 and the top
        # layer's Rayleigh pole, lie beyond 1/K_F^2): d from its values at Chebyshev
        # points in x, the weights of the Gauss-Legendre rule moved onto them
        xm, lag = _chebyshev_in_inverse_square(K_F, K, k3)
        W = lag.T @ (special.j1(k3 * a) ** 2 / k3**4 * w3)
        d = _top_remainder(np.concatenate([1.0 / np.sqrt(xm), [K, np.inf]]), omega[:, None], profile)
        tail = np.einsum("ij,j->i", d[:, :-2], W)
        # beyond K: d(k) = c3 + c5/k^2, J_1^2(s) ~ (1 - sin 2s)/(pi s)
        c3 = d[:, -1]
        c5 = (d[:, -2] - c3) * K**2
        S = K * a
        tail += (c3 * a**3 * (0.25 / S**4 - 0.5 * np.cos(2.0 * S) / S**5) + c5 * a**5 / (6.0 * S**6)) / np.pi
        out[idx] = near + tail
    alpha = 2.0 / (np.pi * a * a) * (f_inf * 4.0 * a / (3.0 * np.pi) + out)
    bad = ~np.isfinite(alpha)
    if np.any(bad):
        raise ValueError(f"the layered receptance is not finite at f = {fr[bad].min():g} Hz (and {int(bad.sum()) - 1} "
                         "more frequencies): at very low frequency the layers' wave matrices degenerate "
                         "(nu_P nu_S -> k^2 as omega -> 0); evaluate it at higher frequencies (its static "
                         "limit is extrapolated from the band, as vsoil.ground.rational.fit_layered does)")
    return alpha.reshape(f.shape)


def _chebyshev_in_inverse_square(k_a, k_b, k, m=None):
    """Chebyshev points x_j in x = 1/k^2 on [1/k_b^2, 1/k_a^2] and the Lagrange matrix at x = 1/k^2.

    Returns x_j (m,) and L (k.size, m) with p(1/k_i^2) = sum_j L_ij p(x_j) for every
    polynomial p of degree < m (barycentric form, points of the second kind).
    """
    m = _N_TAIL_CHEB if m is None else m
    j = np.arange(m)
    lo, hi = 1.0 / k_b**2, 1.0 / k_a**2
    xj = 0.5 * (lo + hi) + 0.5 * (hi - lo) * np.cos(np.pi * j / (m - 1))
    wb = (-1.0) ** j
    wb[0] *= 0.5
    wb[-1] *= 0.5
    diff = (1.0 / np.asarray(k, dtype=float) ** 2)[:, None] - xj[None, :]
    hit = diff == 0.0
    L = wb / np.where(hit, 1.0, diff)
    L /= L.sum(axis=1, keepdims=True)
    rows = hit.any(axis=1)
    L[rows] = hit[rows]
    return xj, L


def _j1(z):
    """J_1 of complex arguments, the real ones by the faster real routine."""
    out = np.empty(z.shape, dtype=complex)
    real = z.imag == 0.0
    out[real] = special.j1(z.real[real])
    out[~real] = special.jv(1, z[~real])
    return out
