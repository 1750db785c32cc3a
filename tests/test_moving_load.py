"""Moving loads on a layered half-space (vsoil.ground.moving_load): limits and second methods.

Each check could fail: the stationary limit against the layered Green's function computed by
its own per-pair wavenumber paths, identical layers against Lamb's solution, the
moving-frame convolution against the frequency-wavenumber integral at the Doppler-shifted
frequencies (an independent method), the quasi-static part against the static settlement,
the Doppler frequencies ahead and behind, the reciprocity of moving loads, the velocity
against the time derivative of the displacement; and the fast path against a frozen copy of the
code before its speed-up (tests/_frozen_moving_load.py), on any number of threads.
"""

import numpy as np
import pytest

from vsoil import assessment
from vsoil.ground import farfield as ff
from vsoil.ground import layered as lay
from vsoil.ground import moving_field
from vsoil.ground import moving_load as ml
from vsoil.ground.soil import rayleigh_speed

#: A soft layer on a stiffer half-space, damped.
LAYERED = lay.LayeredHalfSpace(thickness=(2.0,), c_p=(300.0, 600.0), c_s=(120.0, 250.0),
                               rho=(1700.0, 1900.0), eta=(0.06, 0.06))
#: The same, elastic (the quasi-static part of a hysteretic medium has an O(eta) lag).
ELASTIC = lay.LayeredHalfSpace(thickness=(2.0,), c_p=(300.0, 600.0), c_s=(120.0, 250.0),
                               rho=(1700.0, 1900.0))
#: Two identical layers on the same material: a homogeneous half-space in layered form.
IDENTICAL = lay.LayeredHalfSpace(thickness=(1.0, 3.0), c_p=(300.0,) * 3, c_s=(120.0,) * 3,
                                 rho=(1700.0,) * 3)


def _lamb(r, f):
    """Lamb's point load (farfield, its own contour integral), splined in k_S r (step 0.05)."""
    from scipy.interpolate import CubicSpline

    r, f = np.asarray(r, float), np.asarray(f, float)
    nu = 0.5 * (300.0**2 - 2 * 120.0**2) / (300.0**2 - 120.0**2)
    r0 = np.arange(0.0, 2 * np.pi * f.max() * r.max() / 120.0 + 0.5, 0.05)
    g = CubicSpline(r0, ff.normalized_point_load(r0, nu))
    return g(2 * np.pi * np.outer(r, f) / 120.0) / (1700.0 * 120.0**2 * r[:, None])


def test_slow_harmonic_load_gives_the_stationary_field():
    X = np.array([-30.0, -10.0, 5.0, 20.0])
    Y = np.array([3.0, 12.0])
    u = ml.moving_frame_green(X, Y, 8.0, LAYERED, 1e-4)
    ref = lay.point_load_displacement(np.hypot(X[None, :], Y[:, None]), 8.0, LAYERED)
    err = np.abs(u - ref).max() / np.abs(ref).max()
    assert err <= 1e-4, err


@pytest.mark.parametrize("frequency", [0.0, 6.0])
def test_identical_layers_give_lambs_moving_load_field(frequency):
    X = np.array([-40.0, -12.0, -3.0, 0.0, 4.0, 15.0, 45.0])
    Y = np.array([2.0, 9.0])
    # the same grids for both (the layered profile's are set by its layers' thickness)
    lay_u = ml.moving_frame_green(X, Y, frequency, IDENTICAL, 15.0, duration=4.0, points_per_wavelength=20.0)
    hom = lay.LayeredHalfSpace.homogeneous(c_p=300.0, c_s=120.0, rho=1700.0)
    lamb_u = ml.moving_frame_green(X, Y, frequency, hom, 15.0, duration=4.0, green=_lamb,
                                   points_per_wavelength=20.0)
    err = np.abs(lay_u - lamb_u).max() / np.abs(lamb_u).max()
    assert err <= 1e-4, err


