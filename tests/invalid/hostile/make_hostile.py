"""Write the hostile-input corpus (tests/invalid/hostile/*.yaml) from the entries below.

    python tests/invalid/hostile/make_hostile.py

Each file is a complete study config whose first line is ``# expect: <words the error
message must contain>`` and whose second line is ``# class: <class>`` (the kind of mistake,
see ``CLASSES``). Most are one small valid study (``_study()``) with one hostile change;
the YAML-level ones are written as text, since a YAML dumper would quote or normalize
exactly what they test. The files are committed; rerun this script after editing an entry
(``tests/test_invalid_corpus.py`` checks that the files match it).
"""

from __future__ import annotations

import copy
import re
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent

CLASSES = {
    "names": "outputs escaping or colliding in their folders (study, case, figure, sweep names)",
    "nonfinite": "NaN, infinities and overflowing literals",
    "yaml": "YAML 1.1 surprises and YAML-level attacks",
    "types": "type and unit mistakes",
    "crosskey": "mistakes between keys",
    "budget": "studies over their budget",
    "datafiles": "data files that are not data files",
    "derived": "user-written derived blocks",
    "unknown": "unknown keys (with a did-you-mean)",
}

_CASE = {
    "soil": {"water_content": 25, "dry_unit_weight": 10, "max_dry_unit_weight": 17, "c_p": 300, "c_s": 60},
    "vehicle": {"model": "quarter_car", "sprung_mass": 3600, "unsprung_mass": 400, "tire_stiffness": 800000.0,
                "tire_loss_factor": 0.1, "suspension_frequency": 1.5, "suspension_damping_ratio": 0.15},
    "speed": 5.56,
    "contact_radius": 0.178,
    "roughness": {"c_sp": 0.0003, "n": 1.6},
    "frequency": {"min": 0.1, "max": 200.0, "points": 200},
    "sinkage_band": [0.1, 150.0],
}
_PASSAGE = {"length": 20.0, "dx": 0.02, "seed": 2008}
_RHEOLOGY = {"a": 1.716e-05, "B": 1.716e-05, "m": 0.5}
_SWEEP = {"sites": ["site"], "vehicles": {"truck": copy.deepcopy(_CASE["vehicle"])},
          "loads": {"empty": {}, "loaded": {"sprung_mass": 7200}}, "speeds": [2.0, 5.56]}
_PAPER_DATA = "../../../config/paper"


def raw(text):
    """A literal written into the YAML as is (``.nan``, ``1e400``, ``5:56`` ...)."""
    return f"@@RAW<{text}>@@"


def _set(d, dotted, value):
    parts = dotted.split(".")
    for p in parts[:-1]:
        d = d.setdefault(p, {})
    if value is DELETE:
        del d[parts[-1]]
    else:
        d[parts[-1]] = value


DELETE = object()


def _study(case=None, *, top=None, name="site", extra_cases=None):
    """A valid one-case study with ``case`` = {dotted key: value} changes and ``top`` changes."""
    c = copy.deepcopy(_CASE)
    for k, v in (case or {}).items():
        _set(c, k, v)
    s = {"study": "hostile", "cases": {name: c}}
    for n, ch in (extra_cases or {}).items():
        e = copy.deepcopy(_CASE)
        for k, v in ch.items():
            _set(e, k, v)
        s["cases"][n] = e
    for k, v in (top or {}).items():
        _set(s, k, v)
    return s


def _dump(data):
    text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100, allow_unicode=False)
    return re.sub(r"""['"]?@@RAW<(.*?)>@@['"]?""", lambda m: m.group(1), text)


def _text(extra_case_lines="", top_lines="", head="study: hostile\n"):
    """The YAML text of the base study, with lines appended to the case and the top level."""
    body = yaml.safe_dump({"cases": {"site": _CASE}}, sort_keys=False, default_flow_style=False)
    return head + body + extra_case_lines + top_lines


ENTRIES = []


def entry(name, cls, expect, content):
    assert cls in CLASSES, cls
    assert all(e[0] != name for e in ENTRIES), name
    ENTRIES.append((name, cls, expect, content if isinstance(content, str) else _dump(content)))


# ------------------------------------------------------------------------------------- names
NAME_REASON = "is not a valid name"
entry("study_dotdot", "names", f"study: '..' {NAME_REASON}", _study(top={"study": ".."}))
entry("study_dot", "names", f"study: '.' {NAME_REASON}", _study(top={"study": "."}))
entry("study_slash", "names", "study: 'a/b' does not match", _study(top={"study": "a/b"}))
entry("study_absolute", "names", "study: '/tmp/x' does not match", _study(top={"study": "/tmp/x"}))
entry("study_trailing_newline", "names", f"study: 'hostile\\n' {NAME_REASON}", _study(top={"study": "hostile\n"}))
entry("study_tab", "names", "study: 'a\\tb' does not match", _study(top={"study": "a\tb"}))
entry("study_nul", "names", "study: 'a\\x00b' does not match", _study(top={"study": "a\0b"}))
entry("study_empty", "names", "study: '' does not match", _study(top={"study": ""}))
entry("study_dash_start", "names", f"study: '-rf' {NAME_REASON}", _study(top={"study": "-rf"}))
entry("study_too_long", "names", f"study: '{'s' * 101}' {NAME_REASON}", _study(top={"study": "s" * 101}))
entry("study_unicode", "names", "study: 'sit\u00e9' does not match", _study(top={"study": "sit\u00e9"}))
entry("case_dotdot", "names", f"cases...: '..' {NAME_REASON}", _study(name=".."))
entry("case_dot", "names", f"cases..: '.' {NAME_REASON}", _study(name="."))
entry("case_slash", "names", "cases: 'a/b' does not match", _study(name="a/b"))
entry("case_backslash", "names", "cases: 'a\\\\b' does not match", _study(name="a\\b"))
entry("case_trailing_newline", "names", f"'site\\n' {NAME_REASON}", _study(name="site\n"))
entry("case_carriage_return", "names", "cases: 'site\\r' does not match", _study(name="site\r"))
entry("case_hex_name", "names", f"cases.31: 31 {NAME_REASON}", "study: hostile\ncases:\n  0x1F:\n"
      + "".join("    " + ln + "\n" for ln in _dump(_CASE).splitlines()))
