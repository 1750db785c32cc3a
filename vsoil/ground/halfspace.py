"""Elastic half-space under a uniform disk load: receptance and radiated power, eqs (10)-(14).

One name for the half-space, in three modules by topic (every name imports from here as before):

=============================================  =============================================================
:mod:`vsoil.ground.halfspace_rayleigh`         the Rayleigh function C(zeta) and its pole, eq (11)
:mod:`vsoil.ground.halfspace_receptance`       the disk receptance, eqs (10)-(13), and K_soil, eq (14)
:mod:`vsoil.ground.halfspace_power`            the radiated power and its split between P, S and R waves
=============================================  =============================================================

The soil is a homogeneous, isotropic, lossless elastic half-space (P- and S-wave speeds c_P,
c_S, density rho) loaded on its surface by a harmonic vertical pressure spread uniformly over
a disk of radius r; the receptance is the load-weighted vertical displacement per unit force
(Miller & Pursey), a single wavenumber integral over the Rayleigh function of eq (11), with
the prefactor of eq (10) corrected (``docs/halfspace.md``).
"""

from vsoil.ground.halfspace_power import power_partition, radiated_power  # noqa: F401
from vsoil.ground.halfspace_rayleigh import (  # noqa: F401
    rayleigh_function,
    rayleigh_function_derivative,
    rayleigh_pole,
)
from vsoil.ground.halfspace_receptance import (  # noqa: F401
    _inner_grid,
    high_frequency_receptance,
    receptance,
    receptance_prefactor,
    soil_stiffness,
    static_receptance,
)

__all__ = [
    "rayleigh_function",
    "rayleigh_function_derivative",
    "rayleigh_pole",
    "receptance",
    "receptance_prefactor",
    "static_receptance",
    "high_frequency_receptance",
    "soil_stiffness",
    "power_partition",
    "radiated_power",
]
