"""A wayside figure: the PPV map or the attenuation laws."""

from vsoil.io.datasets import read_netcdf
from vsoil.plots import wayside
from vsoil.plots.linear import save

ds = read_netcdf(snakemake.input.data)
draw = {"map": wayside.ppv_map, "attenuation": wayside.attenuation}[snakemake.wildcards.wkind]
save(draw(ds, title=""), snakemake.output[0])
