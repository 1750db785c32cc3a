"""The Snakemake workflow on a small study in a temporary directory.

Checks: every output is produced, a second run has nothing to do, and a bad
config fails before any job with the key and the reason; the rules' code inputs are the
vsoil modules their scripts import, and `snakemake --lint` has nothing to say about the
test config (``.test/config/config.yaml``).
"""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT

pytestmark = pytest.mark.skipif(shutil.which("snakemake") is None, reason="snakemake not installed")

SMALL = {
    "study": "small",
    # not in alphabetical order: a second parse (validated study from the cache) must keep it,
    # or every job that takes the case list as a parameter reruns
    "cases": {
        "wheel": {
            "soil": {"water_content": 15, "dry_unit_weight": 15, "max_dry_unit_weight": 17,
                     "c_p": 400, "c_s": 163},
            "vehicle": {"model": "rigid_wheel", "unsprung_mass": 400},
            "speed": 3.0, "contact_radius": 0.1,
            "roughness": {"c_sp": 3e-4, "n": 1.6, "contact_filter": "none"},
            "frequency": {"min": 0.1, "max": 200.0, "points": 200},
        },
        "clay": {
            "soil": {"water_content": 25, "dry_unit_weight": 10, "max_dry_unit_weight": 17,
                     "c_p": 300, "c_s": 60},
            "vehicle": {"model": "quarter_car", "sprung_mass": 3600, "unsprung_mass": 400,
                        "tire_stiffness": 8e5, "tire_loss_factor": 0.1,
                        "suspension_frequency": 1.5, "suspension_damping_ratio": 0.15},
            "speed": 5.56, "contact_radius": 0.178,
            "roughness": {"c_sp": 3e-4, "n": 1.6},
            "frequency": {"min": 0.1, "max": 200.0, "points": 200},
        },
    },
}


def _snakemake(workdir, configfile, *extra):
    cmd = [shutil.which("snakemake"), "-j2", "--snakefile", str(ROOT / "Snakefile"),
           "--directory", str(workdir), "--configfile", str(configfile), *extra]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def test_workflow_small_study_runs_then_has_nothing_to_do(tmp_path):
    cfg = tmp_path / "small.yaml"
    # written as an engineer would: 8.0e5, which plain YAML 1.1 reads as a string
    cfg.write_text(yaml.safe_dump(SMALL, sort_keys=False).replace("800000.0", "8.0e5"))
    assert "8.0e5" in cfg.read_text()
    run = _snakemake(tmp_path, cfg)
    assert run.returncode == 0, run.stderr[-3000:]
    for case in SMALL["cases"]:
        assert (tmp_path / "results/small" / case / "linear.nc").stat().st_size > 0
        assert (tmp_path / "results/small" / case / "soil.nc").stat().st_size > 0
        for kind in ("displacements", "stiffness"):
            assert (tmp_path / f"reports/small/{case}_{kind}.png").stat().st_size > 1000
    assert not (tmp_path / "results/paper").exists()  # the paper config did not leak in
    again = _snakemake(tmp_path, cfg, "-n")
    assert again.returncode == 0
    assert "Nothing to be done" in again.stdout + again.stderr
    report = _snakemake(tmp_path, cfg, "--report", str(tmp_path / "report.html"))
    assert report.returncode == 0, report.stderr[-3000:]
    html = (tmp_path / "report.html").read_text(errors="replace")
    assert "clay_displacements.png" in html and len(html) > 100_000


def test_workflow_rejects_bad_config_before_any_job(tmp_path):
    bad = yaml.safe_load(yaml.safe_dump(SMALL))
    bad["cases"]["clay"]["vehicle"]["sprung_mass"] = -1
    cfg = tmp_path / "bad.yaml"
    cfg.write_text(yaml.safe_dump(bad))
    run = _snakemake(tmp_path, cfg)
    assert run.returncode != 0
    assert "cases.clay.vehicle.sprung_mass" in run.stderr and "minimum" in run.stderr
    assert "bad.yaml" in run.stderr
    assert not (tmp_path / "results").exists()


# ---------------------------------------------------------------------------------------
# the rules' code inputs and the linter (a parse of the workflow, no job)
# ---------------------------------------------------------------------------------------

TEST_CONFIG = ROOT / ".test" / "config" / "config.yaml"

# Parses the workflow with Snakemake's API in a fresh interpreter (the parse runs common.smk,
# which exits on a bad config) and prints every rule's `code` inputs as JSON.
_CODE_INPUTS = """
import json, sys
from pathlib import Path
from snakemake.api import SnakemakeApi
from snakemake.settings.enums import Quietness
from snakemake.settings.types import ConfigSettings, OutputSettings, ResourceSettings

root, config, workdir = map(Path, sys.argv[1:4])
with SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as api:
    workflow = api.workflow(resource_settings=ResourceSettings(), snakefile=root / "Snakefile",
                            config_settings=ConfigSettings(configfiles=[config]), workdir=workdir)._workflow
    code = {rule.name: sorted(rule.input.get("code", [])) for rule in workflow.rules}
print("CODE-INPUTS " + json.dumps(code))
"""


