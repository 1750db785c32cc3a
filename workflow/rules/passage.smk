# Stage 6: the time-domain passage (rut, ride), its rerun recording and a headless screenshot.


rule passage:
    input:
        linear=f"{RESULTS}/{{case}}/linear.nc",
        rheology=rheology_output,
        code=code("passage.py"),
    output:
        f"{RESULTS}/{{case}}/passage.nc",
    params:
        case=case_json,
    log:
        f"logs/{NAME}/{{case}}/passage.log",
    script:
        "../scripts/passage.py"


rule passage_figure:
    input:
        data=f"{RESULTS}/{{case}}/passage.nc",
        code=code("passage_figure.py"),
    output:
        report(f"{REPORTS}/{{case}}/passage.png", caption="../report/passage.rst",
               category="Time-domain passage", subcategory="{case}"),
    log:
        f"logs/{NAME}/{{case}}/passage_figure.log",
    script:
        "../scripts/passage_figure.py"


rule recording:
    input:
        data=f"{RESULTS}/{{case}}/passage.nc",
        code=code("recording.py"),
    output:
        f"{RESULTS}/{{case}}/passage.rrd",
    log:
        f"logs/{NAME}/{{case}}/recording.log",
    script:
        "../scripts/recording.py"


rule screenshot:
    input:
        recording=f"{RESULTS}/{{case}}/passage.rrd",
        code=code("screenshot.py"),
    output:
        report(f"{REPORTS}/{{case}}/recording.png", caption="../report/recording.rst",
               category="Time-domain passage", subcategory="{case}"),
    log:
        f"logs/{NAME}/{{case}}/screenshot.log",
    script:
        "../scripts/screenshot.py"
