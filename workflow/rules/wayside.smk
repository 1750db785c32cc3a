# Stage 5: wayside vibration maps and attenuation with distance (Section 4, eq 47, Lamb's problem).


rule wayside:
    input:
        linear=f"{RESULTS}/{{case}}/linear.nc",
        code=code("wayside.py"),
    output:
        f"{RESULTS}/{{case}}/wayside.nc",
    params:
        case=case_json,
    log:
        f"logs/{NAME}/{{case}}/wayside.log",
    script:
        "../scripts/wayside.py"


rule wayside_figure:
    input:
        data=f"{RESULTS}/{{case}}/wayside.nc",
        code=code("wayside_figure.py"),
    output:
        report(f"{REPORTS}/{{case}}/wayside_{{wkind}}.png", caption="../report/wayside.rst",
               category="Wayside vibration (Section 4)", subcategory="{case}"),
    log:
        f"logs/{NAME}/{{case}}/wayside_{{wkind}}.log",
    script:
        "../scripts/wayside_figure.py"
