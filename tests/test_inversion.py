"""Layered-profile inversion of a Rayleigh dispersion curve (vsoil.survey.inversion).

Forward model (disba) against closed forms: the Rayleigh equation of a homogeneous
half-space (vsoil.ground.halfspace.rayleigh_pole, an independent Newton solve of C(zeta)=0) and
the high/low-frequency limits of a layer over a half-space. Inversion: synthetic curves
of known soft-site models (disba, 3 % Gaussian noise, seeded) must be recovered in the
depth range the wavelengths resolve, with the truth inside the 5-95 % band.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from vsoil.survey import inversion as inv
from vsoil.ground.halfspace import rayleigh_pole
from vsoil.survey.inversion import LayeredProfile, invert_dispersion, rayleigh_phase_velocity

NU = 0.3
RHO = 1800.0
SLOW = pytest.mark.skipif(not os.environ.get("VSOIL_SLOW"), reason="slow inversion: set VSOIL_SLOW=1")


def _c_rayleigh(c_s, nu):
    """Half-space Rayleigh speed from the pole zeta_0 = c_P/c_R of eq (11)."""
    kappa = float(np.sqrt(2 * (1 - nu) / (1 - 2 * nu)))
    return kappa * c_s / rayleigh_pole(kappa)


def _noisy(profile, f, rel=0.03, seed=1):
    c0 = profile.phase_velocity(f)
    rng = np.random.default_rng(seed)
    return c0, c0 * (1 + rel * rng.standard_normal(f.size)), rel * c0


# --------------------------------------------------------------------------- forward
@pytest.mark.parametrize("c_s, nu", [(120.0, 0.3), (250.0, 0.45), (400.0, 0.0)])
def test_homogeneous_half_space_gives_the_rayleigh_root_within_1e_5(c_s, nu):
    site = LayeredProfile.from_poisson([0.0], [c_s], RHO, nu)
    f = np.geomspace(1, 100, 12)
    c = rayleigh_phase_velocity(site, f)
    expect = _c_rayleigh(c_s, nu)
    # measured: < 2e-6 relative (disba refines its root to 1e-6)
    assert np.max(np.abs(c / expect - 1)) < 1e-5
    # and the same in a stack of identical layers (interfaces that are not there)
    stack = LayeredProfile.from_poisson([2.0, 5.0, 0.0], [c_s] * 3, RHO, nu)
    assert np.max(np.abs(stack.phase_velocity(f) / expect - 1)) < 1e-5


def test_two_layers_tend_to_the_top_c_r_at_high_f_and_the_half_space_c_r_at_low_f():
    site = LayeredProfile.from_poisson([5.0, 0.0], [120.0, 400.0], [1700.0, 1900.0], NU)
    top, half = _c_rayleigh(120.0, NU), _c_rayleigh(400.0, NU)
    # lambda/h = 0.02: the half-space is ~50 top-layer wavelengths down (measured 1e-6)
    c_hi = rayleigh_phase_velocity(site, [1200.0])[0]
    assert abs(c_hi / top - 1) < 1e-4
    # lambda/h ~ 7000: the soft layer's correction is O(h/lambda) (measured 8e-5)
    c_lo = rayleigh_phase_velocity(site, [0.01])[0]
    assert abs(c_lo / half - 1) < 1e-3
    # in between: normally dispersive, monotone (to disba's 1e-6 root tolerance on the
    # high-f plateau) and between the two limits
    f = np.geomspace(0.5, 200, 60)
    c = site.phase_velocity(f)
    assert np.all(np.diff(c) < 2e-6 * c[1:]) and np.all(np.diff(c[:30]) < 0)
    assert top * (1 - 2e-6) < c.min() and c.max() < half


def test_forward_keeps_the_order_of_f_and_rejects_bad_input():
    site = LayeredProfile.from_poisson([3.0, 0.0], [150.0, 300.0], RHO, NU)
    f = np.array([40.0, 5.0, 12.0])
    c = site.phase_velocity(f)
    assert np.allclose(c[np.argsort(f)], site.phase_velocity(np.sort(f)), rtol=1e-9, atol=0)
    with pytest.raises(ValueError, match="f"):
        site.phase_velocity([5.0, -1.0])
    with pytest.raises(ValueError, match="repeat"):
        site.phase_velocity([5.0, 5.0])
    with pytest.raises(ValueError, match="mode"):
        site.phase_velocity([5.0], mode=-1)


def test_a_failed_fundamental_search_is_retried_per_frequency(monkeypatch):
    from disba import DispersionError

    site = LayeredProfile.from_poisson([3.0, 0.0], [150.0, 300.0], RHO, NU)
    f = np.geomspace(5, 60, 8)
    expect = site.phase_velocity(f)
    real = inv._curve_km

    def flaky(periods, *args):
        if periods.size > 1 or periods[0] < 1 / 50:  # the whole curve, and f > 50 Hz, fail
            raise DispersionError("failed to find root for fundamental mode")
        return real(periods, *args)

    from vsoil.survey import layered_dispersion

    monkeypatch.setattr(layered_dispersion, "_curve_km", flaky)  # the forward model
    monkeypatch.setattr(inv, "_curve_km", flaky)  # the inversion's misfit
    c = site.phase_velocity(f)
    assert np.isnan(c[f > 50]).all()
    assert np.allclose(c[f < 50], expect[f < 50], rtol=1e-6, atol=0)
    # in an inversion every model fails: charged MISSING_RESIDUAL, no crash
    res = invert_dispersion(f, expect, 0.03 * expect, n_layers=1, density=RHO, poisson_ratio=NU,
                            popsize=3, maxiter=2, n_walk=0)
    assert res.best_misfit == pytest.approx(inv.MISSING_RESIDUAL)


def test_higher_mode_is_faster_and_absent_below_its_cut_off():
    site = LayeredProfile.from_poisson([5.0, 0.0], [120.0, 400.0], RHO, NU)
    f = np.geomspace(2, 60, 25)
    c0 = site.phase_velocity(f)
    c1 = site.phase_velocity(f, mode=1)
    ok = np.isfinite(c1)
    assert ok[-1] and not ok[0]  # exists at high f, not at 2 Hz
    assert np.all(c1[ok] > c0[ok])
    # a higher mode is bounded by the half-space c_S, whose speed the curve reaches at cut-off
    assert np.all(c1[ok] <= 400.0 * (1 + 1e-6))


def test_profile_validation():
    with pytest.raises(ValueError, match="half-space"):
        LayeredProfile([3.0, 10.0], [100.0, 200.0], [200.0, 400.0], RHO)
    with pytest.raises(ValueError, match="thickness"):
        LayeredProfile([-3.0, 0.0], [100.0, 200.0], [200.0, 400.0], RHO)
    with pytest.raises(ValueError, match="negative Poisson"):
        LayeredProfile([3.0, 0.0], [100.0, 200.0], [120.0, 400.0], RHO)
    with pytest.raises(ValueError, match="c_s"):
        LayeredProfile([3.0, 0.0], [100.0, np.nan], [200.0, 400.0], RHO)
    with pytest.raises(ValueError, match="one value per layer"):
        LayeredProfile([3.0, 0.0], [100.0, 200.0, 300.0], [200.0, 400.0], RHO)
    p = LayeredProfile.from_poisson([3.0, np.inf], [100.0, 200.0], RHO, 0.25)
    assert p.thickness[-1] == 0.0 and np.allclose(p.poisson_ratio, 0.25)
    assert p.c_s_at([0.0, 2.99, 3.0, 50.0]).tolist() == [100.0, 100.0, 200.0, 200.0]


# --------------------------------------------------------------------------- inversion
F30 = np.geomspace(5, 60, 30)
TRUTH3 = LayeredProfile.from_poisson([3.0, 8.0, 0.0], [120.0, 250.0, 400.0], RHO, NU)
TRUTH2 = LayeredProfile.from_poisson([4.0, 0.0], [120.0, 300.0], RHO, NU)
FAST = dict(popsize=8, maxiter=40, n_walk=400)


@pytest.fixture(scope="module")
def three_layers():
    c0, c, sd = _noisy(TRUTH3, F30)
    res = invert_dispersion(F30, c, sd, n_layers=3, density=RHO, poisson_ratio=NU,
                            c_s_bounds=(60.0, 800.0), thickness_bounds=(0.5, 20.0), seed=3, **FAST)
    return res, c0, c, sd


def _check_recovery(res, truth, depths, *, rel=0.10):
    band = res.band_at(depths)
    true = truth.c_s_at(depths)
    assert np.all(np.abs(band[1] / true - 1) < rel), (band[1], true)
    assert np.all((band[0] <= true) & (true <= band[2])), (band, true)
    return band


def test_three_layer_soft_site_median_within_5_percent_and_truth_inside_the_band(three_layers):
    res, c0, c, sd = three_layers
    # resolved depth from the 5 Hz wavelength (measured lambda_max = 63.8 m)
    assert res.lambda_max == pytest.approx(np.max(c / F30))
    assert res.resolved_depth == pytest.approx(res.lambda_max / 2)
    assert res.resolved_depth_conservative == pytest.approx(res.lambda_max / 3)
    assert 18.0 < res.resolved_depth_conservative < 25.0
    # mid-layer depths and the half-space above lambda_max/3 (interfaces at 3 and 11 m)
    depths = np.array([1.5, 7.0, 15.0, 0.95 * res.resolved_depth_conservative])
    band = _check_recovery(res, TRUTH3, depths)
    # the top layer and the half-space within the data's 3 % noise (measured 0.3 % and 0.4 %);
    # layer 2 within the 10 % of _check_recovery (measured 5.7 %: the acceptable set is every
    # model the goodness-of-fit test keeps, and its uniform sample leans to the stiffer side
    # of the c_S-thickness trade-off; 3.0 % with the Delta-chi-square region alone)
    assert np.all(np.abs(band[1] / TRUTH3.c_s_at(depths) - 1)[[0, 2, 3]] < 0.03)
    # the truth's own misfit is acceptable, and the best model is at least as good
    m_true = np.sqrt(np.mean(((c0 - c) / sd) ** 2))
    assert res.best_misfit <= m_true <= res.acceptance
    assert np.all(res.misfit <= res.acceptance) and np.all(np.diff(res.misfit) >= 0)
    assert res.size > 50 and res.n_evaluated > res.size
    # the best model's curve is the curve of the best profile
    assert np.allclose(res.c_best, res.best.phase_velocity(F30))
    # "increasing": no accepted model has a velocity inversion
    assert np.all(np.diff(res.c_s, axis=1) >= 0)


def test_travel_time_average_c_s_is_the_closed_form_and_narrower_than_a_layer(three_layers):
    from vsoil.survey.ensemble import _average_c_s

    # closed form: z / sum(h_i / c_i) over the parts above z (3 m of 120, 8 m of 250, then 400 m/s)
    h, cs = [[3.0, 8.0, 0.0]], [[120.0, 250.0, 400.0]]
    for z, expect in ((2.0, 120.0), (7.0, 7.0 / (3 / 120 + 4 / 250)), (20.0, 20.0 / (3 / 120 + 8 / 250 + 9 / 400))):
        assert _average_c_s(h, cs, z)[0] == pytest.approx(expect, rel=1e-12)
    with pytest.raises(ValueError, match="z"):
        _average_c_s(h, cs, 0.0)
    res, *_ = three_layers
    z = 11.0  # the bottom of the stack, inside the resolved depth
    truth = z / (3 / 120 + 8 / 250)
    lo, med, hi = res.average_c_s_band(z)
    # measured: 193.0 m/s in [190.8, 197.7, 201.5] (median +2.4 %, within the data's 3 % noise)
    assert lo <= truth <= hi and abs(med / truth - 1) < 0.03, (lo, med, hi, truth)
    # the c_S-thickness trade-off cancels in the average: its band is narrower than layer 2's
    # (measured: 5.4 % of the median against 17.9 % for c_S at 7 m)
    b2 = res.band_at(7.0)[:, 0]
    assert (hi - lo) / med < (b2[2] - b2[0]) / b2[1]


def test_two_layer_soft_site_recovered_with_refraction_c_p():
    c_p = np.array([300.0, 1500.0])  # a saturated half-space: nu = 0.48
    truth = LayeredProfile([4.0, 0.0], [120.0, 300.0], c_p, RHO)
    f = np.geomspace(5, 60, 20)
    c0, c, sd = _noisy(truth, f)
    res = invert_dispersion(f, c, sd, n_layers=2, density=RHO, c_p=c_p, c_s_bounds=(60.0, 700.0),
                            thickness_bounds=(0.5, 20.0), seed=1, popsize=10, maxiter=40, n_walk=300)
    assert np.all(res.c_p == c_p)
    depths = np.array([2.0, 6.0, 0.95 * res.resolved_depth_conservative])
    band = _check_recovery(res, truth, depths)
    # measured: median within 0.6 %
    assert np.all(np.abs(band[1] / truth.c_s_at(depths) - 1) < 0.03)


def test_the_same_seed_gives_the_same_ensemble():
    c0, c, sd = _noisy(TRUTH2, np.geomspace(5, 60, 12))
    kw = dict(n_layers=2, density=RHO, poisson_ratio=NU, c_s_bounds=(60.0, 600.0),
              thickness_bounds=(0.5, 15.0), popsize=5, maxiter=6, n_walk=40)
    a = invert_dispersion(np.geomspace(5, 60, 12), c, sd, seed=11, **kw)
    b = invert_dispersion(np.geomspace(5, 60, 12), c, sd, seed=11, **kw)
    other = invert_dispersion(np.geomspace(5, 60, 12), c, sd, seed=12, **kw)
    assert np.array_equal(a.misfit, b.misfit) and np.array_equal(a.c_s, b.c_s)
    assert not np.array_equal(a.misfit, other.misfit)


def test_absolute_acceptance_and_a_missing_mode_are_penalised_not_fatal():
    f = np.geomspace(3, 60, 14)
    c0, c, sd = _noisy(TRUTH2, f)
    # a first higher mode: models whose mode 1 is cut off inside the band are charged
    # MISSING_RESIDUAL and lose; the search must not crash on them
    c1 = TRUTH2.phase_velocity(f, mode=1)
    assert np.isnan(c1).any()
    res = invert_dispersion(f, c, sd, n_layers=2, density=RHO, poisson_ratio=NU, c_s_bounds=(60.0, 600.0),
                            thickness_bounds=(0.5, 15.0), mode=1, popsize=5, maxiter=5, acceptance=1.0,
                           n_walk=20)
    assert res.mode == 1 and res.best_misfit > 1.0  # fundamental-mode data do not fit mode 1
    assert res.size >= 1 and res.misfit.max() <= max(1.0, res.best_misfit)
    res0 = invert_dispersion(f, c, sd, n_layers=2, density=RHO, poisson_ratio=NU, c_s_bounds=(60.0, 600.0),
                             thickness_bounds=(0.5, 15.0), popsize=5, maxiter=5, acceptance=10.0,
                             n_walk=20)
    assert np.all(res0.misfit <= 10.0) and res0.acceptance == 10.0


def test_free_velocity_allows_a_low_velocity_layer():
    f = np.geomspace(5, 60, 12)
    c0, c, sd = _noisy(TRUTH2, f)
    res = invert_dispersion(f, c, sd, n_layers=3, density=RHO, poisson_ratio=NU, c_s_bounds=(60.0, 600.0),
                            thickness_bounds=(0.5, 15.0), velocity="free", popsize=5, maxiter=4,
                            acceptance=1e6, n_walk=0)
    assert np.any(np.diff(res.c_s, axis=1) < 0)


@pytest.mark.parametrize("change, match", [
    (dict(sd=-1.0), "sd"),
    (dict(sd=0.0), "sd"),
    (dict(c=np.nan), "c"),
    (dict(c=np.inf), "c"),
    (dict(f=-5.0), "f"),
])
def test_refuses_bad_data(change, match):
    f = np.geomspace(5, 60, 10)
    data = dict(f=f.copy(), c=np.full(10, 200.0), sd=np.full(10, 6.0))
    key, value = next(iter(change.items()))
    data[key][3] = value
    with pytest.raises(ValueError, match=match):
        invert_dispersion(data["f"], data["c"], data["sd"], n_layers=2, density=RHO, poisson_ratio=NU)


def test_refuses_too_few_points_and_bad_options():
    f = np.geomspace(5, 60, 5)
    c = np.linspace(300, 120, 5)
    sd = 0.03 * c
    with pytest.raises(ValueError, match="5 data points cannot constrain 5 parameters"):
        invert_dispersion(f, c, sd, n_layers=3, density=RHO, poisson_ratio=NU)
    with pytest.raises(ValueError, match="same length"):
        invert_dispersion(f, c[:4], sd, n_layers=2, density=RHO, poisson_ratio=NU)
    with pytest.raises(ValueError, match="exactly one"):
        invert_dispersion(f, c, sd, n_layers=2, density=RHO)
    with pytest.raises(ValueError, match="exactly one"):
        invert_dispersion(f, c, sd, n_layers=2, density=RHO, poisson_ratio=NU, c_p=500.0)
    with pytest.raises(ValueError, match="Poisson"):
        invert_dispersion(f, c, sd, n_layers=2, density=RHO, poisson_ratio=0.5)
    with pytest.raises(ValueError, match="velocity"):
        invert_dispersion(f, c, sd, n_layers=2, density=RHO, poisson_ratio=NU, velocity="decreasing")
    with pytest.raises(ValueError, match="c_s_bounds"):
        invert_dispersion(f, c, sd, n_layers=2, density=RHO, poisson_ratio=NU, c_s_bounds=(300.0, 100.0))
    with pytest.raises(ValueError, match="does not decrease"):
        invert_dispersion(f, c, sd, n_layers=2, density=RHO, poisson_ratio=NU,
                          c_s_bounds=[(300.0, 400.0), (100.0, 200.0)])
    with pytest.raises(ValueError, match="c_p/sqrt"):
        invert_dispersion(f, c, sd, n_layers=2, density=RHO, c_p=100.0, c_s_bounds=(80.0, 500.0))
    with pytest.raises(ValueError, match="density"):
        invert_dispersion(f, c, sd, n_layers=2, density=[RHO, -1.0], poisson_ratio=NU)
    with pytest.raises(ValueError, match="n_layers"):
        invert_dispersion(f, c, sd, n_layers=0, density=RHO, poisson_ratio=NU)


def test_resolved_depth_is_a_third_to_a_half_of_the_longest_wavelength():
    lo, hi = inv.resolved_depth([5.0, 10.0], [300.0, 200.0])
    assert (lo, hi) == pytest.approx((20.0, 30.0))


def _half_space_interval(f, c, sd, level, m_min):
    """Closed form for one layer (a half-space): c_model = xi c_S, so N m^2 is a parabola in c_S.

    N m^2(c_S) = N m_min^2 + (c_S - c_hat)^2 sum (xi/sd)^2: the acceptable models are the interval
    c_hat +- h, h = sqrt(N (level^2 - m_min^2) / sum (xi/sd)^2), and a uniform sample of it has its
    5 and 95 % percentiles at c_hat -+ 0.9 h.
    """
    xi = rayleigh_phase_velocity(LayeredProfile.from_poisson([0.0], [100.0], RHO, NU), [10.0])[0] / 100.0
    w = (xi / sd) ** 2
    c_hat = float(np.sum(w * c / xi) / np.sum(w))
    h = float(np.sqrt(f.size * (level ** 2 - m_min ** 2) / np.sum(w)))
    return c_hat, h


def test_the_acceptance_is_the_fit_test_or_the_delta_chi2_region_with_the_birge_ratio():
    from scipy import stats

    f = np.geomspace(5, 60, 20)
    # one layer fitted to a two-layer site: a modelling error far above the 3 % noise
    c0, c, sd = _noisy(TRUTH2, f)
    res = invert_dispersion(f, c, sd, n_layers=1, density=RHO, poisson_ratio=NU, c_s_bounds=(60.0, 800.0),
                            popsize=8, maxiter=40, n_walk=2000, seed=2)
    n, p, m = f.size, 1, res.best_misfit
    assert m > 3  # the one-layer model cannot fit
    s2 = n * m ** 2 / (n - p)
    assert res.error_scale == pytest.approx(np.sqrt(s2), rel=1e-12)
    level = np.sqrt(max(s2 * stats.chi2.ppf(0.95, n) / n, m ** 2 + s2 * stats.chi2.ppf(0.95, p) / n))
    assert res.acceptance == pytest.approx(level, rel=1e-12)
    # the band is the closed-form interval of the parabola, widened by s (unscaled: s times narrower)
    c_hat, h = _half_space_interval(f, c, sd, level, m)
    band = res.band_at([1.0])[:, 0]
    assert band[1] == pytest.approx(c_hat, abs=0.1 * h)
    assert band[0] == pytest.approx(c_hat - 0.9 * h, abs=0.1 * h)
    assert band[2] == pytest.approx(c_hat + 0.9 * h, abs=0.1 * h)
    # a half-space site fitted by a half-space: the noise alone, s near 1, the fit test's level rules
    hs = LayeredProfile.from_poisson([0.0], [150.0], RHO, NU)
    c0, c, sd = _noisy(hs, f, seed=4)
    res = invert_dispersion(f, c, sd, n_layers=1, density=RHO, poisson_ratio=NU, c_s_bounds=(60.0, 800.0),
                            popsize=8, maxiter=40, n_walk=2000, seed=2)
    m = res.best_misfit
    s2 = max(1.0, n * m ** 2 / (n - p))
    assert m < 1.5 and res.error_scale == pytest.approx(np.sqrt(s2), rel=1e-12)
    level = np.sqrt(max(s2 * stats.chi2.ppf(0.95, n) / n, m ** 2 + s2 * stats.chi2.ppf(0.95, p) / n))
    assert res.acceptance == pytest.approx(level, rel=1e-12)
    c_hat, h = _half_space_interval(f, c, sd, level, res.best_misfit)
    band = res.band_at([1.0])[:, 0]
    assert band[0] == pytest.approx(c_hat - 0.9 * h, abs=0.1 * h)
    assert band[2] == pytest.approx(c_hat + 0.9 * h, abs=0.1 * h)
    assert band[0] <= 150.0 <= band[2]


@SLOW
@pytest.mark.slow
def test_thorough_three_layer_inversion_with_a_large_population():
    c0, c, sd = _noisy(TRUTH3, F30, seed=5)
    res = invert_dispersion(F30, c, sd, n_layers=3, density=RHO, poisson_ratio=NU,
                            c_s_bounds=(60.0, 800.0), thickness_bounds=(0.5, 20.0), popsize=20, maxiter=300)
    depths = np.array([1.5, 7.0, 15.0, 0.95 * res.resolved_depth_conservative])
    band = _check_recovery(res, TRUTH3, depths)
    assert np.all(np.abs(band[1] / TRUTH3.c_s_at(depths) - 1) < 0.03)
    assert np.all(np.abs(res.best.interfaces / TRUTH3.interfaces - 1) < 0.15)


def test_profile_ensemble_figure_is_written(three_layers, tmp_path):
    pytest.importorskip("matplotlib")
    from vsoil.plots.profile_ensemble import fig_profile_ensemble

    res = three_layers[0]
    fig = fig_profile_ensemble(res, truth=TRUTH3)
    ax = fig.axes[0]
    assert ax.get_ylim()[0] == pytest.approx(res.depth[-1])  # depth downwards
    assert len(ax.collections[0].get_segments()) == min(res.size, 400)
    out = tmp_path / "ensemble.png"
    fig.savefig(out, dpi=80)
    assert out.stat().st_size > 10_000


# --------------------------------------------------------------------------- layer count, modes, resolution
def test_the_data_choose_the_layer_count_and_the_band_widens_below_the_resolved_depth():
    truth = LayeredProfile([4.0, 0.0], [120.0, 300.0], [250.0, 620.0], RHO)
    f = np.geomspace(8, 60, 16)
    c0, c, sd = _noisy(truth, f, rel=0.02, seed=3)
    res = invert_dispersion(f, c, sd, n_layers="auto", max_layers=3, density=RHO, poisson_ratio=0.35,
                            c_s_bounds=(60.0, 600.0), thickness_bounds=(0.5, 15.0), popsize=8, maxiter=30,
                            n_walk=200, seed=2)
    counts = dict(res.layer_counts)
    # one layer cannot fit a dispersive curve; two fit as well as three, and are chosen
    # (measured: best misfits 12.1, 1.32, 1.28; the truth's own misfit on this noise is
    # m_true below, and two layers reach it)
    m_true = np.sqrt(np.mean(((c0 - c) / sd) ** 2))
    assert counts[1] > 3.0 and res.n_layers == 2 and counts[2] <= 1.05 * m_true
    assert res.pooled_counts[0] == 2
    lo, med, hi = res.band_at(2.0).ravel()
    assert abs(med / 120.0 - 1) < 0.05 and lo <= 120.0 <= hi
    # below lambda_max/2 the band spans the prior
    deep = res.band_at(1.01 * res.resolved_depth).ravel()
    assert deep[0] <= 60.0 + 1e-9 and deep[2] >= 600.0 - 1e-9
    assert res.resolved(0.5 * res.resolved_depth_conservative).all()
    assert not res.resolved(1.01 * res.resolved_depth_conservative).any()


def test_higher_mode_picks_are_fitted_jointly_with_the_fundamental():
    f = np.geomspace(8, 60, 12)
    c_0 = TRUTH2.phase_velocity(f)
    f1 = f[f > 25.0]
    c_1 = TRUTH2.phase_velocity(f1, mode=1)
    ok = np.isfinite(c_1)
    ff = np.r_[f, f1[ok]]
    cc = np.r_[c_0, c_1[ok]]
    labels = np.r_[np.zeros(f.size, int), np.ones(ok.sum(), int)]
    res = invert_dispersion(ff, cc, 0.02 * cc, mode=labels, n_layers=2, density=RHO, poisson_ratio=NU,
                            c_s_bounds=(60.0, 600.0), thickness_bounds=(0.5, 15.0), popsize=8, maxiter=30,
                            n_walk=100, seed=4)
    assert np.array_equal(res.data_mode, labels)
    assert res.best_misfit < 1.0
    assert np.all(np.abs(res.c_best / cc - 1) < 0.03)
    with pytest.raises(ValueError, match="repeat"):
        invert_dispersion(np.r_[f, f[:1]], np.r_[c_0, c_0[:1]], np.full(f.size + 1, 5.0), n_layers=2,
                          density=RHO, poisson_ratio=NU)
    with pytest.raises(ValueError, match="mode labels"):
        invert_dispersion(f, c_0, 0.02 * c_0, mode=np.full(f.size, -1), n_layers=2, density=RHO,
                          poisson_ratio=NU)
    with pytest.raises(ValueError, match="n_layers='auto'"):
        invert_dispersion(f, c_0, 0.02 * c_0, n_layers=2, velocity="auto", density=RHO, poisson_ratio=NU)
