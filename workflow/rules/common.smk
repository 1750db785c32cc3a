# Configuration: load the paper study only when no --configfile was given (a
# `configfile:` directive would be deep-merged under a site config and leak the
# paper's cases into it), then validate it with vsoil's JSON schema and physics
# checks before any job is scheduled.
#
# Every snakemake call parses this file (a no-op run, --lint, --report, a cluster job), so
# it keeps two caches under .snakemake/vsoil/ of the working directory: the import graph of
# the workflow scripts (for `code()`) and the validated study. The import graph is keyed by
# the size and mtime of each script and module. The validated study is keyed by the config
# texts, the SHA-256 of the bytes of every file the config references (each `file:` entry,
# globs expanded, every record's geometry sidecars, present or not:
# vsoil.study.validation_files), and the size and mtime of the vsoil modules that validate
# it, so editing, corrupting, adding or removing a record or a sidecar revalidates; an
# invalid config is never cached and fails, naming the key, on every run.
import functools
import hashlib
import json
import os
import re
import sys
from pathlib import Path

DEFAULT_CONFIG = "config/config.yaml"

# Snakemake's own YAML loading reads 8.0e5 as a string and accepts duplicated keys,
# so the config files are (re)read with vsoil's loader; several --configfile files are
# deep-merged in order, as Snakemake does.
CONFIG_FILES = [str(p) for p in (workflow.overwrite_configfiles or [DEFAULT_CONFIG])]
CONFIG_SOURCE = ", ".join(CONFIG_FILES)
# data files named in a config (soil tests) are relative to the directory of that config
CONFIG_DIR = str(Path(CONFIG_FILES[-1]).resolve().parent)

ROOT_DIR = Path(workflow.basedir)
SCRIPTS_DIR = ROOT_DIR / "workflow" / "scripts"
CACHE_DIR = Path(".snakemake") / "vsoil"
# for workflow/envs/vsoil.post-deploy.sh (--use-conda): the repository to pip-install vsoil from
os.environ.setdefault("VSOIL_ROOT", str(ROOT_DIR))


def _stamp(path):
    """(size, mtime_ns) of a file, or None if it is missing: the cache keys."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    return [st.st_size, st.st_mtime_ns]


def _read_cache(name):
    try:
        return json.loads((CACHE_DIR / name).read_text())
    except (OSError, ValueError):
        return None


def _write_cache(name, data):
    """Write atomically (another snakemake may read it); a read-only tree just goes uncached.
    Keys keep their order: the order of the cases is the order of the jobs' parameters."""
    try:
        CACHE_DIR.mkdir(parents=True, exist_ok=True)
        tmp = CACHE_DIR / f".{name}.{os.getpid()}.tmp"
        tmp.write_text(json.dumps(data))
        os.replace(tmp, CACHE_DIR / name)
    except (OSError, TypeError, ValueError):
        pass


# --- code inputs: the vsoil modules a script runs, from its import graph ---------------------

_IMPORTS_CACHE = "imports.json"
_imports = _read_cache(_IMPORTS_CACHE) or {}
_imports_dirty = False


@functools.cache
def _module_file(name):
    """The source file of the vsoil module ``name`` (dotted), or None if it is not one
    (cached: the closures of the ~30 scripts ask for the same few hundred names ~7000 times)."""
    base = ROOT_DIR.joinpath(*name.split("."))
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


# the first line of an import statement (at any indentation: lazy imports in functions count)
_IMPORT_LINE = re.compile(r"^[ \t]*(?:from[ \t]+[\w.]+[ \t]+import\b|import[ \t]+[\w.])", re.M)


