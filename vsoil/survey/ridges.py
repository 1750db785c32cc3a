r"""Every ridge (Rayleigh mode) of a dispersion image, each pick with its uncertainty (MASW).

:func:`pick_ridges` follows the ridges of the phase-shift image
(:mod:`vsoil.survey.phase_shift`) inside the wavelengths the receiver line resolves
(:func:`resolution_limits`), starting and continuing only on energy that noise alone
would rarely reach (:func:`detection_level`), labels the modes, leaves out the air blast,
spatial aliases and side lobes, and gives each pick a delete-one-block jackknife standard
deviation over the receivers. :meth:`RidgePicks.inversion_data` hands the picks to
:func:`vsoil.survey.inversion.invert_dispersion`.

All quantities SI: distance [m], frequency [Hz], velocity [m/s].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vsoil.checks import positive
from vsoil.survey.fundamental_picks import (MAX_PICK_GAP, MAX_WAVELENGTH_APERTURES, MIN_WAVELENGTH_SPACINGS,
                                            DispersionPicks, _local_maxima, _refine)

__all__ = ["SEED_FALSE_ALARM", "TRACK_FALSE_ALARM", "TRACK_FLOOR", "MAX_SLOPE", "STEP_FLOOR", "MIN_RIDGE_PICKS",
           "MAX_RIDGES", "JACKKNIFE_BLOCKS", "NEAR_FIELD_WAVELENGTHS", "MAX_SPREAD_WAVELENGTHS", "AIR_WAVE",
           "WEAK_RIDGE", "LABEL_EXTENSION", "SD_FLOOR", "POINTS_PER_RIDGE", "MAX_LABEL", "ALIAS_SLOPE",
           "resolution_limits", "detection_level", "Ridge", "RidgePicks", "pick_ridges"]

#: False-alarm probability of a ridge's starting peak on a noise-only image [-] (see :func:`detection_level`).
SEED_FALSE_ALARM = 1e-3
#: False-alarm probability of a pick that continues a ridge, next to its prediction [-].
TRACK_FALSE_ALARM = 0.01
#: Lowest normalized energy a ridge is followed on, whatever the number of receivers [-].
TRACK_FLOOR = 0.25
#: Bound on the ridge's slope |d ln c / d ln f| between neighbouring bins [-].
MAX_SLOPE = 0.5
#: Relative velocity step always allowed between neighbouring bins, on top of the slope [-].
STEP_FLOOR = 0.02
#: Fewest picks of a usable ridge.
MIN_RIDGE_PICKS = 5
#: Most ridges (modes) followed on one image.
MAX_RIDGES = 4
#: Number of contiguous receiver blocks of the delete-one-block jackknife of a pick.
JACKKNIFE_BLOCKS = 4
#: Longest wavelength a near offset x_1 supports beyond one spread length, in x_1 [-]:
#: surface waves develop from about half a wavelength from the source (Park & Carnevale 2010).
NEAR_FIELD_WAVELENGTHS = 2.0
#: Longest wavelength ever accepted, in spread lengths (Park & Carnevale 2010: within 5 % up to 2 L) [-].
MAX_SPREAD_WAVELENGTHS = 2.0
#: Speed range of the air blast [m/s] (sound in air, 331-355 m/s from 0 to 40 degrees C) and
#: the fraction of a ridge's picks in it that makes the ridge the air blast [-].
AIR_WAVE = ((320.0, 360.0), 0.8)
#: A ridge whose energy is below this fraction of another's at their common frequencies
#: (median over them) is that one's side lobe or leak, and is left out [-].
WEAK_RIDGE = 0.5
#: How far, as a frequency ratio, a ridge that ends below another's band is carried on at
#: its last velocity when the modes are counted [-].
LABEL_EXTENSION = 2.0
#: Floor of a pick's standard deviation as a fraction of its velocity in
#: :meth:`RidgePicks.inversion_data` (Foti et al. 2018, sec. 5.3) [-].
SD_FLOOR = 0.02
#: Most picks per ridge that :meth:`RidgePicks.inversion_data` keeps.
POINTS_PER_RIDGE = 20
#: Highest mode label :meth:`RidgePicks.inversion_data` keeps.
MAX_LABEL = 2
#: Least overall slope |d ln c / d ln f| of a ridge taken as a spatial alias [-]: the alias
#: of a wave of wavelength lambda < spacing, at wavenumber k - 2 pi/dx, has an apparent
#: slope of magnitude lambda_apparent / lambda > 1 even where the wave itself is not dispersive.
ALIAS_SLOPE = 1.0


def resolution_limits(offsets, *, spread_wavelengths=MAX_WAVELENGTH_APERTURES,
                      min_wavelength=MIN_WAVELENGTH_SPACINGS):
    r"""Return the wavelengths a receiver line resolves, from its spread, near offset and spacing.

    Longest: one spread length :math:`L=x_N-x_1` (the phase velocity is accurate up to
    :math:`\lambda=L`, Park & Carnevale [3]_), extended up to :data:`MAX_SPREAD_WAVELENGTHS`
    :math:`L` where the near offset allows it, :math:`\lambda\le`
    :data:`NEAR_FIELD_WAVELENGTHS` :math:`x_1` (a surface wave develops from about half a
    wavelength from the source [3]_):

    .. math:: \lambda_\mathrm{max} = \max\bigl(a L,\ \min(2L,\ 2x_1)\bigr),

    with :math:`a` = ``spread_wavelengths``. Shortest: :math:`\lambda_\mathrm{min}=b\,\Delta x`
    with :math:`b` = ``min_wavelength`` (2: spatial aliasing) and :math:`\Delta x` the largest spacing.

    Parameters
    ----------
    offsets : array_like
        Receiver source distances [m].
    spread_wavelengths : float, optional
        :math:`a`, the longest wavelength in spread lengths without the near-offset extension [-].
    min_wavelength : float, optional
        :math:`b`, the shortest wavelength in receiver spacings [-].

    Returns
    -------
    lambda_min : float
        Shortest resolved wavelength [m].
    lambda_max : float
        Longest resolved wavelength [m].

    References
    ----------
    .. [3] C. B. Park, M. Carnevale, "Optimum MASW survey - revisit after a decade of use",
       GeoFlorida 2010, ASCE GSP 199, 1303-1312.
    """
    x = np.sort(positive("offsets", np.atleast_1d(np.asarray(offsets, float))))
    if x.size < 2:
        raise ValueError(f"offsets must hold at least two receivers, got {x.tolist()}")
    if not (spread_wavelengths > 0 and min_wavelength >= 0):
        raise ValueError(f"spread_wavelengths must be > 0 and min_wavelength >= 0, got {spread_wavelengths}, "
                         f"{min_wavelength}")
    L = float(x[-1] - x[0])
    lam_max = max(spread_wavelengths * L, min(MAX_SPREAD_WAVELENGTHS * L, NEAR_FIELD_WAVELENGTHS * float(x[0])))
    return float(min_wavelength * np.max(np.diff(x))), float(lam_max)


def detection_level(n_receivers, false_alarm):
    r"""Normalized energy that noise alone exceeds with a given probability.

    For :math:`N` unit phasors of independent uniform phase (noise without a coherent
    wave) :math:`N E^2` is exponentially distributed with unit mean (the sum is a
    complex Gaussian of variance :math:`N`), so :math:`P(E>e)=e^{-Ne^2}` and

    .. math:: e = \sqrt{\ln(1/p)/N}.

    This is the large-N (Gaussian) limit; for finite N the sum of bounded phasors has a
    lighter tail, so the level is slightly conservative (sampled: 0.0084 instead of
    0.01 at N = 24).

    Parameters
    ----------
    n_receivers : int
        :math:`N`, receivers of the transform.
    false_alarm : float
        :math:`p`, in (0, 1) [-].

    Returns
    -------
    float
        :math:`e` [-].
    """
    if not 0.0 < false_alarm < 1.0:
        raise ValueError(f"false_alarm must lie in (0, 1), got {false_alarm}")
    if n_receivers < 2:
        raise ValueError(f"n_receivers must be >= 2, got {n_receivers}")
    return math.sqrt(math.log(1.0 / false_alarm) / n_receivers)


@dataclass
class Ridge:
    """One ridge of a dispersion image, followed across frequency (one Rayleigh mode).

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies of the picks, ascending [Hz].
    c : numpy.ndarray
        Picked phase velocities (peak of E, parabolic refinement) [m/s].
    sd : numpy.ndarray
        Standard deviation of each pick: delete-one-block jackknife over the receivers
        (:func:`pick_ridges`) [m/s].
    width : numpy.ndarray
        Half-power full width of the peak in c (E >= peak/sqrt 2) [m/s].
    energy : numpy.ndarray
        Normalized energy at the pick [-].
    mode : int
        0 for the fundamental (no other ridge below it at any of its frequencies), k for
        a ridge with k others below it somewhere (a higher mode, at least the k-th).
    """

    f: np.ndarray
    c: np.ndarray
    sd: np.ndarray
    width: np.ndarray
    energy: np.ndarray
    mode: int = 0

    @property
    def wavelength(self):
        """Wavelength of each pick c/f [m]."""
        return self.c / self.f


@dataclass
class RidgePicks:
    """Ridges of one dispersion image with the array's resolution limits (:func:`pick_ridges`).

    Parameters
    ----------
    ridges : list of Ridge
        Ridges by mode label (fundamental first), each with at least
        :data:`MIN_RIDGE_PICKS` picks inside the resolved wavelengths.
    lambda_min : float
        Shortest resolved wavelength of the array (:func:`resolution_limits`) [m].
    lambda_max : float
        Longest resolved wavelength [m].
    seed_level : float
        Normalized energy a ridge starts at [-].
    track_level : float
        Normalized energy a ridge is followed on [-].
    air_wave : list of Ridge
        Non-dispersive ridges at the speed of sound, left out as the air blast.
    f_image : numpy.ndarray
        Frequencies of the image [Hz].
    """

    ridges: list
    lambda_min: float
    lambda_max: float
    seed_level: float
    track_level: float
    air_wave: list
    f_image: np.ndarray

    @property
    def fundamental(self):
        """The fundamental-mode ridges merged (no pick where none), as one :class:`Ridge`."""
        sel = [r for r in self.ridges if r.mode == 0]
        if not sel:
            return Ridge(*(np.zeros(0),) * 5, mode=0)
        cat = {k: np.concatenate([getattr(r, k) for r in sel]) for k in ("f", "c", "sd", "width", "energy")}
        o = np.argsort(cat["f"])
        return Ridge(**{k: v[o] for k, v in cat.items()}, mode=0)

    def as_arrays(self):
        """Return all picks as plain arrays, ordered by mode label then frequency.

        Returns
        -------
        f : numpy.ndarray
            Frequencies [Hz].
        c : numpy.ndarray
            Phase velocities [m/s].
        sd : numpy.ndarray
            Standard deviations [m/s].
        mode : numpy.ndarray of int
            Mode label of each pick (0 fundamental).
        """
        rs = sorted(self.ridges, key=lambda r: r.mode)
        if not rs:
            z = np.zeros(0)
            return z, z, z, np.zeros(0, dtype=int)
        return (np.concatenate([r.f for r in rs]), np.concatenate([r.c for r in rs]),
                np.concatenate([r.sd for r in rs]), np.concatenate([np.full(r.f.size, r.mode) for r in rs]))

    def as_dispersion_picks(self):
        """Return the fundamental picks on the image's frequency grid (:class:`vsoil.survey.fundamental_picks.DispersionPicks`).

        Returns
        -------
        DispersionPicks
            Accepted where the fundamental ridge has a pick.
        """
        fu = self.fundamental
        c = np.full(self.f_image.size, np.nan)
        e = np.full(self.f_image.size, np.nan)
        idx = np.searchsorted(self.f_image, fu.f)
        c[idx] = fu.c
        e[idx] = fu.energy
        return DispersionPicks(f=self.f_image.copy(), c=c, energy=e, accepted=np.isfinite(c))

    def inversion_data(self, *, sd_floor=SD_FLOOR, points_per_ridge=POINTS_PER_RIDGE, max_label=MAX_LABEL):
        r"""Return the picks an inversion takes: thinned, floored and labelled.

        Each ridge keeps at most ``points_per_ridge`` picks, those nearest to
        logarithmically spaced frequencies over its band (neighbouring bins of one image
        share the errors of the near field and of mode interference, so that many of them
        would count the same information many times); the standard deviation is floored at
        ``sd_floor`` c (the coefficient of variation below which repeated field picks do
        not fall, Foti et al. 2018 sec. 5.3); ridges labelled above ``max_label`` are left out.

        Parameters
        ----------
        sd_floor : float, optional
            Floor of sd/c [-].
        points_per_ridge : int, optional
            Most picks kept per ridge.
        max_label : int, optional
            Highest mode label kept.

        Returns
        -------
        f : numpy.ndarray
            Frequencies [Hz].
        c : numpy.ndarray
            Phase velocities [m/s].
        sd : numpy.ndarray
            Standard deviations [m/s].
        mode : numpy.ndarray of int
            Mode label of each point.
        """
        if not (math.isfinite(sd_floor) and sd_floor >= 0):
            raise ValueError(f"sd_floor must be finite and >= 0, got {sd_floor}")
        if int(points_per_ridge) < 2:
            raise ValueError(f"points_per_ridge must be >= 2, got {points_per_ridge}")
        out = {}
        for r in self.ridges:
            if r.mode > max_label:
                continue
            if r.f.size > points_per_ridge:
                target = np.geomspace(r.f[0], r.f[-1], int(points_per_ridge))
                idx = np.unique(np.abs(r.f[None, :] - target[:, None]).argmin(axis=1))
            else:
                idx = np.arange(r.f.size)
            for i in idx:
                key = (r.mode, float(r.f[i]))
                sd = r.sd[i] if np.isfinite(r.sd[i]) else 0.5 * r.width[i]
                if key not in out:  # two ridges of one label cannot share a frequency; keep the first
                    out[key] = (float(r.c[i]), float(max(sd, sd_floor * r.c[i])))
        keys = sorted(out)
        return (np.array([k[1] for k in keys]), np.array([out[k][0] for k in keys]),
                np.array([out[k][1] for k in keys]), np.array([k[0] for k in keys], dtype=int))

    def describe(self):
        """One line per ridge: mode, band, wavelengths, pick count and median relative sd.

        Returns
        -------
        str
            The summary, with the resolved wavelength range.
        """
        lines = [f"resolved wavelengths {self.lambda_min:.3g}-{self.lambda_max:.3g} m; ridges start at E >= "
                 f"{self.seed_level:.2f} and are followed on E >= {self.track_level:.2f}"]
        for r in self.ridges:
            lines.append(f"mode {r.mode}: {r.f.size} picks, {r.f.min():.1f}-{r.f.max():.1f} Hz, "
                         f"lambda {r.wavelength.min():.3g}-{r.wavelength.max():.3g} m, "
                         f"median sd/c {np.median(r.sd / r.c):.3g}")
        for r in self.air_wave:
            lines.append(f"air blast left out: {r.f.size} picks at {np.median(r.c):.0f} m/s")
        return "\n".join(lines)


def _peak_width(row, c, i):
    """Half-power full width [m/s] of the peak at index i of E(c) (E >= E_i / sqrt 2)."""
    level = row[i] / math.sqrt(2.0)
    lo = i
    while lo > 0 and row[lo - 1] >= level:
        lo -= 1
    hi = i
    while hi < row.size - 1 and row[hi + 1] >= level:
        hi += 1

    def cross(a, b):  # linear interpolation of the crossing between indices a (above) and b (below)
        if b < 0 or b >= row.size:
            return c[a]
        ya, yb = row[a], row[b]
        w = (ya - level) / (ya - yb) if ya != yb else 0.0
        return c[a] + w * (c[b] - c[a])

    return float(cross(hi, hi + 1) - cross(lo, lo - 1))


def _beam(spectra, x, fk, cv):
    """E(c) at frequency fk of the receivers' unit spectra (a subset) on trial speeds cv."""
    ph = np.exp(2j * np.pi * fk * (x[:, None] - x[0]) / cv[None, :])
    return np.abs(np.sum(spectra[:, None] * ph, axis=0)) / x.size  # no BLAS: a small complex product


