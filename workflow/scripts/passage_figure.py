"""Figure of the passage: rut, sinkage, contact force, ride."""

from vsoil.io.datasets import read_netcdf
from vsoil.plots.linear import save
from vsoil.plots.passage import passage_overview

save(passage_overview(read_netcdf(snakemake.input.data), title=snakemake.wildcards.case), snakemake.output[0])
