"""A headless screenshot of the recording, or a figure saying why there is none."""

import logging

from vsoil.io.recording import RendererUnavailable, render_screenshot
from vsoil.plots.linear import save
from vsoil.plots.passage import no_renderer

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
try:
    timings = render_screenshot(snakemake.input.recording, snakemake.output[0], timeout=90.0)
    logging.info("screenshot rendered: %s", timings)
except RendererUnavailable as exc:
    logging.warning("no renderer: %s", exc)
    save(no_renderer(str(exc)), snakemake.output[0])
