"""The moving-frame field of a harmonic point load by the frequency-wavenumber integral (reference method).

The field :math:`\\bar u` of :func:`vsoil.ground.moving_green.moving_frame_green` (a vertical
load e^{i omega_0 t} moving at V along x on the layered half-space, seen in its own frame) is
the layered Green's function in the frequency-wavenumber domain evaluated at the
Doppler-shifted frequencies omega = omega_0 + k_x V (Lombaert, Degrande & Clouteau [1]_):

.. math::
   \\bar u(X, Y; \\omega_0) = \\frac{1}{4\\pi^2}\\iint
   F\\big(\\sqrt{k_x^2 + k_y^2},\\ \\omega_0 + k_x V\\big)\\,e^{-i(k_x X + k_y Y)}\\,dk_x\\,dk_y,

F(k, omega) the surface flexibility of :func:`vsoil.ground.layered.surface_flexibility` [m^2/N]
(Kausel & Roesset's stiffness matrices [2]_; F(k, -omega) = conj F(k, omega)).
:func:`moving_frame_green_wavenumber` evaluates it on a 2-D wavenumber grid: a method
independent of the convolution of the impulse response, slow, for checks
(``tests/test_moving_load.py``).

References
----------
.. [1] G. Lombaert, G. Degrande, D. Clouteau, "Numerical modelling of free field
   traffic-induced vibrations", Soil Dyn. Earthq. Eng. 19 (2000) 473-488.
.. [2] E. Kausel, J. M. Roesset, "Stiffness matrices for layered soils", Bull. Seismol. Soc.
   Am. 71(6) (1981) 1743-1761.
"""

from __future__ import annotations

import numpy as np
from scipy import special

from vsoil._docstrings import expand_module
from vsoil.checks import finite, positive_scalar
from vsoil.ground import layered
from vsoil.ground.moving_green import _DOCS, _check_profile, _static_asymptote_complex, check_speed

__all__ = ["moving_frame_green_wavenumber"]


def _flexibility_rows(kr, omega, profile):
    """F(k_r, omega) for rows of one omega each: kr (n_rows, n), omega (n_rows,); F(-w) = conj F(w)."""
    out = np.empty(kr.shape, dtype=complex)
    c_min = min(profile.c_s)
    for i, w in enumerate(omega):
        # |omega| >= 0.05 c_min k_min of the row: the stiffness matrices degenerate at omega = 0
        # and lose digits below (F changes by O(1e-3) there: rows near omega = 0, i.e. the
        # quasi-static load, are approximate in this reference)
        k = kr[i]
        wa = max(abs(w), 0.05 * c_min * float(k.min()))
        F = layered.surface_flexibility(k, wa / (2.0 * np.pi), profile)
        out[i] = F if w >= 0 else np.conj(F)
    return out


def moving_frame_green_wavenumber(frequency, profile, speed, *, length, n):
    """Compute the moving-frame field of a harmonic point load by the wavenumber integral (reference).

    The second, independent method: the double Fourier integral of the module docstring,
    F at the Doppler-shifted frequencies omega_0 + k_x V, by the midpoint rule on a grid of
    n x n wavenumbers offset by half a step (k = (j + 1/2) 2 pi / L, no node at k = 0, where the
    quasi-static integrand is singular) and a 2-D FFT; the periodic images of the field at
    multiples of L alternate in sign. The static asymptote Re(f_inf)/sqrt(k^2 + kappa^2),
    kappa = 2 pi / L x 4, is subtracted and added back in closed form,
    Re(f_inf) e^{-kappa r}/(2 pi r). Needs damping (eta > 0 in every layer) so that the
    Rayleigh pole has a width the grid resolves; slow (n^2 / 2 flexibilities), for checks.

    Parameters
    ----------
    frequency : float
        Load frequency f_0 >= 0 [Hz].
    {profile_speed}
    length : float
        Period L of the grid in X and Y (field images at multiples of L) [m].
    n : int
        Grid points per axis (even).

    Returns
    -------
    X : numpy.ndarray
        Positions along the path, the grid's second axis, ``(j - n/2) L / n`` [m].
    Y : numpy.ndarray
        Lateral offsets, the first axis (same values) [m].
    ubar : numpy.ndarray
        Moving-frame field, complex, shape (n, n) (Y first, as :func:`moving_frame_green`);
        the row Y = 0 is not computed (NaN) [m/N].
    """
    profile = _check_profile(profile)
    v = check_speed(speed, profile)
    if min(profile.eta) <= 0:
        raise ValueError("the wavenumber method needs eta > 0 in every layer (the Rayleigh pole is real otherwise)")
    f0 = float(finite("frequency", frequency, minimum=0.0))
    L = positive_scalar("length", length)
    n = int(n)
    if n < 8 or n % 2:
        raise ValueError(f"n must be an even integer >= 8, got {n}")
    dk = 2.0 * np.pi / L
    k = (np.arange(n) - n // 2 + 0.5) * dk  # symmetric, no zero
    kp = k[n // 2:]  # k_y >= 0 half (F even in k_y)
    kr = np.sqrt(k[:, None] ** 2 + kp[None, :] ** 2)
    omega = 2.0 * np.pi * f0 + k * v
    F = _flexibility_rows(kr, omega, profile)
    # static asymptote of each row, f_inf(sgn omega) / sqrt(k^2 + kappa^2): its k_y integral is
    # (1/pi) K_0(sqrt(k_x^2 + kappa^2) |Y|) in closed form, the remainder decays like k^-3
    f_inf = 2.0 * np.pi * _static_asymptote_complex(profile)
    f_row = np.where(omega >= 0, f_inf, np.conj(f_inf))
    kappa = 4.0 * dk
    Rm = F - f_row[:, None] / np.sqrt(kr**2 + kappa**2)
    A = np.concatenate([Rm[:, ::-1], Rm], axis=1)  # full k_y axis, ascending
    x = (np.arange(n) - n // 2) * (L / n)
    ph = np.exp(-1j * np.outer(k, x))  # (n_k, n_x): sum_j A_j e^{-i k_j x_m}, direct DFT
    U = (ph.T @ A @ ph) * (dk * dk) / (4.0 * np.pi**2)
    ya = np.abs(x)
    with np.errstate(divide="ignore", invalid="ignore"):
        K0 = np.where(ya[None, :] > 0, special.k0(np.sqrt(k[:, None] ** 2 + kappa**2) * ya[None, :]), np.nan)
    U += (ph.T * f_row[None, :]) @ K0 * (dk / (2.0 * np.pi**2))
    return x, x.copy(), U.T


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
