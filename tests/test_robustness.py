"""Robustness of the Snakemake workflow on a small study (issue 5).

* kill-and-resume: ``kill -9`` of a running ``snakemake -j2`` (its whole process group),
  then the README's recovery (``snakemake --unlock``; ``snakemake -j2 --rerun-incomplete``)
  gives the same numbers as an uninterrupted run, and no ``.*.tmp`` file is left;
* determinism: two runs in two directories (the killed-and-resumed one and a clean one) give
  identical netCDF values, identical figure PNG bytes and tables, and ``rerun rrd compare``-equal
  passage recordings (the same checks on two clean runs are ``slow``: a third run of the study);
* the HTML report (``snakemake --report``) names every figure and renders to a non-blank
  page in headless Chromium.

The study is the workflow's test config, ``.test/config/config.yaml``: a quarter-car case on
the soft clay with a Keedwell rheology (so the non-linear stage runs) and a short time-domain
passage (12 m at 5.56 m/s = 2.16 s, the ISO 2631-1 minimum is 2 s), and a rigid-wheel case;
4000 frequency points each.

The headless rerun screenshot (rule ``screenshot``) is pointed at a missing viewer via
``VSOIL_RERUN_VIEWER`` so it writes its documented placeholder figure at once. Otherwise,
with a software Vulkan driver installed, every run would start a headless rerun viewer
(5 s settle time or more), and these tests do not check the viewer's pixels.

The expensive runs are module-scoped fixtures shared by the assertions. Durations are
printed (``pytest -s``) and attached to the test report as user properties.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import ROOT
from vsoil.study.config import load_yaml  # reads 8.0e5 as a number, as the workflow does

SNAKEMAKE = shutil.which("snakemake") or (
    str(Path(sys.executable).with_name("snakemake")) if Path(sys.executable).with_name("snakemake").is_file() else None
)
pytestmark = pytest.mark.skipif(SNAKEMAKE is None, reason="snakemake not installed (not on PATH nor next to python)")

#: The study: the workflow's test config (snakemake-workflow-catalog convention), run in place.
TEST_CONFIG = ROOT / ".test" / "config" / "config.yaml"
STUDY = load_yaml(TEST_CONFIG)
STUDY_NAME = STUDY["study"]
RESULTS = f"results/{STUDY_NAME}"
REPORTS = f"reports/{STUDY_NAME}"
# the outputs the workflow promises for this study (workflow/rules/common.smk: all_outputs)
EXPECTED = sorted(
    [f"{RESULTS}/{c}/{n}.nc" for c in STUDY["cases"] for n in ("soil", "linear", "wayside")]
    + [f"{RESULTS}/clay/nonlinear.nc", f"{RESULTS}/clay/passage.nc", f"{RESULTS}/clay/passage.rrd"]
    + [f"{REPORTS}/{fig}.png" for fig in STUDY["figures"]]
    + [f"{REPORTS}/{c}/wayside_{k}.png" for c in STUDY["cases"] for k in ("map", "attenuation")]
    + [f"{REPORTS}/clay/{n}" for n in ("fig12.png", "bin_width.png", "bin_width.csv", "passage.png",
                                       "recording.png")]
)
EXPECTED_NC = [p for p in EXPECTED if p.endswith(".nc")]

RUN_TIMEOUT = 300  # s, per snakemake invocation
POLL = 0.05  # s


def _log(msg):
    print(f"[robustness] {msg}", flush=True)


# ---------------------------------------------------------------------------------------
# running snakemake
# ---------------------------------------------------------------------------------------

def _env():
    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    env["VSOIL_RERUN_VIEWER"] = "/nonexistent/rerun-viewer-disabled-by-test_robustness"
    return env


def _cmd(workdir, *extra):
    return [SNAKEMAKE, "--snakefile", str(ROOT / "Snakefile"), "--directory", str(workdir),
            "--configfile", str(TEST_CONFIG), *extra]


def _run(cmd, timeout=RUN_TIMEOUT, **kw):
    """subprocess.run in its own process group; the whole group is killed on timeout."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, **kw)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        _killpg(proc)
        out, err = proc.communicate()
        pytest.fail(f"timed out after {timeout} s: {' '.join(map(str, cmd))}\n{err[-3000:]}")
    return subprocess.CompletedProcess(cmd, proc.returncode, out, err), time.perf_counter() - t0


