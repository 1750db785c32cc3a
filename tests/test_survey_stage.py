"""The layered example site: field records -> dispersion -> layered profile ensemble (vsoil.study.survey).

The records (config/sites/layered/records/*.su) were computed with pygrt-kit, an independent
layered-half-space code (config/sites/layered/make_records.py), for the model of
config/sites/layered/truth.csv; pygrt's constant-Q law makes the S-wave speeds frequency
dependent, so the truth compared with is the speed at 25 Hz, the middle of the picked band.
"""

import glob

import numpy as np
import pytest

from tests.conftest import ROOT
from vsoil.survey import gather
from vsoil.io.datasets import read_netcdf, survey_dataset, write_netcdf
from vsoil.io.survey import read_survey
from vsoil.study.config import ConfigError
from vsoil.study.validation import load_study
from vsoil.study.survey import SD_FLOOR, survey_stage

SITE = ROOT / "config" / "sites" / "layered.yaml"
TRUTH = np.loadtxt(ROOT / "config" / "sites" / "layered" / "truth.csv", delimiter=",")


@pytest.fixture(scope="module")
def case():
    return load_study(SITE)["cases"]["layered_truck"]


@pytest.fixture(scope="module")
def stage(case):
    return survey_stage(case)


def test_the_reversed_geophone_is_found_and_corrected(stage):
    assert stage.reversed_receivers == [25.0]
    assert stage.stack.n_receivers == 24 and not stage.quality.flags


def test_picks_follow_the_records_and_their_scatter_is_floored(stage):
    f, c, sd = stage.data
    assert f.size >= 12 and f.min() < 15.0 and f.max() > 30.0
    assert np.all(sd >= SD_FLOOR * c * (1 - 1e-12))
    # the SASW pairs (second method, 2 pi count from the multichannel curve) agree with it
    fc, cc = stage.curve.f, stage.curve.c
    rel = [np.abs(p.c[p.accepted] / np.interp(p.f[p.accepted], fc[np.isfinite(cc)], cc[np.isfinite(cc)]) - 1)
           for p in stage.pairs]
    rel = np.concatenate(rel)
    assert len(stage.pairs) > 50 and np.median(rel) < 0.05


def test_the_ensemble_recovers_the_resolved_layers(stage):
    res = stage.result
    truth_cs = TRUTH[:, 4]  # c_S at 25 Hz
    top = TRUTH[0, 0]
    second = top + TRUTH[1, 0]
    # the two layers above the resolved depth: median within 10 %, truth inside the 5-95 % band
    assert res.resolved_depth > second * 0.6
    for z, c_true in ((0.5 * top, truth_cs[0]), (0.5 * (top + second), truth_cs[1])):
        lo, med, hi = res.band_at(z).ravel()
        assert abs(med / c_true - 1) < 0.10, (z, med, c_true)
        assert lo <= c_true * 1.02 and hi >= c_true * 0.98, (z, lo, hi, c_true)
    # the half-space lies below lambda_max / 2: the survey does not resolve it
    assert res.resolved_depth < second + 1.0


def test_survey_dataset_is_finite_where_it_must_be(stage, case, tmp_path):
    ds = read_netcdf(write_netcdf(survey_dataset(stage, case), tmp_path / "survey.nc"))
    for name in ("dispersion_energy", "data_c", "data_sd", "c_s", "thickness", "misfit", "c_s_band"):
        assert np.all(np.isfinite(ds[name].values)), name
    assert ds.attrs["polarity_corrected_at_m"] == "[25.0]"
    assert float(ds["resolved_depth"]) == pytest.approx(stage.result.resolved_depth)
    # the Birge ratio the acceptance used: >= 1, and above 1 exactly when the best profile misfits beyond chi2 / dof
    res = stage.result
    assert float(ds["error_scale"]) == pytest.approx(res.error_scale) and res.error_scale >= 1.0
    n, n_par = res.f.size, 2 * res.n_layers - 1
    assert (res.error_scale > 1.0) == (n * res.best_misfit**2 > n - n_par)
    # the chi-square fit test of the best profile, on every layer count: the shipped site passes it
    from vsoil.survey.inversion import fit_test_level

    assert res.passed == (n * res.best_misfit**2 <= fit_test_level(n, n_par)) and res.passed


