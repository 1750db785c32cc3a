# Figures, the claims table and report captions.


# One job draws the study's figures: those of `figures:` (paper Figs 4-8; two per case in a site
# study), the wayside figures (PPV map, attenuation) of every quarter-car case, the rheology
# figures (Fig. A3, Euler convergence, the fits) and the passage and multi-pass figures; in a study
# with `claims:` (the paper), the same job then runs the passage rows of the claims (the passages
# over the seed spread) and builds the claims table, which checks those figures. Up to six stage
# scripts, one process (stages.py; stages.smk: figure_stages): a figure takes a fraction of a
# second, the claims about one, a job's interpreter and imports (matplotlib, xarray, SciPy) a few.
# The trade: a change of one case redraws every figure and rebuilds the claims (the claims read
# every claims case anyway); editing a figure's code reruns the passage claims (~4 s) with it; and
# the passage claims, which need no dataset, wait for the last case's job instead of running beside
# the case jobs (on two cores the wall time is about the same: the figures wait for the cases too).
rule:
    name:
        "figure_claims" if STUDY.get("claims") else "figure"
    input:
        data=expand(f"{RESULTS}/{{case}}/linear.nc", case=figure_cases()),
        wayside=expand(f"{RESULTS}/{{case}}/wayside.nc", case=LINEAR_CASES),
        rheology=sorted({f"{RESULTS}/{case}/rheology.nc" for case, _ in RHEOLOGY_FIGURES}),
        passage=expand(f"{RESULTS}/{{case}}/passage.nc", case=PASSAGE_CASES),
        multipass=expand(f"{RESULTS}/{{case}}/multipass.nc", case=MULTIPASS_CASES),
        # the claims' datasets and the figures of other jobs they check (Fig. 12)
        claims=claims_job_inputs,
        code=stage_code(*figure_scripts()),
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
        [f"{RESULTS}/passage_claims.json", f"{REPORTS}/claims.md"] if STUDY.get("claims") else [],
        [report(f"{REPORTS}/claims.csv", caption="../report/claims.rst", category="Claims")]
        if STUDY.get("claims")
        else [],
    params:
        stages=figure_stages,
    log:
        *figure_logs(),
    conda:
        "../envs/vsoil.yaml"
    script:
        "../scripts/stages.py"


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
