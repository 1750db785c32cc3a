"""The inputs of a machine case: its ``machine:`` block -> a :class:`vsoil.vehicle.machine.Machine`.

The builder (:func:`machine_from_case`) and the cross-key checks of a machine case
(:func:`check_machine_case`), which the config layer (:func:`vsoil.study.config.validate_case`)
calls with its own ``fail`` and the machine stage (:mod:`vsoil.study.machine`) calls to build
the machine it solves, so that a valid case builds and solves. They need no stage, only the
vehicle physics, so they sit below both (the wheel statics are described in
:mod:`vsoil.study.machine`).
"""

from __future__ import annotations

import numpy as np

from vsoil.ground.moving_load import record_needed
from vsoil.vehicle import machine as mc
from vsoil.vehicle import tyre
from vsoil.vehicle.quarter_car import suspension_damping, suspension_stiffness
from .validation_base import MACH_REFUSE, ConfigError, _rayleigh_speed, check_speed


#: Relative residual of the equal-support statics above which the body is not supported
#: (e.g. every axle on one side of the centre of mass).
STATICS_TOLERANCE = 1e-9

#: Case blocks that need the quarter car (their stages are not run for a machine case). A machine
#: case may have ``passage`` (the time-domain machine passage, :mod:`vsoil.study.machine_passage`)
#: and ``rheology`` (its compaction law) instead.
QUARTER_CAR_ONLY = ()

#: Keys of the ``passage`` block that the machine passage does not use (the wayside field, the
#: seed spread, the multi-pass curve and the passes are quarter-car stages).
MACHINE_PASSAGE_UNUSED = ("passes", "spread_seeds", "pass_curve", "frames", "field_x", "field_y", "field_band")


def _raise(key, reason):
    raise ConfigError(f"case.{key}: {reason}")


def _wheel_layout(spec, fail):
    """(name, axle, x, y) of every wheel, axles in the order written, left wheel first."""
    lo, hi = spec["body_extent"]
    if not lo < hi:
        fail("machine.body_extent", f"[{lo}, {hi}] m: the rear end must be behind the front end")
    two = [name for name, ax in spec["axles"].items() if ax["tracks"] == 2]
    if two and "track_width" not in spec:
        fail(f"machine.axles.{two[0]}.tracks", "2 needs machine.track_width (distance between the wheels)")
    if two and "roll_inertia" not in spec:
        fail("machine.roll_inertia", f"missing (required by the two-track axle {two[0]!r}: the body rolls)")
    if not two:
        for key in ("track_width", "roll_inertia"):
            if key in spec:
                fail(f"machine.{key}", "has no effect: every axle has one track (tracks: 1)")
    wheels = []
    for name, ax in spec["axles"].items():
        if not lo <= ax["x"] <= hi:
            fail(f"machine.axles.{name}.x", f"{ax['x']} m lies outside the body, machine.body_extent "
                 f"[{lo}, {hi}] m")
        if ax["tracks"] == 1:
            wheels.append((name, name, float(ax["x"]), 0.0))
        else:
            half = 0.5 * float(spec["track_width"])
            wheels += [(f"{name}_left", name, float(ax["x"]), half), (f"{name}_right", name, float(ax["x"]), -half)]
    sx, sy = spec["driver_seat"]
    if not lo <= sx <= hi:
        fail("machine.driver_seat", f"x = {sx} m lies outside the body, machine.body_extent [{lo}, {hi}] m")
    if two and abs(sy) > 0.5 * float(spec["track_width"]) or not two and sy != 0.0:
        fail("machine.driver_seat", f"y = {sy} m lies outside the track (the body's width is taken as the "
             "track width; with one track the seat is on the centre line, y = 0)")
    return wheels


def _supported(T, weights, rhs, fail, key):
    """Least-squares statics T^T diag(weights) T b = rhs; fail if the body is not supported."""
    K = T.T @ (weights[:, None] * T)
    b = np.linalg.lstsq(K, rhs, rcond=1e-12)[0]
    if np.linalg.norm(K @ b - rhs) > STATICS_TOLERANCE * np.linalg.norm(rhs):
        fail(key, "the wheels cannot carry the body: the centre of mass (x = 0) must lie between the axles "
             "(a single axle must sit at x = 0)")
    return T @ b


