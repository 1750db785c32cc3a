"""Perception of people in buildings, DIN 4150-2 [1]: the KB weighting and the Table 1 guide values.

The KB weighting of the vibration velocity (DIN 45669-1), KB_F(t), KB_Fmax, the takt-maximal
KB_FTm and the assessment value KB_FTr, and the Table 1 guide values A_u, A_o, A_r with the
procedure of its section 6.2. The criteria are for floors inside buildings; against vsoil's
free-field predictions they are a screening indicator only (``docs/assessment.md``).
Velocities [mm/s], frequencies [Hz], times [s]. :mod:`vsoil.assessment` re-exports every name.

References
----------
.. [1] DIN 4150-2:1999-06, Erschuetterungen im Bauwesen - Teil 2: Einwirkungen
   auf Menschen in Gebaeuden (KB weighting, Table 1 guide values).
"""

from __future__ import annotations

import numpy as np

from vsoil.assessment.iso2631_1 import TWO_PI, _frequency
from vsoil.checks import positive_scalar, series


#: Corner frequency of the KB weighting (first-order high pass on velocity) [Hz].
KB_CORNER_FREQUENCY = 5.6
#: Exponential time constant of KB_F(t) (time weighting "F") [s].
KB_TIME_CONSTANT = 0.125
#: Takt (clock interval) of KB_FTm [s] and the assessment periods T_r [s].
KB_TAKT = 30.0
DIN4150_2_ASSESSMENT_PERIOD = {"day": 16.0 * 3600.0, "night": 8.0 * 3600.0}
#: KB_FTi at or below this value count as zero in KB_FTm [-].
KB_FTM_THRESHOLD = 0.1

#: DIN 4150-2 Table 1 guide values (A_u, A_o, A_r) [-] by area and time of day.
DIN4150_2_TABLE1 = {
    "industrial": {"day": (0.4, 6.0, 0.2), "night": (0.3, 0.6, 0.15)},
    "commercial": {"day": (0.3, 6.0, 0.15), "night": (0.2, 0.4, 0.1)},
    "mixed": {"day": (0.2, 5.0, 0.1), "night": (0.15, 0.3, 0.07)},
    "residential": {"day": (0.15, 3.0, 0.07), "night": (0.1, 0.2, 0.05)},
    "sensitive": {"day": (0.1, 3.0, 0.05), "night": (0.1, 0.15, 0.05)},
}


def kb_weighting(frequency):
    """Compute the complex response of the KB weighting of DIN 4150-2 / DIN 45669-1.

    H(s) = s / (s + 2 pi f0), f0 = 5.6 Hz, so |H| = 1 / sqrt(1 + (f0/f)^2).
    Applied to the vibration *velocity*.

    Parameters
    ----------
    frequency : array_like
        Frequency, >= 0 [Hz].

    Returns
    -------
    numpy.ndarray
        H(j 2 pi f), complex [-].
    """
    f = _frequency(frequency)
    s = 1j * TWO_PI * f
    return s / (s + TWO_PI * KB_CORNER_FREQUENCY)


def kb_f(velocity, fs):
    r"""Compute KB_F(t), the KB-weighted velocity with exponential r.m.s. time weighting.

    .. math:: KB_F(t) = \left[\frac{1}{\tau}\int_0^t e^{-(t-\xi)/\tau} KB^2(\xi)\,d\xi\right]^{1/2},
              \quad \tau = 0.125\ \mathrm{s}

    The KB high pass is applied by the bilinear transform with the corner
    pre-warped; the exponential average is the exact discrete one-pole
    recursion of the integral (start from rest).

    Parameters
    ----------
    velocity : array_like
        Unweighted velocity v(t), 1-D [mm/s].
    fs : float
        Sampling rate, > 2 x 5.6 Hz (in practice >= 200 Hz for the 1-80 Hz
        range of DIN 4150-2) [Hz].

    Returns
    -------
    numpy.ndarray
        KB_F(t); DIN 4150-2 uses the number without unit [mm/s].
    """
    v = series("velocity", velocity)
    fs = positive_scalar("sampling rate fs", fs)
    if fs <= 2.0 * KB_CORNER_FREQUENCY:
        raise ValueError(f"fs must exceed {2 * KB_CORNER_FREQUENCY:g} Hz, got {fs:g}")
    from scipy import signal

    w0 = TWO_PI * fs / np.pi * np.tan(np.pi * KB_CORNER_FREQUENCY / fs)
    b, a = signal.bilinear([1.0, 0.0], [1.0, w0], fs=fs)
    kb = signal.lfilter(b, a, v)
    alpha = np.exp(-1.0 / (KB_TIME_CONSTANT * fs))
    # y[n] = alpha y[n-1] + (1 - alpha) kb^2[n]: unit DC gain, i.e. the
    # normalised 1/tau integral above sampled exactly for piecewise-constant kb^2
    ms = signal.lfilter([1.0 - alpha], [1.0, -alpha], kb**2)
    return np.sqrt(np.maximum(ms, 0.0))


def kb_fmax(velocity, fs):
    """Compute the maximum weighted vibration severity KB_Fmax = max KB_F(t).

    Parameters
    ----------
    velocity : array_like
        Unweighted velocity v(t) [mm/s].
    fs : float
        Sampling rate [Hz].

    Returns
    -------
    float
        KB_Fmax, the number of mm/s without unit [-].
    """
    return float(np.max(kb_f(velocity, fs)))


