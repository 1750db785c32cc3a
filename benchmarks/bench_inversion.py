"""Inversion wall time and band coverage for a typical soft-site dispersion curve.

A 3-layer site (c_S 120/250/400 m/s over 3 m and 8 m, nu = 0.3), its fundamental
Rayleigh curve at 30 log-spaced frequencies 5-60 Hz (disba) with 3 % Gaussian noise,
inverted with the default settings of :func:`vsoil.survey.inversion.invert_dispersion`. Prints,
per noise seed, the wall time (warm numba cache; the first call of a process also loads
disba's compiled code), the models evaluated and accepted, and whether the true c_S lies
inside the 5-95 % band at mid-layer depths and just above lambda_max/3; then the
coverage over all seeds. Asserts nothing.

    python benchmarks/bench_inversion.py             # 10 noise seeds
    python benchmarks/bench_inversion.py --seeds 3   # quicker
    python benchmarks/bench_inversion.py --stage     # the survey stage of config/sites/layered.yaml
    python benchmarks/bench_inversion.py --corpus    # the per-gather table of the pygrt survey corpus

``--stage`` times :func:`vsoil.study.survey.survey_stage` (five blows read, checked, picked and
inverted; the budget of issue 19 is 60 s on the 2-core machine); ``--corpus`` prints the
table of ``tests/test_survey_corpus.py`` (about 20 min).
"""

import argparse
import time

import numpy as np

from vsoil.survey.inversion import LayeredProfile, invert_dispersion

TRUTH = LayeredProfile.from_poisson([3.0, 8.0, 0.0], [120.0, 250.0, 400.0], 1800.0, 0.3)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10, help="number of noise realisations")
    ap.add_argument("--stage", action="store_true", help="time the survey stage of the layered site")
    ap.add_argument("--corpus", action="store_true", help="print the survey corpus table")
    args = ap.parse_args()
    if args.stage:
        return stage()
    if args.corpus:
        import runpy
        from pathlib import Path

        runpy.run_path(str(Path(__file__).resolve().parents[1] / "tests" / "test_survey_corpus.py"),
                       run_name="__main__")
        return None
    f = np.geomspace(5, 60, 30)
    c0 = TRUTH.phase_velocity(f)
    TRUTH.phase_velocity(f[:3])  # load the compiled code before timing
    inside, times, errs = [], [], []
    for seed in range(1, args.seeds + 1):
        rng = np.random.default_rng(seed)
        c = c0 * (1 + 0.03 * rng.standard_normal(f.size))
        sd = 0.03 * c0
        t0 = time.perf_counter()
        res = invert_dispersion(f, c, sd, n_layers=3, density=1800.0, poisson_ratio=0.3,
                                c_s_bounds=(60.0, 800.0), thickness_bounds=(0.5, 20.0))
        dt = time.perf_counter() - t0
        z = np.array([1.5, 7.0, 15.0, 0.95 * res.resolved_depth_conservative])
        band = res.band_at(z)
        true = TRUTH.c_s_at(z)
        ok = (band[0] <= true) & (true <= band[2])
        m_true = float(np.sqrt(np.mean(((c0 - c) / sd) ** 2)))
        inside.append(ok)
        times.append(dt)
        errs.append(np.abs(band[1] / true - 1))
        print(f"seed {seed:2d}: {dt:5.1f} s, {res.n_evaluated} evaluated, {res.size} accepted, "
              f"best misfit {res.best_misfit:.3f}, truth {m_true:.3f}, level {res.acceptance:.3f}; "
              f"truth in band {ok.astype(int).tolist()}, median error {np.round(errs[-1] * 100, 1).tolist()} %")
    inside = np.array(inside)
    print(f"wall time: median {np.median(times):.1f} s, max {np.max(times):.1f} s")
    print(f"truth inside the 5-95 % band: {inside.mean() * 100:.0f} % of depth points, per depth "
          f"{np.round(inside.mean(axis=0) * 100).astype(int).tolist()} %")
    print(f"median error of the median: max {np.max(errs) * 100:.1f} %")


def stage():
    """Wall time of the layered site's survey stage (records to profile ensemble)."""
    from pathlib import Path

    from vsoil.study.validation import load_study
    from vsoil.study.survey import survey_stage

    site = Path(__file__).resolve().parents[1] / "config" / "sites" / "layered.yaml"
    case = load_study(site)["cases"]["layered_truck"]  # config time picks the curve once (cached disba)
    t0 = time.perf_counter()
    st = survey_stage(case)
    dt = time.perf_counter() - t0
    res = st.result
    print(f"survey stage: {dt:.1f} s wall ({len(st.files)} records, {st.data[0].size} points, mode labels "
          f"{sorted(set(st.modes.tolist()))}, {res.n_layers} layers, {res.n_evaluated} models evaluated)")


if __name__ == "__main__":
    main()
