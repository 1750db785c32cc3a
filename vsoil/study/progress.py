"""Progress lines for long jobs, through :mod:`logging` (the workflow sends them to the rule's log).

A physics function that runs long takes a ``progress(fraction)`` callable; the study layer
passes :func:`progress_logger`, which writes a line at most every :data:`INTERVAL` seconds,
so a user following the log sees the job advance.
"""

from __future__ import annotations

import logging
import time

#: Least time between two progress lines [s].
INTERVAL = 10.0

LOGGER = logging.getLogger("vsoil")


def progress_logger(label, *, interval=INTERVAL, logger=LOGGER, clock=time.monotonic):
    """A ``progress(fraction)`` callable that logs ``label: NN % (elapsed, remaining)``.

    Parameters
    ----------
    label : str
        What is running (e.g. ``"passage ODE"``).
    interval : float
        Least time between two lines [s]; the first call and completion (fraction 1)
        are always logged.
    logger : logging.Logger
        Where the lines go.
    clock : callable
        Time source [s] (replaceable in tests).

    Returns
    -------
    callable
        ``progress(fraction)`` with ``fraction`` in [0, 1] [-].
    """
    start = clock()
    last = [None]

    def progress(fraction):
        now = clock()
        if last[0] is not None and fraction < 1.0 and now - last[0] < interval:
            return
        last[0] = now
        elapsed = now - start
        left = elapsed * (1.0 - fraction) / fraction if fraction > 0 else float("nan")
        logger.info("%s: %3.0f %% (%.1f s elapsed, about %.0f s left)", label, 100.0 * fraction, elapsed, left)

    return progress