entry("figure_traversal", "names", f"figures.../../docs/img/fig4: '../../docs/img/fig4' {NAME_REASON}",
      _study(top={"figures": {"../../docs/img/fig4": {"kind": "displacements", "cases": ["site"]}}}))
entry("figure_dotdot", "names", f"'..' {NAME_REASON}",
      _study(top={"figures": {"..": {"kind": "stiffness", "cases": ["site"]}}}))
entry("figure_newline", "names", f"'fig4\\n' {NAME_REASON}",
      _study(top={"figures": {"fig4\n": {"kind": "stiffness", "cases": ["site"]}}}))
entry("figure_absolute", "names", f"'/etc/cron.d/x' {NAME_REASON}",
      _study(top={"figures": {"/etc/cron.d/x": {"kind": "stiffness", "cases": ["site"]}}}))
entry("sweep_vehicle_dotdot", "names", f"sweep.vehicles...: '..' {NAME_REASON}",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "vehicles": {"..": _CASE["vehicle"]}}}))
entry("sweep_load_slash", "names", f"sweep.loads.a/b: 'a/b' {NAME_REASON}",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "loads": {"a/b": {}}}}))
entry("sweep_vehicle_newline", "names", f"'truck\\n' {NAME_REASON}",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "vehicles": {"truck\n": _CASE["vehicle"]}}}))
entry("sweep_point_name_too_long", "names", "characters, more than the 200 a file name of the sweep may have",
      _study(name="s" * 99, top={"sweep": {**copy.deepcopy(_SWEEP), "sites": ["s" * 99],
                                           "vehicles": {"v" * 99: _CASE["vehicle"]}}}))
entry("case_named_like_a_report", "names", "cases.config_used.yaml: collides with the study's own output",
      _study(name="config_used.yaml"))
entry("case_named_like_a_figure_file", "names", "cases.fig4.png: collides with the figure 'fig4'",
      _study(extra_cases={"fig4.png": {}},
             top={"figures": {"fig4": {"kind": "displacements", "cases": ["site"]}}}))
entry("figure_named_sweep", "names", "figures.sweep: collides with the study's own output",
      _study(top={"sweep": copy.deepcopy(_SWEEP), "figures": {"sweep": {"kind": "stiffness", "cases": ["site"]}}}))
entry("cases_differ_only_in_case", "names", "cases.site and cases.Site differ only in letter case",
      _study(extra_cases={"Site": {}}))

# ---------------------------------------------------------------------------- non-finite
NF = "is not a finite number"
entry("nan_soil_c_p", "nonfinite", f"cases.site.soil.c_p: nan {NF}", _study({"soil.c_p": raw(".nan")}))
entry("inf_soil_water_content", "nonfinite", f"cases.site.soil.water_content: inf {NF}",
      _study({"soil.water_content": raw(".inf")}))
entry("overflow_vehicle_sprung_mass", "nonfinite", f"cases.site.vehicle.sprung_mass: inf {NF}",
      _study({"vehicle.sprung_mass": raw("1e400")}))
entry("neginf_tire_stiffness", "nonfinite", f"cases.site.vehicle.tire_stiffness: -inf {NF}",
      _study({"vehicle.tire_stiffness": raw("-.inf")}))
entry("inf_frequency_max", "nonfinite", f"cases.site.frequency.max: inf {NF}", _study({"frequency.max": raw(".Inf")}))
entry("nan_frequency_min", "nonfinite", f"cases.site.frequency.min: nan {NF}", _study({"frequency.min": raw(".NaN")}))
entry("nan_rheology_a", "nonfinite", f"cases.site.rheology.a: nan {NF}",
      _study({"rheology": {**_RHEOLOGY, "a": raw(".NAN")}}))
entry("overflow_rheology_B", "nonfinite", f"cases.site.rheology.B: inf {NF}",
      _study({"rheology": {**_RHEOLOGY, "B": raw("1.0e+400")}}))
entry("nan_wayside_loss_factor", "nonfinite", f"cases.site.wayside.loss_factor: nan {NF}",
      _study({"wayside.loss_factor": raw(".nan")}))
entry("inf_wayside_receiver", "nonfinite", f"cases.site.wayside.receivers.near.1: inf {NF}",
      _study({"wayside.receivers": {"near": [0.0, raw("+.inf")]}}))
entry("inf_passage_length", "nonfinite", f"cases.site.passage.length: inf {NF}",
      _study({"passage": {**_PASSAGE, "length": raw(".inf")}}))
