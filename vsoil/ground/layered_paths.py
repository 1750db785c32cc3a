"""The wavenumber integration of the layered half-space: lifted paths, graded panels, rays, asymptotes.

Shared by the contact receptance (:mod:`vsoil.ground.layered_receptance`) and the point-load
Green's function (:mod:`vsoil.ground.layered_green`), both integrals of the surface
flexibility F(k) of :mod:`vsoil.ground.layered_stiffness` over the horizontal wavenumber.
The path runs *above* the real-axis poles and branch points (the limit of vanishing damping,
whose singularities lie below the real axis for e^{+i omega t}): lifted slightly into the
first quadrant (height 0.04 T: a layered F also has complex poles in the first quadrant of
the physical sheet, found no lower than about 0.08 T, which the real-axis integral passes
below) up to T = 1.5 omega/min(c_s), beyond every real pole and branch point, then on the
real axis while the layers matter, then with the top layer's half-space flexibility in
closed form, whose static asymptote F -> (1-nu_1)/(G_1 k) is integrated exactly
(Apsel & Luco [1]_ on the path deformation).

References
----------
.. [1] R. J. Apsel, J. E. Luco, "On the Green's functions for a layered half-space.
   Part II", Bull. Seismol. Soc. Am. 73 (1983) 931-951 (wavenumber integration,
   path deformation).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from vsoil.ground.layered_stiffness import _complex_speeds

_N_GL = 12  # Gauss-Legendre nodes per panel
_N_RAY = 10  # nodes per panel on the vertical rays
_T_FACTOR = 1.5  # end of the lifted path, in units of omega / min(c_s)
_H_FRAC = 0.04  # height of the lifted path, in units of T
_W_LIFT = 2.0  # widest panel of the lifted path, in units of its height
_CHUNK = 256  # frequencies per vectorised block


@lru_cache(maxsize=8)
def _gl(n):
    t, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (t + 1.0), 0.5 * w


def _graded_edges(a, b, w_start, w_max, both=True, growth=2.0):
    """Panel edges on [a, b]: width w_start at a (and at b if ``both``), growing up to w_max."""
    w_start = min(w_start, w_max)
    left = [a]
    w = w_start
    span = b - a
    lim = 0.5 * span if both else span
    while left[-1] - a + w < lim and w < w_max:
        left.append(left[-1] + w)
        w *= growth
    right = [b]
    if both:
        w = w_start
        while b - right[-1] + w < lim and w < w_max:
            right.append(right[-1] - w)
            w *= 2.0
    lo, hi = left[-1], right[-1]
    m = max(1, int(np.ceil((hi - lo) / w_max - 1e-9)))
    mid = np.linspace(lo, hi, m + 1)
    return np.concatenate([left[:-1], mid, right[-2::-1]])


def _composite(edges, n):
    t, w = _gl(n)
    h = np.diff(edges)
    x = (edges[:-1, None] + h[:, None] * t[None, :]).ravel()
    return x, (h[:, None] * w[None, :]).ravel()


def _lifted_path(T, H, t_rise, t_fall, w_start, w_max, n=_N_GL):
    """Nodes and complex weights of k(t) = t + i h(t), 0 <= t <= T, in the first quadrant.

    h(t) = H (1 - e^{-t/t_rise})(1 - e^{-(T - t)/t_fall}): height H away from the ends,
    rising with slope H/t_rise from k = 0 and falling back to the real axis at k = T.
    """
    # rise: panels no wider than ~2.5 h(t) ~ t/3 (h grows like t/8 near k = 0)
    edges = _graded_edges(0.0, T, w_start, w_max, both=False, growth=1.35)
    # refine the end: widths 0.5 t_fall doubling backwards from T
    tail = [T]
    w = 0.5 * t_fall
    while T - tail[-1] + w < 0.5 * T and w < w_max:
        tail.append(tail[-1] - w)
        w *= 2.0
    edges = np.unique(np.concatenate([edges[edges < tail[-1]], tail]))
    t, w = _composite(edges, n)
    ea, eb = np.exp(-t / t_rise), np.exp(-(T - t) / t_fall)
    h = H * (1.0 - ea) * (1.0 - eb)
    dh = H * (ea * (1.0 - eb) / t_rise - (1.0 - ea) * eb / t_fall)
    return t + 1j * h, (1.0 + 1j * dh) * w


def _path_for(T, k_lo, L, n=_N_GL, osc=0.5):
    """The lifted path for a band whose singularities lie in (k_lo, T / 1.5) and oscillation length L.

    Height H = min(_H_FRAC T, 1/L): below the complex poles of the layered flexibility
    that sit in the first quadrant of the physical sheet (found no lower than about
    0.08 T) and bounded growth of the Bessel factors off the real axis. Rise slope
    1/8 (the complex poles of lower frequencies, closer to k = 0, stay above it).
    """
    H = min(_H_FRAC * T, 1.0 / L)
    return _lifted_path(T, H, 8.0 * H, min(H, 0.1 * T), min(0.25 * k_lo, H),
                        min(_W_LIFT * H, osc * np.pi / L), n)


def _ray_nodes(r_min, r_max, T):
    """Nodes tau >= 0 and weights on a ray k = T +/- i tau where H_0(k r) ~ e^{-tau r} for r in [r_min, r_max]."""
    tau_end = 40.0 / r_min
    w0 = min(0.05 / r_max, 0.05 * T)
    edges = _graded_edges(0.0, tau_end, w0, np.inf, both=False)
    return _composite(edges, _N_RAY)


def _singular_scales(profile, omega):
    """(T, k_lo): end of the lifted path beyond every pole and branch point, and the smallest branch point [1/m]."""
    c_min = min(profile.c_s)
    c_max = max(profile.c_p)
    return _T_FACTOR * omega / c_min, omega / c_max


def _static_asymptote(profile):
    """f_inf = (1 - nu_1*)/G_1*: F(k) -> f_inf / k for k -> infinity (top layer) [m^2/N].

    nu* from kappa^2 = M*/G* = (c_P/c_S)^2 (1 + i eta_P)/(1 + i eta_S) (complex when
    eta_P != eta_S); f_inf = M*/(2 G* (M* - G*)).
    """
    kap2 = (profile.c_p[0] / profile.c_s[0]) ** 2
    if profile.eta_p[0] != profile.eta[0]:
        kap2 = kap2 * (1.0 + 1j * profile.eta_p[0]) / (1.0 + 1j * profile.eta[0])
    nu = (kap2 - 2.0) / (2.0 * (kap2 - 1.0))
    return (1.0 - nu) / profile.shear_modulus()[0]


def _top_remainder(k, omega, profile):
    """d(k) = (F(k) - f_inf/k) k^3 of the top layer as a half-space, without cancellation [1/N].

    With x = 1/k^2, p = k_P^2, s = k_S^2 (complex), a = sqrt(1 - p x), b = sqrt(1 - s x):
    k F = -(s/G) A/B, A = a[(2 - s x)^2 + 4 a b], B = 16(p - s) + (24 s^2 - 16 p s) x
    - 8 s^3 x^2 + s^4 x^3 (the Rayleigh function rationalised), and
    d = -(s/G) [B_0 (A - 8)/x - 8 (B - B_0)/x] / (B B_0), with (A - 8)/x =
    -4p/(1 + a) - 4s/(1 + b) - 4 p b + a (s^2 x - 4 s). k = inf gives d(0).
    """
    c_p, c_s = _complex_speeds(profile)
    G = profile.shear_modulus()[0]
    p = (omega / c_p[0]) ** 2
    s2 = (omega / c_s[0]) ** 2
    k = np.asarray(k)
    with np.errstate(divide="ignore", invalid="ignore"):
        x = np.where(np.isinf(np.abs(k)), 0.0, 1.0 / (k * k))
    a = np.sqrt(1.0 - p * x + 0j)
    b = np.sqrt(1.0 - s2 * x + 0j)
    am8 = -4.0 * p / (1.0 + a) - 4.0 * s2 / (1.0 + b) - 4.0 * p * b + a * (s2 * x - 4.0) * s2
    b0 = 16.0 * (p - s2)
    bmb0 = (24.0 * s2 * s2 - 16.0 * p * s2) + x * (-8.0 * s2**3 + x * s2**4)
    bb = b0 + x * bmb0
    return -(s2 / G) * (b0 * am8 - 8.0 * bmb0) / (bb * b0)


def _frequency_groups(f, ratio=2.0, size=None):
    """Index arrays of frequencies grouped by octave (f_max/f_min <= ratio), at most ``size`` each."""
    size = _CHUNK if size is None else size
    order = np.argsort(f, kind="stable")
    groups, start = [], 0
    fs = f[order]
    while start < fs.size:
        stop = start + int(np.searchsorted(fs[start:], ratio * fs[start], side="right"))
        stop = min(max(stop, start + 1), start + size)
        groups.append(order[start:stop])
        start = stop
    return groups
