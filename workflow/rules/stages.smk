# Helpers of the merged rules (functions only: Snakemake's linter wants no functions beside rules).
#
# Stages that always run together are one job: workflow/scripts/stages.py runs their scripts
# one after another in one process, each unchanged and with its own input, output, params and
# log, so the interpreter and the imports (most of a short job's CPU) are paid once per job.
def stage(script, *, input=None, output=None, params=None, log=None):
    """One stage of a merged rule: its script (in workflow/scripts/) and what it sees as
    ``snakemake.input``, ``.output``, ``.params`` and ``.log`` (dicts give names, lists positions)."""
    return {"script": script, "input": input or {}, "output": output or [], "params": params or {},
            "log": log or []}


def stage_code(*scripts):
    """The code inputs of a merged rule: the vsoil modules its runner and stage scripts import."""
    return sorted(set(code("stages.py")).union(*(code(script) for script in scripts)))


def cases_pattern(cases):
    """A wildcard constraint matching exactly these case names."""
    return "|".join(cases) if cases else "__none__"


# --- the stages of each merged rule ---------------------------------------------------------
#: The optional stage groups of a quarter-car case's job, in the order they run. A case's job
#: always runs characterize -> linear -> wayside; then, for the cases that have them, the
#: rheology fits (soil tests), the non-linear solve with Fig. 12 and the grid study, the
#: time-domain passage with its recording and screenshot, and the multi-pass rut curve.
CASE_EXTRAS = ("rheology", "nonlinear", "passage", "multipass")


def case_extras(case):
    """The optional stage groups (:data:`CASE_EXTRAS`) the quarter-car case ``case`` runs."""
    present = {"rheology": bool(CASES[case].get("rheology_tests")), "nonlinear": case in NONLINEAR_CASES,
               "passage": case in PASSAGE_CASES, "multipass": case in MULTIPASS_CASES}
    return tuple(x for x in CASE_EXTRAS if present[x])


def case_kinds():
    """{extras: [cases]}: the quarter-car cases grouped by the stages their job runs. A rule's
    outputs are fixed patterns, so each group present in the study is a rule of its own
    (linear.smk): `linear` for the cases with no optional stage, `linear_<extra>_...` else."""
    kinds = {}
    for case in LINEAR_CASES:
        kinds.setdefault(case_extras(case), []).append(case)
    return kinds


def case_rule_name(extras):
    """The name of the rule of the cases with these optional stage groups."""
    return "_".join(("linear",) + extras)


def case_scripts(extras):
    """The stage scripts of a case's job with these optional stage groups."""
    scripts = ["characterize.py", "linear.py", "wayside.py"]
    groups = {"rheology": ["rheology.py"], "nonlinear": ["nonlinear.py", "fig12.py", "bin_width.py"],
              "passage": ["passage.py", "recording.py", "screenshot.py"], "multipass": ["multipass.py"]}
    for extra in extras:
        scripts += groups[extra]
    return scripts


def case_outputs(extras):
    """The named outputs of a case's job (patterns in {case}; figures as report items)."""
    res, rep = f"{RESULTS}/{{case}}", f"{REPORTS}/{{case}}"
    out = {"soil": f"{res}/soil.nc", "linear": f"{res}/linear.nc", "wayside": f"{res}/wayside.nc"}
    if "rheology" in extras:
        out["rheology"] = f"{res}/rheology.nc"
    if "nonlinear" in extras:
        out["nonlinear"] = f"{res}/nonlinear.nc"
        out["fig12"] = report(f"{rep}/fig12.png", caption="../report/fig12.rst", category="Non-linear model",
                              subcategory="{case}")
        out["table"] = report(f"{rep}/bin_width.csv", caption="../report/bin_width.rst",
                              category="Non-linear model", subcategory="{case}")
        out["figure"] = report(f"{rep}/bin_width.png", caption="../report/bin_width.rst",
                               category="Non-linear model", subcategory="{case}")
    if "passage" in extras:
        out["passage"] = f"{res}/passage.nc"
        out["recording"] = f"{res}/passage.rrd"
        out["screenshot"] = report(f"{rep}/recording.png", caption="../report/recording.rst",
                                   category="Time-domain passage", subcategory="{case}")
    if "multipass" in extras:
        out["multipass"] = f"{res}/multipass.nc"
    return out


def case_logs(extras):
    """The log of every stage of a case's job, in the order of :func:`case_scripts`."""
    names = {"characterize.py": "characterize", "linear.py": "linear", "wayside.py": "wayside",
             "rheology.py": "rheology", "nonlinear.py": "nonlinear", "fig12.py": "fig12",
             "bin_width.py": "bin_width", "passage.py": "passage", "recording.py": "recording",
             "screenshot.py": "screenshot", "multipass.py": "multipass"}
    return [f"logs/{NAME}/{{case}}/{names[s]}.log" for s in case_scripts(extras)]


