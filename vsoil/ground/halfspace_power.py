"""The power a disk radiates into the elastic half-space and its partition between P, S and Rayleigh waves.

The time-averaged power W = -omega |P|^2 Im(alpha)/2 of the receptance of
:mod:`vsoil.ground.halfspace_receptance`, split by wave type along the real wavenumber axis:
the P and mode-converted SV energy fluxes for zeta < 1, SV alone for 1 < zeta < kappa, the
Rayleigh pole's residue (Miller & Pursey [1]_: 6.9 / 25.8 / 67.4 % for nu = 1/4 in the
point-source limit).

References
----------
.. [1] G. F. Miller, H. Pursey, "On the partition of energy between elastic waves in
   a semi-infinite solid", Proc. R. Soc. Lond. A 233 (1955) 55-69.
"""

from __future__ import annotations

import numpy as np
from scipy import integrate, special

from vsoil._docstrings import expand_module
from vsoil.checks import nonnegative
from vsoil.ground.halfspace_rayleigh import _pole
from vsoil.ground.halfspace_receptance import _validate_material
from vsoil.ground.soil import check_wave_speeds

__all__ = ["power_partition", "radiated_power"]


# ---------------------------------------------------------------------------
# radiated power and its partition between P, S and Rayleigh waves
# ---------------------------------------------------------------------------


def _band_powers(x, kappa, *, epsrel=1e-12):
    """Contributions to Im I(x) carried by each wave type (x = k_P r >= 0).

    For x = 0 the common factor x/4 is removed (J_1^2(zeta x)/(zeta x) -> zeta/4).
    Returns (P, S_converted, S_body, R).
    """
    k2 = kappa * kappa
    zeta0, dc0 = _pole(kappa)

    if x == 0.0:
        def wgt(z):
            return z
    else:
        def wgt(z):
            return special.j1(z * x) ** 2 / (z * x)

    opts = dict(epsabs=0.0, epsrel=epsrel, limit=2000)

    # band A (zeta < 1), zeta = sin(theta): Im I density = cos(th) w / C_A, C_A real > 0,
    # C_A = (2z^2-k^2)^2 [P flux] + 4 z^2 sqrt(1-z^2) sqrt(k^2-z^2) [SV flux]
    def band_a(th, part):
        z, ct = np.sin(th), np.cos(th)
        sp = np.sqrt(k2 - z * z)
        p_term = (2.0 * z * z - k2) ** 2
        s_term = 4.0 * z * z * ct * sp
        ca = p_term + s_term
        num = p_term if part == "P" else s_term
        return ct * ct * num / ca**2 * wgt(z)

    p_a = integrate.quad(band_a, 0.0, 0.5 * np.pi, args=("P",), **opts)[0]
    s_a = integrate.quad(band_a, 0.0, 0.5 * np.pi, args=("S",), **opts)[0]

    # band B (1 < zeta < kappa): only SV propagates; Im[sqrt(z^2-1)/C] = s1 Q/|C|^2
    e = np.sqrt(k2 - 1.0)

    def band_b(th):
        sn, cs = np.sin(th), np.cos(th)
        z = np.sqrt(1.0 + (k2 - 1.0) * sn * sn)
        s1 = e * sn
        re = (2.0 * (k2 - 1.0) * sn * sn + 2.0 - k2) ** 2
        qq = 4.0 * z * z * s1 * e * cs
        jac = (k2 - 1.0) * sn * cs / z
        return s1 * qq / (re * re + qq * qq) * wgt(z) * jac

    s_b = integrate.quad(band_b, 0.0, 0.5 * np.pi, **opts)[0]
    # Rayleigh pole: pi |Res|
    r_p = np.pi * np.sqrt(zeta0**2 - 1.0) * wgt(zeta0) / abs(dc0)
    return p_a, s_a, s_b, r_p


