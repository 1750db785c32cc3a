"""1/3-octave band spectra at wayside receivers, their maxima over a passage, the dominant velocity frequency.

The base-10 1/3-octave bands of IEC 61260 [1]_ (nominal mid-band frequencies, exact band
edges), the band levels of the displacement and velocity PSDs |G(r, f)|^2 S_FF(f) that the
maps of :mod:`vsoil.ground.wayside_map` integrate, and the frequency of the largest velocity
PSD at a distance (the DIN 4150-3 frequency ranges).

References
----------
.. [1] IEC 61260-1:2014, Electroacoustics - Octave-band and
   fractional-octave-band filters.
"""

from __future__ import annotations

import numpy as np

from vsoil._docstrings import expand_module
from vsoil.checks import positive
from vsoil.ground.lamb import CONTACT_RADIUS, _DOCS, _dimensional, _switch_r0, hybrid_point_load
from vsoil.ground.soil import rayleigh_speed
from vsoil.ground.wayside_map import _g2, _green2, _media, _spectrum_inputs

__all__ = ["IEC_THIRD_OCTAVE_NOMINAL", "band_spectra", "passage_band_maxima", "third_octave_bands"]

#: IEC 61260 nominal 1/3-octave mid-band frequencies of one decade [Hz]; the
#: other decades follow by factors of 10.
IEC_THIRD_OCTAVE_NOMINAL = (1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0)


def third_octave_bands(f_min, f_max):
    r"""List the IEC 61260 base-10 1/3-octave bands fully inside [f_min, f_max].

    Parameters
    ----------
    f_min : float
        Lower limit [Hz].
    f_max : float
        Upper limit [Hz].

    Returns
    -------
    nominal : numpy.ndarray
        Nominal mid-band labels [Hz].
    exact : numpy.ndarray
        Exact mid-band frequencies :math:`f_m = 1000\cdot 10^{n/10}` [Hz].
    lower : numpy.ndarray
        Lower band edges :math:`f_m 10^{-1/20}` [Hz].
    upper : numpy.ndarray
        Upper band edges :math:`f_m 10^{+1/20}` [Hz].
    """
    f_min, f_max = float(positive("f_min", f_min)), float(positive("f_max", f_max))
    n = np.arange(np.floor(10 * np.log10(f_min / 1000.0)) - 1,
                  np.ceil(10 * np.log10(f_max / 1000.0)) + 2)
    fm = 1000.0 * 10.0 ** (n / 10.0)
    lower, upper = fm * 10.0**-0.05, fm * 10.0**0.05
    keep = (lower >= f_min * (1 - 1e-9)) & (upper <= f_max * (1 + 1e-9))
    n, fm, lower, upper = n[keep], fm[keep], lower[keep], upper[keep]
    decade = np.floor(n / 10.0)  # n = 0 is 1000 Hz
    nominal = (np.array(IEC_THIRD_OCTAVE_NOMINAL)[(n - 10 * decade).astype(int)]
               * 10.0 ** (decade + 3))
    return nominal, fm, lower, upper


def band_spectra(receivers, frequency, force_spectrum, *, speed, c_p, c_s, rho, eta=0.0,
                 passage, n_positions=401, min_distance=CONTACT_RADIUS,
                 switch_wavelengths=None):
    r"""Compute the 1/3-octave band rms at named receivers, maximum over the passage.

    Parameters
    ----------
    receivers : dict
        ``name -> (x, y)`` receiver coordinates [m].
    {passage_as_in_map}
    passage : tuple of float
        Start and end x of the passage [m].
    n_positions : int, optional
        Vehicle positions of the passage time series.
    min_distance : float, optional
        Distances below this are clamped to it [m].
    {switch_wavelengths}

    Returns
    -------
    dict
        ``nominal``, ``exact``, ``lower``, ``upper`` band frequencies [Hz], and for
        each receiver name a dict with ``displacement`` [m] and ``velocity``
        [m/s]: per band, the maximum over the passage of the band rms
        :math:`\sqrt{\int_{band}|G|^2 S_{FF} df}` (quasi-static source). The band
        integral interpolates the cumulative trapezoidal integral at the edges.
    """
    frequency, s_ff, eta_f = _spectrum_inputs(frequency, force_spectrum, eta)
    pars, speed, _ = _media(c_p, c_s, rho, speed, switch_wavelengths)
    x_a, x_b = map(float, passage)
    nominal, exact, lower, upper = third_octave_bands(frequency[0], frequency[-1])
    xv = np.linspace(x_a, x_b, int(n_positions))
    out = dict(nominal=nominal, exact=exact, lower=lower, upper=upper)
    for name, (xr, yr) in receivers.items():
        dist = np.maximum(np.hypot(float(xr) - xv, float(yr)), min_distance)
        g2s = _green2(dist, frequency, eta_f, **pars) * s_ff
        out[name] = passage_band_maxima(frequency, g2s, lower, upper)
    return out


