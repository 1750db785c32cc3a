"""Paper Fig. 12: linear against non-linear soil and vehicle vibration."""

import logging

from vsoil.io.datasets import read_netcdf
from vsoil.plots.linear import save
from vsoil.plots.nonlinear import fig12

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
fig = fig12(read_netcdf(snakemake.input.linear), read_netcdf(snakemake.input.nonlinear),
            title=f"Fig. 12: linear (gray) vs non-linear (black), {snakemake.wildcards.case}")
save(fig, snakemake.output[0])
