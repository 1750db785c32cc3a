"""The machine stage: a case's ``machine:`` block -> vsoil.vehicle.machine.solve -> machine.nc.

- the one-wheel reduction through the config layer: a one-axle, one-wheel machine equal to
  the paper's quarter car gives the quarter-car case's linear F, z_rms and ride a_w (to the
  precision of docs/machine.md: 1e-12 per frequency for F, the sprung mass to 1e-12 of its peak);
- the statics of a two-axle machine against the lever rule M g b/L, and the tyre patch against
  r = sqrt(W/(pi p_i));
- the cross-key checks name the key (an axle outside the body, the centre of mass outside the
  wheelbase, missing or doubled data, quarter-car-only stages);
- the dataset: CF-1.8 (cfchecker), units that UDUNITS parses with their meaning, read back equal;
- the example config config/sites/two_axle.yaml validates and schedules the machine stage only.
"""

from __future__ import annotations

import copy
import re
import shutil
import subprocess

import numpy as np
import pytest
import yaml

from tests.conftest import ROOT
from tests.test_cf import MEANINGS, _attributes, _check, cfchecks  # noqa: F401 (fixture)
from vsoil import assessment
from vsoil.io.datasets import read_netcdf, write_netcdf
from vsoil.vehicle.machine import GRAVITY
from vsoil.study.config import ConfigError, validate_case
from vsoil.study.validation import load_study
from vsoil.study.machine import machine_from_case, machine_solution, machine_stage, wheel_names
from vsoil.study.stages import characterize_case, linear_solution

QUARTER_CAR_ONLY_KEYS = ("vehicle", "contact_radius", "rheology", "linearization", "nonlinear",
                         "rheology_tests", "passage")


def _machine_case(ref_case, machine):
    case = {k: v for k, v in copy.deepcopy(ref_case).items() if k not in QUARTER_CAR_ONLY_KEYS + ("derived",)}
    case["machine"] = machine
    if "track_width" in machine:  # the wayside rows beyond the outer wheel tracks (refused on a patch)
        case["wayside"] = {**case.get("wayside", {}), "y": {"min": 2.0, "max": 40.0, "points": 20}}
    return case


def _paper_wheel(**extra):
    """The paper's quarter car as one axle's wheel (Section 2.2)."""
    return {"unsprung_mass": 400.0, "tire_stiffness": 8.0e5, "tire_loss_factor": 0.1,
            "suspension_frequency": 1.5, "suspension_damping_ratio": 0.15, **extra}


def _tractor(**axle_extra):
    return {"body_mass": 5000.0, "pitch_inertia": 6000.0, "roll_inertia": 2500.0, "body_extent": [-2.0, 2.5],
            "track_width": 1.8, "driver_seat": [-0.5, 0.0],
            "axles": {"front": {"x": 1.5, "tracks": 2, **_paper_wheel(inflation_pressure=1.2e5), **axle_extra},
                      "rear": {"x": -1.0, "tracks": 2, **_paper_wheel(inflation_pressure=1.0e5)}}}


@pytest.fixture
def small_ref_case(ref_case):
    ref_case["frequency"]["points"] = 400
    # a small wayside grid: the machine stage computes the machine's wayside field too
    # (tests/test_machine_wayside_stage.py checks it)
    ref_case["wayside"] = {"x": {"min": -20.0, "max": 20.0, "points": 5}, "y": {"min": 2.0, "max": 20.0, "points": 3}}
    return ref_case


def test_one_wheel_machine_case_is_the_quarter_car_case(ref_case):
    """The paper's ref_clay quarter car as a one-axle, one-wheel machine, on the case's full grid."""
    qc = validate_case(ref_case)
    mc_case = validate_case(_machine_case(ref_case, {
        "body_mass": 3600.0, "pitch_inertia": 3600.0, "body_extent": [-1.0, 1.0],
        "axles": {"axle": {"x": 0.0, **_paper_wheel(contact_radius=0.178)}}}))
    lin = linear_solution(qc)
    sol, machine, loads = machine_solution(mc_case)
    assert machine.n_wheels == 1 and wheel_names(mc_case) == ["axle"]
    assert loads == pytest.approx([(3600.0 + 400.0) * GRAVITY], rel=1e-14)
    assert np.array_equal(sol.frequency, lin.frequency)
    rel = np.abs(sol.F[0, 0] - lin.F) / np.abs(lin.F)
    assert rel.max() < 1e-12  # docs/machine.md: 9.7e-16
    assert sol.z_rms[0] == pytest.approx(lin.z_rms_df, rel=1e-12)
    # ride: the quarter car's sprung mass is the body at the seat (x = 0); docs/machine.md: 5e-16 of its peak
    dev = np.abs(sol.Y_driver[0] - lin.Y_sprung)
    assert dev.max() < 1e-12 * np.abs(lin.Y_sprung).max()
    band = (lin.frequency >= 0.5) & (lin.frequency <= 80.0)
    S_acc = (2 * np.pi * lin.frequency) ** 4 * lin.psd(lin.Y_sprung)
    a_w_quarter = assessment.weighted_rms_from_psd(lin.frequency[band], S_acc[band])
    assert sol.a_w_driver == pytest.approx(a_w_quarter, rel=1e-10)
    assert sol.a_w_driver > 0.1  # not a vanishing comparison


