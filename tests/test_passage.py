"""Time-domain passages (vsoil.passage): IFFT route against vsoil.linear, state-space passage
(linear and with the lumped Keedwell dashpot), rut rules, passage dataset, input checks."""

import copy

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy import signal

from vsoil.linear import solve
from vsoil.passage import (
    _transfer_functions,
    ifft_passage,
    simulate_passage,
    zener_tyre,
)
from vsoil.rational import fit_half_space
from vsoil.roughness import roughness_realization
from vsoil.study.stages import characterize_case
from vsoil.vehicle import vehicle_from_config

CLAY = dict(c_p=300.0, c_s=60.0, rho=1275.51, radius=0.178)
RHEOLOGY = dict(a=1.716e-5, B=1.716e-5, m=0.5)


@pytest.fixture(scope="module")
def ref(paper_study):
    case = copy.deepcopy(paper_study["cases"]["ref_clay"])
    case["rheology"] = dict(RHEOLOGY)
    return case


@pytest.fixture(scope="module")
def parts(ref):
    """The physics inputs of ref_clay: soil, vehicle, contact radius [m], speed [m/s]."""
    return dict(soil=characterize_case(ref), vehicle=vehicle_from_config(ref["vehicle"]),
                radius=ref["contact_radius"], speed=ref["speed"])


def realize(case, **kw):
    return roughness_realization(case["roughness"], radius=case["contact_radius"], **kw)


@pytest.fixture(scope="module")
def fit():
    return fit_half_space(**CLAY)


@pytest.fixture(scope="module")
def short_profile(ref):
    return realize(ref, length=20.0, dx=0.05, seed=11)


# --------------------------------------------------------------------------- IFFT route


def test_transfer_functions_equal_vsoil_linear(ref):
    soil = characterize_case(ref)
    veh = vehicle_from_config(ref["vehicle"])
    f = np.geomspace(0.1, 200.0, 300)
    lin = solve(f, soil=soil, vehicle=veh, radius=0.178, speed=5.56,
                roughness_params=ref["roughness"], sinkage_band=(0.1, 150.0))
    k_T = veh.tire_stiffness * (1 + 1j * veh.tire_loss_factor)
    H = _transfer_functions(2 * np.pi * f, veh, k_T, lin.K_soil)
    assert_allclose(H["F"], lin.F / lin.Y, rtol=1e-10)
    assert_allclose(H["w"], lin.Y_soil / lin.Y, rtol=1e-10)
    assert_allclose(H["U"], lin.Y_unsprung / lin.Y, rtol=1e-10)
    assert_allclose(H["S"], lin.Y_sprung / lin.Y, rtol=1e-10)


def test_ifft_passage_psds_match_frequency_domain(ref, parts):
    # 1000 m = 180 s at dt = 4.5 ms; Welch segments of 10 s (35 segments, Hann, 50 %
    # overlap): per-bin relative std ~ 1/sqrt(35) = 0.17; octave bands 0.5-64 Hz hold
    # >= 5 bins, band std <= 8 %; random phase lowers it further. Tolerance 15 %.
    ff = ifft_passage(realize(ref, length=1000.0, dx=0.025, seed=2), **parts)
    soil = characterize_case(ref)
    fgrid = np.geomspace(0.05, 120.0, 4000)
    lin = solve(fgrid, soil=soil, vehicle=vehicle_from_config(ref["vehicle"]), radius=0.178,
                speed=5.56, roughness_params=ref["roughness"], sinkage_band=(0.1, 100.0))
    w4 = (2 * np.pi * fgrid) ** 4
    pairs = {"contact_force": lin.psd(lin.F), "soil_displacement": lin.psd(lin.Y_soil),
             "sprung_displacement": lin.psd(lin.Y_sprung),
             "unsprung_displacement": lin.psd(lin.Y_unsprung),
             "sprung_acceleration": w4 * lin.psd(lin.Y_sprung),
             "unsprung_acceleration": w4 * lin.psd(lin.Y_unsprung),
             "roughness": lin.S_YY}
    edges = 0.5 * 2.0 ** np.arange(0, 8)
    for name, psd in pairs.items():
        f, p = signal.welch(getattr(ff, name), fs=1.0 / ff.dt, nperseg=int(round(10.0 / ff.dt)))
        ref_p = np.interp(f, fgrid, psd)
        for lo, hi in zip(edges[:-1], edges[1:]):
            sel = (f >= lo) & (f < hi)
            ratio = np.trapezoid(p[sel], f[sel]) / np.trapezoid(ref_p[sel], f[sel])
            assert_allclose(ratio, 1.0, rtol=0.15, err_msg=f"{name} {lo}-{hi} Hz")


# --------------------------------------------------------------------------- state space passage


def test_linear_state_space_matches_ifft(parts, fit, short_profile):
    # same model both ways: rational half-space, Zener tyre, no eta; the ODE starts in
    # the periodic state. Measured ~1e-5; tolerance 1e-3 of the rms.
    ff = ifft_passage(short_profile, **parts, tire_model="zener", soil_loss_factor=0.0,
                      half_space="rational", fit=fit)
    ss = simulate_passage(short_profile, **parts, nonlinear=False, fit=fit)
    for name in ("contact_force", "sprung_displacement", "unsprung_displacement",
                 "sprung_acceleration", "unsprung_acceleration", "soil_displacement", "roughness"):
        a, b = getattr(ff, name), getattr(ss, name)
        assert np.sqrt(np.mean((a - b) ** 2)) <= 1e-3 * np.std(a), name
    assert np.all(ss.sinkage == 0) and np.all(ss.rut_depth == 0)
    # a progress callback sees the integration advance to its end and changes nothing
    seen = []
    again = simulate_passage(short_profile, **parts, nonlinear=False, fit=fit, progress=seen.append)
    assert seen[0] == 0.0 and seen[-1] == 1.0 and np.all(np.diff(seen) >= 0) and len(seen) > 10
    assert np.array_equal(again.contact_force, ss.contact_force)


