"""Layered half-space under a vertical surface load: stiffness matrices, receptance, Green's function.

One name for the layered ground, in four modules by topic (every name imports from here as before):

=============================================  =============================================================
:mod:`vsoil.ground.layered_stiffness`          the profile, the Kausel-Roesset stiffness matrices, F(k)
:mod:`vsoil.ground.layered_paths`              the wavenumber paths and asymptotes the integrals share
:mod:`vsoil.ground.layered_receptance`         the contact receptance of a uniformly loaded disk
:mod:`vsoil.ground.layered_green`              the point-load Green's function, its tables and maps
=============================================  =============================================================

The ground is a stack of horizontal, homogeneous, isotropic, linearly visco-elastic
layers (thickness h_j, P- and S-wave speeds, density, loss factor) on a homogeneous
half-space. In the horizontal-wavenumber domain the P-SV motion of each layer is
described by the exact 4x4 dynamic stiffness matrix of Kausel & Roesset [1]_ (forces
on its top and bottom faces against the displacements there), the half-space by its
2x2 stiffness matrix; they are assembled like finite elements into the global
stiffness K(k, omega) of the stack, and the vertical surface flexibility
F(k) = [K^{-1}]_{zz} (surface displacement per unit surface traction, Hankel
transformed) follows. Kausel & Roesset show that the same matrices serve plane
strain and axisymmetric (cylindrical) loads; for a vertical axisymmetric load the
Hankel transform of order 0 applies:

.. math::
   u_z(r) = \\int_0^\\infty F(k)\\,\\hat p(k)\\,J_0(kr)\\,k\\,dk,\\qquad
   \\hat p(k) = \\int_0^\\infty p(r) J_0(kr)\\,r\\,dr .

Conventions (the same as :mod:`vsoil.ground.halfspace` and :mod:`vsoil.ground.farfield`):

* time factor e^{+i omega t}; u_z is positive along the load (downwards), so the
  static flexibility is positive;
* material damping by the correspondence principle with complex moduli
  G* = G (1 + i eta_S sgn omega) and M* = M (1 + i eta_P sgn omega) (M = lambda + 2G
  the P-wave modulus), i.e. complex speeds c_S* = c_S sqrt(1 + i eta_S),
  c_P* = c_P sqrt(1 + i eta_P) for omega > 0: a loss factor for S and one for P in
  each layer (eta_P = eta_S unless given; hysteretic, frequency independent;
  eta = 1/Q for a quality factor Q);
* vertical wavenumbers nu = sqrt(k^2 - k_{P,S}^2) with Re nu >= 0 (decaying or
  radiating downwards); the wavenumber path runs *above* the real-axis poles and
  branch points (the limit of vanishing damping, whose singularities lie below the
  real axis for e^{+i omega t}).

Numerics: the layer matrices are not inverted explicitly; the global system is
condensed from the half-space upwards (the stiffness of everything below an
interface, seen from the layer above, reflects the layer's up-going waves), with the
up-going waves of a layer referred to its bottom face so that only e^{-nu h} appears
(no overflow, no loss of accuracy for thick layers). The wavenumber integrals run on
a path lifted slightly into the first quadrant (height 0.04 T: a layered F also has
complex poles in the first quadrant of the physical sheet, found no lower than about
0.08 T, which the real-axis integral passes below) up to T = 1.5 omega/min(c_s),
beyond every real pole and branch point, then on the real axis while the layers
matter, then with the top layer's half-space flexibility in closed form (point load:
on the two vertical rays where H_0^{(1)} and H_0^{(2)} decay), with the static
asymptote F -> (1-nu_1)/(G_1 k) of the top layer integrated exactly; see
:func:`receptance` and :func:`point_load_displacement`. Accuracy against the
homogeneous closed forms is measured in ``tests/test_layered.py`` and
``docs/layered.md``.

References
----------
.. [1] E. Kausel, J. M. Roesset, "Stiffness matrices for layered soils",
   Bull. Seismol. Soc. Am. 71(6) (1981) 1743-1761.
.. [2] G. F. Miller, H. Pursey, Proc. R. Soc. Lond. A 223 (1954) 521-541 (uniform
   disk load, load-weighted displacement).
.. [3] H. Lamb, Phil. Trans. R. Soc. Lond. A 203 (1904) 1-42 (surface point load).
.. [4] R. J. Apsel, J. E. Luco, "On the Green's functions for a layered half-space.
   Part II", Bull. Seismol. Soc. Am. 73 (1983) 931-951 (wavenumber integration,
   path deformation).
.. [5] E. Kausel, *Fundamental Solutions in Elastodynamics*, Cambridge University
   Press, 2006 (stiffness matrix method, modal solutions).
"""

from vsoil.ground.layered_green import (  # noqa: F401
    _interpolate_table,
    displacement_map,
    point_load_displacement,
    point_load_table,
)
from vsoil.ground.layered_paths import _static_asymptote  # noqa: F401
from vsoil.ground.layered_receptance import receptance  # noqa: F401
from vsoil.ground.layered_stiffness import (  # noqa: F401
    LayeredHalfSpace,
    _check_profile,
    _flex,
    halfspace_stiffness,
    layer_stiffness,
    surface_flexibility,
    surface_stiffness,
)

__all__ = [
    "LayeredHalfSpace",
    "layer_stiffness",
    "halfspace_stiffness",
    "surface_stiffness",
    "surface_flexibility",
    "receptance",
    "point_load_displacement",
    "point_load_table",
    "displacement_map",
]
