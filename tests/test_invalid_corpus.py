"""The invalid-input corpus: every config (and data file) under tests/invalid/ is rejected
by validation — before any job runs — with a message naming the file, the key and the reason.

Each config's first line is ``# expect: <words the message must contain>``.
"""

import shutil
import subprocess
from pathlib import Path

import pytest

from tests.conftest import ROOT
from vsoil.study.config import ConfigError, load_study

CORPUS = sorted((Path(__file__).parent / "invalid").glob("*.yaml"))


def _expected(path):
    first = path.read_text().splitlines()[0]
    assert first.startswith("# expect: "), path
    return first[len("# expect: "):]


def test_corpus_is_large_enough():
    assert len(CORPUS) >= 30
    assert len(list((Path(__file__).parent / "invalid").glob("*.csv"))) >= 8


@pytest.mark.parametrize("path", CORPUS, ids=[p.stem for p in CORPUS])
def test_invalid_input_is_rejected_with_file_key_and_reason(path):
    with pytest.raises(ConfigError) as exc:
        load_study(path)
    msg = str(exc.value)
    assert str(path) in msg, msg
    assert _expected(path) in msg, msg


@pytest.mark.skipif(shutil.which("snakemake") is None, reason="snakemake not installed")
@pytest.mark.parametrize("name", ["negative_mass", "seismic_nan", "duplicate_case", "oedometer_non_monotonic"])
def test_workflow_stops_before_any_job(name, tmp_path):
    cfg = Path(__file__).parent / "invalid" / f"{name}.yaml"
    run = subprocess.run([shutil.which("snakemake"), "-j2", "--snakefile", str(ROOT / "Snakefile"),
                          "--directory", str(tmp_path), "--configfile", str(cfg)],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode != 0
    assert _expected(cfg) in run.stderr, run.stderr[-2000:]
    assert not (tmp_path / "results").exists() and not (tmp_path / "logs").exists()
