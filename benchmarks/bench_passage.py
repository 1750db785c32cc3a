"""Benchmark and statistics of the time-domain passages (``docs/timedomain.md``).

Covers :mod:`vsoil.rational`, :mod:`vsoil.passage`, :mod:`vsoil.compaction` and
:func:`vsoil.farfield.wayside_field`.

Prints, for the paper's soft clay (``ref_clay`` with the paper's rheology
a = B = 1.716e-5, m = 1/2, reading R1):

1. rational half-space fit per soil (order, max relative error on 0.1-200 Hz,
   error on an independent 4x denser grid, passivity margin, poles);
2. IFFT passage vs the vsoil.linear PSDs (Welch, octave bands 0.5-50 Hz);
3. linear state space (solve_ivp) vs the IFFT route (same rational soil, Zener tyre);
4. non-linear passages over ``--length`` m: rut statistics per compaction rule, run
   times, and the frequency-domain comparison (vsoil.nonlinear, if present);
5. the static-weight variant on a short path;
6. the wayside field timing (60 x 40 receivers x 200 frames).

Run:  python benchmarks/bench_passage.py [--length 200] [--dx 0.02] [--seed 1]
"""

from __future__ import annotations

import argparse
import copy
import time
from pathlib import Path

import numpy as np
from scipy import signal

from vsoil.compaction import CompactionLaw
from vsoil.farfield import wayside_field
from vsoil.linear import solve
from vsoil.passage import GRAVITY, ifft_passage, rut_statistics, simulate_passage
from vsoil.rational import fit_half_space
from vsoil.study.config import load_study
from vsoil.study.passage import case_profile, passage_inputs
from vsoil.study.stages import characterize_case, linear_solution, nonlinear_solution

ROOT = Path(__file__).resolve().parents[1]
RHEOLOGY = dict(a=1.716e-5, B=1.716e-5, m=0.5)
SOILS = {"clay": dict(c_p=300.0, c_s=60.0, rho=1275.51, radius=0.178),
         "loam": dict(c_p=400.0, c_s=163.0, rho=1760.2, radius=0.178)}


