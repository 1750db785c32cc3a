"""The wayside field of a machine's moving contact loads on a receiver grid, and its DIN 4150 screening.

Every contact patch s of the machine moves along the x axis, x_s(t) = x_0 + V (t - t_0) + d_s,
y = y_s, and presses on the surface with its force history F_s(t) = F_s0 + F_s,dyn(t)
(compression positive) [N]. The ground is linear, so the vertical surface displacement
(positive downwards) is the superposition of the moving loads [1]_ [2]_,

.. math::
   u(x, y, t) = \\sum_s \\int_{-\\infty}^{t} h\\big(r_s(x, y, t'), t - t'\\big)\\,F_s(t')\\,dt',
   \\qquad r_s = \\sqrt{(x - x_s(t'))^2 + (y - y_s)^2},

h the impulse response of the layered half-space to a vertical surface point force. Over a
record of length T the force is written as its harmonics,
F_s(t) = sum_q Re[c_{s,q} e^{i omega_q (t - t_0)}], omega_q = 2 pi q / T (q = 0: the static
load, the mean of the record: the quasi-static part; the rest the dynamic part), and

.. math::
   u = \\sum_s \\sum_q \\mathrm{Re}\\big[c_{s,q}\\,e^{i\\omega_q (t - t_0)}\\,
   \\bar u(x - x_s(t), y - y_s; \\omega_q)\\big],

:math:`\\bar u` the moving-frame Green's function of :mod:`vsoil.ground.moving_green`. Exact
for the linear layered half-space (no Doppler or retardation approximation).

Numerics of :func:`moving_load_field`: the contacts' offsets along x are whole multiples of
the X step, so one :math:`\\bar u` per track serves all its contacts; per receiver row the
harmonics times the force amplitudes are summed by one inverse real FFT per X node (times of
the record, in single precision: 2e-7 of the field's maximum, measured), and each receiver
picks X = x - x_ref(t) at every time by 4-point Lagrange interpolation (one sparse matrix for
all rows); the velocity is the time derivative at fixed X minus V d/dX (the derivative of
the same stencil). The rows are shared out to the cores (threads, each writing its own).
:func:`screening` gives the PPV map and its DIN 4150-3 and DIN 4150-2 values [3]_.

References
----------
.. [1] G. Lombaert, G. Degrande, D. Clouteau, "Numerical modelling of free field
   traffic-induced vibrations", Soil Dyn. Earthq. Eng. 19 (2000) 473-488.
.. [2] G. Lombaert, G. Degrande, "The experimental validation of a numerical model for the
   prediction of the vibrations in the free field produced by road traffic", J. Sound Vib. 262
   (2003) 309-331 (superposition of moving axle loads, quasi-static and dynamic parts).
.. [3] DIN 4150-3:2016-12, Erschuetterungen im Bauwesen - Teil 3 (Table 1);
   DIN 4150-2:1999-06, Teil 2 (KB weighting); see :mod:`vsoil.assessment`.
"""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
from scipy import fft as scipy_fft
from scipy import sparse

from vsoil import assessment
from vsoil._docstrings import expand_module
from vsoil.checks import finite, positive_scalar
from vsoil.ground.farfield import CONTACT_RADIUS, lagrange4_stencil
from vsoil.ground.moving_green import (
    _DOCS,
    _band,
    _check_profile,
    _ImpulseTable,
    _in_threads,
    _moving_frame,
    _workers,
    check_speed,
)

__all__ = ["MovingLoadField", "Screening", "moving_load_field", "screening"]

#: Floating-point type of the dynamic histories (the inverse FFTs and their stencils): single
#: precision changes the field by 2e-7 of its maximum (benchmarks/bench_moving_load.py) [-].
_DYN = np.float32


def _record(time):
    t = finite("time", time).ravel()
    if t.size < 4:
        raise ValueError(f"time must have at least 4 samples, got {t.size}")
    dt = np.diff(t)
    if np.any(dt <= 0) or np.ptp(dt) > 1e-6 * dt.mean():
        raise ValueError("time must be uniformly spaced and increasing")
    return t, float(dt.mean())