def _killpg(proc):
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _group_alive(pgid):
    """Whether a live (non-zombie) process is left in process group ``pgid``."""
    proc = Path("/proc")
    if proc.is_dir():
        for stat in proc.glob("[0-9]*/stat"):
            try:
                fields = stat.read_text().rsplit(")", 1)[1].split()
            except (OSError, IndexError):
                continue
            if int(fields[2]) == pgid and fields[0] != "Z":
                return True
        return False
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _workdir(tmp_path_factory, name):
    return tmp_path_factory.mktemp(name)


def _clean_run(tmp_path_factory, name):
    d = _workdir(tmp_path_factory, name)
    started = time.time()
    run, dt = _run(_cmd(d, "-j2"), env=_env())
    assert run.returncode == 0, f"clean run {name} failed:\n{run.stderr[-4000:]}"
    _log(f"clean run {name}: {dt:.1f} s")
    return {"dir": d, "seconds": dt, "started": started}


def _source_changed_since(t):
    """Workflow/library files modified after time ``t`` (others may edit the tree meanwhile)."""
    paths = [ROOT / "Snakefile", *(ROOT / "workflow").rglob("*"), *(ROOT / "vsoil").rglob("*.py")]
    return sorted(str(p.relative_to(ROOT)) for p in paths if p.is_file() and p.stat().st_mtime > t)


def _existing(workdir):
    return [p for p in EXPECTED if (workdir / p).is_file()]


def _tmp_files(workdir):
    return sorted(str(p.relative_to(workdir)) for p in workdir.rglob(".*.tmp"))


# ---------------------------------------------------------------------------------------
# comparing outputs
# ---------------------------------------------------------------------------------------

# attribute keys (top level, or inside a JSON-valued attribute) that may hold wall-clock data
_VOLATILE = re.compile(r"(run_time|elapsed|wall|timestamp|date|created|history|hostname)", re.I)


def _norm_attr(value):
    if isinstance(value, str) and value[:1] in "{[":
        try:
            value = json.loads(value)
        except ValueError:
            return value
        return json.dumps(_drop_volatile(value), sort_keys=True)
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


def _drop_volatile(obj):
    if isinstance(obj, dict):
        return {k: _drop_volatile(v) for k, v in obj.items() if not _VOLATILE.search(str(k))}
    if isinstance(obj, list):
        return [_drop_volatile(v) for v in obj]
    return obj


def _norm_attrs(attrs):
    return {k: _norm_attr(v) for k, v in attrs.items() if not _VOLATILE.search(k)}