def test_two_axle_statics_follow_the_lever_rule_and_the_tyre_pressure(ref_case):
    case = validate_case(_machine_case(ref_case, _tractor()))
    machine, loads = machine_from_case(case)
    assert wheel_names(case) == ["front_left", "front_right", "rear_left", "rear_right"]
    M, a, b = 5000.0, 1.5, 1.0  # front axle a ahead, rear b behind the centre of mass
    front, rear = M * b / (a + b) / 2, M * a / (a + b) / 2
    expected = (np.array([front, front, rear, rear]) + 400.0) * GRAVITY
    np.testing.assert_allclose(loads, expected, rtol=1e-12)
    p = np.array([1.2e5, 1.2e5, 1.0e5, 1.0e5])
    np.testing.assert_allclose(machine.radii(), np.sqrt(expected / p / np.pi), rtol=1e-12)
    # eq (20) with each wheel's share of the body: k = share (2 pi 1.5)^2
    k = np.array([w.suspension_stiffness for w in machine.wheels])
    np.testing.assert_allclose(k, np.array([front, front, rear, rear]) * (2 * np.pi * 1.5) ** 2, rtol=1e-12)
    assert machine.has_roll and machine.body_dofs == ("bounce", "pitch", "roll")
    np.testing.assert_allclose(machine.static_wheel_loads(), expected, rtol=1e-10)  # vsoil.vehicle.machine's own statics


@pytest.mark.parametrize("change, key, reason", [
    (lambda m: m["axles"]["front"].update(x=3.0), r"machine\.axles\.front\.x", "outside the body"),
    (lambda m: m["axles"]["rear"].update(x=0.5), r"machine\.axles\.front\.x", r"<= 0\): the centre of mass lies "
     "outside the wheelbase"),
    (lambda m: m["axles"]["rear"].update(x=1.5), r"machine\.axles", "cannot carry the body"),
    (lambda m: m.pop("track_width"), r"machine\.axles\.front\.tracks", "track_width"),
    (lambda m: m.pop("roll_inertia"), r"machine\.roll_inertia", "missing"),
    (lambda m: m["axles"]["front"].update(contact_radius=0.2), r"machine\.axles\.front", "exactly one of"),
    (lambda m: m["axles"]["front"].update(suspension_stiffness=1e5), r"machine\.axles\.front", "not both"),
    (lambda m: m["axles"]["rear"].pop("suspension_damping_ratio"),
     r"machine\.axles\.rear\.suspension_damping_ratio", "missing"),
    (lambda m: m.update(driver_seat=[3.0, 0.0]), r"machine\.driver_seat", "outside the body"),
    (lambda m: (m["axles"]["front"].update(x=0.2), m["axles"]["rear"].update(x=-0.1)), r"machine\.axles\.rear",
     "overlap"),
    (lambda m: m.update(body_extent=[2.0, -2.0]), r"machine\.body_extent", "rear end"),
])
def test_machine_cross_key_checks_name_the_key(ref_case, change, key, reason):
    machine = _tractor()
    change(machine)
    with pytest.raises(ConfigError, match=rf"case\.{key}: .*{reason}"):
        validate_case(_machine_case(ref_case, machine))


