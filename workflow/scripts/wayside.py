"""Stage 5: wayside vibration of one case from its contact-force PSD -> wayside.nc."""

import json
import logging
import time

from vsoil.io.datasets import read_netcdf, wayside_dataset, write_netcdf
from vsoil.study.stages import characterize_case
from vsoil.study.wayside import wayside_case

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
case = json.loads(snakemake.params.case)
lin = read_netcdf(snakemake.input.linear)
t0 = time.perf_counter()
result = wayside_case(case, lin["frequency"].values, lin["S_FF"].values, characterize_case(case))
logging.info("max PPV %.3g mm/s, Mach %.3f, %.2f s", 1e3 * result.map.ppv.max(), result.map.mach,
             time.perf_counter() - t0)
write_netcdf(wayside_dataset(result, case), snakemake.output[0])