# ---------------------------------------------------------------------------
# the field of a machine
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class MovingLoadField:
    """Surface field of moving contact loads on a receiver grid (result of :func:`moving_load_field`).

    Parameters
    ----------
    time : numpy.ndarray
        Times of the record, shape (n_t,) [s].
    x : numpy.ndarray
        Receiver coordinates along the path, shape (n_x,) [m].
    y : numpy.ndarray
        Receiver lateral coordinates, shape (n_y,) [m].
    displacement : numpy.ndarray
        Vertical displacement, positive downwards, shape (n_t, n_y, n_x) [m].
    velocity : numpy.ndarray
        Vertical particle velocity, positive downwards, shape (n_t, n_y, n_x) [m/s].
    displacement_quasi_static : numpy.ndarray
        Part of ``displacement`` due to the static loads (the moving static load) [m].
    velocity_quasi_static : numpy.ndarray
        Part of ``velocity`` due to the static loads [m/s].
    speed : float
        Speed of the machine [m/s].
    f_max : float
        Highest force harmonic kept [Hz].
    """

    time: np.ndarray
    x: np.ndarray
    y: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    displacement_quasi_static: np.ndarray
    velocity_quasi_static: np.ndarray
    speed: float
    f_max: float


def _commensurate_step(offsets, d_max):
    """A step <= d_max of which every offset difference is a whole multiple, and the multiples.

    Offsets whose differences share no such step (to 1e-9 relative) fall back to a step
    d_max / 4, rounded per offset (the rounding error <= d_max / 8 is stated in the docs).
    """
    d = np.asarray(offsets, float) - float(np.min(offsets))
    nz = np.unique(np.round(d[d > 0], 12))
    if nz.size == 0:
        return d_max, np.zeros(d.size)
    base = nz[0]
    ratios = nz / base
    if np.all(np.abs(ratios - np.round(ratios)) < 1e-9):
        step = base / math.ceil(base / d_max - 1e-12)
    else:
        step = d_max / 4.0
    return step, np.round(d / step)


def _stencils(gx, xs, X0, dX, nX, speed):
    """The receivers' 4-point Lagrange stencils on the moving-frame X grid, as sparse matrices.

    Receiver x at time t_n sits at X = x - x_ref(t_n) (X0 + i dX, i < nX: the grid). Returns
    S_q, S_qv (the value and -V d/dX, from the X grid: the quasi-static part, steady in the
    moving frame) and S_d, S_dv (the same from the (time, X) grid, index n nX + i: the dynamic
    part), each of shape (n_t n_x, n_cols), rows (time, receiver); one product serves a whole
    row of receivers.
    """
    n_t = xs.size
    pos = (gx[None, :] - xs[:, None] - X0) / dX  # (n_t, n_x)
    i_st, w_st = lagrange4_stencil(pos, nX)
    # weights of the derivative d/dX of the interpolant (the velocity's -V d/dX part)
    sft = pos - (i_st + 1)
    wd = np.stack([-(3 * sft**2 - 6 * sft + 2) / 6, (3 * sft**2 - 4 * sft - 1) / 2,
                   -(3 * sft**2 - 2 * sft - 2) / 2, (3 * sft**2 - 1) / 6], axis=-1) / dX
    n_rec = n_t * gx.size
    idx = np.int32 if 4 * n_rec < 2**31 and n_t * nX < 2**31 else np.int64  # (less memory to stream)
    ptr = np.arange(0, 4 * n_rec + 1, 4, dtype=idx)
    col_q = (i_st[..., None] + np.arange(4)).reshape(-1).astype(idx)
    col_d = col_q + np.repeat(np.arange(n_t, dtype=idx) * nX, 4 * gx.size)

    def stencil(weights, cols, n_cols):
        return sparse.csr_array((weights.reshape(-1), cols, ptr), shape=(n_rec, n_cols))

    wv = -speed * wd  # d/dt = -V d/dX at fixed time
    return (stencil(w_st, col_q, nX), stencil(wv, col_q, nX),
            stencil(w_st.astype(_DYN), col_d, n_t * nX), stencil(wv.astype(_DYN), col_d, n_t * nX))


