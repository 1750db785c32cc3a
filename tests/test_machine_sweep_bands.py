"""The operator's sweep (machine.sweep) on a survey's profiles: vsoil.study.machine.machine_grid_bands.

Checked against the independent path of the sweep on ``soil.layers`` (the profile built from the
config, solved by :func:`vsoil.study.machine.machine_grid_sweep` without ``profile=``), for the
band's order and finiteness, the dataset's round trip and the budget's count of the profiles.
"""

import copy
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from vsoil.ground import layered
from vsoil.study.budget import check_budget
from vsoil.study.config import validate_case
from vsoil.study.machine import grid_band_lines, machine_grid_bands, machine_grid_sweep
from vsoil.study.stages import characterize_case
from vsoil.study.validation import load_study
from tests.test_cf import _check, cfchecks  # noqa: F401 (the checker fixture)

ROOT = Path(__file__).resolve().parents[1]
LAYERS = [{"thickness": 1.5, "c_p": 300.0, "c_s": 60.0}, {"c_p": 750.0, "c_s": 150.0}]


def _case(layers=LAYERS):
    """The example layered tractor on a small grid: 2 pressures x 1 payload x 2 speeds, PPV at 6 m."""
    case = copy.deepcopy(load_study(ROOT / "config" / "sites" / "two_axle_layered.yaml")["cases"]["tractor_layered"])
    case["frequency"] = {"min": 0.1, "max": 60.0, "points": 120}
    case["sinkage_band"] = [0.1, 50.0]
    case["machine"].pop("inflation_sweep")
    case["machine"]["sweep"] = {"inflation_pressure": [1.0e5, 1.6e5], "payload": [0.0], "speed": [3.0, 5.0],
                                "ppv_distance": 6.0}
    case["wayside"] = {"x": {"min": -6.0, "max": 6.0, "points": 5}, "y": {"min": 2.0, "max": 8.0, "points": 3},
                       "f_min": 2.0, "f_max": 10.0, "loss_factor": 0.05}
    if layers is None:  # the homogeneous soil of the tests (a survey case's nominal ground)
        del case["soil"]["layers"]
        case["wayside"]["y"] = {"min": 6.0, "max": 12.0, "points": 2}
        case["layered"] = {"profiles": 2, "seed": 0}
    else:
        case["soil"]["layers"] = layers
    return validate_case(case)


def _profile(rho, thickness=1.5, c_s_top=60.0):
    return layered.LayeredHalfSpace(thickness=(thickness,), c_p=(5.0 * c_s_top, 750.0), c_s=(c_s_top, 150.0),
                                    rho=(rho, rho))


@pytest.fixture(scope="module")
def sweep_on_layers():
    case = _case()
    soil = characterize_case(case)
    return case, soil, machine_grid_sweep(case, soil=soil)


def test_identical_profiles_give_a_zero_width_band_equal_to_the_sweep_on_soil_layers(sweep_on_layers):
    case, soil, nominal = sweep_on_layers
    prof = _profile(float(soil.rho))
    said = []
    b = machine_grid_bands(case, [prof, prof], soil=soil, progress=said.append)
    assert b.ppv.shape == (2, 2, 1, 2) and b.z_rms.shape == (2, 2, 1, 2, 4) and b.a_w.shape == (2, 2, 1, 2)
    for values, ref in ((b.ppv, nominal.ppv), (b.a_w, nominal.a_w), (b.z_rms, nominal.z_rms)):
        band = b.band(values)
        assert np.max(np.abs(band - ref[None]) / np.abs(ref[None])) <= 1e-12
        assert np.max(np.abs(band[2] - band[0])) == 0.0
    assert len(said) == 2 and "profile 2 of 2" in said[1]  # progress per profile
    assert len(grid_band_lines(b)) == 4 and "PPV at 6 m" in grid_band_lines(b)[0]