entry("nan_passage_field_band", "nonfinite", f"cases.site.passage.field_band.1: nan {NF}",
      _study({"passage": {**_PASSAGE, "field_band": [0.5, raw(".nan")]}}))
entry("nan_sweep_speed", "nonfinite", f"sweep.speeds.1: nan {NF}",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "speeds": [2.0, raw(".nan")]}}))
entry("overflow_sweep_distance", "nonfinite", f"sweep.distances.0: inf {NF}",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "distances": [raw("1e400")]}}))
entry("inf_figure_ylim", "nonfinite", f"figures.fig4.ylim.1: inf {NF}",
      _study(top={"figures": {"fig4": {"kind": "displacements", "cases": ["site"], "ylim": [1e-10, raw(".inf")]}}}))
entry("explicit_float_tag_nan", "nonfinite", f"cases.site.contact_radius: nan {NF}",
      _study({"contact_radius": raw("!!float nan")}))
entry("nan_nonlinear_tolerance", "nonfinite", f"cases.site.nonlinear.tolerance: nan {NF}",
      _study({"rheology": _RHEOLOGY, "nonlinear": {"tolerance": raw(".nan")}}))
entry("inf_budget", "nonfinite", f"budget.memory_gib: inf {NF}", _study(top={"budget": {"memory_gib": raw(".inf")}}))
entry("nan_euler_dt", "nonfinite", f"cases.site.rheology_tests.proctor.euler_dt.0: nan {NF}",
      _study({"rheology": _RHEOLOGY, "rheology_tests": {"proctor": {"m": 0.5, "euler_dt": [raw(".nan")]}}}))
entry("inf_seismic_f_max", "nonfinite", f"cases.site.rheology_tests.seismic.f_max: inf {NF}",
      _study({"rheology_tests": {"seismic": {"file": f"{_PAPER_DATA}/seismic_shot.csv", "f_max": raw(".inf")}}}))
entry("inf_sinkage_band", "nonfinite", f"cases.site.sinkage_band.1: inf {NF}", _study({"sinkage_band": [0.1, raw(".inf")]}))
entry("huge_integer_speed", "nonfinite", "cases.site.speed: an integer of 401 digits is too large for a floating-point number",
      _study({"speed": raw("1" + "0" * 400)}))
entry("nan_survey_c_p", "nonfinite", f"cases.site.soil.seismic_survey.c_p: nan {NF}",
      _study({"soil": {"water_content": 20, "dry_unit_weight": 13, "max_dry_unit_weight": 17.5,
                       "seismic_survey": {"file": "../../../config/sites/example/geophones.csv", "c_p": raw(".nan")}}}))

# ----------------------------------------------------------------------------------- YAML
entry("leading_zero_int", "yaml", "line 6: '025' has a leading zero, which YAML 1.1 tools read as an octal number",
      _study({"soil.water_content": raw("025")}))
entry("leading_zero_negative", "yaml", "'-017' has a leading zero", _study({"wayside.x.min": raw("-017")}))
entry("sexagesimal_speed", "yaml", "cases.site.speed: '5:56' is not of type 'number'", _study({"speed": raw("5:56")}))
entry("yes_as_boolean", "yaml", "cases.site.soil.allow_negative_poisson: 'yes' is not of type 'boolean'",
      _study({"soil.allow_negative_poisson": raw("yes")}))
entry("off_as_boolean", "yaml", "cases.site.soil.allow_negative_poisson: 'off' is not of type 'boolean'",
      _study({"soil.allow_negative_poisson": raw("off")}))
entry("no_as_number", "yaml", "cases.site.vehicle.suspension_damping_ratio: 'no' is not of type 'number'",
      _study({"vehicle.suspension_damping_ratio": raw("no")}))
entry("on_as_enum", "yaml", "cases.site.soil.density_reading: 'on' is not one of ['wet', 'dry']",
      _study({"soil.density_reading": raw("on")}))
entry("hex_study_name", "yaml", "study: 31 is not of type 'string'", _study(top={"study": raw("0x1F")}))
entry("hex_points_too_few", "yaml", "cases.site.frequency.points: 15 is less than the minimum of 16",
      _study({"frequency.points": raw("0x0F")}))
entry("binary_literal", "yaml", "cases.site.frequency.points: '0b11111' is not of type 'integer'",
      _study({"frequency.points": raw("0b11111")}))
entry("underscore_number", "yaml", "cases.site.vehicle.sprung_mass: '3_600' is not of type 'number'",
      _study({"vehicle.sprung_mass": raw("3_600")}))
entry("date_as_seed", "yaml", "cases.site.passage.seed: '2008-01-01' is not of type 'integer'",
      _study({"passage": {**_PASSAGE, "seed": raw("2008-01-01")}}))
entry("timestamp_tag", "yaml", "cases.site.passage.seed: datetime.date(2008, 1, 1) is not of type 'integer'",
      _study({"passage": {**_PASSAGE, "seed": raw("!!timestamp 2008-01-01")}}))
entry("two_documents", "yaml", "holds several YAML documents ('---')", _text() + "---\n" + _text())
entry("document_end_then_more", "yaml", "holds several YAML documents ('---')",
      _text() + "...\n---\nstudy: other\n")
entry("alias_bomb", "yaml", "YAML nodes once aliases are expanded, more than the 200000",
      "study: hostile\n" + "".join(
          f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}" if i else "lol"] * 10) + "]\n" for i in range(9))
      + "cases: *l8\n")
