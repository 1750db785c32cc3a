"""Time-domain machine passage (vsoil.interaction.machine_passage): the one-wheel machine is the quarter car
to round-off; the linear MIMO part against an independent frequency-domain assembly and against
vsoil.vehicle.machine.solve (no ground cross terms); the rear wheel on the front's rut (closed form of the
constant-rate law, Keedwell law with hardening); input checks."""

import copy
import dataclasses

import numpy as np
import pytest
from numpy.testing import assert_allclose

from vsoil.ground.compaction import ConstantRateLaw, proctor_hardening
from vsoil.vehicle.machine import machine_from_axles, machine_from_vehicle, solve
from vsoil.interaction.machine_passage import _patch_weights, simulate_machine_passage, track_of
from vsoil.interaction.passage import GRAVITY, simulate_passage, zener_tyre
from vsoil.ground.rational import fit_half_space
from vsoil.vehicle.roughness import roughness_realization
from vsoil.study.stages import characterize_case
from vsoil.vehicle.quarter_car import vehicle_from_config

RHEOLOGY = dict(a=1.716e-5, B=1.716e-5, m=0.5)
R = 0.178


@pytest.fixture(scope="module")
def ref(paper_study):
    return copy.deepcopy(paper_study["cases"]["ref_clay"])


@pytest.fixture(scope="module")
def soil(ref):
    return characterize_case(ref)


@pytest.fixture(scope="module")
def fit(soil):
    return fit_half_space(c_p=float(soil.c_p), c_s=float(soil.c_s), rho=float(soil.rho), radius=R)


@pytest.fixture(scope="module")
def profile(ref):
    return roughness_realization(ref["roughness"], radius=R, length=8.0, dx=0.05, seed=11)


def two_axle(cells_apart=None, radius=R, track_width=None, **kw):
    """Two identical wheels in line (or four with a track width); the wheelbase a whole number of
    soil cells of 2r/20 when ``cells_apart`` is given."""
    base = 2.5 if cells_apart is None else cells_apart * 2 * radius / 20
    args = dict(body_mass=2000.0, pitch_inertia=1500.0, axle_x=[0.5 * base, -0.5 * base], unsprung_mass=150.0,
                tire_stiffness=3.0e5, tire_loss_factor=0.1, suspension_stiffness=6.0e4,
                suspension_damping=3.0e3, contact_radius=radius)
    if track_width is not None:
        args.update(track_width=track_width, roll_inertia=800.0)
    args.update(kw)
    return machine_from_axles(**args)


def test_patch_weights_are_the_exact_moving_patch_averages():
    ws, we = _patch_weights(0.0, 20.0)  # aligned: the quarter car's trapezoid
    assert_allclose(ws, np.r_[0.5, np.ones(19), 0.5], rtol=0, atol=0)
    assert_allclose(we, np.r_[0.0, np.full(20, 1 / 20)], rtol=0, atol=0)
    for frac, L in ((0.3, 20.0), (0.0, 17.4), (0.71, 9.35)):
        ws, we = _patch_weights(frac, L)
        # a whole step of a patch L long: L cell-steps of compaction; the end overlap is the patch
        assert_allclose(ws.sum(), L, rtol=1e-13)
        assert_allclose(we.sum(), 1.0, rtol=1e-13)
        # against a brute-force average over 20001 instants of the step
        tau = np.linspace(0.0, 1.0, 20001)
        k = np.arange(ws.size)[:, None]
        cov = np.clip(np.minimum(k + 1, frac + tau + L) - np.maximum(k, frac + tau), 0, None)
        assert_allclose(ws, np.trapezoid(cov, tau, axis=1), atol=1e-7)


def test_one_wheel_machine_is_the_quarter_car_to_round_off(ref, soil, fit, profile):
    veh = vehicle_from_config(ref["vehicle"])
    mach = machine_from_vehicle(veh, R)
    W = [veh.total_mass * GRAVITY]
    s = ref["soil"]
    hard = proctor_hardening(dry_unit_weight=s["dry_unit_weight"], max_dry_unit_weight=s["max_dry_unit_weight"],
                             radius=R, m=RHEOLOGY["m"])
    common = dict(soil=soil, speed=ref["speed"], rheology=RHEOLOGY, steps_per_patch=24)
    for kw in (dict(), dict(static_load="included", hardening=True, compactability=hard)):
        qc = simulate_passage(profile, vehicle=veh, radius=R, fit=fit, energy=False, **common, **kw)
        mp = simulate_machine_passage(profile, machine=mach, wheel_loads=W, fits=[fit], **common, **kw)
        assert mp.body_dofs == ("bounce",) and mp.time.size == qc.time.size
        assert qc.rut_depth.mean() > 1e-4  # it compacts
        for a, b in ((qc.rut_depth, mp.rut[0]), (qc.rut_depth, mp.rut_after_wheel[0]),
                     (qc.contact_force, mp.contact_force[0]), (qc.sinkage, mp.sinkage[0]),
                     (qc.gap, mp.gap[0]), (qc.sprung_acceleration, mp.driver_acceleration),
                     (qc.unsprung_displacement, mp.unsprung_displacement[0])):
            assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(a)) + 1e-300
        assert np.array_equal(qc.liftoff, mp.liftoff[0])