def machine_from_case(case, fail=_raise):
    """Build the :class:`vsoil.vehicle.machine.Machine` of a case's ``machine:`` block.

    Parameters
    ----------
    case : mapping
        Case with a schema-checked ``machine`` block (defaults filled).
    fail : callable, optional
        ``fail(key, reason)`` raising the caller's error; default a
        :class:`vsoil.study.config.ConfigError` naming ``case.<key>``.

    Returns
    -------
    machine : vsoil.vehicle.machine.Machine
        The machine, wheels in the order of :func:`wheel_names`.
    loads : numpy.ndarray
        Static load of each wheel used for its contact patch [N].
    """
    spec = case["machine"]
    layout = _wheel_layout(spec, fail)
    axles = spec["axles"]
    M = float(spec["body_mass"])
    x = np.array([w[2] for w in layout])
    y = np.array([w[3] for w in layout])
    roll = bool(np.any(y != 0.0))
    T = np.stack([np.ones_like(x), x] + ([y] if roll else []), axis=1)
    rhs = np.zeros(T.shape[1])
    rhs[0] = M
    share = _supported(T, np.ones(x.size), rhs, fail, "machine.axles")
    for (_, axle, _, _), s in zip(layout, share):
        if not s > 0:
            fail(f"machine.axles.{axle}.x", f"the statics give this axle's wheels a body load of "
                 f"{s * mc.GRAVITY:.4g} N (<= 0): the centre of mass lies outside the wheelbase")
    k_s, c_s = [], []
    for (_, axle, _, _), m_s in zip(layout, share):
        ax = axles[axle]
        by_freq = {"suspension_frequency", "suspension_damping_ratio"} & ax.keys()
        by_coef = {"suspension_stiffness", "suspension_damping"} & ax.keys()
        if by_freq and by_coef:
            fail(f"machine.axles.{axle}", "give either suspension_frequency + suspension_damping_ratio or "
                 "suspension_stiffness + suspension_damping, not both")
        need = ["suspension_stiffness", "suspension_damping"] if by_coef else [
            "suspension_frequency", "suspension_damping_ratio"]
        for key in need:
            if key not in ax:
                fail(f"machine.axles.{axle}.{key}", "missing (required to define the axle's suspension)")
        if by_coef:
            k_s.append(float(ax["suspension_stiffness"]))
            c_s.append(float(ax["suspension_damping"]))
        else:
            k_s.append(float(suspension_stiffness(m_s, ax["suspension_frequency"])))
            c_s.append(float(suspension_damping(m_s, ax["suspension_frequency"], ax["suspension_damping_ratio"])))
    k_s = np.array(k_s)
    k_t = np.array([float(axles[a]["tire_stiffness"]) for _, a, _, _ in layout])
    m_u = np.array([float(axles[a]["unsprung_mass"]) for _, a, _, _ in layout])
    k_eq = 1.0 / (1.0 / k_s + 1.0 / k_t)
    loads = k_eq * _supported(T, k_eq, rhs * mc.GRAVITY, fail, "machine.axles") + m_u * mc.GRAVITY
    radii = []
    for (_, axle, _, _), w in zip(layout, loads):
        ax = axles[axle]
        if ("contact_radius" in ax) == ("inflation_pressure" in ax):
            fail(f"machine.axles.{axle}", "give exactly one of contact_radius or inflation_pressure (the "
                 "patch from the wheel load)")
        if "wheel_load" in ax and "inflation_pressure" not in ax:
            fail(f"machine.axles.{axle}.wheel_load", "has no effect without inflation_pressure")
        if not w > 0:
            fail(f"machine.axles.{axle}.x", f"the statics on the springs give a wheel load of {w:.4g} N (<= 0)")
        if "contact_radius" in ax:
            radii.append(float(ax["contact_radius"]))
        else:
            w = float(ax.get("wheel_load", w))
            radii.append(float(tyre.contact_radius(w, ax["inflation_pressure"], spec["carcass_pressure"])))
    loads = np.array([float(axles[a].get("wheel_load", w)) for (_, a, _, _), w in zip(layout, loads)])
    for i in range(len(layout)):
        for j in range(i):
            d = float(np.hypot(x[i] - x[j], y[i] - y[j]))
            if d <= radii[i] + radii[j]:
                fail(f"machine.axles.{layout[i][1]}", f"the contact patches of {layout[j][0]!r} and "
                     f"{layout[i][0]!r} overlap ({d:.3g} m apart, radii {radii[j]:.3g} and {radii[i]:.3g} m)")
    wheels = tuple(mc.Wheel(x=float(xw), y=float(yw), unsprung_mass=float(m), tire_stiffness=float(kt),
                            tire_loss_factor=float(axles[a]["tire_loss_factor"]), suspension_stiffness=float(ks),
                            suspension_damping=float(cs), contact_radius=r)
                   for (_, a, xw, yw), m, kt, ks, cs, r in zip(layout, m_u, k_t, k_s, c_s, radii))
    machine = mc.Machine(body_mass=M, pitch_inertia=float(spec["pitch_inertia"]), wheels=wheels,
                         roll_inertia=spec.get("roll_inertia") if roll else None,
                         driver_x=float(spec["driver_seat"][0]), driver_y=float(spec["driver_seat"][1]))
    return machine, loads