entry("deep_nesting", "yaml", "nested deeper than 40 levels",
      _text(top_lines="description: " + "[" * 60 + "x" + "]" * 60 + "\n"))
entry("python_object_new", "yaml", "not valid YAML: could not determine a constructor for the tag",
      _text(top_lines="description: !!python/object/new:os.system [echo pwned]\n"))
entry("python_object_tag", "yaml", "not valid YAML: could not determine a constructor for the tag 'tag:yaml.org,2002:python/object:vsoil.study.config.ConfigError'",
      _study({"vehicle": raw("!!python/object:vsoil.study.config.ConfigError {args: [boom]}")}))
entry("python_name_tag", "yaml", "not valid YAML: could not determine a constructor for the tag 'tag:yaml.org,2002:python/name:os.system'",
      _text(top_lines="description: !!python/name:os.system ''\n"))
entry("python_tuple_tag", "yaml", "not valid YAML: could not determine a constructor",
      _study({"sinkage_band": raw("!!python/tuple [0.1, 150.0]")}))
entry("binary_tag", "yaml", "description: b'hostile' is not of type 'string'",
      _text(top_lines="description: !!binary aG9zdGlsZQ==\n"))
entry("set_tag", "yaml", "cases.site.sinkage_band: {", _study({"sinkage_band": raw("!!set {0.1, 150.0}")}))
entry("str_tag_number", "yaml", "cases.site.speed: '5.56' is not of type 'number'", _study({"speed": raw("!!str 5.56")}))
entry("duplicate_anchor", "yaml", "not valid YAML: found duplicate anchor 'v'",
      "study: hostile\nv1: &v {model: rigid_wheel, unsprung_mass: 400}\nv2: &v {model: rigid_wheel, unsprung_mass: 9}\n")
entry("undefined_alias", "yaml", "not valid YAML: found undefined alias 'truck'",
      _text().replace("    vehicle:\n", "    vehicle: *truck\n    vehicle_unused:\n", 1))
entry("merge_twice", "yaml", "duplicated key '<<'",
      _text().replace("    vehicle:\n", "    vehicle: &truck\n", 1)
      + "  heavy:\n    vehicle:\n      <<: *truck\n      <<: {sprung_mass: 7200}\n")
entry("merge_override_twice", "yaml", "duplicated key 'sprung_mass'",
      _text().replace("    vehicle:\n", "    vehicle: &truck\n", 1)
      + "  heavy:\n    vehicle:\n      <<: *truck\n      sprung_mass: 7200\n      sprung_mass: 9000\n")
entry("merge_scalar", "yaml", "not valid YAML: while constructing a mapping",
      _text().replace("    vehicle:\n", "    vehicle:\n      <<: 5\n", 1))
entry("tab_indentation", "yaml", "not valid YAML", "study: hostile\ncases:\n\tsite: {}\n")
entry("null_study", "yaml", "study: None is not of type 'string'", _study(top={"study": raw("~")}))
entry("not_utf8", "yaml", "not a text file", b"study: hostile\ndescription: \xff\xfe\n".decode("latin-1"))
entry("unhashable_key", "yaml", "a mapping key must be a plain scalar (a name), not a sequence",
      _text(top_lines="? [a, b]\n: 1\n"))

# ---------------------------------------------------------------------------------- types
entry("seed_float_integral", "types", "cases.site.passage.seed: 2008.0 is not of type 'integer'",
      _study({"passage": {**_PASSAGE, "seed": 2008.0}}))
entry("seed_float_fraction", "types", "cases.site.passage.seed: 2008.5 is not of type 'integer'",
      _study({"passage": {**_PASSAGE, "seed": 2008.5}}))
entry("seed_string", "types", "cases.site.passage.seed: '2008' is not of type 'integer'",
      _study({"passage": {**_PASSAGE, "seed": "2008"}}))
entry("seed_negative", "types", "cases.site.passage.seed: -1 is less than the minimum of 0",
      _study({"passage": {**_PASSAGE, "seed": -1}}))
entry("seed_huge", "types", "cases.site.passage.seed: 99999999999999999999 is greater than the maximum of 9223372036854775807",
      _study({"passage": {**_PASSAGE, "seed": raw("99999999999999999999")}}))
entry("seed_boolean", "types", "cases.site.passage.seed: True is not of type 'integer'",
      _study({"passage": {**_PASSAGE, "seed": True}}))
entry("speed_string", "types", "cases.site.speed: '5.56' is not of type 'number'", _study({"speed": "5.56"}))
entry("speed_list", "types", "cases.site.speed: [5.56] is not of type 'number'", _study({"speed": [5.56]}))
entry("speed_with_unit", "types", "cases.site.speed: '20 km/h' is not of type 'number'", _study({"speed": "20 km/h"}))
entry("soil_as_list", "types", "cases.site.soil: [25, 10, 17, 300, 60] is not of type 'object'",
      _study({"soil": [25, 10, 17, 300, 60]}))
entry("frequency_points_float", "types", "cases.site.frequency.points: 200.0 is not of type 'integer'",
      _study({"frequency.points": 200.0}))
entry("wayside_points_float", "types", "cases.site.wayside.x.points: 81.0 is not of type 'integer'",
      _study({"wayside.x": {"min": -40.0, "max": 40.0, "points": 81.0}}))
