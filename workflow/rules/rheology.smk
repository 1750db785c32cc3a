# Stage 2: rheology (Keedwell a, B, m) from the case's soil tests, Appendices A-C. A quarter-car
# case's fits are a stage of its job (linear.smk); this rule fits a machine case's soil tests.


rule rheology:
    input:
        tests=rheology_test_files,
        code=code("rheology.py"),
    output:
        f"{RESULTS}/{{case}}/rheology.nc",
    wildcard_constraints:
        case=cases_pattern([c for c in MACHINE_CASES if CASES[c].get("rheology_tests")]),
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


# The rheology figures (Fig. A3, Euler convergence, the fits) are drawn by rule `figure` (report.smk).
