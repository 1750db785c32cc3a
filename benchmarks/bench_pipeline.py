"""Wall time of the full paper reproduction, `snakemake -j2`, clean and up to date.

For each tree (this one and, with ``--baseline DIR``, another checkout of vsoil), runs the
paper config into a fresh temporary directory (nothing cached: clean), then `snakemake -j2`
again on the finished directory (no-op: nothing to do). Repeats that ``--repeat`` times,
the trees back to back in every round so that both see the same machine load, and prints
min and median of each, the ratio baseline/this tree, the CPU time the runs used (user +
system of snakemake and its jobs: less sensitive than wall time to other load on the
machine), the job count and, from the last clean run, where the time went (job wall time
per rule); then the same numbers against the reference points below (the 45-job workflow's
measurement and the one before the Proctor driver) and the floor of a no-op run, the start-up of
`snakemake --version` alone. Asserts nothing.

Per rule, from the last clean run of each tree, it also prints where the CPU went: every Python
process of the run (the scheduler and each job) is started with a small ``sitecustomize`` probe
on ``PYTHONPATH`` that times the imports (the outermost ``import`` statements, CPU and wall) and
writes, at exit, the process's CPU (user + system, ``getrusage``) with the job's rule. A job's
*kernel* seconds are its CPU less its imports (the computation, its I/O and the figure drawing:
the part a single process running every job would still pay). The totals give the two overhead
ratios of the issue (target: both <= 1.3), against the same work run in one Python process, i.e.
the kernels + the imports of the costliest job paid once:

* jobs / one process: the CPU of the jobs (their interpreters, imports and kernels);
* (jobs + snakemake) / one process: with the scheduler's own CPU (its imports, the config
  validation, the DAG, the jobs' metadata) added.

A third line imports every module any job had loaded in one fresh process and gives both ratios
with that instead of the costliest job's imports (a single process would pay each import once,
but for all of them; measured after the run, so under the load of that moment, not the run's).

    python benchmarks/bench_pipeline.py                          # this tree
    python benchmarks/bench_pipeline.py --baseline /work/baseline --repeat 3
    python benchmarks/bench_pipeline.py --repeat 1 --noops 1     # one round: the per-rule profile

Each tree runs with PYTHONPATH set to it, so its own vsoil is imported. Timings on a shared
or busy machine are noisy: compare trees only within one invocation.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: Reference points, measured on this 2-core machine (wall s, with the 1-min load average):
#: the 45-job workflow, before the passage, multi-pass and soil-test physics, and the 30-job
#: one before the Proctor blow's own step loop (commit fdb01e0, 2026-12-18).
REFERENCES = {
    "45 jobs": {"clean": 106.0, "noop": 6.0, "jobs": 45, "load": None},
    "fdb01e0": {"clean": 446.7, "noop": 2.8, "jobs": 30, "load": "0.7 -> 5.5"},
}


#: The probe: a ``sitecustomize`` module put first on PYTHONPATH of every process of a run.
#: Imports are timed at the outermost level only (nested imports are inside that time); the
#: record is written at exit as JSON into $VSOIL_PROBE_DIR, one file per process.
PROBE = r'''
import atexit, builtins, json, os, resource, sys, time

_t0 = time.perf_counter()
_orig_import = builtins.__import__
_depth = 0
_imp = [0.0, 0.0]  # CPU, wall


def _timed_import(*args, **kwargs):
    global _depth
    if _depth:
        return _orig_import(*args, **kwargs)
    _depth = 1
    c0, w0 = time.process_time(), time.perf_counter()
    try:
        return _orig_import(*args, **kwargs)
    finally:
        _imp[0] += time.process_time() - c0
        _imp[1] += time.perf_counter() - w0
        _depth = 0


builtins.__import__ = _timed_import


def _record():
    sm = getattr(sys.modules.get("__main__"), "snakemake", None)
    rule = getattr(sm, "rule", None)
    if rule is None:
        rule = "(snakemake)" if any("snakemake" in a for a in sys.argv[:2]) else "(other)"
    ru = resource.getrusage(resource.RUSAGE_SELF)
    rc = resource.getrusage(resource.RUSAGE_CHILDREN)
    rec = {"rule": rule, "argv": sys.argv[:3], "wall": time.perf_counter() - _t0,
           "cpu": ru.ru_utime + ru.ru_stime, "children_cpu": rc.ru_utime + rc.ru_stime,
           "import_cpu": _imp[0], "import_wall": _imp[1], "modules": sorted(sys.modules),
           "wildcards": dict(getattr(sm, "wildcards", {}) or {}) if sm is not None else {}}
    try:
        with open(os.path.join(os.environ["VSOIL_PROBE_DIR"], f"{os.getpid()}.json"), "w") as f:
            json.dump(rec, f)
    except (KeyError, OSError, TypeError, ValueError):
        pass


if os.environ.get("VSOIL_PROBE_DIR"):
    atexit.register(_record)
'''


def snakemake_exe():
    """The snakemake next to this Python (no shell shim in between), else the one on PATH."""
    here = Path(sys.executable).with_name("snakemake")
    return str(here) if here.is_file() else shutil.which("snakemake")


def _cpu_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(tree, workdir, *extra, probe=None):
    """One `snakemake -j2` of the paper config of ``tree`` in ``workdir``: (wall s, CPU s, stdout+stderr).
    With ``probe`` (a folder), every Python process of the run writes its record there."""
    cmd = [snakemake_exe(), "-j2", "--snakefile", str(tree / "Snakefile"), "--directory", str(workdir),
           "--configfile", str(tree / "config" / "config.yaml"), *extra]
    env = dict(os.environ, PYTHONPATH=str(tree), MPLBACKEND="Agg")
    if probe is not None:
        probe = Path(probe)
        (probe / "site").mkdir(parents=True, exist_ok=True)
        (probe / "records").mkdir(exist_ok=True)
        (probe / "site" / "sitecustomize.py").write_text(PROBE)
        env["PYTHONPATH"] = f"{probe / 'site'}{os.pathsep}{tree}"
        env["VSOIL_PROBE_DIR"] = str(probe / "records")
    cpu0, t0 = _cpu_children(), time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall, cpu = time.perf_counter() - t0, _cpu_children() - cpu0
    if proc.returncode:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{proc.stderr[-4000:]}")
    return wall, cpu, proc.stdout + proc.stderr


def startup_floor(repeat=3):
    """(wall, CPU) seconds of `snakemake --version`, the smallest of ``repeat`` runs: the
    interpreter and Snakemake's own imports, the part of a no-op run no Snakefile can remove."""
    walls, cpus = [], []
    for _ in range(repeat):
        c0, t0 = _cpu_children(), time.perf_counter()
        subprocess.run([snakemake_exe(), "--version"], capture_output=True, check=True)
        walls.append(time.perf_counter() - t0)
        cpus.append(_cpu_children() - c0)
    return min(walls), min(cpus)