entry("field_points_fraction", "types", "cases.site.passage.field_x: the third entry is the number of points, an integer >= 2; got 46.5",
      _study({"passage": {**_PASSAGE, "field_x": [-20.0, 70.0, 46.5]}}))
entry("frames_float", "types", "cases.site.passage.frames: 200.0 is not of type 'integer'",
      _study({"passage": {**_PASSAGE, "frames": 200.0}}))
entry("max_iterations_string", "types", "cases.site.nonlinear.max_iterations: '500' is not of type 'integer'",
      _study({"rheology": _RHEOLOGY, "nonlinear": {"max_iterations": "500"}}))
entry("building_class_string", "types", "cases.site.wayside.building_class: '2' is not one of [1, 2, 3]",
      _study({"wayside.building_class": "2"}))
entry("building_class_boolean", "types", "cases.site.wayside.building_class: True is not one of [1, 2, 3]",
      _study({"wayside.building_class": True}))
entry("sinkage_band_one_edge", "types", "cases.site.sinkage_band: [150.0] is too short", _study({"sinkage_band": [150.0]}))
entry("vehicle_as_string", "types", "cases.site.vehicle: 'quarter_car' is not of type 'object'",
      _study({"vehicle": "quarter_car"}))
entry("contact_radius_in_mm", "types", "cases.site.wayside.receivers.near: |y| = 5.0 m is inside the contact patch (radius 178 m)",
      _study({"contact_radius": 178}))
entry("survey_c_p_string", "types", "cases.site.soil.seismic_survey.c_p: '350' is not of type 'number'",
      _study({"soil": {"water_content": 20, "dry_unit_weight": 13, "max_dry_unit_weight": 17.5,
                       "seismic_survey": {"file": "../../../config/sites/example/geophones.csv", "c_p": "350"}}}))
entry("survey_without_roughness", "types", "cases.site: 'roughness' is a required property",
      _study({"roughness": DELETE, "soil": {"water_content": 20, "dry_unit_weight": 13, "max_dry_unit_weight": 17.5,
                                           "seismic_survey": {"file": "../../../config/sites/example/geophones.csv",
                                                              "c_p": 350.0}}}))

# ------------------------------------------------------------------------------- cross-key
entry("wayside_band_below_solved", "crosskey",
      "cases.site.wayside: band [1.0, 200.0] Hz lies outside the solved range [2.0, 200.0] Hz",
      _study({"frequency.min": 2.0, "sinkage_band": [2.0, 150.0]}))
entry("wayside_band_above_solved", "crosskey", "cases.site.wayside: band [1.0, 500.0] Hz lies outside the solved range",
      _study({"wayside.f_max": 500.0}))
entry("wayside_x_min_equals_max", "crosskey", "cases.site.wayside.x: min 10.0 m must be below max 10.0 m",
      _study({"wayside.x": {"min": 10.0, "max": 10.0, "points": 5}}))
entry("wayside_y_reversed", "crosskey", "cases.site.wayside.y: min 40.0 m must be below max 1.0 m",
      _study({"wayside.y": {"min": 40.0, "max": 1.0, "points": 5}}))
entry("wayside_y_on_path", "crosskey", "cases.site.wayside.y.min: 0.0 m: receivers must lie beside the path",
      _study({"wayside.y": {"min": 0.0, "max": 10.0, "points": 5}}))
entry("receiver_inside_patch", "crosskey", "cases.site.wayside.receivers.tyre: |y| = 0.1 m is inside the contact patch",
      _study({"wayside.receivers": {"tyre": [0.0, 0.1]}}))
entry("wayside_band_holds_one_frequency", "crosskey",
      "cases.site.wayside: band [10.0, 11.0] Hz holds 0 of the 16 solved frequencies",
      _study({"frequency.points": 16, "wayside.f_min": 10.0, "wayside.f_max": 11.0}))
entry("sinkage_band_holds_one_frequency", "crosskey",
      "cases.site.sinkage_band: [10.0, 12.0] Hz holds 0 of the 16 solved frequencies",
      _study({"frequency.points": 16, "sinkage_band": [10.0, 12.0]}))
entry("sinkage_band_above_solved", "crosskey", "cases.site.sinkage_band: [0.1, 300.0] Hz lies outside the solved range",
      _study({"sinkage_band": [0.1, 300.0]}))
entry("field_band_above_nyquist", "crosskey",
      "cases.site.passage.field_band: upper edge 200.0 Hz exceeds the passage's Nyquist frequency speed/(2 dx) = 139.0 Hz",
      _study({"passage": {**_PASSAGE, "field_band": [0.5, 200.0]}}))
entry("field_band_below_resolution", "crosskey",
      "cases.site.passage.field_band: [0.01, 0.05] Hz holds no frequency of the passage",
      _study({"passage": {**_PASSAGE, "field_band": [0.01, 0.05]}}))
entry("field_x_reversed", "crosskey", "cases.site.passage.field_x: start 70.0 m must be below end -20.0 m",
      _study({"passage": {**_PASSAGE, "field_x": [70.0, -20.0, 46]}}))
entry("field_y_one_point", "crosskey", "cases.site.passage.field_y: the third entry is the number of points, an integer >= 2; got 1",
      _study({"passage": {**_PASSAGE, "field_y": [-20.0, 20.0, 1]}}))