def test_convolution_matches_the_wavenumber_integral_at_doppler_shifted_frequencies():
    damped = lay.LayeredHalfSpace(thickness=(2.0,), c_p=(300.0, 600.0), c_s=(120.0, 250.0),
                                  rho=(1700.0, 1900.0), eta=(0.1, 0.1))
    x, y, uw = ml.moving_frame_green_wavenumber(8.0, damped, 12.0, length=640.0, n=640)
    ix = np.searchsorted(x, [-30.0, -10.0, 10.0, 30.0])
    iy = np.searchsorted(y, [4.0, 12.0])
    uc = ml.moving_frame_green(x[ix], y[iy], 8.0, damped, 12.0, duration=4.0)
    err = np.abs(uc - uw[np.ix_(iy, ix)]).max() / np.abs(uc).max()
    assert err <= 1e-3, err
    # the Doppler effect is in both: against the stationary field they differ by far more
    stat = lay.point_load_displacement(np.hypot(x[ix][None, :], y[iy][:, None]), 8.0, damped)
    assert np.abs(uc - stat).max() / np.abs(uc).max() > 20 * err


def test_static_settlement_is_boussinesq_for_identical_layers_and_matches_low_frequencies():
    r = np.array([0.3, 1.0, 10.0, 60.0])
    nu = 0.5 * (300.0**2 - 2 * 120.0**2) / (300.0**2 - 120.0**2)
    bous = (1 - nu) / (2 * np.pi * 1700.0 * 120.0**2 * r)
    assert np.abs(ml.static_green(r, IDENTICAL) / bous - 1).max() <= 1e-5
    # layered: the real part of G at 0.05, 0.1, 0.15 Hz extrapolated to 0 (near the load,
    # where k r is small)
    r = np.array([0.5, 2.0, 5.0])
    f = np.array([0.05, 0.1, 0.15])
    G = lay.point_load_displacement(r[:, None], f[None, :], ELASTIC)
    g0 = (3 * G[:, 0] - 3 * G[:, 1] + G[:, 2]).real
    assert np.abs(ml.static_green(r, ELASTIC).real / g0 - 1).max() <= 1e-3


def test_quasi_static_part_far_below_c_r_is_the_static_settlement():
    X = np.array([-20.0, -5.0, 0.0, 5.0, 20.0])
    Y = np.array([1.0, 4.0])
    u = ml.moving_frame_green(X, Y, 0.0, ELASTIC, 1.0, duration=4.0)
    ref = ml.static_green(np.hypot(X[None, :], Y[:, None]), ELASTIC).real
    err = np.abs(u.real - ref).max() / np.abs(ref).max()
    assert err <= 1e-3, err
    assert np.abs(u.imag).max() <= 1e-12 * np.abs(u).max()


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_doppler_shift_ahead_and_behind(side):
    # u = e^{i w0 t} ubar(x - V t): a receiver hears w0 - V dphi/dX, phi the phase of ubar;
    # the Rayleigh wave's is f0 / (1 - V/c_R) ahead and f0 / (1 + V/c_R) behind
    v, f0 = 20.0, 10.0
    X = side * np.linspace(60.0, 100.0, 41)
    thick = lay.LayeredHalfSpace(thickness=(4.0, 8.0), c_p=(300.0,) * 3, c_s=(120.0,) * 3, rho=(1700.0,) * 3)
    u = ml.moving_frame_green(X, [2.0], f0, thick, v, r_min=1.0)[0]
    dphi = np.polyfit(X, np.unwrap(np.angle(u)), 1)[0]
    f_obs = f0 - v * dphi / (2 * np.pi)
    c_r = float(rayleigh_speed(300.0, 120.0))
    expected = f0 / (1 - side * v / c_r)
    assert abs(f_obs / expected - 1) <= 0.01, (f_obs, expected)
    # and it is not the unshifted frequency
    assert abs(f_obs / f0 - 1) > 0.1


def _record(n=400, fs=50.0):
    t = np.arange(n) / fs
    F = 15e3 + 2e3 * np.cos(2 * np.pi * 3.0 * t + 0.4) + 1e3 * np.sin(2 * np.pi * 5.5 * t)
    return t, F


def test_reciprocity_of_moving_loads():
    # receiver A with the load passing B at +V = receiver B with the load passing A at -V
    t, F = _record()
    A, B, v, tc = (4.0, 7.0), (-3.0, 1.0), 6.0, 4.0
    kw = dict(f_max=8.0)
    one = ml.moving_load_field(t, F[None], [0.0], [B[1]], [A[0]], [A[1]], ELASTIC, v,
                               start_x=B[0] - v * tc, **kw)
    two = ml.moving_load_field(t, F[None], [0.0], [A[1]], [B[0]], [B[1]], ELASTIC, -v,
                               start_x=A[0] + v * tc, **kw)
    for name in ("displacement", "velocity"):
        a, b = getattr(one, name)[:, 0, 0], getattr(two, name)[:, 0, 0]
        err = np.abs(a - b).max() / np.abs(a).max()
        assert err <= 2e-3, (name, err)