@pytest.fixture(scope="module")
def code_inputs(tmp_path_factory):
    """{rule: [vsoil source files]} as the rules of the parsed workflow have them (test config)."""
    work = tmp_path_factory.mktemp("code_inputs")
    run = subprocess.run([sys.executable, "-c", _CODE_INPUTS, str(ROOT), str(TEST_CONFIG), str(work)],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    line = next(line for line in run.stdout.splitlines() if line.startswith("CODE-INPUTS "))
    return {rule: {Path(p).relative_to(ROOT).as_posix() for p in files}
            for rule, files in json.loads(line.split(" ", 1)[1]).items()}


def test_code_inputs_follow_each_scripts_imports(code_inputs):
    # rule linear runs characterize.py, linear.py and wayside.py (stages.py): their imports,
    # workflow/scripts/linear.py -> vsoil.study.stages -> vsoil.interaction.linear -> vsoil.ground.halfspace ...
    assert {"vsoil/interaction/linear.py", "vsoil/ground/halfspace.py", "vsoil/ground/soil.py",
            "vsoil/vehicle/quarter_car.py", "vsoil/vehicle/roughness.py", "vsoil/study/stages.py",
            "vsoil/study/config.py", "vsoil/io/datasets/linear.py", "vsoil/study/wayside.py",
            "vsoil/ground/farfield.py"} <= code_inputs["linear"]
    # the case with a rheology and a passage (clay) has them in its job too: the non-linear solve with
    # Fig. 12 and the grid study, the passage, the multi-pass curve (workflow/rules/linear.smk)
    clay = code_inputs["linear_nonlinear_passage_multipass"]
    assert {"vsoil/interaction/passage.py", "vsoil/interaction/nonlinear.py", "vsoil/plots/nonlinear.py"} <= clay
    # and the case without (wheel) does not track their code: editing the passage reruns clay alone
    assert not {"vsoil/interaction/passage.py", "vsoil/plots/nonlinear.py"} & code_inputs["linear"]
    # the figures draw from the datasets: their plots, no solver
    figure = code_inputs["figure"]
    assert {"vsoil/plots/linear.py", "vsoil/plots/wayside.py", "vsoil/io/datasets/__init__.py"} <= figure
    assert not {"vsoil/interaction/nonlinear.py", "vsoil/interaction/linear.py", "vsoil/interaction/passage.py",
                "vsoil/study/stages.py"} & figure
    # every rule that runs vsoil tracks its code (provenance only reads package metadata)
    for rule, files in code_inputs.items():
        assert rule in ("all", "provenance") or files, f"rule {rule} has no code inputs"
        assert all((ROOT / f).is_file() and f.startswith("vsoil/") for f in files), rule


def test_merged_rules_pass_each_stage_what_it_would_see_as_a_job():
    # workflow/scripts/stages.py builds a stage's snakemake object: named files and lists of files
    # as a rule's named input has them, positions for unnamed ones
    import runpy

    from snakemake.iocontainers import InputFiles, OutputFiles

    namespace = runpy.run_path(str(ROOT / "workflow" / "scripts" / "stages.py"), run_name="stages")
    files = namespace["_files"](InputFiles, {"linear": "a.nc", "data": ["b.nc", "c.nc"], "last": "d.nc"})
    assert list(files) == ["a.nc", "b.nc", "c.nc", "d.nc"]
    assert files.linear == "a.nc" and list(files.data) == ["b.nc", "c.nc"] and files.last == "d.nc"
    out = namespace["_files"](OutputFiles, ["x.png", "y.png"])
    assert out[0] == "x.png" and list(out) == ["x.png", "y.png"]


def test_lint_of_the_test_config_is_clean(tmp_path):
    run = _snakemake(tmp_path, TEST_CONFIG, "--lint")
    assert run.returncode == 0, (run.stdout + run.stderr)[-3000:]
    assert "Lints for" not in run.stdout + run.stderr


def _full_tree_imports(path, package):
    """The vsoil names imported anywhere in ``path``, from a walk of its whole syntax tree."""
    import ast

    names = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            mod = node.module
            if node.level:
                pkg = package.split(".")
                base = ".".join(pkg[: len(pkg) - node.level + 1])
                mod = f"{base}.{node.module}" if node.module else base
            names.add(mod)
            names.update(f"{mod}.{a.name}" for a in node.names)
    return sorted(n for n in names if n == "vsoil" or n.startswith("vsoil."))


def test_import_scan_of_the_code_inputs_matches_the_full_syntax_tree():
    # common.smk scans only the import statements of a module (the scheduler's CPU of a clean run);
    # it must find what a walk of the module's whole syntax tree finds, in every module it can reach
    import re

    text = (ROOT / "workflow" / "rules" / "common.smk").read_text()
    pattern = re.search(r"^_IMPORT_LINE = .*$", text, re.M).group(0)
    start = text.index("def _parse_imports(")
    source = text[start:text.index("\n\n\n", start)]
    namespace = {"re": re}
    exec(pattern + "\n\n" + source, namespace)  # noqa: S102  (the workflow's own function)
    scan = namespace["_parse_imports"]
    files = [(p, ".".join(p.relative_to(ROOT).parent.parts) if p.name == "__init__.py"
              else ".".join(p.relative_to(ROOT).with_suffix("").parts[:-1])) for p in (ROOT / "vsoil").rglob("*.py")]
    files += [(p, "") for p in (ROOT / "workflow" / "scripts").glob("*.py")]
    assert len(files) > 100
    differ = {str(p.relative_to(ROOT)): (scan(p, pkg), _full_tree_imports(p, pkg)) for p, pkg in files
              if scan(p, pkg) != _full_tree_imports(p, pkg)}
    assert not differ, differ
    # an import continued over lines in parentheses, with a comment holding a ")", is read in full
    sample = ROOT / "vsoil" / "ground" / "farfield.py"
    assert "vsoil.ground.lamb.hybrid_point_load" in scan(sample, "vsoil.ground")
