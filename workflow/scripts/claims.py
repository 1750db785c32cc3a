"""Build the claims table (every id of targets.md) from the solved paper cases and figures."""

import csv
import inspect
import json
import logging
from pathlib import Path

from vsoil.io.datasets import read_netcdf
from vsoil.paper.claims import build_claims, check_rows, status_counts, write_claims
from vsoil.plots.linear import FREQ_LIM
from vsoil.plots.nonlinear import FIG12_YLIM
from vsoil.plots.rheology import fig_a3

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
roles = json.loads(snakemake.params.claims)
cases = json.loads(snakemake.params.cases)
specs = json.loads(snakemake.params.figures)
paths = {path.split("/")[-2]: path for path in snakemake.input.data}
datasets = {role: read_netcdf(paths[name]) for role, name in roles.items()}
role_cases = {role: cases[name] for role, name in roles.items()}

rheo = read_netcdf(snakemake.input.rheology[0]) if snakemake.input.rheology else None
nl = grid = None
if snakemake.input.nonlinear:
    nl_path, table = snakemake.input.nonlinear
    with open(table, newline="") as fh:
        grid = [{k: (v if k == "linearization" else float(v)) for k, v in row.items()} for row in csv.DictReader(fh)]
    nl = read_netcdf(nl_path)
way = read_netcdf(snakemake.input.wayside[0]) if snakemake.input.wayside else None

# the figures the pipeline drew, on the axes their drawing functions use
figures = {}
a3 = inspect.signature(fig_a3).parameters
for path in map(Path, snakemake.input.figures):
    if path.name == "fig12.png":
        figures["F12"] = {"file": str(path), "xlim": FREQ_LIM, "ylim": FIG12_YLIM}
    elif path.stem in specs and path.stem[:3] == "fig" and path.stem[3:].isdigit():
        figures[f"F{path.stem[3:]}"] = {"file": str(path), "xlim": FREQ_LIM, "ylim": specs[path.stem].get("ylim")}
    elif path.name == "rheology_fig_a3.png":
        figures["FA3"] = {"file": str(path), "xlim": (0.0, a3["t_max"].default),
                          "ylim": (0.0, a3["strain_max"].default)}

rows = build_claims(datasets, role_cases, rheo=rheo, nl=nl, bin_rows=grid, way=way, figures=figures)
check_rows(rows, complete=True)
# beyond targets.md: the time-domain passage over several seeds and its lift-off (rule passage_claims)
with open(snakemake.input.passage) as fh:
    rows = check_rows(rows + json.load(fh))
write_claims(rows, md=snakemake.output.md, csv=snakemake.output.csv)
logging.info("%d claims written: %s", len(rows), status_counts(rows))
