"""The paper reproduction is unchanged: every number of every dataset and the claims table.

Runs ``snakemake -j2`` on the paper config in a scratch directory and compares the digest of its
outputs (:mod:`tests.reproduction_digest`) with ``tests/data/paper_reproduction.json``, the digest
recorded before the code was reorganised into layers. A refactoring must leave it identical; a
change meant to change results regenerates the reference in the same commit, and says why.
"""

from __future__ import annotations

import json
import os
import subprocess

import pytest

from tests.conftest import ROOT
from tests.reproduction_digest import differences, digest
from tests.test_robustness import SNAKEMAKE

REFERENCE = ROOT / "tests" / "data" / "paper_reproduction.json"

pytestmark = pytest.mark.skipif(SNAKEMAKE is None, reason="snakemake not installed")


@pytest.fixture(scope="module")
def reproduction(tmp_path_factory):
    work = tmp_path_factory.mktemp("paper")
    env = dict(os.environ, MPLBACKEND="Agg",
               VSOIL_RERUN_VIEWER="/nonexistent/rerun-viewer-disabled-by-test_reproduction")
    cmd = [SNAKEMAKE, "-j2", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(work),
           "--configfile", str(ROOT / "config" / "config.yaml"), "--quiet", "all"]
    run = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900)
    assert run.returncode == 0, f"snakemake -j2 failed:\n{run.stderr[-4000:]}"
    return work


def test_reproduction_numbers_and_claims_unchanged(reproduction):
    got = digest(reproduction / "results" / "paper", reproduction / "reports" / "paper")
    ref = json.loads(REFERENCE.read_text())
    assert len(got["datasets"]) == len(ref["datasets"]) > 0
    diffs = differences(got, ref)
    assert not diffs, "the paper reproduction changed:\n" + "\n".join(diffs[:40])


from tests.test_cf import _check, cfchecks  # noqa: E402,F401  (the checker fixture)


def test_every_reproduction_file_passes_the_cf_checker(reproduction, cfchecks):  # noqa: F811
    """Every netCDF file of the paper reproduction passes cfchecker (newest CF it knows) with no error."""
    files = sorted((reproduction / "results" / "paper").rglob("*.nc"))
    assert len(files) >= 17
    problems = {}
    for path in files:
        _, found = _check(cfchecks, path)
        if found["FATAL"] or found["ERROR"]:
            problems[path.relative_to(reproduction).as_posix()] = found["FATAL"] + found["ERROR"]
    assert not problems, problems