def _line_power(x, N):
    return 2 * np.abs(np.fft.rfft(x[:N])[1:]) ** 2 / N**2


def test_linear_passage_equals_the_frequency_domain_per_wheel_and_band(ref, soil, fit):
    """Linear, bilateral: the time-domain force lines equal the independent assembly
    [diag(1/K_hs) + diag(1/k_T) + K_a^-1] F = Y (K_a of vsoil.vehicle.machine) to 1e-8; and the per-band
    force power of vsoil.vehicle.machine.solve(cross="none") on the loss-less soil with a loss-less tyre
    within 1e-4 (the rational fit against Miller-Pursey; measured <= 1e-5)."""
    mach = two_axle()
    V = ref["speed"]
    prof = roughness_realization(ref["roughness"], radius=R, length=20.0, dx=0.02, seed=3)
    res = simulate_machine_passage(prof, machine=mach, soil=soil, speed=V, nonlinear=False, contact="bilateral",
                                   fits=[fit, fit])
    N = prof.height.size
    f = np.arange(1, N // 2 + 1) * V / prof.length
    om = 2 * np.pi * f
    Yk = np.fft.rfft(prof.height)[1:]
    d = mach.positions()[:, 0] - mach.positions()[:, 0].max()
    Y = Yk[None, :] * np.exp(1j * om[None, :] * d[:, None] / V)
    kT = np.array([zener_tyre(w.tire_stiffness, w.tire_loss_factor,
                              np.sqrt(w.tire_stiffness / w.unsprung_mass))["stiffness"](om) for w in mach.wheels])
    C = np.linalg.inv(mach.above_tyre_stiffness(om))
    for w in range(2):
        C[:, w, w] += 1 / kT[w] + 1 / fit(f)
    F = np.linalg.solve(C, Y.T[:, :, None])[:, :, 0].T
    for w in range(2):
        p_td = _line_power(res.contact_force[w], N)
        p_fd = 2 * np.abs(F[w]) ** 2 / N**2
        assert np.sqrt(np.sum((p_td - p_fd) ** 2)) <= 1e-8 * np.sqrt(np.sum(p_fd**2))
    # against vsoil.vehicle.machine.solve: a loss-less tyre (Zener = hysteretic), the loss-less soil, no
    # cross terms; what is left is the rational fit against the Miller-Pursey receptance
    mach0 = two_axle(tire_loss_factor=0.0)
    prof = roughness_realization(ref["roughness"], radius=R, length=20.0, dx=0.02, seed=3)
    res = simulate_machine_passage(prof, machine=mach0, soil=soil, speed=V, nonlinear=False, contact="bilateral",
                                   fits=[fit, fit])
    N = prof.height.size
    f = np.arange(1, N // 2 + 1) * V / prof.length
    lossless = dataclasses.replace(soil, eta=np.zeros_like(np.asarray(soil.eta, float)))
    fgrid = np.geomspace(0.2, 130.0, 1500)
    sol = solve(fgrid, machine=mach0, soil=lossless, speed=V, roughness_params=ref["roughness"],
                sinkage_band=(0.5, 100.0), cross="none")
    p_in = _line_power(prof.height, N)
    edges = [0.5, 1, 2, 4, 8, 16, 32, 64, 128]
    for w in range(2):
        p_td = _line_power(res.contact_force[w], N)
        # the realization's own input lines, times the solve's |H|^2 = S_FF / S_YY
        H2 = np.interp(f, fgrid, sol.S_FF[w] / sol.S_YY)
        for lo, hi in zip(edges[:-1], edges[1:]):
            sel = (f >= lo) & (f < hi)
            ratio = p_td[sel].sum() / (H2[sel] * p_in[sel]).sum()
            assert_allclose(ratio, 1.0, rtol=1e-4, err_msg=f"wheel {w} {lo}-{hi} Hz")


def test_rear_wheel_runs_on_the_front_wheels_rut_constant_rate(ref, soil, fit):
    """ConstantRateLaw q on a flat road (W + F > 0): every wheel settles each point by 2 q r / V,
    so the rut after the front wheel is 2 q r / V and after the rear 4 q r / V; the front wheel's
    sinkage is q r / V, the rear's 3 q r / V (the front's rut plus its own half)."""
    q = 1e-3
    V = ref["speed"]
    prof = roughness_realization(ref["roughness"], radius=R, length=6.0, dx=0.02, seed=1)
    flat = dataclasses.replace(prof, height=np.zeros_like(prof.height))
    mach = two_axle(cells_apart=140)
    res = simulate_machine_passage(flat, machine=mach, soil=soil, speed=V, law=ConstantRateLaw(q), fits=[fit, fit],
                                   contact="bilateral", static_load="included", warmup=1.0, steps_per_patch=20)
    assert res.info["cells_per_patch"] == [20.0, 20.0]
    assert_allclose(res.rut_after_wheel[0], 2 * q * R / V, rtol=1e-8)
    assert_allclose(res.rut_after_wheel[1], 4 * q * R / V, rtol=1e-8)
    assert_allclose(res.rut[0], 4 * q * R / V, rtol=1e-8)
    on_path = (res.wheel_position >= R) & (res.wheel_position <= flat.x[-1] - R)
    assert_allclose(res.sinkage[0][on_path[0]], q * R / V, rtol=1e-8)
    assert_allclose(res.sinkage[1][on_path[1]], 3 * q * R / V, rtol=1e-8)
    # fractional cells: another wheelbase and a bigger rear patch; the rut is still exact
    mach2 = two_axle(radius=[R, 1.3 * R])
    fit13 = fit_half_space(c_p=float(soil.c_p), c_s=float(soil.c_s), rho=float(soil.rho), radius=1.3 * R)
    res2 = simulate_machine_passage(flat, machine=mach2, soil=soil, speed=V, law=ConstantRateLaw(q), contact="bilateral",
                                    fits=[fit, fit13],
                                    static_load="included", warmup=1.0, steps_per_patch=20)
    assert res2.info["cells_per_patch"][1] == pytest.approx(26.0)
    assert_allclose(res2.rut_after_wheel[0], 2 * q * R / V, rtol=1e-8)
    assert_allclose(res2.rut[0], 2 * q * (R + 1.3 * R) / V, rtol=1e-8)


def test_rear_wheel_on_the_front_rut_keedwell_with_hardening(ref, soil, fit, profile):
    """The Keedwell law with the static load and hardening: the rear wheel's sinkage starts from the
    front's rut (never below its patch average, equal to it where the rear patch enters the soil
    the front left), the rut after the machine exceeds the front's, and stays below the
    Proctor-maximum settlement."""
    s = ref["soil"]
    hard = proctor_hardening(dry_unit_weight=s["dry_unit_weight"], max_dry_unit_weight=s["max_dry_unit_weight"],
                             radius=R, m=RHEOLOGY["m"])
    mach = two_axle(cells_apart=140)
    V = ref["speed"]
    res = simulate_machine_passage(profile, machine=mach, soil=soil, speed=V, rheology=RHEOLOGY, fits=[fit, fit],
                                   static_load="included", hardening=True, compactability=hard, steps_per_patch=20)
    front, after = res.rut_after_wheel
    assert front.mean() > 1e-3 and np.all(after >= front - 1e-15)
    assert after.mean() > 1.05 * front.mean()
    assert after.max() < hard.settlement_max and np.array_equal(after, res.rut[0])
    # the rear wheel's sinkage is at least the front's rut averaged over its patch
    x = profile.x
    inside = (res.wheel_position[1] > R) & (res.wheel_position[1] < x[-1] - R)
    pavg = np.array([front[np.abs(x - X) <= R].mean() for X in res.wheel_position[1][inside]])
    assert np.all(res.sinkage[1][inside] >= 0.98 * pavg)
    # the rear's sinkage equals the front's rut under its patch: on the front's rut with the rear's own
    # compaction switched off (a law that never compacts for the rear wheel); fine output grid
    fine = roughness_realization(ref["roughness"], radius=R, length=8.0, dx=0.01, seed=11)
    only_front = simulate_machine_passage(fine, machine=mach, soil=soil, speed=V, fits=[fit, fit],
                                          law=[res_law(R), NoCompaction()], steps_per_patch=20)
    fr = only_front.rut_after_wheel[0]
    X = only_front.wheel_position[1]
    inside = (X > R) & (X < fine.x[-1] - R)
    pavg = np.array([np.interp(np.linspace(c - R, c + R, 401), fine.x, fr).mean() for c in X[inside]])
    assert_allclose(only_front.sinkage[1][inside], pavg, rtol=0.01, atol=1e-3 * fr.max())
    assert np.array_equal(only_front.rut[0], fr)


def res_law(radius):
    from vsoil.ground.compaction import CompactionLaw

    return CompactionLaw(a=RHEOLOGY["a"], B=RHEOLOGY["B"], m=RHEOLOGY["m"], radius=radius)


class NoCompaction:
    """A law that never compacts (b = 0), for a wheel that only rides on the rut."""

    m = 0.5
    a = B = float("nan")

    def coefficient_scalar(self, force):
        return 0.0

    def antiderivative_scalar(self, force):
        return 0.0


def test_two_tracks_keep_their_own_soil_state(ref, soil, fit, profile):
    mach = two_axle(track_width=1.6)
    assert list(track_of(mach)) == [0, 1, 0, 1]
    other = roughness_realization(ref["roughness"], radius=R, length=8.0, dx=0.05, seed=12)
    res = simulate_machine_passage(profile, machine=mach, soil=soil, speed=ref["speed"], rheology=RHEOLOGY,
                                   second_profile=other, steps_per_patch=12, fits=[fit] * 4)
    assert res.rut.shape == (2, profile.x.size) and res.body_dofs == ("bounce", "pitch", "roll")
    assert not np.allclose(res.rut[0], res.rut[1])
    assert np.array_equal(res.rut_after_wheel[2], res.rut[0]) and np.array_equal(res.rut_after_wheel[3], res.rut[1])
    assert np.all(np.isfinite(res.driver_acceleration)) and res.a_w > 0
    same = simulate_machine_passage(profile, machine=mach, soil=soil, speed=ref["speed"], rheology=RHEOLOGY,
                                    steps_per_patch=12, fits=[fit] * 4)
    assert_allclose(same.rut[0], same.rut[1], rtol=1e-9, atol=1e-9 * same.rut.max())  # identical tracks, symmetric machine


def test_bad_inputs_are_refused(ref, soil, fit, profile):
    mach = two_axle()
    kw = dict(machine=mach, soil=soil, speed=ref["speed"], rheology=RHEOLOGY, fits=[fit, fit])
    with pytest.raises(ValueError, match="machine must be a vsoil.vehicle.machine.Machine"):
        simulate_machine_passage(profile, **{**kw, "machine": "tractor"})
    with pytest.raises(ValueError, match="profile must be a vsoil.vehicle.roughness.RoughnessProfile"):
        simulate_machine_passage(profile.height, **kw)
    with pytest.raises(ValueError, match="second_profile is given but every wheel runs on one track"):
        simulate_machine_passage(profile, **kw, second_profile=profile)
    with pytest.raises(ValueError, match="speed"):
        simulate_machine_passage(profile, **{**kw, "speed": 0.0})
    with pytest.raises(ValueError, match="rule must be one of"):
        simulate_machine_passage(profile, **kw, rule="sometimes")
    with pytest.raises(ValueError, match="hardening needs the soil's compactability"):
        simulate_machine_passage(profile, **kw, hardening=True)
    with pytest.raises(ValueError, match="wheel_loads must be 2 finite loads"):
        simulate_machine_passage(profile, **kw, wheel_loads=[1e4, -1.0])
    with pytest.raises(ValueError, match="fits must hold one rational half-space per wheel"):
        simulate_machine_passage(profile, **{**kw, "fits": [None]})
    with pytest.raises(ValueError, match="input_gain must be finite gains"):
        simulate_machine_passage(profile, **kw, input_gain=np.ones(3))
    with pytest.raises(ValueError, match="steps_per_patch must be >= 2"):
        simulate_machine_passage(profile, **kw, steps_per_patch=1)
    with pytest.raises(ValueError, match="warmup must be >= r_front/V"):
        simulate_machine_passage(profile, **kw, warmup=0.0)
    with pytest.raises(ValueError, match="rheology"):
        simulate_machine_passage(profile, **{**kw, "rheology": None})
    with pytest.raises(ValueError, match="finite suspension_stiffness"):
        simulate_machine_passage(profile, **{**kw, "machine": two_axle(suspension_stiffness=np.inf)})
    with pytest.raises(ValueError, match="unsprung_mass > 0"):
        simulate_machine_passage(profile, **{**kw, "machine": two_axle(unsprung_mass=0.0)})


def test_machine_case_stage_dataset_and_rut_after_machine():
    """config/sites/two_axle.yaml through the study layer: a short passage of the tractor, its dataset
    (CF units on every variable) and the rut summary; the second track is the isotropic mix."""
    from pathlib import Path

    from vsoil.io.datasets import machine_passage_dataset
    from vsoil.study.validation import load_study
    from vsoil.study.machine_passage import machine_passage_inputs, rut_after_machine

    study = load_study(Path(__file__).resolve().parents[1] / "config" / "sites" / "two_axle.yaml")
    case = copy.deepcopy(study["cases"]["tractor"])
    case["passage"]["steps_per_patch"] = 8
    kw = machine_passage_inputs(case, length=12.0)
    assert kw["second_profile"] is not None and not np.allclose(kw["second_profile"].height, kw["profile"].height)
    assert kw["hardening"] and len(kw["compactability"]) == 4
    gain = kw["input_gain"]
    # the bigger rear patch filters the short waves more (eq 35); the long ones pass
    assert np.all(gain[:2] == 1.0) and np.all(gain[2:] <= 1.0) and np.all(gain[2:, -1] < 0.5)
    out = rut_after_machine(case, length=12.0)
    res = out["result"]
    assert res.info["wheel_names"] == ["front_left", "front_right", "rear_left", "rear_right"]
    assert out["mean"] == pytest.approx(res.rut.mean()) and out["max"] >= max(out["mean_per_track"])
    assert out["mean"] > out["mean_after_first_axle"] > 0
    ds = machine_passage_dataset(res, case)
    for name, var in ds.data_vars.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name
        assert np.all(np.isfinite(var.values)), name
    assert ds["rut"].shape == (2, res.path_x.size) and ds.attrs["ground_cross_coupling"] == "none"
    # the bound c_max of each wheel (eq 1) and the validity of the rut it leaves, and the figure that draws them
    valid = res.info["validity"]
    cmax = [c.settlement_max for c in kw["compactability"]]
    assert valid["closure"] == "hardening" and valid["settlement_max_m"] == pytest.approx(cmax)
    assert valid["wheels_outside_validity"] == [] and res.rut_after_wheel.max() <= max(cmax)
    from vsoil.plots.machine_passage import machine_passage_figure

    fig = machine_passage_figure(ds)
    rut_axes = fig.axes[:2]
    for ax in rut_axes:
        assert ax.yaxis_inverted() and "[mm]" in ax.get_ylabel()
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert any("c_max" in t for t in labels)


def test_transfer_by_block_elimination_is_the_dense_solve():
    """_MachineSystem.transfer eliminates the wheels' blocks (coupled only through the body) and solves the
    body's Schur complement: the same (i omega I - A)^-1 B as the dense solve, here on layered fits of
    high order (a soft layer over stiffer ground, 4 wheels with roll)."""
    from vsoil.ground import layered
    from vsoil.ground.rational import fit_layered
    from vsoil.interaction.machine_passage import _MachineSystem

    prof = layered.LayeredHalfSpace(thickness=(1.5,), c_p=(300.0, 750.0), c_s=(60.0, 150.0), rho=(1560.0, 1560.0))
    machine = two_axle(track_width=1.8)
    fits = [fit_layered(prof, radius=R)] * machine.n_wheels
    sysm = _MachineSystem(machine, fits)
    assert sysm.n > 40 and sysm.nb == 3
    omega = 2 * np.pi * np.concatenate([[0.0], np.geomspace(0.05, 300.0, 40)])
    Hz, HF = sysm.transfer(omega)
    P = 1j * omega[:, None, None] * np.eye(sysm.n)[None] - sysm.A[None]
    dense = np.linalg.solve(P, sysm.B[None] + 0j)

    def backward_error(X):  # normwise, per frequency
        return np.abs(P @ X - sysm.B[None]).max(axis=(1, 2)) / (np.abs(P).max(axis=(1, 2)) * np.abs(X).max(axis=(1, 2)))

    # both backward stable (measured 3.6e-24 and 3.3e-24); P is ill-conditioned at the fits' fast
    # poles (cond ~1e17 near 144 Hz), so the two agree to cond x eps there: measured <= 1.1e-9 (121 lines)
    assert backward_error(Hz).max() < 1e-15 and backward_error(dense).max() < 1e-15
    scale = np.abs(dense).max(axis=(1, 2))[:, None, None]
    assert np.max(np.abs(Hz - dense) / scale) < 1e-7
    HF_dense = np.einsum("wi,kij->kwj", sysm.CF, dense) + np.diag(sysm.DF)[None]
    np.testing.assert_allclose(HF, HF_dense, rtol=1e-7, atol=1e-7 * np.abs(HF_dense).max())
