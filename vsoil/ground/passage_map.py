r"""Wayside map of a real passage: a polyline path with a headland turn, a finite passage, a speed profile, buildings.

The wayside maps of :mod:`vsoil.ground.farfield` put the vehicle on a straight, uniform-speed
path along the x axis. Here the path is a polyline in site coordinates (straight runs and a
headland turn, e.g. :func:`headland_path`), the vehicle drives only a part of it (the
*passage*, from path distance ``start`` to ``stop``), its speed is a piecewise-linear
function of the path distance, and named receiver points (buildings) get their DIN 4150-3
screening and ISO 2631-2 values in a table.

Physics
-------
Each wheel w radiates its dynamic contact-force history F_w(t) from its *current* position
x_w(t) as a quasi-static point source (Doppler shift and retardation neglected, as in
:func:`vsoil.ground.farfield.moving_sources_field`, M = V/c_R << 1), and the velocities of
all wheels add with their phases:

.. math::
   v(\mathbf{x}, t) = \sum_w \sum_k \mathrm{Re}\big[i\omega_k F_{w,k}\,
   G(|\mathbf{x} - \mathbf{x}_w(t)|, f_k)\,e^{i\omega_k t}\big],

with the harmonics F_{w,k} of the record (one-sided rfft, periodic record) and the surface
Green's function G (Lamb's point load, :func:`vsoil.ground.farfield.hybrid_point_load`, or a
layered ground's, :func:`vsoil.ground.layered.point_load_table`). The position follows the
path and the speed profile of :mod:`vsoil.ground.passage_path` (the path, the timeline of the
passage and the wheels' contact points, importable from here as before).

Numerics: the field depends on the receiver only through its distance to each wheel, so for
each wheel's force history the field :math:`r\,v(r, t_j)` of a fixed source is tabulated on a
uniform distance grid (``points_per_wavelength`` nodes per shortest Rayleigh wavelength, from
the contact radius) at the frame times, one matrix product of the Green's function table
G(r, f_k) with the frame phasors (the sum of :func:`vsoil.ground.farfield.moving_sources_field`):
for the homogeneous half-space G is :func:`vsoil.ground.farfield.hybrid_point_load` through one
cubic spline in k_S r, for a layered ground :func:`vsoil.ground.layered.point_load_table`, or
any ``green(r, f)``. Every receiver at every frame is then interpolated from the table (4-point
Lagrange of r v, :func:`vsoil.ground.farfield.lagrange4_stencil`).
The peak particle velocity is the largest |v| over the frames.

Assessment: DIN 4150-3 Table 1 (:func:`vsoil.assessment.din4150_3_check`) with the dominant
frequency of the building's velocity record, and ISO 2631-2:2003 (vibration in buildings,
1-80 Hz): the W_m-weighted vertical acceleration (:func:`vsoil.assessment.wm_weighting`), its running r.m.s.
over 1 s and maximum (MTVV, :func:`vsoil.assessment.mtvv`) and its r.m.s. over the passage.
vsoil predicts the free field; at a building these are screening values only
(``docs/assessment.md``).

References
----------
.. [1] H. Lamb, "On the propagation of tremors over the surface of an elastic solid",
   Phil. Trans. R. Soc. Lond. A 203 (1904) 1-42.
.. [2] DIN 4150-3:2016-12, Erschuetterungen im Bauwesen - Teil 3: Einwirkungen auf bauliche
   Anlagen (Table 1).
.. [3] ISO 2631-2:2003, Mechanical vibration and shock - Evaluation of human exposure to
   whole-body vibration - Part 2: Vibration in buildings (1 Hz to 80 Hz) (Annex A: the
   frequency weighting W_m; running r.m.s. with 1 s integration).
.. [4] ISO 8041:2005, Human response to vibration - Measuring instrumentation (parameters of
   the weightings, W_m: f1 = 10^-0.1 Hz, f2 = 100 Hz, f3 = f4 = 1/(0.028 x 2 pi) Hz,
   Q4 = 0.5, no upward step, K = 1; reproduced in the Larson Davis HVM200 reference manual,
   Table 3.1).
.. [5] R. Hildebrand, E. Keskinen, J. A. Romero Navarrete, "Vehicle vibrating on a soft
   compacting soil half-space", J. Terramechanics 45 (2008) 121-136 (Section 4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline

from vsoil import assessment
from vsoil.checks import finite, positive_scalar
from vsoil.ground import layered
from vsoil.ground.lamb import CONTACT_RADIUS, hybrid_point_load
from vsoil.ground.passage_field import lagrange4_stencil
from vsoil.ground.passage_path import (  # noqa: F401  (re-exported: the path of the passage)
    PassagePath,
    PassageTimeline,
    _distance_to_polyline,
    _offsets,
    headland_path,
    passage_path,
    passage_timeline,
    wheel_positions,
)
from vsoil.ground.soil import rayleigh_speed

__all__ = [
    "PassageMap",
    "PassagePath",
    "PassageTimeline",
    "building_table_markdown",
    "headland_path",
    "passage_map",
    "passage_path",
    "passage_timeline",
    "synthesize_forces",
    "wheel_positions",
]

#: Default DIN 4150-3 line of a building without a class (2: dwellings).
DEFAULT_BUILDING_CLASS = 2


# --------------------------------------------------------------------------
# force histories
# --------------------------------------------------------------------------
def synthesize_forces(frequency, amplitude, n, dt, *, seed=0):
    r"""Draw contact-force histories with given (cross-)spectra, Gaussian with random phases.

    With spectral amplitudes A_{w,c}(f) of uncorrelated components c (the convention of
    :mod:`vsoil.ground.machine_field`: cross-spectral density sum_c A_{w,c} A_{w',c}^*), on
    the record's bins f_k = k/(n dt), 0 < f_k < 1/(2 dt),

    .. math:: F_w(t) = \sum_c\sum_k \sqrt{2\Delta f}\,
       \mathrm{Re}\big[A_{w,c}(f_k)\,e^{i(2\pi f_k t + \phi_{c,k})}\big],

    phases phi uniform on [0, 2 pi), one per component and bin, shared by the wheels (so the
    cross-spectra are kept). A is interpolated linearly (real and imaginary parts) onto the
    bins and is zero outside ``frequency``. One component: the variance of each history is
    exactly sum_k |A(f_k)|^2 delta_f.

    Parameters
    ----------
    frequency : array_like
        Strictly increasing frequencies of ``amplitude`` (1-D, > 0) [Hz].
    amplitude : array_like
        A_{w,c}(f), shape (n_components, n_wheels, n_f), (n_wheels, n_f) or (n_f,); complex or
        real (sqrt of a one-sided PSD) [N/Hz^0.5].
    n : int
        Samples of the record.
    dt : float
        Time step [s].
    seed : int, optional
        Seed of :func:`numpy.random.default_rng`.

    Returns
    -------
    numpy.ndarray
        Dynamic force histories (zero mean), shape (n_wheels, n) [N].
    """
    f = finite("force spectrum frequency", frequency, minimum=0.0, strict=True).ravel()
    if f.size < 2 or np.any(np.diff(f) <= 0):
        raise ValueError("force spectrum frequency must be strictly increasing with at least 2 entries")
    A = np.asarray(amplitude, dtype=complex)
    if not np.all(np.isfinite(A)):
        raise ValueError("force spectrum amplitude must be finite")
    A = A.reshape((1, 1) + A.shape) if A.ndim == 1 else (A[None] if A.ndim == 2 else A)
    if A.ndim != 3 or A.shape[-1] != f.size:
        raise ValueError(f"force spectrum amplitude must have shape (n_components, n_wheels, {f.size}), "
                         f"got {np.shape(amplitude)}")
    n = int(n)
    dt = positive_scalar("dt", dt)
    if n < 4:
        raise ValueError(f"the record needs at least 4 samples, got {n}")
    fk = np.fft.rfftfreq(n, dt)
    df = fk[1]
    inside = (fk > 0) & (fk >= f[0]) & (fk <= f[-1])
    if n % 2 == 0:
        inside[-1] = False
    rng = np.random.default_rng(seed)
    out = np.zeros((A.shape[1], n))
    for c in range(A.shape[0]):
        phase = np.exp(2j * np.pi * rng.random(fk.size))
        for w in range(A.shape[1]):
            a = np.zeros(fk.size, dtype=complex)
            a[inside] = np.interp(fk[inside], f, A[c, w].real) + 1j * np.interp(fk[inside], f, A[c, w].imag)
            out[w] += np.fft.irfft(a * phase * math.sqrt(2.0 * df) * 0.5 * n, n=n)
    return out


# --------------------------------------------------------------------------
# ISO 2631-2 weighting
# --------------------------------------------------------------------------
def _building_values(v, dt, band, building_class, tau):
    """PPV [mm/s], dominant frequency [Hz], DIN 4150-3 check and ISO 2631-2 values of a velocity record [m/s]."""
    n = v.size
    V = np.fft.rfft(v)
    fk = np.fft.rfftfreq(n, dt)
    sel = (fk >= band[0]) & (fk <= band[1]) & (fk > 0)
    f_dom = float(fk[sel][np.argmax(np.abs(V[sel]))]) if np.any(sel) else float("nan")
    ppv = float(np.max(np.abs(v))) * 1e3
    din = assessment.din4150_3_check(ppv, max(f_dom, 1.0), building_class)
    # W_m-weighted acceleration of the (periodic) record: a = i omega v
    h = assessment.wm_weighting(fk) * 2j * np.pi * fk
    if n % 2 == 0:
        h[-1] = h[-1].real
    a_w = np.fft.irfft(V * h, n=n)
    m = assessment.mtvv(a_w, 1.0 / dt, tau)
    return dict(ppv=ppv, f_dom=f_dom, din=din, aw_max=float(m), aw_rms=float(np.sqrt(np.mean(a_w**2))))


# --------------------------------------------------------------------------
# the field
# --------------------------------------------------------------------------
def _ground(ground):
    """('layered', profile) or ('halfspace', (c_p, c_s, rho)) from a ground description."""
    if isinstance(ground, layered.LayeredHalfSpace):
        return "layered", ground
    try:
        if isinstance(ground, dict):
            c_p, c_s, rho = ground["c_p"], ground["c_s"], ground["rho"]
        else:
            c_p, c_s, rho = ground.c_p, ground.c_s, ground.rho
        vals = [np.asarray(v, float) for v in (c_p, c_s, rho)]
        if any(v.size != 1 for v in vals):
            raise TypeError
        return "halfspace", tuple(positive_scalar(k, v.item()) for k, v in zip(("c_p", "c_s", "rho"), vals))
    except (KeyError, AttributeError, TypeError):
        raise ValueError("ground must be a LayeredHalfSpace or have c_p, c_s, rho (a mapping or an object) "
                         f"[m/s, m/s, kg/m^3], got {type(ground).__name__}") from None


def _halfspace_table(rg, f, soil, step=0.05):
    """Lamb's point load G(r, f) on distances rg x frequencies f [m/N], from one spline in k_S r.

    G(r, f) = g(2 pi f r / c_S) / (mu r) with g = mu r G tabulated once at 1 Hz on a uniform
    grid in r0 = k_S r (``step``) from :func:`vsoil.ground.farfield.hybrid_point_load` and
    interpolated by a cubic spline (as :func:`vsoil.ground.farfield.moving_sources_field` does).
    """
    c_p, c_s, rho = soil
    mu = rho * c_s**2
    r0_max = 2.0 * np.pi * f[-1] * rg[-1] / c_s
    r0 = np.arange(int(math.ceil(r0_max / step)) + 4) * step
    dist = np.maximum(r0, 1e-6) * c_s / (2.0 * np.pi)
    g = hybrid_point_load(dist, 1.0, c_p=c_p, c_s=c_s, rho=rho) * mu * dist
    spline = CubicSpline(r0, g)
    return spline(np.outer(rg, 2.0 * np.pi * f / c_s)) / (mu * rg[:, None])


def _harmonics(time, force, band):
    n = time.size
    dt = time[1] - time[0]
    f = np.fft.rfftfreq(n, dt)
    Fk = np.fft.rfft(force - force.mean()) * (2.0 / n)
    keep = (f >= band[0]) & (f <= band[1]) & (f > 0)
    if n % 2 == 0:
        keep[-1] = False
    return f[keep], Fk[keep]


def _field_chunks(points, frame_idx, time, wp, Fk, f, rG, rg, r_c, max_elements):
    """Yield (frame indices, v) with v (frames, points) the summed field of all wheels [m/s].

    Per chunk of frames and per wheel: the table r v(r, t_j) = Re[r G(r, f_k) i omega_k F_k
    e^{i omega_k t_j}] on the rows of ``rg`` the chunk needs, then the 4-point Lagrange
    interpolation at each point's distance.
    """
    dr = rg[1] - rg[0]
    nr = rg.size
    w = 2.0 * np.pi * f
    chunk = max(1, int(max_elements) // max(nr, points.shape[0], f.size))
    for j0 in range(0, frame_idx.size, chunk):
        idx = frame_idx[j0:j0 + chunk]
        phase = np.exp(1j * np.outer(w, time[idx]))
        v = np.zeros((idx.size, points.shape[0]))
        for k in range(wp.shape[0]):
            R = np.maximum(np.linalg.norm(points[None, :, :] - wp[k, idx, None, :], axis=-1), r_c)
            i, wt = lagrange4_stencil((R - rg[0]) / dr, nr)
            lo_row, hi_row = int(i.min()), int(i.max()) + 4
            Q = (rG[lo_row:hi_row] @ ((1j * w * Fk[k])[:, None] * phase)).real.T  # (frames, rows)
            i = i - lo_row
            fr = np.arange(idx.size)[:, None]
            v += (wt[..., 0] * Q[fr, i] + wt[..., 1] * Q[fr, i + 1] + wt[..., 2] * Q[fr, i + 2]
                  + wt[..., 3] * Q[fr, i + 3]) / R
        yield idx, v


@dataclass(frozen=True)
class PassageMap:
    """The wayside map of a passage and the values at the buildings (:func:`passage_map`).

    Parameters
    ----------
    grid_x : numpy.ndarray
        Receiver grid x (1-D) [m].
    grid_y : numpy.ndarray
        Receiver grid y (1-D) [m].
    ppv : numpy.ndarray
        Peak particle velocity max_t |v_z| over the passage, shape (len(grid_y), len(grid_x))
        [m/s].
    path : PassagePath
        The path.
    passage : tuple
        ``(start, stop)`` path distances [m].
    timeline : PassageTimeline
        The reference point over the passage.
    wheel_offsets : numpy.ndarray
        Wheel offsets (forward, left), shape (n_wheels, 2) [m].
    wheel_position : numpy.ndarray
        Contact points over the passage, shape (n_wheels, n_time, 2) [m].
    force : numpy.ndarray
        Dynamic contact forces used, shape (n_wheels, n_time) [N].
    frame_times : numpy.ndarray
        Times of the map's frames [s].
    buildings : dict
        Column table, one entry per building: ``name`` (str), ``x``, ``y`` [m],
        ``building_class`` (DIN 4150-3 line), ``distance`` (closest approach of a wheel)
        [m], ``ppv`` [mm/s], ``dominant_frequency`` [Hz], ``din4150_3_guideline`` [mm/s],
        ``din4150_3_ratio`` [-], ``din4150_3_complies`` (bool), ``iso2631_2_aw_max`` (MTVV
        of the W_m-weighted acceleration, 1 s) [m/s^2], ``iso2631_2_aw_rms`` (over the
        passage) [m/s^2].
    building_velocity : numpy.ndarray
        Vertical velocity at each building over the record, shape (n_buildings, n_time)
        [m/s], positive down.
    info : dict
        Numerics: ``ground`` kind, ``band`` [Hz], ``dr`` [m], ``frames``, ``contact_radius`` [m].
    """

    grid_x: np.ndarray
    grid_y: np.ndarray
    ppv: np.ndarray
    path: PassagePath
    passage: tuple
    timeline: PassageTimeline
    wheel_offsets: np.ndarray
    wheel_position: np.ndarray
    force: np.ndarray
    frame_times: np.ndarray
    buildings: dict
    building_velocity: np.ndarray
    info: dict = field(default_factory=dict)


def _buildings(buildings):
    names, xy, cls = [], [], []
    for name, spec in dict(buildings or {}).items():
        if isinstance(spec, dict):
            point = (spec.get("x"), spec.get("y"))
            c = spec.get("building_class", DEFAULT_BUILDING_CLASS)
        else:
            spec = tuple(spec)
            if len(spec) not in (2, 3):
                raise ValueError(f"building {name!r} must be (x, y) or (x, y, building_class), got {spec!r}")
            point, c = spec[:2], (spec[2] if len(spec) == 3 else DEFAULT_BUILDING_CLASS)
        try:
            p = finite(f"building {name!r} coordinates", np.asarray(point, float))
        except (TypeError, ValueError) as err:
            raise ValueError(f"building {name!r} coordinates must be two finite numbers [m], got {point!r}") from err
        assessment.din4150_3_guideline(10.0, c)  # a clear error for an unknown class
        names.append(str(name))
        xy.append(p)
        cls.append(c)
    return names, np.array(xy, float).reshape(-1, 2), cls


def _grid(name, g):
    g = finite(name, g).ravel()
    if g.size < 2 or np.any(np.diff(g) <= 0):
        raise ValueError(f"{name} must be strictly increasing with at least 2 entries [m]")
    return g


def passage_map(vertices, speed_profile, passage, wheel_offsets, *, dt, ground, grid_x, grid_y,
                force_history=None, force_spectrum=None, seed=0, buildings=None,
                contact_radius=CONTACT_RADIUS, band=None, frame_step=1, points_per_wavelength=20.0,
                green=None, tau=1.0, max_elements=1_000_000):
    """Compute the wayside PPV map of a passage along a polyline path and the values at buildings.

    The public entry point: path, speed profile, passage ends, wheels, forces, ground,
    receiver grid and buildings in; arrays out (see the module docstring for the physics).

    Parameters
    ----------
    vertices : array_like
        Path vertices (x, y) in site coordinates, shape (n, 2) (:func:`passage_path`; e.g.
        :func:`headland_path`) [m].
    speed_profile : float or tuple
        Constant speed, or ``(s, v)`` knots of the piecewise-linear speed over the path
        distance (:func:`passage_timeline`) [m, m/s].
    passage : tuple of float or None
        ``(start, stop)``: path distances where the passage starts and stops; None for the
        whole path [m].
    wheel_offsets : array_like
        Wheel offsets from the reference point (forward, left), shape (n_wheels, 2);
        ``[[0, 0]]`` for the quarter car [m].
    dt : float
        Time step of the record (and of ``force_history``) [s].
    ground : object
        The ground: a :class:`vsoil.ground.layered.LayeredHalfSpace`, or a homogeneous
        half-space given by ``c_p``, ``c_s``, ``rho`` (mapping keys or attributes, e.g.
        :class:`vsoil.ground.soil.SoilProperties`) [m/s, m/s, kg/m^3].
    grid_x : array_like
        Receiver grid x, strictly increasing (1-D) [m].
    grid_y : array_like
        Receiver grid y, strictly increasing (1-D) [m].
    force_history : array_like, optional
        Contact-force history of each wheel from the passage start at step ``dt``, shape
        (n_wheels, n) with n at least the passage's samples (later samples are dropped);
        the mean is removed [N].
    force_spectrum : tuple, optional
        Instead of ``force_history``: ``(frequency [Hz], amplitude [N/Hz^0.5])`` drawn as one
        realization by :func:`synthesize_forces` (with ``seed``).
    seed : int, optional
        Seed of the realization from ``force_spectrum``.
    buildings : mapping, optional
        ``name -> (x, y)``, ``(x, y, building_class)`` or ``{"x", "y", "building_class"}``
        (DIN 4150-3 line 1, 2, 3 or its name; default 2); no building may lie within the
        half track width + ``contact_radius`` of the driven path [m].
    contact_radius : float, optional
        Contact radius; the smallest source distance of the field (the point-load field is
        singular at r = 0) [m].
    band : tuple of float, optional
        Frequencies of the force kept (f_lo, f_hi) (default all but DC up to Nyquist) [Hz].
    frame_step : int, optional
        The map's frames are every ``frame_step``-th sample of the record (the buildings
        always use every sample). The PPV of a tone at f sampled at steps h is low by at
        most 1 - cos(pi f h).
    points_per_wavelength : float, optional
        Nodes of the distance table per shortest Rayleigh wavelength (10 is the step of
        :func:`vsoil.ground.farfield.moving_sources_field`; measured interpolation error of
        the field 1e-3 at 10, 1e-4 at 20, 7e-6 at 40, ``docs/passage_map.md``) [-].
    green : callable, optional
        ``green(r, f)`` -> complex Green's function u_z/P on the distances r (1-D) x
        frequencies f (1-D), shape (len(r), len(f)), in place of the ground's own (the
        extension point for other grounds or moving-load kernels); ``ground`` still sets
        the wavelength of the distance table [m/N].
    tau : float, optional
        Integration time of the ISO 2631-2 running r.m.s. [s].
    max_elements : int, optional
        Frames x max(distances, receivers, frequencies) held at once (memory bound).

    Returns
    -------
    PassageMap
        The PPV map, the passage and the buildings' table.

    Raises
    ------
    ValueError
        On a non-finite coordinate, a self-crossing path, a path or wheel leaving the
        receiver grid, a speed <= 0 on the moving leg, a building inside the wheel path,
        force histories of the wrong shape or too short.
    """
    path = passage_path(vertices)
    start, stop = (0.0, path.length) if passage is None else (float(v) for v in finite("passage", passage))
    off = _offsets(wheel_offsets)
    gx, gy = _grid("grid_x", grid_x), _grid("grid_y", grid_y)
    r_c = positive_scalar("contact_radius", contact_radius)
    kind, soil = _ground(ground)
    outside = ((path.vertices[:, 0] < gx[0]) | (path.vertices[:, 0] > gx[-1])
               | (path.vertices[:, 1] < gy[0]) | (path.vertices[:, 1] > gy[-1]))
    if np.any(outside):
        k = int(np.flatnonzero(outside)[0])
        raise ValueError(f"the path leaves the receiver grid [{gx[0]:g}, {gx[-1]:g}] x [{gy[0]:g}, {gy[-1]:g}] m "
                         f"at vertex {k} {path.vertices[k].tolist()}")
    tl = passage_timeline(path, speed_profile, start, stop, dt)
    wp = wheel_positions(tl, off)
    out_w = ((wp[..., 0] < gx[0]) | (wp[..., 0] > gx[-1]) | (wp[..., 1] < gy[0]) | (wp[..., 1] > gy[-1]))
    if np.any(out_w):
        w, k = (int(a[0]) for a in np.nonzero(out_w))
        raise ValueError(f"wheel {w} leaves the receiver grid at t = {tl.time[k]:g} s, {wp[w, k].tolist()} m")
    names, bxy, bcls = _buildings(buildings)
    b_dist = np.full(len(names), np.inf)
    if names:
        half = float(np.max(np.abs(off[:, 1])))
        d_path = path.distance_to(bxy, start, stop)
        d_wheel = np.min([_distance_to_polyline(bxy, wp[w]) for w in range(off.shape[0])], axis=0)
        bad = (d_path < half + r_c) | (d_wheel < r_c)
        if np.any(bad):
            k = int(np.flatnonzero(bad)[0])
            raise ValueError(f"building {names[k]!r} at {bxy[k].tolist()} m is inside the wheel path: "
                             f"{min(d_path[k], d_wheel[k]):.3g} m from it, less than the half track width "
                             f"{half:g} m + contact radius {r_c:g} m")
        b_dist = d_wheel
    n = tl.time.size
    if (force_history is None) == (force_spectrum is None):
        raise ValueError("give exactly one of force_history and force_spectrum")
    if force_history is not None:
        F = finite("force_history", force_history)
        F = F[None] if F.ndim == 1 else F
        if F.ndim != 2 or F.shape[0] != off.shape[0] or F.shape[1] < n:
            raise ValueError(f"force_history must have shape (n_wheels, n >= {n}) = ({off.shape[0]}, >= {n}) "
                             f"for a {tl.duration:g} s passage at dt = {dt:g} s, got {F.shape}")
        F = F[:, :n]
    else:
        try:
            freq, amp = force_spectrum
        except (TypeError, ValueError):
            raise ValueError("force_spectrum must be (frequency [Hz], amplitude [N/Hz^0.5])") from None
        F = synthesize_forces(freq, amp, n, dt, seed=seed)
        if F.shape[0] != off.shape[0]:
            raise ValueError(f"force_spectrum has {F.shape[0]} wheels, wheel_offsets {off.shape[0]}")
    F = F - F.mean(axis=1, keepdims=True)
    f_all = np.fft.rfftfreq(n, dt)
    lo, hi = (f_all[1], f_all[-1]) if band is None else (float(band[0]), float(band[1]))
    f_band, _ = _harmonics(tl.time, F[0], (lo, hi))
    if f_band.size == 0:
        raise ValueError(f"no frequency of the {tl.duration:g} s record lies in the band ({lo:g}, {hi:g}) Hz")
    step = int(frame_step)
    if step != frame_step or step < 1:
        raise ValueError(f"frame_step must be a positive integer, got {frame_step!r}")

    # distance table
    rec = np.stack(np.meshgrid(gx, gy, indexing="xy"), axis=-1).reshape(-1, 2)  # (ny*nx, 2)
    corners = np.array([[gx[0], gy[0]], [gx[0], gy[-1]], [gx[-1], gy[0]], [gx[-1], gy[-1]]])
    pts = np.vstack([corners, bxy]) if names else corners
    r_max = max(float(np.max(np.linalg.norm(pts[:, None, None, :] - wp[None], axis=-1))), 2.0 * r_c)
    c_min = float(rayleigh_speed(soil[0], soil[1])) if kind == "halfspace" else 0.85 * float(min(soil.c_s))
    dr = min(c_min / f_band[-1] / positive_scalar("points_per_wavelength", points_per_wavelength), (r_max - r_c) / 8.0)
    nr = int(math.ceil((r_max - r_c) / dr)) + 4
    rg = r_c + np.arange(nr) * dr
    if green is not None:
        table = np.asarray(green(rg, f_band), dtype=complex)
        if table.shape != (nr, f_band.size) or not np.all(np.isfinite(table)):
            raise ValueError(f"green(r, f) must return finite values of shape ({nr}, {f_band.size}), got {table.shape}")
    elif kind == "layered":
        table = layered.point_load_table(rg, f_band, soil)
    else:
        table = _halfspace_table(rg, f_band, soil)

    rG = table * rg[:, None]  # r G(r, f), smooth in r
    Fk = np.array([_harmonics(tl.time, F[w], (lo, hi))[1] for w in range(off.shape[0])])
    ppv = np.zeros(rec.shape[0])
    for idx, v in _field_chunks(rec, np.arange(0, n, step), tl.time, wp, Fk, f_band, rG, rg, r_c, max_elements):
        ppv = np.maximum(ppv, np.abs(v).max(axis=0))
    bvel = np.zeros((len(names), n))
    if names and n * dt < positive_scalar("tau", tau):
        raise ValueError(f"the passage ({n * dt:g} s) is shorter than the ISO 2631-2 running r.m.s. time "
                         f"tau = {tau:g} s; the buildings need a longer passage or a shorter tau")
    if names:
        for idx, v in _field_chunks(bxy, np.arange(n), tl.time, wp, Fk, f_band, rG, rg, r_c, max_elements):
            bvel[:, idx] = v.T

    table_b = {k: [] for k in ("name", "x", "y", "building_class", "distance", "ppv", "dominant_frequency",
                               "din4150_3_guideline", "din4150_3_ratio", "din4150_3_complies",
                               "iso2631_2_aw_max", "iso2631_2_aw_rms")}
    for k, name in enumerate(names):
        val = _building_values(bvel[k], dt, (lo, hi), bcls[k], tau)
        row = dict(name=name, x=float(bxy[k, 0]), y=float(bxy[k, 1]), building_class=val["din"].building_class,
                   distance=float(b_dist[k]), ppv=val["ppv"], dominant_frequency=val["f_dom"],
                   din4150_3_guideline=val["din"].guideline, din4150_3_ratio=val["din"].ratio,
                   din4150_3_complies=val["din"].complies, iso2631_2_aw_max=val["aw_max"],
                   iso2631_2_aw_rms=val["aw_rms"])
        for key, v in row.items():
            table_b[key].append(v)
    return PassageMap(grid_x=gx, grid_y=gy, ppv=ppv.reshape(gy.size, gx.size), path=path, passage=(start, stop),
                      timeline=tl, wheel_offsets=off, wheel_position=wp, force=F, frame_times=tl.time[::step],
                      buildings=table_b, building_velocity=bvel,
                      info=dict(ground="custom" if green is not None else kind, band=(lo, hi), dr=dr,
                                frames=int(tl.time[::step].size), contact_radius=r_c))


def building_table_markdown(buildings):
    """Format the buildings' table of a :class:`PassageMap` as a Markdown table.

    Parameters
    ----------
    buildings : dict
        The ``buildings`` column table of :func:`passage_map`.

    Returns
    -------
    str
        One row per building: distance [m], PPV [mm/s], dominant frequency [Hz], DIN 4150-3
        line, guideline [mm/s], ratio and verdict, ISO 2631-2 a_w max and r.m.s. [m/s^2].
    """
    head = ("| building | class | distance [m] | PPV [mm/s] | f_dom [Hz] | DIN 4150-3 v_i [mm/s] | ratio | "
            "complies | ISO 2631-2 a_w,max [m/s^2] | a_w,rms [m/s^2] |")
    lines = [head, "|" + "---|" * 10]
    for k, name in enumerate(buildings["name"]):
        lines.append(f"| {name} | {buildings['building_class'][k]} | {buildings['distance'][k]:.1f} | "
                     f"{buildings['ppv'][k]:.3g} | {buildings['dominant_frequency'][k]:.3g} | "
                     f"{buildings['din4150_3_guideline'][k]:.3g} | {buildings['din4150_3_ratio'][k]:.3g} | "
                     f"{'yes' if buildings['din4150_3_complies'][k] else 'no'} | "
                     f"{buildings['iso2631_2_aw_max'][k]:.3g} | {buildings['iso2631_2_aw_rms'][k]:.3g} |")
    return "\n".join(lines)
