"""Whole-machine stage: multi-wheel linear solve, wayside field and sweeps of one machine case -> machine.nc,
machine.png, machine_wayside.png (not on layered ground: rule machine_layered)."""

import json
import logging

from vsoil.io.datasets import write_netcdf
from vsoil.plots.linear import save
from vsoil.plots.machine import machine_overview, machine_wayside_map
from vsoil.study.machine import machine_stage

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
ds = machine_stage(json.loads(snakemake.params.case))
write_netcdf(ds, snakemake.output.data)
save(machine_overview(ds, title=snakemake.wildcards.case), snakemake.output.figure)
if hasattr(snakemake.output, "wayside"):
    save(machine_wayside_map(ds, title=f"{snakemake.wildcards.case}: PPV of the whole machine"),
         snakemake.output.wayside)
