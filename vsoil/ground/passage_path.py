r"""The path of a real passage: a polyline with headland turns, the speed profile, the wheels' positions.

A vehicle path in site coordinates (straight runs and a headland turn, :func:`headland_path`)
as a polyline with its arc length (:class:`PassagePath`), the passage over a part of it driven
at a speed that is piecewise linear in the path distance (:func:`passage_timeline`), and the
contact points of the wheels over time (:func:`wheel_positions`); the field they radiate and
the values at buildings are :mod:`vsoil.ground.passage_map`'s.

The position follows the path: the reference point is the path point at the travelled distance

.. math::
   s(t) = s_{start} + \int_0^t v\,dt',\qquad \frac{ds}{dt} = v(s),

which for a speed linear in s on each leg, v = v_0 + g (s - s_0), integrates in closed form:
:math:`s = s_0 + v_0 (e^{g\tau} - 1)/g`, :math:`t(s) = \ln(v/v_0)/g` (:math:`s_0 + v_0\tau`
for g = 0). Wheel w sits at body offsets (a_w forward, b_w to the left) from the reference
point, turned with the heading theta(s) of the path:
:math:`\mathbf{x}_w = \mathbf{p}(s) + a_w\mathbf{e}_\theta + b_w\mathbf{n}_\theta`.
The heading of a polyline is piecewise constant; it is interpolated linearly between the
segment mid-points so that a discretized arc turns the machine smoothly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vsoil.checks import finite, positive_scalar

__all__ = [
    "PassagePath",
    "PassageTimeline",
    "headland_path",
    "passage_path",
    "passage_timeline",
    "wheel_positions",
]


# --------------------------------------------------------------------------
# the path
# --------------------------------------------------------------------------
def _orient(p, q, r):
    return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])


def _self_crossing(v, scale):
    """Index pair (i, j) of two segments of the polyline ``v`` that meet other than at a shared vertex, or None.

    Orientation tests with a zero band of 1e-12 scale^2 (scale: the extent of the path [m]):
    a proper crossing, or a vertex of one segment on the other; adjacent segments only if
    collinear and opposite (a fold back).
    """
    n = v.shape[0] - 1
    a, b = v[:-1], v[1:]
    d0, d1 = b[:-1] - a[:-1], b[1:] - a[1:]
    cross = d0[:, 0] * d1[:, 1] - d0[:, 1] * d1[:, 0]
    dot = np.sum(d0 * d1, axis=1)
    norm = np.linalg.norm(d0, axis=1) * np.linalg.norm(d1, axis=1)
    fold = np.flatnonzero((np.abs(cross) <= 1e-12 * norm) & (dot < 0))
    if fold.size:
        return int(fold[0]), int(fold[0]) + 1
    i, j = np.triu_indices(n, k=2)
    if i.size == 0:
        return None
    A, B, C, D = a[i], b[i], a[j], b[j]
    zero, eps = 1e-12 * scale**2, 1e-12 * scale

    def sign(o):
        return np.where(np.abs(o) <= zero, 0, np.sign(o))

    s1, s2, s3, s4 = sign(_orient(A, B, C)), sign(_orient(A, B, D)), sign(_orient(C, D, A)), sign(_orient(C, D, B))

    def within(p, q, r):  # r (collinear with pq) inside the box of pq
        return ((np.minimum(p[:, 0], q[:, 0]) - eps <= r[:, 0]) & (r[:, 0] <= np.maximum(p[:, 0], q[:, 0]) + eps)
                & (np.minimum(p[:, 1], q[:, 1]) - eps <= r[:, 1]) & (r[:, 1] <= np.maximum(p[:, 1], q[:, 1]) + eps))

    hit = ((s1 * s2 < 0) & (s3 * s4 < 0)) | ((s1 == 0) & within(A, B, C)) | ((s2 == 0) & within(A, B, D)) \
        | ((s3 == 0) & within(C, D, A)) | ((s4 == 0) & within(C, D, B))
    k = np.flatnonzero(hit)
    return (int(i[k[0]]), int(j[k[0]])) if k.size else None


@dataclass(frozen=True)
class PassagePath:
    """A vehicle path: a polyline in site coordinates with its arc length.

    Parameters
    ----------
    vertices : numpy.ndarray
        Vertices (x, y), shape (n, 2), n >= 2 [m].
    arclength : numpy.ndarray
        Path distance s of each vertex from the first, shape (n,) [m].
    """

    vertices: np.ndarray
    arclength: np.ndarray

    @property
    def length(self):
        """Total length of the path [m]."""
        return float(self.arclength[-1])

    def point(self, s):
        """Return the path point at path distance ``s``.

        Parameters
        ----------
        s : array_like
            Path distance, 0 <= s <= length [m].

        Returns
        -------
        numpy.ndarray
            Points (x, y), shape ``s.shape + (2,)`` [m].
        """
        s = np.asarray(s, float)
        return np.stack([np.interp(s, self.arclength, self.vertices[:, 0]),
                         np.interp(s, self.arclength, self.vertices[:, 1])], axis=-1)

    def heading(self, s):
        """Return the heading of the path at ``s``, linear between segment mid-points.

        Parameters
        ----------
        s : array_like
            Path distance [m].

        Returns
        -------
        numpy.ndarray
            Angle of the direction of travel from the x axis, counter-clockwise [rad].
        """
        d = np.diff(self.vertices, axis=0)
        theta = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        mid = 0.5 * (self.arclength[1:] + self.arclength[:-1])
        return np.interp(np.asarray(s, float), mid, theta)

    def distance_to(self, points, s_from=0.0, s_to=None):
        """Return the distance of points to the part of the path between two path distances.

        Parameters
        ----------
        points : array_like
            Points (x, y), shape (m, 2) [m].
        s_from : float, optional
            Start of the part [m].
        s_to : float, optional
            End of the part (default the path's end) [m].

        Returns
        -------
        numpy.ndarray
            Shortest distance of each point to that part, shape (m,) [m].
        """
        s_to = self.length if s_to is None else float(s_to)
        inner = self.arclength[(self.arclength > s_from) & (self.arclength < s_to)]
        poly = self.point(np.concatenate([[s_from], inner, [s_to]]))
        return _distance_to_polyline(np.atleast_2d(np.asarray(points, float)), poly)


def _distance_to_polyline(points, poly):
    a, b = poly[:-1], poly[1:]
    d = b - a
    L2 = np.maximum(np.sum(d * d, axis=1), 1e-300)
    rel = points[:, None, :] - a[None, :, :]
    t = np.clip(np.sum(rel * d[None], axis=2) / L2[None], 0.0, 1.0)
    close = a[None] + t[..., None] * d[None]
    return np.sqrt(np.min(np.sum((points[:, None, :] - close) ** 2, axis=2), axis=1))


def passage_path(vertices):
    """Validate a polyline path and return it with its arc length.

    Parameters
    ----------
    vertices : array_like
        Vertices (x, y) in site coordinates, shape (n, 2), n >= 2, finite; consecutive
        vertices distinct; the polyline must not cross or touch itself [m].

    Returns
    -------
    PassagePath
        The path.

    Raises
    ------
    ValueError
        If a coordinate is not finite, the shape is wrong, a segment has zero length, or
        the path crosses itself (naming the segments).
    """
    v = finite("path vertices", vertices)
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 2:
        raise ValueError(f"path vertices must have shape (n >= 2, 2), got {v.shape}")
    seg = np.linalg.norm(np.diff(v, axis=0), axis=1)
    scale = max(float(np.ptp(v, axis=0).max()), 1e-300)
    if np.any(seg <= 1e-12 * scale):
        k = int(np.argmin(seg))
        raise ValueError(f"path vertices {k} and {k + 1} coincide ({v[k].tolist()}): zero-length segment")
    hit = _self_crossing(v, scale)
    if hit is not None:
        i, j = hit
        raise ValueError(f"the path crosses itself: segment {i} ({v[i].tolist()} -> {v[i + 1].tolist()}) meets "
                         f"segment {j} ({v[j].tolist()} -> {v[j + 1].tolist()})")
    return PassagePath(vertices=v, arclength=np.concatenate([[0.0], np.cumsum(seg)]))


def headland_path(length, width, *, origin=(0.0, 0.0), heading=0.0, n_arc=16, turn="left"):
    """Build a field path: a straight run, a half-circle headland turn and the run back.

    Parameters
    ----------
    length : float
        Length of each straight run, > 0 [m].
    width : float
        Distance between the two runs (the working width), the turn's diameter, > 0 [m].
    origin : tuple of float, optional
        Start of the first run (x, y) [m].
    heading : float, optional
        Direction of the first run from the x axis, counter-clockwise [rad].
    n_arc : int, optional
        Chords of the half circle (>= 2).
    turn : {"left", "right"}, optional
        Side of the turn.

    Returns
    -------
    numpy.ndarray
        Vertices, shape (n_arc + 3, 2) [m].
    """
    length, width = positive_scalar("length", length), positive_scalar("width", width)
    if int(n_arc) != n_arc or n_arc < 2:
        raise ValueError(f"n_arc must be an integer >= 2, got {n_arc!r}")
    if turn not in ("left", "right"):
        raise ValueError(f"turn must be 'left' or 'right', got {turn!r}")
    side = 1.0 if turn == "left" else -1.0
    R = 0.5 * width
    phi = np.linspace(-0.5 * np.pi, 0.5 * np.pi, int(n_arc) + 1)
    arc = np.stack([length + R * np.cos(phi), side * (R + R * np.sin(phi))], axis=1)
    local = np.vstack([[0.0, 0.0], arc, [0.0, side * width]])
    c, s = math.cos(float(heading)), math.sin(float(heading))
    ox, oy = (float(v) for v in finite("origin", origin))
    return np.stack([ox + c * local[:, 0] - s * local[:, 1], oy + s * local[:, 0] + c * local[:, 1]], axis=1)


# --------------------------------------------------------------------------
# the passage in time
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class PassageTimeline:
    """The vehicle's reference point over the passage, sampled at a uniform time step.

    Parameters
    ----------
    time : numpy.ndarray
        Times from the start of the passage, k dt, shape (n,) [s].
    distance : numpy.ndarray
        Path distance s(t), shape (n,) [m].
    speed : numpy.ndarray
        Speed v(s(t)), shape (n,) [m/s].
    position : numpy.ndarray
        Reference point p(s(t)), shape (n, 2) [m].
    heading : numpy.ndarray
        Heading theta(s(t)), shape (n,) [rad].
    duration : float
        Time from start to stop, int ds / v [s].
    knots : tuple
        The speed profile as ``(s [m], v [m/s])`` arrays, the breakpoints on [start, stop].
    """

    time: np.ndarray
    distance: np.ndarray
    speed: np.ndarray
    position: np.ndarray
    heading: np.ndarray
    duration: float
    knots: tuple


def _speed_knots(speed_profile, start, stop):
    """Breakpoints (s, v) of the piecewise-linear speed on [start, stop], all v > 0."""
    if np.ndim(speed_profile) == 0:
        v = positive_scalar("speed", speed_profile)
        return np.array([start, stop]), np.array([v, v])
    try:
        s_k, v_k = (np.asarray(a, float).ravel() for a in speed_profile)
    except (TypeError, ValueError):
        raise ValueError("speed_profile must be a speed [m/s] or a pair (path distance [m], speed [m/s])") from None
    s_k, v_k = finite("speed_profile distances", s_k), finite("speed_profile speeds", v_k)
    if s_k.size != v_k.size or s_k.size < 1:
        raise ValueError(f"speed_profile distances and speeds must have the same non-zero length, got "
                         f"{s_k.size} and {v_k.size}")
    if np.any(np.diff(s_k) <= 0):
        raise ValueError(f"speed_profile distances must be strictly increasing, got {s_k.tolist()}")
    inner = (s_k > start) & (s_k < stop)
    s = np.concatenate([[start], s_k[inner], [stop]])
    v = np.interp(s, s_k, v_k)
    if np.any(v <= 0):
        k = int(np.argmin(v))
        raise ValueError(f"speed_profile must be > 0 on the moving leg [{start:g}, {stop:g}] m; it is "
                         f"{v[k]:g} m/s at s = {s[k]:g} m")
    return s, v


def passage_timeline(path, speed_profile, start, stop, dt):
    """Sample the reference point's motion along the path at a uniform time step.

    Parameters
    ----------
    path : PassagePath or array_like
        The path (:func:`passage_path`) or its vertices, shape (n, 2) [m].
    speed_profile : float or tuple
        A constant speed [m/s], or ``(s, v)``: speeds v at path distances s (strictly
        increasing), linear in s between them and constant beyond; > 0 on [start, stop]
        [m, m/s].
    start : float
        Path distance where the passage starts, 0 <= start < stop [m].
    stop : float
        Path distance where it stops, <= the path length [m].
    dt : float
        Time step [s].

    Returns
    -------
    PassageTimeline
        Times k dt <= duration and the reference point's distance, speed, position and
        heading.
    """
    path = path if isinstance(path, PassagePath) else passage_path(path)
    start = float(finite("passage start", start))
    stop = float(finite("passage stop", stop))
    if not (0.0 <= start < stop <= path.length * (1 + 1e-12)):
        raise ValueError(f"the passage must satisfy 0 <= start < stop <= path length ({path.length:g} m), "
                         f"got start = {start:g}, stop = {stop:g} m")
    stop = min(stop, path.length)
    dt = positive_scalar("dt", dt)
    s_b, v_b = _speed_knots(speed_profile, start, stop)
    ds = np.diff(s_b)
    g = np.diff(v_b) / ds
    linear = np.abs(g) * ds <= 1e-12 * v_b[:-1]
    with np.errstate(divide="ignore", invalid="ignore"):
        leg_t = np.where(linear, ds / v_b[:-1], np.log(v_b[1:] / v_b[:-1]) / np.where(linear, 1.0, g))
    t_b = np.concatenate([[0.0], np.cumsum(leg_t)])
    duration = float(t_b[-1])
    n = int(math.floor(duration / dt * (1 + 1e-12))) + 1
    if n < 2:
        raise ValueError(f"the passage ({duration:g} s) is shorter than one time step dt = {dt:g} s")
    if n > 20_000_000:
        raise ValueError(f"the passage ({duration:g} s) has {n} steps of dt = {dt:g} s; use a larger dt")
    t = np.arange(n) * dt
    k = np.clip(np.searchsorted(t_b, t, side="right") - 1, 0, ds.size - 1)
    tau = t - t_b[k]
    gk, v0 = g[k], v_b[k]
    lin = linear[k]
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        e = np.exp(np.where(lin, 0.0, gk) * tau)
        s = s_b[k] + np.where(lin, v0 * tau, v0 * np.expm1(np.where(lin, 0.0, gk) * tau) / np.where(lin, 1.0, gk))
    s = np.minimum(s, stop)
    speed = np.where(lin, v0, v0 * e)
    return PassageTimeline(time=t, distance=s, speed=speed, position=path.point(s), heading=path.heading(s),
                           duration=duration, knots=(s_b, v_b))


def _offsets(wheel_offsets):
    off = finite("wheel_offsets", wheel_offsets)
    off = off.reshape(1, 2) if off.shape == (2,) else off
    if off.ndim != 2 or off.shape[1] != 2 or off.shape[0] < 1:
        raise ValueError(f"wheel_offsets must have shape (n_wheels, 2) (forward, left) [m], got {off.shape}")
    return off


def wheel_positions(timeline, wheel_offsets):
    """Return the wheels' contact points over the passage, a rigid body following the path's heading.

    Parameters
    ----------
    timeline : PassageTimeline
        The reference point's motion (:func:`passage_timeline`).
    wheel_offsets : array_like
        Offsets of each wheel from the reference point in the vehicle frame, (forward,
        left), shape (n_wheels, 2) [m].

    Returns
    -------
    numpy.ndarray
        Contact points, shape (n_wheels, n_time, 2) [m].
    """
    off = _offsets(wheel_offsets)
    c, s = np.cos(timeline.heading), np.sin(timeline.heading)
    a, b = off[:, 0, None], off[:, 1, None]
    x = timeline.position[None, :, 0] + a * c[None] - b * s[None]
    y = timeline.position[None, :, 1] + a * s[None] + b * c[None]
    return np.stack([x, y], axis=-1)