def test_ratchet_sinkage_non_decreasing_and_rut_positive(ref, parts, fit):
    p = realize(ref, length=4.0, dx=0.05, seed=4)
    nl = simulate_passage(p, **parts, rheology=RHEOLOGY, fit=fit, rule="ratchet")
    tol = 1e-9 * max(1.0, nl.sinkage.max())  # solver interpolation noise
    assert np.all(np.diff(nl.sinkage) >= -tol)
    assert np.all(nl.rut_depth >= -tol) and nl.rut_depth.mean() > 0
    assert nl.sinkage[-1] > 0
    # the dashpot softens the soil: smaller force than the linear state-space model
    lin = simulate_passage(p, **parts, fit=fit, nonlinear=False)
    assert np.std(nl.contact_force) < np.std(lin.contact_force)
    # rut rule: y_c((x + r)/V) - y_c((x - r)/V)
    t1 = (p.x + 0.178) / 5.56
    assert_allclose(nl.rut_depth[10], np.interp(t1[10], nl.time, nl.sinkage)
                    - np.interp(t1[10] - 2 * 0.178 / 5.56, nl.time, nl.sinkage), atol=1e-4)


def test_symmetric_rule_lets_sinkage_recover(ref, parts, fit):
    p = realize(ref, length=3.0, dx=0.05, seed=4)
    nl = simulate_passage(p, **parts, rheology=RHEOLOGY, fit=fit, rule="symmetric")
    assert np.min(np.diff(nl.sinkage)) < -1e-5
    assert np.min(nl.rut_depth) < 0


def test_loading_rule_implicit_agrees_with_rate_filter_limit(ref, parts, fit):
    p = realize(ref, length=2.0, dx=0.05, seed=4)
    exact = simulate_passage(p, **parts, rheology=RHEOLOGY, fit=fit, rule="loading")
    filt = simulate_passage(p, **parts, rheology=RHEOLOGY, fit=fit, rule="loading",
                            rate_filter=1e-4)
    assert np.all(np.diff(exact.sinkage) >= -1e-9)
    # measured 1-2 % at tau_f = 1e-4 s (the filter error is ~linear in tau_f)
    assert_allclose(filt.rut_depth.mean(), exact.rut_depth.mean(), rtol=0.05)


def test_static_weight_increases_compaction(ref, parts, fit):
    p = realize(ref, length=1.0, dx=0.05, seed=4)
    kw = dict(parts, rheology=RHEOLOGY, fit=fit, warmup=0.3)
    dyn = simulate_passage(p, **kw)
    stat = simulate_passage(p, include_static_load=True, **kw)
    assert stat.rut_depth.mean() > 3.0 * dyn.rut_depth.mean()


# --------------------------------------------------------------------------- dataset, inputs


def test_passage_dataset_variables_and_units(ref, parts, short_profile):
    from vsoil.io.datasets import PASSAGE_VARIABLES, passage_dataset

    ff = ifft_passage(short_profile, **parts)
    ds = passage_dataset(ff, ref)
    for name, (units, _) in PASSAGE_VARIABLES.items():
        assert ds[name].attrs["units"] == units
        assert ds[name].dims == (("path_x",) if name == "rut_depth" else ("time",))
    assert ds["time"].attrs["units"] == "s" and ds["path_x"].attrs["units"] == "m"
    assert ds["rut_max"].shape == ()


def test_bad_inputs_raise_value_error(ref, parts, short_profile, fit):
    kw = dict(parts, fit=fit)
    with pytest.raises(ValueError):
        simulate_passage(short_profile, rheology=RHEOLOGY, rule="elastic", **kw)
    with pytest.raises(ValueError):
        simulate_passage(short_profile, rheology={"a": 1e-5, "B": 1e-5, "m": 1.0}, **kw)
    with pytest.raises(ValueError):
        simulate_passage(short_profile, rheology={"a": -1e-5, "B": 1e-5, "m": 0.5}, **kw)
    with pytest.raises(ValueError):
        simulate_passage(short_profile, **kw)  # non-linear without rheology
    other = dict(parts, vehicle=vehicle_from_config({"model": "rigid_wheel", "unsprung_mass": 400.0}))
    with pytest.raises(ValueError):
        ifft_passage(realize(ref, length=10.0, dx=0.05, seed=1), **other)
    with pytest.raises(ValueError):
        zener_tyre(8e5, 1.5, 40.0)
    # the physics takes objects, not a config case
    with pytest.raises(ValueError, match="RoughnessProfile"):
        ifft_passage(ref, **parts)
    with pytest.raises(ValueError, match="RoughnessProfile"):
        simulate_passage(ref, rheology=RHEOLOGY, **kw)
    with pytest.raises(ValueError):
        ifft_passage(short_profile, **dict(parts, speed=0.0))
    with pytest.raises(ValueError, match="Vehicle"):
        ifft_passage(short_profile, **dict(parts, vehicle=ref["vehicle"]))