def power_partition(k_p_r, *, c_p, c_s):
    """Compute the fractions of the radiated power carried by P, S and Rayleigh waves.

    Parameters
    ----------
    k_p_r : float or array_like
        Dimensionless frequency k_P r = omega r / c_P >= 0 [-]; 0 gives the
        point-source limit of Miller & Pursey (1955) [2].
    {c_p_c_s}

    Returns
    -------
    dict
        ``{"P": ..., "S": ..., "R": ...}`` power fractions [-] with P + S + R = 1
        (floats for scalar input, arrays otherwise).

    Notes
    -----
    The radiated power is W = -omega |P|^2 Im(alpha)/2 = omega |P|^2 A Im I / 2. Im I
    comes from three places of the real zeta axis (x = k_P r,
    w(zeta) = J_1^2(zeta x)/(zeta x)):

    * 0 < zeta < 1, where both P and SV plane waves propagate downwards.
      C = (2 zeta^2 - kappa^2)^2 + 4 zeta^2 sqrt(1-zeta^2) sqrt(kappa^2-zeta^2) is
      real, and the two terms are exactly the vertical energy fluxes of the P and
      of the mode-converted SV wave generated at that wavenumber (from the
      shear-free boundary condition B = 2 xi q_P A / (k_S^2 - 2 xi^2) and the flux
      rho omega^3 q |amplitude|^2 / 2 of each potential). Hence

      .. math:: W_P \\propto \\int_0^1 \\frac{\\sqrt{1-\\zeta^2}(2\\zeta^2-\\kappa^2)^2}{C^2} w\\,d\\zeta,
         \\quad W_{S,1} \\propto \\int_0^1 \\frac{4\\zeta^2(1-\\zeta^2)\\sqrt{\\kappa^2-\\zeta^2}}{C^2} w\\,d\\zeta

    * 1 < zeta < kappa, where only SV propagates:
      W_{S,2} ∝ int Im[sqrt(zeta^2-1)/C] w dzeta.
    * the Rayleigh pole: W_R ∝ pi sqrt(zeta_0^2-1) w(zeta_0)/|C'(zeta_0)|.

    Assigning the whole band zeta < 1 to P would give P = 10.2 %, S = 22.5 % for
    nu = 1/4; the flux split gives Miller & Pursey's 6.9 / 25.8 / 67.4 %.
    """
    c_p, c_s = check_wave_speeds(c_p, c_s, allow_negative_poisson=True)
    if np.ndim(c_p) or np.ndim(c_s):
        raise ValueError("c_p and c_s must be scalars")
    kappa = float(c_p) / float(c_s)
    xs = np.asarray(k_p_r, dtype=float)
    if not np.all(np.isfinite(xs)) or np.any(xs < 0):
        raise ValueError("k_p_r must be finite and >= 0")
    res = {"P": np.empty(xs.shape), "S": np.empty(xs.shape), "R": np.empty(xs.shape)}
    for i, xv in np.ndenumerate(xs):
        p_a, s_a, s_b, r_p = _band_powers(float(xv), kappa)
        tot = p_a + s_a + s_b + r_p
        res["P"][i], res["S"][i], res["R"][i] = p_a / tot, (s_a + s_b) / tot, r_p / tot
    if xs.ndim == 0:
        return {k: float(v) for k, v in res.items()}
    return res


def radiated_power(frequency, *, c_p, c_s, rho, radius):
    """Compute the time-averaged power radiated per unit squared force amplitude, by wave type.

    Parameters
    ----------
    frequency : float or array_like
        Frequency f >= 0 [Hz].
    {disk_on_half_space}

    Returns
    -------
    dict
        ``{"P", "S", "R", "total"}`` [W/N^2]: W/|P|^2 for a force P e^{i omega t};
        "total" is computed from the wave-type integrals (not from the receptance)
        and must equal -omega Im(alpha)/2.
    """
    c_p, c_s, rho, radius = _validate_material(c_p, c_s, rho, radius)
    f = nonnegative("frequency", frequency)
    kappa = c_p / c_s
    pref = 2.0 * c_p**2 / (np.pi * rho * c_s**4 * radius)
    res = {k: np.empty(f.shape) for k in ("P", "S", "R", "total")}
    for i, fv in np.ndenumerate(f):
        omega = 2.0 * np.pi * fv
        x = omega * radius / c_p
        if x == 0.0:
            for k in res:
                res[k][i] = 0.0
            continue
        p_a, s_a, s_b, r_p = _band_powers(x, kappa)
        c = 0.5 * omega * pref
        res["P"][i], res["S"][i], res["R"][i] = c * p_a, c * (s_a + s_b), c * r_p
        res["total"][i] = c * (p_a + s_a + s_b + r_p)
    if f.ndim == 0:
        return {k: float(v) for k, v in res.items()}
    return res


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())
