"""Time-domain passages (vsoil.timedomain): roughness realization, IFFT route,
rational half-space, state-space passage, lumped Keedwell law, wayside field."""

import copy

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy import integrate, signal

from vsoil import timedomain as td
from vsoil.linear import solve
from vsoil.study.stages import characterize_case
from vsoil.vehicle import vehicle_from_config

CLAY = dict(c_p=300.0, c_s=60.0, rho=1275.51, radius=0.178)
LOAM = dict(c_p=400.0, c_s=163.0, rho=1760.2, radius=0.178)
RHEOLOGY = dict(a=1.716e-5, B=1.716e-5, m=0.5)


@pytest.fixture(scope="module")
def ref(paper_study):
    case = copy.deepcopy(paper_study["cases"]["ref_clay"])
    case["rheology"] = dict(RHEOLOGY)
    return case


@pytest.fixture(scope="module")
def fits():
    return {"clay": td.fit_half_space(**CLAY), "loam": td.fit_half_space(**LOAM)}


@pytest.fixture(scope="module")
def short_profile(ref):
    return td.roughness_realization(ref, length=20.0, dx=0.05, seed=11)


# --------------------------------------------------------------------------- roughness


def test_roughness_same_seed_gives_identical_numbers(ref):
    a = td.roughness_realization(ref, length=50.0, dx=0.05, seed=7)
    b = td.roughness_realization(ref, length=50.0, dx=0.05, seed=7)
    c = td.roughness_realization(ref, length=50.0, dx=0.05, seed=8)
    np.testing.assert_array_equal(a.height, b.height)
    assert not np.allclose(a.height, c.height)
    g1 = td.roughness_realization(ref, length=50.0, dx=0.05, seed=7, method="gaussian")
    g2 = td.roughness_realization(ref, length=50.0, dx=0.05, seed=7, method="gaussian")
    np.testing.assert_array_equal(g1.height, g2.height)


def test_roughness_variance_equals_psd_integral(ref):
    p = td.roughness_realization(ref, length=200.0, dx=0.02, seed=3)
    # random phase: the variance is exactly the discrete PSD sum
    assert_allclose(np.var(p.height), p.expected_variance, rtol=1e-12)
    assert abs(np.mean(p.height)) < 1e-12
    # band variance vs the continuous integral of eq (34)-(35) over 0.1-2 cycle/m:
    # 380 bins of width 1/L, midpoint rule error < 0.1 %; tolerance 1 %
    Y = np.fft.rfft(p.height)
    k = np.arange(Y.size)
    Om = k / p.length
    band = (Om >= 0.1) & (Om < 2.0)
    var_band = 2.0 * np.sum(np.abs(Y[band]) ** 2) / p.height.size**2
    b = td.spatial_exponent(Om[band], n=1.6, radius=0.178)
    lo, hi = Om[band][0] - 0.5 / p.length, Om[band][-1] + 0.5 / p.length
    om = np.geomspace(lo, hi, 20001)
    S = 3e-4 * om ** (-td.spatial_exponent(om, n=1.6, radius=0.178))
    assert b.size == 380
    assert_allclose(var_band, np.trapezoid(S, om), rtol=1e-2)


def test_roughness_welch_psd_matches_Sxx(ref):
    # Welch with 64 segments of 25 m (50 % overlap): per-bin relative std ~ 1/sqrt(64);
    # averaged over octave bands of >= 7 bins the std is <= 5 %; tolerance 12 %.
    p = td.roughness_realization(ref, length=800.0, dx=0.02, seed=5)
    f, S = signal.welch(p.height, fs=1.0 / p.dx, nperseg=int(25.0 / p.dx))
    S_ref = 3e-4 * f[1:] ** (-td.spatial_exponent(f[1:], n=1.6, radius=0.178))
    edges = 0.25 * 2.0 ** np.arange(0, 6)  # 0.25 ... 8 cycle/m
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (f[1:] >= lo) & (f[1:] < hi)
        assert_allclose(np.mean(S[1:][sel]) / np.mean(S_ref[sel]), 1.0, rtol=0.12,
                        err_msg=f"band {lo}-{hi} cycle/m")


