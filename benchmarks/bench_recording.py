"""Benchmark of :func:`vsoil.io.recording.write_recording`.

Logs a synthetic passage with a 100 x 100 wayside field over 500 frames (plus the
vehicle, the rut and the seven series over 2000 time steps) to an .rrd and prints the
wall time (target <= 5 s) and the file size (target <= 60 MB). The field goes out as
columnar ``send_columns`` chunks of whole frames. Optionally also times
``summarize`` (reading everything back) and ``rerun rrd verify``.

Run:  python benchmarks/bench_recording.py [--frames 500] [--n 100] [--steps 2000]
                                           [--repeat 3] [--keep out.rrd] [--verify]
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
import time
from pathlib import Path

from vsoil.io import recording

TARGET_S = 5.0
TARGET_MB = 60.0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=500)
    p.add_argument("--n", type=int, default=100, help="field grid points per axis")
    p.add_argument("--steps", type=int, default=2000, help="time steps")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--keep", default=None, help="keep the last recording at this path")
    p.add_argument("--verify", action="store_true", help="also run summarize and rerun rrd verify")
    a = p.parse_args(argv)

    t0 = time.perf_counter()
    ds = recording.synthetic_passage(a.steps, a.frames, a.n, a.n, duration=20.0,
                                     path_points=a.steps)
    t_build = time.perf_counter() - t0
    raw_mb = ds["ground_velocity"].size * 16 / 1e6  # float32 xyz + rgba per vertex
    print(f"dataset: {a.steps} time steps, {a.frames} frames of {a.n}x{a.n} "
          f"(built in {t_build:.2f} s; raw field payload {raw_mb:.0f} MB)")

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(a.keep) if a.keep else Path(tmp) / "bench.rrd"
        times = []
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            recording.write_recording(ds, out)
            times.append(time.perf_counter() - t0)
        best, size_mb = min(times), out.stat().st_size / 1e6
        ok_t, ok_s = best <= TARGET_S, size_mb <= TARGET_MB
        print(f"write_recording: best {best:.2f} s of {a.repeat} "
              f"({', '.join(f'{t:.2f}' for t in times)})  target <= {TARGET_S:g} s  "
              f"[{'ok' if ok_t else 'MISSED'}]")
        print(f"file size: {size_mb:.1f} MB  target <= {TARGET_MB:g} MB  "
              f"[{'ok' if ok_s else 'MISSED'}]  ({size_mb / raw_mb:.2f} of the raw field payload)")
        if a.verify:
            t0 = time.perf_counter()
            s = recording.summarize(out)
            print(f"summarize: {time.perf_counter() - t0:.2f} s, {s['n_chunks']} chunks, "
                  f"{s['entities'][recording.FIELD]['timelines']['frame']['n']} field frames")
            exe = recording.rerun_executable()
            if exe:
                t0 = time.perf_counter()
                rc = subprocess.run([exe, "rrd", "verify", str(out)], capture_output=True).returncode
                print(f"rerun rrd verify: exit {rc} in {time.perf_counter() - t0:.2f} s")
    return 0 if (ok_t and ok_s) else 1


if __name__ == "__main__":
    raise SystemExit(main())
