"""The physics checks of one case that its schema cannot express, and its validity warnings.

After the schema (:func:`vsoil.study.config.validate_case`), a case is checked for what
would make it unphysical or make a stage fail late: gamma_d <= gamma_d,max, c_S < c_P,
Poisson's ratio >= 0 unless allowed, complete suspension data, vehicle keys the model uses,
the ISO 2631-1 needs of a passage (duration >= 2 s, sampling >= 250 Hz), the contact filter of
eq (35), the sinkage and wayside bands inside the solved range, the passage's field band,
layered soils, the Proctor and Fig. A2/A3 settings (``_physics_checks``). Where a valid
case leaves a model's verified range, :func:`validity_warnings` says so. Every refusal is a
:class:`~vsoil.study.validation_base.ConfigError` naming the key. :mod:`vsoil.study.config`
re-exports these names.
"""

from __future__ import annotations

import math

import numpy as np

from .._docstrings import expand_module
from .config_ranges import _range_checks, out_of_range
from .machine_case import check_machine_case, machine_from_case
from .validation_base import MACH_WARN, ConfigError, _poisson_ratio, _rayleigh_speed, check_speed


#: Poisson's ratio above which the disk receptance is flagged (its two quadratures are checked
#: against each other to nu = 0.49, docs/halfspace.md).
NU_WARN = 0.49
#: Fewest passage samples across the contact patch 2r before the rut profile is flagged.
PATCH_SAMPLES_WARN = 4


def validity_warnings(case):
    """Where a validated case leaves a model's verified range: a list of messages (empty: none).

    Each message names the key; the stages store them in every dataset (``model_validity``)
    and the workflow prints them before any job. Inputs beyond the hard limits
    (:data:`~vsoil.study.validation_base.MACH_REFUSE`) are refused by
    :func:`~vsoil.study.config.validate_case` instead.

    {params_case}

    Returns
    -------
    list of str
        One message per range left, naming the key; empty when there is none.
    """
    out = [f"{key}: {why} (allowed by allow_out_of_range)" for key, _, why in out_of_range(case)
           if case.get("allow_out_of_range")]
    soil = case["soil"]
    mach = case["speed"] / _rayleigh_speed(soil["c_p"], soil["c_s"])
    if mach > MACH_WARN:
        out.append(f"speed: Mach number V/c_R = {mach:.3f} > {MACH_WARN}: the wayside maps neglect the "
                   f"Doppler factor 1/(1 - M cos theta) (quasi-static moving source); peaks may be off by ~{mach:.0%}")
    nu = _poisson_ratio(soil["c_p"], soil["c_s"])
    if nu > NU_WARN:
        out.append(f"soil.c_p: Poisson's ratio {nu:.4f} > {NU_WARN}: the disk receptance is verified "
                   f"(fast vs contour quadrature) only up to nu = {NU_WARN}")
    if "passage" in case:
        if "machine" in case:  # the smallest patch of the machine
            radius = float(machine_from_case(case)[0].radii().min())
        else:
            radius = case["contact_radius"]
        samples = 2.0 * radius / case["passage"]["dx"]
        if samples < PATCH_SAMPLES_WARN:
            out.append(f"passage.dx: the contact patch 2r = {2 * radius:g} m spans only "
                       f"{samples:.1f} samples; the rut profile is not resolved")
    return out


