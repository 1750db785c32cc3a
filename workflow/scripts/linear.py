"""Stage 3: linear frequency-domain solve (eqs 10-33) of one case -> linear.nc."""

import json
import logging
import time

from vsoil.io.datasets import linear_dataset, write_netcdf
from vsoil.study.stages import characterize_case, linear_solution

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
case = json.loads(snakemake.params.case)
soil = characterize_case(case)
t0 = time.perf_counter()
solution = linear_solution(case, soil=soil)
logging.info("solved %d frequencies in %.3f s; z_rms = %.4g m (df), %.4g m (domega)",
             solution.frequency.size, time.perf_counter() - t0, solution.z_rms_df,
             solution.z_rms_domega)
write_netcdf(linear_dataset(solution, case, soil), snakemake.output[0])
