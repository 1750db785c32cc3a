"""The wayside figures of every case: the PPV map and the attenuation laws, one job for all."""

import logging

from vsoil.io.datasets import read_netcdf
from vsoil.plots import wayside
from vsoil.plots.linear import save

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
paths = {path.split("/")[-2]: path for path in snakemake.input.data}  # results/<study>/<case>/wayside.nc
datasets = {}
draw = {"map": wayside.ppv_map, "attenuation": wayside.attenuation}
for (case, kind), out in zip(snakemake.params.figures, snakemake.output):
    if case not in datasets:
        datasets[case] = read_netcdf(paths[case])
    save(draw[kind](datasets[case], title=""), out)
    logging.info("wrote %s", out)