def octave_errors(series, dt, f_fd, psd_fd, lo=0.5, hi=50.0, nperseg=None):
    f, p = signal.welch(series, fs=1.0 / dt, nperseg=nperseg)
    ref = np.interp(f, f_fd, psd_fd)
    edges = lo * 2.0 ** np.arange(0, np.log2(hi / lo) + 1e-9)
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        sel = (f >= a) & (f < b)
        out.append(np.trapezoid(p[sel], f[sel]) / np.trapezoid(ref[sel], f[sel]) - 1.0)
    return np.array(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--length", type=float, default=200.0)
    ap.add_argument("--dx", type=float, default=0.02)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--skip-static", action="store_true")
    args = ap.parse_args()
    case = copy.deepcopy(load_study(ROOT / "config" / "config.yaml")["cases"]["ref_clay"])
    case["rheology"] = dict(RHEOLOGY)
    parts = passage_inputs(case)  # soil, vehicle, radius [m], speed [m/s]

    print("== 1. rational fit of K_hs = 1/alpha_hs, band 0.1-200 Hz")
    fits = {}
    for name, mat in SOILS.items():
        t = time.perf_counter()
        fit = fit_half_space(**mat)
        dt = time.perf_counter() - t
        fits[name] = fit
        fp = np.geomspace(1e-3, 2e4, 20000)
        c_min = float(np.min(fit(fp).imag / (2 * np.pi * fp)))
        print(f"{name}: order {fit.order}, max rel err {fit.max_rel_error:.3e} (check grid "
              f"{fit.check_rel_error:.3e}), passivity margin min ImK/|K| {fit.passivity_margin:.3e} "
              f"on {fit.passivity_band[0]:.0e}-{fit.passivity_band[1]:.0e} Hz, min ImK/omega "
              f"{c_min:.4g} N s/m, e = {fit.e:.4g} N s/m, max Re p {fit.all_poles.real.max():.4g} "
              f"rad/s, K(0)/K_static-1 = {fit(0.0).real / fit.static_stiffness - 1:.1e}, {dt:.2f} s")
        print("   poles [Hz]:", np.array2string(fit.all_poles / (2 * np.pi), precision=2))

    print("== 2. IFFT passage vs vsoil.linear PSDs (Welch, octave bands 0.5-50 Hz)")
    L_ifft = 1000.0
    t = time.perf_counter()
    ff = ifft_passage(case_profile(case, length=L_ifft, dx=args.dx, seed=args.seed), **parts)
    t_ifft = time.perf_counter() - t
    soil = characterize_case(case)
    from vsoil.vehicle import vehicle_from_config

    fgrid = np.geomspace(0.05, 200.0, 3000)
    lin = solve(fgrid, soil=soil, vehicle=vehicle_from_config(case["vehicle"]),
                radius=case["contact_radius"], speed=case["speed"],
                roughness_params=case["roughness"], sinkage_band=case["sinkage_band"])
    w4 = (2 * np.pi * fgrid) ** 4
    pairs = {"contact_force": lin.psd(lin.F), "soil_displacement": lin.psd(lin.Y_soil),
             "sprung_displacement": lin.psd(lin.Y_sprung),
             "unsprung_displacement": lin.psd(lin.Y_unsprung),
             "sprung_acceleration": w4 * lin.psd(lin.Y_sprung),
             "unsprung_acceleration": w4 * lin.psd(lin.Y_unsprung)}
    nper = int(round(10.0 / ff.dt))
    print(f"IFFT route {L_ifft:.0f} m, {ff.time.size} samples: {t_ifft:.2f} s; Welch nperseg = 10 s")
    for k, p in pairs.items():
        e = octave_errors(getattr(ff, k), ff.dt, fgrid, p, nperseg=nper)
        print(f"   {k:24s} max |band error| {np.abs(e).max():.3f}  bands {np.round(e, 3)}")

    print(f"== 3. linear state space (solve_ivp LSODA) vs IFFT, {args.length:.0f} m")
    prof = case_profile(case, length=args.length, dx=args.dx, seed=args.seed)
    fit = fits["clay"]
    ref = ifft_passage(prof, **parts, tire_model="zener", soil_loss_factor=0.0,
                       half_space="rational", fit=fit)
    t = time.perf_counter()
    ss = simulate_passage(prof, **parts, nonlinear=False, fit=fit)
    t_lin = time.perf_counter() - t
    print(f"   run {t_lin:.1f} s, nfev {ss.info['nfev']}")
    for k in ("contact_force", "sprung_displacement", "unsprung_displacement",
              "sprung_acceleration", "unsprung_acceleration", "soil_displacement"):
        a, b = getattr(ref, k), getattr(ss, k)
        print(f"   {k:24s} rms diff / rms = {np.sqrt(np.mean((a - b) ** 2)) / np.std(a):.2e}")
    exact = ifft_passage(prof, **parts, tire_model="zener", soil_loss_factor=0.0,
                         half_space="exact")
    print("   rational vs exact half-space (IFFT): F rms diff / rms = "
          f"{np.sqrt(np.mean((exact.contact_force - ref.contact_force) ** 2)) / np.std(exact.contact_force):.2e}")
    hyst = ifft_passage(prof, **parts, soil_loss_factor=0.0)
    print("   hysteretic vs Zener tyre (IFFT, eta=0): F rms "
          f"{np.std(hyst.contact_force):.1f} vs {np.std(exact.contact_force):.1f} N")

    print(f"== 4. non-linear passages, {args.length:.0f} m, dx {args.dx} m, seed {args.seed}")
    results = {}
    for rule in ("ratchet", "loading", "symmetric"):
        t = time.perf_counter()
        nl = simulate_passage(prof, **parts, rheology=case["rheology"], fit=fit, rule=rule)
        wall = time.perf_counter() - t
        results[rule] = nl
        st = rut_statistics(nl)
        print(f"   {rule:9s} rut mean {st['mean'] * 1e3:.3f} mm, rms {st['rms'] * 1e3:.3f} mm, "
              f"std {st['std'] * 1e3:.3f} mm, max {st['max'] * 1e3:.3f} mm, min {st['min'] * 1e3:.3f} mm; "
              f"final y_c {st['final_sinkage']:.3f} m; F rms {np.std(nl.contact_force):.0f} N "
              f"(linear {np.std(ss.contact_force):.0f} N); sprung acc rms "
              f"{np.std(nl.sprung_acceleration):.3f} m/s2 (linear {np.std(ss.sprung_acceleration):.3f}); "
              f"{wall:.1f} s, nfev {nl.info['nfev']}")
    try:

        for lin_kind in ("statistical", "per_bin"):
            sol = nonlinear_solution(case, linearization=lin_kind)
            print(f"   vsoil.nonlinear ({lin_kind}): F_rms {sol.F_rms:.0f} N, z_rms {sol.z_rms_df * 1e3:.4f} mm"
                  + (f", F_stat {sol.info['F_statistical']:.0f} N" if "F_statistical" in sol.info else ""))
    except Exception as exc:  # the module is written concurrently
        print(f"   vsoil.nonlinear not usable: {exc!r}")

    ls = linear_solution(case)
    print(f"   vsoil.linear (eta = {ls.compaction_ratio / np.pi:.3f}): z_rms {ls.z_rms_df * 1e3:.4f} mm")

    if not args.skip_static:
        print("== 5. static weight included in the dashpot force (4 m path)")
        p4 = case_profile(case, length=4.0, dx=args.dx, seed=args.seed)
        for inc in (False, True):
            t = time.perf_counter()
            r = simulate_passage(p4, **parts, rheology=case["rheology"], fit=fit,
                                 include_static_load=inc, warmup=1.0)
            st = rut_statistics(r)
            print(f"   static={inc}: rut mean {st['mean'] * 1e3:.2f} mm, max {st['max'] * 1e3:.2f} mm, "
                  f"{time.perf_counter() - t:.1f} s")
        law = CompactionLaw(**RHEOLOGY, radius=0.178)
        W = (3600 + 400) * GRAVITY
        Fr = np.std(results["ratchet"].contact_force)
        print(f"   b(W + F_rms)/b(F_rms) = {law.coefficient(W + Fr) / law.coefficient(Fr):.1f}, "
              f"a p_static = {RHEOLOGY['a'] * W / (np.pi * 0.178 ** 2):.2f}")

    print("== 6. wayside field, 60 x 40 receivers x 200 frames")
    nl = results["ratchet"]
    gx = np.linspace(0.0, min(60.0, args.length), 60)
    gy = np.linspace(1.0, 40.0, 40)
    frames = np.linspace(0.0, nl.time[-1], 200)
    for band in (None, (0.5, 80.0)):
        t = time.perf_counter()
        v = wayside_field(nl, gx, gy, frames, c_p=300.0, c_s=60.0, rho=1275.51, band=band)
        print(f"   band {band}: {time.perf_counter() - t:.2f} s, shape {v.shape}, "
              f"max |v| {np.abs(v).max() * 1e3:.3f} mm/s")


if __name__ == "__main__":
    main()
