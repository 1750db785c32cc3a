"""Stage 4: non-linear equivalent-linear solve (Fig. 11) of one case -> nonlinear.nc."""

import json
import logging
import time

from vsoil.io.datasets import nonlinear_dataset, write_netcdf
from vsoil.study.stages import characterize_case, nonlinear_solution

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
case = json.loads(snakemake.params.case)
soil = characterize_case(case)
t0 = time.perf_counter()
solution = nonlinear_solution(case, soil=soil)
ds = nonlinear_dataset(solution, case, soil)
logging.info("%s: %d/%d frequencies converged, iterations min/median/max %d/%d/%d, %.2f s",
             case["linearization"], int(ds["n_converged"]), ds.sizes["frequency"],
             int(ds["iterations_min"]), int(ds["iterations_median"]), int(ds["iterations_max"]),
             time.perf_counter() - t0)
write_netcdf(ds, snakemake.output[0])
