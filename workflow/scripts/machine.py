"""Whole-machine stage: multi-wheel linear solve, wayside field and sweeps of one machine case -> machine.nc,
machine.png, machine_wayside.png."""

import json
import logging
import time

from vsoil.io.datasets import machine_dataset, write_netcdf
from vsoil.plots.linear import save
from vsoil.plots.machine import machine_overview, machine_wayside_map
from vsoil.study.machine import (inflation_sweep, machine_grid_sweep, machine_solution, machine_wayside,
                                 sweep_rut, wheel_names)
from vsoil.study.stages import characterize_case

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
case = json.loads(snakemake.params.case)
soil = characterize_case(case)
t0 = time.perf_counter()
solution, machine, loads = machine_solution(case, soil=soil)
logging.info("solved %d wheels x %d frequencies in %.3f s; z_rms = %s m; a_w = %.4g m/s^2 (rigid %.4g)",
             machine.n_wheels, solution.frequency.size, time.perf_counter() - t0,
             ", ".join(f"{z:.4g}" for z in solution.z_rms), solution.a_w_driver, solution.a_w_driver_rigid)
sweep = None
if "inflation_sweep" in case["machine"]:
    t0 = time.perf_counter()
    sweep = inflation_sweep(case, soil=soil)
    logging.info("inflation sweep of %d pressures in %.3f s; a_w = %s m/s^2", sweep[0].size,
                 time.perf_counter() - t0, ", ".join(f"{a:.4g}" for a in sweep[2]))
wayside = None
if hasattr(snakemake.output, "wayside"):  # not on layered ground (rule machine_layered)
    t0 = time.perf_counter()
    wayside = machine_wayside(case, solution, machine, soil)
    logging.info("wayside field of %d contacts on %d x %d receivers in %.3f s: max PPV %.4g mm/s, worst DIN 4150-3 "
                 "ratio %.3g, interpolation error %.2g; receivers %s", machine.n_wheels, wayside.map.x.size,
                 wayside.map.y.size, time.perf_counter() - t0, 1e3 * wayside.map.ppv.max(), wayside.din_ratio.max(),
                 wayside.map.interpolation_error,
                 ", ".join(f"{n} {1e3 * v:.4g} mm/s" for n, v in zip(wayside.receivers, wayside.receiver_ppv)))
grid = None
if "sweep" in case["machine"]:
    t0 = time.perf_counter()
    rut = sweep_rut(case)
    grid = machine_grid_sweep(case, soil=soil, rut=rut)
    logging.info("operator's sweep of %d points in %.3f s (rut: %s)", grid.a_w.size, time.perf_counter() - t0,
                 "time-domain machine passages" if rut is not None else "none (no passage block), z_rms shown")
ds = machine_dataset(solution, machine, case, soil, wheel_names=wheel_names(case), loads=loads, sweep=sweep,
                     wayside=wayside, grid=grid)
write_netcdf(ds, snakemake.output.data)
save(machine_overview(ds, title=snakemake.wildcards.case), snakemake.output.figure)
if wayside is not None:
    save(machine_wayside_map(ds, title=f"{snakemake.wildcards.case}: PPV of the whole machine"),
         snakemake.output.wayside)
