"""The moving-frame Green's function of the layered half-space, by convolution of its impulse response.

For a vertical harmonic point load e^{i omega_0 t} moving at speed V along x on the surface of
the layered half-space, the vertical displacement (positive downwards, the convention of
:mod:`vsoil.ground.layered`) is steady in the load's frame, u = e^{i omega_0 t} ubar(x - V t, y),

.. math::
   \\bar u(X, Y; \\omega_0) = \\int_0^\\infty e^{-i\\omega_0\\tau}\\,
   h\\Big(\\sqrt{(X + V\\tau)^2 + Y^2},\\ \\tau\\Big)\\,d\\tau ,

h(r, tau) the impulse response of the ground to a vertical surface point force [m/(N s)] (the
inverse Fourier transform of the Green's function G(r, omega) of
:func:`vsoil.ground.layered.point_load_table`, time factor e^{+i omega t}): the convolution of
the layered transfer function with the moving load (Lombaert, Degrande & Clouteau [1]_). The
integral is singular when V reaches a speed at which waves travel along the surface (the
Rayleigh speed of the top layer or of the slowest layer): such speeds are refused
(:func:`check_speed`). The static settlement (the DC bin of the table) is
:func:`static_green`, its own Hankel transform of the static flexibility (Kausel & Roesset's
stiffness matrices [2]_). The independent second method, the frequency-wavenumber integral at
the Doppler-shifted frequencies, is :mod:`vsoil.ground.moving_kspace`; the field of a
machine's contacts on a receiver grid is :mod:`vsoil.ground.moving_field`.

Numerics of :func:`moving_frame_green` (and of the field built on it):

* r G(r, omega) is tabulated by :func:`vsoil.ground.layered.point_load_table` on a uniform r
  grid (steps of a tenth of the shortest wavelength and of 2 h_min) at the frequencies q / T_G
  up to f_stop, the DC bin from :func:`static_green` (Re G(0+)), tapered by a raised cosine
  above the band f_pass = f_max/(1 - V/c_R) + V/(2 pi r_min) the Doppler-shifted harmonics
  need, and turned into r h(r, tau) by one inverse real FFT per r (then upsampled 8 times in r
  by 4-point Lagrange interpolation, :func:`vsoil.ground.farfield.lagrange4_stencil`, for
  linear interpolation);
* for each |Y| and the X grid, H(X, tau) = h(r(X + V tau, Y), tau) over tau in
  [-T_G/2, T_G/2) (h is two-sided: the hysteretic, sgn omega, damping and the band limit), then
  one real FFT over tau (zero-padded from T_G to the record length T) gives :math:`\\bar u` at
  every harmonic q / T. The table is read by linear interpolation on its uniform fine r grid,
  the node found by division (the value ``numpy.interp`` gives), a few taus at a time so that
  the arrays stay in cache; the |Y| values are shared out to the cores (threads, each writing
  its own rows: the numbers do not depend on their count).

Accuracy and speed are measured in ``tests/test_moving_load.py``,
``benchmarks/bench_moving_load.py`` and ``docs/moving_load.md``.

References
----------
.. [1] G. Lombaert, G. Degrande, D. Clouteau, "Numerical modelling of free field
   traffic-induced vibrations", Soil Dyn. Earthq. Eng. 19 (2000) 473-488 (moving load on a
   layered half-space in the frequency-wavenumber domain).
.. [2] E. Kausel, J. M. Roesset, "Stiffness matrices for layered soils", Bull. Seismol. Soc.
   Am. 71(6) (1981) 1743-1761 (the layered flexibility F(k, omega)).
"""

from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
from scipy import fft as scipy_fft
from scipy import special

from vsoil._docstrings import expand_module, library
from vsoil.checks import finite, positive_scalar
from vsoil.ground import layered
from vsoil.ground.farfield import CONTACT_RADIUS, lagrange4_stencil
from vsoil.ground.soil import rayleigh_speed

