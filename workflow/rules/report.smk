# Figures, the claims table and report captions.


rule figure:
    input:
        data=figure_inputs,
        code=code("figure.py"),
    output:
        report(
            f"{REPORTS}/{{fig}}.png",
            caption="../report/figure.rst",
            category="Figures",
            labels={"figure": "{fig}"},
        ),
    params:
        spec=figure_json,
    log:
        f"logs/{NAME}/figures/{{fig}}.log",
    script:
        "../scripts/figure.py"


rule claims:
    input:
        data=expand(f"{RESULTS}/{{case}}/linear.nc", case=sorted(set(STUDY.get("claims", {}).values()))),
        rheology=claims_rheology_input,
        nonlinear=claims_nonlinear_input,
        wayside=claims_wayside_input,
        code=code("claims.py"),
    output:
        md=f"{REPORTS}/claims.md",
        csv=report(f"{REPORTS}/claims.csv", caption="../report/claims.rst", category="Claims"),
    params:
        claims=json.dumps(STUDY.get("claims", {}), sort_keys=True),
        cases=json.dumps(CASES, sort_keys=True),
    log:
        f"logs/{NAME}/claims.log",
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
    script:
        "../scripts/provenance.py"
