"""Wayside vibration maps of a vehicle passage on the half-space: rms, peak and PPV on a receiver grid.

The contact-force PSD S_FF of the vehicle radiates through the hybrid point-load Green's
function of :mod:`vsoil.ground.lamb` (Lamb's problem [1]_ exact near the load, eq (47)'s
Rayleigh wave far, App. C damping): the displacement and velocity PSDs at each receiver are
|G(r, f)|^2 S_FF(f), tabulated in distance and interpolated to the grid
(:func:`wayside_map`; :func:`wayside_map_reference` by brute force), with the peak over the
passage and the Davenport [2]_ peak factor for the PPV; :func:`doppler_check` measures what
the quasi-static source position leaves out. Time convention e^{+i omega t}.

References
----------
.. [1] H. Lamb, "On the propagation of tremors over the surface of an
   elastic solid", Phil. Trans. R. Soc. Lond. A 203 (1904) 1-42.
.. [2] A. G. Davenport, "Note on the distribution of the largest
   value of a random function with application to gust loading", Proc. Inst.
   Civ. Eng. 28 (1964) 187-196.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy import special
from scipy.interpolate import CubicSpline

from vsoil._docstrings import expand_module
from vsoil.checks import finite, nonnegative, positive
from vsoil.ground.lamb import (
    BLEND,
    CONTACT_RADIUS,
    _DOCS,
    _EULER_GAMMA,
    _blend_weight,
    _eta_values,
    _medium,
    _nu_from_speeds,
    _switch_r0,
    normalized_point_load,
    normalized_rayleigh_pole,
)
from vsoil.ground.soil import rayleigh_speed

__all__ = ["WaysideMap", "doppler_check", "wayside_map", "wayside_map_reference"]


# --------------------------------------------------------------------------
# tabulated |g|^2 for fast maps
# --------------------------------------------------------------------------
_TABLE_STEP = 0.05  # spacing in r0 of the |g|^2 spline [-]


@lru_cache(maxsize=16)
def _g2_spline(nu, r0_switch):
    """Cubic spline of |g_hybrid(r0)|^2 on 0 <= r0 <= 1.25 r0_switch (step ~0.05)."""
    r0_end = BLEND * r0_switch
    r0 = np.linspace(0.0, r0_end, max(int(np.ceil(r0_end / _TABLE_STEP)) + 1, 4))
    return CubicSpline(r0, _g2(r0, nu, r0_switch, exact=True))


def _g2(r0, nu, r0_switch, exact=False):
    """|g(r0)|^2 of the hybrid: exact (or its spline) inside, blend, Rayleigh pole beyond."""
    out = np.empty(r0.shape)
    far = r0 >= BLEND * r0_switch
    near = ~far
    med = _medium(nu)
    x = med.s_r * r0[far]
    out[far] = (0.5 * r0[far] * med.residue) ** 2 * (special.j0(x) ** 2 + special.y0(x) ** 2)
    if not np.any(near):
        return out
    if exact:
        rn = r0[near]
        w = _blend_weight(rn, r0_switch)
        g = (1.0 - w) * normalized_point_load(rn, nu)
        mid = w > 0
        g[mid] += w[mid] * normalized_rayleigh_pole(rn[mid], nu)
        out[near] = np.abs(g) ** 2
    else:
        out[near] = _g2_spline(nu, r0_switch)(r0[near])
    return out


def _green2(r, frequency, eta_f, *, nu, mu, c_s, c_r, r0_switch, exact=False):
    """|G(r, f)|^2 e^{-2 alpha r} on an outer grid r (n_r,) x f (n_f,) [m^2/N^2]."""
    r0 = 2.0 * np.pi * np.multiply.outer(r, frequency) / c_s
    damp = np.exp(-np.multiply.outer(r, eta_f * 2.0 * np.pi * frequency / c_r))
    return _g2(r0, nu, r0_switch, exact) * damp / (mu * r[:, None]) ** 2


# --------------------------------------------------------------------------
# wayside maps
# --------------------------------------------------------------------------
@dataclass
class WaysideMap:
    """Wayside vibration maps on a receiver grid, shape (len(x), len(y)).

    Parameters
    ----------
    x : numpy.ndarray
        Receiver coordinates along the path [m].
    y : numpy.ndarray
        Receiver coordinates from the path [m].
    displacement_rms : numpy.ndarray
        RMS vertical displacement with the vehicle at ``vehicle_x`` [m].
    velocity_rms : numpy.ndarray
        RMS vertical particle velocity with the vehicle at ``vehicle_x`` [m/s].
    peak_displacement_rms : numpy.ndarray
        Maximum over the passage of the (quasi-static, running) displacement rms [m].
    peak_velocity_rms : numpy.ndarray
        Maximum over the passage of the velocity rms [m/s].
    ppv : numpy.ndarray
        Peak-particle-velocity estimate :term:`PPV` = peak_factor x
        peak_velocity_rms [m/s].
    peak_factor : numpy.ndarray
        Davenport (1964) Gaussian peak factor [-].
    effective_duration : numpy.ndarray
        T_eff = int v_rms^2 dt / max v_rms^2 over the passage [s].
    mach : float
        V / c_R [-].
    interpolation_error : float
        Maximum relative error of the log-log distance interpolation of the rms,
        estimated at the table mid-points (nan if not estimated) [-].
    """

    x: np.ndarray
    y: np.ndarray
    displacement_rms: np.ndarray
    velocity_rms: np.ndarray
    peak_displacement_rms: np.ndarray
    peak_velocity_rms: np.ndarray
    ppv: np.ndarray
    peak_factor: np.ndarray
    effective_duration: np.ndarray
    mach: float
    interpolation_error: float


def _spectrum_inputs(frequency, force_spectrum, eta):
    frequency = positive("frequency", frequency)
    if frequency.ndim != 1 or frequency.size < 2 or np.any(np.diff(frequency) <= 0):
        raise ValueError("frequency must be a 1-D strictly increasing array of > 1 values")
    s_ff = nonnegative("force_spectrum", force_spectrum)
    if s_ff.shape != frequency.shape:
        raise ValueError("force_spectrum must have the shape of frequency")
    return frequency, s_ff, np.array(_eta_values(eta, frequency), dtype=float)


def _davenport(nu0_t):
    """Davenport peak factor sqrt(2 ln nT) + gamma_E / sqrt(2 ln nT), nT clamped at e."""
    q = np.sqrt(2.0 * np.log(np.maximum(nu0_t, np.e)))
    return q + _EULER_GAMMA / q


def _moment_tables(r, frequency, s_ff, eta_f, pars, chunk_rows, green=None):
    """m0 of displacement, m0 and m2 of velocity on the distance grid r."""
    w2 = (2.0 * np.pi * frequency) ** 2
    m = np.empty((3, r.size))
    for lo in range(0, r.size, chunk_rows):
        if green is None:
            g2 = _green2(r[lo:lo + chunk_rows], frequency, eta_f, **pars)
        else:
            g2 = np.abs(np.asarray(green(r[lo:lo + chunk_rows], frequency))) ** 2
        m[:, lo:lo + chunk_rows] = _psd_moments(g2 * s_ff, frequency, w2)
    return m


def _psd_moments(psd, frequency, w2):
    """int S df, int w^2 S df, int w^2 f^2 S df of displacement-PSD rows (``psd`` is overwritten)."""
    m0 = np.trapezoid(psd, frequency, axis=1)
    psd *= w2
    m1 = np.trapezoid(psd, frequency, axis=1)
    psd *= frequency**2
    return m0, m1, np.trapezoid(psd, frequency, axis=1)


def _sparse_table(v):
    levels = [v]
    k = 1
    while 2 * k <= v.size:
        prev = levels[-1]
        levels.append(np.maximum(prev[:-k], prev[k:]))
        k *= 2
    return levels


def _range_max(levels, lo, hi):
    """max(v[lo..hi]) (inclusive) for index arrays lo <= hi."""
    length = hi - lo + 1
    j = np.floor(np.log2(np.maximum(length, 1))).astype(int)
    out = np.empty(lo.shape)
    for jj in np.unique(j):
        sel = j == jj
        lev = levels[jj]
        out[sel] = np.maximum(lev[lo[sel]], lev[hi[sel] - 2**jj + 1])
    return out


def _media(c_p, c_s, rho, speed, switch_wavelengths):
    c_p, c_s, nu = _nu_from_speeds(c_p, c_s)
    rho = float(positive("rho", rho))
    speed = float(positive("speed", speed))
    c_r = float(rayleigh_speed(c_p, c_s))
    pars = dict(nu=nu, mu=rho * c_s**2, c_s=c_s, c_r=c_r,
                r0_switch=_switch_r0(nu, switch_wavelengths))
    return pars, speed, c_r


def wayside_map(x, y, frequency, force_spectrum, *, speed, c_p, c_s, rho, eta=0.0,
                vehicle_x=0.0, passage=None, min_distance=CONTACT_RADIUS,
                switch_wavelengths=None, n_r=1024, chunk_rows=128,
                estimate_interpolation_error=True, green=None):
    r"""Compute wayside vibration maps for a vehicle passing along the x axis (vectorised).

    Parameters
    ----------
    {map_inputs}
    n_r : int, optional
        Points of the log-spaced distance table.
    chunk_rows : int, optional
        Distance rows per chunk of the (n_r x n_f) table (bounds memory to about
        ``chunk_rows * n_f * 8 * 4`` bytes).
    estimate_interpolation_error : bool, optional
        Also evaluate the table at its mid-points to estimate the error.
    green : callable, optional
        ``green(r, f)`` -> the surface Green's function u_z/P on the distances ``r`` x
        frequencies ``f`` (complex array of that shape, material damping included) in
        place of the homogeneous half-space's :func:`vsoil.ground.lamb.hybrid_point_load` and the App. C
        factor, e.g. a layered ground's (:func:`vsoil.ground.layered.point_load_table`);
        ``c_p``, ``c_s`` then serve only the Mach number and ``eta`` is not used [m/N].

    Returns
    -------
    WaysideMap
        RMS, passage-peak and PPV maps on the receiver grid.

    Notes
    -----
    Moving-source approximation: *quasi-static source position*. At each vehicle
    position x_v the receiver sees a stationary random field with

    .. math::
       \sigma_u^2(r) = \int |G(r,f)|^2 e^{-\eta k_R r} S_{FF}(f)\,df,\qquad
       \sigma_v^2(r) = \int (2\pi f)^2 |G|^2 e^{-\eta k_R r} S_{FF}\,df,

    :math:`r = \max(\sqrt{(x-x_v)^2+y^2}, r_{min})`, G from
    :func:`vsoil.ground.lamb.hybrid_point_load` (Doppler and retardation neglected; justified by
    M = V/c_R << 1, see :func:`doppler_check`). The integrals are trapezoidal on
    ``frequency``. Because G depends only on r they are tabulated on a 1-D
    log-spaced r grid and interpolated linearly in (log r, log sigma^2).

    Passage maxima: the continuous passage covers every distance in
    [r_closest, r_farthest], so the peak of the running rms is the range maximum
    of the table over that interval (sparse-table query; no monotonicity assumed).
    PPV: Davenport's Gaussian peak factor
    :math:`g = \sqrt{2\ln\nu_0 T} + 0.5772/\sqrt{2\ln\nu_0 T}`,
    :math:`\nu_0 = \sqrt{m_2/m_0}` (mean zero-upcrossing rate of the velocity,
    at the closest distance) and :math:`T = \int\sigma_v^2 dt/\max\sigma_v^2`;
    :math:`\nu_0 T` is clamped at e (g >= 1.82).
    """
    frequency, s_ff, eta_f = _spectrum_inputs(frequency, force_spectrum, eta)
    pars, speed, c_r = _media(c_p, c_s, rho, speed, switch_wavelengths)
    x = finite("x", x).ravel()
    y = finite("y", y).ravel()
    min_distance = float(positive("min_distance", min_distance))
    vehicle_x = float(finite("vehicle_x", vehicle_x))
    x_a, x_b = (x.min(), x.max()) if passage is None else map(float, passage)
    if not x_b > x_a:
        raise ValueError(f"passage end must exceed its start, got {(x_a, x_b)}")
    ay = np.abs(y)

    # 1-D distance table covering every distance needed
    dx_far = max(np.abs(x - vehicle_x).max(), np.abs(x - x_a).max(), np.abs(x - x_b).max())
    r_hi = max(np.hypot(dx_far, ay.max()), 2.0 * min_distance) * (1.0 + 1e-9)
    r = np.geomspace(min_distance, r_hi, int(n_r))
    m = _moment_tables(r, frequency, s_ff, eta_f, pars, int(chunk_rows), green)
    logr = np.log(r)
    logm = np.log(np.maximum(m, np.finfo(float).tiny))
    interp_err = np.nan
    if estimate_interpolation_error:
        rm = np.sqrt(r[1:] * r[:-1])
        mm = _moment_tables(rm, frequency, s_ff, eta_f, pars, int(chunk_rows), green)[:2]
        approx = np.exp(0.5 * (logm[:2, 1:] + logm[:2, :-1]))
        interp_err = float(np.max(np.abs(np.sqrt(approx / mm) - 1.0)))

    def lookup(k, dist):
        return np.exp(np.interp(np.log(np.maximum(dist, min_distance)), logr, logm[k]))

    # instantaneous maps
    dist = np.hypot((x - vehicle_x)[:, None], ay[None, :])
    u_rms = np.sqrt(lookup(0, dist))
    v_rms = np.sqrt(lookup(1, dist))

    # passage maxima: range max of the table on [r_closest, r_farthest]
    d_close = np.maximum(np.maximum(x_a - x, x - x_b), 0.0)
    r_close = np.maximum(np.hypot(d_close[:, None], ay[None, :]), min_distance)
    d_far = np.maximum(np.abs(x - x_a), np.abs(x - x_b))
    r_far = np.maximum(np.hypot(d_far[:, None], ay[None, :]), min_distance)
    lo = np.searchsorted(r, r_close, side="left")
    hi = np.searchsorted(r, r_far, side="right") - 1
    peaks = []
    for k in (0, 1):
        ends = np.maximum(lookup(k, r_close), lookup(k, r_far))
        inner = hi >= lo
        levels = _sparse_table(m[k])
        val = ends.copy()
        val[inner] = np.maximum(ends[inner], _range_max(levels, lo[inner], hi[inner]))
        peaks.append(val)
    u_peak, v_peak2 = np.sqrt(peaks[0]), peaks[1]

    # effective duration: per row y_j, cumulative int_0^d m0v(sqrt(s^2+y^2)) ds
    d_grid = np.concatenate([[0.0], np.geomspace(1e-4, 1.0, 1023)]) * max(
        d_far.max(), min_distance)
    t_eff = np.empty(r_close.shape)
    for j, yy in enumerate(ay):
        q = lookup(1, np.hypot(d_grid, yy))
        cum = np.concatenate([[0.0], np.cumsum(0.5 * (q[1:] + q[:-1]) * np.diff(d_grid))])
        c_b = np.interp(np.abs(x_b - x), d_grid, cum) * np.sign(x_b - x)
        c_a = np.interp(np.abs(x_a - x), d_grid, cum) * np.sign(x_a - x)
        t_eff[:, j] = (c_b - c_a) / speed / v_peak2[:, j]
    nu0 = np.sqrt(lookup(2, r_close) / lookup(1, r_close))
    pf = _davenport(nu0 * t_eff)
    v_peak = np.sqrt(v_peak2)
    return WaysideMap(x=x, y=y, displacement_rms=u_rms, velocity_rms=v_rms,
                      peak_displacement_rms=u_peak, peak_velocity_rms=v_peak,
                      ppv=pf * v_peak, peak_factor=pf, effective_duration=t_eff,
                      mach=speed / c_r, interpolation_error=interp_err)


def wayside_map_reference(x, y, frequency, force_spectrum, *, speed, c_p, c_s, rho, eta=0.0,
                          vehicle_x=0.0, passage=None, min_distance=CONTACT_RADIUS,
                          switch_wavelengths=None, n_positions=201):
    """Compute :func:`wayside_map` by brute force, as a reference for tests (slow).

    Loops over receivers and over a time series of ``n_positions`` equally spaced
    vehicle positions (time step (x_b - x_a)/(V (n-1))), evaluating the hybrid
    Green's function *exactly* (no distance table, no spline) at every
    (distance, frequency) pair. Same physics and peak-factor formula as
    :func:`wayside_map`; T is the trapezoidal time integral over the series and
    nu_0 is taken at the position of the maximum.

    Parameters
    ----------
    {map_inputs}
    n_positions : int, optional
        Vehicle positions of the time series.

    Returns
    -------
    dict
        Arrays of shape (len(x), len(y)): ``displacement_rms`` [m],
        ``velocity_rms`` [m/s], ``peak_displacement_rms`` [m],
        ``peak_velocity_rms`` [m/s], ``ppv`` [m/s], ``effective_duration`` [s].
    """
    frequency, s_ff, eta_f = _spectrum_inputs(frequency, force_spectrum, eta)
    pars, speed, _ = _media(c_p, c_s, rho, speed, switch_wavelengths)
    x = finite("x", x).ravel()
    y = finite("y", y).ravel()
    x_a, x_b = (x.min(), x.max()) if passage is None else map(float, passage)
    xv = np.linspace(x_a, x_b, int(n_positions))
    t = (xv - x_a) / speed
    w2 = (2.0 * np.pi * frequency) ** 2
    keys = ("displacement_rms", "velocity_rms", "peak_displacement_rms", "peak_velocity_rms",
            "ppv", "effective_duration")
    out = {k: np.empty((x.size, y.size)) for k in keys}

    def moments(dist):
        g2s = _green2(np.maximum(dist, min_distance), frequency, eta_f, exact=True,
                      **pars) * s_ff
        return (np.trapezoid(g2s, frequency, axis=1), np.trapezoid(g2s * w2, frequency, axis=1),
                np.trapezoid(g2s * w2 * frequency**2, frequency, axis=1))

    for i, xi in enumerate(x):
        for j, yj in enumerate(y):
            m0u, m0v, _ = moments(np.array([np.hypot(xi - vehicle_x, yj)]))
            out["displacement_rms"][i, j] = np.sqrt(m0u[0])
            out["velocity_rms"][i, j] = np.sqrt(m0v[0])
            m0u, m0v, m2v = moments(np.hypot(xi - xv, yj))
            k = int(np.argmax(m0v))
            out["peak_displacement_rms"][i, j] = np.sqrt(m0u.max())
            out["peak_velocity_rms"][i, j] = np.sqrt(m0v[k])
            t_eff = np.trapezoid(m0v, t) / m0v[k]
            out["effective_duration"][i, j] = t_eff
            out["ppv"][i, j] = _davenport(np.sqrt(m2v[k] / m0v[k]) * t_eff) * np.sqrt(m0v[k])
    return out


# --------------------------------------------------------------------------
# Doppler check
# --------------------------------------------------------------------------
def doppler_check(distance, frequency, force_spectrum, *, speed, c_p, c_s, rho, eta=0.0,
                  half_length=None, n_positions=801, switch_wavelengths=None):
    r"""Compare the quasi-static and the Doppler-shifted passage at a receiver ``distance`` from the path.

    The Doppler-shifted evaluation replaces, for a source at x_v on the path and
    a receiver at (0, y) with :math:`\cos\theta = -x_v/r` (angle between the
    velocity and the source-receiver direction, M = V/c_R),

    .. math::
       |G(r,f)|^2 S_{FF}(f)\,df \;\to\;
       \frac{|G(r,f')|^2}{(1-M\cos\theta)^2} S_{FF}(f)\,df,\qquad
       f' = \frac{f}{1-M\cos\theta}

    (stationary phase of the moving harmonic source with G ~ A(r,f) e^{-i k_R r};
    the velocity uses 2 pi f'). Retardation (the source position lag M r) only
    shifts the time of the passage and is ignored.

    Parameters
    ----------
    distance : float
        Receiver distance from the path y [m].
    {passage_as_in_map}
    half_length : float, optional
        Passage from -half_length to +half_length (default 10 y) [m].
    n_positions : int, optional
        Vehicle positions.
    {switch_wavelengths}

    Returns
    -------
    dict
        ``mach`` [-]; ``peak_velocity_ratio`` and ``peak_displacement_ratio``
        (Doppler / quasi-static peak rms) [-]; ``energy_ratio`` (ratio of
        int v_rms^2 dt) [-]; ``max_instantaneous_deviation`` (max over positions
        of |v_rms,D / v_rms - 1|) [-].
    """
    frequency, s_ff, eta_f = _spectrum_inputs(frequency, force_spectrum, eta)
    pars, speed, c_r = _media(c_p, c_s, rho, speed, switch_wavelengths)
    y = float(positive("distance", distance))
    half = 10.0 * y if half_length is None else float(positive("half_length", half_length))
    xv = np.linspace(-half, half, int(n_positions))
    r = np.hypot(xv, y)
    mach = speed / c_r
    doppler = 1.0 / (1.0 - mach * (-xv / r))  # f'/f
    w2 = (2.0 * np.pi * frequency) ** 2
    mu, nu, r0s = pars["mu"], pars["nu"], pars["r0_switch"]

    def g2(fr):  # (n_pos, n_f) |G|^2 e^{-eta k_R r} at frequencies fr
        r0 = 2.0 * np.pi * fr * r[:, None] / pars["c_s"]
        damp = np.exp(-eta_f * 2.0 * np.pi * fr * r[:, None] / c_r)
        return _g2(r0, nu, r0s) * damp / (mu * r[:, None]) ** 2

    fq = np.broadcast_to(frequency, (r.size, frequency.size))
    fd = doppler[:, None] * frequency
    g2q, g2d = g2(fq) * s_ff, g2(fd) * s_ff * doppler[:, None] ** 2
    uq, ud = np.trapezoid(g2q, frequency, axis=1), np.trapezoid(g2d, frequency, axis=1)
    vq = np.trapezoid(g2q * w2, frequency, axis=1)
    vd = np.trapezoid(g2d * w2 * doppler[:, None] ** 2, frequency, axis=1)
    return dict(
        mach=mach,
        peak_velocity_ratio=float(np.sqrt(vd.max() / vq.max())),
        peak_displacement_ratio=float(np.sqrt(ud.max() / uq.max())),
        energy_ratio=float(np.trapezoid(vd, xv) / np.trapezoid(vq, xv)),
        max_instantaneous_deviation=float(np.max(np.abs(np.sqrt(vd / vq) - 1.0))),
    )


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
