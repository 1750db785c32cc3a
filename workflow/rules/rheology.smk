# Stage 2: rheology (Keedwell a, B, m) from the case's soil tests, Appendices A-C.


rule rheology:
    input:
        soil=f"{RESULTS}/{{case}}/soil.nc",
        tests=rheology_test_files,
        code=code("rheology.py"),
    output:
        f"{RESULTS}/{{case}}/rheology.nc",
    params:
        case=case_json,
        base=CONFIG_DIR,
    log:
        f"logs/{NAME}/{{case}}/rheology.log",
    script:
        "../scripts/rheology.py"


rule rheology_figure:
    input:
        data=f"{RESULTS}/{{case}}/rheology.nc",
        code=code("rheology_figure.py"),
    output:
        report(
            f"{REPORTS}/{{case}}/rheology_{{kind}}.png",
            caption="../report/rheology.rst",
            category="Rheology (App. A-C)",
            subcategory="{case}",
        ),
    log:
        f"logs/{NAME}/{{case}}/rheology_{{kind}}.log",
    script:
        "../scripts/rheology_figure.py"