def kb_ftm(kb_f_history, fs, takt=KB_TAKT):
    """Compute the takt-maximal effective value KB_FTm, DIN 4150-2 eq (3).

    KB_FTm = sqrt(mean(KB_FTi^2)) over the N complete 30 s takts of the
    record, with KB_FTi the maximum of KB_F(t) in takt i and KB_FTi <= 0.1
    set to zero.

    Parameters
    ----------
    kb_f_history : array_like
        KB_F(t) from :func:`kb_f` [-].
    fs : float
        Sampling rate [Hz].
    takt : float, optional
        Takt length (30 s in DIN 4150-2) [s].

    Returns
    -------
    float
        KB_FTm [-].
    """
    x = series("kb_f_history", kb_f_history)
    fs = positive_scalar("sampling rate fs", fs)
    m = int(round(float(takt) * fs))
    if m < 1 or m > x.size:
        raise ValueError(f"record must contain at least one full takt of {takt!r} s")
    n = x.size // m
    maxima = x[: n * m].reshape(n, m).max(axis=1)
    maxima = np.where(maxima <= KB_FTM_THRESHOLD, 0.0, maxima)
    return float(np.sqrt(np.mean(maxima**2)))


def kb_ftr(kb_ftm_value, exposure_time, time_of_day="day"):
    """Compute the assessment vibration severity KB_FTr = KB_FTm sqrt(T_e / T_r), eq (4a).

    Without the rest-time surcharge of eq (5).

    Parameters
    ----------
    kb_ftm_value : float
        KB_FTm [-].
    exposure_time : float
        Exposure time T_e within the assessment period [s].
    time_of_day : {"day", "night"}, optional
        T_r = 16 h by day, 8 h by night.

    Returns
    -------
    float
        KB_FTr [-].
    """
    if time_of_day not in DIN4150_2_ASSESSMENT_PERIOD:
        raise ValueError(f"time_of_day must be 'day' or 'night', got {time_of_day!r}")
    tr = DIN4150_2_ASSESSMENT_PERIOD[time_of_day]
    k, te = float(kb_ftm_value), float(exposure_time)
    if not (np.isfinite(k) and k >= 0):
        raise ValueError(f"kb_ftm must be finite and non-negative, got {kb_ftm_value!r}")
    if not (np.isfinite(te) and 0 <= te <= tr):
        raise ValueError(f"exposure_time must lie in [0, {tr:g}] s, got {exposure_time!r}")
    return k * np.sqrt(te / tr)


def din4150_2_guide_values(area="residential", time_of_day="day"):
    """Return the DIN 4150-2 Table 1 guide values (A_u, A_o, A_r).

    Parameters
    ----------
    area : {"industrial", "commercial", "mixed", "residential", "sensitive"}, optional
        Rows 1-5 of Table 1 (industrial areas; commercial areas; core/village/
        mixed areas; general and pure residential areas; special areas such as
        hospitals).
    time_of_day : {"day", "night"}, optional
        Day 06-22 h, night 22-06 h.

    Returns
    -------
    tuple of float
        ``(A_u, A_o, A_r)`` [-].
    """
    if area not in DIN4150_2_TABLE1:
        raise ValueError(f"unknown area {area!r}; use one of {sorted(DIN4150_2_TABLE1)}")
    if time_of_day not in ("day", "night"):
        raise ValueError(f"time_of_day must be 'day' or 'night', got {time_of_day!r}")
    return DIN4150_2_TABLE1[area][time_of_day]


def din4150_2_check(kb_fmax_value, area="residential", time_of_day="day", kb_ftr_value=None):
    """Judge KB_Fmax (and KB_FTr) against DIN 4150-2 Table 1, procedure of 6.2.

    KB_Fmax <= A_u: met. KB_Fmax > A_o: not met. In between the requirement is
    met if KB_FTr <= A_r; without ``kb_ftr_value`` the verdict is ``None``
    (undetermined). Source-specific rules of 6.5 (rare events, railways,
    construction sites) and the 15 % measurement allowance are not applied.

    Parameters
    ----------
    kb_fmax_value : float
        KB_Fmax [-].
    area : {"industrial", "commercial", "mixed", "residential", "sensitive"}, optional
        Row of Table 1, see :func:`din4150_2_guide_values`.
    time_of_day : {"day", "night"}, optional
        Assessment period.
    kb_ftr_value : float, optional
        KB_FTr [-]; needed when A_u < KB_Fmax <= A_o.

    Returns
    -------
    dict
        ``{"A_u", "A_o", "A_r", "kb_fmax", "kb_ftr", "complies", "criterion"}``.
    """
    a_u, a_o, a_r = din4150_2_guide_values(area, time_of_day)
    k = float(kb_fmax_value)
    if not (np.isfinite(k) and k >= 0):
        raise ValueError(f"kb_fmax must be finite and non-negative, got {kb_fmax_value!r}")
    out = {"A_u": a_u, "A_o": a_o, "A_r": a_r, "kb_fmax": k, "kb_ftr": kb_ftr_value}
    if k <= a_u:
        out.update(complies=True, criterion="A_u")
    elif k > a_o:
        out.update(complies=False, criterion="A_o")
    elif kb_ftr_value is None:
        out.update(complies=None, criterion="A_r (KB_FTr needed)")
    else:
        r = float(kb_ftr_value)
        if not (np.isfinite(r) and r >= 0):
            raise ValueError(f"kb_ftr must be finite and non-negative, got {kb_ftr_value!r}")
        out.update(complies=bool(r <= a_r), criterion="A_r")
    return out