def _parse_imports(path, package):
    """Dotted names of the vsoil modules imported anywhere in ``path`` (lazy imports included).

    Only the import statements are parsed, not the whole module (a clean run scans the ~140
    modules the scripts reach: a full parse of each took ~0.4 s of the scheduler's CPU, this
    ~0.03 s): every line that starts like one, with its parenthesized or backslash-continued
    lines, comments dropped, parsed alone; a line that is no statement (prose in a docstring)
    fails to parse and is skipped. tests/test_workflow.py checks the result against a walk of
    each module's full syntax tree, for every vsoil module and workflow script."""
    import ast

    text = path.read_text()
    lines = text.split("\n")
    names = set()
    for first in sorted({text.count("\n", 0, m.start()) for m in _IMPORT_LINE.finditer(text)}):
        parts, depth, i = [], 0, first
        while i < len(lines):
            code = lines[i].split("#", 1)[0]
            parts.append(code)
            depth += code.count("(") - code.count(")")
            i += 1
            if depth <= 0 and not code.rstrip().endswith("\\"):
                break
        try:
            body = ast.parse("\n".join(parts).strip()).body
        except SyntaxError:
            continue
        for node in body:
            if isinstance(node, ast.Import):
                names.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    pkg = package.split(".")
                    base = ".".join(pkg[: len(pkg) - node.level + 1])
                    mod = f"{base}.{node.module}" if node.module else base
                else:
                    mod = node.module
                names.add(mod)
                names.update(f"{mod}.{a.name}" for a in node.names)
    return sorted(n for n in names if n == "vsoil" or n.startswith("vsoil."))


@functools.cache
def _imported_modules(path, package):
    """:func:`_parse_imports`, cached across runs by the file's size and mtime."""
    global _imports_dirty
    key, stamp = f"{path}|{package}", _stamp(path)
    entry = _imports.get(key)
    if entry is None or entry[0] != stamp:
        entry = _imports[key] = [stamp, _parse_imports(path, package)]
        _imports_dirty = True
    return entry[1]


@functools.cache
def _import_closure(path, package=""):
    """The vsoil source files ``path`` runs: its imports, followed through vsoil."""
    seen, todo = set(), [(Path(path), package)]
    while todo:
        path, package = todo.pop()
        for name in _imported_modules(path, package):
            file = _module_file(name)
            if file is None or file in seen:
                continue
            seen.add(file)
            pkg = name if file.name == "__init__.py" else name.rpartition(".")[0]
            todo.append((file, pkg))
    return tuple(sorted(str(p) for p in seen))


def code(script):
    """The vsoil source files a workflow script runs (its import graph, followed through vsoil),
    as rule inputs, so that editing a module reruns exactly the rules that use it."""
    return list(_import_closure(SCRIPTS_DIR / script))


def _save_imports():
    if _imports_dirty:
        _write_cache(_IMPORTS_CACHE, _imports)


# --- the validated study ----------------------------------------------------------------------


_VALIDATION_CODE = ROOT_DIR / "vsoil" / "study" / "validation.py"
_SCHEMA = ROOT_DIR / "vsoil" / "study" / "schemas" / "config.schema.yaml"
_STUDY_CACHE = "study.json"


def _study_key(texts, raw):
    """What validation depends on: the config texts, the bytes of every file they reference
    (globs expanded, sidecars included), vsoil's validation code (validation.py and everything
    it imports, lazily too) and the libraries it runs."""
    import importlib.util

    from vsoil.study.validation_files import content_digest

    files = [str(_VALIDATION_CODE), str(_SCHEMA), str(_VALIDATION_CODE.with_name("validation_files.py")),
             *_import_closure(_VALIDATION_CODE, "vsoil.study")]
    libs = {}
    for lib in ("numpy", "scipy", "yaml", "jsonschema"):
        spec = importlib.util.find_spec(lib)
        libs[lib] = _stamp(spec.origin) if spec and spec.origin else None
    key = {"configs": list(zip(CONFIG_FILES, texts)), "source": CONFIG_SOURCE, "base": CONFIG_DIR,
           "files": {f: _stamp(f) for f in files},
           "data": content_digest(raw, CONFIG_DIR), "libs": libs, "python": sys.version}
    return hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()