def moving_load_field(time, contact_force, wheel_x, wheel_y, grid_x, grid_y, profile, speed, *, start_x=0.0,
                      f_max=None, r_min=CONTACT_RADIUS, green=None, green_duration=None,
                      points_per_wavelength=10.0):
    """Compute the surface field of a machine's moving contact loads on a receiver grid.

    The superposition of the moving loads of the module docstring: contact s at
    x_s(t) = start_x + V (t - t_0) + wheel_x[s], y = wheel_y[s], force F_s(t) = its mean (the
    static load: quasi-static part) plus the rest (dynamic part, the record taken as periodic,
    harmonics up to ``f_max``). Exact for the linear layered half-space (no Doppler or
    retardation approximation; the ground coupling of the patches is in the forces).

    Parameters
    ----------
    time : array_like
        Uniform times of the record, t_0 first [s].
    contact_force : array_like
        Total contact force of each contact, compression positive, shape (n_contacts, n_t)
        [N].
    wheel_x : array_like
        Position of each contact along the path relative to the machine's reference point,
        shape (n_contacts,) [m].
    wheel_y : array_like
        Lateral position of each contact, shape (n_contacts,) [m].
    grid_x : array_like
        Receiver coordinates along the path (1-D) [m].
    grid_y : array_like
        Receiver lateral coordinates (1-D) [m].
    {profile_speed}
    start_x : float, optional
        Position of the reference point at t_0 [m].
    f_max : float, optional
        Highest force harmonic kept (default: 40 Hz or the record's Nyquist frequency / 1.25,
        the lower) [Hz].
    {green_options}

    Returns
    -------
    MovingLoadField
        Displacement and velocity histories at the receivers, with their quasi-static parts.
    """
    profile = _check_profile(profile)
    v = check_speed(speed, profile)
    t, dt = _record(time)
    n_t = t.size
    T = n_t * dt
    F = np.atleast_2d(finite("contact_force", contact_force))
    wx = finite("wheel_x", wheel_x).ravel()
    wy = finite("wheel_y", wheel_y).ravel()
    if F.shape != (wx.size, n_t) or wy.size != wx.size:
        raise ValueError(f"contact_force must have shape (n_contacts, n_t) = ({wx.size}, {n_t}) and wheel_y "
                         f"{wx.size} entries; got {F.shape} and {wy.size}")
    gx = finite("grid_x", grid_x).ravel()
    gy = finite("grid_y", grid_y).ravel()
    if gx.size == 0 or gy.size == 0:
        raise ValueError("grid_x and grid_y must be non-empty")
    x0 = float(finite("start_x", start_x))
    r_min = positive_scalar("r_min", r_min)
    f_nyq = 0.5 / dt
    fm = min(40.0, f_nyq / 1.25) if f_max is None else positive_scalar("f_max", f_max)
    if fm >= f_nyq:
        raise ValueError(f"f_max = {fm:g} Hz must lie below the record's Nyquist frequency {f_nyq:g} Hz")
    n_q = int(math.floor(fm * T + 1e-9)) + 1
    # harmonics: c_0 = mean, c_q = 2/N rfft (one-sided amplitudes)
    C = np.fft.rfft(F, axis=1)[:, :n_q] * (2.0 / n_t)
    C[:, 0] = F.mean(axis=1)
    xs = x0 + v * (t - t[0])  # reference point (n_t,)
    Xmin = gx.min() - xs.max()
    Xmax = gx.max() - xs.min()
    tracks, track_of = np.unique(wy, return_inverse=True)
    y_far = float(np.abs(gy[:, None] - tracks[None, :]).max())
    extent = float(np.hypot(max(abs(Xmin), abs(Xmax)) + np.ptp(wx), y_far))
    band = _band(profile, v, fm, T, green_duration, r_min, points_per_wavelength, extent)
    # X grid of the reference point's frame (X = x - x_ref(t)); the contacts' offsets are made
    # whole multiples of its step, so one extended grid per track serves every contact on it
    dX, shift = _commensurate_step(wx, band.d_x)
    nX = int(math.ceil((Xmax - Xmin) / dX)) + 5
    X = Xmin - 2 * dX + np.arange(nX) * dX
    # ubar is needed at X - wheel_x: the extended grid X_ext[l] = X[0] - max(wheel_x) + l dX
    n_ext = nX + int(shift.max())
    X_ext = X[0] - (wx.min() + shift.max() * dX) + np.arange(n_ext) * dX
    r_hi = float(np.hypot(np.abs(X_ext).max() + abs(v) * band.t_g, y_far)) + 1.0
    with ThreadPoolExecutor(1) as pool:  # the table in a second thread, the stencils meanwhile
        table_job = pool.submit(_ImpulseTable, profile, band, r_min, r_hi, green)
        S_q, S_qv, S_d, S_dv = _stencils(gx, xs, X[0], dX, nX, v)
        table = table_job.result()
    disp = np.empty((n_t, gy.size, gx.size))
    vel = np.empty_like(disp)
    disp_qs = np.empty_like(disp)
    vel_qs = np.empty_like(disp)
    scale = np.full(n_q, 0.5 * n_t)
    scale[0] = 0.0  # the static load is the quasi-static part, summed apart
    i_omega = (2j * np.pi * np.arange(n_q) / T)[:, None]
    n_half = n_t // 2 + 1
    offs = (shift.max() - shift).astype(int)  # index of X[m] - wheel_x[s] on X_ext is m + offs[s]
    Cs = (C * scale)[:, :, None].astype(np.result_type(_DYN, 1j))  # dynamic amplitudes (q = 0: zero)
    n_thr = _workers()
    # rows per block: the spectra and histories of a block, 2 x rows x n_t x n_X values of
    # _DYN, about 24 MB each in single precision; at least one block per thread
    rows_per_block = max(1, min(int(3e6 // (n_t * nX)), -(-gy.size // n_thr)))
    shape = (n_t, gx.size)

    def block(j0):
        yb = gy[j0:j0 + rows_per_block]
        nb = yb.size
        # spectra of the displacement (rows 0..nb-1) and of its time derivative at fixed X
        # (rows nb..2nb-1): W[row, q, m] = sum_s c_s,q ubar(X_m - wheel_x[s], |y_row - y_s|; omega_q)
        W = np.zeros((2 * nb, n_half, nX), dtype=np.result_type(_DYN, 1j))
        Dq = np.zeros((nb, nX))  # the static loads' field (q = 0)
        tmp = np.empty((nb, n_q, nX), dtype=W.dtype)
        for k, yt in enumerate(tracks):
            U = _moving_frame(table, band, v, X_ext, np.abs(yb - yt), n_q, threads=1)
            for s in np.nonzero(track_of == k)[0]:
                Dq += U[:, 0, offs[s]:offs[s] + nX].real * C[s, 0].real
            U = U.astype(W.dtype)  # the dynamic part in the precision of its histories
            for s in np.nonzero(track_of == k)[0]:
                np.multiply(U[:, :, offs[s]:offs[s] + nX], Cs[s], out=tmp)
                W[:nb, :n_q] += tmp
            del U
        np.multiply(W[:nb, :n_q], i_omega, out=W[nb:, :n_q])
        B = scipy_fft.irfft(W, n=n_t, axis=1, workers=1).reshape(2 * nb, -1)  # (2 nb, n_t n_X)
        del W
        for r in range(nb):
            j = j0 + r
            uq = S_q @ Dq[r]
            vq = S_qv @ Dq[r]
            disp_qs[:, j] = uq.reshape(shape)
            vel_qs[:, j] = vq.reshape(shape)
            disp[:, j] = (uq + S_d @ B[r]).reshape(shape)
            vel[:, j] = (vq + (S_d @ B[nb + r] + S_dv @ B[r])).reshape(shape)

    _in_threads(block, range(0, gy.size, rows_per_block), n_thr)
    return MovingLoadField(time=t, x=gx, y=gy, displacement=disp, velocity=vel,
                           displacement_quasi_static=disp_qs, velocity_quasi_static=vel_qs,
                           speed=v, f_max=fm)


# ---------------------------------------------------------------------------
# screening
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Screening:
    """PPV map and its DIN 4150-3 / DIN 4150-2 screening (result of :func:`screening`).

    Parameters
    ----------
    ppv : numpy.ndarray
        Peak particle velocity (vertical), shape (n_y, n_x) [mm/s].
    dominant_frequency : numpy.ndarray
        Frequency of the largest velocity spectral amplitude, >= 1 Hz, shape (n_y, n_x) [Hz].
    guideline : numpy.ndarray
        DIN 4150-3 Table 1 foundation value at that frequency, shape (n_y, n_x) [mm/s].
    ratio : numpy.ndarray
        Ratio ppv / guideline, shape (n_y, n_x) [-].
    complies : numpy.ndarray of bool
        Whether ppv <= guideline, shape (n_y, n_x).
    kb_fmax : numpy.ndarray
        DIN 4150-2 KB_Fmax of the velocity, shape (n_y, n_x), or None when not asked [-].
    building_class : int
        DIN 4150-3 building class (1, 2 or 3).
    """

    ppv: np.ndarray
    dominant_frequency: np.ndarray
    guideline: np.ndarray
    ratio: np.ndarray
    complies: np.ndarray
    kb_fmax: np.ndarray
    building_class: int


def screening(field, *, building_class="residential", kb=False):
    """Screen a moving-load field: PPV map, dominant frequency and DIN 4150-3 (and DIN 4150-2 KB).

    Free-field vertical velocity against building-foundation guideline values: a screening
    indicator only (see :mod:`vsoil.assessment`). The dominant frequency is the peak of the
    Hann-windowed amplitude spectrum of each receiver's velocity above 1 Hz (the start of
    DIN 4150-3 Table 1).

    Parameters
    ----------
    field : MovingLoadField
        The field (:func:`moving_load_field`).
    building_class : int or str, optional
        DIN 4150-3 class, see :func:`vsoil.assessment.din4150_3_guideline`.
    kb : bool, optional
        Also compute DIN 4150-2 KB_Fmax per receiver (:func:`vsoil.assessment.kb_fmax`).

    Returns
    -------
    Screening
        PPV, dominant frequency, guideline, ratio, verdict and KB_Fmax maps.
    """
    v_mm = field.velocity * 1e3
    ppv = np.abs(v_mm).max(axis=0)
    n_t = field.time.size
    dt = float(field.time[1] - field.time[0])
    spec = np.abs(np.fft.rfft(v_mm * np.hanning(n_t)[:, None, None], axis=0))
    f = np.fft.rfftfreq(n_t, dt)
    spec[f < 1.0] = -1.0
    fd = np.maximum(f[np.argmax(spec, axis=0)], 1.0)
    cls = assessment._building_class(building_class)
    g = assessment.din4150_3_guideline(fd, cls)
    kbm = None
    if kb:
        fs = 1.0 / dt
        flat = v_mm.reshape(n_t, -1)
        kbm = np.array([assessment.kb_fmax(flat[:, i], fs) for i in range(flat.shape[1])]).reshape(ppv.shape)
    return Screening(ppv=ppv, dominant_frequency=fd, guideline=np.asarray(g), ratio=ppv / g,
                     complies=ppv <= g, kb_fmax=kbm, building_class=cls)


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