def job_count(tree):
    """Jobs of a clean run, from a dry run's job stats."""
    with tempfile.TemporaryDirectory() as tmp:
        _, _, out = run(tree, tmp, "-n")
    m = re.search(r"^total\s+(\d+)", out, re.M)
    return int(m.group(1)) if m else None


def rule_times(workdir):
    """{rule: (jobs, summed job wall time [s])} of a finished run, from Snakemake's metadata."""
    jobs = {}  # one record per output file; a job's outputs share its hash and end time
    for f in (Path(workdir) / ".snakemake" / "metadata").iterdir():
        try:
            m = json.loads(f.read_text())
            key = (m["rule"], m["job_hash"], m["endtime"])
            jobs[key] = min(jobs.get(key, m["starttime"]), m["starttime"])
        except (OSError, ValueError, KeyError):
            continue
    out = defaultdict(lambda: [0, 0.0])
    for (rule, _, end), start in jobs.items():
        out[rule][0] += 1
        out[rule][1] += end - start
    return dict(out)


def rule_profile(probe):
    """{rule: dict(jobs, cpu, import_cpu, kernel)} of a probed run, from the records in ``probe``.
    The scheduler's own CPU is under "(snakemake)" (its children, the jobs, are counted apart)."""
    out = defaultdict(lambda: {"jobs": 0, "cpu": 0.0, "import_cpu": 0.0, "kernel": 0.0, "max_import": 0.0,
                               "modules": set()})
    for f in sorted((Path(probe) / "records").glob("*.json")):
        try:
            rec = json.loads(f.read_text())
        except (OSError, ValueError):
            continue
        r = out[rec["rule"]]
        r["jobs"] += 1
        r["cpu"] += rec["cpu"]
        r["import_cpu"] += rec["import_cpu"]
        r["kernel"] += max(0.0, rec["cpu"] - rec["import_cpu"])
        r["max_import"] = max(r["max_import"], rec["import_cpu"])
        r["modules"].update(rec.get("modules", ()))
    return dict(out)


