"""The Rayleigh function C(zeta) of the elastic half-space, eq (11), its derivative and its real root.

C(zeta) = (2 zeta^2 - kappa^2)^2 - 4 zeta^2 sqrt(zeta^2 - 1) sqrt(zeta^2 - kappa^2) in the
normalised horizontal wavenumber zeta = xi/k_P, kappa = c_P/c_S, on the radiating branches
(time factor e^{+i omega t}); its real root zeta_0 = c_P/c_R > kappa is the Rayleigh pole of
the receptance integral of :mod:`vsoil.ground.halfspace_receptance` (Lamb [1]_, the paper's
eq (11) [2]_).

References
----------
.. [1] H. Lamb, "On the propagation of tremors over the surface of an elastic solid",
   Phil. Trans. R. Soc. Lond. A 203 (1904) 1-42.
.. [2] R. Hildebrand, E. Keskinen, J. A. Romero Navarrete, J. Terramechanics 45
   (2008) 121-136, eq (11).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from vsoil.ground.soil import rayleigh_speed_ratio

__all__ = ["rayleigh_function", "rayleigh_function_derivative", "rayleigh_pole"]


# ---------------------------------------------------------------------------
# Rayleigh function, eq (11)
# ---------------------------------------------------------------------------


def _radiating_sqrt(w):
    """sqrt(w) on the radiating branch: principal root, with -0 imaginary parts
    mapped to +0 so that sqrt(negative real) = +i sqrt(|w|)."""
    return np.sqrt(np.asarray(w, dtype=complex) + 0.0j)


def rayleigh_function(zeta, kappa):
    """Compute the Rayleigh function C(zeta) of eq (11).

    .. math::
       C(\\zeta) = (2\\zeta^2-\\kappa^2)^2
       - 4\\zeta^2\\sqrt{\\zeta^2-1}\\,\\sqrt{\\zeta^2-\\kappa^2}

    Parameters
    ----------
    zeta : array_like
        Normalised horizontal wavenumber xi/k_P [-]; real (>= 0) or complex in the
        closed first quadrant.
    kappa : float
        Speed ratio kappa = c_P/c_S > 1 [-].

    Returns
    -------
    numpy.ndarray
        C(zeta), complex [-], with the radiating branches sqrt(zeta^2 - a^2) =
        +i sqrt(a^2 - zeta^2) for real zeta < a (time factor e^{+i omega t}).
        Real and positive on 0 <= zeta < 1, complex on 1 < zeta < kappa, real on
        zeta > kappa, where it changes sign at the Rayleigh pole zeta_0.
    """
    z = np.asarray(zeta, dtype=complex)
    z2 = z * z
    k2 = float(kappa) ** 2
    return (2.0 * z2 - k2) ** 2 - 4.0 * z2 * _radiating_sqrt(z2 - 1.0) * _radiating_sqrt(z2 - k2)


def rayleigh_function_derivative(zeta, kappa):
    """Compute the derivative dC/dzeta of the Rayleigh function of eq (11).

    Same branches as :func:`rayleigh_function`:

    .. math::
       C'(\\zeta) = 8\\zeta(2\\zeta^2-\\kappa^2) - 8\\zeta\\, S_1 S_2
       - 4\\zeta^3\\left(\\frac{S_2}{S_1} + \\frac{S_1}{S_2}\\right),
       \\quad S_1=\\sqrt{\\zeta^2-1},\\ S_2=\\sqrt{\\zeta^2-\\kappa^2}.

    Singular at the branch points zeta = 1 and zeta = kappa.

    Parameters
    ----------
    zeta : array_like
        Normalised horizontal wavenumber xi/k_P, real or complex [-].
    kappa : float
        Speed ratio kappa = c_P/c_S > 1 [-].

    Returns
    -------
    numpy.ndarray
        C'(zeta), complex [-].
    """
    z = np.asarray(zeta, dtype=complex)
    z2 = z * z
    k2 = float(kappa) ** 2
    s1 = _radiating_sqrt(z2 - 1.0)
    s2 = _radiating_sqrt(z2 - k2)
    return 8.0 * z * (2.0 * z2 - k2) - 8.0 * z * s1 * s2 - 4.0 * z**3 * (s2 / s1 + s1 / s2)


def _check_kappa(kappa):
    kappa = float(kappa)
    if not np.isfinite(kappa) or kappa <= 1.0:
        raise ValueError(f"kappa = c_p/c_s must be a finite number > 1, got {kappa!r}")
    return kappa


def _nu_of_kappa(kappa):
    k2 = kappa * kappa
    return (k2 - 2.0) / (2.0 * (k2 - 1.0))


@lru_cache(maxsize=64)
def _pole(kappa):
    k2 = kappa * kappa
    z = kappa / float(rayleigh_speed_ratio(_nu_of_kappa(kappa)))
    # Newton polish on the (real, for zeta > kappa) Rayleigh function itself.
    for _ in range(3):
        s1, s2 = np.sqrt(z * z - 1.0), np.sqrt(z * z - k2)
        c = (2.0 * z * z - k2) ** 2 - 4.0 * z * z * s1 * s2
        dc = 8.0 * z * (2.0 * z * z - k2) - 8.0 * z * s1 * s2 - 4.0 * z**3 * (s2 / s1 + s1 / s2)
        step = c / dc
        z -= step
        if abs(step) < 1e-16 * z:
            break
    s1, s2 = np.sqrt(z * z - 1.0), np.sqrt(z * z - k2)
    dc = 8.0 * z * (2.0 * z * z - k2) - 8.0 * z * s1 * s2 - 4.0 * z**3 * (s2 / s1 + s1 / s2)
    return z, dc


def rayleigh_pole(kappa):
    """Compute the Rayleigh pole zeta_0 = k_R/k_P = c_P/c_R, the real root of C(zeta) = 0, eq (11).

    .. math:: \\zeta_0 = \\frac{\\kappa}{c_R/c_S} > \\kappa > 1

    Parameters
    ----------
    kappa : float
        Speed ratio kappa = c_P/c_S > 1 [-] (any Poisson's ratio in (-1, 1/2)).

    Returns
    -------
    float
        Pole zeta_0 [-]; from :func:`vsoil.ground.soil.rayleigh_speed_ratio`, Newton-polished
        on C(zeta) itself.
    """
    return _pole(_check_kappa(kappa))[0]
