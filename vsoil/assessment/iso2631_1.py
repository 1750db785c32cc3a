"""Whole-body vibration of a seat or body, ISO 2631-1:1997 [1]: W_k, a_w, MTVV, VDV and comfort.

The vertical (z) axis: the frequency weighting W_k as the analog filter of Annex A
(parameters as tabulated in ISO 8041 [3]), its digital implementation by the bilinear
transform (the approach of Rimell & Mansfield [2]), the weighted r.m.s. a_w, running
r.m.s. / MTVV, crest factor, VDV, a_w from a one-sided acceleration PSD, the limits of the
basic method, and the comfort scale of Annex C. :mod:`vsoil.assessment` re-exports every name.

Units: accelerations [m/s^2], frequencies [Hz], times [s], sampling rates [Hz]. Pure
numpy/scipy.

References
----------
.. [1] ISO 2631-1:1997, Mechanical vibration and shock - Evaluation of human
   exposure to whole-body vibration - Part 1: General requirements
   (Annex A: weighting filters; Table 3: W_k at 1/3-octave frequencies;
   Annex C: comfort reactions).
.. [2] A. N. Rimell, N. J. Mansfield, "Design of digital filters for frequency
   weightings required for risk assessments of workers exposed to vibration",
   Industrial Health 45 (2007) 512-519.
.. [3] ISO 8041:2005, Human response to vibration - Measuring instrumentation
   (table of weighting-filter parameters, reproduced in the Larson Davis
   HVM200 reference manual, Table 3.1; W_m: f1 = 10^-0.1 Hz, f2 = 100 Hz,
   f3 = f4 = 1/(0.028 x 2 pi) Hz, Q4 = 0.5, no upward step, K = 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vsoil._docstrings import expand_module, library
from vsoil.checks import nonnegative, positive_scalar, series

#: Docstring entries shared by the ride measures.
_DOCS = library(r"""
.. aw_fs
weighted_acceleration : array_like
    Weighted acceleration a_w(t) [m/s^2].
fs : float
    Sampling rate [Hz].
