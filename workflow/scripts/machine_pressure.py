"""The machine's sweep figure: machine.sweep (rut or z_rms, a_w and PPV against the inflation pressure, a
line per payload and speed) or machine.inflation_sweep (z_rms per wheel and a_w against the pressure)."""

import logging

from vsoil.io.datasets import read_netcdf
from vsoil.plots.linear import save
from vsoil.plots.machine import operator_sweep, pressure_sweep

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
ds = read_netcdf(snakemake.input.data)
if "grid_pressure" in ds.coords:
    bands = None
    if "ppv_sweep_band" in ds:  # the sweep on the survey's profiles (vsoil.study.machine.machine_grid_bands)
        bands = {"a_w": ds["a_w_sweep_band"].values, "ppv": ds["ppv_sweep_band"].values,
                 "sinkage": ds["profile_grid_z_rms"].max("wheel").quantile(ds["percentile"].values / 100.0,
                                                                           dim="profile").values}
        logging.info("shading the 5-95 %% bands of the sweep over %d profiles", ds.sizes["profile"])
    fig = operator_sweep(ds["grid_pressure"].values, ds["grid_payload"].values, ds["grid_speed"].values,
                         ds["grid_z_rms"].values.max(axis=-1), ds["grid_a_w"].values, ds["grid_ppv"].values,
                         distance=float(ds["grid_ppv"].attrs["distance_m"]),
                         rut=ds["grid_rut"].values if "grid_rut" in ds else None, bands=bands,
                         title=snakemake.wildcards.case)
else:
    fig = pressure_sweep(ds["inflation_pressure"].values, ds["sweep_z_rms"].values, ds["sweep_a_w"].values,
                         [str(n) for n in ds["wheel"].values], title=snakemake.wildcards.case)
save(fig, snakemake.output[0])
logging.info("wrote %s", snakemake.output[0])