# --------------------------------------------------------------------------- IFFT route


def test_transfer_functions_equal_vsoil_linear(ref):
    soil = characterize_case(ref)
    veh = vehicle_from_config(ref["vehicle"])
    f = np.geomspace(0.1, 200.0, 300)
    lin = solve(f, soil=soil, vehicle=veh, radius=0.178, speed=5.56,
                roughness_params=ref["roughness"], sinkage_band=(0.1, 150.0))
    k_T = veh.tire_stiffness * (1 + 1j * veh.tire_loss_factor)
    H = td._transfer_functions(2 * np.pi * f, veh, k_T, lin.K_soil)
    assert_allclose(H["F"], lin.F / lin.Y, rtol=1e-10)
    assert_allclose(H["w"], lin.Y_soil / lin.Y, rtol=1e-10)
    assert_allclose(H["U"], lin.Y_unsprung / lin.Y, rtol=1e-10)
    assert_allclose(H["S"], lin.Y_sprung / lin.Y, rtol=1e-10)


def test_ifft_passage_psds_match_frequency_domain(ref):
    # 1000 m = 180 s at dt = 4.5 ms; Welch segments of 10 s (35 segments, Hann, 50 %
    # overlap): per-bin relative std ~ 1/sqrt(35) = 0.17; octave bands 0.5-64 Hz hold
    # >= 5 bins, band std <= 8 %; random phase lowers it further. Tolerance 15 %.
    ff = td.ifft_passage(ref, length=1000.0, dx=0.025, seed=2)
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


# --------------------------------------------------------------------------- rational fit


@pytest.mark.parametrize("soil", ["clay", "loam"])
def test_rational_fit_error_below_1e_3(fits, soil):
    fit = fits[soil]
    mat = CLAY if soil == "clay" else LOAM
    from vsoil import halfspace

    f = np.geomspace(0.1, 200.0, 3001)  # independent of the fit grid
    K = 1.0 / halfspace.receptance(f, **mat)
    assert np.max(np.abs(fit(f) - K) / np.abs(K)) <= 1e-3
    assert fit.max_rel_error <= 1e-3 and fit.check_rel_error <= 1e-3
    assert_allclose(fit(0.0).real, fit.static_stiffness, rtol=1e-12)  # static matched
    assert_allclose(fit.static_stiffness, (1 / halfspace.receptance(0.0, **mat)).real, rtol=1e-14)


@pytest.mark.parametrize("soil", ["clay", "loam"])
def test_rational_fit_poles_stable(fits, soil):
    assert np.all(fits[soil].all_poles.real < 0)
    assert fits[soil].e > 0


@pytest.mark.parametrize("soil", ["clay", "loam"])
def test_rational_fit_passive_on_dense_grid(fits, soil):
    fit = fits[soil]
    f = np.geomspace(1e-4, 1e5, 200001)
    K = fit(f)
    assert np.all(K.imag > 0)
    # damping coefficient Im K / omega bounded away from 0 (the e s term dominates far out)
    assert np.min(K.imag / (2 * np.pi * f)) > 0.3 * fit.e
    assert fit.passivity_margin > 0


@pytest.mark.parametrize("soil", ["clay", "loam"])
def test_state_space_response_equals_rational_formula(fits, soil):
    fit = fits[soil]
    f = np.geomspace(0.01, 1000.0, 57)
    assert_allclose(fit.state_space_response(f), fit(f), rtol=1e-12)


def test_vector_fit_recovers_known_rational_function():
    poles = np.array([-5.0 + 40j, -30.0 + 200j])
    res = np.array([3.0 - 1j, 50.0 + 20j])
    s = 1j * np.geomspace(1.0, 1000.0, 300)
    data = 7.0 + 0.01 * s + sum(r / (s - p) + np.conj(r) / (s - np.conj(p)) for p, r in zip(poles, res))
    p_fit, coef, d, e = td.vector_fit(s, data, n_pairs=2)
    assert_allclose(np.sort_complex(p_fit), np.sort_complex(poles), rtol=1e-8)
    assert_allclose([d, e], [7.0, 0.01], rtol=1e-8)