entry("claims_role_missing", "crosskey", "claims: 'LOAM' is a required property",
      _study(top={"claims": {"REF-CLAY": "site", "CLAY-2MS-i": "site", "CLAY-2MS-ii": "site"}}))
entry("claims_role_unknown", "crosskey", "claims.REF-SAND: unknown key; did you mean 'REF-CLAY'?",
      _study(top={"claims": {"REF-CLAY": "site", "CLAY-2MS-i": "site", "CLAY-2MS-ii": "site", "LOAM": "site",
                             "REF-SAND": "site"}}))
entry("claims_not_quarter_car", "crosskey", "claims.LOAM: case 'wheel' must have vehicle.model quarter_car",
      _study(extra_cases={"wheel": {"vehicle": {"model": "rigid_wheel", "unsprung_mass": 400}}},
             top={"claims": {"REF-CLAY": "site", "CLAY-2MS-i": "site", "CLAY-2MS-ii": "site", "LOAM": "wheel"}}))
entry("claims_unknown_case", "crosskey", "claims.REF-CLAY: unknown case 'ref_clay'",
      _study(top={"claims": {"REF-CLAY": "ref_clay", "CLAY-2MS-i": "site", "CLAY-2MS-ii": "site", "LOAM": "site"}}))
entry("seismic_band_reversed", "crosskey", "cases.site.rheology_tests.seismic.f_min: 80.0 Hz must be below f_max = 10.0 Hz",
      _study({"rheology_tests": {"seismic": {"file": f"{_PAPER_DATA}/seismic_shot.csv", "f_min": 80.0, "f_max": 10.0}}}))
entry("seismic_band_above_nyquist", "crosskey",
      "cases.site.rheology_tests.seismic.f_max: 900.0 Hz exceeds the Nyquist frequency 500 Hz of",
      _study({"rheology_tests": {"seismic": {"file": f"{_PAPER_DATA}/seismic_shot.csv", "f_min": 10.0, "f_max": 900.0}}}))
entry("seismic_band_too_narrow", "crosskey",
      "cases.site.rheology_tests.seismic: band [10.0, 10.5] Hz holds 2 frequencies of the records",
      _study({"rheology_tests": {"seismic": {"file": f"{_PAPER_DATA}/seismic_shot.csv", "f_min": 10.0, "f_max": 10.5}}}))
entry("seismic_one_receiver", "crosskey", "cases.site.rheology_tests.seismic.file: 'data/one_receiver.csv' holds 1 receiver",
      _study({"rheology_tests": {"seismic": {"file": "data/one_receiver.csv"}}}))
entry("seismic_same_offsets", "crosskey", "cases.site.rheology_tests.seismic.file: 'data/same_offsets.csv': the two nearest receivers are both at 8 m",
      _study({"rheology_tests": {"seismic": {"file": "data/same_offsets.csv"}}}))
entry("sweep_site_unknown", "crosskey", "sweep.sites: unknown case 'loam'",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "sites": ["site", "loam"]}}))
entry("sweep_speeds_collide", "crosskey",
      "sweep: points [site, truck, empty, 5.0] and [site, truck, empty, 5.0000001] would both be named 'site__truck__empty__v5'",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "speeds": [5.0, 5.0000001]}}))
entry("sweep_vehicles_collide", "crosskey", "would both be named 'site__t1p5__empty__v2'",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "vehicles": {"t1.5": _CASE["vehicle"], "t1p5": _CASE["vehicle"]}}}))
# 1e6 and 1.0000001e6 m/s would both be named ..._v1e06, but a speed from Mach 0.5 is refused first
entry("sweep_speed_exponent", "crosskey", "is Mach 17493.87 of the Rayleigh speed",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "speeds": [1e6, 1.0000001e6]}}))
entry("sweep_distance_inside_patch", "crosskey",
      "sweep.distances: 0.1 m is inside the contact patch of site 'site' (radius 0.178 m)",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "distances": [0.1, 5.0]}}))
entry("sweep_load_breaks_vehicle", "crosskey",
      "sweep point site__truck__loaded__v2: sweep[site, truck, loaded].vehicle.sprung_mass: -7200 is less than or equal to the minimum of 0",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "loads": {"loaded": {"sprung_mass": -7200}}}}))
entry("ylim_reversed", "crosskey", "figures.fig4.ylim: [1.0, 1e-10]: the lower limit must be below the upper limit",
      _study(top={"figures": {"fig4": {"kind": "displacements", "cases": ["site"], "ylim": [1.0, 1e-10]}}}))
entry("euler_dt_longer_than_run", "crosskey",
      "cases.site.rheology_tests.proctor.euler_dt: 0.1 s is too coarse: the convergence study reads the strain at t = 0.014 s",
      _study({"rheology": _RHEOLOGY, "rheology_tests": {"proctor": {"m": 0.5, "euler_dt": [1e-6, 0.1]}}}))
entry("euler_t_end_before_fig_a3", "crosskey",
      "cases.site.rheology_tests.proctor.euler_t_end: 0.001 s ends before t = 0.014 s, where the convergence study reads",
      _study({"rheology": _RHEOLOGY, "rheology_tests": {"proctor": {"m": 0.5, "euler_dt": [1e-6], "euler_t_end": 0.001}}}))
entry("negative_poisson_in_a_study", "crosskey",
      "cases.site.soil.allow_negative_poisson: c_p/c_s = 1.3333 < sqrt(2) (a negative Poisson's ratio) is accepted by the linear model",
      _study({"soil.c_p": 80, "soil.allow_negative_poisson": True}))
