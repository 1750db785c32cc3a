"""Layered half-space speed: contact receptance and a wayside displacement map, against the homogeneous cost.

1. Receptance of the tyre contact (radius 0.178 m) at 2000 frequencies 0.5-100 Hz on a
   three-layer profile with damping (``vsoil.ground.layered.receptance``), against
   ``vsoil.ground.halfspace.receptance`` (fast method) of the top layer's material at the same
   frequencies. Accuracy: the default (octave-grouped paths) against per-frequency
   paths with finer panels at 40 of the frequencies.
2. A wayside map: 200 x 200 receivers x 300 frequencies 1-100 Hz
   (``vsoil.ground.layered.displacement_map``: a 1-D table of distances + interpolation),
   against the same table built with the homogeneous Lamb solution (tabulated once
   in k_S r with ``vsoil.ground.farfield.normalized_point_load`` and splined, as
   ``vsoil.ground.farfield.wayside_field`` does) and the same interpolation.
   Accuracy: the map against ``vsoil.ground.layered.point_load_displacement`` (own path per
   pair) at 60 random receiver-frequency pairs.

Prints times (best of ``--repeat``), their ratios as measured in this run and the
errors. Asserts nothing about time. Target of issue 19: the receptance ratio <= 30
(it was 45 before the flexibility was written out and evaluated in cache-sized
blocks; on a loaded machine both times, and less so their ratio, vary).

    python benchmarks/bench_layered.py
    python benchmarks/bench_layered.py --repeat 1
"""

import argparse
import time

import numpy as np

from vsoil.ground import farfield as ff
from vsoil.ground import halfspace as hs
from vsoil.ground import layered as lay
from vsoil.ground import layered_paths

PROFILE = lay.LayeredHalfSpace(thickness=(1.0, 2.0), c_p=(300.0, 450.0, 800.0),
                               c_s=(100.0, 180.0, 350.0), rho=(1600.0, 1800.0, 2000.0),
                               eta=(0.03, 0.02, 0.01))
RADIUS = 0.178


def _best(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def _homogeneous_map(x, y, f, r_min=0.178, ppw=16.0):
    """The same table-and-interpolate map with the homogeneous Lamb Green's function (top layer).

    Lamb's g(r0) = mu r u_z / P depends on r0 = k_S r only: tabulated once
    (farfield.normalized_point_load) and splined, as farfield.wayside_field does.
    """
    from scipy.interpolate import CubicSpline

    c_p, c_s, rho = PROFILE.c_p[0], PROFILE.c_s[0], PROFILE.rho[0]
    nu = 0.5 * (c_p**2 - 2 * c_s**2) / (c_p**2 - c_s**2)
    R = np.maximum(np.hypot(x[:, None], y[None, :]), r_min)
    dr = 2 * np.pi * c_s / (2 * np.pi * f.max()) / ppw
    rg = r_min + (np.arange(int(np.ceil((R.max() - r_min) / dr)) + 4) - 1) * dr
    rg[0] = max(rg[0], 0.5 * r_min)
    r0 = np.arange(0.0, 2 * np.pi * f.max() * rg[-1] / c_s + 0.2, 0.05)
    spline = CubicSpline(r0, ff.normalized_point_load(r0, nu))
    Q = spline(np.outer(rg, 2 * np.pi * f / c_s)) / (rho * c_s**2)  # r u_z / P
    return lay._interpolate_table(R, rg, Q)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="repeats (best time kept)")
    args = ap.parse_args()

    f = np.linspace(0.5, 100.0, 2000)
    t_lay, alpha = _best(lambda: lay.receptance(f, PROFILE, radius=RADIUS), args.repeat)
    t_hom, _ = _best(lambda: hs.receptance(f, c_p=PROFILE.c_p[0], c_s=PROFILE.c_s[0], rho=PROFILE.rho[0],
                                           radius=RADIUS), args.repeat)
    sub = slice(None, None, 50)
    chunk, wl = layered_paths._CHUNK, layered_paths._W_LIFT
    layered_paths._CHUNK, layered_paths._W_LIFT = 1, 0.5  # per-frequency paths, panels 4 x narrower
    try:
        ref = lay.receptance(f[sub], PROFILE, radius=RADIUS)
    finally:
        layered_paths._CHUNK, layered_paths._W_LIFT = chunk, wl
    err = np.max(np.abs(alpha[sub] / ref - 1))
    print("contact receptance, 2000 frequencies 0.5-100 Hz, three layers with damping")
    print(f"  layered      {t_lay:7.3f} s")
    print(f"  homogeneous  {t_hom:7.3f} s   (halfspace.receptance, fast)")
    print(f"  ratio        {t_lay / t_hom:7.1f}   (target <= 30)")
    print(f"  max |alpha / alpha_ref - 1| over 40 frequencies: {err:.2e}")

    x = np.linspace(-20.0, 20.0, 200)
    y = np.linspace(0.5, 20.0, 200)
    fm = np.linspace(1.0, 100.0, 300)
    t_map, u = _best(lambda: lay.displacement_map(x, y, fm, PROFILE), args.repeat)
    t_hmap, _ = _best(lambda: _homogeneous_map(x, y, fm), args.repeat)
    rng = np.random.default_rng(7)
    ii, jj, kk = rng.integers(0, 200, 60), rng.integers(0, 200, 60), rng.integers(0, 300, 60)
    exact = np.array([lay.point_load_displacement(np.hypot(x[i], y[j]), fm[k], PROFILE)
                      for i, j, k in zip(ii, jj, kk)])
    e = np.abs(u[ii, jj, kk] / exact - 1)
    print("wayside map, 200 x 200 receivers x 300 frequencies 1-100 Hz (distances 0.5-28 m)")
    print(f"  layered      {t_map:7.3f} s")
    print(f"  homogeneous  {t_hmap:7.3f} s   (Lamb table in k_S r, splined; same interpolation)")
    print(f"  ratio        {t_map / t_hmap:7.2f}")
    print(f"  |u_map / u_exact - 1| at 60 random pairs: max {e.max():.2e}, median {np.median(e):.2e}")


if __name__ == "__main__":
    main()