#: Docstring entries shared by the moving-load functions.
_DOCS = library(r"""
.. profile_speed
profile : LayeredHalfSpace
    The ground (:class:`vsoil.ground.layered.LayeredHalfSpace`).
speed : float
    Speed V of the load along +x (negative: along -x), |V| below the slowest Rayleigh speed
    (:func:`vsoil.ground.moving_green.check_speed`) [m/s].
.. green_options
r_min : float, optional
    Distances below this are clamped to it (the point-load field is singular at r = 0;
    default the contact radius ``vsoil.ground.farfield.CONTACT_RADIUS``, 0.178 m) [m].
green : callable, optional
    Replaces :func:`vsoil.ground.layered.point_load_table` (and
    :func:`vsoil.ground.moving_green.static_green` at f = 0)
    as the source of G(r, f): called as ``green(r, f)`` with 1-D arrays, returns u_z/P of shape
    (len(r), len(f)) [m/N]; e.g. Lamb's solution for a check. ``profile`` still gives the
    speeds.
green_duration : float, optional
    Duration T_G of the tabulated impulse response, a divisor of the record length (default
    the shortest divisor covering twice the time the slowest waves, 0.7 c_R, take to cross the
    largest load-receiver distance, plus 1 s; a shorter record is refused) [s].
points_per_wavelength : float, optional
    Grid nodes in r and X per shortest (Doppler-shortened) Rayleigh wavelength [-].
""")

__all__ = [
    "check_speed",
    "moving_frame_green",
    "record_needed",
    "slowest_rayleigh_speed",
    "static_green",
]


# ---------------------------------------------------------------------------
# speeds
# ---------------------------------------------------------------------------


def _check_profile(profile):
    if not isinstance(profile, layered.LayeredHalfSpace):
        raise ValueError(f"profile must be a LayeredHalfSpace, got {type(profile).__name__}")
    return profile


def slowest_rayleigh_speed(profile):
    """Compute the slowest Rayleigh speed of the layers, each taken as a half-space.

    The fundamental Rayleigh mode of a layered profile travels at the top layer's c_R at short
    wavelengths and never slower than the slowest of these speeds (a buried soft layer guides
    waves at no less than its own c_R); a load moving at this speed meets the singularity of the
    moving-load integral.

    Parameters
    ----------
    profile : LayeredHalfSpace
        The ground.

    Returns
    -------
    float
        Slowest Rayleigh speed min_j c_R(c_P,j, c_S,j) [m/s].
    """
    profile = _check_profile(profile)
    return float(min(float(rayleigh_speed(cp, cs)) for cp, cs in zip(profile.c_p, profile.c_s)))


def check_speed(speed, profile):
    """Return the speed as a float, or refuse one at or above the slowest Rayleigh speed.

    Parameters
    ----------
    speed : float
        Speed V of the load (either sign) [m/s].
    profile : LayeredHalfSpace
        The ground.

    Returns
    -------
    float
        ``speed`` [m/s].

    Raises
    ------
    ValueError
        If ``speed`` is not finite, or |V| >= the slowest Rayleigh speed
        (:func:`slowest_rayleigh_speed`): the moving-load integral is singular there.
    """
    v = float(finite("speed", speed))
    c_r = slowest_rayleigh_speed(profile)
    c_s = min(profile.c_s)
    if abs(v) >= c_r:
        raise ValueError(
            f"speed |V| = {abs(v):g} m/s is at or above the slowest Rayleigh speed c_R = {c_r:.4g} m/s "
            f"of the profile (slowest c_S = {c_s:.4g} m/s): the moving-load integral is singular "
            f"there (Mach number V/c_R = {abs(v) / c_r:.3g} >= 1); sub-Rayleigh speeds only")
    return v


# ---------------------------------------------------------------------------
# the stationary impulse-response table
# ---------------------------------------------------------------------------


def _moduli(profile, j):
    """Complex P-wave and shear moduli M*, G* of layer j (P-wave loss factor eta_p where the
    profile has one, else eta) [Pa]."""
    eta_s = profile.eta[j]
    eta_p = getattr(profile, "eta_p", None)
    eta_p = eta_s if eta_p is None else eta_p[j]
    rho = profile.rho[j]
    return rho * profile.c_p[j] ** 2 * (1.0 + 1j * eta_p), rho * profile.c_s[j] ** 2 * (1.0 + 1j * eta_s)


def _static_asymptote_complex(profile):
    """f_inf / (2 pi) for omega > 0: f_inf = M*/(2 G* (M* - G*)) of the top layer [m/N]."""
    return complex(_medium_flexibility(profile, 0) / (2.0 * np.pi))


#: Fraction of the impulse-response window at tau < 0 [-]: the hysteretic (sgn omega) damping
#: and the band limit make h two-sided; half the window (measured: 0.1 and 0.3 lose accuracy).
_PRECURSOR = 0.5


