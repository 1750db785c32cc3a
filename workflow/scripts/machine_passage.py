"""Time-domain passage of a whole machine (one case) and its wayside field -> machine_passage.nc, machine_passage.png;
with the case's survey ensemble also the rut band over the profiles the machine stage draws."""

import json
import logging
import time

import numpy as np

from vsoil.io.datasets import machine_passage_dataset, read_netcdf, write_netcdf
from vsoil.plots.linear import save
from vsoil.plots.machine_passage import machine_passage_figure
from vsoil.study.machine_passage import machine_passage_field, machine_rut_bands, run_machine_passage, rut_band_profiles

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
case = json.loads(snakemake.params.case)
survey = read_netcdf(snakemake.input.survey[0]) if snakemake.input.survey else None
profiles = rut_band_profiles(case, survey)  # drawn and checked against the speed before any passage
t0 = time.perf_counter()
r = run_machine_passage(case)
t_nominal = time.perf_counter() - t0
logging.info("%s machine passage of %d wheels in %.1f s (%d steps): rut after the machine %s mm (mean per track), "
             "after each wheel %s mm; a_w = %.3f m/s2; lift-off %s of the time",
             "non-linear" if r.nonlinear else "linear", r.contact_force.shape[0], t_nominal,
             r.info["steps"], ", ".join(f"{1e3 * v:.3g}" for v in r.rut.mean(axis=1)),
             ", ".join(f"{1e3 * v:.3g}" for v in r.rut_after_wheel.mean(axis=1)), r.a_w,
             ", ".join(f"{v:.2%}" for v in r.info["liftoff_fraction_time"]))
valid = r.info.get("validity")
if valid:
    logging.info("closure %s: c_max = eps_max h_c per wheel %s mm; %s", valid["closure"],
                 ", ".join(f"{1e3 * c:.4g}" for c in valid["settlement_max_m"]),
                 "wheels %s leave points past c_max: outside the law's validity (eq 1)" % valid["wheels_outside_validity"]
                 if valid["wheels_outside_validity"] else "every point below c_max")
t1 = time.perf_counter()
field = machine_passage_field(case, r)
logging.info("wayside field of all %d contacts (%d frames, %d x %d receivers) in %.1f s; peak |v| %.3g mm/s",
             r.contact_force.shape[0], field[0].size, field[2].size, field[1].size, time.perf_counter() - t1,
             1e3 * abs(field[3]).max())
bands = None
if profiles:
    logging.info("rut band: the full passage (%.0f m, every wheel) on each of the %d profiles drawn from the survey's "
                 "ensemble (the machine stage's draw), contacts fitted to each profile's layered receptance; the "
                 "nominal passage took %.1f s, each profile costs that plus its fits", case["passage"]["length"],
                 len(profiles), t_nominal)
    t2 = time.perf_counter()
    bands = machine_rut_bands(case, profiles, progress=logging.info)
    lo, med, hi = (1e3 * b for b in bands.band(bands.rut_mean))
    mlo, mmed, mhi = (1e3 * b for b in bands.band(bands.rut_max))
    logging.info("rut band over %d profiles in %.1f s (%.1f s per profile): mean rut per track %s mm, largest %s mm "
                 "(median [5 %%, 95 %%]); a_w %.3f [%.3f, %.3f] m/s2", len(profiles), time.perf_counter() - t2,
                 float(np.mean(bands.wall_time)),
                 ", ".join(f"{m:.3g} [{a:.3g}, {b:.3g}]" for a, m, b in zip(lo, med, hi)),
                 ", ".join(f"{m:.3g} [{a:.3g}, {b:.3g}]" for a, m, b in zip(mlo, mmed, mhi)),
                 *bands.band(bands.a_w)[[1, 0, 2]])
ds = machine_passage_dataset(r, case, field=field, rut_bands=bands)
write_netcdf(ds, snakemake.output.data)
save(machine_passage_figure(ds, title=snakemake.wildcards.case), snakemake.output.figure)
