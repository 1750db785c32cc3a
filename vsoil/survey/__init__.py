"""Field surveys: geophone records to wave speeds, loss factors and layered profiles; surface profiles.

======================  ===============================================================================
module                  holds
======================  ===============================================================================
``seismic``             the geophone loss factor and the rheological exponent m, App. C
``gather``              shot gathers: common sampling, stacking of blows, trace checks
``sasw``                Rayleigh phase velocity between two receivers (SASW) and the site's wave speeds
``masw``                the MASW chain in one place: the names of the three modules below
``phase_shift``         the multichannel phase-shift transform: the dispersion image E(f, c) (MASW)
``fundamental_picks``   fundamental-mode picks of an image and their statistics over gathers
``ridges``              every mode's ridge of an image, each pick's jackknife sd, resolution limits
``inversion``           dispersion curve to an ensemble of layered c_S profiles: the search
``layered_dispersion``  layered elastic sites and their Rayleigh phase velocities (disba)
``ensemble``            the inversion's result: the uniform walk and the c_S bands
``profile``             measured surface profiles: Welch PSD, power-law fit, ISO 8608 class
======================  ===============================================================================

Physics only: numpy and scipy, SI units, no I/O (docs/design.md).
"""