def wheel_names(case):
    """Return the names of a machine case's wheels: the axle's, or ``<axle>_left``, ``<axle>_right``.

    Parameters
    ----------
    case : mapping
        Case with a ``machine`` block.

    Returns
    -------
    list of str
        One name per wheel, in the order of the machine's wheels.
    """
    names = []
    for name, ax in case["machine"]["axles"].items():
        names += [name] if ax.get("tracks", 1) == 1 else [f"{name}_left", f"{name}_right"]
    return names


def check_layered_speed(case, fail):
    """Refuse a machine's speed from :data:`vsoil.study.validation_base.MACH_REFUSE` of the slowest layer's c_R.

    On layered ground the Rayleigh wave's phase speed tends, at short wavelengths, to the
    c_R of the top layer and is bounded below by the slowest layer's; the wayside field's
    moving source (quasi-static, Doppler neglected) and the layered moving-load integral
    (singular at the wave speed) need the speed well below it, as on the half-space
    (:func:`vsoil.study.validation_base.check_speed` checks ``soil.c_p``/``c_s``).

    Parameters
    ----------
    case : mapping
        Case with ``speed`` and, optionally, ``soil.layers``.
    fail : callable
        ``fail(key, reason)``, which raises the caller's error.
    """
    layers = case.get("soil", {}).get("layers") or []
    if not layers:
        return
    c_r = [_rayleigh_speed(float(lay["c_p"]), float(lay["c_s"])) for lay in layers]
    k = min(range(len(c_r)), key=c_r.__getitem__)
    mach = float(case["speed"]) / c_r[k]
    if mach >= MACH_REFUSE:
        fail("speed", f"{case['speed']} m/s is Mach {mach:.2f} of the slowest layer's Rayleigh speed (soil.layers "
             f"entry {k}: c_P {layers[k]['c_p']} m/s, c_S {layers[k]['c_s']} m/s, c_R {c_r[k]:.4g} m/s): the "
             f"moving-load field is singular at the wave speed and its quasi-static model is refused from "
             f"Mach {MACH_REFUSE}")


