"""Figure of each case's passage: rut, sinkage, contact force, ride; one job for all."""

import logging

from vsoil.io.datasets import read_netcdf
from vsoil.plots.linear import save
from vsoil.plots.passage import passage_overview

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
for case, path, out in zip(snakemake.params.cases, snakemake.input.data, snakemake.output):
    save(passage_overview(read_netcdf(path), title=case), out)
    logging.info("wrote %s", out)
