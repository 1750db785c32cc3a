"""The roughness under each wheel of a machine: two coherent tracks, a contact filter per patch.

A wheel at x_w meets the track a time x_w/V before the
centre of gravity: Y_w = Y e^{+i omega x_w/V} on the same track. The second
track (y < 0) is partially coherent with the first [2]_: with the coherency gamma(f)
(real, :func:`isotropic_coherence`), the right-track roughness is
gamma Y_L + sqrt(1 - gamma^2) Y_ind, so the input is a sum of two uncorrelated
components (index ``component`` of the results) whose cross-spectral matrix is
S_YY e^{i omega (x_i - x_j)/V} on one track and gamma S_YY e^{i omega (x_i - x_j)/V}
across tracks. PSDs add over the components.

A wheel whose contact patch differs from the reference patch sees the same track through its
own contact filter (eq 35 of Hildebrand et al. [1]_): its amplitude is scaled by
sqrt(S_YY(r_w)/S_YY(r_ref)) (:func:`contact_filter_gain`). The solve that takes these inputs
is :mod:`vsoil.vehicle.machine_solve`; :mod:`vsoil.vehicle.machine` re-exports every name.

References
----------
.. [1] R. Hildebrand, E. Keskinen, J. A. Romero Navarrete, J. Terramechanics 45
   (2008) 121-136.
.. [2] C. J. Dodds, J. D. Robson, "The description of road surface roughness",
   J. Sound Vib. 31 (1973) 175-183 (isotropic surface; cross-spectrum of two
   parallel tracks).
"""

from __future__ import annotations

import numpy as np
from scipy import integrate, special

from vsoil.interaction import linear
from vsoil.checks import finite, nonnegative, positive_scalar


def isotropic_coherence(wavenumber, track_width, exponent):
    r"""Compute the coherency of two parallel tracks of an isotropic rough surface.

    For an isotropic surface whose along-track PSD is S(Omega) = C Omega^{-w}
    (Dodds & Robson 1973), the two-dimensional spectrum is proportional to
    |k|^{-(w+1)} and the cross-spectrum of two tracks a distance B apart, divided
    by S, is real:

    .. math::
       \gamma(\Omega) = \frac{2^{1-\nu}}{\Gamma(\nu)}\,x^{\nu} K_{\nu}(x),
       \qquad x = 2\pi\Omega B,\ \nu = w/2 ,

    (from int_0^inf cos(b eta) (eta^2+Omega^2)^{-nu-1/2} d eta =
    sqrt(pi)/Gamma(nu+1/2) (b/(2 Omega))^nu K_nu(b Omega)); gamma -> 1 as x -> 0 and
    for w = 2, gamma = x K_1(x). The squared coherence is gamma^2.

    Parameters
    ----------
    wavenumber : array_like
        Spatial frequency Omega >= 0 [cycle/m].
    track_width : float
        Distance B between the two tracks, > 0 [m].
    exponent : float
        Exponent w of the along-track PSD (paper: 1.6), > 0 [-].

    Returns
    -------
    numpy.ndarray
        Coherency gamma(Omega), in [0, 1] [-].
    """
    om = nonnegative("wavenumber", wavenumber)
    B = positive_scalar("track_width", track_width)
    nu = 0.5 * positive_scalar("exponent", exponent)
    x = 2.0 * np.pi * om * B
    out = np.ones(x.shape)
    nz = x > 0
    xx = x[nz]
    with np.errstate(under="ignore"):
        out[nz] = 2.0 ** (1.0 - nu) / special.gamma(nu) * xx**nu * special.kv(nu, xx)
    return out


def isotropic_coherence_quadrature(wavenumber, track_width, exponent):
    """Compute the isotropic two-track coherency by numerical integration over the lateral wavenumber.

    gamma = int S2 cos(2 pi eta B) d eta / int S2 d eta with S2 = (Omega^2 + eta^2)^{-(w+1)/2}
    (scipy.integrate.quad, QAWF for the cosine integral): an independent check of
    :func:`isotropic_coherence`.

    Parameters
    ----------
    wavenumber : float
        Spatial frequency Omega > 0 [cycle/m].
    track_width : float
        Track distance B > 0 [m].
    exponent : float
        Exponent w of the along-track PSD [-].

    Returns
    -------
    float
        Coherency [-].
    """
    om = positive_scalar("wavenumber", wavenumber)
    B = positive_scalar("track_width", track_width)
    p = 0.5 * (positive_scalar("exponent", exponent) + 1.0)

    def s2(eta):
        return (om * om + eta * eta) ** (-p)

    num = integrate.quad(s2, 0.0, np.inf, weight="cos", wvar=2.0 * np.pi * B)[0]
    den = integrate.quad(s2, 0.0, np.inf)[0]
    return num / den


