"""Stage 2: rheology fits from the case's soil tests (App. A-C) -> rheology.nc."""

import json
import logging
import warnings
from pathlib import Path

from vsoil.io.datasets import rheology_dataset, write_netcdf
from vsoil.study.soiltests import run_soil_tests
from vsoil.study.stages import characterize_case

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
logging.captureWarnings(True)
case = json.loads(snakemake.params.case)
with warnings.catch_warnings():
    warnings.simplefilter("always")
    result = run_soil_tests(case, characterize_case(case), base=Path(snakemake.params.base))
logging.info("target eps_c = %.6f; Proctor a = %s; oedometer %s; seismic m = %s", result.target_strain,
             result.proctor_a, result.oedometer_fit and result.oedometer_fit.message,
             result.seismic and f"{result.seismic.fit.m:.4f} +- {result.seismic.fit.m_std:.4f}")
write_netcdf(rheology_dataset(result, case), snakemake.output[0])
