"""Digest of the paper reproduction: every number of every dataset and the claims table.

The reference ``tests/data/paper_reproduction.json`` is the digest of ``snakemake -j2`` on the
paper config; ``tests/test_reproduction.py`` recomputes it and compares, so a refactoring that
changes a single bit of a number (or a word of the claims table) fails. Attributes (metadata)
are not part of the digest: they may change without changing a result.

Regenerate the reference deliberately, after a change that is meant to change results::

    snakemake -j2 && python tests/reproduction_digest.py results/paper reports/paper > tests/data/paper_reproduction.json
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import netCDF4
import numpy as np

#: The report files whose bytes are part of the result (the claims table).
TABLES = ("claims.md", "claims.csv")


def _variable_digest(var):
    data = var[:]
    if np.ma.isMaskedArray(data):
        data = data.filled(np.nan) if data.dtype.kind == "f" else data.data
    arr = np.ascontiguousarray(np.asarray(data))
    if arr.dtype.kind in "OUS":
        payload = json.dumps(arr.tolist()).encode()
    else:
        payload = arr.tobytes()
    h = hashlib.sha256(f"{arr.dtype.str}{arr.shape}".encode() + payload)
    return h.hexdigest()[:20]


def dataset_digest(path):
    """{variable: short sha256 of dtype, shape and raw values} of one netCDF file."""
    with netCDF4.Dataset(path) as ds:
        ds.set_auto_mask(False)
        return {name: _variable_digest(var) for name, var in sorted(ds.variables.items())}


def digest(results, reports):
    """Digest of every ``*.nc`` under ``results`` and the claims table under ``reports``."""
    results, reports = Path(results), Path(reports)
    out = {"datasets": {}, "tables": {}}
    for nc in sorted(results.rglob("*.nc")):
        out["datasets"][nc.relative_to(results).as_posix()] = dataset_digest(nc)
    for name in TABLES:
        out["tables"][name] = hashlib.sha256((reports / name).read_bytes()).hexdigest()[:20]
    return out


def differences(got, ref):
    """Human-readable list of what differs between two digests."""
    diffs = []
    for kind in ("datasets", "tables"):
        for key in sorted(set(got[kind]) | set(ref[kind])):
            a, b = got[kind].get(key), ref[kind].get(key)
            if a is None or b is None:
                diffs.append(f"{kind}: {key} {'missing' if a is None else 'unexpected'}")
            elif kind == "datasets":
                for var in sorted(set(a) | set(b)):
                    if a.get(var) != b.get(var):
                        diffs.append(f"{key}: variable {var} differs")
            elif a != b:
                diffs.append(f"{key} differs")
    return diffs


if __name__ == "__main__":
    json.dump(digest(*sys.argv[1:3]), sys.stdout, indent=1, sort_keys=True)
    sys.stdout.write("\n")