def test_field_is_the_superposition_of_moving_harmonic_loads():
    t, F = _record()
    gx = np.array([-15.0, 0.0, 12.0])
    gy = np.array([2.5, 9.0])
    T = t.size * (t[1] - t[0])
    kw = dict(green_duration=T)  # the same impulse-response window in both
    fld = ml.moving_load_field(t, F[None], [0.0], [0.0], gx, gy, ELASTIC, 5.0, start_x=-10.0, f_max=8.0, **kw)
    for n in (0, 130, 399):
        X = gx - (-10.0 + 5.0 * t[n])
        ref = 15e3 * ml.moving_frame_green(X, gy, 0.0, ELASTIC, 5.0, duration=T, **kw).real
        ref += (2e3 * np.exp(1j * (2 * np.pi * 3.0 * t[n] + 0.4))
                * ml.moving_frame_green(X, gy, 3.0, ELASTIC, 5.0, duration=T, **kw)).real
        ref += (-1e3j * np.exp(2j * np.pi * 5.5 * t[n])
                * ml.moving_frame_green(X, gy, 5.5, ELASTIC, 5.0, duration=T, **kw)).real
        err = np.abs(fld.displacement[n] - ref).max() / np.abs(ref).max()
        assert err <= 1e-3, (n, err)
    qs = fld.displacement_quasi_static[130]
    ref = 15e3 * ml.moving_frame_green(gx - (-10.0 + 5.0 * t[130]), gy, 0.0, ELASTIC, 5.0, duration=T,
                                       **kw).real
    assert np.abs(qs - ref).max() <= 1e-3 * np.abs(ref).max()


def test_velocity_is_the_time_derivative_of_the_displacement():
    t = np.arange(800) / 200.0
    F = 15e3 + 2e3 * np.cos(2 * np.pi * 3.0 * t)
    fld = ml.moving_load_field(t, F[None], [0.0], [0.0], [-8.0, 0.0, 10.0], [3.0], ELASTIC, 5.0,
                               start_x=-10.0, f_max=6.0, points_per_wavelength=20.0)
    d = fld.displacement
    fd = (d[2:] - d[:-2]) * 100.0  # central difference, 1/(2 dt) = 100
    err = np.abs(fld.velocity[1:-1] - fd).max() / np.abs(fd).max()
    assert err <= 5e-3, err


def test_machine_contacts_on_a_grid_and_screening():
    t, F = _record(n=200, fs=40.0)
    Fw = np.vstack([F, 0.9 * F, F[::-1], 0.8 * F])
    wx, wy = [0.0, 0.0, -2.5, -2.5], [-0.9, 0.9, -0.9, 0.9]
    gx, gy = np.linspace(-10.0, 10.0, 5), np.array([4.0, 8.0, 16.0])
    fld = ml.moving_load_field(t, Fw, wx, wy, gx, gy, ELASTIC, 4.0, start_x=-10.0, f_max=8.0)
    # superposition over the contacts
    one = sum(ml.moving_load_field(t, Fw[s:s + 1], [wx[s]], [wy[s]], gx, gy, ELASTIC, 4.0, start_x=-10.0,
                                   f_max=8.0).displacement for s in range(4))
    # (each run has its own grids: agreement to their discretisation, not to round-off)
    assert np.abs(fld.displacement - one).max() <= 1e-3 * np.abs(one).max()
    sc = ml.screening(fld, building_class="residential", kb=True)
    assert np.allclose(sc.ppv, np.abs(fld.velocity).max(axis=0) * 1e3)
    assert np.allclose(sc.guideline, assessment.din4150_3_guideline(sc.dominant_frequency, 2))
    assert np.all(sc.dominant_frequency >= 1.0)
    assert np.array_equal(sc.complies, sc.ppv <= sc.guideline)
    # nearer rows vibrate more
    assert np.all(sc.ppv[0] > sc.ppv[-1])
    kb = assessment.kb_fmax(fld.velocity[:, 1, 2] * 1e3, 40.0)
    assert sc.kb_fmax[1, 2] == pytest.approx(kb)