entry("filter_exponent_below_n", "crosskey", "cases.site.roughness.n_filtered: 1.0 is below roughness.n = 2.0",
      _study({"roughness": {"c_sp": 0.0003, "n": 2.0, "contact_filter": "a", "n_filtered": 1.0}}))
entry("proctor_m_above_tested", "crosskey", "cases.site.rheology_tests.proctor.m: 0.7 is above 0.5, where the Proctor blow",
      _study({"rheology_tests": {"proctor": {"m": 0.7}}}))
entry("rheology_m_with_proctor", "crosskey", "cases.site.rheology.m: 0.6 is above 0.5, where the Proctor blow",
      _study({"rheology": {**_RHEOLOGY, "m": 0.6}, "rheology_tests": {"proctor": {"m": 0.5}}}))
entry("rigid_wheel_with_quarter_car_keys", "crosskey",
      "cases.site.vehicle.sprung_mass: is not used by model rigid_wheel (which takes unsprung_mass)",
      _study({"vehicle.model": "rigid_wheel"}))
entry("tire_model_with_suspension", "crosskey",
      "cases.site.vehicle.suspension_frequency: is not used by model unsuspended_tire",
      _study({"vehicle": {"model": "unsuspended_tire", "vehicle_mass": 4000, "tire_stiffness": 8.0e5,
                          "tire_loss_factor": 0.1, "suspension_frequency": 1.5}}))
entry("nonlinear_without_rheology", "crosskey", "cases.site.linearization: has no effect: the case has no rheology",
      _study({"linearization": "statistical"}))
entry("euler_dt_without_rheology", "crosskey", "cases.site.rheology_tests.proctor.euler_dt: has no effect",
      _study({"rheology_tests": {"proctor": {"m": 0.5, "euler_dt": [1e-6]}}}))
entry("survey_band_reversed", "crosskey", "cases.site.soil.seismic_survey.f_min: 60.0 Hz must be below f_max = 10.0 Hz",
      _study({"soil": {"water_content": 20, "dry_unit_weight": 13, "max_dry_unit_weight": 17.5,
                       "seismic_survey": {"file": "../../../config/sites/example/geophones.csv", "c_p": 350.0,
                                          "f_min": 60.0, "f_max": 10.0}}}))

# --------------------------------------------------------------------------------- budgets
OVER = "over budget"
entry("budget_euler_dt", "budget", "cases.site.rheology_tests.proctor.euler_dt: the rheology site job would take about",
      _study({"rheology": _RHEOLOGY, "rheology_tests": {"proctor": {"m": 0.5, "euler_dt": [1e-13]}}}))
entry("budget_field_points", "budget", "cases.site.passage.field_x/field_y/frames: the passage site (field) job would need about",
      _study({"passage": {**_PASSAGE, "field_x": [-20.0, 70.0, 1e8]}}))
entry("budget_wayside_grid", "budget", "cases.site.wayside.x/y.points: the wayside site job would take about",
      _study({"wayside.x": {"min": -40.0, "max": 40.0, "points": 5000},
              "wayside.y": {"min": 1.0, "max": 40.0, "points": 5000}}))
entry("budget_sweep_jobs", "budget", "sweep: 12 jobs, more than budget.jobs = 10",
      _study(top={"budget": {"jobs": 10}, "sweep": {**copy.deepcopy(_SWEEP), "speeds": [1.0, 2.0, 3.0, 4.0, 5.0]}}))
entry("budget_passage_length", "budget", "cases.site.passage.length/dx: the passage site job would take about",
      _study({"passage": {**_PASSAGE, "length": 1.0e5}}))
entry("budget_memory", "budget", "cases.site.frequency.points: the linear site job would need about",
      _study({"frequency.points": 200000}, top={"budget": {"memory_gib": 0.5}}))

# ------------------------------------------------------------------------------ data files
entry("seismic_file_is_directory", "datafiles", "cases.site.rheology_tests.seismic.file: 'data' ... directory",
      _study({"rheology_tests": {"seismic": {"file": "data"}}}))
entry("oedometer_file_is_directory", "datafiles", "cases.site.rheology_tests.oedometer.file: '.' ... directory",
      _study({"rheology_tests": {"oedometer": {"file": "."}}}))
entry("seismic_file_is_device", "datafiles", "cases.site.rheology_tests.seismic.file: '/dev/null' ... not a regular file",
      _study({"rheology_tests": {"seismic": {"file": "/dev/null"}}}))
entry("oedometer_file_is_device", "datafiles", "cases.site.rheology_tests.oedometer.file: '/dev/zero' ... not a regular file",
      _study({"rheology_tests": {"oedometer": {"file": "/dev/zero"}}}))
entry("seismic_file_empty_name", "datafiles", "cases.site.rheology_tests.seismic.file: '' ... directory",
      _study({"rheology_tests": {"seismic": {"file": ""}}}))
entry("survey_file_is_directory", "datafiles", "cases.site.soil.seismic_survey.file: 'data' is a directory",
      _study({"soil": {"water_content": 20, "dry_unit_weight": 13, "max_dry_unit_weight": 17.5,
                       "seismic_survey": {"file": "data", "c_p": 350.0}}}))
entry("profile_file_is_device", "datafiles", "cases.site.roughness.profile.file: '/dev/null' is not a regular file",
      _study({"roughness": {"profile": {"file": "/dev/null"}}}))
