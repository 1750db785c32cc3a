"""The rheology figures of every case (Fig. A3, Euler convergence, oedometer fit, seismic fit), one job for all."""

import logging

from vsoil.io.datasets import read_netcdf
from vsoil.plots.linear import save
from vsoil.plots.rheology import figures_from_dataset

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
paths = {path.split("/")[-2]: path for path in snakemake.input.data}  # results/<study>/<case>/rheology.nc
figures = {}
for (case, kind), out in zip(snakemake.params.figures, snakemake.output):
    if case not in figures:
        figures[case] = figures_from_dataset(read_netcdf(paths[case]))
    save(figures[case][kind], out)
    logging.info("wrote %s", out)
