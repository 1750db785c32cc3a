"""One rheology figure (Fig. A3, Euler convergence, oedometer fit or seismic fit)."""

import logging

from vsoil.io.datasets import read_netcdf
from vsoil.plots.linear import save
from vsoil.plots.rheology import figures_from_dataset

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
figures = figures_from_dataset(read_netcdf(snakemake.input.data))
save(figures[snakemake.wildcards.kind], snakemake.output[0])
logging.info("wrote %s", snakemake.output[0])
