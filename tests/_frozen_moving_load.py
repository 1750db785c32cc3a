"""FROZEN COPY of the fast path of vsoil/ground/moving_load.py at commit 02c8b7b (before the
speed-up of issue 20), kept only as the reference that tests/test_moving_load.py and
benchmarks/bench_moving_load.py measure the new code against. Not used by vsoil.

Verbatim except for this docstring, the imports, shortened docstrings and the public names it
takes from vsoil (the static settlement, the speed check, the field's result class).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import fft as scipy_fft

from vsoil.checks import finite, positive_scalar
from vsoil.ground import layered
from vsoil.ground.farfield import CONTACT_RADIUS, lagrange4_stencil
from vsoil.ground.moving_load import MovingLoadField, check_speed, slowest_rayleigh_speed, static_green

_PRECURSOR = 0.5


def _check_profile(profile):
    if not isinstance(profile, layered.LayeredHalfSpace):
        raise ValueError(f"profile must be a LayeredHalfSpace, got {type(profile).__name__}")
    return profile


@dataclass(frozen=True)
class _Band:
    """Frequencies and grids of one moving-load computation (all SI)."""

    record: float  # record length T: the harmonics are q / T [s]
    n_neg: int  # samples of the table at tau < 0 (precursor window)
    f_pass: float  # highest frequency of G the harmonics need (Doppler band) [Hz]
    f_stop: float  # end of the taper [Hz]
    dt_g: float  # time step of the impulse-response table [s]
    n_tau: int  # samples of the table over T_G
    t_g: float  # duration of the table [s]
    d_r: float  # step of the r table [m]
    d_x: float  # step of the moving-frame X grid [m]


def record_needed(extent, c_r):
    """The shortest force record (frozen copy)."""
    return (positive_scalar("extent", extent) / (0.7 * positive_scalar("c_r", c_r)) + 1.0) / (1.0 - _PRECURSOR)


def _band(profile, speed, f_max, record, green_duration, r_min, ppw, extent):
    c_r = slowest_rayleigh_speed(profile)
    mach = abs(speed) / c_r
    # Doppler band (ahead: f/(1 - M)) and the near-field (static-like) wavenumbers up to
    # ~1/r_min, swept past at V: omega = omega_0 + k V
    f_pass = f_max / (1.0 - mach) + abs(speed) / (2.0 * np.pi * r_min)
    f_stop = 1.25 * f_pass
    fs = 2.0 * f_stop * (1.0 + mach) * 1.05
    if green_duration is None:
        # long enough for the slowest waves (group speed taken as 0.7 c_R) to cross the
        # moving-frame distances, plus 1 s of ringing, after the precursor window
        t_need = record_needed(extent, c_r)
        if record < t_need:
            raise ValueError(
                f"the record ({record:.4g} s) is shorter than the impulse-response window the "
                f"distances need ({t_need:.4g} s: waves at 0.7 c_R = {0.7 * c_r:.4g} m/s crossing "
                f"{extent:.4g} m, plus 1 s, twice): pass a longer record, nearer receivers or "
                f"green_duration explicitly")
        t_g = record / max(1, int(record // t_need))
    else:
        t_g = positive_scalar("green_duration", green_duration)
        n = record / t_g
        if abs(n - round(n)) > 1e-9 * max(n, 1.0) or round(n) < 1:
            raise ValueError(f"green_duration {t_g:g} s must divide the record length {record:g} s")
    if f_pass < 3.0 / t_g:  # the static value is extrapolated from the bins 1, 2, 3 / T_G
        f_pass = 3.0 / t_g
        f_stop = 1.25 * f_pass
        fs = 2.0 * f_stop * (1.0 + mach) * 1.05
    n_tau = int(scipy_fft.next_fast_len(int(2 * math.ceil(0.5 * fs * t_g)), real=True))
    n_tau += n_tau % 2
    # grids: the shortest (Doppler-shortened) wavelength, and the layers' thickness (the static
    # part varies on that scale near the load)
    scale = 2.0 * min(profile.thickness) if profile.n_layers else np.inf
    d_r = min(c_r * (1.0 - mach) / f_stop, scale) / ppw
    d_x = min(c_r * (1.0 - mach) / f_pass, scale) / ppw
    n_neg = int(math.ceil(_PRECURSOR * n_tau))
    return _Band(record, n_neg, f_pass, f_stop, t_g / n_tau, n_tau, t_g, d_r, d_x)


class _ImpulseTable:
    """r h(r, tau) of the point load: per tau sample, on a fine uniform r grid."""

    #: refinement of the r grid for linear interpolation (cubic Lagrange upsampling once)
    FINE = 8

    def __init__(self, profile, band, r_lo, r_hi, green=None):
        dr = band.d_r
        nr = int(math.ceil((r_hi - r_lo) / dr)) + 4
        r0 = r_lo - dr
        rg = r0 + np.arange(nr) * dr
        rg[0] = max(rg[0], 0.5 * r_lo)  # one node below r_lo for the stencil, kept > 0
        nq = band.n_tau // 2 + 1
        fq = np.arange(nq) / band.t_g
        use = (fq > 0) & (fq <= band.f_stop)
        src = (lambda r, f: layered.point_load_table(r, f, profile)) if green is None else green
        G = np.asarray(src(rg, fq[use]), dtype=complex)
        # static value (the DC bin): Re G(0+), the mean of the limits from omega > 0 and
        # omega < 0 (F(-omega) = conj F(omega))
        if green is None:
            g0 = static_green(rg, profile).real
        else:
            g0 = np.asarray(green(rg, np.array([0.0])), dtype=complex)[:, 0].real
        Q = np.zeros((nr, nq), dtype=complex)
        Q[:, 0] = rg * g0
        Q[:, use] = rg[:, None] * G
        w = np.ones(nq)
        taper = (fq > band.f_pass) & (fq <= band.f_stop)
        w[taper] = 0.5 * (1.0 + np.cos(np.pi * (fq[taper] - band.f_pass) / (band.f_stop - band.f_pass)))
        w[fq > band.f_stop] = 0.0
        w[-1] = 0.0  # Nyquist bin
        Q *= w
        scale = band.n_tau / band.t_g  # continuous inverse transform (1/T_G) sum_q
        h = np.fft.irfft(Q, n=band.n_tau, axis=1) * scale  # r h(r, tau)
        # upsample r h (smooth, -> Re f_inf / 2 pi at r -> 0) by 4-point Lagrange onto a grid
        # FINE times finer, then linear interpolation (np.interp) per tau sample
        m = self.FINE
        rf = r0 + dr + np.arange((nr - 3) * m) * (dr / m)
        i, wl = lagrange4_stencil((rf - r0) / dr, nr)
        self.rf = rf
        self.h = np.ascontiguousarray(sum(wl[:, k, None] * h[i + k] for k in range(4)).T)
        self.n_tau = band.n_tau


def _moving_frame(table, band, speed, X, Yabs, n_q):
    """ubar at the harmonics omega_q = 2 pi q / T, q < n_q, shape (n_Y, n_X, n_q).

    ubar(X) = sum_k dt e^{-i omega_q tau_k} h(r(X + V tau_k, Y), tau_k) over the table's
    samples, tau from -n_neg dt to (n - n_neg - 1) dt (h is two-sided: see _PRECURSOR): the
    ascending samples zero-padded to the record length, one real FFT, times
    e^{i omega_q n_neg dt}.
    """
    n = band.n_tau
    n_neg = band.n_neg
    k = np.arange(n)
    tau = (k - n_neg) * band.dt_g
    col = np.mod(k - n_neg, n)  # table column (periodic in T_G) of each tau
    n_pad = int(round(band.record / band.t_g)) * n
    phase = np.exp(2j * np.pi * np.arange(n_q) * n_neg / n_pad) * band.dt_g
    U = np.empty((Yabs.size, X.size, n_q), dtype=complex)
    r_lo = table.rf[0]
    block = max(1, int(2e6 // (X.size * n)))
    for j0 in range(0, Yabs.size, block):
        y2 = Yabs[j0:j0 + block, None] ** 2
        nb = y2.shape[0]
        H = np.empty((n, nb, X.size))
        for kk in range(n):
            R = np.sqrt((X[None, :] + speed * tau[kk]) ** 2 + y2)
            np.maximum(R, r_lo, out=R)
            H[kk] = np.interp(R, table.rf, table.h[col[kk]])
            H[kk] /= R
        S = scipy_fft.rfft(H.reshape(n, -1), n=n_pad, axis=0, workers=-1)[:n_q] * phase[:, None]
        U[j0:j0 + nb] = S.T.reshape(nb, X.size, n_q)
    return U


def _record(time):
    t = finite("time", time).ravel()
    if t.size < 4:
        raise ValueError(f"time must have at least 4 samples, got {t.size}")
    dt = np.diff(t)
    if np.any(dt <= 0) or np.ptp(dt) > 1e-6 * dt.mean():
        raise ValueError("time must be uniformly spaced and increasing")
    return t, float(dt.mean())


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


def moving_load_field(time, contact_force, wheel_x, wheel_y, grid_x, grid_y, profile, speed, *, start_x=0.0,
                      f_max=None, r_min=CONTACT_RADIUS, green=None, green_duration=None,
                      points_per_wavelength=10.0):
    """The old moving_load_field (frozen copy; same arguments and result)."""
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
    table = _ImpulseTable(profile, band, r_min, r_hi, green)
    # stencil of every receiver at every time on the X grid (the same for all rows), with the
    # weights of the derivative d/dX of the interpolant (the velocity's -V d/dX part)
    Xq = gx[None, :] - xs[:, None]  # (n_t, n_x)
    pos = (Xq - X[0]) / dX
    i_st, w_st = lagrange4_stencil(pos, nX)
    sft = pos - (i_st + 1)
    wd = np.stack([-(3 * sft**2 - 6 * sft + 2) / 6, (3 * sft**2 - 4 * sft - 1) / 2,
                   -(3 * sft**2 - 2 * sft - 2) / 2, (3 * sft**2 - 1) / 6], axis=-1) / dX
    nn = np.arange(n_t)[:, None]
    disp = np.empty((n_t, gy.size, gx.size))
    vel = np.empty_like(disp)
    disp_qs = np.empty_like(disp)
    vel_qs = np.empty_like(disp)
    scale = np.full(n_q, 0.5 * n_t)
    scale[0] = 0.0  # the static load is the quasi-static part, summed apart
    i_omega = 2j * np.pi * np.arange(n_q) / T
    n_half = n_t // 2 + 1
    offs = (shift.max() - shift).astype(int)  # index of X[m] - wheel_x[s] on X_ext is m + offs[s]
    rows_per_block = max(1, int(2e6 // (nX * n_q * tracks.size)))

    def gather(B, weights, time_dependent):
        """sum_k4 w B at the stencils for each set of weights, (n_t, n_rows, n_x) each.

        B is (n_rows, n_X, n_t) (time dependent) or (n_X, n_rows); the values at the stencil
        nodes are picked once for all weight sets.
        """
        out = [0.0] * len(weights)
        for k4 in range(4):
            if time_dependent:
                Bk = B[:, i_st + k4, nn].transpose(1, 0, 2)  # (n_t, n_rows, n_x)
            else:
                Bk = B[i_st + k4].transpose(0, 2, 1)
            for m, w in enumerate(weights):
                out[m] = out[m] + w[..., k4][:, None, :] * Bk
        return out

    for j0 in range(0, gy.size, rows_per_block):
        yb = gy[j0:j0 + rows_per_block]
        D = np.zeros((yb.size, nX, n_q), dtype=complex)
        for k, yt in enumerate(tracks):
            U = _moving_frame(table, band, v, X_ext, np.abs(yb - yt), n_q)
            for s in np.nonzero(track_of == k)[0]:
                D += U[:, offs[s]:offs[s] + nX, :] * C[s][None, None, :]
        # quasi-static part (q = 0): steady in the moving frame, d/dt = -V d/dX
        Bq = np.ascontiguousarray(D[:, :, 0].real.T)  # (n_X, n_rows)
        uq, vq = gather(Bq, (w_st, wd), False)
        vq *= -v
        # dynamic part: the harmonics q >= 1 summed by one inverse FFT per (X, row) node;
        # d/dt = (i omega at fixed X) - V d/dX
        W = np.zeros((yb.size, nX, n_half), dtype=complex)
        W[:, :, :n_q] = D * scale
        Bd = scipy_fft.irfft(W, n=n_t, axis=2, workers=-1)  # (n_rows, n_X, n_t)
        W[:, :, :n_q] *= i_omega
        Bt = scipy_fft.irfft(W, n=n_t, axis=2, workers=-1)
        ud, dud = gather(Bd, (w_st, wd), True)
        vd = gather(Bt, (w_st,), True)[0] - v * dud
        sl = slice(j0, j0 + yb.size)
        disp_qs[:, sl] = uq
        vel_qs[:, sl] = vq
        disp[:, sl] = uq + ud
        vel[:, sl] = vq + vd
    return MovingLoadField(time=t, x=gx, y=gy, displacement=disp, velocity=vel,
                           displacement_quasi_static=disp_qs, velocity_quasi_static=vel_qs,
                           speed=v, f_max=fm)