# --------------------------------------------------------------------------- state space passage


def test_linear_state_space_matches_ifft(ref, fits, short_profile):
    # same model both ways: rational half-space, Zener tyre, no eta; the ODE starts in
    # the periodic state. Measured ~1e-5; tolerance 1e-3 of the rms.
    ff = td.ifft_passage(ref, length=0, dx=0, seed=0, profile=short_profile, tire_model="zener",
                         soil_loss_factor=0.0, half_space="rational", fit=fits["clay"])
    ss = td.simulate_passage(ref, length=0, dx=0, seed=0, profile=short_profile, nonlinear=False,
                             fit=fits["clay"])
    for name in ("contact_force", "sprung_displacement", "unsprung_displacement",
                 "sprung_acceleration", "unsprung_acceleration", "soil_displacement", "roughness"):
        a, b = getattr(ff, name), getattr(ss, name)
        assert np.sqrt(np.mean((a - b) ** 2)) <= 1e-3 * np.std(a), name
    assert np.all(ss.sinkage == 0) and np.all(ss.rut_depth == 0)


def test_ratchet_sinkage_non_decreasing_and_rut_positive(ref, fits):
    p = td.roughness_realization(ref, length=4.0, dx=0.05, seed=4)
    nl = td.simulate_passage(ref, length=0, dx=0, seed=0, profile=p, fit=fits["clay"],
                             rule="ratchet")
    tol = 1e-9 * max(1.0, nl.sinkage.max())  # solver interpolation noise
    assert np.all(np.diff(nl.sinkage) >= -tol)
    assert np.all(nl.rut_depth >= -tol) and nl.rut_depth.mean() > 0
    assert nl.sinkage[-1] > 0
    # the dashpot softens the soil: smaller force than the linear state-space model
    lin = td.simulate_passage(ref, length=0, dx=0, seed=0, profile=p, fit=fits["clay"],
                              nonlinear=False)
    assert np.std(nl.contact_force) < np.std(lin.contact_force)
    # rut rule: y_c((x + r)/V) - y_c((x - r)/V)
    t1 = (p.x + 0.178) / 5.56
    assert_allclose(nl.rut_depth[10], np.interp(t1[10], nl.time, nl.sinkage)
                    - np.interp(t1[10] - 2 * 0.178 / 5.56, nl.time, nl.sinkage), atol=1e-4)


def test_symmetric_rule_lets_sinkage_recover(ref, fits):
    p = td.roughness_realization(ref, length=3.0, dx=0.05, seed=4)
    nl = td.simulate_passage(ref, length=0, dx=0, seed=0, profile=p, fit=fits["clay"],
                             rule="symmetric")
    assert np.min(np.diff(nl.sinkage)) < -1e-5
    assert np.min(nl.rut_depth) < 0


def test_loading_rule_implicit_agrees_with_rate_filter_limit(ref, fits):
    p = td.roughness_realization(ref, length=2.0, dx=0.05, seed=4)
    exact = td.simulate_passage(ref, length=0, dx=0, seed=0, profile=p, fit=fits["clay"],
                                rule="loading")
    filt = td.simulate_passage(ref, length=0, dx=0, seed=0, profile=p, fit=fits["clay"],
                               rule="loading", rate_filter=1e-4)
    assert np.all(np.diff(exact.sinkage) >= -1e-9)
    # measured 1-2 % at tau_f = 1e-4 s (the filter error is ~linear in tau_f)
    assert_allclose(filt.rut_depth.mean(), exact.rut_depth.mean(), rtol=0.05)


def test_static_weight_increases_compaction(ref, fits):
    p = td.roughness_realization(ref, length=1.0, dx=0.05, seed=4)
    kw = dict(length=0, dx=0, seed=0, profile=p, fit=fits["clay"], warmup=0.3)
    dyn = td.simulate_passage(ref, **kw)
    stat = td.simulate_passage(ref, include_static_load=True, **kw)
    assert stat.rut_depth.mean() > 3.0 * dyn.rut_depth.mean()


# --------------------------------------------------------------------------- lumped law