def test_machine_case_refuses_the_quarter_car_blocks(ref_case):
    both = _machine_case(ref_case, _tractor())
    both["vehicle"], both["contact_radius"] = ref_case["vehicle"], 0.178
    with pytest.raises(ConfigError, match=r"case\.machine: give either vehicle"):
        validate_case(both)
    # a machine case takes a passage block (the time-domain machine passage) and, with it, a rheology
    passage = _machine_case(ref_case, _tractor())
    passage["passage"] = {"length": 50.0}
    assert validate_case(passage)["passage"]["length"] == 50.0
    passage["rheology"] = dict(ref_case["rheology"])
    validate_case(passage)
    passage["passage"]["passes"] = 2
    with pytest.raises(ConfigError, match=r"case\.passage\.passes: the machine passage drives the machine once"):
        validate_case(passage)
    rheology_only = _machine_case(ref_case, _tractor())
    rheology_only["rheology"] = dict(ref_case["rheology"])
    with pytest.raises(ConfigError, match=r"case\.rheology: has no effect in a machine case without a passage"):
        validate_case(rheology_only)
    neither = _machine_case(ref_case, _tractor())
    del neither["machine"]
    with pytest.raises(ConfigError, match="'vehicle' is a required property"):
        validate_case(neither)
    typo = _machine_case(ref_case, _tractor())
    typo["machine"]["axles"]["front"]["tyre_stiffness"] = 1.0
    with pytest.raises(ConfigError, match="did you mean 'tire_stiffness'"):
        validate_case(typo)


def test_machine_dataset_is_cf_and_reads_back(small_ref_case, cfchecks, tmp_path):  # noqa: F811
    case = _machine_case(small_ref_case, {**_tractor(), "inflation_sweep": [1.0e5, 1.4e5]})
    soil = characterize_case(validate_case(case))
    ds = machine_stage(case, soil=soil)
    assert "sweep_z_rms" in ds and ds.sizes["inflation_pressure"] == 2
    path = write_netcdf(ds, tmp_path / "machine.nc")
    _, found = _check(cfchecks, path)
    assert not found["FATAL"] and not found["ERROR"], found
    cf_units = pytest.importorskip("cf_units")
    meanings = {**MEANINGS, "kg": "kg", "kg m2": "kg m2", "rad": "1", "rad2 Hz-1": "s",
                "m2 s-4 Hz-1": "m2 s-3", "m s-2": "m s-2"}
    for name, attrs in _attributes(path).items():
        if "label_of" in attrs:
            continue
        assert "long_name" in attrs, name
        units = attrs["units"]
        got, meant = cf_units.Unit(units), cf_units.Unit(meanings[units])
        assert got.is_convertible(meant) and got.convert(1.0, meant) == pytest.approx(1.0, rel=1e-12), name
    back = read_netcdf(path)
    assert list(back["wheel"].values) == ["front_left", "front_right", "rear_left", "rear_right"]
    for name in ("F", "S_FF", "z_rms", "a_w", "body_pitch", "S_roll", "static_load", "sweep_z_rms", "sweep_a_w"):
        np.testing.assert_array_equal(back[name].values, ds[name].values)
    assert back["F"].dims == ("component", "wheel", "frequency") and back.sizes["component"] == 2
    # the left and right wheels of an axle see statistically equal inputs: equal PSDs
    np.testing.assert_allclose(ds["S_FF"].values[0], ds["S_FF"].values[1], rtol=1e-9)


def test_two_axle_example_config_runs_the_machine_stage_only():
    study = load_study(ROOT / "config" / "sites" / "two_axle.yaml")
    case = study["cases"]["tractor"]
    assert "machine" in case and "vehicle" not in case
    machine, loads = machine_from_case(case)
    assert machine.n_wheels == 4 and np.all(loads > 0)
    assert np.all((machine.radii() > 0.15) & (machine.radii() < 0.3))


@pytest.mark.skipif(shutil.which("snakemake") is None, reason="snakemake not installed")
def test_workflow_schedules_machine_cases_in_the_machine_stage_only(tmp_path):
    """A study with the example tractor and a quarter car: a dry run plans the machine stage (and its
    pressure figure) for the tractor, the linear and wayside stages for the quarter car only."""
    raw = yaml.safe_load((ROOT / "config" / "sites" / "two_axle.yaml").read_text())
    paper = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    quarter = {k: v for k, v in paper["cases"]["clay_2ms_i"].items()}
    raw["cases"]["quarter"] = {**quarter, "frequency": {"min": 0.1, "max": 200.0, "points": 200}}
    config = tmp_path / "mixed.yaml"
    config.write_text(yaml.safe_dump(raw, sort_keys=False))
    cmd = [shutil.which("snakemake"), "-n", "--snakefile", str(ROOT / "Snakefile"), "--directory",
           str(tmp_path), "--configfile", str(config)]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, (run.stdout + run.stderr)[-3000:]
    counts = dict(re.findall(r"^(\w+)\s+(\d+)$", run.stdout, flags=re.M))
    assert counts.get("machine") == "1" and counts.get("machine_pressure") == "1"
    # the quarter car's soil, linear solve and wayside maps are one job (rule linear); the tractor's soil its own
    assert counts.get("linear") == "1" and "wayside" not in counts and counts.get("characterize") == "1"
    assert "results/two_axle/tractor/machine.nc" in run.stdout
    assert "tractor/linear.nc" not in run.stdout and "tractor/wayside" not in run.stdout


