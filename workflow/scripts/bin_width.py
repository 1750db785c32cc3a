"""Grid (band-width) dependence of the non-linear solve: per_bin vs statistical."""

import csv
import json
import logging

from vsoil.plots.linear import save
from vsoil.plots.nonlinear import fig_bin_width
from vsoil.study.stages import bin_width_rows, bin_width_study

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
study = bin_width_study(json.loads(snakemake.params.case))
rows = bin_width_rows(study)
with open(snakemake.output.table, "w", newline="") as fh:
    writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
save(fig_bin_width(study, title=snakemake.wildcards.case), snakemake.output.figure)
logging.info("grid study over %s points", list(study["points"]))