def _medium_flexibility(profile, j):
    """k F(k) of layer j as a half-space in the static limit, M*/(2 G* (M* - G*)) = (1 - nu)/G* [m^2/N]."""
    M, G = _moduli(profile, j)
    return M / (2.0 * G * (M - G))


def static_green(distance, profile):
    """Compute the static surface settlement per unit vertical point force on the layered half-space.

    .. math::
       \\frac{u_z(r)}{P} = \\frac{1}{2\\pi}\\int_0^\\infty k F_s(k)\\,J_0(kr)\\,dk,\\qquad
       k F_s = A(k) + \\rho(k),\\quad A = f_\\infty - (f_\\infty - f_{hs}) e^{-a k},

    with F_s the static limit of :func:`vsoil.ground.layered.surface_flexibility` (quadratic
    extrapolation in omega^2 from omega = 0.05, 0.1, 0.15 c_min k, measured 4e-7 for one
    medium; far lower frequencies lose digits in the nearly degenerate stiffness matrices),
    f_inf and f_hs, M*/(2 G* (M* - G*)) of the top layer and of the half-space, its limits for
    k -> infinity and k -> 0, a the depth of the half-space. A is transformed in closed form
    (int J_0 dk = 1/r, int e^{-ak} J_0 dk = 1/sqrt(a^2 + r^2)), the remainder rho (zero at
    k = 0, decaying like e^{-2 k h_1}) by the trapezoidal rule up to 15/min(h, a) (e^{-30}),
    steps of min(1/8 period of J_0(k max r), 0.02/a). Boussinesq's (1 - nu)/(2 pi G r) for one
    medium. (The wavenumber paths of :func:`vsoil.ground.layered.point_load_table` are not
    built for frequencies far below 0.1 Hz.)

    Parameters
    ----------
    distance : array_like
        Distances r > 0 (1-D) [m].
    profile : LayeredHalfSpace
        The ground.

    Returns
    -------
    numpy.ndarray
        Settlement per unit force u_z/P, complex (the loss factors make the moduli complex),
        shape of ``distance`` [m/N].
    """
    profile = _check_profile(profile)
    r = np.asarray(finite("distance", distance, minimum=0.0, strict=True), dtype=float)
    f_inf = _medium_flexibility(profile, 0)
    f_hs = _medium_flexibility(profile, -1)
    out = f_inf / r
    if profile.n_layers:
        a = float(sum(profile.thickness))
        out = out - (f_inf - f_hs) / np.sqrt(a * a + r * r)
        k_end = 15.0 / min(min(profile.thickness), a)
        dk = min(2.0 * np.pi / (8.0 * float(r.max())), 0.02 / a)
        k = np.arange(1, int(math.ceil(k_end / dk)) + 1) * dk
        c_min = min(profile.c_s)
        kF = np.empty(k.size, dtype=complex)
        # blocks of k sharing three small frequencies, omega / (c_min k_block) = 0.05, 0.1, 0.15,
        # and quadratic extrapolation in omega^2 to 0 (F depends on omega through omega^2 / c*^2
        # only; weights 1.5, -0.6, 0.1); far smaller frequencies lose digits in the nearly
        # degenerate stiffness matrices
        lo = 0
        while lo < k.size:
            hi = int(np.searchsorted(k, 1.05 * k[lo], side="right"))
            f = 0.05 * c_min * k[lo] / (2.0 * np.pi)
            kb = k[lo:hi]
            kF[lo:hi] = kb * (1.5 * layered.surface_flexibility(kb, f, profile)
                              - 0.6 * layered.surface_flexibility(kb, 2.0 * f, profile)
                              + 0.1 * layered.surface_flexibility(kb, 3.0 * f, profile))
            lo = hi
        rho = kF - (f_inf - (f_inf - f_hs) * np.exp(-a * k))
        rho[-1] *= 0.5  # trapezoid end (rho(0) = 0 at the other end)
        flat = r.ravel()
        acc = np.zeros(flat.size, dtype=complex)
        for i0 in range(0, k.size, 2048):
            kb = k[i0:i0 + 2048]
            acc += special.j0(np.outer(flat, kb)) @ rho[i0:i0 + 2048]
        out = out + (acc * dk).reshape(r.shape)
    return out / (2.0 * np.pi)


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
    """Compute the shortest force record :func:`moving_load_field` takes for given distances.

    The impulse-response window T_G: long enough for the slowest waves (group speed taken as
    0.7 c_R) to cross the moving-frame load-receiver distances, plus 1 s of ringing, after the
    precursor window (:data:`_PRECURSOR` of it); the record must be at least T_G long.

    Parameters
    ----------
    extent : float
        Largest load-receiver distance in the frame of the moving loads [m].
    c_r : float
        Rayleigh speed of the slowest layer [m/s].

    Returns
    -------
    float
        The shortest record length [s].
    """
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
        # static value (the DC bin): Re G(0+), the mean of the limits from omega > 0 and
        # omega < 0 (F(-omega) = conj F(omega)); computed beside the dynamic table
        if green is None:
            with ThreadPoolExecutor(1) as pool:
                static = pool.submit(static_green, rg, profile)
                G = np.asarray(layered.point_load_table(rg, fq[use], profile), dtype=complex)
                g0 = static.result().real
        else:
            G = np.asarray(green(rg, fq[use]), dtype=complex)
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
        hf = sum(wl[:, k, None] * h[i + k] for k in range(4)).T  # (n_tau, n_rf)
        # rows in the order of tau_k = (k - n_neg) dt (the table is periodic in T_G): the
        # sample (tau_k, r_j) sits at k n_rf + j, and one tau's radii are read in order
        hf = np.ascontiguousarray(hf[np.mod(np.arange(band.n_tau) - band.n_neg, band.n_tau)])
        self.r_lo = float(rf[0])
        self.r_top = float(rf[-1])
        self.inv_step = m / dr  # 1 / step of the fine grid [1/m]
        self.h = hf
        # increments to the next node (zero at the last: the value is held beyond it)
        self.dh = np.zeros_like(hf)
        self.dh[:, :-1] = hf[:, 1:] - hf[:, :-1]
        self.n_tau = band.n_tau


