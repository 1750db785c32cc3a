"""Stage 0b: layered profile ensemble of one case from its survey -> survey.nc, dispersion and profile figures."""

import json
import logging
import time

from vsoil.io.datasets import survey_dataset, write_netcdf
from vsoil.plots.dispersion import dispersion_image
from vsoil.plots.linear import save
from vsoil.plots.profile_ensemble import fig_profile_ensemble
from vsoil.study.survey import survey_stage

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
case = json.loads(snakemake.params.case)
t0 = time.perf_counter()
stage = survey_stage(case, progress=logging.info)
res = stage.result
logging.info("%d dispersion points, %d SASW pairs; %d profiles accepted (best misfit %.2f, level %.2f; %s); "
             "resolved depth %.1f-%.1f m; %.1f s", stage.data[0].size, len(stage.pairs), res.size, res.best_misfit,
             res.acceptance, "the best profile fits within the picks' noise" if res.error_scale <= 1.0 else
             f"the best profile misfits the picks beyond their noise: their sd scaled by {res.error_scale:.3g} (Birge "
             "ratio), the bands widened", res.resolved_depth_conservative, res.resolved_depth,
             time.perf_counter() - t0)
write_netcdf(survey_dataset(stage, case), snakemake.output.data)
name = snakemake.wildcards.case
save(dispersion_image(stage.image, curve=stage.curve, pairs=stage.pairs, title=f"{name}: dispersion"),
     snakemake.output.dispersion)
save(fig_profile_ensemble(res), snakemake.output.profile)
