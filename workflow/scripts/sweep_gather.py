"""Gather the sweep points into results/<study>/sweep.nc."""

import json
import logging

from vsoil.io.datasets import sweep_dataset, write_netcdf

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
points = []
for path in snakemake.input.points:
    item = json.loads(open(path).read())
    points.append((item["coords"], item["summary"]))
write_netcdf(sweep_dataset(points, snakemake.params.distances), snakemake.output[0])
logging.info("gathered %d points", len(points))
