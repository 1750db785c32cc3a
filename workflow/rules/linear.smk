# A quarter-car case's job: stage 1 (soil characterization, eqs 1-9), stage 3 (linear solve,
# eqs 10-33) and stage 5 (wayside maps, Section 4), then, for the cases that have them, stage 2
# (rheology fits from the soil tests, App. A-C), stage 4 (the non-linear solve, eqs 36-46, with
# Fig. 12 and the grid study) and stage 6 (the time-domain passage with its rerun recording and
# screenshot, and the multi-pass rut curve): one job, one process (workflow/scripts/stages.py).
#
# The trade: a job's interpreter and imports (numpy, SciPy, xarray, matplotlib, rerun: 1-3 s of
# CPU) are paid once per case instead of once per stage, and the other cases' jobs are untouched
# when one case changes (each case is its own job: a site study with many cases reruns only the
# cases whose block changed, and the study's figure job, which reads them all). The price is
# within a case: a change of any part of its block (its `passage:` block, say) or of the code of
# any of its stages reruns all of the case's stages (its linear solve, ~1 s, with the passage, the
# longest one); and a stage that fails fails the case's job: Snakemake removes all of its outputs,
# those of the stages that had finished too, and the rerun starts again from the soil. A rule's
# outputs are fixed patterns, so the cases are grouped by the optional stages they run
# (stages.smk: case_kinds), one rule per group present in the study: `linear` for the cases with
# none, `linear_rheology_nonlinear_passage_multipass` for the paper's REF-CLAY, ...


include: "stages.smk"


# a machine case's soil alone (the machine stages of machine.smk read it)
rule characterize:
    input:
        code=code("characterize.py"),
    output:
        f"{RESULTS}/{{case}}/soil.nc",
    wildcard_constraints:
        case=cases_pattern(MACHINE_CASES),
    params:
        case=case_json,
    priority: 6
    log:
        f"logs/{NAME}/{{case}}/characterize.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/characterize.py"


for _extras, _cases in case_kinds().items():

    rule:
        name:
            case_rule_name(_extras)
        input:
            tests=rheology_test_files,
            code=stage_code(*case_scripts(_extras)),
        output:
            **case_outputs(_extras),
        wildcard_constraints:
            case=cases_pattern(_cases),
        params:
            stages=case_stages,
        # the passages are the longest jobs: first
        priority: 10 if "passage" in _extras else 6
        log:
            *case_logs(_extras),
        conda:
            "../envs/vsoil.yaml"
        script:
            "../scripts/stages.py"