#: Imports every module named on stdin (one a line) in this one process and prints the CPU they took.
UNION_IMPORTS = r"""
import sys, time
names = [n for n in sys.stdin.read().split() if n not in sys.modules]
t0 = time.process_time()
for name in names:
    try:
        __import__(name)
    except BaseException:
        pass
print(time.process_time() - t0)
"""


def union_import_cpu(tree, modules, repeat=3):
    """CPU seconds [s] one fresh Python process takes to import ``modules`` (every module any job
    of a run had loaded, in name order), with PYTHONPATH set to ``tree``: the imports a single
    process running every job would pay once. The smallest of ``repeat`` runs."""
    names = "\n".join(m for m in sorted(modules) if m not in ("__main__", "__mp_main__", "sitecustomize"))
    env = dict(os.environ, PYTHONPATH=str(tree), MPLBACKEND="Agg")
    times = []
    for _ in range(repeat):
        proc = subprocess.run([sys.executable, "-c", UNION_IMPORTS], input=names, capture_output=True, text=True,
                              env=env, timeout=300)
        try:
            times.append(float(proc.stdout.strip().splitlines()[-1]))
        except (IndexError, ValueError):
            continue
    return min(times) if times else float("nan")


def print_profile(profiles, trees):
    """The per-rule table of CPU, imports and kernels, and the totals with both overhead ratios."""
    names = list(profiles)
    rules = sorted({r for p in profiles.values() for r in p}, key=lambda r: (r.startswith("("), -max(
        p.get(r, {}).get("cpu", 0.0) for p in profiles.values())))
    print("CPU per rule (last clean run; s of CPU summed over the rule's jobs: total = imports + kernel):")
    head = f"  {'rule':20}" + "".join(f"{n + ': jobs  CPU  import  kernel':>40}" for n in names)
    print(head)
    for rule in rules:
        cells = []
        for n in names:
            r = profiles[n].get(rule)
            cells.append(f"{r['jobs']:4d} {r['cpu']:8.1f} {r['import_cpu']:7.1f} {r['kernel']:7.1f}"
                         if r else f"{'-':>29}")
        print(f"  {rule:20}" + "".join(f"{c:>40}" for c in cells))
    for n in names:
        jobs = {k: v for k, v in profiles[n].items() if not k.startswith("(")}
        sched = profiles[n].get("(snakemake)", {}).get("cpu", 0.0)
        cpu = sum(v["cpu"] for v in jobs.values())
        imp = sum(v["import_cpu"] for v in jobs.values())
        kernel = sum(v["kernel"] for v in jobs.values())
        once = kernel + max((v["max_import"] for v in jobs.values()), default=0.0)
        print(f"  {n}: {sum(v['jobs'] for v in jobs.values())} jobs, CPU of the jobs {cpu:.1f} s "
              f"(imports {imp:.1f} s, kernels {kernel:.1f} s); snakemake itself {sched:.1f} s")
        print(f"  {'':{len(n)}}  one process (kernels + the largest job's imports once): {once:.1f} s")
        print(f"  {'':{len(n)}}  overhead ratios: jobs / one process {cpu / once if once else float('nan'):.2f}; "
              f"(jobs + snakemake) / one process {(cpu + sched) / once if once else float('nan'):.2f}")
        union = set().union(*(v["modules"] for v in jobs.values())) if jobs else set()
        if union:
            u = union_import_cpu(trees[n], union)
            print(f"  {'':{len(n)}}  (every module the jobs loaded, {len(union)}, imported in one fresh process: "
                  f"{u:.1f} s of CPU now, against the largest job's {max(v['max_import'] for v in jobs.values()):.1f} s "
                  f"in the run: with it, one process {kernel + u:.1f} s, ratios {cpu / (kernel + u):.2f} and "
                  f"{(cpu + sched) / (kernel + u):.2f})")


