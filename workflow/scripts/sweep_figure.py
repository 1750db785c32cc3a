"""Summary figure of the sweep."""

from vsoil.io.datasets import read_netcdf
from vsoil.plots.linear import save
from vsoil.plots.sweep import sweep_summary

save(sweep_summary(read_netcdf(snakemake.input.data)), snakemake.output[0])