def _physics_checks(case, where, prefix):
    def fail(key, reason):
        raise ConfigError(f"{prefix}{where}.{key}: {reason}")

    soil = case["soil"]
    if soil["dry_unit_weight"] > soil["max_dry_unit_weight"]:
        fail("soil.dry_unit_weight", f"{soil['dry_unit_weight']} kN/m^3 exceeds "
             f"max_dry_unit_weight {soil['max_dry_unit_weight']} kN/m^3 (denser than the Proctor maximum)")
    if soil["dry_unit_weight"] == soil["max_dry_unit_weight"]:
        fail("soil.dry_unit_weight", "equals max_dry_unit_weight: a fully compacted soil has no "
             "compaction loss factor (eq 9 gives 0)")
    if soil["c_s"] >= soil["c_p"]:
        fail("soil.c_s", f"{soil['c_s']} m/s must be smaller than c_p = {soil['c_p']} m/s")
    if soil["c_p"] / soil["c_s"] < np.sqrt(2.0) and not soil["allow_negative_poisson"]:
        fail("soil.c_p", f"c_p/c_s = {soil['c_p'] / soil['c_s']:.4f} < sqrt(2) means a negative "
             "Poisson's ratio; set soil.allow_negative_poisson: true if that is intended")
    _range_checks(case, fail, only="soil.")  # before c_R is computed from them (c_s = 1e-300 gives nu = 0.5)
    if "machine" in case:  # the whole machine instead of the quarter car (vsoil.study.machine)
        _range_checks(case, fail, only="machine.")  # before the machine is built (1e-300 Pa overflows its patch)
        check_machine_case(case, fail)
    veh = case.get("vehicle", {"model": "machine"})
    unused = sorted(set(veh) - {"model"} - VEHICLE_KEYS.get(veh["model"], frozenset()))
    if unused:
        fail(f"vehicle.{unused[0]}", f"is not used by model {veh['model']} (which takes "
             f"{', '.join(sorted(VEHICLE_KEYS[veh['model']]))}); remove it or change the model")
    if veh["model"] == "quarter_car":
        by_freq = {"suspension_frequency", "suspension_damping_ratio"} & veh.keys()
        by_coef = {"suspension_stiffness", "suspension_damping"} & veh.keys()
        if by_freq and by_coef:
            fail("vehicle", "give either suspension_frequency + suspension_damping_ratio or "
                 "suspension_stiffness + suspension_damping, not both")
        need = (["suspension_stiffness", "suspension_damping"] if by_coef
                else ["suspension_frequency", "suspension_damping_ratio"])
        for key in need:
            if key not in veh:
                fail(f"vehicle.{key}", "missing (required to define the suspension of a quarter_car)")
    if "passage" in case:
        duration = case["passage"]["length"] / case["speed"]
        if duration < 2.0:
            fail("passage.length", f"{case['passage']['length']} m at {case['speed']} m/s lasts "
                 f"{duration:.2f} s; the ISO 2631-1 ride measures need at least 2 s")
        if veh["model"] not in ("quarter_car", "machine"):
            fail("passage", "the time-domain passage needs vehicle.model quarter_car (or a machine: block)")
        rate = case["speed"] / case["passage"]["dx"]
        if rate < 250.0:
            fail("passage.dx", f"{case['passage']['dx']} m at {case['speed']} m/s samples at {rate:.0f} Hz; "
                 "the ISO 2631-1 Wk filter needs >= 250 Hz (dx <= speed/250)")
    rough = case["roughness"]
    if rough["contact_filter"] != "none" and rough["n_filtered"] < rough["n"]:
        fail("roughness.n_filtered", f"{rough['n_filtered']} is below roughness.n = {rough['n']}: the contact "
             "filter of eq (35) steepens the spectrum above f_crit (the tyre bridges wavelengths shorter than "
             "its patch); a smaller exponent would amplify them without bound (b(f) falls linearly with f)")
    freq = case["frequency"]
    if freq["max"] <= freq["min"]:
        fail("frequency.max", f"{freq['max']} Hz must exceed frequency.min = {freq['min']} Hz")
    _cross_key_checks(case, fail)
    lo, hi = case["sinkage_band"]
    if not lo < hi:
        fail("sinkage_band", f"[{lo}, {hi}] Hz: the lower edge must be below the upper edge")
    if lo < freq["min"] or hi > freq["max"]:
        fail("sinkage_band", f"[{lo}, {hi}] Hz lies outside the solved range "
             f"[{freq['min']}, {freq['max']}] Hz")
    n_in = _solved_in_band(freq, lo, hi)
    if n_in < MIN_BAND_FREQUENCIES:
        fail("sinkage_band", f"[{lo}, {hi}] Hz holds {n_in} of the {freq['points']} solved frequencies; "
             f"the z_rms integral needs at least {MIN_BAND_FREQUENCIES} (widen the band or raise "
             "frequency.points)")
    _range_checks(case, fail)


#: The vehicle keys each model uses (vsoil.vehicle.quarter_car.vehicle_from_config); any other is refused,
#: since it would be silently ignored.
VEHICLE_KEYS = {
    "rigid_wheel": frozenset({"unsprung_mass"}),
    "unsuspended_rigid": frozenset({"vehicle_mass"}),
    "unsuspended_tire": frozenset({"vehicle_mass", "tire_stiffness", "tire_loss_factor"}),
    "quarter_car": frozenset({"sprung_mass", "unsprung_mass", "tire_stiffness", "tire_loss_factor",
                              "suspension_frequency", "suspension_damping_ratio", "suspension_stiffness",
                              "suspension_damping"}),
}