def result_values(workdir):
    """{dataset: {variable: float64 array or raw values}} of every netCDF of a finished run, and
    the claims table's text: what the trees' results are compared on."""
    import netCDF4
    import numpy as np

    values = {}
    for nc in sorted(Path(workdir, "results").rglob("*.nc")):
        with netCDF4.Dataset(nc) as ds:
            ds.set_auto_mask(False)
            values[nc.relative_to(workdir).as_posix()] = {
                name: np.array(var[:]) for name, var in ds.variables.items()}
    for name in ("claims.md", "claims.csv"):
        for path in Path(workdir, "reports").rglob(name):
            values[path.relative_to(workdir).as_posix()] = path.read_text()
    return values


def compare_results(a, b, rtol=1e-9):
    """Lines naming what differs between two :func:`result_values`: the largest relative
    difference of each variable that is not bit-equal, flagged when above ``rtol``."""
    import numpy as np

    lines, worst = [], 0.0
    for key in sorted(set(a) | set(b)):
        if key not in a or key not in b:
            lines.append(f"  {key}: only in {'the baseline' if key in a else 'this tree'}")
            continue
        if isinstance(a[key], str):
            if a[key] != b[key]:
                lines.append(f"  {key}: text differs")
            continue
        for var in sorted(set(a[key]) | set(b[key])):
            x, y = a[key].get(var), b[key].get(var)
            if x is None or y is None or x.shape != y.shape or x.dtype != y.dtype:
                lines.append(f"  {key}: {var} differs in presence, shape or type")
            elif x.dtype.kind in "fc":
                if not np.array_equal(x, y, equal_nan=True):
                    scale = np.maximum(np.abs(x), np.abs(y))
                    with np.errstate(invalid="ignore", divide="ignore"):
                        rel = np.where(scale > 0, np.abs(x - y) / scale, 0.0)
                    r = float(np.nanmax(rel))
                    worst = max(worst, r)
                    lines.append(f"  {key}: {var} max relative difference {r:.1e}"
                                 + ("  ABOVE the tolerance" if r > rtol else ""))
            elif not np.array_equal(x, y):
                lines.append(f"  {key}: {var} differs")
    return lines, worst


def outputs(workdir):
    return (len(list(Path(workdir, "results").rglob("*.nc"))), len(list(Path(workdir, "reports").rglob("*.png"))))


def reference_differences(workdir):
    """What differs between a finished run and the reproduction digest of the tree under test."""
    sys.path.insert(0, str(ROOT))
    try:
        from tests.reproduction_digest import differences, digest
    finally:
        sys.path.pop(0)
    ref = json.loads((ROOT / "tests" / "data" / "paper_reproduction.json").read_text())
    study = Path(workdir, "results").iterdir().__next__().name
    return differences(digest(Path(workdir, "results", study), Path(workdir, "reports", study)), ref)


