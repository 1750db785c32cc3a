"""The machine stage's wayside field and the operator's sweep (vsoil.study.machine).

- a one-wheel machine case equal to the paper's quarter car gives the quarter car's wayside stage
  (vsoil.study.wayside.wayside_case: maps, band spectra, DIN screening) to the two algorithms' errors;
- the sweep point at the case's own pressure, payload 0 and speed is the case (z_rms, a_w bit-equal,
  PPV equal to ppv_at_distance); a payload adds its weight to the wheel loads (statics) and the
  patches follow r = sqrt(W/(pi p));
- the rut: none without a passage block, a given rut function is stored, and the time-domain rut after
  the machine deepens with the inflation pressure (smaller patches, higher contact stress);
- the config checks name the key.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

from tests.test_machine_stage import _machine_case, _paper_wheel, _tractor
from vsoil.vehicle.machine import GRAVITY
from vsoil.study.config import ConfigError, validate_case
from vsoil.study.machine import (machine_from_case, machine_grid_sweep, machine_solution, machine_stage,
                                 machine_wayside, ppv_at_distance, sweep_rut)
from vsoil.study.stages import characterize_case, linear_solution
from vsoil.study.wayside import wayside_case

WAYSIDE = {"x": {"min": -20.0, "max": 20.0, "points": 5}, "y": {"min": 2.0, "max": 20.0, "points": 3},
           "receivers": {"near": [0.0, 5.0], "far": [4.0, 15.0]}}


@pytest.fixture
def small_case(ref_case):
    ref_case["frequency"]["points"] = 400
    ref_case["wayside"] = copy.deepcopy(WAYSIDE)
    return ref_case


def test_one_wheel_machine_wayside_is_the_quarter_car_wayside(small_case):
    qc = validate_case(small_case)
    mc_case = validate_case(_machine_case(small_case, {
        "body_mass": 3600.0, "pitch_inertia": 3600.0, "body_extent": [-1.0, 1.0],
        "axles": {"axle": {"x": 0.0, **_paper_wheel(contact_radius=0.178)}}}))
    soil = characterize_case(qc)
    lin = linear_solution(qc, soil=soil)
    ref = wayside_case(qc, lin.frequency, lin.psd(lin.F), soil)
    sol, machine, _ = machine_solution(mc_case, soil=soil)
    got = machine_wayside(mc_case, sol, machine, soil)
    # measured: PPV 2.1e-5, peak rms 2.6e-7, bands 1.5e-7, dominant frequency: same grid point or the next
    assert np.max(np.abs(got.map.ppv / ref.map.ppv - 1.0)) < 3e-4
    assert np.max(np.abs(got.map.peak_velocity_rms / ref.map.peak_velocity_rms - 1.0)) < 1e-5
    for name in WAYSIDE["receivers"]:
        for key in ("velocity", "displacement"):
            np.testing.assert_allclose(got.bands[name][key], ref.bands[name][key], rtol=1e-5)
    np.testing.assert_allclose(got.dominant_frequency, ref.dominant_frequency, rtol=0.06)
    np.testing.assert_allclose(got.din_ratio, ref.din_ratio, rtol=0.1)
    assert got.map.ppv.max() > 1e-4  # m/s: not a vanishing comparison
    # the near receiver (0, 5 m) lies between the map's rows y = 2 and 11 m at x = 0
    assert got.map.ppv[2, 1] < got.receiver_ppv[0] < got.map.ppv[2, 0]
    assert got.receiver_checks[0].ratio == pytest.approx(got.receiver_ppv[0] * 1e3 / got.receiver_checks[0].guideline)


def _swept(small_case, **grid):
    machine = _tractor()
    machine["axles"]["front"]["inflation_pressure"] = 1.0e5
    machine["sweep"] = {"inflation_pressure": [1.0e5, 1.6e5], "payload": [0.0, 2000.0], **grid}
    return validate_case(_machine_case(small_case, machine))


def test_grid_sweep_reproduces_the_case_and_follows_the_statics(small_case):
    case = _swept(small_case, speed=[small_case["speed"]])
    soil = characterize_case(case)
    grid = machine_grid_sweep(case, soil=soil)
    sol, machine, loads = machine_solution(case, soil=soil)
    np.testing.assert_array_equal(grid.z_rms[0, 0, 0], sol.z_rms)
    assert grid.a_w[0, 0, 0] == sol.a_w_driver
    check = ppv_at_distance(case, sol, machine, soil, 10.0)
    assert grid.ppv[0, 0, 0] * 1e3 == pytest.approx(check.ppv, rel=1e-12) and check.ppv > 0.1
    assert grid.din_ratio[0, 0, 0] == pytest.approx(check.ratio, rel=1e-12)
    # the payload at the centre of mass: the lever rule again, with M + 2000 kg
    M, a, b = 5000.0 + 2000.0, 1.5, 1.0
    loaded = (np.array([M * b, M * b, M * a, M * a]) / (a + b) / 2 + 400.0) * GRAVITY
    np.testing.assert_allclose(grid.contact_radius[1, 1, 0], np.sqrt(loaded / 1.6e5 / np.pi), rtol=1e-12)
    np.testing.assert_allclose(grid.contact_radius[0, 0, 0], np.sqrt(loads / 1.0e5 / np.pi), rtol=1e-12)
    assert grid.rut is None and sweep_rut(case) is None  # no passage block: no rut
    assert np.all(np.isfinite(grid.ppv)) and np.all(grid.ppv > 0)


def test_grid_sweep_stores_a_given_rut_and_the_dataset(small_case):
    case = _swept(small_case, speed=[2.0, 5.56])
    calls = []

    def rut(point, soil):
        calls.append((point["speed"], point["machine"]["body_mass"]))
        return np.array([0.01, 0.02]) * point["speed"]

    grid = machine_grid_sweep(case, rut=rut)
    assert len(calls) == 8 and grid.rut.shape == (2, 2, 2)
    np.testing.assert_allclose(grid.rut[:, :, 1], 0.02 * 5.56)
    ds = machine_stage(case)
    assert ds["grid_z_rms"].dims == ("grid_pressure", "grid_payload", "grid_speed", "wheel")
    assert "grid_rut" not in ds and ds["grid_ppv"].attrs["distance_m"] == 10.0
    assert ds["ppv"].dims == ("x", "y") and ds.sizes["receiver"] == 2
    assert float(ds["din4150_3_worst_ratio"]) == pytest.approx(float(ds["din4150_3_ratio"].max()))


@pytest.mark.parametrize("change, key, reason", [
    (lambda c: c["machine"].update(inflation_sweep=[1e5, 2e5]), r"machine\.sweep", "not both"),
    (lambda c: c["machine"]["sweep"].update(speed=[5.0, 3.0]), r"machine\.sweep\.speed", "increasing"),
    (lambda c: c["machine"]["sweep"].update(speed=[60.0]), r"machine\.sweep\.speed", "Mach"),
    (lambda c: c["machine"]["axles"]["rear"].update(wheel_load=2e4), r"machine\.sweep\.payload", "wheel_load"),
    (lambda c: c["machine"]["sweep"].update(ppv_distance=0.9), r"machine\.sweep\.ppv_distance", "track"),
    (lambda c: c["wayside"]["receivers"].update(bad=[0.0, -0.9]), r"wayside\.receivers\.bad", "track"),
])
def test_sweep_and_wayside_checks_name_the_key(small_case, change, key, reason):
    machine = _tractor()
    machine["sweep"] = {"inflation_pressure": [1.0e5, 1.6e5], "payload": [0.0, 2000.0]}
    case = _machine_case(small_case, machine)
    change(case)
    with pytest.raises(ConfigError, match=rf"case\.{key}: .*{reason}"):
        validate_case(case)
    machine_from_case(validate_case(_machine_case(small_case, _tractor())))  # the unchanged case is valid


def test_sweep_rut_after_the_machine_deepens_with_inflation_pressure():
    """The tractor example over 12 m at two pressures: the time-domain rut after the whole machine.

    With the static load in the law (static_load: hardening) the mean contact stress is the inflation
    pressure, so a harder tyre leaves a deeper rut (SoilFlex/Terranimo's trade-off). Measured on the
    example (20 m, 1.2 bar -> 2.0 bar): 15.5 -> 44.5 mm; here 0.8 -> 1.6 bar.
    """
    from pathlib import Path

    from vsoil.study.validation import load_study
    from vsoil.study.machine_passage import rut_after_machine

    case = load_study(Path(__file__).resolve().parents[1] / "config" / "sites" / "two_axle.yaml")["cases"]["tractor"]
    case["machine"]["sweep"].update(inflation_pressure=[0.8e5, 1.6e5], payload=[0.0], speed=[5.56], rut_length=12.0)
    case["frequency"]["points"] = 300
    case = validate_case(case)
    rut = sweep_rut(case)
    grid = machine_grid_sweep(case, rut=rut)
    assert grid.rut.shape == (2, 1, 1) and np.all(np.isfinite(grid.rut))
    assert 1e-3 < grid.rut[0, 0, 0] < grid.rut[1, 0, 0] < 0.2
    # the stored value is the mean rut after the machine of that point's passage
    from vsoil.study.machine_case import _grid_point

    base, _ = machine_from_case(case)
    point = _grid_point(case, base, 1.6e5, 0.0, 5.56)
    assert grid.rut[1, 0, 0] == rut_after_machine(point, length=12.0)["mean"]


def test_sweep_speeds_must_sample_the_rut_passage(ref_case):
    case = _machine_case(ref_case, _tractor())
    case["passage"] = {"length": 20.0, "dx": 0.02, "seed": 1}
    case["machine"]["sweep"] = {"inflation_pressure": [1.0e5], "speed": [2.0, 5.56]}
    with pytest.raises(ConfigError, match=r"machine\.sweep\.speed.*250 Hz"):
        validate_case(case)
    case["machine"]["sweep"] = {"inflation_pressure": [1.0e5], "speed": [5.56], "rut_length": 8.0}
    with pytest.raises(ConfigError, match=r"machine\.sweep\.rut_length.*2 s"):
        validate_case(case)
