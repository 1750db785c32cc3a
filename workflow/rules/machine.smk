# The whole machine (docs/machine.md): cases with a `machine:` block instead of the quarter car.
# Linear, frequency domain: contact forces per wheel, body bounce/pitch(/roll), ISO 2631-1 a_w at the
# driver's seat, z_rms per wheel, the wayside field of all contacts summed coherently (PPV map, DIN 4150-3
# screening) and the operator's sweep. These cases have no linear, (quarter-car) wayside or passage stage.
# On soil.layers the solve, the wayside field and the sweep are the layered profile's; a case whose survey
# is inverted to a profile ensemble also gets the machine on profiles drawn from it, with bands (rule
# machine_survey).
# With a passage block, a machine case also has the time-domain machine passage (rule machine_passage)
# and its recording (rule machine_recording).


rule machine:
    input:
        soil=f"{RESULTS}/{{case}}/soil.nc",
        survey=lambda w: [f"{RESULTS}/{w.case}/survey.nc"] if w.case in SURVEY_CASES else [],
        code=code("machine.py"),
    output:
        data=f"{RESULTS}/{{case}}/machine.nc",
        figure=report(
            f"{REPORTS}/{{case}}/machine.png",
            caption="../report/machine.rst",
            category="Whole machine",
            subcategory="{case}",
        ),
        wayside=report(
            f"{REPORTS}/{{case}}/machine_wayside.png",
            caption="../report/machine_wayside.rst",
            category="Whole machine",
            subcategory="{case}",
        ),
    params:
        case=case_json,
    log:
        f"logs/{NAME}/{{case}}/machine.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/machine.py"


# machine cases whose survey is inverted to a profile ensemble: the machine on profiles drawn from it too,
# z_rms, a_w and PPV per distance with their 5-95 % bands (machine.nc, machine_bands.png), and with machine.sweep
# the sweep on the same profiles (machine.nc *_sweep_band)
MACHINE_SURVEY_CASES = [c for c in MACHINE_CASES if c in SURVEY_CASES]
ruleorder: machine_survey > machine


use rule machine as machine_survey with:
    output:
        data=f"{RESULTS}/{{case}}/machine.nc",
        figure=report(f"{REPORTS}/{{case}}/machine.png", caption="../report/machine.rst",
                      category="Whole machine", subcategory="{case}"),
        wayside=report(f"{REPORTS}/{{case}}/machine_wayside.png", caption="../report/machine_wayside.rst",
                       category="Whole machine", subcategory="{case}"),
        bands=report(f"{REPORTS}/{{case}}/machine_bands.png", caption="../report/machine_bands.rst",
                     category="Site survey", subcategory="{case}"),
    wildcard_constraints:
        case="|".join(MACHINE_SURVEY_CASES) or "(?!)",


# cases with machine.sweep (rut or z_rms, a_w, PPV at ppv_distance against the tyre pressure, a line per payload
# and speed; on a survey case shaded with the 5-95 % band of the sweep over the drawn profiles, the rut nominal
# only) or machine.inflation_sweep (z_rms per wheel and a_w against the tyre pressure)
rule machine_pressure:
    input:
        data=f"{RESULTS}/{{case}}/machine.nc",
        code=code("machine_pressure.py"),
    output:
        report(
            f"{REPORTS}/{{case}}/machine_pressure.png",
            caption="../report/machine_pressure.rst",
            category="Whole machine",
            subcategory="{case}",
        ),
    log:
        f"logs/{NAME}/{{case}}/machine_pressure.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/machine_pressure.py"


# machine cases with a passage block: the time-domain passage of the whole machine (the rear wheel
# on the front's rut) -> the rut after each axle, the contact loads, the ride at the seat; a case whose
# survey is inverted to a profile ensemble also runs it on the machine stage's profiles (the rut band)
rule machine_passage:
    input:
        soil=f"{RESULTS}/{{case}}/soil.nc",
        survey=lambda w: [f"{RESULTS}/{w.case}/survey.nc"] if w.case in SURVEY_CASES else [],
        code=code("machine_passage.py"),
    output:
        data=f"{RESULTS}/{{case}}/machine_passage.nc",
        figure=report(
            f"{REPORTS}/{{case}}/machine_passage.png",
            caption="../report/machine_passage.rst",
            category="Whole machine",
            subcategory="{case}",
        ),
    params:
        case=case_json,
    log:
        f"logs/{NAME}/{{case}}/machine_passage.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/machine_passage.py"


# the rerun recording of the machine passage (every wheel, the ruts per track, the coherent field)
rule machine_recording:
    input:
        data=f"{RESULTS}/{{case}}/machine_passage.nc",
        code=code("machine_recording.py"),
    output:
        f"{RESULTS}/{{case}}/machine_passage.rrd",
    log:
        f"logs/{NAME}/{{case}}/machine_recording.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/machine_recording.py"
