"""The receptance of a uniformly loaded disk on the elastic half-space, eqs (10)-(14).

The soil is a homogeneous, isotropic, lossless elastic half-space (P- and S-wave
speeds c_P, c_S, density rho) loaded on its surface by a harmonic vertical pressure
spread uniformly over a disk of radius r (total force P e^{+i omega t}). The
receptance is the load-weighted vertical displacement per unit force (Miller &
Pursey [1]_, Lamb [3]_), written as a single wavenumber integral in the normalised
horizontal wavenumber zeta = xi / k_P,

.. math::
   \\alpha(\\omega) = -\\frac{2 c_P^2}{\\pi\\,\\rho\\, c_S^4\\, r}
   \\int_0^\\infty \\frac{\\sqrt{\\zeta^2-1}\\,J_1^2(\\zeta k_P r)}
   {\\zeta\\, k_P r\\; C(\\zeta)}\\,d\\zeta ,
   \\qquad
   C(\\zeta) = (2\\zeta^2-\\kappa^2)^2 - 4\\zeta^2\\sqrt{\\zeta^2-1}\\sqrt{\\zeta^2-\\kappa^2},

with kappa = c_P/c_S, k_P = omega/c_P. Compared with the paper's eq (10), the
prefactor carries the missing factor 1/(pi r) (the printed 2 c_P^2/(rho c_S^4) is in
m^2/N) and the integrand enters with -C (the paper's sign of C is not legible); both
are fixed by the static limit 16(1-nu^2)/(3 pi^2 E r). The derivation is in
``docs/halfspace.md``.

Conventions: time factor e^{+i omega t}; the square roots are the radiating
branches, sqrt(zeta^2 - a^2) = +i sqrt(a^2 - zeta^2) for zeta < a (downgoing waves
e^{i(omega t - k_z z)}); the path passes *above* the Rayleigh pole zeta_0 (the limit
of a slightly lossy medium, whose singularities sit below the real axis), which
gives the pole term -i pi Res. Then Im alpha <= 0 and Im K > 0 (passive).

Two independent evaluations are offered by :func:`receptance`:

``method="fast"``
    real-axis Gauss-Legendre quadrature on a grid that is fixed in zeta (and built
    once per soil and frequency band), with endpoint-regularising substitutions at
    zeta = 1 and zeta = kappa, the Rayleigh pole removed by singularity subtraction
    (Cauchy principal value) plus the -i pi residue, the large-zeta asymptote
    h_0/zeta^2 integrated analytically, and the remaining tail integrated in
    s = zeta k_P r with an asymptotic Bessel tail. Vectorised over frequency.
``method="contour"``
    the path is lifted into the first quadrant of the complex zeta plane
    (zeta = t + i H sin(pi t / T)), away from the branch points and the pole, and
    integrated adaptively with :func:`scipy.integrate.quad`; one loop per frequency.

The Rayleigh function C and its pole are in :mod:`vsoil.ground.halfspace_rayleigh`, the
radiated power in :mod:`vsoil.ground.halfspace_power`; every name imports from
:mod:`vsoil.ground.halfspace` as before.

References
----------
.. [1] G. F. Miller, H. Pursey, "The field and radiation impedance of mechanical
   radiators on the free surface of a semi-infinite isotropic solid",
   Proc. R. Soc. Lond. A 223 (1954) 521-541.
.. [2] G. F. Miller, H. Pursey, "On the partition of energy between elastic waves in
   a semi-infinite solid", Proc. R. Soc. Lond. A 233 (1955) 55-69.
.. [3] H. Lamb, "On the propagation of tremors over the surface of an elastic solid",
   Phil. Trans. R. Soc. Lond. A 203 (1904) 1-42.
.. [4] R. J. Apsel, J. E. Luco, "On the Green's functions for a layered half-space.
   Part II", Bull. Seismol. Soc. Am. 73 (1983) 931-951 (wavenumber-integral
   techniques, path deformation).
.. [5] R. Hildebrand, E. Keskinen, J. A. Romero Navarrete, J. Terramechanics 45
   (2008) 121-136, eqs (10)-(14).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy import integrate, special

from vsoil._docstrings import expand_module
from vsoil.checks import nonnegative, positive_scalar
from vsoil.ground.halfspace_rayleigh import _pole, rayleigh_pole
from vsoil.ground.soil import check_wave_speeds, poisson_ratio

__all__ = [
    "receptance",
    "receptance_prefactor",
    "static_receptance",
    "high_frequency_receptance",
    "soil_stiffness",
]

#: Weber-Schafheitlin integral  int_0^inf J_1(s)^2 / s^2 ds = 4 / (3 pi)  [-].
_J1SQ_OVER_S2 = 4.0 / (3.0 * np.pi)

# ---------------------------------------------------------------------------
# prefactor and limits
# ---------------------------------------------------------------------------


def _validate_material(c_p, c_s, rho, radius):
    for name, v in (("c_p", c_p), ("c_s", c_s), ("rho", rho), ("radius", radius)):
        if np.ndim(v) != 0:
            raise ValueError(f"{name} must be a scalar, got shape {np.shape(v)}")
        positive_scalar(name, v)
    # c_P/c_S < sqrt(2) (negative Poisson's ratio) is a config-layer decision.
    c_p, c_s = check_wave_speeds(float(c_p), float(c_s), allow_negative_poisson=True)
    return float(c_p), float(c_s), float(rho), float(radius)


def receptance_prefactor(*, c_p, c_s, rho, radius):
    """Compute the prefactor of the receptance integral (corrected eq (10)).

    .. math:: A = \\frac{2 c_P^2}{\\pi\\,\\rho\\,c_S^4\\,r}
       = \\frac{2\\kappa^2}{\\pi G r},\\qquad \\alpha = -A\\,I(k_P r),

    where I is the dimensionless integral of eq (10) (see :func:`receptance`).
    The paper prints 2 c_P^2/(rho c_S^4) [m^2/N]; the factor 1/(pi r) comes from the
    load normalisation (force P = p pi r^2) and the J_1 transform of the disk.

    {params_disk}

    Returns
    -------
    float
        Prefactor A [m/N].
    """
    c_p, c_s, rho, radius = _validate_material(c_p, c_s, rho, radius)
    return 2.0 * c_p**2 / (np.pi * rho * c_s**4 * radius)


def static_receptance(*, c_p, c_s, rho, radius):
    """Compute the static (omega -> 0) load-weighted compliance of a uniformly loaded disk.

    .. math:: \\alpha_0 = \\frac{16(1-\\nu^2)}{3\\pi^2 E r} = \\frac{8(1-\\nu)}{3\\pi^2 G r},
       \\qquad E = 2(1+\\nu)\\rho c_S^2 .

    {params_disk}

    Returns
    -------
    float
        Static receptance alpha_0 [m/N].
    """
    c_p, c_s, rho, radius = _validate_material(c_p, c_s, rho, radius)
    nu = float(poisson_ratio(c_p, c_s))
    E = 2.0 * (1.0 + nu) * rho * c_s**2
    return 16.0 * (1.0 - nu**2) / (3.0 * np.pi**2 * E * radius)


def high_frequency_receptance(frequency, *, c_p, rho, radius):
    """Compute the plane-wave (k_P r >> 1) limit of the receptance.

    .. math:: \\alpha \\to \\frac{1}{i\\omega\\rho c_P \\pi r^2}

    Parameters
    ----------
    frequency : float or array_like
        Frequency f > 0 [Hz].
    c_p : float
        P-wave speed :term:`c_P` [m/s].
    rho : float
        Density :term:`rho` [kg/m^3].
    radius : float
        Contact radius :term:`r` [m].

    Returns
    -------
    numpy.ndarray
        High-frequency receptance, complex [m/N].
    """
    f = nonnegative("frequency", frequency)
    omega = 2.0 * np.pi * f
    return 1.0 / (1j * omega * float(rho) * float(c_p) * np.pi * float(radius) ** 2)


# ---------------------------------------------------------------------------
# method "fast": fixed real-axis Gauss-Legendre grid
# ---------------------------------------------------------------------------

_N_GL = 20  # nodes per sub-panel (inner, zeta-space)
_PERIODS_PER_PANEL = 1.0  # oscillation periods of J_1(zeta x)^2 per sub-panel
_S_LEN = 100.0  # length of the resolved s-interval in the outer region [-]
_S_LEN_LOW = 40.0  # the same for chunks with k_P r <= 0.5 (tail term ~ (k_P r)^2)
_OUT_PANEL_LEN = 6.25  # s-length of one outer sub-panel (~4 periods of J_1^2)
_N_OUT = 16
_N_LOG = 16
_N_TAIL = 12
_CHUNK = 256  # frequencies per chunk (one inner grid per chunk)
_MAX_BLOCK = 2_000_000  # max frequency x node array size in the inner sum
_MIN_PANELS = 2
_MIN_PANELS_B = 8  # band B: complex zeros of the rationalised C lie close to 1 < zeta < kappa


@lru_cache(maxsize=8)
def _gl(n):
    t, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (t + 1.0), 0.5 * w  # on [0, 1]


def _composite(a, b, m, n):
    """Composite m-panel n-point Gauss-Legendre nodes/weights on [a, b]."""
    t, w = _gl(n)
    edges = np.linspace(a, b, m + 1)
    h = np.diff(edges)
    x = (edges[:-1, None] + h[:, None] * t[None, :]).ravel()
    ww = (h[:, None] * w[None, :]).ravel()
    return x, ww


def _h_large(u, kappa):
    """h(u) = zeta^2 g(zeta) at u = 1/zeta^2 <= 1/kappa^2, evaluated without
    cancellation (rationalised Rayleigh function). Real [-].

    .. math::
       h(u) = \\frac{\\sqrt{1-u}\\,[(2-\\kappa^2u)^2 + 4\\sqrt{1-u}\\sqrt{1-\\kappa^2u}]}
       {16(1-\\kappa^2) + (24\\kappa^4-16\\kappa^2)u - 8\\kappa^6u^2 + \\kappa^8u^3}
    """
    k2 = kappa * kappa
    a = np.sqrt(1.0 - u)
    b = np.sqrt(1.0 - k2 * u)
    den = (2.0 - k2 * u) ** 2 + 4.0 * a * b
    num = 16.0 * (1.0 - k2) + u * ((24.0 * k2 * k2 - 16.0 * k2) + u * (-8.0 * k2**3 + u * k2**4))
    return a * den / num


@lru_cache(maxsize=32)
def _geometry(kappa):
    zeta0, dc0 = _pole(kappa)
    h0 = 1.0 / (2.0 * (1.0 - kappa * kappa))
    z_out = 2.0 * zeta0  # start of the outer (smooth, s-space) region
    # residue of sqrt(z^2-1)/(z C(z)) at zeta_0 (the J_1^2/x factor is added per frequency)
    res0 = np.sqrt(zeta0**2 - 1.0) / (zeta0 * dc0)
    return zeta0, h0, z_out, res0


@lru_cache(maxsize=128)
def _inner_grid(kappa, x_level):
    """Frequency-independent inner grid on 0 <= zeta <= Z_out (= 2 zeta_0).

    Returns (zeta nodes, complex weights W_j = w_j (dzeta/dt)_j D(zeta_j), the
    GL sum of 1/(v - v_0) over the pole panel, and the exact PV of 1/(v - v_0)
    over that panel). D(zeta) = g(zeta) - h_0/zeta^2, g = sqrt(z^2-1)/(z C(z)).
    """
    zeta0, h0, z_out, _ = _geometry(kappa)
    k2 = kappa * kappa
    q = x_level / (np.pi * _PERIODS_PER_PANEL)  # sub-panels per unit zeta

    def npan(length, base=_MIN_PANELS):
        return max(base, int(np.ceil(length * q)))

    zs, ws = [], []

    # Band A, 0 < zeta < 1: zeta = sin(theta). sqrt(z^2-1) = i cos(theta).
    th, wt = _composite(0.0, 0.5 * np.pi, npan(1.0), _N_GL)
    z = np.sin(th)
    s1 = 1j * np.cos(th)
    s2 = 1j * np.sqrt(k2 - z * z)
    c = (2.0 * z * z - k2) ** 2 - 4.0 * z * z * s1 * s2
    jac = np.cos(th)
    zs.append(z)
    ws.append(wt * jac * (s1 / (z * c) - h0 / (z * z)))

    # Band B, 1 < zeta < kappa: zeta^2 = 1 + (kappa^2-1) sin^2(theta).
    th, wt = _composite(0.0, 0.5 * np.pi, npan(kappa - 1.0, _MIN_PANELS_B), _N_GL)
    sn, cs = np.sin(th), np.cos(th)
    e = np.sqrt(k2 - 1.0)
    z = np.sqrt(1.0 + (k2 - 1.0) * sn * sn)
    s1 = e * sn
    s2 = 1j * e * cs
    b2 = 2.0 * (k2 - 1.0) * sn * sn + (2.0 - k2)  # 2 z^2 - kappa^2 without cancellation
    c = b2 * b2 - 4.0 * z * z * s1 * s2
    jac = (k2 - 1.0) * sn * cs / z
    zs.append(z)
    ws.append(wt * jac * (s1 / (z * c) - h0 / (z * z)))

    # Band C, kappa < zeta < Z_out: zeta = kappa cosh(v); pole at v_0.
    v0 = np.arccosh(zeta0 / kappa)
    vz = np.arccosh(z_out / kappa)
    d = 0.5 * min(v0, vz - v0)
    panels = [(0.0, v0 - d), (v0 - d, v0 + d), (v0 + d, vz)]
    pole_sum = 0.0
    pole_pv = np.log((v0 + d - v0) / (v0 - (v0 - d)))  # = 0 for the symmetric panel
    for ip, (a, b) in enumerate(panels):
        zl = kappa * (np.cosh(b) - np.cosh(a))
        m = npan(zl)
        if ip == 1 and m % 2:
            m += 1  # keep v_0 on a panel edge: no node at the pole
        v, wv = _composite(a, b, m, _N_GL)
        z = kappa * np.cosh(v)
        s1 = np.sqrt(z * z - 1.0)
        s2 = kappa * np.sinh(v)
        c = (k2 * np.cosh(2.0 * v)) ** 2 - 4.0 * z * z * s1 * s2
        jac = kappa * np.sinh(v)
        zs.append(z)
        ws.append(wv * jac * (s1 / (z * c) - h0 / (z * z)) + 0j)
        if ip == 1:
            pole_sum = float(np.sum(wv / (v - v0)))
    return np.concatenate(zs), np.concatenate(ws), pole_sum, pole_pv


def _outer_fast(x, kappa, s_len):
    """(1/x) int_{Z_out}^inf [g - h_0/zeta^2] J_1(zeta x)^2 dzeta for x > 0 (real).

    In s = zeta x this is int_w^inf r(x^2/s^2) J_1(s)^2/s^2 ds, w = Z_out x,
    r(u) = h(u) - h_0 = O(u). Resolved by Gauss-Legendre on [w, s1] (log-mapped,
    s1 = max(2, min(3w, w+10)): r varies on the scale w) and on [s1, w + s_len]
    (uniform panels), then beyond S = w + s_len the asymptotic expansion
    J_1^2(s) = (1/(pi s))[1 + 3/(8s^2) - 45/(128 s^4) - sin 2s - (3/(4s)) cos 2s + ...]:
    the smooth part integrated exactly in u = x^2/s^2, the oscillatory part by two
    integrations by parts (error O(r(x^2/S^2) S^-5)).
    """
    zeta0, h0, z_out, _ = _geometry(kappa)
    x = x[:, None]
    w = z_out * x
    # graded (log-mapped) part [w, s1] resolves r(x^2/s^2), which varies on the scale w
    s1 = np.maximum(2.0, np.minimum(3.0 * w, w + 10.0))
    s_end = w + s_len
    total = np.zeros(x.shape[0])

    # log-mapped part s in [w, s1]
    t, wt = _composite(0.0, 1.0, 2, _N_LOG)
    lam = np.log(s1 / w)
    s = w * np.exp(lam * t[None, :])
    u = (x / s) ** 2
    f = (_h_large(u, kappa) - h0) * special.j1(s) ** 2 / s  # * ds = s lam dt
    total += np.sum(f * wt[None, :], axis=1) * lam[:, 0]

    # uniform part s in [s1, w + S_LEN]
    t, wt = _composite(0.0, 1.0, int(np.ceil(s_len / _OUT_PANEL_LEN)), _N_OUT)
    span = s_end - s1
    s = s1 + span * t[None, :]
    u = (x / s) ** 2
    f = (_h_large(u, kappa) - h0) * (special.j1(s) / s) ** 2
    total += np.sum(f * wt[None, :], axis=1) * span[:, 0]

    # tail s > S: J1^2 ~ (1/(pi s)) [1 + 3/(8 s^2) - 45/(128 s^4)] + oscillatory
    S = s_end[:, 0]
    ustar = (x[:, 0] / S) ** 2
    t, wt = _gl(_N_TAIL)
    rq = _h_large(ustar[:, None] * t[None, :], kappa) - h0
    kern = 1.0 / S[:, None] ** 2 + 0.375 * t[None, :] / S[:, None] ** 4 - (45.0 / 128.0) * t[None, :] ** 2 / S[:, None] ** 6
    total += np.sum(rq * kern * wt[None, :], axis=1) / (2.0 * np.pi)
    rstar = _h_large(ustar, kappa) - h0
    total -= rstar / np.pi * (np.cos(2.0 * S) / (2.0 * S**3) + 7.0 * np.sin(2.0 * S) / (8.0 * S**4))
    return total


def _integral_fast(x, kappa):
    """Dimensionless integral I(x), x = k_P r (1-D, >= 0), by the fast method."""
    zeta0, h0, z_out, res0 = _geometry(kappa)
    out = np.full(x.shape, h0 * _J1SQ_OVER_S2, dtype=complex)  # h_0/zeta^2 part, exact
    pos = np.nonzero(x > 0)[0]
    if pos.size == 0:
        return out
    order = pos[np.argsort(x[pos])]
    for i0 in range(0, order.size, _CHUNK):
        idx = order[i0:i0 + _CHUNK]
        xc = x[idx]
        # grid resolution level: x_max rounded up to a power of sqrt(2) (>= 0.5)
        lev = 2.0 ** (np.ceil(2.0 * np.log2(max(xc[-1], 0.5))) / 2.0)
        zn, wn, pole_sum, pole_pv = _inner_grid(kappa, lev)
        inner = np.empty(xc.shape, dtype=complex)
        step = max(1, _MAX_BLOCK // zn.size)  # bound memory for very large k_P r
        for j0 in range(0, xc.size, step):
            xb = xc[j0:j0 + step]
            jx = special.j1(xb[:, None] * zn[None, :]) ** 2
            inner[j0:j0 + step] = (jx @ wn.real + 1j * (jx @ wn.imag)) / xb
        r_x = res0 * special.j1(zeta0 * xc) ** 2 / xc  # residue at zeta_0
        inner += r_x * (pole_pv - pole_sum) - 1j * np.pi * r_x
        s_len = _S_LEN if xc[-1] > 0.5 else _S_LEN_LOW
        out[idx] += inner + _outer_fast(xc, kappa, s_len)
    return out


# ---------------------------------------------------------------------------
# method "contour": lifted complex path + scipy.integrate.quad
# ---------------------------------------------------------------------------


def _zeta2_g_far(z, k2):
    r"""zeta^2 g(zeta) = zeta sqrt(zeta^2-1)/C(zeta) for Re zeta > zeta_0 (complex ok), in
    u = 1/zeta^2 with C/zeta^2 rationalised, free of the large-zeta cancellation and
    overflow of eq (11):

    .. math:: \zeta^2 g = \frac{\sqrt{1-u}\,[(2-\kappa^2u)^2 + 4\sqrt{1-u}\sqrt{1-\kappa^2u}]}
       {16(1-\kappa^2) + (24\kappa^4-16\kappa^2)u - 8\kappa^6u^2 + \kappa^8u^3}
    """
    u = 1.0 / (z * z)
    sa = np.sqrt(1.0 - u)
    sb = np.sqrt(1.0 - k2 * u)
    poly = 16.0 * (1.0 - k2) + u * ((24.0 * k2 * k2 - 16.0 * k2) + u * (k2**4 * u - 8.0 * k2**3))
    return sa * ((2.0 - k2 * u) ** 2 + 4.0 * sa * sb) / poly


def _r_far(u, k2):
    """zeta^2 g - h_0 at real u = 1/zeta^2 < 1/kappa^2, without cancellation at small u."""
    sa = np.sqrt(1.0 - u)
    sb = np.sqrt(1.0 - k2 * u)
    am1 = -u / (1.0 + sa)  # sqrt(1-u) - 1
    bm1 = -k2 * u / (1.0 + sb)  # sqrt(1-k^2 u) - 1
    den = (2.0 - k2 * u) ** 2 + 4.0 * sa * sb
    den_m8 = u * (k2 * k2 * u - 4.0 * k2) + 4.0 * (am1 * bm1 + am1 + bm1)
    tail = (24.0 * k2 * k2 - 16.0 * k2) + u * (k2**4 * u - 8.0 * k2**3)
    h0 = 1.0 / (2.0 * (1.0 - k2))
    poly = 16.0 * (1.0 - k2) + u * tail
    return (am1 * den + den_m8 - h0 * u * tail) / poly


def _integral_contour(x, kappa, *, epsrel=1e-12):
    """Dimensionless integral I(x) by path deformation and adaptive quadrature.

    Path: zeta(t) = t + i H sin(pi t / T), 0 <= t <= T = 1.5 zeta_0, i.e. lifted into
    the first quadrant (above the branch points 1, kappa and the pole zeta_0, as the
    radiation condition for e^{+i omega t} requires; H = min(1/2, 3/(2x)) bounds the
    growth of J_1^2 off the axis). Beyond T the integrand is analytic and:

    * T x >= 2: J_1^2 = [H^(1)]^2/4 + [H^(2)]^2/4 + (J_1^2 + Y_1^2)/2; the two Hankel
      squares are integrated on the rays zeta = T +/- i tau, where they decay like
      e^{-2 tau x}, the smooth modulus term on the real axis (zeta >= T);
    * T x < 2: in s = zeta x, h_0 [4/(3 pi) - int_0^{Tx} J_1^2/s^2 ds] plus
      int_{Tx}^inf (zeta^2 g - h_0) J_1^2/s^2 ds, both with quad.
    """
    k2 = kappa * kappa
    zeta0 = rayleigh_pole(kappa)
    h0 = 1.0 / (2.0 * (1.0 - k2))
    T = 1.5 * zeta0
    out = np.empty(x.shape, dtype=complex)
    for i, xi in enumerate(x):
        if xi == 0.0:
            out[i] = h0 * _J1SQ_OVER_S2
            continue
        H = min(0.5, 1.5 / xi)
        scale = abs(h0) * _J1SQ_OVER_S2 * min(1.0, 1.0 / xi)  # ~ |I(x)|
        opts = dict(epsabs=1e-13 * scale, epsrel=epsrel, limit=4000)

        def lifted(t, xi=xi, H=H):
            ph = np.pi * t / T
            z = t + 1j * H * np.sin(ph)
            dz = 1.0 + 1j * H * (np.pi / T) * np.cos(ph)
            z2 = z * z
            c = (2.0 * z2 - k2) ** 2 - 4.0 * z2 * np.sqrt(z2 - 1.0) * np.sqrt(z2 - k2)
            return np.sqrt(z2 - 1.0) / (z * c) * special.jv(1, z * xi) ** 2 / xi * dz

        total = integrate.quad(lifted, 0.0, T, complex_func=True, **opts)[0]
        a = T * xi
        if a >= 2.0:
            def up(tau, xi=xi):
                z = T + 1j * tau
                return 0.25j * _zeta2_g_far(z, k2) / (z * z) * special.hankel1(1, z * xi) ** 2 / xi

            def down(tau, xi=xi):
                z = T - 1j * tau
                return -0.25j * _zeta2_g_far(z, k2) / (z * z) * special.hankel2(1, z * xi) ** 2 / xi

            def modulus(z, xi=xi):
                return 0.5 * _zeta2_g_far(z + 0j, k2).real / (z * z) * (special.j1(z * xi) ** 2 + special.y1(z * xi) ** 2) / xi

            total += integrate.quad(up, 0.0, np.inf, complex_func=True, **opts)[0]
            total += integrate.quad(down, 0.0, np.inf, complex_func=True, **opts)[0]
            total += integrate.quad(modulus, T, np.inf, **opts)[0]
        else:
            q0 = integrate.quad(lambda s: (special.j1(s) / s) ** 2, 0.0, a, **opts)[0]

            def rem(s, xi=xi):
                return _r_far((xi / s) ** 2, k2) * (special.j1(s) / s) ** 2

            # r varies on the scale s ~ a: split there, then the oscillatory s^-5 tail
            b = max(10.0 * a, 4.0)
            q1 = integrate.quad(lambda ls: rem(np.exp(ls)) * np.exp(ls), np.log(a), np.log(b), **opts)[0]
            q1 += integrate.quad(rem, b, np.inf, **opts)[0]
            total += h0 * (_J1SQ_OVER_S2 - q0) + q1
        out[i] = total
    return out


# ---------------------------------------------------------------------------
# public API
# ---------------------------------------------------------------------------


def receptance(frequency, *, c_p, c_s, rho, radius, method="fast"):
    """Compute the Miller-Pursey receptance of a half-space under a uniform disk load, eqs (10)-(13).

    Parameters
    ----------
    frequency : float or array_like
        Frequency f >= 0 [Hz]; f = 0 returns the exact static limit.
    c_p : float
        P-wave speed :term:`c_P` [m/s].
    c_s : float
        S-wave speed :term:`c_S`, c_s < c_p (any Poisson's ratio in (-1, 1/2),
        including nu = 0, c_p/c_s = sqrt 2) [m/s].
    rho : float
        Density :term:`rho` [kg/m^3].
    radius : float
        Contact-disk radius :term:`r` [m].
    method : {"fast", "contour"}, optional
        Evaluation method (see module docstring). ``"fast"`` is vectorised;
        ``"contour"`` loops over frequency with adaptive quadrature.

    Returns
    -------
    numpy.ndarray
        Receptance :term:`alpha`, complex128 with the shape of ``frequency``,
        alpha = (1/P^2) int u_z p dA [m/N]: the displacement weighted by the
        uniform load p = P/(pi r^2) (J_1^2 kernel). Im alpha <= 0 (passive,
        e^{+i omega t}).

    Raises
    ------
    ValueError
        Non-finite or negative frequency; non-positive rho, radius or speeds;
        c_s >= c_p; non-scalar material parameters; unknown method.

    Notes
    -----
    With x = k_P r, kappa = c_P/c_S, G = rho c_S^2,

    .. math::
       \\alpha = -\\frac{2\\kappa^2}{\\pi G r}\\, I(x), \\qquad
       I(x) = \\int_0^\\infty \\frac{\\sqrt{\\zeta^2-1}\\,J_1^2(\\zeta x)}{\\zeta\\,x\\,C(\\zeta)}\\,d\\zeta
       = \\mathrm{PV}\\!\\int_0^\\infty(\\ldots)\\,d\\zeta - i\\pi\\,
         \\frac{\\sqrt{\\zeta_0^2-1}\\,J_1^2(\\zeta_0 x)}{\\zeta_0\\,x\\,C'(\\zeta_0)} .

    Derivation: the vertical surface displacement of Lamb's problem for a normal
    traction of Hankel transform \\hat p(\\xi) is
    u_z(r) = -\\int_0^\\infty k_S^2\\nu_P/(G F(\\xi))\\,\\hat p(\\xi) J_0(\\xi r)\\,\\xi\\,d\\xi with
    F = (2\\xi^2-k_S^2)^2 - 4\\xi^2\\nu_P\\nu_S = k_P^4 C(\\zeta), \\nu_{P,S} = (\\xi^2-k_{P,S}^2)^{1/2};
    for the disk \\hat p = P J_1(\\xi r)/(\\pi r \\xi). Weighting u_z by p over the disk
    gives the J_1^2 kernel and the prefactor 2 kappa^2/(pi G r) =
    2 c_P^2/(pi rho c_S^4 r). Static limit: sqrt(zeta^2-1)/(zeta C) -> h_0/zeta^2,
    h_0 = 1/(2(1-kappa^2)), and int_0^inf J_1^2(s)/s^2 ds = 4/(3 pi) give
    alpha_0 = 8(1-nu)/(3 pi^2 G r) = 16(1-nu^2)/(3 pi^2 E r).
    High-frequency limit: alpha -> 1/(i omega rho c_P pi r^2). See docs/halfspace.md.
    """
    c_p, c_s, rho, radius = _validate_material(c_p, c_s, rho, radius)
    f = nonnegative("frequency", frequency)
    if method not in ("fast", "contour"):
        raise ValueError(f"method must be 'fast' or 'contour', got {method!r}")
    kappa = c_p / c_s
    x = (2.0 * np.pi * radius / c_p) * f.ravel()
    if method == "fast":
        integral = _integral_fast(x, kappa)
    else:
        integral = _integral_contour(x, kappa)
    pref = 2.0 * c_p**2 / (np.pi * rho * c_s**4 * radius)
    return (-pref * integral).reshape(f.shape).astype(np.complex128)


def soil_stiffness(alpha, eta, form="paper"):
    """Compute the soil dynamic stiffness with the compaction loss factor, eq (14).

    .. math:: K_{soil} = \\frac{1 + i\\eta}{\\alpha}

    As printed, (1 + i eta) also rotates the mass-like part of 1/alpha (Re(1/alpha) < 0,
    above about 120 Hz for the paper's soft clay) into Im K_soil < 0: an active soil that
    feeds power into the vehicle (claims X4). ``form="passive"`` gives the loss factor
    the sign of the reactance, K = (1 + i eta sgn Re(1/alpha))/alpha: the same |K_soil|,
    identical to eq (14) where Re(1/alpha) >= 0, and Im K_soil >= 0 everywhere.

    Parameters
    ----------
    alpha : array_like
        Half-space receptance :term:`alpha`, complex [m/N] (e.g. from :func:`receptance`); its inverse
        already carries the radiation damping (Im(1/alpha) > 0).
    eta : float or array_like
        Loss factor of the soil :term:`eta` (compaction damping), >= 0 [-].
    form : {"paper", "passive"}
        Eq (14) as printed, or the passive form (above).

    Returns
    -------
    numpy.ndarray
        Soil dynamic stiffness :term:`K_soil`, complex, broadcast of alpha and
        eta [N/m].

    Raises
    ------
    ValueError
        If eta is negative or not finite, or alpha is zero or not finite.
    """
    alpha = np.asarray(alpha, dtype=complex)
    eta = np.asarray(eta, dtype=float)
    if not np.all(np.isfinite(eta)) or np.any(eta < 0):
        raise ValueError(f"eta must be finite and >= 0, got {eta!r}")
    if not np.all(np.isfinite(alpha)) or np.any(alpha == 0):
        raise ValueError("alpha must be finite and non-zero")
    if form == "paper":
        return (1.0 + 1j * eta) / alpha
    if form != "passive":
        raise ValueError(f"form must be 'paper' or 'passive', got {form!r}")
    k_el = 1.0 / alpha
    return k_el * (1.0 + 1j * eta * np.where(k_el.real >= 0, 1.0, -1.0))


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())
