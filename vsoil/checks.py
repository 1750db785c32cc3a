"""Small input checks shared by the physics modules (raise ``ValueError`` naming the input)."""

import math


def positive_scalar(name, value):
    """``value`` as a finite float > 0, else ``ValueError`` naming ``name``."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    return v
