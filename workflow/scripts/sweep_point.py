"""Summarize one sweep point (linear model): z_rms, F_rms, a_w, wayside PPV -> JSON."""

import json
import logging
from pathlib import Path

from vsoil.study.sweep import summarize_point

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
summary = summarize_point(json.loads(snakemake.params.case), snakemake.params.distances)
summary["ppv"] = [float(v) for v in summary["ppv"]]
out = Path(snakemake.output[0])
tmp = out.with_name(f".{out.name}.tmp")
tmp.write_text(json.dumps({"coords": json.loads(snakemake.params.coords), "summary": summary}, sort_keys=True))
tmp.replace(out)
logging.info("%s: z_rms %.4g m, a_w %.3f m/s2", snakemake.wildcards.point, summary["z_rms"], summary["a_w"])
