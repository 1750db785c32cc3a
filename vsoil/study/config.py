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

Its parts, each re-exported here: :mod:`vsoil.study.config_yaml` (safe YAML loading,
:func:`load_yaml`, :func:`merge_configs`), :mod:`vsoil.study.config_ranges` (the plausible
range of every key, :data:`RANGE_KEYS`, :func:`out_of_range`) and
:mod:`vsoil.study.case_checks` (the physics checks after the schema, :func:`validity_warnings`).
This module holds the schema: loading it, checking a case against it with every error's key
path, filling its defaults, and :func:`validate_case`, which runs the rest.

Where it sits: below every stage. It and its parts import only
:mod:`vsoil.study.validation_base` (:class:`ConfigError`, :func:`check_speed`, re-exported here)
and the machine's inputs (:mod:`vsoil.study.machine_case`), so any stage may validate its case.
The study-level entry points that read the site data, expand the sweep and check the budget
(:func:`vsoil.study.validation.validate_study`, :func:`~vsoil.study.validation.prepare_study`,
:func:`~vsoil.study.validation.load_study`) are in :mod:`vsoil.study.validation`, above them.
"""

from __future__ import annotations

import copy
import difflib
import functools
import re
from importlib import resources

import numpy as np
import yaml

from .._docstrings import expand_module
from .case_checks import (  # noqa: F401  (the case checks, re-exported)
    LAYER_SOIL_RTOL, MIN_BAND_FREQUENCIES, NU_WARN, PATCH_SAMPLES_WARN, PROCTOR_MAX_M, VEHICLE_KEYS,
    _physics_checks, _settings_without_effect, validity_warnings)
from .config_ranges import (  # noqa: F401  (the range table, re-exported)
    INVERSION_RANGE_KEYS, RANGE_KEYS, out_of_range, range_table_markdown)
from .config_yaml import (  # noqa: F401  (the YAML loading, re-exported)
    MAX_YAML_DEPTH, MAX_YAML_NODES, _check_finite, _path, load_yaml, merge_configs, unshared_copy)
from .validation_base import (  # noqa: F401  (ConfigError, check_speed, MACH_REFUSE: re-exported)
    MACH_REFUSE, MACH_WARN, ConfigError, check_speed)


@functools.lru_cache(maxsize=1)
def load_schema():
    """The study JSON schema as a dict (read once; callers must not modify it)."""
    text = resources.files("vsoil").joinpath("study/schemas/config.schema.yaml").read_text()
    return yaml.safe_load(text)


#: A name that becomes a path component (study, case, figure, sweep entry): matched in full.
NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,99}")


def check_name(where, name):
    """Refuse a name that is to become a path component unless it matches :data:`NAME_PATTERN` in full.

    Letters, digits, ``_ . -``, starting with a letter or digit, at most 100
    characters.

    Parameters
    ----------
    where : str
        Key path of the name, used in the message.
    name : str
        The name.

    Returns
    -------
    str
        ``name``, unchanged.

    Raises
    ------
    ConfigError
        If the name does not match.
    """
    if not isinstance(name, str) or not NAME_PATTERN.fullmatch(name):
        raise ConfigError(f"{where}: {name!r} is not a valid name (letters, digits, '_', '.', '-', "
                          "starting with a letter or digit, at most 100 characters; no path separators, "
                          "control characters or '..')")
    return name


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


@functools.lru_cache(maxsize=1)
def _validator_class():
    """Draft 2020-12 with a strict ``integer``: 2008.0 is not an integer (JSON Schema says it
    is, and a float seed or grid size would then crash a job)."""
    import jsonschema

    base = jsonschema.Draft202012Validator
    checker = base.TYPE_CHECKER.redefine(
        "integer", lambda _, value: isinstance(value, int) and not isinstance(value, bool))
    return jsonschema.validators.extend(base, type_checker=checker)


def _schema_errors(instance, schema):
    validator = _validator_class()(schema)
    return sorted(validator.iter_errors(instance), key=lambda e: list(map(str, e.absolute_path)))


def _error_lines(error, prefix, base):
    """One message line per mistake; an unknown key gets a "did you mean" from the allowed keys."""
    where = _path([*base, *error.absolute_path])
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = sorted(error.schema.get("properties", {}))
        unknown = [k for k in error.instance if k not in allowed]
        if allowed and unknown:
            lines = []
            for key in unknown:
                close = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.6)
                hint = f"; did you mean {close[0]!r}?" if close else f"; allowed: {', '.join(allowed)}"
                lines.append(f"{prefix}{_path([*base, *error.absolute_path, key])}: unknown key{hint}")
            return lines
    return [f"{prefix}{where}: {error.message}"]


def _validated(instance, schema, prefix, base):
    """Schema-check ``instance`` (raising with every error's key path) and fill defaults.

    NaN, infinities and integers too large for a float are refused first (a schema's
    ``minimum`` is not violated by NaN), so that a study built in Python is held to the
    same rule as a file read by :func:`load_yaml`.
    """
    try:
        _check_finite(instance, tuple(base))
    except ConfigError as exc:
        raise ConfigError(f"{prefix}{exc}") from None
    errors = _schema_errors(instance, schema)
    if errors:
        lines = [line for e in errors for line in _error_lines(e, prefix, base)]
        raise ConfigError("\n".join(dict.fromkeys(lines)))
    instance = copy.deepcopy(instance)
    _fill_defaults(instance, schema, schema)
    return instance


def validate_case(case, *, where="case", source=None):
    """Validate one case (an entry under ``cases:``) and return it with defaults filled.

    Parameters
    ----------
    case : mapping
        The case as read from the config.
    where : str, optional
        Key path of the case, used in messages.
    source : str or path-like, optional
        Config file, used in messages.

    Returns
    -------
    dict
        The case with defaults filled in, values in SI units.

    Raises
    ------
    ConfigError
        Naming ``source``, the key and the reason.
    """
    schema = load_schema()
    prefix = f"{source}: " if source else ""
    if not isinstance(case, dict):
        raise ConfigError(f"{prefix}{where}: must be a mapping, got {type(case).__name__}")
    case = _validated(case, {**schema["$defs"]["case"], "$defs": schema["$defs"]}, prefix, [where])
    _physics_checks(case, where, prefix)
    case.setdefault("derived", {})["validity"] = validity_warnings(case)
    return case


def case_frequencies(case):
    """Return the log-spaced solve grid of a validated case.

    {params_case}

    Returns
    -------
    numpy.ndarray
        Frequencies [Hz].
    """
    f = case["frequency"]
    return np.geomspace(f["min"], f["max"], int(f["points"]))


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())