def check_layered_passage_record(case, fail):
    """Refuse a passage on ``soil.layers`` too short for the moving-load field of its recording grid.

    The wayside field of a machine passage on layered ground is the field of the moving loads
    (:func:`vsoil.ground.moving_load.moving_load_field`), which needs the force record to be at
    least the impulse-response window of the largest load-receiver distance
    (:func:`vsoil.ground.moving_load.record_needed`): here the passage ``length`` / ``speed``
    against the distances from the path to the corners of ``passage.field_x`` x ``field_y``.

    Parameters
    ----------
    case : mapping
        Machine case with ``speed``, ``machine`` and, optionally, ``soil.layers`` and ``passage``.
    fail : callable
        ``fail(key, reason)``, which raises the caller's error.
    """
    layers = case.get("soil", {}).get("layers") or []
    p = case.get("passage")
    if not layers or not p:
        return
    c_r = min(_rayleigh_speed(float(lay["c_p"]), float(lay["c_s"])) for lay in layers)
    xs = [float(ax["x"]) for ax in case["machine"]["axles"].values()]
    half_track = 0.5 * float(case["machine"].get("track_width", 0.0))
    fx, fy = p["field_x"], p["field_y"]
    reach = max(abs(fx[0] - p["length"]), abs(fx[1])) + max(xs) - min(xs)
    extent = float(np.hypot(reach, max(abs(fy[0]), abs(fy[1])) + half_track))
    need = record_needed(extent, c_r)
    record = p["length"] / float(case["speed"])
    if record < need:
        fail("passage.length", f"{p['length']} m at {case['speed']} m/s lasts {record:.3g} s; the wayside field of "
             f"the passage on layered ground (moving loads) needs {need:.3g} s for the field grid "
             f"(passage.field_x, field_y: {extent:.3g} m from the loads, the slowest layer's c_R {c_r:.4g} m/s): "
             "lengthen the passage or shrink the field grid")


def check_machine_case(case, fail):
    """Cross-key checks of a machine case (called by the config layer after the schema).

    Parameters
    ----------
    case : mapping
        Schema-checked case with a ``machine`` block.
    fail : callable
        ``fail(key, reason)``, which raises the caller's error.
    """
    if "vehicle" in case or "contact_radius" in case:
        fail("machine", "give either vehicle + contact_radius (the quarter car) or machine, not both")
    for key in QUARTER_CAR_ONLY:
        if key in case:
            fail(key, "is not available for a machine case: that stage solves the quarter car (vehicle:), "
                 "the machine stage is linear and frequency-domain")
    if "rheology" in case and "passage" not in case:
        fail("rheology", "has no effect in a machine case without a passage block (only the time-domain "
             "machine passage compacts the soil)")
    if "passage" in case and case["passage"].get("passes", 1) != 1:
        fail("passage.passes", "the machine passage drives the machine once (its wheels are the passes)")
    if case.get("sinkage_convention", "per_hz") != "per_hz":
        fail("sinkage_convention", "the machine stage integrates the per-Hz PSD over f (per_hz) only")
    machine_from_case(case, fail)
    check_layered_speed(case, fail)
    check_layered_passage_record(case, fail)
    pressures = case["machine"].get("inflation_sweep")
    if pressures is not None:
        if sorted(set(pressures)) != list(pressures):
            fail("machine.inflation_sweep", f"{pressures}: the pressures must be distinct and increasing")
        for name, ax in case["machine"]["axles"].items():
            if "inflation_pressure" not in ax:
                fail("machine.inflation_sweep", f"axle {name!r} has a contact_radius; the sweep sets every "
                     "tyre's inflation_pressure (give it instead)")
        for p in pressures:
            machine_from_case(_at_pressure(case, p), fail)
    grid = case["machine"].get("sweep")
    if grid is not None:
        _check_grid(case, grid, fail)
    _check_receivers(case, fail)


def _check_receivers(case, fail):
    """Named wayside receivers outside every wheel's track (the machine would drive over them)."""
    machine, _ = machine_from_case(case, fail)
    pos, radii = machine.positions(), machine.radii()
    for name, (_, ry) in case["wayside"]["receivers"].items():
        for (_, yw), r in zip(pos, radii):
            if abs(ry - yw) < r:
                fail(f"wayside.receivers.{name}", f"y = {ry} m lies in the track of a wheel at y = {yw:g} m "
                     f"(patch radius {r:.3g} m): the machine drives over it")
    grid = case["machine"].get("sweep")
    if grid is not None:
        d = grid["ppv_distance"]
        if np.any(np.abs(d - pos[:, 1]) < radii):
            fail("machine.sweep.ppv_distance", f"{d} m lies in the track of a wheel: the machine drives over "
                 "the receiver")


