"""Moving machine on layered ground: the wayside field on 100 x 100 receivers, against the homogeneous cost.

A two-axle machine (2 axles x 2 wheels: wheelbase 2.5 m, track 1.8 m) drives at 5 m/s for
10 s (record at 100 Hz) over the three-layer profile of ``benchmarks/bench_layered.py``; each
wheel carries a static 20 kN and a random dynamic force (rms ~2 kN, 1-20 Hz). The field of
``vsoil.ground.moving_load.moving_load_field`` (quasi-static and dynamic parts, displacement and
velocity histories on x in [-50, 50] m, y in [3, 50] m, 100 x 100 receivers, harmonics up to
20 Hz) is timed against the target of 10 s on the machine's 2 cores, then:

1. the same computation on a homogeneous half-space (the top layer's material) -- the ratio
   layered / homogeneous is the cost of the layers (goal <= 5);
2. the code before the speed-up (``tests/_frozen_moving_load.py``, a frozen copy) on the same
   case: its time, the speed-up, and the largest difference of the fields relative to their
   maximum (the new dynamic histories are single precision);
3. the existing half-space field ``vsoil.ground.farfield.moving_sources_field`` (dynamic part
   only, Lamb's Green's function at the contacts' current positions, Doppler shift neglected)
   at the same 1000 frames, for scale;
4. ``moving_load.screening`` (PPV, dominant frequency, DIN 4150-3) of the layered field;
5. accuracy: the layered field at 3 receivers against the same computation with twice the
   grid density (``points_per_wavelength`` 20 instead of 10).

Prints times (best of ``--repeat``), the 1-minute load average before each timing, their
ratios as measured in this run and the errors. Asserts nothing about time. The machine has 2
cores shared with other work: the ratios are the meaningful numbers, and a time is worth as
much as the load average beside it.

    python benchmarks/bench_moving_load.py
    python benchmarks/bench_moving_load.py --repeat 2 --no-old
"""

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

from vsoil.ground import farfield as ff
from vsoil.ground import layered as lay
from vsoil.ground import moving_load as ml

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the repository, for tests/

#: Target for the layered field on 2 cores [s].
TARGET = 10.0

PROFILE = lay.LayeredHalfSpace(thickness=(1.0, 2.0), c_p=(300.0, 450.0, 800.0),
                               c_s=(100.0, 180.0, 350.0), rho=(1600.0, 1800.0, 2000.0),
                               eta=(0.03, 0.02, 0.01))
HOMOGENEOUS = lay.LayeredHalfSpace.homogeneous(c_p=300.0, c_s=100.0, rho=1600.0, eta=0.03)
SPEED = 5.0
FS = 100.0
DURATION = 10.0
F_MAX = 20.0
WHEEL_X = np.array([0.0, 0.0, -2.5, -2.5])
WHEEL_Y = np.array([-0.9, 0.9, -0.9, 0.9])


def _best(fn, repeat):
    """Best wall time of ``repeat`` runs [s], the result, and the 1-minute load average before them."""
    load = os.getloadavg()[0]
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out, load