def _values_equal(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind in "fc":
        return np.array_equal(a, b, equal_nan=True)
    return np.array_equal(a, b)


def _nc_differences(path_a, path_b):
    """Differences between two vsoil netCDF files: variables, dims, values (bitwise), attributes."""
    from vsoil.io.datasets import read_netcdf

    a, b = read_netcdf(path_a), read_netcdf(path_b)
    diffs = []
    va, vb = set(a.variables), set(b.variables)
    if va != vb:
        diffs.append(f"variables differ: only in first {sorted(va - vb)}, only in second {sorted(vb - va)}")
    for name in sorted(va & vb):
        x, y = a[name], b[name]
        if x.dims != y.dims:
            diffs.append(f"{name}: dims {x.dims} != {y.dims}")
        elif not _values_equal(x.values, y.values):
            if x.values.dtype.kind in "fc" and x.shape == y.shape:
                d = np.nanmax(np.abs(np.asarray(x.values) - np.asarray(y.values)), initial=0.0)
                diffs.append(f"{name}: values differ (max |diff| {d:.3g})")
            else:
                diffs.append(f"{name}: values differ ({x.dtype}{x.shape} vs {y.dtype}{y.shape})")
        if _norm_attrs(x.attrs) != _norm_attrs(y.attrs):
            diffs.append(f"{name}: attributes differ")
    if _norm_attrs(a.attrs) != _norm_attrs(b.attrs):
        ka, kb = _norm_attrs(a.attrs), _norm_attrs(b.attrs)
        keys = sorted(k for k in set(ka) | set(kb) if ka.get(k) != kb.get(k))
        diffs.append(f"global attributes differ: {keys}")
    return diffs


def _output_files(workdir):
    """Every data/figure/table file under results/ and reports/ (no hidden files)."""
    out = []
    for top in ("results", "reports"):
        for p in (workdir / top).rglob("*"):
            if p.is_file() and not p.name.startswith("."):
                out.append(str(p.relative_to(workdir)))
    return sorted(out)


def _assert_same_netcdf(dir_a, dir_b, label, since=None):
    files = [p for p in _output_files(dir_a) if p.endswith(".nc")]
    assert set(EXPECTED_NC) <= set(files), f"missing netCDF in {dir_a}: {sorted(set(EXPECTED_NC) - set(files))}"
    problems = {}
    for rel in files:
        assert (dir_b / rel).is_file(), f"{label}: {rel} missing in the second run"
        d = _nc_differences(dir_a / rel, dir_b / rel)
        if d:
            problems[rel] = d
    assert not problems, f"{label}: netCDF files differ:\n" + "\n".join(
        f"  {rel}: " + "; ".join(d[:6]) for rel, d in problems.items()) + _hint(since)


def _assert_same_bytes(dir_a, dir_b, suffixes, label, since=None):
    files = [p for p in _output_files(dir_a) if p.endswith(suffixes)]
    assert files, f"no {suffixes} files in {dir_a}"
    differ = [rel for rel in files
              if not (dir_b / rel).is_file() or (dir_a / rel).read_bytes() != (dir_b / rel).read_bytes()]
    assert not differ, f"{label}: files differ byte-wise: {differ}" + _hint(since)


def _hint(since):
    changed = _source_changed_since(since) if since is not None else []
    return f"\n(note: source files changed while the runs went: {changed[:8]})" if changed else ""


def _rerun_cli():
    """The rerun CLI: next to sys.executable, else on PATH."""
    here = Path(sys.executable).with_name("rerun")
    if here.is_file() and os.access(here, os.X_OK):
        return str(here)
    return shutil.which("rerun")


def _rrd_compare(a, b):
    exe = _rerun_cli()
    if exe is None:
        pytest.skip("rerun CLI not found next to sys.executable nor on PATH: cannot run `rerun rrd compare`")
    run, _ = _run([exe, "rrd", "compare", str(a), str(b)], timeout=120)
    if run.returncode == 0:
        return
    unordered, _ = _run([exe, "rrd", "compare", "--unordered", str(a), str(b)], timeout=120)
    pytest.fail(f"`rerun rrd compare {a} {b}` failed (rc {run.returncode}; with --unordered rc "
                f"{unordered.returncode}):\n{(run.stdout + run.stderr)[-3000:]}")


# ---------------------------------------------------------------------------------------
# fixtures: the expensive runs, shared
# ---------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def clean_a(tmp_path_factory):
    return _clean_run(tmp_path_factory, "clean_a")


@pytest.fixture(scope="module")
def clean_b(tmp_path_factory, clean_a):  # after clean_a: the two runs never share the 2 cores
    return _clean_run(tmp_path_factory, "clean_b")


@pytest.fixture(scope="module")
def resumed(tmp_path_factory):
    """A run killed with SIGKILL (whole process group) mid-way, then recovered as the README says."""
    d = _workdir(tmp_path_factory, "killed")
    started = time.time()
    t0 = time.perf_counter()
    proc = subprocess.Popen(_cmd(d, "-j2"), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True, env=_env())
    # kill once a third of the outputs exist: jobs are then in flight (passage, figures, wayside)
    threshold = max(1, len(EXPECTED) // 3)
    killed_at = None
    try:
        while time.perf_counter() - t0 < RUN_TIMEOUT:
            have = _existing(d)
            if len(have) >= threshold:
                if len(have) == len(EXPECTED):
                    break
                os.killpg(proc.pid, signal.SIGKILL)
                killed_at = time.perf_counter() - t0
                break
            if proc.poll() is not None:
                break
            time.sleep(POLL)
    finally:
        if killed_at is None:
            _killpg(proc)
        proc.wait(timeout=30)
        head = proc.stdout.read()
    if killed_at is None:
        pytest.fail(f"could not kill the run mid-way (rc {proc.returncode}, "
                    f"{len(_existing(d))}/{len(EXPECTED)} outputs):\n{head[-3000:]}")
    # the whole group dies (snakemake and the job scripts it started)
    for _ in range(100):
        if not _group_alive(proc.pid):
            break
        time.sleep(0.05)
    group_alive = _group_alive(proc.pid)
    at_kill = {"outputs": _existing(d), "tmp": _tmp_files(d),
               "incomplete_markers": len(list((d / ".snakemake" / "incomplete").glob("*")))
               if (d / ".snakemake" / "incomplete").is_dir() else 0,
               "locked": any((d / ".snakemake" / "locks").glob("*")) if (d / ".snakemake" / "locks").is_dir()
               else False}
    _log(f"killed after {killed_at:.1f} s with {len(at_kill['outputs'])}/{len(EXPECTED)} outputs, "
         f"tmp files {at_kill['tmp']}, {at_kill['incomplete_markers']} incomplete markers, "
         f"lock left: {at_kill['locked']}")
    # which netCDF files at their final path are readable right after the kill (atomic writes)
    from vsoil.io.datasets import read_netcdf

    unreadable = []
    for rel in at_kill["outputs"]:
        if rel.endswith(".nc"):
            try:
                read_netcdf(d / rel)
            except Exception as exc:  # noqa: BLE001 - any failure to read is the finding
                unreadable.append(f"{rel}: {type(exc).__name__}: {exc}")
    at_kill["unreadable_nc"] = unreadable

    unlock, t_unlock = _run(_cmd(d, "--unlock"), env=_env())
    rerun, t_rerun = _run(_cmd(d, "-j2", "--rerun-incomplete"), env=_env())
    _log(f"recovery: --unlock {t_unlock:.1f} s (rc {unlock.returncode}), "
         f"-j2 --rerun-incomplete {t_rerun:.1f} s (rc {rerun.returncode})")
    return {"dir": d, "started": started, "killed_at": killed_at, "at_kill": at_kill, "group_alive": group_alive,
            "unlock": unlock, "rerun": rerun, "seconds": killed_at + t_unlock + t_rerun}


# ---------------------------------------------------------------------------------------
# 1. kill -9 and resume
# ---------------------------------------------------------------------------------------

def test_kill9_leaves_no_half_written_netcdf(resumed, record_property):
    record_property("killed_after_s", round(resumed["killed_at"], 2))
    record_property("outputs_at_kill", len(resumed["at_kill"]["outputs"]))
    assert not resumed["group_alive"], "processes of the killed snakemake group survived SIGKILL"
    assert 0 < len(resumed["at_kill"]["outputs"]) < len(EXPECTED)
    assert not resumed["at_kill"]["unreadable_nc"], (
        "netCDF files at their final path could not be read after kill -9 (not atomic?):\n"
        + "\n".join(resumed["at_kill"]["unreadable_nc"]))


def test_kill9_then_documented_recovery_succeeds(resumed, record_property):
    record_property("resume_total_s", round(resumed["seconds"], 1))
    unlock, rerun = resumed["unlock"], resumed["rerun"]
    assert unlock.returncode == 0, f"snakemake --unlock failed:\n{unlock.stderr[-3000:]}"
    assert rerun.returncode == 0, f"snakemake -j2 --rerun-incomplete failed:\n{rerun.stderr[-4000:]}"
    d = resumed["dir"]
    assert _existing(d) == EXPECTED, f"missing after recovery: {sorted(set(EXPECTED) - set(_existing(d)))}"
    assert _tmp_files(d) == [], f"temporary files left after recovery: {_tmp_files(d)}"


def test_kill9_recovery_leaves_nothing_to_do(resumed):
    assert resumed["rerun"].returncode == 0, "recovery failed (see test_kill9_then_documented_recovery_succeeds)"
    again, _ = _run(_cmd(resumed["dir"], "-j2", "-n"), env=_env())
    if again.returncode == 0 and "Nothing to be done" in again.stdout + again.stderr:
        return
    changed = _source_changed_since(resumed["started"])
    if changed:  # the rules take the vsoil modules as inputs: an edit during the test reruns them
        pytest.skip(f"source files changed while the test ran ({changed[:5]}), so a rerun is expected")
    pytest.fail(f"after recovery a dry run still has work:\n{(again.stdout + again.stderr)[-3000:]}")


def test_kill9_recovery_matches_uninterrupted_run(resumed, clean_a):
    assert resumed["rerun"].returncode == 0, "recovery failed (see test_kill9_then_documented_recovery_succeeds)"
    assert _existing(clean_a["dir"]) == EXPECTED
    assert _tmp_files(clean_a["dir"]) == [], f"temporary files left by a clean run: {_tmp_files(clean_a['dir'])}"
    assert _output_files(resumed["dir"]) == _output_files(clean_a["dir"])
    _assert_same_netcdf(clean_a["dir"], resumed["dir"], "killed+resumed vs uninterrupted",
                        since=resumed["started"])


def test_kill9_recovery_figures_and_tables_match(resumed, clean_a):
    assert resumed["rerun"].returncode == 0, "recovery failed (see test_kill9_then_documented_recovery_succeeds)"
    _assert_same_bytes(clean_a["dir"], resumed["dir"], (".png", ".csv"), "killed+resumed vs uninterrupted",
                       since=resumed["started"])


def test_kill9_recovery_recording_matches(resumed, clean_a):
    assert resumed["rerun"].returncode == 0, "recovery failed (see test_kill9_then_documented_recovery_succeeds)"
    _rrd_compare(clean_a["dir"] / RESULTS / "clay/passage.rrd", resumed["dir"] / RESULTS / "clay/passage.rrd")


# ---------------------------------------------------------------------------------------
# 2. determinism: two clean runs
# ---------------------------------------------------------------------------------------
# A third full run of the study (clean_b) for these: marked slow (VSOIL_SLOW=1). The default run
# keeps the same comparisons between two directories: the killed-and-resumed run against clean_a
# (bitwise netCDF values and attributes, PNG and CSV bytes, `rerun rrd compare`) above.
SLOW = pytest.mark.skipif(not os.environ.get("VSOIL_SLOW"), reason="a third run of the study: set VSOIL_SLOW=1")


@pytest.mark.slow
@SLOW
def test_two_clean_runs_same_outputs(clean_a, clean_b, record_property):
    record_property("clean_run_a_s", round(clean_a["seconds"], 1))
    record_property("clean_run_b_s", round(clean_b["seconds"], 1))
    assert _existing(clean_a["dir"]) == EXPECTED
    assert _output_files(clean_a["dir"]) == _output_files(clean_b["dir"])
    for d in (clean_a["dir"], clean_b["dir"]):
        assert _tmp_files(d) == [], f"temporary files left by a clean run: {_tmp_files(d)}"


@pytest.mark.slow
@SLOW
def test_two_clean_runs_identical_netcdf(clean_a, clean_b):
    _assert_same_netcdf(clean_a["dir"], clean_b["dir"], "clean run A vs clean run B", since=clean_a["started"])


@pytest.mark.slow
@SLOW
def test_two_clean_runs_identical_figure_bytes(clean_a, clean_b):
    _assert_same_bytes(clean_a["dir"], clean_b["dir"], (".png",), "clean run A vs clean run B",
                       since=clean_a["started"])


@pytest.mark.slow
@SLOW
def test_two_clean_runs_identical_tables(clean_a, clean_b):
    _assert_same_bytes(clean_a["dir"], clean_b["dir"], (".csv",), "clean run A vs clean run B",
                       since=clean_a["started"])


@pytest.mark.slow
@SLOW
def test_two_clean_runs_equal_recordings(clean_a, clean_b):
    rel = f"{RESULTS}/clay/passage.rrd"
    _rrd_compare(clean_a["dir"] / rel, clean_b["dir"] / rel)


# ---------------------------------------------------------------------------------------
# 3. the HTML report in headless Chromium
# ---------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def report_html(clean_a):
    d = clean_a["dir"]
    out = d / "report.html"
    run, dt = _run(_cmd(d, "--report", str(out)), env=_env())
    assert run.returncode == 0, f"snakemake --report failed:\n{run.stderr[-4000:]}"
    _log(f"snakemake --report: {dt:.1f} s, {out.stat().st_size / 1e6:.1f} MB")
    return {"path": out, "seconds": dt}


def _chromium():
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        exe = shutil.which(name)
        if exe:
            return exe, None
    if Path("/usr/bin/chromium").is_file():
        return "/usr/bin/chromium", None
    if os.environ.get("VSOIL_TEST_NO_APT"):
        return None, "chromium not installed (VSOIL_TEST_NO_APT set: not trying apt-get)"
    if os.geteuid() != 0 or shutil.which("apt-get") is None:
        return None, "chromium not installed and not root with apt-get to install the Debian package"
    try:
        r = subprocess.run(["apt-get", "install", "-y", "--no-install-recommends", "chromium"],
                           capture_output=True, text=True, timeout=240,
                           env={**os.environ, "DEBIAN_FRONTEND": "noninteractive"})
    except subprocess.TimeoutExpired:
        return None, "chromium not installed; `apt-get install -y chromium` did not finish in 240 s"
    exe = shutil.which("chromium")
    if r.returncode != 0 or exe is None:
        return None, f"chromium not installed; `apt-get install -y chromium` failed: {r.stderr.strip()[-300:]}"
    return exe, None


def test_report_names_every_figure(report_html, clean_a):
    html = report_html["path"].read_text(errors="replace")
    assert len(html) > 100_000
    figures = [Path(p).name for p in _output_files(clean_a["dir"]) if p.startswith("reports/")]
    assert figures
    missing = [name for name in figures if name not in html]
    assert not missing, f"report.html does not mention {missing}"


def test_report_renders_in_headless_chromium(report_html, tmp_path, record_property):
    exe, why = _chromium()
    if exe is None:
        pytest.skip(why)
    shot = tmp_path / "report.png"
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           "--disable-dev-shm-usage", f"--user-data-dir={tmp_path / 'profile'}", f"--screenshot={shot}",
           "--window-size=1280,900", "--virtual-time-budget=5000", report_html["path"].as_uri()]
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=90)
    except subprocess.TimeoutExpired:
        _killpg(proc)
        proc.communicate()
        pytest.fail("headless chromium did not finish the screenshot within 90 s (killed)")
    finally:
        _killpg(proc)  # helper processes (zygote, gpu) of the same session
    dt = time.perf_counter() - t0
    record_property("chromium_s", round(dt, 1))
    _log(f"chromium screenshot: {dt:.1f} s (rc {proc.returncode})")
    assert shot.is_file() and shot.stat().st_size > 0, (
        f"no screenshot (rc {proc.returncode}):\n{(out + err)[-3000:]}")
    from PIL import Image, ImageStat

    img = Image.open(shot).convert("RGB")
    assert img.size == (1280, 900)
    colours = img.getcolors(maxcolors=1 << 20)
    n_colours = len(colours) if colours is not None else 1 << 20
    spread = max(ImageStat.Stat(img).stddev)
    assert n_colours > 16 and spread > 5.0, (
        f"the report renders blank: {n_colours} distinct colours, channel stddev {spread:.2f}")