def _check_grid(case, grid, fail):
    """machine.sweep: pressures increasing, every tyre by pressure, each grid point a valid machine."""
    if "inflation_sweep" in case["machine"]:
        fail("machine.sweep", "give either machine.sweep or machine.inflation_sweep, not both (the sweep's "
             "inflation_pressure axis is the inflation sweep)")
    for key in ("inflation_pressure", "payload", "speed"):
        values = grid.get(key)
        if values is not None and sorted(set(values)) != list(values):
            fail(f"machine.sweep.{key}", f"{values}: the values must be distinct and increasing")
    for name, ax in case["machine"]["axles"].items():
        if "inflation_pressure" not in ax:
            fail("machine.sweep.inflation_pressure", f"axle {name!r} has a contact_radius; the sweep sets every "
                 "tyre's inflation_pressure (give it instead)")
        if "wheel_load" in ax and any(m != 0 for m in grid["payload"]):
            fail("machine.sweep.payload", f"axle {name!r} gives wheel_load, which the payload would not change "
                 "(leave the wheel loads to the statics)")
    for v in _grid_axes(case)[2]:
        check_speed({**case, "speed": float(v)}, lambda key, reason: fail(f"machine.sweep.{key}", reason))
        if "passage" in case:  # the sweep's rut passages (sweep_rut): the checks of the case's passage
            dx, length = float(case["passage"]["dx"]), float(grid["rut_length"])
            if v / dx < 250.0:
                fail("machine.sweep.speed", f"{v} m/s with passage.dx = {dx} m samples the rut passage at "
                     f"{v / dx:.0f} Hz; the ISO 2631-1 Wk filter needs >= 250 Hz (dx <= speed/250)")
            if length / v < 2.0:
                fail("machine.sweep.rut_length", f"{length} m at {v} m/s lasts {length / v:.2f} s; the "
                     "ride measures of the rut passage need at least 2 s")
    machine, _ = machine_from_case(case, fail)
    for p in grid["inflation_pressure"]:
        for m in grid["payload"]:
            machine_from_case(_grid_point(case, machine, p, m, case["speed"]), fail)


def _at_pressure(case, pressure):
    """The case with every tyre at the inflation pressure ``pressure`` [Pa]."""
    out = dict(case)
    out["machine"] = {**case["machine"], "axles": {name: {**ax, "inflation_pressure": float(pressure)}
                                                   for name, ax in case["machine"]["axles"].items()}}
    return out


def _grid_axes(case):
    """(pressures [Pa], payloads [kg], speeds [m/s]) of ``machine.sweep``."""
    grid = case["machine"]["sweep"]
    return (np.asarray(grid["inflation_pressure"], float), np.asarray(grid["payload"], float),
            np.asarray(grid.get("speed", [case["speed"]]), float))


def _grid_point(case, machine, pressure, payload, speed):
    """The case at one sweep point: every tyre at ``pressure`` [Pa], ``payload`` [kg] on the body at the
    centre of mass (inertias scaled with the mass: same radii of gyration), ``speed`` [m/s]; the
    suspensions keep the base machine's springs and dampers (its k_susp, C_susp)."""
    spec = {k: v for k, v in case["machine"].items() if k not in ("sweep", "inflation_sweep")}
    mass = float(spec["body_mass"])
    factor = (mass + float(payload)) / mass
    spec["body_mass"] = mass + float(payload)
    for key in ("pitch_inertia", "roll_inertia"):
        if key in spec:
            spec[key] = float(spec[key]) * factor
    first = {}
    for (_, axle, _, _), wheel in zip(_wheel_layout(case["machine"], _raise), machine.wheels):
        first.setdefault(axle, wheel)
    suspension = ("suspension_frequency", "suspension_damping_ratio", "suspension_stiffness", "suspension_damping")
    spec["axles"] = {name: {**{k: v for k, v in ax.items() if k not in suspension},
                            "suspension_stiffness": first[name].suspension_stiffness,
                            "suspension_damping": first[name].suspension_damping,
                            "inflation_pressure": float(pressure)}
                     for name, ax in case["machine"]["axles"].items()}
    return {**case, "speed": float(speed), "machine": spec}
