# Stage 4: the non-linear (equivalent-linear, Fig. 11) solve, eqs 36-46, for cases with rheology.


rule nonlinear:
    input:
        linear=f"{RESULTS}/{{case}}/linear.nc",
        rheology=rheology_output,
        code=code("nonlinear.py"),
    output:
        f"{RESULTS}/{{case}}/nonlinear.nc",
    params:
        case=case_json,
    log:
        f"logs/{NAME}/{{case}}/nonlinear.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/nonlinear.py"


rule fig12:
    input:
        linear=f"{RESULTS}/{{case}}/linear.nc",
        nonlinear=f"{RESULTS}/{{case}}/nonlinear.nc",
        code=code("fig12.py"),
    output:
        report(f"{REPORTS}/{{case}}/fig12.png", caption="../report/fig12.rst", category="Non-linear model",
               subcategory="{case}"),
    log:
        f"logs/{NAME}/{{case}}/fig12.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/fig12.py"


rule bin_width:
    input:
        nonlinear=f"{RESULTS}/{{case}}/nonlinear.nc",
        code=code("bin_width.py"),
    output:
        table=report(f"{REPORTS}/{{case}}/bin_width.csv", caption="../report/bin_width.rst",
                     category="Non-linear model", subcategory="{case}"),
        figure=report(f"{REPORTS}/{{case}}/bin_width.png", caption="../report/bin_width.rst",
                      category="Non-linear model", subcategory="{case}"),
    params:
        case=case_json,
    log:
        f"logs/{NAME}/{{case}}/bin_width.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/bin_width.py"
