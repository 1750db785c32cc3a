"""The rut band of the time-domain machine passage over a survey's profiles, and the refusals before any job.

vsoil.study.machine_passage.machine_rut_bands (the passage on each profile, every contact fitted to the
profile's layered receptance), its dataset variables and figure; the survey job's refusal of an ensemble
without a model within tolerance; the speed on the profiles drawn; the wayside grid against the machine's
footprint.
"""

import copy
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

from vsoil.ground import layered
from vsoil.study.config import ConfigError, validate_case
from vsoil.study.validation import load_study
from tests.test_cf import _check, cfchecks  # noqa: F401 (the checker fixture)

ROOT = Path(__file__).resolve().parents[1]


def _tractor():
    """The example tractor (config/sites/two_axle.yaml) with a short passage and a small field grid."""
    case = copy.deepcopy(load_study(ROOT / "config" / "sites" / "two_axle.yaml")["cases"]["tractor"])
    case.pop("passage_map", None)
    case["passage"] = {**case["passage"], "length": 16.0, "field_x": [4.0, 12.0, 3], "field_y": [-3.0, 3.0, 3],
                       "frames": 5, "field_band": [2.0, 40.0]}
    return case


def _rho(case):
    from vsoil.study.stages import characterize_case

    return float(characterize_case(validate_case(case)).rho)


@pytest.fixture(scope="module")
def runs():
    """The nominal passage on soil.layers = P, and the rut bands over [P, P] and [P, Q] of the homogeneous case."""
    from vsoil.study.machine_passage import machine_rut_bands, run_machine_passage

    homog = _tractor()
    rho = _rho(homog)
    c_p, c_s = float(homog["soil"]["c_p"]), float(homog["soil"]["c_s"])
    p = layered.LayeredHalfSpace(thickness=(1.5,), c_p=(c_p, 2.5 * c_p), c_s=(c_s, 2.5 * c_s), rho=(rho, rho))
    q = layered.LayeredHalfSpace(thickness=(0.4,), c_p=(c_p, 2.5 * c_p), c_s=(c_s, 2.5 * c_s), rho=(rho, rho))
    lay = copy.deepcopy(homog)
    lay["soil"]["layers"] = [{"thickness": 1.5, "c_p": c_p, "c_s": c_s}, {"c_p": 2.5 * c_p, "c_s": 2.5 * c_s}]
    said = []
    return SimpleNamespace(case=homog, nominal_layered=run_machine_passage(lay, progress=False),
                           same=machine_rut_bands(homog, [p, p], progress=said.append),
                           two=machine_rut_bands(homog, [p, q]), said=said, p=p, q=q)


