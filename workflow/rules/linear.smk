# Stage 1 (soil characterization, eqs 1-9) and stage 3 (linear solve, eqs 10-33).


rule characterize:
    # a few seconds, and the rheology -> multi-pass chain (the longest) starts from it
    input:
        code=code("characterize.py"),
    output:
        f"{RESULTS}/{{case}}/soil.nc",
    params:
        case=case_json,
    priority: 6
    log:
        f"logs/{NAME}/{{case}}/characterize.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/characterize.py"


rule linear:
    input:
        soil=f"{RESULTS}/{{case}}/soil.nc",
        code=code("linear.py"),
    output:
        f"{RESULTS}/{{case}}/linear.nc",
    params:
        case=case_json,
    log:
        f"logs/{NAME}/{{case}}/linear.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/linear.py"