@pytest.fixture(scope="module")
def three_profiles(sweep_on_layers):
    case, soil, nominal = sweep_on_layers
    rho = float(soil.rho)
    profs = [_profile(rho, 1.0), _profile(rho, 1.5), _profile(rho, 2.5, 50.0)]
    return case, soil, nominal, machine_grid_bands(case, profs, soil=soil)


def test_band_is_ordered_finite_and_moved_by_the_profile(three_profiles):
    case, soil, nominal, b = three_profiles
    for values in (b.ppv, b.a_w, b.z_rms):
        lo, med, hi = b.band(values)
        assert np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)) and np.all(lo > 0)
        assert np.all(lo <= med) and np.all(med <= hi)
        assert np.all(hi - lo > 1e-3 * med)  # the profiles differ: the band has a width
    # the second profile is soil.layers: its sweep is the nominal one
    assert np.allclose(b.ppv[1], nominal.ppv, rtol=1e-12) and np.allclose(b.z_rms[1], nominal.z_rms, rtol=1e-12)


def test_dataset_written_and_read_back(three_profiles, tmp_path, cfchecks):  # noqa: F811
    from vsoil.io.datasets import machine_dataset, read_netcdf, write_netcdf
    from vsoil.study.machine import machine_solution, wheel_names

    case, soil, nominal, b = three_profiles
    sol, machine, loads = machine_solution(case, soil=soil)
    ds = machine_dataset(sol, machine, case, soil, wheel_names=wheel_names(case), loads=loads, grid=nominal,
                         grid_bands=b)
    path = tmp_path / "machine.nc"
    write_netcdf(ds, path)
    _, found = _check(cfchecks, path)
    assert not found["FATAL"] and not found["ERROR"], found
    back = read_netcdf(path)
    assert back["ppv_sweep_band"].dims == ("percentile", "grid_pressure", "grid_payload", "grid_speed")
    assert back["z_rms_sweep_band"].dims == ("percentile", "grid_pressure", "grid_payload", "grid_speed", "wheel")
    assert back["ppv_sweep_band"].attrs["units"] == "m s-1" and back["a_w_sweep_band"].attrs["units"] == "m s-2"
    assert float(back["ppv_sweep_band"].attrs["distance_m"]) == 6.0
    assert np.array_equal(back["percentile"].values, [5.0, 50.0, 95.0])
    assert np.allclose(back["ppv_sweep_band"].values, b.band(b.ppv), rtol=0, atol=0)
    assert np.allclose(back["profile_grid_a_w"].values, b.a_w, rtol=0, atol=0)
    assert "nominal only" in back.attrs["sweep_bands"]
    with pytest.raises(ValueError, match="grid_bands needs the nominal sweep grid"):
        machine_dataset(sol, machine, case, soil, wheel_names=wheel_names(case), loads=loads, grid_bands=b)


def test_the_sweep_plot_shades_the_bands(three_profiles, tmp_path):
    from vsoil.plots.linear import save
    from vsoil.plots.machine import operator_sweep

    _, _, g, b = three_profiles
    bands = {"sinkage": b.band(b.z_rms.max(axis=-1)), "a_w": b.band(b.a_w), "ppv": b.band(b.ppv)}
    fig = operator_sweep(g.pressure, g.payload, g.speed, g.z_rms.max(axis=-1), g.a_w, g.ppv, distance=g.distance,
                         bands=bands)
    assert all(len(ax.collections) == g.payload.size * g.speed.size for ax in fig.axes[:3])
    save(fig, tmp_path / "p.png")
    assert (tmp_path / "p.png").stat().st_size > 0


def test_rut_and_profile_together_refused(sweep_on_layers):
    case, soil, _ = sweep_on_layers
    with pytest.raises(ValueError, match="rut and profile"):
        machine_grid_sweep(case, soil=soil, rut=lambda point, soil=None: 0.0, profile=_profile(float(soil.rho)))
    with pytest.raises(ValueError, match="at least one profile"):
        machine_grid_bands(case, [], soil=soil)