def test_compaction_function_series_matches_quadrature():
    m = 0.5
    for x in (0.5, 3.0):
        inner = 2 * np.pi / 3 * np.sinh(x)

        def outer(u, rho):
            g = 1.5 * u / rho**2
            return 2 * np.pi * rho**2 * g ** (1 + m) * np.sinh(x * g)

        # rho = 1/t maps (1, inf) to (0, 1): d rho = dt / t^2
        val = integrate.dblquad(lambda t, u: outer(u, 1 / t) / t**2, 0, 1, 0, 1,
                                epsabs=0, epsrel=1e-11)[0]
        assert_allclose(td.compaction_function(x, m), inner + val, rtol=1e-8)
    law = td.CompactionLaw(**RHEOLOGY, radius=0.178)
    x = np.linspace(0.0, 39.0, 301)[1:]
    assert_allclose(law.H_hat(x), td.compaction_function(x, 0.5), rtol=1e-7)
    assert_allclose(law.H_hat(-x), -law.H_hat(x))


def test_lumped_law_equals_Ceq_at_small_amplitude():
    law = td.CompactionLaw(**RHEOLOGY, radius=0.178)
    omega = 2 * np.pi * np.array([0.5, 5.0, 50.0])
    F0 = 1e-3 * np.pi * 0.178**2 / RHEOLOGY["a"]  # a p = 1e-3
    C = td.harmonic_equivalent_damping(law, F0, omega)
    C_lit = td.phasor_equivalent_damping(F0, omega, **RHEOLOGY, radius=0.178,
                                         time_average="literal")
    assert_allclose(C, C_lit, rtol=1e-6)  # O((a p)^2) correction
    C_ph = td.phasor_equivalent_damping(F0, omega, **RHEOLOGY, radius=0.178)
    from scipy.special import gamma

    ratio = 0.5 * np.cos(np.pi / 4) / (gamma(0.75) / (2 * np.sqrt(np.pi) * gamma(2.25)))
    assert_allclose(C / C_ph, ratio, rtol=1e-6)  # phasor eq 39 vs exact time average: 0.863
    # the ratchet dissipates exactly half
    assert_allclose(td.harmonic_equivalent_damping(law, F0, omega, rule="ratchet"), 2 * C,
                    rtol=1e-12)
    # at m = 0 the two time averages coincide: the lumped law is eq (45) itself
    law0 = td.CompactionLaw(a=1.716e-5, B=1.716e-5, m=0.0, radius=0.178)
    assert_allclose(td.harmonic_equivalent_damping(law0, F0, omega),
                    td.phasor_equivalent_damping(F0, omega, a=1.716e-5, B=1.716e-5, m=0.0,
                                                 radius=0.178), rtol=1e-6)
    assert_allclose(law.geometry_factor * 0.178**2, td.stress_moment(2.5) / np.pi**2.5, rtol=1e-14)


def test_phasor_Ceq_equals_vsoil_nonlinear():
    nl = pytest.importorskip("vsoil.nonlinear")
    F = np.array([100.0, 3000.0])
    omega = np.array([3.0, 300.0])
    assert_allclose(td.phasor_equivalent_damping(F, omega, **RHEOLOGY, radius=0.178),
                    nl.equivalent_damping(F, omega, **RHEOLOGY, radius=0.178), rtol=1e-12)


def test_closure_rate_solves_the_implicit_law():
    rng = np.random.default_rng(0)
    for m in (0.5, 0.3, 0.0):
        for _ in range(200):
            v, c = rng.normal() * 10.0 ** rng.uniform(-4, 1), rng.normal() * 10.0 ** rng.uniform(-3, 1)
            z = td.closure_rate(v, c, m)
            assert_allclose(z + c * abs(z) ** m, v, rtol=1e-9, atol=1e-12)
            if m > 0 and v != 0:
                assert np.sign(z) == np.sign(v)


# --------------------------------------------------------------------------- wayside