def stats(values):
    return f"min {min(values):6.1f} s, median {statistics.median(values):6.1f} s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", type=Path, help="another vsoil checkout to time against this one")
    ap.add_argument("--repeat", type=int, default=1, help="clean runs per tree (default 1)")
    ap.add_argument("--noops", type=int, default=2, help="no-op runs after each clean run (default 2)")
    args = ap.parse_args()
    trees = {"this tree": ROOT}
    if args.baseline is not None:
        trees = {"baseline": args.baseline.resolve(), "this tree": ROOT}
    print(f"snakemake: {snakemake_exe()}; {os.cpu_count()} CPUs; load average {os.getloadavg()[0]:.1f} at start")
    for name, tree in trees.items():
        print(f"  {name}: {tree}, {job_count(tree)} jobs in a clean run")
    clean, clean_cpu, noop, noop_cpu, last = ({n: [] for n in trees} for _ in range(5))
    profiles, values, digests = {}, {}, {}
    for i in range(args.repeat):
        for name, tree in trees.items():
            with tempfile.TemporaryDirectory() as tmp, tempfile.TemporaryDirectory() as probe:
                wall, cpu, _ = run(tree, tmp, "--quiet", "all", probe=probe)
                profiles[name] = rule_profile(probe)
                clean[name].append(wall)
                clean_cpu[name].append(cpu)
                for _ in range(args.noops):
                    w, c, out = run(tree, tmp)
                    if "Nothing to be done" not in out:
                        print(f"  warning: the no-op run of {name} had something to do")
                    noop[name].append(w)
                    noop_cpu[name].append(c)
                last[name] = (rule_times(tmp), outputs(tmp))
                values[name] = result_values(tmp)
                digests[name] = reference_differences(tmp)
            print(f"round {i + 1}/{args.repeat}, {name}: clean {wall:.1f} s (CPU {cpu:.0f} s), "
                  f"no-op {', '.join(f'{w:.2f}' for w in noop[name][-args.noops:])} s; "
                  f"load average {os.getloadavg()[0]:.1f}", flush=True)
    print()
    print("full paper reproduction, snakemake -j2:")
    for name in trees:
        n_nc, n_png = last[name][1]
        print(f"  {name:9}  clean: {stats(clean[name])} (CPU median {statistics.median(clean_cpu[name]):.0f} s; "
              f"{n_nc} netCDF, {n_png} figures)")
        print(f"  {'':9}  no-op: {stats(noop[name])} (CPU median {statistics.median(noop_cpu[name]):.2f} s)")
    if "baseline" in trees:
        for label, data in (("clean", clean), ("no-op", noop)):
            ratio = statistics.median(data["baseline"]) / statistics.median(data["this tree"])
            best = min(data["baseline"]) / min(data["this tree"])
            print(f"  baseline / this tree, {label}: {ratio:.2f}x (medians), {best:.2f}x (minima)")
    print()
    for name in trees:
        diffs = digests[name]
        print(f"{name}: {'bit-equal to' if not diffs else f'{len(diffs)} entries differ from'} the reference "
              f"digest (tests/data/paper_reproduction.json){':' if diffs else ''}")
        for line in diffs[:12]:
            print(f"    {line}")
    if "baseline" in trees:
        lines, worst = compare_results(values["baseline"], values["this tree"])
        print(f"this tree against the baseline: {'bit-equal' if not lines else f'largest relative difference {worst:.1e}'}")
        print("\n".join(lines[:60]))
    print()
    print_profile(profiles, trees)
    print()
    here = "this tree"
    floor_wall, floor_cpu = startup_floor()
    for name in trees:
        print(f"no-op / `snakemake --version` ({name}): {statistics.median(noop[name]) / floor_wall:.2f}x wall "
              f"({statistics.median(noop[name]):.2f} / {floor_wall:.2f} s), "
              f"{statistics.median(noop_cpu[name]) / floor_cpu:.2f}x CPU "
              f"({statistics.median(noop_cpu[name]):.2f} / {floor_cpu:.2f} s)")
    print(f"against the references (this tree: {job_count(ROOT)} jobs; load average now "
          f"{os.getloadavg()[0]:.1f}; snakemake --version alone {floor_wall:.2f} s):")
    for ref, r in REFERENCES.items():
        load = f", load {r['load']}" if r["load"] else ""
        print(f"  {ref:9}  clean {r['clean']:6.1f} s -> {statistics.median(clean[here]):6.1f} s, "
              f"no-op {r['noop']:4.1f} s -> {statistics.median(noop[here]):4.2f} s ({r['jobs']} jobs{load})")
    print()
    print("where the time went (last clean run; summed wall time of each rule's jobs):")
    rules = sorted({r for name in trees for r in last[name][0]},
                   key=lambda r: -max(last[name][0].get(r, (0, 0.0))[1] for name in trees))
    print(f"  {'rule':18}" + "".join(f"{name:>22}" for name in trees))
    for rule in rules:
        cells = []
        for name in trees:
            n, t = last[name][0].get(rule, (0, 0.0))
            cells.append(f"{n:3d} jobs {t:7.1f} s" if n else f"{'-':>17}")
        print(f"  {rule:18}" + "".join(f"{c:>22}" for c in cells))


if __name__ == "__main__":
    if snakemake_exe() is None:
        raise SystemExit("snakemake is not installed: pip install -e .")
    main()