def case_stages(wildcards):
    """The stages of one quarter-car case, in one job: characterize -> linear -> wayside, then its
    optional groups (:func:`case_extras`): rheology; nonlinear -> Fig. 12 -> grid study;
    passage -> recording -> screenshot; multi-pass rut curve."""
    case = wildcards.case
    extras = case_extras(case)
    res, rep, logs = f"{RESULTS}/{case}", f"{REPORTS}/{case}", f"logs/{NAME}/{case}"
    params = {"case": case_json(wildcards)}
    rheology = rheology_output(wildcards)
    stages = [
        stage("characterize.py", output=[f"{res}/soil.nc"], params=params, log=[f"{logs}/characterize.log"]),
        stage("linear.py", input={"soil": f"{res}/soil.nc"}, output=[f"{res}/linear.nc"], params=params,
              log=[f"{logs}/linear.log"]),
        stage("wayside.py", input={"linear": f"{res}/linear.nc"}, output=[f"{res}/wayside.nc"], params=params,
              log=[f"{logs}/wayside.log"]),
    ]
    if "rheology" in extras:
        stages.append(stage("rheology.py", input={"tests": rheology_test_files(wildcards)},
                            output=[f"{res}/rheology.nc"], params={**params, "base": CONFIG_DIR},
                            log=[f"{logs}/rheology.log"]))
    if "nonlinear" in extras:
        stages += [
            stage("nonlinear.py", input={"linear": f"{res}/linear.nc", "rheology": rheology},
                  output=[f"{res}/nonlinear.nc"], params=params, log=[f"{logs}/nonlinear.log"]),
            stage("fig12.py", input={"linear": f"{res}/linear.nc", "nonlinear": f"{res}/nonlinear.nc"},
                  output=[f"{rep}/fig12.png"], log=[f"{logs}/fig12.log"]),
            stage("bin_width.py", input={"nonlinear": f"{res}/nonlinear.nc"},
                  output={"table": f"{rep}/bin_width.csv", "figure": f"{rep}/bin_width.png"}, params=params,
                  log=[f"{logs}/bin_width.log"]),
        ]
    if "passage" in extras:
        stages += [
            stage("passage.py", output=[f"{res}/passage.nc"], params=params, log=[f"{logs}/passage.log"]),
            stage("recording.py", input={"data": f"{res}/passage.nc"}, output=[f"{res}/passage.rrd"],
                  log=[f"{logs}/recording.log"]),
            stage("screenshot.py", input={"recording": f"{res}/passage.rrd"}, output=[f"{rep}/recording.png"],
                  log=[f"{logs}/screenshot.log"]),
        ]
    if "multipass" in extras:
        stages.append(stage("multipass.py", input={"rheology": rheology}, output=[f"{res}/multipass.nc"],
                            params=params, log=[f"{logs}/multipass.log"]))
    return stages


def figure_scripts():
    """The stage scripts of the study's figure job (report.smk), in the order they run: the
    figures, wayside, rheology and passage figures, then, in a study with claims, the passage
    rows of the claims and the claims table."""
    scripts = ["figure.py", "wayside_figure.py"]
    scripts += ["rheology_figure.py"] if RHEOLOGY_FIGURES else []
    scripts += ["passage_figure.py"] if PASSAGE_CASES else []
    scripts += ["passage_claims.py", "claims.py"] if STUDY.get("claims") else []
    return scripts


def figure_logs():
    """The log of every stage of the figure job, in the order of :func:`figure_scripts`."""
    names = {"figure.py": "figures", "wayside_figure.py": "wayside_figure", "rheology_figure.py": "rheology_figure",
             "passage_figure.py": "passage_figure", "passage_claims.py": "passage_claims", "claims.py": "claims"}
    return [f"logs/{NAME}/{names[s]}.log" for s in figure_scripts()]


def claims_job_inputs(wildcards):
    """What the claims stages of the figure job read from other jobs: the claims cases' linear
    solves and REF-CLAY's rheology, non-linear and wayside datasets and Fig. 12 (the paper figures
    they check are drawn in the same job)."""
    if not STUDY.get("claims"):
        return []
    own = {f"{REPORTS}/{fig}.png" for fig in figure_specs()} | {
        f"{REPORTS}/{case}/rheology_{kind}.png" for case, kind in RHEOLOGY_FIGURES}
    files = expand(f"{RESULTS}/{{case}}/linear.nc", case=sorted(set(STUDY["claims"].values())))
    files += claims_rheology_input(wildcards) + claims_nonlinear_input(wildcards) + claims_wayside_input(wildcards)
    files += [f for f in claims_figure_inputs(wildcards) if f not in own]
    return sorted(set(files))