def test_budget_refusal_counts_the_profiles():
    study = load_study(ROOT / "config" / "studies" / "surveyed_tractor.yaml")  # validated, survey derived
    case = study["cases"]["tractor_on_site"]
    case["machine"].pop("inflation_sweep", None)
    case["machine"]["sweep"] = {"inflation_pressure": list(np.linspace(0.8e5, 2.0e5, 10)), "payload": [0.0, 500.0],
                                "speed": [2.0, 3.0, 4.0, 5.0], "ppv_distance": 10.0, "rut_length": 2.0}
    case.pop("passage")
    case.pop("rheology")
    budget = {"job_minutes": 20.0}
    case["layered"] = {**case.get("layered", {}), "profiles": 1}
    check_budget({**study, "budget": budget})  # 80 points on 1 profile fit in 20 min (about 13 min)
    case["layered"]["profiles"] = 50
    with pytest.raises(ValueError, match=r"layered.profiles \(50\)"):
        check_budget({**study, "budget": budget})


def _fake_survey(c_s_top, rho):
    """A survey dataset of the shape vsoil.io.datasets.survey_dataset writes: accepted models on (model, layer)."""
    import xarray as xr

    n = len(c_s_top)
    return xr.Dataset({
        "thickness": (("model", "layer"), np.array([[1.5, 0.0]] * n)),
        "c_s": (("model", "layer"), np.array([[c, 150.0] for c in c_s_top])),
        "c_p": (("model", "layer"), np.array([[5.0 * c, 750.0] for c in c_s_top])),
        "rho": (("layer",), np.array([rho, rho])),
        "misfit": (("model",), np.linspace(0.5, 0.7, n)),
        "acceptance": ((), 1.0),
    })


def test_machine_stage_of_a_survey_case_sweeps_the_drawn_profiles_and_the_figure_shades_them(tmp_path, caplog):
    """The stage: the same profiles as the machine bands (case_profiles), the sweep's bands in the dataset,
    the log per profile and per point, and workflow/scripts/machine_pressure.py drawing the shaded figure."""
    import logging
    import runpy

    from vsoil.io.datasets import write_netcdf
    from vsoil.study.layered import case_profiles
    from vsoil.study.machine import machine_stage

    case = _case(layers=None)
    soil = characterize_case(case)
    survey = _fake_survey([55.0, 60.0, 66.0], float(soil.rho))
    with caplog.at_level(logging.INFO, logger="vsoil"):
        ds = machine_stage(case, soil=soil, survey=survey)
    profiles = case_profiles(case, survey)
    ref = machine_grid_bands(case, profiles, soil=soil)
    np.testing.assert_array_equal(ds["profile_grid_ppv"].values, ref.ppv)
    np.testing.assert_array_equal(ds["profile_c_s"].values[:, 0], [p.c_s[0] for p in profiles])
    assert ds["ppv_sweep_band"].shape == (3, 2, 1, 2) and np.all(np.isfinite(ds["ppv_sweep_band"].values))
    text = caplog.text
    assert "operator's sweep on profile 2 of 2" in text and "PPV at 6 m" in text and "nominal only" in text
    path = write_netcdf(ds, tmp_path / "machine.nc")
    logging.getLogger().handlers.clear()  # the script configures the root logger on its log file
    snakemake = SimpleNamespace(input=SimpleNamespace(data=str(path)), output=[str(tmp_path / "machine_pressure.png")],
                                log=[str(tmp_path / "machine_pressure.log")], wildcards=SimpleNamespace(case="c"))
    runpy.run_path(str(ROOT / "workflow" / "scripts" / "machine_pressure.py"), init_globals={"snakemake": snakemake})
    assert (tmp_path / "machine_pressure.png").stat().st_size > 0
    assert "shading the 5-95 % bands of the sweep over 2 profiles" in (tmp_path / "machine_pressure.log").read_text()