def passage_band_maxima(frequency, displacement_psd, lower, upper):
    r"""Compute the band rms of displacement and velocity, maximum over the source positions.

    The band integral :math:`\int_{band} S_u df` (and :math:`\int_{band} (2\pi f)^2 S_u df`)
    interpolates the cumulative trapezoidal integral at the band edges, as
    :func:`band_spectra` does.

    Parameters
    ----------
    frequency : numpy.ndarray
        Strictly increasing frequencies (1-D) [Hz].
    displacement_psd : numpy.ndarray
        One-sided displacement PSD at the receiver, one row per source position,
        shape (n_positions, n_f) [m^2/Hz].
    lower : numpy.ndarray
        Lower band edges [Hz].
    upper : numpy.ndarray
        Upper band edges [Hz].

    Returns
    -------
    dict
        ``displacement`` [m] and ``velocity`` [m/s]: per band, the maximum over the
        positions of the band rms.
    """
    w2 = (2.0 * np.pi * frequency) ** 2
    res = {}
    for key, integrand in (("displacement", displacement_psd), ("velocity", displacement_psd * w2)):
        cum = np.concatenate([np.zeros((integrand.shape[0], 1)), np.cumsum(
            0.5 * (integrand[:, 1:] + integrand[:, :-1]) * np.diff(frequency), axis=1)],
            axis=1)
        edges = np.array([np.interp(np.concatenate([lower, upper]), frequency, c)
                          for c in cum])
        band = edges[:, lower.size:] - edges[:, :lower.size]
        res[key] = np.sqrt(np.maximum(band, 0.0).max(axis=0))
    return res



def dominant_velocity_frequency(frequency, force_psd, distance, *, c_p, c_s, rho, eta, points=160, exact=False):
    r"""Frequency [Hz] of the largest velocity PSD omega^2 |G|^2 S_FF at each distance.

    Evaluated on ``points`` log-spaced frequencies (S_FF interpolated log-log), enough
    to place the peak within a 1/3-octave band for the DIN 4150-3 frequency ranges.

    Parameters
    ----------
    frequency : numpy.ndarray
        Frequencies of ``force_psd``, increasing [Hz].
    force_psd : numpy.ndarray
        One-sided contact-force PSD :term:`S_FF` [N^2/Hz].
    distance : array_like
        Distances from the load [m].
    c_p, c_s : float
        P- and S-wave speeds [m/s].
    rho : float
        Density [kg/m^3].
    eta : float
        Low-strain loss factor of App. C's damping :math:`e^{-\eta k_R r/2}` [-].
    points : int, optional
        Log-spaced frequencies searched.
    exact : bool, optional
        Evaluate :math:`|G|^2` from :func:`vsoil.ground.lamb.hybrid_point_load` (Lamb's integral at every
        (distance, frequency)) instead of the cubic-spline table of :math:`|g|^2` the maps
        use (interpolation error ~1e-6 relative, far below the spacing of the search grid:
        the same maxima, some hundred times faster).

    Returns
    -------
    numpy.ndarray
        Dominant frequency per distance [Hz].
    """
    f_eval = np.geomspace(frequency[0], frequency[-1], points)
    force_psd = np.exp(np.interp(np.log(f_eval), np.log(frequency), np.log(np.maximum(force_psd, 1e-300))))
    frequency = f_eval
    r, f = np.meshgrid(np.asarray(distance, float), frequency, indexing="ij")
    if exact:
        g = hybrid_point_load(r, f, c_p=c_p, c_s=c_s, rho=rho)
        damp = np.exp(-eta * 2 * np.pi * f / rayleigh_speed(c_p, c_s) * r / 2.0) if eta else 1.0
        g2 = np.abs(g * damp) ** 2
    else:
        r, f, r0, nu, mu, _, _ = _dimensional(r, f, c_p, c_s, rho)
        damp2 = np.exp(-eta * 2 * np.pi * f / rayleigh_speed(c_p, c_s) * r) if eta else 1.0
        g2 = _g2(r0, nu, _switch_r0(nu, None)) / (mu * r) ** 2 * damp2
    s_v = (2 * np.pi * f) ** 2 * g2 * force_psd
    return frequency[np.argmax(s_v, axis=1)]


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