#: Samples per chunk of the interpolation in :func:`_moving_frame` (a few arrays of this size
#: stay in a core's L2 cache).
_CHUNK = 16384


def _workers():
    """Threads for the block loops: the cores this process may use [-]."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on every platform
        return max(1, os.cpu_count() or 1)


def _in_threads(fn, jobs, threads):
    """Run ``fn(job)`` for every job, in ``threads`` threads (each job writes its own slice)."""
    jobs = list(jobs)
    n_thr = min(_workers() if threads is None else int(threads), len(jobs))
    if n_thr <= 1:
        for job in jobs:
            fn(job)
        return
    with ThreadPoolExecutor(n_thr) as pool:
        for _ in pool.map(fn, jobs):
            pass


def _moving_frame(table, band, speed, X, Yabs, n_q, threads=None):
    """ubar at the harmonics omega_q = 2 pi q / T, q < n_q, shape (n_Y, n_q, n_X).

    ubar(X) = sum_k dt e^{-i omega_q tau_k} h(r(X + V tau_k, Y), tau_k) over the table's
    samples, tau from -n_neg dt to (n - n_neg - 1) dt (h is two-sided: see _PRECURSOR): the
    ascending samples zero-padded to the record length, one real FFT, times
    e^{i omega_q n_neg dt}. The table is read by linear interpolation on its uniform fine r
    grid (the value ``np.interp`` gives, the node found by division instead of a search), a
    few taus at a time (arrays that stay in cache); the |Y| values are shared out to
    ``threads`` threads (default: every core of the process).
    """
    n = band.n_tau
    n_neg = band.n_neg
    tau = (np.arange(n) - n_neg) * band.dt_g
    n_pad = int(round(band.record / band.t_g)) * n
    phase = np.exp(2j * np.pi * np.arange(n_q) * n_neg / n_pad)[:, None] * band.dt_g
    U = np.empty((Yabs.size, n_q, X.size), dtype=complex)
    xi2 = (X[None, :] + speed * tau[:, None]) ** 2  # (n, n_X): (X + V tau)^2
    n_rf = table.h.shape[1]
    k_off = (np.arange(n) * n_rf)[:, None]  # start of each tau's row in the flat table
    ck = max(1, _CHUNK // X.size)  # taus per chunk
    r_lo, inv = table.r_lo, table.inv_step
    top = bool(Yabs.size) and float(np.sqrt(xi2.max() + float(np.max(Yabs)) ** 2)) >= table.r_top

    def rows(js):
        H = np.zeros((n_pad, X.size))  # rows n.. stay zero (the padding)
        for j in js:
            y2 = float(Yabs[j]) ** 2
            low = Yabs[j] < r_lo  # distances below r_lo occur (clamped to it)
            for k0 in range(0, n, ck):
                k1 = min(k0 + ck, n)
                R = xi2[k0:k1] + y2
                np.sqrt(R, out=R)
                if low:
                    np.maximum(R, r_lo, out=R)
                s = R - r_lo
                s *= inv
                i = s.astype(np.intp)
                if top:
                    np.minimum(i, n_rf - 1, out=i)
                s -= i
                i += k_off[k0:k1]
                Hc = H[k0:k1]
                np.take(table.h, i, out=Hc)
                d = np.take(table.dh, i)
                d *= s
                Hc += d
                Hc /= R
            S = scipy_fft.rfft(H, axis=0, workers=1)
            np.multiply(S[:n_q], phase, out=U[j])

    n_thr = max(1, min(_workers() if threads is None else int(threads), Yabs.size))
    _in_threads(rows, [range(i, Yabs.size, n_thr) for i in range(n_thr)], n_thr)
    return U


# ---------------------------------------------------------------------------
# moving-frame Green's function (harmonic moving load)
# ---------------------------------------------------------------------------


def moving_frame_green(X, Y, frequency, profile, speed, *, duration=None, r_min=CONTACT_RADIUS, green=None,
                       green_duration=None, points_per_wavelength=10.0):
    """Compute the steady field of a unit harmonic point load moving at constant speed, in its own frame.

    For the vertical load e^{i omega_0 t} at (V t, 0) the surface displacement is
    u = e^{i omega_0 t} ubar(x - V t, y) with (module docstring)

    .. math::
       \\bar u(X, Y; \\omega_0) = \\int_0^\\infty e^{-i\\omega_0\\tau}\\,
       h\\big(\\sqrt{(X + V\\tau)^2 + Y^2},\\tau\\big)\\,d\\tau ,

    h the layered impulse response; the instantaneous part Re(f_inf)/(2 pi r) included. For
    V = 0 it is the stationary Green's function G(r, f) of
    :func:`vsoil.ground.layered.point_load_displacement`.

    Parameters
    ----------
    X : array_like
        Positions along the path relative to the load (1-D; > 0 ahead of a load moving
        along +x) [m].
    Y : array_like
        Lateral offsets (1-D) [m].
    frequency : float
        Load frequency f_0 >= 0 (0: the moving static load, the quasi-static field) [Hz].
    {profile_speed}
    duration : float, optional
        Record length T the frequency is a harmonic of (f_0 T an integer); default the
        shortest such T covering the impulse-response window the distances need [s].
    {green_options}

    Returns
    -------
    numpy.ndarray
        Moving-frame field ubar, complex, shape (len(Y), len(X)), displacement along the
        load per unit force [m/N].
    """
    profile = _check_profile(profile)
    v = check_speed(speed, profile)
    Xa = finite("X", X).ravel()
    Ya = finite("Y", Y).ravel()
    f0 = float(finite("frequency", frequency, minimum=0.0))
    r_min = positive_scalar("r_min", r_min)
    Yabs = np.abs(Ya)
    extent = float(np.hypot(np.abs(Xa).max(), Yabs.max()))
    if duration is None:
        t_need = record_needed(extent, slowest_rayleigh_speed(profile))
        duration = t_need if f0 == 0 else math.ceil(t_need * f0) / f0
    T = positive_scalar("duration", duration)
    q = f0 * T
    if abs(q - round(q)) > 1e-6:
        raise ValueError(f"frequency {f0:g} Hz times duration {T:g} s must be an integer")
    q = int(round(q))
    band = _band(profile, v, max(f0, 1.0 / T), T, green_duration, r_min, points_per_wavelength, extent)
    r_hi = float(np.sqrt((np.abs(Xa).max() + abs(v) * band.t_g) ** 2 + Yabs.max() ** 2)) + 1.0
    table = _ImpulseTable(profile, band, r_min, r_hi, green)
    U = _moving_frame(table, band, v, Xa, Yabs, q + 1)
    return U[:, q, :]


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
