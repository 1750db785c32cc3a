"""Source and documentation files hold no stray control characters.

A Python string written without ``r`` turns ``\\frac`` into a form feed and ``rac``; docutils
then breaks the API reference. This check finds such a character in any tracked text file.
"""

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TEXT = (".py", ".md", ".rst", ".yaml", ".yml", ".smk", ".toml", ".txt", ".csv", ".cff")


def test_no_control_characters_in_text_files():
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    files = [f for f in files if f.endswith(TEXT) or f == "Snakefile"]
    assert len(files) > 100
    bad = []
    for name in files:
        text = (ROOT / name).read_text(encoding="utf-8", errors="replace")
        for line_no, line in enumerate(text.splitlines(), 1):
            if any(ord(c) < 32 and c != "\t" for c in line):
                bad.append(f"{name}:{line_no}: {line.strip()[:60]!r}")
    assert not bad, "control characters in:\n" + "\n".join(bad)