def _load_study():
    """(raw merged config, validated study, sweep points), from the cache when nothing changed."""
    try:
        texts = [Path(p).read_text() for p in CONFIG_FILES]
    except OSError:
        texts = None  # load_yaml names the unreadable file below
    if texts is not None:
        cached = _read_cache(_STUDY_CACHE)
        if cached and "raw" in cached and cached.get("key") == _study_key(texts, cached["raw"]):
            return cached["raw"], cached["study"], {k: tuple(v) for k, v in cached["sweep"].items()}
    from vsoil.study.config import ConfigError
    from vsoil.study.validation import prepare_study

    try:
        # merged without aliasing, validated once (sweep points included), budgets checked
        raw, study, sweep = prepare_study(CONFIG_FILES, base=CONFIG_DIR)
    except ConfigError as exc:
        sys.stderr.write(f"vsoil: invalid configuration\n{exc}\n")
        sys.exit(1)
    if texts is not None:
        data = {"raw": raw, "study": study, "sweep": {k: list(v) for k, v in sweep.items()}}
        if _plain_json(data):  # a cache hit must give exactly these objects back
            _write_cache(_STUDY_CACHE, {"key": _study_key(texts, raw), **data})
    return raw, study, sweep


def _plain_json(obj):
    """Whether ``obj`` comes back from JSON as an equal object of the same types."""
    if isinstance(obj, dict):
        return all(type(k) is str and _plain_json(v) for k, v in obj.items())
    if type(obj) is list:
        return all(_plain_json(v) for v in obj)
    if type(obj) is float:
        return obj == obj and abs(obj) != float("inf")
    return obj is None or type(obj) in (str, int, bool)


_raw, STUDY, SWEEP = _load_study()
config.clear()
config.update(_raw)
for _name, _case in STUDY["cases"].items():  # model-validity flags, before any job (also in every dataset)
    for _warning in _case.get("derived", {}).get("validity", []):
        sys.stderr.write(f"vsoil: warning: cases.{_name}.{_warning}\n")
for _script in sorted(SCRIPTS_DIR.glob("*.py")):
    _import_closure(_script)
_save_imports()

NAME = STUDY["study"]
CASES = STUDY["cases"]
# whole-machine cases (`machine:` instead of `vehicle:`): only the machine stages (machine.smk);
# the linear, wayside, passage and non-linear stages solve the quarter car of the other cases
MACHINE_CASES = [c for c in CASES if "machine" in CASES[c]]
LINEAR_CASES = [c for c in CASES if c not in MACHINE_CASES]
RESULTS = f"results/{NAME}"
REPORTS = f"reports/{NAME}"


def figure_specs():
    """Figures to draw: the config's `figures:` or, for a site study, two per case."""
    if STUDY.get("figures"):
        return STUDY["figures"]
    specs = {}
    for case in LINEAR_CASES:
        specs[f"{case}_displacements"] = {"kind": "displacements", "cases": [case], "title": case}
        specs[f"{case}_stiffness"] = {"kind": "stiffness", "cases": [case], "title": case}
    return specs


def figure_cases():
    """The cases the figures draw, each once, in order of first use."""
    return list(dict.fromkeys(case for spec in figure_specs().values() for case in spec["cases"]))


def sweep_case_json(wildcards):
    return json.dumps(SWEEP[wildcards.point][1], sort_keys=True)


def sweep_coords_json(wildcards):
    return json.dumps(SWEEP[wildcards.point][0], sort_keys=True)


def case_json(wildcards):
    return json.dumps(CASES[wildcards.case], sort_keys=True)


def rheology_kinds(case):
    """Rheology figures a case's soil tests support."""
    tests = CASES[case].get("rheology_tests", {})
    kinds = []
    if "proctor" in tests and "rheology" in CASES[case]:
        kinds += ["fig_a3", "proctor_convergence"]
    if "oedometer" in tests:
        kinds.append("oedometer_fit")
    if "seismic" in tests:
        kinds.append("seismic_fit")
    return kinds


def rheology_test_files(wildcards):
    tests = CASES[wildcards.case].get("rheology_tests", {})
    return [str(Path(CONFIG_DIR) / tests[k]["file"]) for k in ("oedometer", "seismic") if k in tests]


