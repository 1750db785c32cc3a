"""Stage 1: soil characterization (eqs 1-9) of one case -> soil.nc."""

import json
import logging

from vsoil.io.datasets import soil_dataset, write_netcdf
from vsoil.study.stages import characterize_case

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
case = json.loads(snakemake.params.case)
soil = characterize_case(case)
logging.info("rho=%.1f kg/m3 nu=%.4f eta=%.4f c_R=%.2f m/s", soil.rho, soil.nu, soil.eta, soil.c_r)
write_netcdf(soil_dataset(soil, case), snakemake.output[0])
