"""Draw the study's report figures (paper Figs 4-8, or a site study's per-case figures), one job for all."""

import json
import logging

from vsoil.io.datasets import read_netcdf
from vsoil.plots import linear as plots

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
specs = json.loads(snakemake.params.specs)
paths = dict(zip(snakemake.params.cases, snakemake.input.data))
datasets = {}
for name, out in zip(snakemake.params.figures, snakemake.output):
    spec = specs[name]
    for case in spec["cases"]:
        if case not in datasets:
            datasets[case] = read_netcdf(paths[case])
    kwargs = {"title": spec.get("title", "")}
    if "ylim" in spec:
        kwargs["ylim"] = tuple(spec["ylim"])
    if spec["kind"] == "displacements":
        fig = plots.displacements(datasets[spec["cases"][0]], **kwargs)
    else:
        fig = plots.stiffness([(case, datasets[case]) for case in spec["cases"]], **kwargs)
    plots.save(fig, out)
    logging.info("wrote %s", out)
