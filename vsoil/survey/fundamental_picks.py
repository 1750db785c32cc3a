r"""Fundamental-mode picks of a dispersion image and their mean and scatter over several gathers (MASW).

Fundamental-mode picks. Per frequency, the ridge of maximum :math:`E` of the
phase-shift image (:mod:`vsoil.survey.phase_shift`) is followed
from the most coherent frequency towards both ends, each step taking the highest
local maximum within a relative velocity step of the previous pick (continuity), and
accepting it where :math:`E\ge` a threshold and the wavelength lies within what the
array resolves: :math:`\lambda\le` ``max_wavelength`` :math:`\times` the aperture
:math:`L=x_N-x_1` (array resolution, Foti et al. [2]_ sec. 5) and
:math:`\lambda\ge` ``min_wavelength`` :math:`\times\Delta x` (spatial aliasing,
:math:`\lambda\ge2\Delta x`).

Uncertainty. Foti et al. [2]_ recommend estimating the dispersion curve from several
source offsets (and shots) and reporting its mean and standard deviation per
frequency, which include the near-field and lateral-variation scatter that one gather
cannot show; :func:`dispersion_statistics` does that over the picks of several
gathers, :func:`multichannel_dispersion` runs the whole chain. Every mode of one
image, each pick with its own uncertainty, is :func:`vsoil.survey.ridges.pick_ridges`.

All quantities SI: time [s], distance [m], frequency [Hz], velocity [m/s].

References
----------
.. [2] S. Foti, F. Hollender, F. Garofalo, et al., "Guidelines for the good practice of
   surface wave analysis: a product of the InterPACIFIC project", Bull. Earthquake
   Eng. 16 (2018) 2367-2420.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vsoil.survey.phase_shift import phase_shift_transform

__all__ = ["PICK_THRESHOLD", "MAX_STEP", "MAX_WAVELENGTH_APERTURES", "MIN_WAVELENGTH_SPACINGS", "MAX_PICK_GAP",
           "DispersionPicks", "pick_fundamental", "DispersionCurve", "dispersion_statistics",
           "MultichannelDispersion", "multichannel_dispersion", "reference_from_gather"]

#: Default acceptance threshold of a pick on the normalized energy E [-].
PICK_THRESHOLD = 0.6
#: Default largest relative change of the picked velocity from one frequency bin to the next [-].
MAX_STEP = 0.08
#: Default longest accepted wavelength, in array apertures (Foti et al. 2018) [-].
MAX_WAVELENGTH_APERTURES = 1.0
#: Default shortest accepted wavelength, in receiver spacings (spatial aliasing) [-].
MIN_WAVELENGTH_SPACINGS = 2.0
#: Bins the ridge may be followed without an acceptable peak before the tracking stops.
MAX_PICK_GAP = 4


@dataclass
class DispersionPicks:
    """Fundamental-mode picks of one dispersion image.

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies of the image [Hz].
    c : numpy.ndarray
        Picked phase velocity (nan where the ridge was not followed) [m/s].
    energy : numpy.ndarray
        Normalized energy at the pick [-].
    accepted : numpy.ndarray of bool
        Above the threshold and inside the resolved wavelength range.
    """

    f: np.ndarray
    c: np.ndarray
    energy: np.ndarray
    accepted: np.ndarray

    def as_arrays(self):
        """Return the accepted picks as plain arrays.

        Returns
        -------
        f : numpy.ndarray
            Frequencies [Hz].
        c : numpy.ndarray
            Phase velocities [m/s].
        """
        return self.f[self.accepted].copy(), self.c[self.accepted].copy()


def _local_maxima(row):
    inner = (row[1:-1] >= row[:-2]) & (row[1:-1] > row[2:])
    return np.nonzero(inner)[0] + 1


def _refine(row, c, i):
    """Parabolic interpolation of a peak at index i of a uniformly or smoothly sampled row."""
    if 0 < i < row.size - 1:
        y0, y1, y2 = row[i - 1], row[i], row[i + 1]
        den = y0 - 2 * y1 + y2
        if den < 0:
            d = 0.5 * (y0 - y2) / den
            if abs(d) <= 1:
                j = i + d
                return float(np.interp(j, np.arange(c.size), c))
    return float(c[i])


def pick_fundamental(image, *, threshold=PICK_THRESHOLD, max_step=MAX_STEP,
                     max_wavelength=MAX_WAVELENGTH_APERTURES, min_wavelength=MIN_WAVELENGTH_SPACINGS,
                     seed_frequency=None):
    r"""Pick the fundamental-mode ridge of a dispersion image.

    The ridge starts at ``seed_frequency`` (default: among the frequencies whose
    highest local maximum of E passes ``threshold`` inside the resolved wavelength
    range, the one where it stands highest above the second local maximum, so that
    neither a spatial alias nor a competing mode seeds it) at that maximum,
    and is followed bin by bin towards lower and higher frequencies: each step takes
    the highest local maximum within ``max_step`` (relative) of the previous pick. A
    pick is accepted where :math:`E\ge` ``threshold`` and
    ``min_wavelength`` :math:`\Delta x\le\lambda\le` ``max_wavelength`` :math:`L`.
    Where no local maximum lies within the step the previous velocity is kept as the
    reference for at most :data:`MAX_PICK_GAP` bins, then the tracking stops.

    Parameters
    ----------
    image : DispersionImage
        Result of :func:`vsoil.survey.phase_shift.phase_shift_transform`.
    threshold : float, optional
        Acceptance threshold on the normalized energy, in (0, 1] [-].
    max_step : float, optional
        Largest relative velocity change between neighbouring bins [-].
    max_wavelength : float, optional
        Longest accepted wavelength, in array apertures [-].
    min_wavelength : float, optional
        Shortest accepted wavelength, in receiver spacings [-].
    seed_frequency : float, optional
        Frequency where the ridge starts [Hz].

    Returns
    -------
    DispersionPicks
        Picks on the image's frequency grid.

    Raises
    ------
    ValueError
        If a parameter is out of range or no frequency lies in the resolved range.
    """
    if not 0 < threshold <= 1:
        raise ValueError(f"threshold must lie in (0, 1], got {threshold}")
    if not max_step > 0:
        raise ValueError(f"max_step must be > 0, got {max_step}")
    if not (max_wavelength > 0 and min_wavelength >= 0):
        raise ValueError("max_wavelength must be > 0 and min_wavelength >= 0")
    f, cv, e = image.f, image.c, image.energy
    nf = f.size
    pick = np.full(nf, np.nan)
    epk = np.full(nf, np.nan)
    lam_max = max_wavelength * image.aperture
    lam_min = min_wavelength * image.spacing

    def resolved(fi, ci):
        lam = ci / fi
        return lam_min <= lam <= lam_max

    if seed_frequency is None:
        # the most distinct peak: largest margin of the highest local maximum over the
        # second (an aliased or a higher-mode ridge gives a small margin)
        best = -1.0
        k0 = None
        for k in range(nf):
            peaks = _local_maxima(e[k])
            if peaks.size == 0:
                continue
            top = np.sort(e[k, peaks])[::-1]
            i = int(peaks[np.argmax(e[k, peaks])])
            margin = top[0] - (top[1] if top.size > 1 else 0.0)
            if resolved(f[k], cv[i]) and top[0] >= threshold and margin > best:
                best, k0 = margin, k
        if k0 is None:
            raise ValueError("no frequency of the image has its energy maximum in the resolved wavelength "
                             f"range [{lam_min:.3g}, {lam_max:.3g}] m")
    else:
        k0 = int(np.argmin(np.abs(f - float(seed_frequency))))
    peaks0 = _local_maxima(e[k0])
    i0 = int(peaks0[np.argmax(e[k0, peaks0])]) if peaks0.size else int(np.argmax(e[k0]))
    pick[k0] = _refine(e[k0], cv, i0)
    epk[k0] = e[k0, i0]
    for direction in (1, -1):
        prev = pick[k0]
        gap = 0
        k = k0 + direction
        while 0 <= k < nf and gap <= MAX_PICK_GAP:
            peaks = _local_maxima(e[k])
            near = peaks[np.abs(cv[peaks] - prev) <= max_step * prev]
            if near.size:
                i = int(near[np.argmax(e[k, near])])
                pick[k] = _refine(e[k], cv, i)
                epk[k] = e[k, i]
                prev = pick[k]
                gap = 0
            else:
                gap += 1
            k += direction
    lam = pick / f
    accepted = np.isfinite(pick) & (epk >= threshold) & (lam >= lam_min) & (lam <= lam_max)
    return DispersionPicks(f=f.copy(), c=pick, energy=epk, accepted=accepted)


@dataclass
class DispersionCurve:
    """Mean dispersion curve of several gathers and its scatter.

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies [Hz].
    c : numpy.ndarray
        Mean phase velocity of the accepted picks (nan where none) [m/s].
    sd : numpy.ndarray
        Sample standard deviation across gathers (nan with fewer than two) [m/s].
    count : numpy.ndarray of int
        Number of gathers with an accepted pick.
    """

    f: np.ndarray
    c: np.ndarray
    sd: np.ndarray
    count: np.ndarray

    def as_arrays(self, min_count=2, min_relative_sd=0.0):
        """Return the curve as plain arrays where enough gathers contribute (input of an inversion).

        Parameters
        ----------
        min_count : int, optional
            Fewest gathers with an accepted pick at a frequency.
        min_relative_sd : float, optional
            Floor of the standard deviation as a fraction of c, for an inversion that
            divides by it (two nearly equal picks give an sd near 0) [-].

        Returns
        -------
        f : numpy.ndarray
            Frequencies [Hz].
        c : numpy.ndarray
            Mean phase velocities [m/s].
        sd : numpy.ndarray
            Standard deviations [m/s].
        """
        if not (math.isfinite(min_relative_sd) and min_relative_sd >= 0):
            raise ValueError(f"min_relative_sd must be finite and >= 0, got {min_relative_sd}")
        sel = (self.count >= max(int(min_count), 1)) & np.isfinite(self.c)
        if min_count >= 2:
            sel &= np.isfinite(self.sd)
        c = self.c[sel].copy()
        sd = self.sd[sel].copy()
        if min_relative_sd > 0:
            sd = np.fmax(sd, min_relative_sd * c)
        return self.f[sel].copy(), c, sd

    def velocity(self, f):
        """Interpolate the mean curve, constant beyond its ends.

        Parameters
        ----------
        f : array_like
            Frequencies [Hz].

        Returns
        -------
        numpy.ndarray
            Phase velocities [m/s].
        """
        ok = np.isfinite(self.c) & (self.count > 0)
        if not ok.any():
            raise ValueError("the dispersion curve has no accepted point")
        return np.interp(np.asarray(f, float), self.f[ok], self.c[ok])


def dispersion_statistics(picks):
    r"""Compute the mean and standard deviation per frequency of the picks of several gathers.

    Parameters
    ----------
    picks : sequence of DispersionPicks
        Picks of gathers from several source offsets or shots; those on another
        frequency grid than the first are interpolated onto it (accepted where both
        neighbours are).

    Returns
    -------
    DispersionCurve
        Mean, sample standard deviation (ddof 1) and count per frequency.

    Raises
    ------
    ValueError
        If no picks are given.
    """
    picks = list(picks)
    if not picks:
        raise ValueError("dispersion_statistics needs at least one DispersionPicks")
    f = picks[0].f
    rows = []
    for p in picks:
        if p.f.shape == f.shape and np.allclose(p.f, f):
            rows.append(np.where(p.accepted, p.c, np.nan))
        else:
            cc = np.where(p.accepted, p.c, np.nan)
            rows.append(np.interp(f, p.f, cc, left=np.nan, right=np.nan))
    v = np.array(rows)
    n = np.sum(np.isfinite(v), axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(n > 0, np.nansum(v, axis=0) / np.maximum(n, 1), np.nan)
        dev = np.where(np.isfinite(v), v - mean, 0.0)
        sd = np.where(n > 1, np.sqrt(np.sum(dev ** 2, axis=0) / np.maximum(n - 1, 1)), np.nan)
    return DispersionCurve(f=f.copy(), c=mean, sd=sd, count=n.astype(int))


@dataclass
class MultichannelDispersion:
    """Result of :func:`multichannel_dispersion`.

    Parameters
    ----------
    images : list
        :class:`vsoil.survey.phase_shift.DispersionImage`, one per gather.
    picks : list
        :class:`DispersionPicks`, one per gather.
    curve : DispersionCurve
        Mean and scatter over the gathers.
    """

    images: list
    picks: list
    curve: DispersionCurve


def multichannel_dispersion(t, gathers, offsets, *, c=None, f_band=None, tukey_alpha=0.1, **pick_kwargs):
    r"""Run the phase-shift transform, the fundamental-mode picks and their statistics over several gathers.

    Parameters
    ----------
    t : array_like
        Uniform time axis shared by the gathers [s].
    gathers : sequence of array_like
        One entry per source offset or shot: ``(n_receivers, n_samples)`` or
        ``(n_blows, n_receivers, n_samples)`` (blows stacked) [m/s].
    offsets : sequence of array_like
        Receiver source distances of each gather; one array for all gathers is
        accepted too [m].
    c : array_like, optional
        Trial phase velocities [m/s].
    f_band : tuple of float, optional
        ``(f_lo, f_hi)`` of the images [Hz].
    tukey_alpha : float, optional
        Taper fraction of the Tukey window [-].
    **pick_kwargs
        Passed to :func:`pick_fundamental` (``threshold``, ``max_step``, ...).

    Returns
    -------
    MultichannelDispersion
        Images, picks and the mean curve with its standard deviation.

    Raises
    ------
    ValueError
        If there is no gather or the offsets do not match the gathers.
    """
    gathers = list(gathers)
    if not gathers:
        raise ValueError("multichannel_dispersion needs at least one gather")
    off = list(offsets)
    if off and np.ndim(off[0]) == 0:
        off = [np.asarray(off, float)] * len(gathers)
    if len(off) != len(gathers):
        raise ValueError(f"{len(off)} offset arrays for {len(gathers)} gathers")
    images = [phase_shift_transform(t, g, x, c=c, f_band=f_band, tukey_alpha=tukey_alpha)
              for g, x in zip(gathers, off)]
    picks = [pick_fundamental(im, **pick_kwargs) for im in images]
    return MultichannelDispersion(images=images, picks=picks, curve=dispersion_statistics(picks))


def reference_from_gather(t, traces, offsets, *, c=None, f_band=None, **pick_kwargs):
    r"""Estimate a reference phase-velocity curve of one gather (for the SASW 2-pi count).

    Parameters
    ----------
    t : array_like
        Uniform time axis [s].
    traces : array_like
        Records ``(n_receivers, n_samples)`` or ``(n_blows, n_receivers, n_samples)`` [m/s].
    offsets : array_like
        Receiver source distances [m].
    c : array_like, optional
        Trial phase velocities [m/s].
    f_band : tuple of float, optional
        ``(f_lo, f_hi)`` of the transform [Hz].
    **pick_kwargs
        Passed to :func:`pick_fundamental`.

    Returns
    -------
    f : numpy.ndarray
        Frequencies of the accepted picks [Hz].
    c : numpy.ndarray
        Picked phase velocities [m/s].
    """
    im = phase_shift_transform(t, traces, offsets, c=c, f_band=f_band)
    p = pick_fundamental(im, **pick_kwargs)
    fa, ca = p.as_arrays()
    if fa.size == 0:
        raise ValueError("the multichannel transform accepted no pick: no reference phase velocity")
    return fa, ca

