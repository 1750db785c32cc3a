"""Write the rerun recording of one machine passage (headless, deterministic ids)."""

import logging
from pathlib import Path

from vsoil.io.datasets import read_netcdf
from vsoil.io.machine_recording import write_machine_recording
from vsoil.io.recording import summarize

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
write_machine_recording(read_netcdf(snakemake.input.data), snakemake.output[0])
info = summarize(snakemake.output[0])
logging.info("recording %s: %.1f MB, %d entities", snakemake.output[0],
             Path(snakemake.output[0]).stat().st_size / 1e6, len(info.get("entities", {})))