def test_wayside_field_matches_direct_sum(ref):
    from vsoil import farfield

    ff = td.ifft_passage(ref, length=20.0, dx=0.05, seed=1)
    gx, gy = np.linspace(0.0, 20.0, 6), np.linspace(1.0, 15.0, 4)
    frames = np.linspace(0.2, 3.4, 5)
    v = td.wayside_field(ff, gx, gy, frames, c_p=300.0, c_s=60.0, rho=1275.51)
    assert v.shape == (5, 4, 6)
    N = ff.time.size
    f = np.fft.rfftfreq(N, ff.dt)[1:-1]
    Fk = (np.fft.rfft(ff.contact_force) * 2 / N)[1:-1]
    for n, iy, ix in [(0, 0, 0), (2, 3, 5), (4, 1, 3)]:
        xv = np.interp(frames[n], ff.time, ff.vehicle_x)
        r = np.hypot(gx[ix] - xv, gy[iy])
        G = farfield.hybrid_point_load(r, f, c_p=300.0, c_s=60.0, rho=1275.51)
        direct = np.sum(2j * np.pi * f * Fk * G * np.exp(2j * np.pi * f * frames[n])).real
        assert_allclose(v[n, iy, ix], direct, rtol=5e-3, atol=1e-3 * np.abs(v).max())


# --------------------------------------------------------------------------- dataset, inputs


def test_passage_dataset_variables_and_units(ref, short_profile):
    from vsoil.io.datasets import PASSAGE_VARIABLES, passage_dataset

    ff = td.ifft_passage(ref, length=0, dx=0, seed=0, profile=short_profile)
    ds = passage_dataset(ff, ref)
    for name, (units, _) in PASSAGE_VARIABLES.items():
        assert ds[name].attrs["units"] == units
        assert ds[name].dims == (("path_x",) if name == "rut_depth" else ("time",))
    assert ds["time"].attrs["units"] == "s" and ds["path_x"].attrs["units"] == "m"
    assert ds["rut_max"].shape == ()


def test_bad_inputs_raise_value_error(ref, short_profile, fits):
    with pytest.raises(ValueError):
        td.roughness_realization(ref, length=-1.0, dx=0.05, seed=1)
    with pytest.raises(ValueError):
        td.roughness_realization(ref, length=10.0, dx=0.0, seed=1)
    with pytest.raises(ValueError):
        td.roughness_realization(ref, length=10.0, dx=0.05, seed=1, method="white")
    with pytest.raises(ValueError):
        td.roughness_realization({"c_sp": 3e-4}, length=10.0, dx=0.05, seed=1)
    with pytest.raises(ValueError):
        td.roughness_realization({"c_sp": 3e-4, "n": 1.6}, length=10.0, dx=0.05, seed=1)  # no radius
    kw = dict(length=0, dx=0, seed=0, profile=short_profile, fit=fits["clay"])
    with pytest.raises(ValueError):
        td.simulate_passage(ref, rule="elastic", **kw)
    with pytest.raises(ValueError):
        td.simulate_passage(ref, rheology={"a": 1e-5, "B": 1e-5, "m": 1.0}, **kw)
    with pytest.raises(ValueError):
        td.simulate_passage(ref, rheology={"a": -1e-5, "B": 1e-5, "m": 0.5}, **kw)
    no_rh = {k: v for k, v in ref.items() if k != "rheology"}
    with pytest.raises(ValueError):
        td.simulate_passage(no_rh, **kw)
    other = copy.deepcopy(no_rh)
    other["vehicle"] = {"model": "rigid_wheel", "unsprung_mass": 400.0}
    with pytest.raises(ValueError):
        td.ifft_passage(other, length=10.0, dx=0.05, seed=1)
    with pytest.raises(ValueError):
        td.fit_half_space(c_p=300.0, c_s=60.0, rho=-1.0, radius=0.178)
    with pytest.raises(ValueError):
        td.zener_tyre(8e5, 1.5, 40.0)
    ff = td.ifft_passage(ref, length=0, dx=0, seed=0, profile=short_profile)
    with pytest.raises(ValueError):
        td.wayside_field(ff, [], [1.0], [0.0], c_p=300.0, c_s=60.0, rho=1275.51)
    with pytest.raises(ValueError):
        td.wayside_field(ff, [0.0], [1.0], [1e3], c_p=300.0, c_s=60.0, rho=1275.51)