def claims_rheology_input(wildcards):
    """The REF-CLAY rheology dataset, when the study has one (App. A-C claims)."""
    ref = STUDY.get("claims", {}).get("REF-CLAY")
    if ref and CASES[ref].get("rheology_tests"):
        return [f"{RESULTS}/{ref}/rheology.nc"]
    return []


def claims_nonlinear_input(wildcards):
    """REF-CLAY's non-linear dataset and grid study (Section 3 claims), when it has rheology."""
    ref = STUDY.get("claims", {}).get("REF-CLAY")
    if ref and ref in NONLINEAR_CASES:
        return [f"{RESULTS}/{ref}/nonlinear.nc", f"{REPORTS}/{ref}/bin_width.csv"]
    return []


def rheology_output(wildcards):
    """The case's rheology dataset (stage order: rheology before the non-linear solve)."""
    return [f"{RESULTS}/{wildcards.case}/rheology.nc"] if CASES[wildcards.case].get("rheology_tests") else []


# (a machine case's rheology is the compaction law of its time-domain passage only)
NONLINEAR_CASES = [c for c in CASES if "rheology" in CASES[c] and c not in MACHINE_CASES]
# cases with a layered profile ensemble from their survey (soil.seismic_survey.inversion)
SURVEY_CASES = [c for c in CASES if CASES[c].get("derived", {}).get("soil", {}).get("survey")]
# cases on layered ground: a survey ensemble or soil.layers
# (a machine case on soil.layers solves the machine on its profile in the machine stage instead)
LAYERED_CASES = [c for c in CASES if (c in SURVEY_CASES or CASES[c]["soil"].get("layers")) and c not in MACHINE_CASES]
# machine cases on soil.layers: the machine stage without its wayside field (rule machine_layered)
LAYERED_MACHINE_CASES = [c for c in MACHINE_CASES if CASES[c]["soil"].get("layers")]


def survey_records(wildcards):
    """The field records of a case's survey and the geometry sidecars beside them (absolute paths,
    resolved from the config's directory): all the files the survey job reads, so editing,
    adding or removing one reruns it."""
    from vsoil.study.validation_files import existing_sidecars

    files = CASES[wildcards.case]["derived"]["soil"]["survey"]["files"]
    return files + [str(s) for f in files for s in existing_sidecars(f)]
PASSAGE_CASES = [c for c in CASES if "passage" in CASES[c] and c not in MACHINE_CASES]
# machine cases with a passage block: the time-domain machine passage (machine.smk)
MACHINE_PASSAGE_CASES = [c for c in MACHINE_CASES if "passage" in CASES[c]]
# cases with a multi-pass rut curve: a passage with rheology and pass_curve > 0
MULTIPASS_CASES = [c for c in PASSAGE_CASES if "rheology" in CASES[c] and CASES[c]["passage"]["pass_curve"] > 0]
# (case, kind) of every rheology and wayside figure; one job draws each list
RHEOLOGY_FIGURES = [(c, kind) for c in CASES if CASES[c].get("rheology_tests") for kind in rheology_kinds(c)]
WAYSIDE_FIGURES = [(c, kind) for c in LINEAR_CASES for kind in ("map", "attenuation")]


def claims_wayside_input(wildcards):
    """REF-CLAY's wayside dataset (Section 4 claims)."""
    ref = STUDY.get("claims", {}).get("REF-CLAY")
    return [f"{RESULTS}/{ref}/wayside.nc"] if ref else []


def claims_figure_inputs(wildcards):
    """The paper figures the figure rows (F4-F8, F12, FA3) compare with the paper's."""
    ref = STUDY.get("claims", {}).get("REF-CLAY")
    out = [f"{REPORTS}/{fig}.png" for fig in figure_specs()] if STUDY.get("claims") else []
    if ref and ref in NONLINEAR_CASES:
        out.append(f"{REPORTS}/{ref}/fig12.png")
    if ref and "fig_a3" in rheology_kinds(ref):
        out.append(f"{REPORTS}/{ref}/rheology_fig_a3.png")
    return out