def _settings_without_effect(study, prefix):
    """Refuse settings a case writes that would do nothing (checked on the case as written,
    before defaults): the non-linear settings and the Fig. A2 time steps without ``rheology``."""
    cases = study.get("cases")
    for name, case in (cases.items() if isinstance(cases, dict) else ()):
        if not isinstance(case, dict) or "rheology" in case:
            continue
        for key in ("linearization", "nonlinear"):
            if key in case:
                raise ConfigError(f"{prefix}cases.{name}.{key}: has no effect: the case has no rheology, and "
                                  "the non-linear solve runs only for a case with one")
        proctor = (case.get("rheology_tests") or {}).get("proctor") if isinstance(case.get("rheology_tests"), dict) else None
        for key in ("euler_dt", "euler_t_end"):
            if isinstance(proctor, dict) and key in proctor:
                raise ConfigError(f"{prefix}cases.{name}.rheology_tests.proctor.{key}: has no effect: the Fig. A2 "
                                  "convergence study simulates the case's rheology, and the case has none")


#: Blocks of a machine case that are not layered-aware: refused, as written, on a case with
#: ``soil.layers`` (the frequency-domain machine solve is; these would use the half-space).
#: Largest m with which the Proctor blow is simulated (rheology_tests.proctor): above it the
#: ODE of vsoil.ground.rheology.proctor_history overflows or loses its elastic-rate root at the
#: paper's a = B = 1.716e-5 (found for m = 0.6 ... 1 on the paper's clay and loam-like soils).
PROCTOR_MAX_M = 0.5

#: Fewest solved frequencies a band (sinkage, wayside) must hold: with fewer, the wayside
#: maps cannot be computed and z_rms would rest on interpolated values only.
MIN_BAND_FREQUENCIES = 2


def _solved_in_band(freq, lo, hi):
    """Number of frequencies of the log-spaced solve grid ``freq`` within [lo, hi] [Hz]."""
    f = np.geomspace(freq["min"], freq["max"], int(freq["points"]))
    return int(np.count_nonzero((f >= lo * (1 - 1e-12)) & (f <= hi * (1 + 1e-12))))


#: Relative difference allowed between ``soil.c_s`` (``c_p``) and the top layer's of ``soil.layers``.
LAYER_SOIL_RTOL = 0.01


