"""vsoil: vehicle vibrating on a soft compacting soil half-space.

The physics modules (``vsoil.soil``, ``halfspace``, ``vehicle``, ``roughness``, ``linear``,
``nonlinear`` ...) are flat and pure numpy/scipy: arrays and small dataclasses in and out.
``vsoil.io`` writes and reads files, ``vsoil.study`` turns a validated config case into physics
calls and datasets, ``vsoil.paper`` holds this paper's claims table, ``vsoil.plots`` and
``vsoil.cli`` the views (see docs/design.md).
"""

__version__ = "0.1.0"