def all_outputs():
    out = expand(f"{RESULTS}/{{case}}/linear.nc", case=LINEAR_CASES)
    for case in CASES:
        if CASES[case].get("rheology_tests"):
            out.append(f"{RESULTS}/{case}/rheology.nc")
            out += [f"{REPORTS}/{case}/rheology_{kind}.png" for kind in rheology_kinds(case)]
    out += expand(f"{REPORTS}/{{fig}}.png", fig=figure_specs())
    for case in LINEAR_CASES:
        out += [f"{RESULTS}/{case}/wayside.nc", f"{REPORTS}/{case}/wayside_map.png",
                f"{REPORTS}/{case}/wayside_attenuation.png"]
    for case in MACHINE_CASES:
        out += [f"{RESULTS}/{case}/machine.nc", f"{REPORTS}/{case}/machine.png"]
        if case not in LAYERED_MACHINE_CASES:
            out.append(f"{REPORTS}/{case}/machine_wayside.png")
        if "inflation_sweep" in CASES[case]["machine"] or "sweep" in CASES[case]["machine"]:
            out.append(f"{REPORTS}/{case}/machine_pressure.png")
        if case in MACHINE_PASSAGE_CASES:
            out += [f"{RESULTS}/{case}/machine_passage.nc", f"{REPORTS}/{case}/machine_passage.png",
                    f"{RESULTS}/{case}/machine_passage.rrd"]
    for case in (c for c in CASES if "passage_map" in CASES[c]):
        out += [f"{RESULTS}/{case}/passage_map.nc", f"{REPORTS}/{case}/passage_map.png",
                f"{REPORTS}/{case}/passage_map.md"]
    for case in SURVEY_CASES:
        out += [f"{RESULTS}/{case}/survey.nc", f"{REPORTS}/{case}/dispersion.png",
                f"{REPORTS}/{case}/profile_ensemble.png"]
    for case in LAYERED_CASES:
        out += [f"{RESULTS}/{case}/layered.nc", f"{REPORTS}/{case}/layered_bands.png"]
    for case in PASSAGE_CASES:
        out += [f"{RESULTS}/{case}/passage.nc", f"{RESULTS}/{case}/passage.rrd",
                f"{REPORTS}/{case}/passage.png", f"{REPORTS}/{case}/recording.png"]
        if case in MULTIPASS_CASES:
            out += [f"{RESULTS}/{case}/multipass.nc", f"{REPORTS}/{case}/multipass.png"]
    for case in NONLINEAR_CASES:
        out += [f"{RESULTS}/{case}/nonlinear.nc", f"{REPORTS}/{case}/fig12.png",
                f"{REPORTS}/{case}/bin_width.png", f"{REPORTS}/{case}/bin_width.csv"]
    if SWEEP:
        out += [f"{RESULTS}/sweep.nc", f"{REPORTS}/sweep.png"]
    out += [f"{REPORTS}/config_used.yaml", f"{REPORTS}/software_versions.txt"]
    if STUDY.get("claims"):
        out += [f"{REPORTS}/claims.md", f"{REPORTS}/claims.csv"]
    _check_output_paths(out)
    return out


def _check_output_paths(paths):
    """Every output lies under results/<study>/ or reports/<study>/ (names are full-match
    checked by the config layer; this is the last word before any job)."""
    roots = [Path(RESULTS).resolve(), Path(REPORTS).resolve()]
    for path in paths:
        resolved = Path(path).resolve()
        if not any(resolved.is_relative_to(root) for root in roots) or ".." in Path(path).parts:
            sys.stderr.write(f"vsoil: invalid configuration\noutput {path!r} would lie outside "
                             f"{RESULTS}/ and {REPORTS}/\n")
            sys.exit(1)


wildcard_constraints:
    case="|".join(CASES) if CASES else "__none__",
    point="[A-Za-z0-9_.-]+",