def test_identical_profiles_give_a_zero_width_band_equal_to_the_nominal_layered_passage(runs):
    """ground_profile= replaces the case's ground as soil.layers does: the band over two copies of P is the
    passage of the case on soil.layers = P (bit for bit: the same fits, the same roughness), of zero width."""
    b, nom = runs.same, runs.nominal_layered
    assert b.rut.shape == (2,) + nom.rut.shape
    band = b.band(b.rut)
    np.testing.assert_array_equal(band[0], band[2])
    np.testing.assert_allclose(band[1], nom.rut, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(b.band(b.rut_mean)[1], nom.rut.mean(axis=1), rtol=1e-12)
    np.testing.assert_allclose(b.band(b.rut_max)[1], nom.rut.max(axis=1), rtol=1e-12)
    np.testing.assert_allclose(b.a_w, nom.a_w, rtol=1e-12)
    assert nom.rut.mean() > 1e-3  # a rut of millimetres, not a vanishing comparison
    # progress per profile, before and after each passage
    assert len(runs.said) == 4 and runs.said[0].startswith("rut band: machine passage on profile 1 of 2")


def test_band_over_two_profiles_is_ordered_finite_and_spans_them(runs):
    b = runs.two
    assert np.all(np.isfinite(b.rut)) and np.all(b.rut >= 0.0)
    for values in (b.rut, b.rut_mean, b.rut_max, b.a_w):
        lo, med, hi = b.band(values)
        assert np.all(lo <= med) and np.all(med <= hi)
        assert np.all(lo >= values.min(axis=0)) and np.all(hi <= values.max(axis=0))
        np.testing.assert_allclose(b.band(values), np.percentile(values, [5, 50, 95], axis=0), rtol=1e-12)
    # the thinner soft layer over the stiffer ground: a different passage (the band has a width)
    assert not np.allclose(b.a_w[0], b.a_w[1], rtol=1e-6)
    np.testing.assert_array_equal(b.rut[0], runs.same.rut[0])  # the profile P of both calls


def test_rut_band_in_the_dataset_and_figure(runs, tmp_path, cfchecks):  # noqa: F811
    from vsoil.io.datasets import machine_passage_dataset, read_netcdf, write_netcdf
    from vsoil.plots.machine_passage import machine_passage_figure
    from vsoil.study.machine_passage import run_machine_passage

    case = validate_case(runs.case)
    nominal = run_machine_passage(case, progress=False)
    ds = machine_passage_dataset(nominal, case, rut_bands=runs.two)
    assert ds["rut_band"].dims == ("percentile", "track", "path_x")
    assert ds["rut_mean_band"].dims == ds["rut_max_band"].dims == ("percentile", "track")
    np.testing.assert_array_equal(ds["percentile"].values, [5.0, 50.0, 95.0])
    for name in ("rut_band", "rut_mean_band", "rut_max_band", "a_w_band", "profile_rut", "profile_rut_mean",
                 "profile_rut_max", "profile_c_s"):
        assert ds[name].attrs["units"] in ("m", "m s-2", "m s-1") and ds[name].attrs["long_name"], name
        assert np.all(np.isfinite(ds[name].values)), name
    # the nominal passage is the case's own (homogeneous) one, unchanged by the band
    np.testing.assert_array_equal(ds["rut"].values, nominal.rut)
    np.testing.assert_allclose(ds["profile_c_s"].values[1], runs.q.c_s)
    path = write_netcdf(ds, tmp_path / "machine_passage.nc")
    _, found = _check(cfchecks, path)
    assert not found["FATAL"] and not found["ERROR"], found
    back = read_netcdf(path)
    np.testing.assert_array_equal(back["rut_band"].values, ds["rut_band"].values)
    assert back.attrs["rut_bands_source"] == "the survey's profile ensemble"
    fig = machine_passage_figure(ds, title="test")
    labels = [t.get_text() for ax in fig.axes for leg in [ax.get_legend()] if leg for t in leg.get_texts()]
    assert sum("5-95 % band over 2 survey profiles" in t for t in labels) == 2  # one per track
    with pytest.raises(ValueError, match=r"rut_bands holds ruts of shape"):
        machine_passage_dataset(nominal, case, rut_bands=SimpleNamespace(rut=np.zeros((2, 1, 3))))


def _fake_survey(c_s_top, misfit, acceptance=1.0, rho=1560.0):
    """A survey dataset of the shape vsoil.io.datasets.survey_dataset writes: accepted models on (model, layer)."""
    n = len(c_s_top)
    return xr.Dataset({
        "thickness": (("model", "layer"), np.array([[1.5, 0.0]] * n)),
        "c_s": (("model", "layer"), np.array([[c, 150.0] for c in c_s_top])),
        "c_p": (("model", "layer"), np.array([[2.0 * c, 300.0] for c in c_s_top])),
        "rho": (("layer",), np.array([rho, rho])),
        "misfit": (("model",), np.asarray(misfit, float)),
        "acceptance": ((), float(acceptance)),
    })


def test_speed_against_the_slowest_profile_drawn_is_refused_at_the_job_start():
    """The ensemble's profiles are known only after the survey: the machine stage and the passage's rut band
    draw them first and refuse the speed from Mach 0.5 of the slowest c_R among them, before any solve."""
    from vsoil.study.machine import machine_stage
    from vsoil.study.machine_case import _rayleigh_speed
    from vsoil.study.machine_passage import rut_band_profiles

    case = _tractor()
    case["layered"] = {"profiles": 2, "seed": 0}
    slow = 10.0  # m/s: c_R 9.3 m/s, the tractor's 5.56 m/s is Mach 0.6
    survey = _fake_survey([slow, 60.0], [0.5, 0.6])
    c_r = _rayleigh_speed(2.0 * slow, slow)
    mach = float(case["speed"]) / c_r
    assert mach >= 0.5
    msg = (rf"speed: {case['speed']} m/s is Mach {mach:.2f} of the slowest layer's Rayleigh speed over the 2 profiles "
           rf"drawn \(profile 0, layer 0: c_P 20 m/s, c_S 10 m/s, c_R {c_r:.4g} m/s\)")
    with pytest.raises(ValueError, match=msg):
        rut_band_profiles(case, survey)
    with pytest.raises(ValueError, match=msg):
        machine_stage(case, survey=survey)
    # control: the same draw with the slow model replaced passes
    assert len(rut_band_profiles(case, _fake_survey([55.0, 60.0], [0.5, 0.6]))) == 2


def test_survey_job_refuses_an_ensemble_without_a_model_within_tolerance(monkeypatch):
    """A survey whose inversion keeps no model within its acceptance level stops in the survey job (before
    survey.nc is written), naming the best misfit against the level and the stages that need the ensemble."""
    from vsoil.study import survey as survey_mod

    study = load_study(ROOT / "config" / "studies" / "surveyed_tractor.yaml")
    case = study["cases"]["tractor_on_site"]
    assert survey_mod.ensemble_consumers(case) == ["machine_survey (bands of z_rms, a_w and PPV)",
                                                   "machine_passage (the rut band)"]
    hopeless = SimpleNamespace(misfit=np.array([np.inf, np.inf]), acceptance=np.inf, n_evaluated=1500)
    monkeypatch.setattr(survey_mod.inversion, "invert_dispersion", lambda *a, **k: hopeless)
    with pytest.raises(ValueError, match=r"accepted no model within its tolerance: best misfit inf vs acceptance "
                                         r"level inf \(2 models kept of 1500 evaluated\); machine_survey .*"
                                         r"machine_passage \(the rut band\) need"):
        survey_mod.survey_stage(case)
    # the check itself: above the level refused, one model within it accepted, no consumer no check
    above = SimpleNamespace(misfit=np.array([1.3, 2.0]), acceptance=1.0, n_evaluated=10, passed=True)
    with pytest.raises(ValueError, match=r"best misfit 1.3 vs acceptance level 1 \(2 models kept of 10"):
        survey_mod.check_ensemble(above, ["layered"])
    survey_mod.check_ensemble(above, [])
    survey_mod.check_ensemble(SimpleNamespace(misfit=np.array([0.9, 2.0]), acceptance=1.0, n_evaluated=10,
                                              passed=True), ["layered"])


def test_survey_job_refuses_a_best_profile_that_fails_the_fit_test_unless_told_to_widen():
    """Models within the (Birge-widened) acceptance level, but the best one fails the chi-square test: the picks
    are not explained within their uncertainty, so a stage that draws profiles is refused, with the numbers;
    ``poor_fit: widen`` goes on; without a consumer nothing is checked."""
    from vsoil.study import survey as survey_mod
    from vsoil.survey.inversion import fit_test_level

    poor = SimpleNamespace(misfit=np.array([2.0, 2.5]), acceptance=3.0, n_evaluated=10, passed=False,
                           f=np.arange(20.0), n_layers=3, error_scale=2.1)
    level = fit_test_level(20, 5)
    assert level == pytest.approx(24.9958, abs=1e-3)  # chi2_15(0.95), tables
    with pytest.raises(ValueError, match=r"fails the chi-square fit test: N m\^2 = 80 > chi2_15\(0.95\) = 25 "
                                         r"\(20 picks, 5 parameters, best misfit 2, Birge ratio 2.1\).*layered would "
                                         r"draw.*poor_fit: widen"):
        survey_mod.check_ensemble(poor, ["layered"])
    survey_mod.check_ensemble(poor, ["layered"], poor_fit="widen")
    survey_mod.check_ensemble(poor, [])


def test_case_profiles_refuses_an_ensemble_of_non_finite_misfits():
    from vsoil.study.layered import case_profiles

    case = _tractor()
    with pytest.raises(ValueError, match=r"no model within its acceptance misfit inf \(best misfit inf, 2 models\)"):
        case_profiles(validate_case(case), _fake_survey([55.0, 60.0], [np.inf, np.inf], acceptance=np.inf))


@pytest.mark.parametrize("rows, reason", [
    ({"min": 0.0, "max": 0.6, "points": 4},
     r"the wayside.y grid \[0, 0.6\] m \(4 rows\) lies within the machine's footprint \|y\| <= 1.14 m \(track width "
     r"1.8 m, patch radius 0.24 m, patch width 0.48\d* m\): the machine is wider than the receiver grid"),
    ({"min": 1.0, "max": 40.0, "points": 40},
     r"the wayside.y grid \[1, 40\] m \(40 rows\): the row y = 1 m lies on the contact patch of a wheel at y = 0.9 m "
     r"\(track width 1.8 m, patch radius 0.18\d m, patch width 0.3\d+ m\): the machine drives over it"),
    ({"min": -10.0, "max": 10.0, "points": 21},
     r"the wayside.y grid \[-10, 10\] m \(21 rows\): the row y = -1 m lies on the contact patch of a wheel at "
     r"y = -0.9 m"),
])
def test_wayside_grid_inside_the_machine_footprint_is_refused_before_any_job(rows, reason):
    case = _tractor()
    case["wayside"] = {**case["wayside"], "y": rows}
    with pytest.raises(ConfigError, match=rf"case\.wayside\.y: {reason}"):
        validate_case(case)


def test_wayside_grid_beyond_the_outer_tracks_is_accepted():
    case = _tractor()
    case["wayside"] = {**case["wayside"], "y": {"min": 1.2, "max": 40.0, "points": 5}}  # just beyond 1.14 m
    validate_case(case)
