"""The plausible range of every numeric key of a case, and its table for config/README.md.

:data:`RANGE_KEYS` maps key patterns of a case to a quantity of
:data:`vsoil.checks.PHYSICAL_RANGES`; :func:`out_of_range` lists the values outside their
range, which :func:`vsoil.study.config.validate_case` refuses unless the case's
``allow_out_of_range`` names them; :func:`range_table_markdown` writes the table the config
README shows. :mod:`vsoil.study.config` re-exports these names.
"""

from __future__ import annotations

from ..checks import INVERSION_SPAN_MAX, PHYSICAL_RANGES


#: The keys of a case (``*`` any name, ``[*]`` every entry of a list) whose values must lie in the
#: plausible range of their quantity (:data:`vsoil.checks.PHYSICAL_RANGES`); config/README.md
#: shows this table (:func:`range_table_markdown`). The bounds of a survey's inversion are
#: checked where the survey is read (:mod:`vsoil.study.validation`), with their span.
RANGE_KEYS = (
    ("soil.c_p", "wave_speed"), ("soil.c_s", "wave_speed"),
    ("soil.layers[*].c_p", "wave_speed"), ("soil.layers[*].c_s", "wave_speed"),
    ("soil.layers[*].rho", "density"), ("soil.layers[*].thickness", "thickness"),
    ("soil.dry_unit_weight", "unit_weight"), ("soil.max_dry_unit_weight", "unit_weight"),
    ("vehicle.sprung_mass", "mass"), ("vehicle.unsprung_mass", "mass"), ("vehicle.vehicle_mass", "mass"),
    ("vehicle.tire_stiffness", "stiffness"), ("vehicle.suspension_stiffness", "stiffness"),
    ("vehicle.suspension_damping", "damping"), ("vehicle.suspension_frequency", "frequency"),
    ("contact_radius", "radius"), ("speed", "speed"),
    ("frequency.min", "frequency"), ("frequency.max", "frequency"), ("sinkage_band[*]", "frequency"),
    ("wayside.f_min", "frequency"), ("wayside.f_max", "frequency"),
    ("rheology_tests.seismic.f_min", "frequency"), ("rheology_tests.seismic.f_max", "frequency"),
    ("machine.body_mass", "mass"), ("machine.pitch_inertia", "inertia"), ("machine.roll_inertia", "inertia"),
    ("machine.carcass_pressure", "carcass_pressure"), ("machine.inflation_sweep[*]", "pressure"),
    ("machine.sweep.inflation_pressure[*]", "pressure"), ("machine.sweep.speed[*]", "speed"),
    ("machine.axles.*.unsprung_mass", "mass"), ("machine.axles.*.tire_stiffness", "stiffness"),
    ("machine.axles.*.suspension_stiffness", "stiffness"), ("machine.axles.*.suspension_damping", "damping"),
    ("machine.axles.*.suspension_frequency", "frequency"), ("machine.axles.*.contact_radius", "radius"),
    ("machine.axles.*.inflation_pressure", "pressure"), ("machine.axles.*.wheel_load", "force"),
)
#: The inversion's search bounds (``soil.seismic_survey.inversion``): each bound in its range, and
#: high/low at most :data:`vsoil.checks.INVERSION_SPAN_MAX`.
INVERSION_RANGE_KEYS = (("soil.seismic_survey.inversion.c_s_bounds", "wave_speed"),
                        ("soil.seismic_survey.inversion.thickness_bounds", "thickness"))


def _range_walk(node, parts, path=""):
    """(key, value) of every value at the key pattern ``parts`` (module :data:`RANGE_KEYS`)."""
    if not parts:
        yield path, node
        return
    part, rest = parts[0], parts[1:]
    name, each = (part[:-3], True) if part.endswith("[*]") else (part, False)
    if not isinstance(node, dict):
        return
    items = node.items() if name == "*" else ([(name, node[name])] if name in node else [])
    for key, child in items:
        where = f"{path}.{key}" if path else str(key)
        if each:
            for i, value in enumerate(child if isinstance(child, list) else ()):
                yield from _range_walk(value, rest, f"{where}[{i}]")
        else:
            yield from _range_walk(child, rest, where)


def out_of_range(case):
    """Every value of a case outside its plausible range (:data:`RANGE_KEYS`).

    Parameters
    ----------
    case : mapping
        A case (after the schema).

    Returns
    -------
    list of tuple
        ``(key, pattern, message)`` per value outside its range, the message naming value and range.
    """
    out = []
    for pattern, quantity in RANGE_KEYS:
        for key, value in _range_walk(case, pattern.split(".")):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                continue
            why = PHYSICAL_RANGES[quantity].problem(value)
            if why is not None:
                out.append((key, pattern, why))
    return out


def _range_checks(case, fail, only=""):
    """Refuse a value outside its plausible range unless ``allow_out_of_range`` names its key
    (``only``: the keys starting so, checked before the rest)."""
    allowed = case.get("allow_out_of_range", [])
    patterns = {pattern for pattern, _ in RANGE_KEYS}
    found = out_of_range(case)
    if only:
        found = [f for f in found if f[1].startswith(only)]
        allowed = [a for a in allowed if a.startswith(only)]
    for entry in allowed:
        if entry not in patterns and entry not in {key for key, _, _ in found}:
            fail("allow_out_of_range", f"{entry!r} names no value outside its range (the keys of the range "
                 "table, config/README.md, e.g. 'speed' or 'machine.axles.front.inflation_pressure'); remove it")
    for key, pattern, why in found:
        if key not in allowed and pattern not in allowed:
            fail(key, f"{why}; if you mean it, list {key!r} in allow_out_of_range")


def range_table_markdown():
    """The table of physical ranges as Markdown (config/README.md shows it; a test compares).

    Returns
    -------
    str
        One row per quantity of :data:`vsoil.checks.PHYSICAL_RANGES` that a config key uses:
        quantity, range, unit, keys, why.
    """
    keys = {}
    for pattern, quantity in RANGE_KEYS + INVERSION_RANGE_KEYS:
        keys.setdefault(quantity, []).append(pattern)
    rows = ["| quantity | range | unit | keys | why |", "|---|---|---|---|---|"]
    for quantity, r in PHYSICAL_RANGES.items():
        if quantity in keys:
            rows.append(f"| {r.quantity} | [{r.low:g}, {r.high:g}] | {r.unit} | "
                        f"{', '.join(f'`{k}`' for k in keys[quantity])} | {r.why} |")
    rows.append(f"| an inversion's search span | high/low <= {INVERSION_SPAN_MAX:g} | - | "
                f"{', '.join(f'`{k}`' for k, _ in INVERSION_RANGE_KEYS)} | three decades; wider is not a prior |")
    return "\n".join(rows) + "\n"
