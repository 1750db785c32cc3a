# Figures, the claims table and report captions.


# One job draws the study's figures: those of `figures:` (paper Figs 4-8; two per case in a site
# study), the wayside figures (PPV map, attenuation) of every quarter-car case, the rheology
# figures (Fig. A3, Euler convergence, the fits) and the passage and multi-pass figures: a figure
# takes a fraction of a second, a job's interpreter and imports a few seconds. Four stage scripts,
# one process (stages.py). The trade: a change of one case redraws every figure (a few seconds),
# and the figures wait for the last case's job, the passages included.
rule figure:
    input:
        data=expand(f"{RESULTS}/{{case}}/linear.nc", case=figure_cases()),
        wayside=expand(f"{RESULTS}/{{case}}/wayside.nc", case=LINEAR_CASES),
        rheology=sorted({f"{RESULTS}/{case}/rheology.nc" for case, _ in RHEOLOGY_FIGURES}),
        passage=expand(f"{RESULTS}/{{case}}/passage.nc", case=PASSAGE_CASES),
        multipass=expand(f"{RESULTS}/{{case}}/multipass.nc", case=MULTIPASS_CASES),
        code=stage_code("figure.py", "wayside_figure.py", "rheology_figure.py",
                        *(["passage_figure.py"] if PASSAGE_CASES else [])),
    output:
        [
            report(
                f"{REPORTS}/{fig}.png",
                caption=f"../report/figure_{spec['kind']}.rst",
                category="Figures",
                labels={"figure": fig},
            )
            for fig, spec in figure_specs().items()
        ],
        [
            report(
                f"{REPORTS}/{case}/wayside_{kind}.png",
                caption=f"../report/wayside_{kind}.rst",
                category="Wayside vibration (Section 4)",
                subcategory=case,
            )
            for case, kind in WAYSIDE_FIGURES
        ],
        [
            report(
                f"{REPORTS}/{case}/rheology_{kind}.png",
                caption=f"../report/rheology_{kind}.rst",
                category="Rheology (App. A-C)",
                subcategory=case,
            )
            for case, kind in RHEOLOGY_FIGURES
        ],
        [
            report(f"{REPORTS}/{case}/passage.png", caption="../report/passage.rst",
                   category="Time-domain passage", subcategory=case)
            for case in PASSAGE_CASES
        ],
        [
            report(f"{REPORTS}/{case}/multipass.png", caption="../report/multipass.rst",
                   category="Time-domain passage", subcategory=case)
            for case in MULTIPASS_CASES
        ],
    params:
        stages=figure_stages,
    log:
        f"logs/{NAME}/figures.log",
        f"logs/{NAME}/wayside_figure.log",
        *([f"logs/{NAME}/rheology_figure.log"] if RHEOLOGY_FIGURES else []),
        *([f"logs/{NAME}/passage_figure.log"] if PASSAGE_CASES else []),
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/stages.py"


# The passage rows of the claims (the seed spread, the longest part) need only the validated
# cases: a job of its own that starts early, beside the other stages.
rule passage_claims:
    input:
        code=code("passage_claims.py"),
    output:
        f"{RESULTS}/passage_claims.json",
    params:
        claims=json.dumps(STUDY.get("claims", {}), sort_keys=True),
        cases=json.dumps(CASES, sort_keys=True),
    priority: 5
    log:
        f"logs/{NAME}/passage_claims.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/passage_claims.py"


rule claims:
    input:
        data=expand(f"{RESULTS}/{{case}}/linear.nc", case=sorted(set(STUDY.get("claims", {}).values()))),
        rheology=claims_rheology_input,
        nonlinear=claims_nonlinear_input,
        wayside=claims_wayside_input,
        figures=claims_figure_inputs,
        passage=f"{RESULTS}/passage_claims.json",
        code=code("claims.py"),
    output:
        md=f"{REPORTS}/claims.md",
        csv=report(f"{REPORTS}/claims.csv", caption="../report/claims.rst", category="Claims"),
    params:
        claims=json.dumps(STUDY.get("claims", {}), sort_keys=True),
        cases=json.dumps(CASES, sort_keys=True),
        figures=json.dumps(figure_specs(), sort_keys=True),
    log:
        f"logs/{NAME}/claims.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/claims.py"


rule provenance:
    input:
        code=code("provenance.py"),
    output:
        config=report(f"{REPORTS}/config_used.yaml", caption="../report/provenance.rst", category="Provenance"),
        versions=report(f"{REPORTS}/software_versions.txt", caption="../report/provenance.rst",
                        category="Provenance"),
    params:
        study=json.dumps(STUDY, sort_keys=True),
        sources=CONFIG_SOURCE,
    log:
        f"logs/{NAME}/provenance.log",
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/provenance.py"