def test_inflation_sweep_reproduces_the_case_at_its_own_pressure(small_ref_case):
    machine = _tractor()
    machine["axles"]["front"]["inflation_pressure"] = 1.0e5  # both axles at 1 bar, as the first sweep point
    machine["inflation_sweep"] = [1.0e5, 1.5e5]
    case = validate_case(_machine_case(small_ref_case, machine))
    ds = machine_stage(case)
    np.testing.assert_array_equal(ds["sweep_z_rms"].values[0], ds["z_rms"].values)
    assert float(ds["sweep_a_w"].values[0]) == float(ds["a_w"])
    # A = W/p at fixed loads: r scales as p^-1/2
    r = ds["sweep_contact_radius"].values
    np.testing.assert_allclose(r[1], r[0] * np.sqrt(1.0 / 1.5), rtol=1e-12)
    assert ds["sweep_z_rms"].dims == ("inflation_pressure", "wheel")
    bad = copy.deepcopy(machine)
    bad["inflation_sweep"] = [1.5e5, 1.0e5]
    with pytest.raises(ConfigError, match=r"case\.machine\.inflation_sweep: .*distinct and increasing"):
        validate_case(_machine_case(small_ref_case, bad))
    bad = copy.deepcopy(machine)
    del bad["axles"]["rear"]["inflation_pressure"]
    bad["axles"]["rear"]["contact_radius"] = 0.2
    with pytest.raises(ConfigError, match=r"case\.machine\.inflation_sweep: axle 'rear' has a contact_radius"):
        validate_case(_machine_case(small_ref_case, bad))


def test_one_wheel_reduction_holds_in_the_written_datasets(small_ref_case, tmp_path):
    """The same reduction through the stages and their netCDF files (machine.nc vs linear.nc)."""
    from vsoil.study.stages import linear_stage

    mc_case = _machine_case(small_ref_case, {
        "body_mass": 3600.0, "pitch_inertia": 3600.0, "body_extent": [-1.0, 1.0],
        "axles": {"axle": {"x": 0.0, **_paper_wheel(contact_radius=0.178)}}})
    lin = read_netcdf(write_netcdf(linear_stage(small_ref_case), tmp_path / "linear.nc"))
    mac = read_netcdf(write_netcdf(machine_stage(mc_case), tmp_path / "machine.nc"))
    F = mac["F"].sel(wheel="axle", component=0).values
    assert np.max(np.abs(F - lin["F"].values) / np.abs(lin["F"].values)) < 1e-12
    np.testing.assert_allclose(mac["S_FF"].sel(wheel="axle").values, lin["S_FF"].values, rtol=1e-12)
    assert float(mac["z_rms"].sel(wheel="axle")) == pytest.approx(float(lin["z_rms_df"]), rel=1e-12)
    np.testing.assert_allclose(mac["K_soil"].sel(wheel="axle").values, lin["K_soil"].values, rtol=1e-12)


def test_one_config_study_schedules_every_answer(tmp_path):
    """config/studies/surveyed_tractor.yaml: a dry run plans the survey, the machine on the survey's profiles
    (rule machine_survey, reading survey.nc, writing the bands figure), the pressure sweep, the passage and
    its recording."""
    cmd = [shutil.which("snakemake"), "-n", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(tmp_path),
           "--configfile", str(ROOT / "config" / "studies" / "surveyed_tractor.yaml")]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, (run.stdout + run.stderr)[-3000:]
    counts = dict(re.findall(r"^(\w+)\s+(\d+)$", run.stdout, flags=re.M))
    for rule in ("survey", "machine_survey", "machine_pressure", "machine_passage", "machine_recording"):
        assert counts.get(rule) == "1", rule
    assert "machine" not in counts  # the survey case's machine stage is machine_survey
    job = run.stdout[run.stdout.index("rule machine_survey:"):]
    job = job[:job.index("\n\n")] if "\n\n" in job else job
    assert "results/surveyed_tractor/tractor_on_site/survey.nc" in job
    assert "reports/surveyed_tractor/tractor_on_site/machine_bands.png" in job
    # the passage reads the same survey: its rut band is on the machine stage's profiles
    job = run.stdout[run.stdout.index("rule machine_passage:"):]
    job = job[:job.index("\n\n")] if "\n\n" in job else job
    assert "results/surveyed_tractor/tractor_on_site/survey.nc" in job