def test_a_survey_of_noise_is_refused(case, tmp_path):
    blows = read_survey(sorted(glob.glob(str(ROOT / "config/sites/layered/records/*.su"))))
    rng = np.random.default_rng(3)
    noise = [b.with_traces(rng.standard_normal(b.traces.shape)) for b in blows]
    with pytest.raises(ValueError, match="no usable dispersion"):
        gather.require_usable_signal(gather.stack_by_source(noise)[0])


def _site_variant(tmp_path, old, new):
    """The layered site's config with one change, in a scratch directory (data files by absolute path)."""
    cfg = SITE.read_text().replace("file: layered/records/blow*.su", f"file: {SITE.parent}/layered/records/blow*.su")
    assert old in cfg
    path = tmp_path / "site.yaml"
    path.write_text(cfg.replace(old, new))
    return path


def test_inversion_block_needs_field_records(tmp_path):
    path = _site_variant(tmp_path, f"file: {SITE.parent}/layered/records/blow*.su",
                         f"file: {SITE.parent}/example/geophones.csv")
    with pytest.raises(ConfigError, match="field records"):
        load_study(path)


def test_inversion_bounds_must_be_ordered(tmp_path):
    path = _site_variant(tmp_path, "inversion: {n_layers: 3, seed: 1}",
                         "inversion: {n_layers: 3, seed: 1, c_s_bounds: [400, 100]}")
    with pytest.raises(ConfigError, match="c_s_bounds"):
        load_study(path)


from tests.test_cf import _check, cfchecks, check_units  # noqa: E402,F401  (the checker fixture)


def test_survey_dataset_passes_the_cf_checker(stage, case, tmp_path, cfchecks):  # noqa: F811
    path = write_netcdf(survey_dataset(stage, case), tmp_path / "survey.nc")
    _, found = _check(cfchecks, path)
    assert not found["FATAL"] and not found["ERROR"], found["FATAL"] + found["ERROR"]
    check_units(path, "survey")


@pytest.mark.parametrize("fmt,suffix", [("SEGY", ".sgy")])
def test_the_same_survey_as_segy_gives_the_same_site(case, tmp_path, fmt, suffix):
    """The layered site's blows rewritten by ObsPy as SEG-Y: the same geometry, the same wave speeds."""
    import obspy

    for src in sorted((SITE.parent / "layered" / "records").glob("*.su")):
        st = obspy.read(str(src), format="SU")
        for tr in st:
            tr.stats.segy = tr.stats.su
        st.stats = obspy.core.AttribDict(textual_file_header=b"vsoil layered example".ljust(3200),
                                         binary_file_header=None)
        st.write(str(tmp_path / (src.stem + suffix)), format=fmt, data_encoding=5)
    path = _site_variant(tmp_path, f"file: {SITE.parent}/layered/records/blow*.su", f"file: {tmp_path}/blow*{suffix}")
    other = load_study(path)["cases"]["layered_truck"]
    assert other["soil"]["c_s"] == case["soil"]["c_s"] and other["soil"]["c_p"] == case["soil"]["c_p"]
    assert other["derived"]["soil"]["c_r"] == case["derived"]["soil"]["c_r"]


def test_too_few_dispersion_points_for_the_layers_are_refused_before_any_job(tmp_path):
    """A band that holds fewer picks than the inversion's parameters fails at config time, not in the job."""
    path = _site_variant(tmp_path, "f_max: 70.0", "f_max: 14.0")
    with pytest.raises(ConfigError, match="cannot constrain"):
        load_study(path)


def test_the_data_may_choose_the_layer_count(tmp_path):
    """``layer_count: data`` is accepted, and the config-time check then needs points for one layer only."""
    path = _site_variant(tmp_path, "inversion: {n_layers: 3, seed: 1}",
                         "inversion: {n_layers: 3, layer_count: data, seed: 1}")
    case = load_study(path)["cases"]["layered_truck"]
    assert case["derived"]["soil"]["survey"]["inversion"]["layer_count"] == "data"
    bad = _site_variant(tmp_path, "inversion: {n_layers: 3, seed: 1}",
                        "inversion: {n_layers: 3, layer_count: some, seed: 1}")
    with pytest.raises(ConfigError, match="layer_count"):
        load_study(bad)