""")

TWO_PI = 2.0 * np.pi


#: Parameters of the W_k weighting filter, ISO 2631-1 Annex A [1] / ISO 8041 [3].
#: Band limiting: 2nd-order Butterworth high pass f1 and low pass f2 (Q1 = Q2 =
#: 1/sqrt(2)); acceleration-velocity transition f3, f4, Q4; upward step f5, Q5,
#: f6, Q6; gain K.  Note f6 = 3.35 Hz (not 2.37 Hz): f5 != f6 is what makes the
#: "upward step" a step, from (f5/f6)^2 ~ 0.5 below ~2 Hz to 1 above ~5 Hz.
WK_PARAMETERS = {
    "f1": 0.4, "Q1": 1.0 / np.sqrt(2.0),
    "f2": 100.0, "Q2": 1.0 / np.sqrt(2.0),
    "f3": 12.5, "f4": 12.5, "Q4": 0.63,
    "f5": 2.37, "Q5": 0.91, "f6": 3.35, "Q6": 0.91,
    "K": 1.0,
}

#: ISO 2631-1:1997 Table 3, W_k x 1000 at the nominal 1/3-octave frequencies
#: 0.5-80 Hz (band-limited 0.4/100 Hz), as (nominal frequency [Hz], value).
#: Transcribed from public copies; see docs/assessment.md for the sources and
#: the check against the analog filter (agreement within 1 unit).
ISO2631_TABLE3_WK = (
    (0.5, 418), (0.63, 459), (0.8, 477), (1.0, 482), (1.25, 484), (1.6, 494),
    (2.0, 531), (2.5, 631), (3.15, 804), (4.0, 967), (5.0, 1039), (6.3, 1054),
    (8.0, 1036), (10.0, 988), (12.5, 902), (16.0, 768), (20.0, 636),
    (25.0, 513), (31.5, 405), (40.0, 314), (50.0, 246), (63.0, 186), (80.0, 132),
)

#: ISO 2631-1 Annex C comfort reactions (public transport), ranges of the
#: overall weighted acceleration a_w [m/s^2] (lower bound inclusive, upper
#: exclusive). The ranges overlap by design.
ISO2631_COMFORT_SCALE = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, np.inf, "extremely uncomfortable"),
)

#: ISO 2631-1 6.2.1 / 6.3.3 limits of the basic (r.m.s.) method: crest factor,
#: MTVV/a_w and VDV/(a_w T^(1/4)).
CREST_FACTOR_LIMIT = 9.0
MTVV_RATIO_LIMIT = 1.5
VDV_RATIO_LIMIT = 1.75


def _frequency(frequency, name="frequency"):
    f = nonnegative(name, frequency)
    if f.size == 0:
        raise ValueError(f"{name} is empty")
    return f


def _wk_sections_analog():
    """The four analog sections of W_k as (b, a) polynomials in s [rad/s]."""
    p = WK_PARAMETERS
    w1, w2, w3, w4, w5, w6 = (TWO_PI * p[k] for k in ("f1", "f2", "f3", "f4", "f5", "f6"))
    high = ([1.0, 0.0, 0.0], [1.0, w1 / p["Q1"], w1**2])
    low = ([w2**2], [1.0, w2 / p["Q2"], w2**2])
    # (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2), written monic in s
    transition = ([w4**2 / w3, w4**2], [1.0, w4 / p["Q4"], w4**2])
    step = ([p["K"], p["K"] * w5 / p["Q5"], p["K"] * w5**2], [1.0, w6 / p["Q6"], w6**2])
    return [high, low, transition, step]


def wk_weighting(frequency):
    r"""Compute the complex frequency response of the ISO 2631-1 W_k weighting.

    H(s) = H_h H_l H_t H_s evaluated at s = j 2 pi f with the parameters
    :data:`WK_PARAMETERS` ([1] Annex A, [3]):

    .. math::
        H_h = \frac{s^2}{s^2 + \omega_1 s/Q_1 + \omega_1^2},\;
        H_l = \frac{\omega_2^2}{s^2 + \omega_2 s/Q_2 + \omega_2^2},\;
        H_t = \frac{1 + s/\omega_3}{1 + s/(Q_4\omega_4) + s^2/\omega_4^2},\;
        H_s = K\frac{s^2 + \omega_5 s/Q_5 + \omega_5^2}{s^2 + \omega_6 s/Q_6 + \omega_6^2}

    Parameters
    ----------
    frequency : array_like
        Frequency, finite and >= 0 [Hz].

    Returns
    -------
    numpy.ndarray
        W_k(f), complex; ``abs()`` gives the weighting factor of [1] Table 3 [-].
    """
    f = _frequency(frequency)
    s = 1j * TWO_PI * f
    h = np.ones_like(s)
    for b, a in _wk_sections_analog():
        h = h * np.polyval(b, s) / np.polyval(a, s)
    return h


def wk_sos(fs):
    """Design the digital W_k filter by the bilinear transform, as second-order sections.

    Each analog section is mapped with the bilinear transform (as in [2])
    after pre-warping its own characteristic frequencies f_i to
    f_i' = fs/pi tan(pi f_i / fs) (this module's choice). Measured magnitude
    error: 0.09 % at 16 Hz and 5.7 % at 80 Hz for fs = 500 Hz; 0.02 % and
    1.4 % for fs = 1000 Hz (table in docs/assessment.md).

    Parameters
    ----------
    fs : float
        Sampling rate; must exceed 2 f2 = 200 Hz so that the 100 Hz band
        limit lies below the Nyquist frequency (use ``method="fft"`` in
        :func:`wk_filter` for slower rates) [Hz].

    Returns
    -------
    numpy.ndarray
        Second-order sections, shape (4, 6), for :func:`scipy.signal.sosfilt`
        [filter coefficients, -].
    """
    fs = positive_scalar("sampling rate fs", fs)
    p = WK_PARAMETERS
    if fs <= 2.0 * p["f2"]:
        raise ValueError(
            f"wk_sos needs fs > {2 * p['f2']:g} Hz (Nyquist above the {p['f2']:g} Hz band "
            f"limit), got {fs:g} Hz; use wk_filter(..., method='fft') instead"
        )

    def warp(fc):
        return fs / np.pi * np.tan(np.pi * fc / fs)

    w1, w2, w3, w4, w5, w6 = (TWO_PI * warp(p[k]) for k in ("f1", "f2", "f3", "f4", "f5", "f6"))
    analog = [
        ([1.0, 0.0, 0.0], [1.0, w1 / p["Q1"], w1**2]),
        ([w2**2], [1.0, w2 / p["Q2"], w2**2]),
        ([w4**2 / w3, w4**2], [1.0, w4 / p["Q4"], w4**2]),
        ([p["K"], p["K"] * w5 / p["Q5"], p["K"] * w5**2], [1.0, w6 / p["Q6"], w6**2]),
    ]
    from scipy import signal  # lazily: ~0.5 s CPU of imports the wayside stage has no use for

    sos = []
    for b, a in analog:
        bz, az = signal.bilinear(b, a, fs=fs)
        bz = np.concatenate([np.zeros(3 - len(bz)), bz]) if len(bz) < 3 else bz
        sos.append(np.concatenate([bz / az[0], az / az[0]]))
    return np.array(sos)


def wk_filter(acceleration, fs, method="iir"):
    """Weight an acceleration time history with W_k, giving a_w(t).

    Parameters
    ----------
    acceleration : array_like
        Unweighted vertical acceleration a(t), uniformly sampled, 1-D [m/s^2].
    fs : float
        Sampling rate [Hz].
    method : {"iir", "fft"}, optional
        ``"iir"``: causal recursive filter from :func:`wk_sos` (what an ISO 8041
        instrument does; the filter starts from rest, so the first few seconds
        carry the start-up transient of the 0.4 Hz high pass).
        ``"fft"``: multiplication of the DFT by :func:`wk_weighting` at the bin
        frequencies; exact at every bin but circular - it treats the record as
        one period of a periodic signal (no start-up transient, wrap-around
        instead). Any fs > 0.

    Returns
    -------
    numpy.ndarray
        Weighted acceleration a_w(t), same length as ``acceleration`` [m/s^2].
    """
    x = series("acceleration", acceleration)
    fs = positive_scalar("sampling rate fs", fs)
    if method == "iir":
        from scipy import signal

        return signal.sosfilt(wk_sos(fs), x)
    if method == "fft":
        n = x.size
        spectrum = np.fft.rfft(x)
        h = wk_weighting(np.fft.rfftfreq(n, d=1.0 / fs))
        if n % 2 == 0:
            h[-1] = h[-1].real  # the Nyquist bin of a real signal must stay real
        return np.fft.irfft(spectrum * h, n=n)
    raise ValueError(f"method must be 'iir' or 'fft', got {method!r}")


def rms(x):
    """Compute the root mean square of a sampled history.

    Parameters
    ----------
    x : array_like
        Samples [any unit].

    Returns
    -------
    float
        RMS value [unit of x].
    """
    x = series("signal", x)
    return float(np.sqrt(np.mean(x**2)))


def weighted_rms(acceleration, fs, method="iir", discard=0.0):
    """Compute the frequency-weighted r.m.s. acceleration a_w, ISO 2631-1 eq (1).

    Parameters
    ----------
    acceleration : array_like
        Unweighted vertical acceleration [m/s^2].
    fs : float
        Sampling rate [Hz].
    method : {"iir", "fft"}, optional
        See :func:`wk_filter`.
    discard : float, optional
        Initial duration left out of the average (e.g. the IIR start-up
        transient, ~10 s for the 0.4 Hz high pass to settle to 1e-7) [s].

    Returns
    -------
    float
        Weighted r.m.s. acceleration :term:`a_w` [m/s^2].
    """
    aw = wk_filter(acceleration, fs, method=method)
    start = int(round(float(discard) * float(fs)))
    if discard < 0 or start >= aw.size:
        raise ValueError(f"discard must be >= 0 and shorter than the record, got {discard!r} s")
    return rms(aw[start:])


def running_rms(weighted_acceleration, fs, tau=1.0):
    r"""Compute the running r.m.s. with linear integration over tau, ISO 2631-1 eq (2).

    .. math:: a_w(t_0) = \left[\frac{1}{\tau}\int_{t_0-\tau}^{t_0} a_w^2(t)\,dt\right]^{1/2}

    Parameters
    ----------
    weighted_acceleration : array_like
        Weighted acceleration a_w(t) (already W_k weighted) [m/s^2].
    fs : float
        Sampling rate [Hz].
    tau : float, optional
        Integration time; ISO 2631-1 recommends 1 s [s].

    Returns
    -------
    numpy.ndarray
        Running r.m.s. a_w(t0) for every t0 with a full window behind it (length
        N - M + 1, M = round(tau fs) samples) [m/s^2].
    """
    x = series("weighted_acceleration", weighted_acceleration)
    fs = positive_scalar("sampling rate fs", fs)
    tau = float(tau)
    m = int(round(tau * fs))
    if not np.isfinite(tau) or tau <= 0 or m < 1:
        raise ValueError(f"tau must be positive and at least one sample, got {tau!r} s")
    if m > x.size:
        raise ValueError(f"record ({x.size / fs:g} s) is shorter than tau = {tau:g} s")
    c = np.concatenate([[0.0], np.cumsum(x**2)])
    ms = (c[m:] - c[:-m]) / m
    return np.sqrt(np.maximum(ms, 0.0))


def mtvv(weighted_acceleration, fs, tau=1.0):
    """Compute the maximum transient vibration value, ISO 2631-1 eq (3).

    The maximum of :func:`running_rms` with integration time ``tau`` (1 s).

    Parameters
    ----------
    {aw_fs}
    tau : float, optional
        Integration time [s].

    Returns
    -------
    float
        MTVV [m/s^2].
    """
    return float(np.max(running_rms(weighted_acceleration, fs, tau)))


def crest_factor(weighted_acceleration):
    """Compute the crest factor max|a_w(t)| / a_w, ISO 2631-1 6.2.1.

    Parameters
    ----------
    weighted_acceleration : array_like
        Weighted acceleration a_w(t) [m/s^2].

    Returns
    -------
    float
        Crest factor [-].
    """
    x = series("weighted_acceleration", weighted_acceleration)
    r = rms(x)
    if r == 0.0:
        raise ValueError("crest factor of an all-zero signal is undefined")
    return float(np.max(np.abs(x)) / r)


def vdv(weighted_acceleration, fs):
    r"""Compute the fourth-power vibration dose value, ISO 2631-1 eq (5).

    .. math:: VDV = \left[\int_0^T a_w^4(t)\,dt\right]^{1/4}

    evaluated as (sum a_w^4 / fs)^(1/4) (rectangle rule over the samples).

    Parameters
    ----------
    {aw_fs}

    Returns
    -------
    float
        Vibration dose value :term:`VDV` [m s^-1.75].
    """
    x = series("weighted_acceleration", weighted_acceleration)
    fs = positive_scalar("sampling rate fs", fs)
    return float((np.sum(x**4) / fs) ** 0.25)


def weighted_rms_from_psd(frequency, psd):
    r"""Compute a_w from a one-sided acceleration PSD.

    .. math:: a_w = \left[\int |W_k(f)|^2 S_{aa}(f)\,df\right]^{1/2}

    integrated with the trapezoid rule on the given grid. The grid should
    cover the band where |W_k|^2 S_aa matters (for ride: ~0.3 to ~150 Hz);
    nothing is extrapolated.

    Parameters
    ----------
    frequency : array_like
        Strictly increasing frequencies, >= 0 [Hz].
    psd : array_like
        One-sided acceleration PSD S_aa(f), >= 0, same shape [(m/s^2)^2/Hz].

    Returns
    -------
    float
        Weighted r.m.s. acceleration :term:`a_w` [m/s^2].
    """
    f = _frequency(frequency)
    s = np.asarray(psd, dtype=float)
    if f.ndim != 1 or s.shape != f.shape:
        raise ValueError(f"frequency and psd must be 1-D of equal length, got {f.shape}, {s.shape}")
    if f.size < 2 or np.any(np.diff(f) <= 0):
        raise ValueError("frequency must be strictly increasing with at least 2 points")
    if not np.all(np.isfinite(s)) or np.any(s < 0):
        raise ValueError("psd must be finite and non-negative")
    return float(np.sqrt(np.trapezoid(np.abs(wk_weighting(f)) ** 2 * s, f)))


def acceleration_psd(frequency, displacement_psd):
    """Convert a displacement PSD to an acceleration PSD, S_aa = (2 pi f)^4 S_zz.

    For vsoil's frequency-domain results, e.g. the sprung-mass displacement
    PSD ``|Y_sprung|^2 / (2 delta_f)`` [m^2/Hz] of :mod:`vsoil.interaction.linear`.

    Parameters
    ----------
    frequency : array_like
        Frequency [Hz].
    displacement_psd : array_like
        One-sided displacement PSD [m^2/Hz].

    Returns
    -------
    numpy.ndarray
        One-sided acceleration PSD [(m/s^2)^2/Hz].
    """
    f = _frequency(frequency)
    s = np.asarray(displacement_psd, dtype=float)
    if s.shape != f.shape:
        raise ValueError("frequency and displacement_psd must have the same shape")
    if not np.all(np.isfinite(s)) or np.any(s < 0):
        raise ValueError("displacement_psd must be finite and non-negative")
    return (TWO_PI * f) ** 4 * s


def comfort_reaction(a_w):
    """Return the comfort reaction(s) of ISO 2631-1 Annex C for an overall a_w.

    The standard's ranges overlap, so a value can carry two labels; all of
    them are returned, mildest first (e.g. 0.55 m/s^2 -> ("a little
    uncomfortable", "fairly uncomfortable")). Ranges are taken lower bound
    inclusive, upper bound exclusive.

    Parameters
    ----------
    a_w : float
        Overall weighted r.m.s. acceleration :term:`a_w`, finite and >= 0 [m/s^2].

    Returns
    -------
    tuple of str
        The comfort labels, mildest first.
    """
    a = float(a_w)
    if not np.isfinite(a) or a < 0:
        raise ValueError(f"a_w must be finite and non-negative [m/s^2], got {a_w!r}")
    return tuple(label for lo, hi, label in ISO2631_COMFORT_SCALE if lo <= a < hi)


@dataclass(frozen=True)
class RideAssessment:
    """ISO 2631-1 ride values of one vertical acceleration record.

    Parameters
    ----------
    a_w : float
        Weighted r.m.s. acceleration :term:`a_w` [m/s^2].
    mtvv : float
        Maximum transient vibration value, tau = 1 s [m/s^2].
    vdv : float
        Vibration dose value :term:`VDV` [m s^-1.75].
    crest_factor : float
        Crest factor max|a_w(t)| / a_w [-].
    duration : float
        Evaluated duration T [s].
    mtvv_ratio : float
        MTVV / a_w [-].
    vdv_ratio : float
        VDV / (a_w T^(1/4)) [-].
    comfort : tuple
        Labels of :func:`comfort_reaction`.
    basic_method_sufficient : bool
        Crest factor <= 9 and both ratios below their limits.
    """

    a_w: float            #: weighted r.m.s. acceleration [m/s^2]
    mtvv: float           #: maximum transient vibration value, tau = 1 s [m/s^2]
    vdv: float            #: vibration dose value [m s^-1.75]
    crest_factor: float   #: max|a_w(t)| / a_w [-]
    duration: float       #: evaluated duration T [s]
    mtvv_ratio: float     #: MTVV / a_w [-]
    vdv_ratio: float      #: VDV / (a_w T^(1/4)) [-]
    comfort: tuple        #: labels of :func:`comfort_reaction`
    basic_method_sufficient: bool  #: crest factor <= 9 and both ratios below limits


def ride_assessment(acceleration, fs, method="iir", discard=0.0, tau=1.0):
    """Compute all ISO 2631-1 ride values of a vertical acceleration record.

    Parameters
    ----------
    acceleration : array_like
        Unweighted vertical acceleration of the seat / sprung mass [m/s^2].
    fs : float
        Sampling rate [Hz].
    method : {"iir", "fft"}, optional
        Weighting implementation, see :func:`wk_filter`.
    discard : float, optional
        Initial duration dropped after weighting (start-up transient) [s].
    tau : float, optional
        Running-r.m.s. integration time for the MTVV [s].

    Returns
    -------
    RideAssessment
        The values a_w, MTVV, VDV, crest factor and the comfort labels.
    """
    aw_t = wk_filter(acceleration, fs, method=method)
    start = int(round(float(discard) * float(fs)))
    if discard < 0 or start >= aw_t.size:
        raise ValueError(f"discard must be >= 0 and shorter than the record, got {discard!r} s")
    aw_t = aw_t[start:]
    duration = aw_t.size / float(fs)
    a_w = rms(aw_t)
    if a_w == 0.0:
        raise ValueError("the weighted acceleration is identically zero")
    m = mtvv(aw_t, fs, tau)
    v = vdv(aw_t, fs)
    cf = crest_factor(aw_t)
    mr = m / a_w
    vr = v / (a_w * duration**0.25)
    ok = cf <= CREST_FACTOR_LIMIT and mr < MTVV_RATIO_LIMIT and vr < VDV_RATIO_LIMIT
    return RideAssessment(a_w, m, v, cf, duration, mr, vr, comfort_reaction(a_w), bool(ok))


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