def figure_stages(wildcards):
    """The study's figures, the wayside, rheology, passage and multi-pass figures and, in a study
    with claims, the passage rows of the claims and the claims table, in one job."""
    stages = [
        stage("figure.py", input={"data": expand(f"{RESULTS}/{{case}}/linear.nc", case=figure_cases())},
              output=[f"{REPORTS}/{fig}.png" for fig in figure_specs()],
              params={"figures": list(figure_specs()), "specs": json.dumps(figure_specs(), sort_keys=True),
                      "cases": figure_cases()},
              log=[f"logs/{NAME}/figures.log"]),
        stage("wayside_figure.py", input={"data": expand(f"{RESULTS}/{{case}}/wayside.nc", case=LINEAR_CASES)},
              output=[f"{REPORTS}/{case}/wayside_{kind}.png" for case, kind in WAYSIDE_FIGURES],
              params={"figures": WAYSIDE_FIGURES}, log=[f"logs/{NAME}/wayside_figure.log"]),
    ]
    if RHEOLOGY_FIGURES:
        stages.append(stage(
            "rheology_figure.py",
            input={"data": sorted({f"{RESULTS}/{case}/rheology.nc" for case, _ in RHEOLOGY_FIGURES})},
            output=[f"{REPORTS}/{case}/rheology_{kind}.png" for case, kind in RHEOLOGY_FIGURES],
            params={"figures": RHEOLOGY_FIGURES}, log=[f"logs/{NAME}/rheology_figure.log"]))
    if PASSAGE_CASES:
        stages.append(stage(
            "passage_figure.py",
            input={"data": expand(f"{RESULTS}/{{case}}/passage.nc", case=PASSAGE_CASES),
                   "multipass": expand(f"{RESULTS}/{{case}}/multipass.nc", case=MULTIPASS_CASES)},
            output={"passage": [f"{REPORTS}/{case}/passage.png" for case in PASSAGE_CASES],
                    "multipass": [f"{REPORTS}/{case}/multipass.png" for case in MULTIPASS_CASES]},
            params={"cases": PASSAGE_CASES, "multipass_cases": MULTIPASS_CASES},
            log=[f"logs/{NAME}/passage_figure.log"]))
    if STUDY.get("claims"):
        claims = json.dumps(STUDY["claims"], sort_keys=True)
        cases = json.dumps(CASES, sort_keys=True)
        stages += [
            stage("passage_claims.py", output=[f"{RESULTS}/passage_claims.json"],
                  params={"claims": claims, "cases": cases}, log=[f"logs/{NAME}/passage_claims.log"]),
            stage("claims.py",
                  input={"data": expand(f"{RESULTS}/{{case}}/linear.nc", case=sorted(set(STUDY["claims"].values()))),
                         "rheology": claims_rheology_input(wildcards), "nonlinear": claims_nonlinear_input(wildcards),
                         "wayside": claims_wayside_input(wildcards), "figures": claims_figure_inputs(wildcards),
                         "passage": f"{RESULTS}/passage_claims.json"},
                  output={"md": f"{REPORTS}/claims.md", "csv": f"{REPORTS}/claims.csv"},
                  params={"claims": claims, "cases": cases,
                          "figures": json.dumps(figure_specs(), sort_keys=True)},
                  log=[f"logs/{NAME}/claims.log"]),
        ]
    return stages


def sweep_chunk_points(wildcards):
    """The chunk's points as JSON: name, coordinates and validated case of each."""
    return json.dumps([{"point": p, "coords": SWEEP[p][0], "case": SWEEP[p][1]}
                       for p in SWEEP_CHUNKS[wildcards.chunk]], sort_keys=True)


# --- the no-op run ----------------------------------------------------------------------------
def _params_check_without_pandas():
    """Compare the jobs' params with the recorded ones without importing pandas.

    Snakemake (9.x, ``PersistenceBase._serialize_param``) serializes every job's params through
    pandas' object hashing whenever pandas is installed, so each run that checks for changed
    params imports pandas (~0.5 s CPU, a third of what a no-op run adds to Snakemake's start-up)
    though no parameter of this workflow is a pandas object (all are str, numbers, lists, dicts).
    For such values its pandas serializer returns its builtin one's result, so using the builtin
    one directly records and compares exactly the same strings. If Snakemake's internals differ
    from this, nothing is changed."""
    try:
        from snakemake.persistence import PersistenceBase
    except ImportError:
        return
    if isinstance(PersistenceBase.__dict__.get("_serialize_param"), property) and callable(
            getattr(PersistenceBase, "_serialize_param_builtin", None)):
        PersistenceBase._serialize_param = property(lambda self: self._serialize_param_builtin)


_params_check_without_pandas()
