"""Terrain roughness: Wong's power-law PSD, the contact-patch filter and band amplitudes.

Eqs (22), (23), (34), (35) of Hildebrand et al. (2008).

Units: spatial frequency Omega in cycle/m and S_xx in m^2/(cycle/m), as in Wong's
terrain table (J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., 2001, Table 4.x:
S(Omega) = C_sp Omega^-N; pasture N = 1.6, C_sp = 3.0e-4). With Omega = f/V
(eq 34) S_YY = S_xx/V is a one-sided PSD per Hz [m^2/Hz] (eq 22).

References
----------
.. [1] J. Y. Wong, Theory of Ground Vehicles, Wiley (p. 381 in the paper's edition).
"""

from __future__ import annotations

import numpy as np

#: Readings of the garbled eq (35) fraction; see ``docs/ERRATA.md`` item 17.
CONTACT_FILTERS = ("none", "a", "b", "c")


def critical_frequency(speed, radius):
    """Contact-patch filter frequency f_crit = V/(2r), eq (35) [Hz]."""
    return np.asarray(speed, float) / (2.0 * np.asarray(radius, float))


def contact_filter_fraction(frequency, f_crit, contact_filter):
    """How far above f_crit the exponent of eq (35) has moved towards n_filtered [-].

    Readings of eq (35): (a) (f - f_crit)/(10 f_crit), (b) f/(10 f_crit),
    (c) (f - f_crit)/(9 f_crit); the exponent is n + fraction (n_filtered - n) for
    f >= f_crit.

    Parameters
    ----------
    frequency : array_like
        Frequency [Hz].
    f_crit : array_like
        Critical frequency V/(2r) [Hz] (:func:`critical_frequency`), broadcast against it.
    contact_filter : {"a", "b", "c"}
        Reading of eq (35).

    Returns
    -------
    numpy.ndarray
        The fraction [-].
    """
    f = frequency
    if contact_filter == "a":
        return (f - f_crit) / (10.0 * f_crit)
    if contact_filter == "b":
        return f / (10.0 * f_crit)
    return (f - f_crit) / (9.0 * f_crit)


def roughness_exponent(frequency, *, n, f_crit, contact_filter="a", n_filtered=5.0):
    """Exponent b(f) of the roughness PSD, eq (35) [-].

    Below f_crit, b = n (paper: 1.6). Above it the printed fraction is garbled;
    the readings (``contact_filter``) are

    - ``"a"``: b = n + (f - f_c)/(10 f_c) (n_f - n) — continuous, n_f at 11 f_c;
    - ``"b"``: b = n + f/(10 f_c) (n_f - n) — the literal glyphs, jumps at f_c;
    - ``"c"``: b = n + (f - f_c)/(9 f_c) (n_f - n) — continuous, n_f at 10 f_c;
    - ``"none"``: b = n everywhere (reading d, "typical pasture").

    As printed, b keeps growing beyond n_f (paper: 5); no cap is applied.
    """
    if contact_filter not in CONTACT_FILTERS:
        raise ValueError(f"contact_filter must be one of {CONTACT_FILTERS}, got {contact_filter!r}")
    f = np.asarray(frequency, float)
    if contact_filter == "none":
        return np.full_like(f, float(n))
    frac = contact_filter_fraction(f, f_crit, contact_filter)
    return np.where(f < f_crit, float(n), n + frac * (n_filtered - n))


def spatial_psd(omega_spatial, *, c_sp, exponent):
    """Spatial roughness PSD S_xx = C_sp Omega^-b, eq (34) [m^2/(cycle/m)].

    ``omega_spatial`` is Omega [cycle/m]; ``exponent`` is b (scalar or array).
    """
    return c_sp * np.asarray(omega_spatial, float) ** (-np.asarray(exponent, float))


def temporal_psd(frequency, *, speed, c_sp, n, radius, contact_filter="a", n_filtered=5.0):
    """Temporal roughness PSD seen by the vehicle, eq (22) [m^2/Hz], one-sided.

    .. math:: S_{YY}(f) = S_{xx}(f/V_{veh}) / V_{veh}
    """
    f = np.asarray(frequency, float)
    b = roughness_exponent(
        f, n=n, f_crit=critical_frequency(speed, radius),
        contact_filter=contact_filter, n_filtered=n_filtered,
    )
    return spatial_psd(f / speed, c_sp=c_sp, exponent=b) / speed


def log_bin_widths(frequency):
    """Bandwidth Delta f of each point of a frequency grid [Hz].

    The band of point i runs between the geometric means with its neighbours (the
    end bands mirror their inner neighbour), so the bands tile the grid's range
    on a log axis. For a log-spaced grid every band has the same relative width.
    """
    f = np.asarray(frequency, float)
    if f.ndim != 1 or f.size < 2 or np.any(np.diff(f) <= 0) or f[0] <= 0:
        raise ValueError("frequency must be a strictly increasing 1-D array of positive values")
    edges = np.sqrt(f[1:] * f[:-1])
    lo = np.concatenate([[f[0] ** 2 / edges[0]], edges])
    hi = np.concatenate([edges, [f[-1] ** 2 / edges[-1]]])
    return hi - lo


def band_amplitude(psd, delta_f):
    """Harmonic amplitude representing a band of a one-sided PSD, eq (23) [m].

    .. math:: Y = \\sqrt{2\\,\\Delta f\\, S_{YY}(f)}

    The paper never states Delta f; vsoil uses the grid's own band widths
    (:func:`log_bin_widths`) and records them in every dataset.
    """
    return np.sqrt(2.0 * np.asarray(delta_f, float) * np.asarray(psd, float))
