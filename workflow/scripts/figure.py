"""Draw one report figure (paper Figs 4-8, or a site study's per-case figures)."""

import json
import logging

from vsoil.io.datasets import read_netcdf
from vsoil.plots import linear as plots

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
spec = json.loads(snakemake.params.spec)
datasets = [(case, read_netcdf(path)) for case, path in zip(spec["cases"], snakemake.input.data)]
kwargs = {"title": spec.get("title", "")}
if "ylim" in spec:
    kwargs["ylim"] = tuple(spec["ylim"])
if spec["kind"] == "displacements":
    fig = plots.displacements(datasets[0][1], **kwargs)
else:
    fig = plots.stiffness(datasets, **kwargs)
plots.save(fig, snakemake.output[0])
logging.info("wrote %s", snakemake.output[0])