def _forces(t):
    """Static 20 kN plus band-limited (1-20 Hz) random dynamic forces, one per wheel [N]."""
    rng = np.random.default_rng(20)
    f = np.fft.rfftfreq(t.size, t[1] - t[0])
    spec = rng.standard_normal((WHEEL_X.size, f.size)) + 1j * rng.standard_normal((WHEEL_X.size, f.size))
    spec[:, (f < 1.0) | (f > F_MAX)] = 0.0
    dyn = np.fft.irfft(spec, n=t.size, axis=1)
    dyn *= 2e3 / dyn.std(axis=1, keepdims=True)
    return 20e3 + dyn


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1, help="repeats (best time kept)")
    ap.add_argument("--no-old", action="store_true", help="skip the code before the speed-up")
    args = ap.parse_args()

    t = np.arange(int(DURATION * FS)) / FS
    F = _forces(t)
    gx = np.linspace(-50.0, 50.0, 100)
    gy = np.linspace(3.0, 50.0, 100)
    start = -0.5 * SPEED * DURATION

    def field(profile, x=gx, y=gy, module=ml, **kw):
        return module.moving_load_field(t, F, WHEEL_X, WHEEL_Y, x, y, profile, SPEED, start_x=start,
                                        f_max=F_MAX, **kw)

    t_lay, fld, l_lay = _best(lambda: field(PROFILE), args.repeat)
    t_hom, _, l_hom = _best(lambda: field(HOMOGENEOUS), args.repeat)
    if not args.no_old:
        from tests import _frozen_moving_load as frozen

        t_frz, ref, l_frz = _best(lambda: field(PROFILE, module=frozen), args.repeat)
        errs = {name: np.abs(getattr(fld, name) - getattr(ref, name)).max() / np.abs(getattr(ref, name)).max()
                for name in ("displacement", "velocity", "displacement_quasi_static", "velocity_quasi_static")}
        del ref
    xs = start + SPEED * t
    t_old, _, l_old = _best(lambda: ff.moving_sources_field(
        t, xs[None, :] + WHEEL_X[:, None], WHEEL_Y, F, gx, gy, t, c_p=300.0, c_s=100.0, rho=1600.0,
        r_min=ff.CONTACT_RADIUS, band=(0.5, F_MAX)), args.repeat)
    t_scr, sc, _ = _best(lambda: ml.screening(fld), args.repeat)

    # accuracy: 3 receivers, twice the grid density
    pick_x, pick_y = np.array([-20.0, 0.0, 30.0]), np.array([5.0, 20.0])
    coarse = field(PROFILE, pick_x, pick_y)
    fine = field(PROFILE, pick_x, pick_y, points_per_wavelength=20.0)
    err_u = np.abs(coarse.displacement - fine.displacement).max() / np.abs(fine.displacement).max()
    err_v = np.abs(coarse.velocity - fine.velocity).max() / np.abs(fine.velocity).max()

    print(f"machine: 2 axles x 2 wheels, V = {SPEED} m/s, {DURATION:g} s at {FS:g} Hz, harmonics <= {F_MAX:g} Hz;"
          f" receivers {gx.size} x {gy.size}; {os.cpu_count()} cores")
    print(f"layered field (moving_load_field, 3 layers)      {t_lay:8.2f} s   load {l_lay:4.1f}   "
          f"target {TARGET:g} s: {'met' if t_lay <= TARGET else 'NOT met'} ({t_lay / TARGET:.2f} of it)")
    print(f"homogeneous field (same method, top layer)        {t_hom:8.2f} s   load {l_hom:4.1f}   "
          f"layered / homogeneous = {t_lay / t_hom:.2f} (goal <= 5)")
    if not args.no_old:
        print(f"before the speed-up (tests/_frozen_moving_load)   {t_frz:8.2f} s   load {l_frz:4.1f}   "
              f"speed-up {t_frz / t_lay:.2f}")
        print("  new - old, relative to the maximum: " + ", ".join(f"{k} {v:.1e}" for k, v in errs.items()))
    print(f"farfield.moving_sources_field (half-space, no Doppler, dynamic only) {t_old:8.2f} s   load {l_old:4.1f}   "
          f"layered / this = {t_lay / t_old:.2f}")
    print(f"screening (PPV, f_dom, DIN 4150-3)                {t_scr:8.2f} s")
    print(f"PPV max {sc.ppv.max():.3g} mm/s, min {sc.ppv.min():.3g} mm/s; DIN 4150-3 ratio max "
          f"{sc.ratio.max():.3g}")
    print(f"accuracy (ppw 10 vs 20, 3 x 2 receivers): displacement {err_u:.2e}, velocity {err_v:.2e}")


if __name__ == "__main__":
    main()