def _cross_key_checks(case, fail):
    """Checks between keys that the schema cannot express, so that a valid case runs to its end."""
    freq = case["frequency"]
    way = case["wayside"]
    check_speed(case, fail)
    for axis in ("x", "y"):
        if not way[axis]["min"] < way[axis]["max"]:
            fail(f"wayside.{axis}", f"min {way[axis]['min']} m must be below max {way[axis]['max']} m")
    if way["y"]["min"] <= 0:
        fail("wayside.y.min", f"{way['y']['min']} m: receivers must lie beside the path (distance > 0)")
    if not way["f_min"] < way["f_max"]:
        fail("wayside.f_min", f"{way['f_min']} Hz must be below wayside.f_max = {way['f_max']} Hz")
    if way["f_min"] < freq["min"] or way["f_max"] > freq["max"]:
        fail("wayside", f"band [{way['f_min']}, {way['f_max']}] Hz lies outside the solved range "
             f"[{freq['min']}, {freq['max']}] Hz (frequency.min/max)")
    n_in = _solved_in_band(freq, way["f_min"], way["f_max"])
    if n_in < MIN_BAND_FREQUENCIES:
        fail("wayside", f"band [{way['f_min']}, {way['f_max']}] Hz holds {n_in} of the {freq['points']} "
             f"solved frequencies; the maps need at least {MIN_BAND_FREQUENCIES} (widen the band or raise "
             "frequency.points)")
    for name, (rx, ry) in way["receivers"].items():
        if abs(ry) < case.get("contact_radius", 0.0):  # a machine case has no wayside stage
            fail(f"wayside.receivers.{name}", f"|y| = {abs(ry)} m is inside the contact patch "
                 f"(radius {case['contact_radius']} m)")
    if "passage" in case:
        pas = case["passage"]
        # static_load has no schema default: several passes, or several axles of a machine on one track,
        # of a compacting soil take the bounded closure of eq (1), one pass the paper's
        if "static_load" not in pas:
            several = pas["passes"] > 1 or len(case.get("machine", {}).get("axles", ())) > 1
            pas["static_load"] = "hardening" if several and "rheology" in case else "dynamic_only"
        for key in ("field_x", "field_y"):
            start, end, points = pas[key]
            if not (float(points).is_integer() and points >= 2):
                fail(f"passage.{key}", f"the third entry is the number of points, an integer >= 2; got {points}")
            if not start < end:
                fail(f"passage.{key}", f"start {start} m must be below end {end} m")
        lo, hi = pas["field_band"]
        nyquist = case["speed"] / (2.0 * pas["dx"])
        if not lo < hi:
            fail("passage.field_band", f"[{lo}, {hi}] Hz: the lower edge must be below the upper edge")
        if hi > nyquist:
            fail("passage.field_band", f"upper edge {hi} Hz exceeds the passage's Nyquist frequency "
                 f"speed/(2 dx) = {nyquist:.1f} Hz")
        # the field keeps the record's rfft lines k df (k >= 1, below the Nyquist line) in the band
        n = round(pas["length"] / pas["dx"])
        df = case["speed"] / (n * pas["dx"])
        k_lo, k_hi = max(1, math.ceil(lo / df - 1e-9)), min((n - 1) // 2, math.floor(hi / df + 1e-9))
        if k_lo > k_hi:
            fail("passage.field_band", f"[{lo}, {hi}] Hz holds no frequency of the passage: its record of "
                 f"{pas['length']} m at {case['speed']} m/s resolves multiples of {df:.4g} Hz")
        if "rheology" not in case:
            for key, value, default in (("static_load", pas["static_load"], "dynamic_only"),
                                        ("passes", pas["passes"], 1)):
                if value != default:
                    fail(f"passage.{key}", f"{value!r} needs the case's rheology (a passage without "
                         "it is linear and does not compact the soil)")
    layers = case["soil"].get("layers")
    if layers:
        for i, lay in enumerate(layers):
            last = i == len(layers) - 1
            if last == ("thickness" in lay):
                fail(f"soil.layers[{i}]", "the half-space (the last entry) has no thickness; every layer above it "
                     "needs one" if last else "a layer above the half-space needs its thickness [m]")
            if not lay["c_s"] < lay["c_p"]:
                fail(f"soil.layers[{i}].c_s", f"{lay['c_s']} m/s must be below c_p = {lay['c_p']} m/s")
            if lay["c_p"] / lay["c_s"] < np.sqrt(2.0) and not case["soil"]["allow_negative_poisson"]:
                fail(f"soil.layers[{i}].c_p", f"c_p/c_s = {lay['c_p'] / lay['c_s']:.4f} < sqrt(2): a negative "
                     f"Poisson's ratio ({_poisson_ratio(lay['c_p'], lay['c_s']):.4f}) in layer {i}; set "
                     "soil.allow_negative_poisson: true if that is intended")
        top = layers[0]
        for key in ("c_s", "c_p"):  # one truth: the homogeneous stages use soil.c_*, the layered the top layer
            a, b = float(case["soil"][key]), float(top[key])
            if abs(a - b) > LAYER_SOIL_RTOL * max(a, b):
                fail(f"soil.{key}", f"{a:g} m/s (soil.{key}, used by the homogeneous stages) contradicts the top "
                     f"layer's {b:g} m/s (soil.layers[0].{key}, used by the layered stage) by more than "
                     f"{LAYER_SOIL_RTOL:.0%}: the stages would describe different grounds; make them equal")
    if case.get("layered", {}).get("passage") and "passage" not in case:
        fail("layered.passage", "true, but the case has no passage block: there is no time-domain passage to "
             "run on each profile (add a passage block or remove layered.passage)")
    tests = case.get("rheology_tests", {})
    proctor = tests.get("proctor")
    if proctor:
        from vsoil.ground.rheology import FIG_A3_TIME

        for key, m in (("rheology_tests.proctor.m", proctor["m"]), ("rheology.m", case.get("rheology", {}).get("m"))):
            if m is not None and m > PROCTOR_MAX_M:
                fail(key, f"{m} is above {PROCTOR_MAX_M}, where the Proctor blow of App. A "
                     "(vsoil.ground.rheology.proctor_history, run by the Proctor fit and by the Fig. A2/A3 study of "
                     "rheology_tests.proctor) fails at the paper's a = B (sinh overflow or a lost root of the "
                     f"elastic rate); it is tested for 0 <= m <= {PROCTOR_MAX_M}")

        if proctor["euler_t_end"] < FIG_A3_TIME:
            fail("rheology_tests.proctor.euler_t_end", f"{proctor['euler_t_end']} s ends before "
                 f"t = {FIG_A3_TIME} s, where the convergence study reads the strain (Fig. A3)")
        for dt in proctor["euler_dt"]:
            if dt > FIG_A3_TIME / 10.0:
                fail("rheology_tests.proctor.euler_dt", f"{dt} s is too coarse: the convergence study reads "
                     f"the strain at t = {FIG_A3_TIME} s (Fig. A3) and needs at least 10 steps before it "
                     f"(dt <= {FIG_A3_TIME / 10.0:g} s)")
    seismic = tests.get("seismic")
    if seismic and not seismic["f_min"] < seismic["f_max"]:
        fail("rheology_tests.seismic.f_min", f"{seismic['f_min']} Hz must be below f_max = {seismic['f_max']} Hz")


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())