def test_speed_at_or_above_the_slowest_rayleigh_speed_is_refused():
    c_r = ml.slowest_rayleigh_speed(LAYERED)
    assert c_r == pytest.approx(float(rayleigh_speed(300.0, 120.0)))
    for v in (c_r, -1.01 * c_r):
        with pytest.raises(ValueError, match=r"slowest Rayleigh speed c_R = .* singular"):
            ml.check_speed(v, LAYERED)
    t, F = _record(n=64)
    with pytest.raises(ValueError, match="Mach"):
        ml.moving_load_field(t, F[None], [0.0], [0.0], [0.0], [5.0], LAYERED, 1.2 * c_r)
    with pytest.raises(ValueError, match="singular"):
        ml.moving_frame_green([1.0], [1.0], 5.0, LAYERED, 200.0)
    assert ml.check_speed(0.9 * c_r, LAYERED) == pytest.approx(0.9 * c_r)


def test_bad_inputs_are_refused():
    t, F = _record(n=64)
    with pytest.raises(ValueError, match="contact_force must have shape"):
        ml.moving_load_field(t, F[None], [0.0, 1.0], [0.0, 0.0], [0.0], [5.0], LAYERED, 5.0)
    with pytest.raises(ValueError, match="uniformly spaced"):
        ml.moving_load_field(t ** 1.1, F[None], [0.0], [0.0], [0.0], [5.0], LAYERED, 5.0)
    with pytest.raises(ValueError, match="Nyquist"):
        ml.moving_load_field(t, F[None], [0.0], [0.0], [0.0], [5.0], LAYERED, 5.0, f_max=30.0)
    with pytest.raises(ValueError, match="shorter than the impulse-response window"):
        ml.moving_load_field(t, F[None], [0.0], [0.0], [0.0, 300.0], [5.0], LAYERED, 5.0)
    with pytest.raises(ValueError, match="integer"):
        ml.moving_frame_green([1.0], [1.0], 5.3, LAYERED, 5.0, duration=1.0)
    with pytest.raises(ValueError, match="eta > 0"):
        ml.moving_frame_green_wavenumber(5.0, ELASTIC, 5.0, length=100.0, n=64)
    with pytest.raises(ValueError, match="LayeredHalfSpace"):
        ml.check_speed(5.0, "clay")


def test_fast_path_equals_the_frozen_old_implementation():
    # the speed-up (issue 20) changed no number: against the frozen copy of the code before it
    # (tests/_frozen_moving_load.py), two tracks, four contacts, a receiver on a track, a
    # record of two impulse-response windows
    from tests import _frozen_moving_load as old

    t, F = _record(n=200, fs=40.0)
    Fw = np.vstack([F, 0.9 * F, F[::-1], 0.8 * F])
    wx, wy = [0.0, 0.0, -2.5, -2.5], [-0.9, 0.9, -0.9, 0.9]
    gx, gy = np.linspace(-12.0, 12.0, 7), np.array([-0.9, 0.05, 3.0, 8.0, 16.0])
    kw = dict(start_x=-10.0, f_max=8.0)
    new = ml.moving_load_field(t, Fw, wx, wy, gx, gy, LAYERED, 4.0, **kw)
    ref = old.moving_load_field(t, Fw, wx, wy, gx, gy, LAYERED, 4.0, **kw)
    for name in ("displacement", "velocity", "displacement_quasi_static", "velocity_quasi_static"):
        a, b = getattr(new, name), getattr(ref, name)
        err = np.abs(a - b).max() / np.abs(b).max()
        assert err <= 1e-6, (name, err)


def test_threads_do_not_change_the_field(monkeypatch):
    # the rows are shared out to threads, each writing its own: 1 and 3 threads, same bits
    t, F = _record(n=200, fs=40.0)
    args = (t, np.vstack([F, F[::-1]]), [0.0, -2.0], [-0.9, 0.9], np.linspace(-6.0, 6.0, 4),
            np.array([2.0, 5.0, 9.0, 13.0, 20.0]), ELASTIC, 4.0)
    out = []
    for n in (1, 3):
        monkeypatch.setattr(moving_field, "_workers", lambda n=n: n)
        out.append(ml.moving_load_field(*args, start_x=-10.0, f_max=8.0))
    for name in ("displacement", "velocity"):
        assert np.array_equal(getattr(out[0], name), getattr(out[1], name)), name
