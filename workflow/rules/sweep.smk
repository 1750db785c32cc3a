# Sweeps: every (site, vehicle, load, speed) point solved and summarized, then gathered.


rule sweep_point:
    input:
        code=code("sweep_point.py"),
    output:
        f"{RESULTS}/sweep/{{point}}.json",
    params:
        case=sweep_case_json,
        coords=sweep_coords_json,
        distances=STUDY.get("sweep", {}).get("distances", []),
    log:
        f"logs/{NAME}/sweep/{{point}}.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/sweep_point.py"


rule sweep_gather:
    input:
        points=expand(f"{RESULTS}/sweep/{{point}}.json", point=SWEEP),
        code=code("sweep_gather.py"),
    output:
        f"{RESULTS}/sweep.nc",
    params:
        distances=STUDY.get("sweep", {}).get("distances", []),
    log:
        f"logs/{NAME}/sweep_gather.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/sweep_gather.py"


rule sweep_figure:
    input:
        data=f"{RESULTS}/sweep.nc",
        code=code("sweep_figure.py"),
    output:
        report(f"{REPORTS}/sweep.png", caption="../report/sweep.rst", category="Sweep"),
    log:
        f"logs/{NAME}/sweep_figure.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/sweep_figure.py"
