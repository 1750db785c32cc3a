# Stage 2: rheology (Keedwell a, B, m) from the case's soil tests, Appendices A-C.


rule rheology:
    # the Proctor fit is one of the longest jobs and the multi-pass curve waits for it: start it early
    input:
        soil=f"{RESULTS}/{{case}}/soil.nc",
        tests=rheology_test_files,
        code=code("rheology.py"),
    output:
        f"{RESULTS}/{{case}}/rheology.nc",
    params:
        case=case_json,
        base=CONFIG_DIR,
    priority: 5
    log:
        f"logs/{NAME}/{{case}}/rheology.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/rheology.py"


# One job draws every rheology figure of the study (Fig. A3, Euler convergence, the fits):
# a figure takes a fraction of a second, a job's interpreter and imports a few seconds.
if RHEOLOGY_FIGURES:

    rule rheology_figure:
        input:
            data=sorted({f"{RESULTS}/{case}/rheology.nc" for case, _ in RHEOLOGY_FIGURES}),
            code=code("rheology_figure.py"),
        output:
            [
                report(
                    f"{REPORTS}/{case}/rheology_{kind}.png",
                    caption=f"../report/rheology_{kind}.rst",
                    category="Rheology (App. A-C)",
                    subcategory=case,
                )
                for case, kind in RHEOLOGY_FIGURES
            ],
        params:
            figures=RHEOLOGY_FIGURES,
        log:
            f"logs/{NAME}/rheology_figure.log",
        conda:
            "../envs/vsoil.yaml"
        script:
            "../scripts/rheology_figure.py"
