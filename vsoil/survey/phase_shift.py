r"""The multichannel phase-shift transform of a shot gather: the dispersion image E(f, c) (MASW).

Phase-shift transform of Park, Miller & Xia [1]_. A line of receivers at source
distances :math:`x_j` records :math:`u_j(t)`; with numpy's :math:`e^{-i2\pi ft}` FFT
convention a wave travelling away from the source with phase velocity :math:`c(f)`
has :math:`U_j(f)=A_j(f)\,e^{-i2\pi f x_j/c(f)}`. Each spectrum is normalized to unit
amplitude (this removes spreading, attenuation and the source spectrum), and the
phases are shifted back for trial velocities :math:`c`:

.. math:: E(f,c) = \frac1N\Bigl|\sum_{j=1}^{N} \frac{U_j(f)}{|U_j(f)|}\,
          e^{+i2\pi f x_j/c}\Bigr| \in [0,1],

which is 1 where :math:`c` equals the phase velocity of a single plane wave and
smaller where modes interfere or noise dominates ("normalized energy"; the display
normalizes each frequency by its maximum). Several blows at one source position are
stacked in the frequency domain (sum of :math:`U_j`) before the normalization, i.e. a
vertical stack.

The image's ridges are picked by :mod:`vsoil.survey.fundamental_picks` (one ridge) and
:mod:`vsoil.survey.ridges` (every mode, with uncertainties); :mod:`vsoil.survey.masw`
gathers the three.

All quantities SI: time [s], distance [m], frequency [Hz], velocity [m/s].

References
----------
.. [1] C. B. Park, R. D. Miller, J. Xia, "Imaging dispersion curves of surface waves
   on multi-channel record", SEG Technical Program Expanded Abstracts (1998) 1377-1380.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vsoil.checks import positive
from vsoil.survey.seismic import MIN_RECORD_SAMPLES, tukey_window, uniform_time_step

__all__ = ["DEFAULT_VELOCITIES", "DispersionImage", "phase_shift_transform"]

#: Default trial phase velocities of the transform [m/s].
DEFAULT_VELOCITIES = np.arange(40.0, 1000.5, 1.0)


def _gather(t, traces, offsets):
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < MIN_RECORD_SAMPLES:
        raise ValueError(f"t must be 1-D with at least {MIN_RECORD_SAMPLES} samples, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError("t contains NaN or inf")
    dt = uniform_time_step(t)
    u = np.asarray(traces, dtype=float)
    if u.ndim == 2:
        u = u[None]
    if u.ndim != 3:
        raise ValueError("traces must have shape (n_receivers, n_samples) or (n_blows, n_receivers, n_samples), "
                         f"got {u.shape}")
    if u.shape[2] != t.size:
        raise ValueError(f"traces have {u.shape[2]} samples but t has {t.size}")
    if not np.all(np.isfinite(u)):
        raise ValueError("traces contain NaN or inf")
    x = positive("offsets", np.atleast_1d(offsets))
    if x.ndim != 1 or x.size != u.shape[1]:
        raise ValueError(f"{x.size} offsets for {u.shape[1]} receivers")
    if x.size < 2 or np.unique(x).size != x.size:
        raise ValueError(f"the transform needs at least two distinct offsets, got {x.tolist()}")
    order = np.argsort(x)
    return t, dt, u[:, order], x[order]


@dataclass
class DispersionImage:
    """Phase-shift dispersion image of one gather.

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies [Hz].
    c : numpy.ndarray
        Trial phase velocities [m/s].
    energy : numpy.ndarray
        Normalized energy E(f, c), shape ``(f.size, c.size)``, 1 for one plane wave [-].
    offsets : numpy.ndarray
        Receiver source distances, ascending [m].
    spectra : numpy.ndarray, optional
        Unit-amplitude spectra :math:`U_j/|U_j|` of the (stacked) receivers at ``f``,
        shape ``(offsets.size, f.size)`` [-]; :func:`vsoil.survey.ridges.pick_ridges` re-beams subsets of
        them for the uncertainty of its picks.
    """

    f: np.ndarray
    c: np.ndarray
    energy: np.ndarray
    offsets: np.ndarray
    spectra: np.ndarray | None = None

    @property
    def aperture(self):
        """Array length x_N - x_1 [m]."""
        return float(self.offsets[-1] - self.offsets[0])

    @property
    def spacing(self):
        """Largest receiver spacing [m]."""
        return float(np.max(np.diff(self.offsets)))

    def normalized(self):
        """Return the energy normalized by its maximum at each frequency.

        Returns
        -------
        numpy.ndarray
            E(f, c) / max_c E(f, c), shape ``(f.size, c.size)`` [-].
        """
        peak = self.energy.max(axis=1, keepdims=True)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(peak > 0, self.energy / peak, 0.0)


def phase_shift_transform(t, traces, offsets, *, c=None, f_band=None, tukey_alpha=0.1):
    r"""Compute the phase-shift dispersion image of a shot gather (Park et al. 1998).

    Parameters
    ----------
    t : array_like
        Uniform time axis, >= 16 samples [s].
    traces : array_like
        Records, shape ``(n_receivers, n_samples)``, or ``(n_blows, n_receivers,
        n_samples)`` for several blows at one source position (stacked) [m/s].
    offsets : array_like
        Source distance of each receiver, distinct and > 0 [m].
    c : array_like, optional
        Trial phase velocities, > 0; default :data:`DEFAULT_VELOCITIES` [m/s].
    f_band : tuple of float, optional
        ``(f_lo, f_hi)`` of the image; default the whole rfft grid without DC [Hz].
    tukey_alpha : float, optional
        Taper fraction of the Tukey window over the whole record [-].

    Returns
    -------
    DispersionImage
        Normalized energy on the (f, c) grid.

    Raises
    ------
    ValueError
        Shapes that do not match, non-finite values, fewer than two distinct offsets,
        non-positive velocities or an empty band.
    """
    t, dt, u, x = _gather(t, traces, offsets)
    cv = positive("c", DEFAULT_VELOCITIES if c is None else np.atleast_1d(c))
    if cv.ndim != 1:
        raise ValueError("c must be 1-D")
    w = tukey_window(t.size, tukey_alpha)
    spec = np.fft.rfft(u * w, axis=-1).sum(axis=0)           # stack of blows, (n_rec, n_f)
    f = np.fft.rfftfreq(t.size, dt)
    sel = f > 0
    if f_band is not None:
        lo, hi = float(f_band[0]), float(f_band[1])
        if not 0 <= lo < hi:
            raise ValueError(f"f_band must satisfy 0 <= f_lo < f_hi [Hz], got {f_band}")
        sel &= (f >= lo) & (f <= hi)
    if not sel.any():
        raise ValueError(f"no frequency of the record lies in f_band {f_band} Hz")
    f = f[sel]
    spec = spec[:, sel]
    amp = np.abs(spec)
    with np.errstate(invalid="ignore", divide="ignore"):
        p = np.where(amp > 0, spec / amp, 0.0)               # unit-amplitude spectra
    # E(f, c) = |sum_j P_j(f) exp(+i 2 pi f x_j / c)| / N; a common phase factor does not
    # change |.|, so the sum runs over x_j - x_1. Equal spacing: Horner's scheme in
    # z = exp(+i 2 pi f dx / c), one exponential per (f, c) instead of one per receiver.
    wx = 2.0 * np.pi * f[:, None] / cv[None, :]              # (n_f, n_c) [rad/m]
    d = np.diff(x)
    if np.all(np.abs(d - d.mean()) <= 1e-9 * d.mean()):
        z = np.exp(1j * wx * d.mean())
        acc = np.broadcast_to(p[-1][:, None], wx.shape).astype(complex)
        for j in range(x.size - 2, -1, -1):
            acc = acc * z + p[j][:, None]
    else:
        acc = np.zeros(wx.shape, complex)
        for j in range(x.size):
            acc += p[j][:, None] * np.exp(1j * wx * (x[j] - x[0]))
    energy = np.abs(acc) / x.size
    return DispersionImage(f=f, c=cv, energy=energy, offsets=x, spectra=p)