entry("seismic_file_is_a_list", "datafiles", "cases.site.rheology_tests.seismic.file: ['a.csv', 'b.csv'] is not of type 'string'",
      _study({"rheology_tests": {"seismic": {"file": ["a.csv", "b.csv"]}}}))
entry("seismic_file_not_csv", "datafiles", "first column must be 'time_s'",
      _study({"rheology_tests": {"seismic": {"file": "seismic_file_not_csv.yaml"}}}))

# --------------------------------------------------------------------------------- derived
DERIVED = "written by vsoil from raw site inputs"
entry("derived_empty", "derived", f"cases.site.derived: {DERIVED}", _study({"derived": {}}))
entry("derived_forged", "derived", f"cases.site.derived: {DERIVED}",
      _study({"derived": {"soil": {"source": "SASW phase velocity, trust me", "c_r": 57.0}}}))
entry("derived_top_level", "derived", "derived: unknown key", _study(top={"derived": {"soil": {}}}))
entry("derived_in_sweep_load", "derived", "sweep[site, truck, forged].vehicle.derived: unknown key",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "loads": {"forged": {"derived": {}}}}}))

# --------------------------------------------------------------------------------- unknown
entry("unknown_soil_key", "unknown", "cases.site.soil.c_ss: unknown key; did you mean 'c_s'?",
      _study({"soil.c_ss": 60}))
entry("unknown_vehicle_key", "unknown", "cases.site.vehicle.sprung_mas: unknown key; did you mean 'sprung_mass'?",
      _study({"vehicle.sprung_mas": 3600}))
entry("unknown_case_key", "unknown", "cases.site.frequncy: unknown key; did you mean 'frequency'?",
      _study({"frequncy": {"points": 100}}))
entry("unknown_top_key", "unknown", "figure: unknown key; did you mean 'figures'?",
      _study(top={"figure": {"fig4": {"kind": "stiffness", "cases": ["site"]}}}))
entry("unknown_passage_key", "unknown", "cases.site.passage.sed: unknown key; did you mean 'seed'?",
      _study({"passage": {"length": 20.0, "sed": 7}}))
entry("unknown_wayside_key", "unknown", "cases.site.wayside.recievers: unknown key; did you mean 'receivers'?",
      _study({"wayside.recievers": {"near": [0.0, 5.0]}}))
entry("unknown_sweep_key", "unknown", "sweep.speed: unknown key; did you mean 'speeds'?",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "speed": [5.0]}}))
entry("unknown_key_in_sweep_vehicle", "unknown",
      "sweep[site, truck, empty].vehicle.unsprung_mas: unknown key; did you mean 'unsprung_mass'?",
      _study(top={"sweep": {**copy.deepcopy(_SWEEP), "vehicles": {"truck": {**_CASE["vehicle"], "unsprung_mas": 1}}}}))
entry("unknown_budget_key", "unknown", "budget.memory: unknown key; did you mean 'memory_gib'?",
      _study(top={"budget": {"memory": 16}}))
entry("unknown_nonlinear_key", "unknown", "cases.site.nonlinear.tolerence: unknown key; did you mean 'tolerance'?",
      _study({"rheology": _RHEOLOGY, "nonlinear": {"tolerence": 1e-8}}))
entry("unknown_key_no_match", "unknown", "cases.site.roughness.colour: unknown key; allowed: c_sp, contact_filter, n, n_filtered",
      _study({"roughness.colour": "brown"}))
entry("unknown_survey_key", "unknown", "cases.site.soil.seismic_survey.fmax: unknown key; did you mean 'f_max'?",
      _study({"soil": {"water_content": 20, "dry_unit_weight": 13, "max_dry_unit_weight": 17.5,
                       "seismic_survey": {"file": "../../../config/sites/example/geophones.csv", "c_p": 350.0,
                                          "fmax": 60.0}}}))


def write_data():
    """The data files of the corpus (under data/), from the paper's synthetic shot."""
    lines = (HERE / _PAPER_DATA / "seismic_shot.csv").read_text().splitlines()
    data = HERE / "data"
    data.mkdir(exist_ok=True)
    one = [ln if ln.startswith("#") else ",".join(ln.split(",")[:2]) for ln in lines]
    one[0] = "# the paper's synthetic shot with one receiver only (tests/invalid/hostile/make_hostile.py)"
    (data / "one_receiver.csv").write_text("\n".join(one) + "\n")
    same = [ln.replace("offset_12m", "offset_8m") for ln in lines]
    same[0] = "# the paper's synthetic shot with both receivers labelled 8 m (tests/invalid/hostile/make_hostile.py)"
    (data / "same_offsets.csv").write_text("\n".join(same) + "\n")


def rendered():
    """``{file name: bytes}`` of every corpus file (UTF-8; ``not_utf8`` holds Latin-1 bytes)."""
    out = {}
    for name, cls, expect, content in ENTRIES:
        text = f"# expect: {expect}\n# class: {cls}\n{content}"
        out[f"{name}.yaml"] = text.encode("latin-1" if name == "not_utf8" else "utf-8")
    return out


def main():
    write_data()
    for old in HERE.glob("*.yaml"):
        old.unlink()
    for name, data in rendered().items():
        (HERE / name).write_bytes(data)
    print(f"{len(ENTRIES)} inputs written to {HERE}")


if __name__ == "__main__":
    main()
