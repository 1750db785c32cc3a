"""Study configuration: safe YAML loading, JSON-schema validation, physics checks.

One schema (``vsoil/study/schemas/config.schema.yaml``, linked from ``workflow/schemas/``)
is the single source of the structure, types, defaults and units. After it,
:func:`validate_case` checks what a schema cannot express (gamma_d <= gamma_d,max,
c_S < c_P, Poisson's ratio >= 0 unless allowed, complete suspension data, the
sinkage band inside the solved range).

Every failure raises :class:`ConfigError` (a ``ValueError``) whose message names
the source file, the key path and the reason, e.g.
``config.yaml: cases.ref_clay.vehicle.sprung_mass: -5 is less than or equal to
the minimum of 0``.
"""

from __future__ import annotations

import copy
import functools
import re
from importlib import resources
from pathlib import Path

import numpy as np
import yaml


class ConfigError(ValueError):
    """An invalid study configuration; the message names file, key and reason."""


@functools.lru_cache(maxsize=1)
def load_schema():
    """The study JSON schema as a dict (read once; callers must not modify it)."""
    text = resources.files("vsoil").joinpath("study/schemas/config.schema.yaml").read_text()
    return yaml.safe_load(text)


class _UniqueKeyLoader(yaml.SafeLoader):
    """A safe YAML loader that rejects duplicated mapping keys (e.g. two cases of one name)."""


def _construct_mapping(loader, node, deep=False):
    seen = {}
    for key_node, _ in node.value:
        if key_node.tag == "tag:yaml.org,2002:merge":
            continue  # "<<: *anchor" merges are allowed to be overridden
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise ConfigError(
                f"line {key_node.start_mark.line + 1}: duplicated key {key!r} "
                f"(first at line {seen[key] + 1})"
            )
        seen[key] = key_node.start_mark.line
    return yaml.SafeLoader.construct_mapping(loader, node, deep=deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
# YAML 1.1 (PyYAML) reads 8.0e5 or 3e-4 without a signed exponent as a string;
# accept the scientific notation every engineer writes.
_UniqueKeyLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"
               r"|^[-+]?\.[0-9_]+(?:[eE][-+]?[0-9]+)?$"),
    list("-+0123456789."),
)