def contact_filter_gain(frequency, *, radii, reference_radius, speed, roughness_params):
    """Amplitude gain of each wheel's contact filter against the reference radius's (eq 35).

    The roughness input of a wheel of patch radius r_w is that of the reference patch scaled
    by sqrt(S_YY(r_w) / S_YY(r_ref)), with S_YY of :func:`vsoil.interaction.linear.input_spectrum`
    (the same track seen through another contact filter).

    Parameters
    ----------
    frequency : array_like
        Frequencies f, > 0 [Hz].
    radii : array_like
        Contact radii of the wheels [m].
    reference_radius : float
        Radius r_ref of the reference input spectrum [m].
    speed : float
        Vehicle speed :term:`V` [m/s].
    roughness_params : mapping
        The roughness block (:func:`vsoil.interaction.linear.input_spectrum`).

    Returns
    -------
    numpy.ndarray
        Gain per wheel and frequency, shape (wheels, frequencies) [-]; 1 where r_w = r_ref
        and where S_YY(r_ref) underflows to 0 (there the input itself is 0).
    """
    f = np.asarray(frequency, float)
    ref = linear.input_spectrum(f, speed=speed, radius=float(reference_radius), roughness_params=roughness_params).S_YY
    gain = np.ones((len(radii), f.size))
    for w, rw in enumerate(radii):
        if rw != reference_radius:
            S_w = linear.input_spectrum(f, speed=speed, radius=float(rw), roughness_params=roughness_params).S_YY
            # where the reference PSD underflows to 0 (slow speeds near 1 kHz) the input is 0 whatever the
            # gain: 1 there, not 0/0
            gain[w] = np.sqrt(np.divide(S_w, ref, out=np.ones_like(S_w), where=ref > 0))
    return gain


def wheel_inputs(frequency, *, positions, speed, coherence=None):
    """Compute the roughness at each wheel per unit roughness at the centre of gravity.

    Component 0 is the first (left, y >= 0) track: e^{+i omega x_w/V} on it and
    gamma e^{+i omega x_w/V} on the right track; component 1 (only if some wheel is
    on the right track and a coherence is given) is the part of the right track incoherent with the left,
    sqrt(1 - gamma^2) e^{+i omega x_w/V}. The input cross-spectral matrix is
    S_YY sum_c E_c E_c^H.

    Parameters
    ----------
    frequency : array_like
        Frequency grid f [Hz].
    positions : array_like
        Wheel positions (x, y), shape (N, 2) [m].
    speed : float
        Speed :term:`V` > 0 [m/s].
    coherence : array_like or callable, optional
        Coherency gamma(f) of the two tracks on ``frequency`` (or a callable of f);
        None (default): identical tracks, one component [-].

    Returns
    -------
    numpy.ndarray
        Shape (n_components, N, n_f), complex [-].
    """
    f = np.asarray(frequency, float)
    pos = finite("positions", positions)
    V = positive_scalar("speed", speed)
    omega = 2.0 * np.pi * f
    phase = np.exp(1j * np.outer(pos[:, 0], omega) / V)
    right = pos[:, 1] < 0
    if coherence is None or not np.any(right):
        return phase[None]
    if callable(coherence):
        g = np.broadcast_to(np.asarray(coherence(f), float), f.shape)
    else:
        g = np.broadcast_to(np.asarray(coherence, float), f.shape)
    if not np.all(np.isfinite(g)) or np.any(g < 0) or np.any(g > 1):
        raise ValueError("coherence must lie in [0, 1]")
    E = np.zeros((2,) + phase.shape, complex)
    E[0] = np.where(right[:, None], g[None, :] * phase, phase)
    E[1] = np.where(right[:, None], np.sqrt(1.0 - g * g)[None, :] * phase, 0.0)
    return E
