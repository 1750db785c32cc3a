"""Config validation: every bad input fails before any job with the key and the reason.

The same checks guard the library: ``vsoil.study.stages.linear_stage`` raises ``ValueError``.
"""

import copy

import pytest
import yaml

from tests.conftest import ROOT
from vsoil.study.config import ConfigError, load_study, load_yaml, validate_study
from vsoil.study.stages import linear_stage


def _raw_paper():
    return load_yaml(ROOT / "config" / "config.yaml")


def _set(d, dotted, value):
    *parents, leaf = dotted.split(".")
    for p in parents:
        d = d[p]
    if value is _DELETE:
        del d[leaf]
    else:
        d[leaf] = value


_DELETE = object()

BAD_CASES = [
    # (key path inside cases.ref_clay, value, words the message must contain)
    ("soil.c_s", _DELETE, ["cases.ref_clay.soil", "'c_s' is a required property"]),
    ("vehicle.sprung_mass", _DELETE, ["cases.ref_clay.vehicle", "'sprung_mass' is a required"]),
    ("vehicle.sprung_mass", "heavy", ["cases.ref_clay.vehicle.sprung_mass", "not of type 'number'"]),
    ("vehicle.sprung_mass", -3600, ["cases.ref_clay.vehicle.sprung_mass", "minimum"]),
    ("vehicle.unsprung_mass", 0, ["cases.ref_clay.vehicle.unsprung_mass", "minimum"]),
    ("contact_radius", 0.0, ["cases.ref_clay.contact_radius", "minimum"]),
    ("speed", -5.56, ["cases.ref_clay.speed", "minimum"]),
    ("soil.dry_unit_weight", 18, ["cases.ref_clay.soil.dry_unit_weight", "exceeds max_dry_unit_weight"]),
    ("soil.c_s", 300, ["cases.ref_clay.soil.c_s", "smaller than c_p"]),
    ("soil.c_s", 400, ["cases.ref_clay.soil.c_s", "smaller than c_p"]),
    ("soil.c_p", 80, ["cases.ref_clay.soil.c_p", "negative Poisson"]),
    ("sinkage_band", [0.01, 150.0], ["cases.ref_clay.sinkage_band", "outside the solved range"]),
    ("sinkage_band", [0.1, 5000.0], ["cases.ref_clay.sinkage_band", "outside the solved range"]),
    ("sinkage_band", [150.0, 10.0], ["cases.ref_clay.sinkage_band", "lower edge"]),
    ("frequency.max", 0.05, ["cases.ref_clay.frequency.max", "must exceed frequency.min"]),
    ("frequency.points", 10.5, ["cases.ref_clay.frequency.points", "not of type 'integer'"]),
    ("vehicle.model", "tank", ["cases.ref_clay.vehicle.model", "is not one of"]),
    ("roughness.contact_filter", "z", ["cases.ref_clay.roughness.contact_filter", "is not one of"]),
    ("soil.water_content", -3, ["cases.ref_clay.soil.water_content", "minimum"]),
    ("soil.colour", "grey", ["cases.ref_clay.soil.colour", "unknown key"]),
    ("vehicle.suspension_stiffness", 3e5, ["cases.ref_clay.vehicle", "not both"]),
    ("vehicle.suspension_damping_ratio", _DELETE, ["suspension_damping_ratio", "missing"]),
]


@pytest.mark.parametrize("key, value, words", BAD_CASES, ids=[f"{k}={v!r}" for k, v, _ in BAD_CASES])
def test_bad_config_is_rejected_naming_key_and_reason(key, value, words):
    study = _raw_paper()
    _set(study["cases"]["ref_clay"], key, value)
    with pytest.raises(ConfigError) as exc:
        validate_study(study, source="paper.yaml")
    msg = str(exc.value)
    assert msg.startswith("paper.yaml: ")
    for w in words:
        assert w in msg, msg


@pytest.mark.parametrize("key, value, words", BAD_CASES[:12], ids=[f"{k}" for k, _, _ in BAD_CASES[:12]])
def test_library_raises_value_error_on_the_same_inputs(key, value, words, ref_case):
    _set(ref_case, key, value)
    with pytest.raises(ValueError, match=words[-1].replace("(", r"\(").replace("'", "'")):
        linear_stage(ref_case)


def test_negative_poisson_accepted_when_explicitly_allowed(paper_study):
    study = copy.deepcopy(_raw_paper())
    study["cases"]["ref_clay"]["soil"].update(c_p=80, allow_negative_poisson=True)
    assert validate_study(study)["cases"]["ref_clay"]["soil"]["allow_negative_poisson"] is True


def test_defaults_are_filled(paper_study):
    case = paper_study["cases"]["clay_2ms_i"]
    assert case["sinkage_convention"] == "per_hz"
    assert case["soil"]["density_reading"] == "wet"
    assert case["roughness"]["n_filtered"] == 5.0


def test_duplicate_case_names_and_unsafe_yaml_are_rejected(tmp_path):
    p = tmp_path / "dup.yaml"
    p.write_text("study: x\ncases:\n  a: {}\n  a: {}\n")
    with pytest.raises(ConfigError, match="duplicated key 'a'"):
        load_yaml(p)
    p.write_text("study: !!python/object/apply:os.system ['echo hi']\ncases: {}\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_yaml(p)
    p.write_text("")
    with pytest.raises(ConfigError, match="empty file"):
        load_study(p)


def test_unknown_figure_case_is_rejected():
    study = _raw_paper()
    study["figures"]["fig4"]["cases"] = ["nope"]
    with pytest.raises(ConfigError, match="figures.fig4.cases: unknown case 'nope'"):
        validate_study(study)


def test_scientific_notation_is_a_number(tmp_path):
    p = tmp_path / "n.yaml"
    p.write_text("a: 8.0e5\nb: 3e-4\nc: .5\n")
    assert load_yaml(p) == {"a": 8.0e5, "b": 3e-4, "c": 0.5}
    assert yaml.safe_load("a: 8.0e5")["a"] == "8.0e5"  # the PyYAML gotcha this guards against


def test_missing_soil_test_file_is_rejected(tmp_path):
    study = _raw_paper()
    study["cases"]["ref_clay"]["rheology_tests"]["seismic"]["file"] = "nope.csv"
    with pytest.raises(ConfigError, match="rheology_tests.seismic.file: 'nope.csv' not found"):
        validate_study(study, source="x.yaml", base=ROOT / "config")
