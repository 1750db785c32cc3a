"""Safe loading of a study's YAML config files: YAML 1.2 scalars, bounded size, plain unshared data.

:func:`load_yaml` reads one file (no object construction, no duplicated keys, at most
:data:`MAX_YAML_NODES` nodes once aliases are expanded and :data:`MAX_YAML_DEPTH` levels, no
NaN or infinity); :func:`merge_configs` deep-merges several as Snakemake merges its
``--configfile``; :func:`unshared_copy` copies config data so that no two places share an
object. Every failure is a :class:`~vsoil.study.validation_base.ConfigError` naming the file
and the line or key. :mod:`vsoil.study.config` re-exports these names.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import yaml

from .validation_base import ConfigError

#: Bounds of one config file: nodes after expanding every alias, and nesting depth.
MAX_YAML_NODES = 200_000
MAX_YAML_DEPTH = 40


class _Loader(yaml.SafeLoader):
    """A safe YAML loader with YAML 1.2 core-schema scalars and no duplicated keys.

    PyYAML follows YAML 1.1, where ``025`` is octal 21, ``5:56`` is 356 (base 60),
    ``yes``/``no``/``on``/``off`` are booleans and ``8.0e5`` is a string. Here scalars
    resolve as in YAML 1.2's core schema (``true``/``false``, decimal, ``0o``/``0x``
    integers, floats with or without a signed exponent, ``.inf``/``.nan``), and a
    decimal integer with a leading zero is refused, since YAML 1.1 tools read it as
    octal. Nothing else (no Python objects) is constructed.
    """


_Loader.yaml_implicit_resolvers = {}
for _tag, _regexp, _first in (
    ("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", "tTfF"),
    ("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""]),
    ("tag:yaml.org,2002:int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$", "-+0123456789"),
    ("tag:yaml.org,2002:float",
     r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
     r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$", "-+0123456789."),
    ("tag:yaml.org,2002:merge", r"^<<$", "<"),
):
    _Loader.add_implicit_resolver(_tag, re.compile(_regexp), list(_first))


def _construct_int(loader, node):
    text = loader.construct_scalar(node)
    sign, digits = (-1, text[1:]) if text[:1] == "-" else (1, text.lstrip("+"))
    if digits.startswith(("0o", "0x")):
        return sign * int(digits[2:], 8 if digits[1] == "o" else 16)
    if len(digits) > 1 and digits[0] == "0":
        raise ConfigError(f"line {node.start_mark.line + 1}: {text!r} has a leading zero, which YAML 1.1 "
                          f"tools read as an octal number; write {sign * int(digits)} (or 0o{digits[1:]} for octal)")
    return sign * int(digits)


def _construct_float(loader, node):
    text = loader.construct_scalar(node).lower()
    if text.endswith((".inf", ".nan")):
        return float(text.replace(".", ""))
    return float(text)


def _construct_mapping(loader, node, deep=False):
    seen = {}
    merges = 0
    for key_node, _ in node.value:
        if key_node.tag == "tag:yaml.org,2002:merge":
            # one "<<: *anchor" (or "<<: [*a, *b]") per mapping, whose keys the mapping may
            # override; a second "<<" is a duplicated key (which of the two wins differs
            # between YAML tools)
            merges += 1
            if merges > 1:
                raise ConfigError(f"line {key_node.start_mark.line + 1}: duplicated key '<<' (merge "
                                  "several anchors with one '<<: [*a, *b]')")
            continue
        if not isinstance(key_node, yaml.ScalarNode):
            raise ConfigError(f"line {key_node.start_mark.line + 1}: a mapping key must be a plain "
                              f"scalar (a name), not a {'sequence' if isinstance(key_node, yaml.SequenceNode) else 'mapping'}")
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise ConfigError(
                f"line {key_node.start_mark.line + 1}: duplicated key {key!r} "
                f"(first at line {seen[key] + 1})"
            )
        seen[key] = key_node.start_mark.line
    return yaml.SafeLoader.construct_mapping(loader, node, deep=deep)


_Loader.add_constructor("tag:yaml.org,2002:int", _construct_int)
_Loader.add_constructor("tag:yaml.org,2002:float", _construct_float)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _expanded_size(node, memo, depth=0):
    """Nodes of ``node`` with every alias expanded (an alias costs what it refers to)."""
    if depth > MAX_YAML_DEPTH:
        raise ConfigError(f"line {node.start_mark.line + 1}: nested deeper than {MAX_YAML_DEPTH} levels")
    if id(node) in memo:
        return memo[id(node)]
    size = 1
    if isinstance(node, yaml.MappingNode):
        size += sum(_expanded_size(k, memo, depth + 1) + _expanded_size(v, memo, depth + 1) for k, v in node.value)
    elif isinstance(node, yaml.SequenceNode):
        size += sum(_expanded_size(v, memo, depth + 1) for v in node.value)
    memo[id(node)] = size
    return size


def unshared_copy(data):
    """A copy of plain data (dicts, lists, scalars) in which no two places share an object.

    Unlike :func:`copy.deepcopy`, which keeps shared objects shared (a YAML alias stays an
    alias), every occurrence is copied; and it is several times faster on config data.

    Parameters
    ----------
    data : dict, list or scalar
        Loaded config data.

    Returns
    -------
    dict, list or scalar
        The copy.
    """
    if isinstance(data, dict):
        return {k: unshared_copy(v) for k, v in data.items()}
    if isinstance(data, list):
        return [unshared_copy(v) for v in data]
    return data


#: The largest integer a float can hold without overflowing to infinity.
_FLOAT_MAX_INT = int(np.finfo(float).max)


def _check_finite(data, parts=()):
    """Refuse NaN and infinities (``.nan``, ``.inf``, ``1e400``) anywhere, naming the key."""
    if isinstance(data, dict):
        for k, v in data.items():
            _check_finite(v, (*parts, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            _check_finite(v, (*parts, i))
    elif isinstance(data, float) and not np.isfinite(data):
        raise ConfigError(f"{_path(parts)}: {data!r} is not a finite number (NaN and infinities are "
                          "refused; a literal such as 1e400 overflows to infinity)")
    elif isinstance(data, int) and not isinstance(data, bool) and abs(data) > _FLOAT_MAX_INT:
        raise ConfigError(f"{_path(parts)}: an integer of {len(str(abs(data)))} digits is too large for "
                          "a floating-point number (every number of a study is used as a float)")


def load_yaml(path):
    """Load one YAML config file safely and return plain, unshared data.

    Safe loading (no object construction), YAML 1.2 numbers and booleans (see
    ``_Loader``), one document per file, no duplicated keys, at most
    :data:`MAX_YAML_NODES` nodes after alias expansion and :data:`MAX_YAML_DEPTH`
    levels, no NaN or infinity. Aliases are copied, so changing one place never changes
    another.

    Parameters
    ----------
    path : str or path-like
        YAML file.

    Returns
    -------
    object
        The parsed document (usually a dict).

    Raises
    ------
    ConfigError
        Naming the file (and line or key).
    """
    path = Path(path)
    if path.is_dir():
        raise ConfigError(f"{path}: is a directory, not a config file")
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a text file") from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read ({exc.strerror})") from None
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise ConfigError("empty file")
        size = _expanded_size(node, {})
        if size > MAX_YAML_NODES:
            raise ConfigError(f"{size} YAML nodes once aliases are expanded, more than the "
                              f"{MAX_YAML_NODES} a study may have (an alias bomb?)")
        data = loader.construct_document(node)
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
    except yaml.composer.ComposerError as exc:
        if "single document" in str(exc):
            raise ConfigError(f"{path}: holds several YAML documents ('---'); a config file is one "
                              "document") from None
        raise ConfigError(f"{path}: not valid YAML: {exc}") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML: {exc}") from None
    finally:
        loader.dispose()
    data = unshared_copy(data)
    try:
        _check_finite(data)
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
    return data


def merge_configs(paths):
    """Load several config files and deep-merge them in order (later files win).

    As Snakemake merges several ``--configfile``: mappings merge key by key,
    everything else is replaced. Every file is loaded with :func:`load_yaml`, so no
    two cases share an object and an override of one never changes another.

    Parameters
    ----------
    paths : sequence of str or path-like
        Config files, in order.

    Returns
    -------
    dict
        The merged config.
    """
    merged = {}
    for path in paths:
        data = load_yaml(path)
        if not isinstance(data, dict):
            raise ConfigError(f"{path}: <top level>: must be a mapping, got {type(data).__name__}")
        _merge(merged, data)
    return merged


def _merge(base, extra):
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            _merge(base[key], value)
        else:
            base[key] = value
    return base


def _path(parts):
    return ".".join(str(p) for p in parts) or "<top level>"