def load_yaml(path):
    """Load a YAML file safely (no object construction), rejecting duplicate keys."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read ({exc.strerror})") from None
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML: {exc}") from None
    if data is None:
        raise ConfigError(f"{path}: empty file")
    return data


def _path(parts):
    return ".".join(str(p) for p in parts) or "<top level>"


def _fill_defaults(instance, schema, root):
    """Insert schema ``default`` values for missing properties, recursively (in place)."""
    if "$ref" in schema:
        schema = _resolve(schema["$ref"], root)
    if isinstance(instance, dict):
        for key, sub in schema.get("properties", {}).items():
            if "$ref" in sub:
                sub = {**_resolve(sub["$ref"], root), **{k: v for k, v in sub.items() if k != "$ref"}}
            if key not in instance and "default" in sub:
                instance[key] = copy.deepcopy(sub["default"])
            if key in instance:
                _fill_defaults(instance[key], sub, root)
        extra = schema.get("additionalProperties")
        if isinstance(extra, dict):
            for key, value in instance.items():
                if key not in schema.get("properties", {}):
                    _fill_defaults(value, extra, root)


def _resolve(ref, root):
    node = root
    for part in ref.lstrip("#/").split("/"):
        node = node[part]
    return node


def _schema_errors(instance, schema):
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema)
    return sorted(validator.iter_errors(instance), key=lambda e: list(map(str, e.absolute_path)))


def _validated(instance, schema, prefix, base):
    """Schema-check ``instance`` (raising with every error's key path) and fill defaults."""
    errors = _schema_errors(instance, schema)
    if errors:
        lines = [f"{prefix}{_path([*base, *e.absolute_path])}: {e.message}" for e in errors]
        raise ConfigError("\n".join(lines))
    instance = copy.deepcopy(instance)
    _fill_defaults(instance, schema, schema)
    return instance


def validate_case(case, *, where="case", source=None):
    """Validate one case (an entry under ``cases:``) and return it with defaults filled.

    Raises :class:`ConfigError` naming ``source``, the key and the reason.
    """
    schema = load_schema()
    prefix = f"{source}: " if source else ""
    if not isinstance(case, dict):
        raise ConfigError(f"{prefix}{where}: must be a mapping, got {type(case).__name__}")
    case = _validated(case, {**schema["$defs"]["case"], "$defs": schema["$defs"]}, prefix, [where])
    _physics_checks(case, where, prefix)
    return case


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
    veh = case["vehicle"]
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
        if veh["model"] != "quarter_car":
            fail("passage", "the time-domain passage needs vehicle.model quarter_car")
        rate = case["speed"] / case["passage"]["dx"]
        if rate < 250.0:
            fail("passage.dx", f"{case['passage']['dx']} m at {case['speed']} m/s samples at {rate:.0f} Hz; "
                 "the ISO 2631-1 Wk filter needs >= 250 Hz (dx <= speed/250)")
    freq = case["frequency"]
    if freq["max"] <= freq["min"]:
        fail("frequency.max", f"{freq['max']} Hz must exceed frequency.min = {freq['min']} Hz")
    lo, hi = case["sinkage_band"]
    if not lo < hi:
        fail("sinkage_band", f"[{lo}, {hi}] Hz: the lower edge must be below the upper edge")
    if lo < freq["min"] or hi > freq["max"]:
        fail("sinkage_band", f"[{lo}, {hi}] Hz lies outside the solved range "
             f"[{freq['min']}, {freq['max']}] Hz")


def validate_study(study, *, source=None, base=None):
    """Validate a whole study mapping; return it with defaults filled in every case.

    With ``base`` (the config file's directory) the soil-test files it names must exist.
    """
    prefix = f"{source}: " if source else ""
    if not isinstance(study, dict):
        raise ConfigError(f"{prefix}<top level>: must be a mapping, got {type(study).__name__}")
    if base is not None:
        study = _resolve_raw_inputs(study, prefix, Path(base))
    study = _validated(study, load_schema(), prefix, [])
    for name, case in study["cases"].items():
        _physics_checks(case, f"cases.{name}", prefix)
        if base is not None:
            _check_data_files(case, f"cases.{name}", prefix, Path(base))
    for fig, spec in study.get("figures", {}).items():
        for name in spec["cases"]:
            if name not in study["cases"]:
                raise ConfigError(f"{prefix}figures.{fig}.cases: unknown case {name!r}")
    for name in study.get("sweep", {}).get("sites", []):
        if name not in study["cases"]:
            raise ConfigError(f"{prefix}sweep.sites: unknown case {name!r}")
    if "sweep" in study:
        from .sweep import expand_sweep

        try:
            expand_sweep(study)
        except ConfigError as exc:
            raise ConfigError(f"{prefix}{exc}") from None
    for label, name in study.get("claims", {}).items():
        if name not in study["cases"]:
            raise ConfigError(f"{prefix}claims.{label}: unknown case {name!r}")
    return study


RAW_INPUTS = {
    # block -> (allowed keys, required keys, defaults)
    "soil.seismic_survey": ({"file", "poisson_ratio", "c_p", "f_min", "f_max"}, {"file"},
                            {"f_min": 5.0, "f_max": 60.0}),
    "roughness.profile": ({"file", "omega_min", "omega_max"}, {"file"},
                          {"omega_min": 0.15, "omega_max": 5.0}),
}


def _resolve_raw_inputs(study, prefix, base):
    """Turn raw-measurement blocks (a geophone survey, a surface profile) into numbers.

    See :mod:`vsoil.site`; errors name the file, the key and the reason.
    """
    from .site import resolve_case

    if not isinstance(study.get("cases"), dict):
        return study
    study = copy.deepcopy(study)
    for name, case in study["cases"].items():
        if not isinstance(case, dict):
            continue
        found = False
        for block, (allowed, required, defaults) in RAW_INPUTS.items():
            parent, key = block.split(".")
            spec = case.get(parent, {}).get(key) if isinstance(case.get(parent), dict) else None
            if spec is None:
                continue
            found = True
            where = f"{prefix}cases.{name}.{block}"
            if not isinstance(spec, dict):
                raise ConfigError(f"{where}: must be a mapping")
            if set(spec) - allowed:
                raise ConfigError(f"{where}: unknown keys {sorted(set(spec) - allowed)}")
            for k in required - set(spec):
                raise ConfigError(f"{where}.{k}: missing")
            if block == "soil.seismic_survey" and ("poisson_ratio" in spec) == ("c_p" in spec):
                raise ConfigError(f"{where}: give exactly one of poisson_ratio (assumed) or c_p "
                                  "(measured) to turn c_R into c_S")
            if block == "soil.seismic_survey" and any(k in case[parent] for k in ("c_p", "c_s")):
                raise ConfigError(f"{where}: give either c_p/c_s or seismic_survey, not both")
            if block == "roughness.profile" and any(k in case[parent] for k in ("c_sp", "n")):
                raise ConfigError(f"{where}: give either c_sp/n or profile, not both")
            if not (base / spec["file"]).is_file():
                raise ConfigError(f"{where}.file: {spec['file']!r} not found in {base}")
            case[parent][key] = {**defaults, **spec}
        if found:
            try:
                study["cases"][name] = resolve_case(case, base)
            except ValueError as exc:
                raise ConfigError(f"{prefix}cases.{name}: raw input: {exc}") from None
    return study


def _check_data_files(case, where, prefix, base):
    """Read every data file a case names, so malformed data fails before any job runs."""
    from ..io.readers import data_file_problem, read_geophone_csv, read_oedometer_csv
    from ..rheology import validate_oedometer_curves

    for test, spec in case.get("rheology_tests", {}).items():
        if "file" not in spec:
            continue
        key = f"{prefix}{where}.rheology_tests.{test}.file"
        path = base / spec["file"]
        problem = data_file_problem(path)  # not found, a directory, a device
        if problem is not None:
            raise ConfigError(f"{key}: {spec['file']!r} {problem} (in {base})")
        try:
            if test == "seismic":
                read_geophone_csv(path)
            else:
                validate_oedometer_curves(read_oedometer_csv(path, spec["kind"]), kind=spec["kind"])
        except ValueError as exc:
            raise ConfigError(f"{key}: {exc}") from None


def load_study(path):
    """Load and validate a study config file; errors name the file."""
    return validate_study(load_yaml(path), source=str(path), base=Path(path).resolve().parent)


def case_frequencies(case):
    """The log-spaced solve grid of a validated case [Hz]."""
    f = case["frequency"]
    return np.geomspace(f["min"], f["max"], int(f["points"]))
