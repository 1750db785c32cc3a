"""The time-domain passage rows of the claims table (the passages over the seed spread) -> JSON.

A job of its own, so that the seed spread (the longest part of the claims) runs beside the other
stages instead of after the last figure; the claims job appends these rows unchanged.
"""

import json
import logging

from vsoil.paper.passage_claims import passage_claims

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
roles = json.loads(snakemake.params.claims)
cases = json.loads(snakemake.params.cases)
rows = passage_claims({role: cases[name] for role, name in roles.items()})
with open(snakemake.output[0], "w") as fh:
    json.dump(rows, fh, indent=1)
logging.info("%d passage rows", len(rows))
