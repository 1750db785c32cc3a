"""The Sphinx API reference builds with warnings as errors.

Runs ``sphinx-build -W --keep-going -b html docs <tmp>`` in a subprocess. Sphinx,
numpydoc and myst-parser come with the ``docs`` extra (``pip install -e '.[docs]'``), not
with ``test``: the build takes 25-30 s of CPU (one to one and a half minutes on a loaded
2-core machine), so the test skips where they are not installed, and in CI, where ``.ci/run`` has just run the
same build (it sets ``VSOIL_DOCS_BUILT_BY_CI=1``).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

for module in ("sphinx", "numpydoc", "myst_parser"):
    pytest.importorskip(module, reason=f"{module} not installed (pip install -e '.[docs]')")


@pytest.mark.skipif(os.environ.get("VSOIL_DOCS_BUILT_BY_CI") == "1",
                    reason="the same sphinx-build -W --keep-going ran in .ci/run just before the tests")
def test_sphinx_build_has_no_warnings(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
         "-d", str(tmp_path / "doctrees"), str(ROOT / "docs"), str(tmp_path / "html")],
        capture_output=True, text=True, env=env, timeout=600, cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr[-5000:]
    assert (tmp_path / "html" / "api.html").is_file()
    assert (tmp_path / "html" / "glossary.html").is_file()