def _jackknife_sd(image, k, c0, width, blocks):
    """Delete-one-block jackknife standard deviation [m/s] of the pick c0 at frequency bin k."""
    if image.spectra is None or blocks < 2:
        return math.nan
    x = image.offsets
    half = max(width, 4.0 * (image.c[1] - image.c[0]) if image.c.size > 1 else width)
    cv = np.linspace(max(c0 - half, 1e-3), c0 + half, 161)
    parts = np.array_split(np.arange(x.size), blocks)
    est = []
    for part in parts:
        keep = np.setdiff1d(np.arange(x.size), part)
        if keep.size < 3:
            return math.nan
        row = _beam(image.spectra[keep, k], x[keep], image.f[k], cv)
        peaks = _local_maxima(row)
        if peaks.size == 0:
            est.append(cv[int(np.argmax(row))])
            continue
        i = int(peaks[np.argmin(np.abs(cv[peaks] - c0))])
        est.append(_refine(row, cv, i))
    est = np.array(est)
    return float(math.sqrt((blocks - 1) / blocks * np.sum((est - est.mean()) ** 2)))


def pick_ridges(image, *, spread_wavelengths=MAX_WAVELENGTH_APERTURES, min_wavelength=MIN_WAVELENGTH_SPACINGS,
                seed_false_alarm=SEED_FALSE_ALARM, track_false_alarm=TRACK_FALSE_ALARM, max_slope=MAX_SLOPE,
                max_ridges=MAX_RIDGES, jackknife_blocks=JACKKNIFE_BLOCKS):
    r"""Follow the ridges (modes) of a dispersion image across frequency, each pick with its uncertainty.

    1. Limits. Only wavelengths :math:`\lambda_\mathrm{min}\le c/f\le\lambda_\mathrm{max}`
       of :func:`resolution_limits` are picked; the trial speeds at frequency :math:`f` are
       cut to :math:`[f\lambda_\mathrm{min}, f\lambda_\mathrm{max}]`.
    2. Start. The strongest local maximum of E(f, c) in the resolved part of the image
       whose energy passes the noise detection level of :func:`detection_level` at
       ``seed_false_alarm``.
    3. Follow. From bin to neighbouring bin, towards lower and higher frequencies, the
       next pick is the local maximum nearest to the prediction
       :math:`c_\mathrm{prev}(f/f_\mathrm{prev})^s` (:math:`s` the slope of the last two picks,
       clipped to ``max_slope``), within :math:`|\ln(c/c_\mathrm{pred})|\le`
       ``max_slope`` :math:`|\ln(f/f_\mathrm{prev})|+` :data:`STEP_FLOOR` and with E above the
       detection level at ``track_false_alarm`` (not below :data:`TRACK_FLOOR`). Up to
       :data:`MAX_PICK_GAP` bins may be bridged; the ridge ends there, or where the
       prediction leaves the resolved wavelengths.
    4. Modes. The half-power width of every pick of a ridge is masked, and the next
       ridge starts at the strongest peak left, up to ``max_ridges`` ridges of at least
       :data:`MIN_RIDGE_PICKS` picks (where there is none, the longest ridge of two or
       more picks if it holds half the image's frequencies: a short band gives few picks,
       not a refusal); a ridge steeper than :data:`ALIAS_SLOPE` overall is a
       spatial alias and is left out. A ridge with no other below it at any of its
       frequencies is the fundamental (label 0); one with k others below it somewhere is
       labelled k (a higher mode, at least the k-th); a ridge that ends below the band
       of another counts there at its last velocity plus half its peak width
       (:data:`LABEL_EXTENSION`). A
       ridge at the speed of sound (:data:`AIR_WAVE`) is the air blast (a mode that runs
       at 320-360 m/s would be taken for it), and
       a ridge much weaker than another at their common frequencies (:data:`WEAK_RIDGE`)
       a side lobe: both are left out.
    5. Uncertainty. Each pick's standard deviation is the delete-one-block jackknife
       (Efron & Tibshirani [4]_) over ``jackknife_blocks`` contiguous blocks of receivers:
       the spread of the peak as parts of the spread are left out, which holds the noise
       and what changes with offset (near field, mode interference). The half-power
       width of the peak is reported beside it (the array's resolution at that pick).

    Parameters
    ----------
    image : DispersionImage
        Result of :func:`vsoil.survey.phase_shift.phase_shift_transform` (with its spectra for the jackknife).
    spread_wavelengths : float, optional
        Longest wavelength in spread lengths before the near-offset extension [-].
    min_wavelength : float, optional
        Shortest wavelength in receiver spacings [-].
    seed_false_alarm : float, optional
        Noise false-alarm probability of a ridge's start [-].
    track_false_alarm : float, optional
        Noise false-alarm probability of a pick that continues a ridge [-].
    max_slope : float, optional
        Bound on :math:`|d\ln c/d\ln f|` of a ridge [-].
    max_ridges : int, optional
        Most ridges followed.
    jackknife_blocks : int, optional
        Receiver blocks of the jackknife (>= 2; fewer receivers than 3 per remaining set: no sd).

    Returns
    -------
    RidgePicks
        The ridges, fundamental first, and the limits used.

    Raises
    ------
    ValueError
        If no usable ridge is found: the message gives the strongest peak (f, c, E,
        wavelength), the detection level and the resolved wavelengths as numbers.

    References
    ----------
    .. [4] B. Efron, R. J. Tibshirani, *An Introduction to the Bootstrap*, Chapman & Hall
       1993, ch. 11 (the jackknife).
    """
    if not max_slope > 0:
        raise ValueError(f"max_slope must be > 0, got {max_slope}")
    if isinstance(max_ridges, bool) or int(max_ridges) != max_ridges or max_ridges < 1:
        raise ValueError(f"max_ridges must be an integer >= 1, got {max_ridges!r}")
    f, cv, e = image.f, image.c, image.energy
    nf, n_rec = f.size, image.offsets.size
    lam_min, lam_max = resolution_limits(image.offsets, spread_wavelengths=spread_wavelengths,
                                         min_wavelength=min_wavelength)
    seed_level = detection_level(n_rec, seed_false_alarm)
    track_level = max(TRACK_FLOOR, detection_level(n_rec, track_false_alarm))
    peaks = []
    for k in range(nf):
        pk = _local_maxima(e[k])
        lam = cv[pk] / f[k]
        peaks.append(pk[(lam >= lam_min) & (lam <= lam_max) & (e[k, pk] >= track_level)])
    used = np.zeros(e.shape, dtype=bool)

    def free(k, pk):
        return pk[~used[k, pk]]

    def follow(k0, i0):
        picks = {k0: i0}
        for direction in (1, -1):
            hist = [(f[k0], _refine(e[k0], cv, i0))]
            gap = 0
            k = k0 + direction
            while 0 <= k < nf and gap <= MAX_PICK_GAP:
                fp, cp = hist[-1]
                s = 0.0
                if len(hist) >= 2:
                    (f1, c1), (f2, c2) = hist[-2], hist[-1]
                    s = float(np.clip(math.log(c2 / c1) / math.log(f2 / f1), -max_slope, max_slope))
                dl = math.log(f[k] / fp)
                pred = cp * math.exp(s * dl)
                if not lam_min <= pred / f[k] <= lam_max:
                    break
                cand = free(k, peaks[k])
                dist = np.abs(np.log(cv[cand] / pred))
                ok = dist <= max_slope * abs(dl) + STEP_FLOOR
                if ok.any():
                    i = int(cand[ok][np.argmin(dist[ok])])
                    picks[k] = i
                    hist.append((f[k], _refine(e[k], cv, i)))
                    gap = 0
                else:
                    gap += 1
                k += direction
        return picks

    ridges, short, air, alias = [], [], [], 0
    while len(ridges) < max_ridges:
        best = (-1.0, None, None)
        for k in range(nf):
            pk = free(k, peaks[k])
            if pk.size:
                i = int(pk[np.argmax(e[k, pk])])
                if e[k, i] > best[0]:
                    best = (float(e[k, i]), k, i)
        if best[1] is None or best[0] < seed_level:
            break
        picks = follow(best[1], best[2])
        ks = np.array(sorted(picks))
        cc = np.array([_refine(e[k], cv, picks[k]) for k in ks])
        wd = np.array([_peak_width(e[k], cv, picks[k]) for k in ks])
        for k, i, w in zip(ks, [picks[k] for k in ks], wd):  # mask the ridge's lobe
            used[k, np.abs(cv - cv[i]) <= 0.5 * w] = True
            used[k, i] = True
        if ks.size < 2:
            continue
        r = Ridge(f=f[ks].copy(), c=cc, sd=np.full(ks.size, np.nan), width=wd,
                  energy=np.array([e[k, picks[k]] for k in ks]))
        (lo_air, hi_air), share_air = AIR_WAVE
        slope = abs(np.polyfit(np.log(r.f), np.log(r.c), 1)[0])
        if np.mean((cc >= lo_air) & (cc <= hi_air)) >= share_air:
            air.append(r)
            continue
        if slope > ALIAS_SLOPE:
            alias += 1
            continue
        r.sd = np.array([_jackknife_sd(image, k, c0, w, int(jackknife_blocks)) for k, c0, w in zip(ks, cc, wd)])
        (ridges if ks.size >= MIN_RIDGE_PICKS else short).append(r)
    if not ridges and short:
        # a short band gives fewer picks, not a refusal: the longest ridge, where it holds at
        # least half of the image's frequencies (a short ridge in a long band is not one)
        longest = max(short, key=lambda q: q.f.size)
        if 2 * longest.f.size >= nf:
            ridges = [longest]
    if not ridges:
        lam_ok = [(k, int(np.argmax(np.where((cv / f[k] >= lam_min) & (cv / f[k] <= lam_max), e[k], -1.0))))
                  for k in range(nf)]
        k_best, i_best = max(lam_ok, key=lambda ki: e[ki[0], ki[1]])
        raise ValueError(
            f"no usable dispersion ridge: the strongest resolved peak is E = {e[k_best, i_best]:.3f} at "
            f"{f[k_best]:.1f} Hz, {cv[i_best]:.0f} m/s (wavelength {cv[i_best] / f[k_best]:.3g} m), against a "
            f"detection level of {seed_level:.3f} for {n_rec} receivers (noise false alarm {seed_false_alarm:g}); "
            f"resolved wavelengths {lam_min:.3g}-{lam_max:.3g} m over {f[0]:.1f}-{f[-1]:.1f} Hz; "
            f"{sum(p.size > 0 for p in peaks)} of {nf} frequencies have a peak above {track_level:.3f}"
            + (f"; {len(air)} air-blast ridge(s) left out" if air else "")
            + (f"; {alias} aliased ridge(s) left out" if alias else ""))
    # a ridge much weaker than another at their common frequencies is its side lobe
    weak = set()
    for a, r in enumerate(ridges):
        for q in ridges:
            common, ir, iq = np.intersect1d(r.f, q.f, return_indices=True)
            if q is not r and common.size and np.median(r.energy[ir] / q.energy[iq]) < WEAK_RIDGE:
                weak.add(a)
    ridges = [r for a, r in enumerate(ridges) if a not in weak]
    # mode labels: the number of other ridges below a ridge at any of its frequencies, a
    # ridge that ends below the band of another carried on at its last velocity up to
    # LABEL_EXTENSION times its last frequency (a mode is continuous, and the fundamental
    # does not speed up much with frequency)
    for r in ridges:
        below = 0
        for q in ridges:
            if q is r:
                continue
            common, ir, iq = np.intersect1d(r.f, q.f, return_indices=True)
            ahead = (r.f > q.f[-1]) & (r.f <= LABEL_EXTENSION * q.f[-1])
            if ((common.size and np.any(q.c[iq] < r.c[ir]))
                    or (ahead.any() and np.median(r.c[ahead]) > q.c[-1] + 0.5 * q.width[-1])):
                below += 1
        r.mode = below
    ridges.sort(key=lambda r: (r.mode, r.f[0]))
    return RidgePicks(ridges=ridges, lambda_min=lam_min, lambda_max=lam_max, seed_level=seed_level,
                      track_level=track_level, air_wave=air, f_image=f.copy())
