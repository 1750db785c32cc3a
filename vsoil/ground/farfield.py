"""Ground vibration away from the vehicle: wayside maps, band spectra and the fields of passages.

Time convention :math:`e^{+i\\omega t}` throughout, so an outgoing wave is
:math:`e^{i(\\omega t - kx)}` and a passive receptance has :math:`\\operatorname{Im} \\le 0`
near the source.

One name for the ground vibration away from the vehicle, in modules by topic (every name
imports from here as before):

=============================================  =============================================================
:mod:`vsoil.ground.lamb`                       Lamb's point load, eq (47), the hybrid Green's function
:mod:`vsoil.ground.wayside_map`                the wayside maps of a passage, the Doppler check
:mod:`vsoil.ground.band_spectra`               1/3-octave band spectra, band maxima, dominant frequency
:mod:`vsoil.ground.passage_field`              the surface velocity field of a time-domain passage
=============================================  =============================================================

Contents
--------
* (from :mod:`vsoil.ground.lamb`) :func:`point_load_displacement` (Lamb's problem),
  :func:`rayleigh_only_point_load`, :func:`rayleigh_far_field` (eq 47 with App. C damping),
  :func:`hybrid_point_load` (exact near, Rayleigh-only far) and the comparisons of eq (47).
* :func:`wayside_map` (fast, tabulated in distance) and
  :func:`wayside_map_reference` (brute force), :func:`band_spectra`
  (1/3-octave, IEC 61260 nominal centres) and :func:`doppler_check`.
* :func:`wayside_field` -- the surface particle velocity during a time-domain
  passage (:class:`vsoil.interaction.passage.PassageResult`): the harmonics of the
  contact-force history radiated from the vehicle's current position through
  :func:`hybrid_point_load`, on a receiver grid and at given frame times;
  :func:`moving_sources_field` the same for several contacts (a whole machine),
  summed coherently.

References
----------
.. [Lamb1904] H. Lamb, "On the propagation of tremors over the surface of an
   elastic solid", Phil. Trans. R. Soc. Lond. A 203 (1904) 1-42.
.. [Apsel1979] R. J. Apsel, "Dynamic Green's functions for layered media and
   applications to boundary-value problems", PhD thesis, University of
   California, San Diego, 1979 (Table 5.1: surface point load, nu = 1/3).
.. [Viktorov1967] I. A. Viktorov, *Rayleigh and Lamb Waves*, Plenum, 1967.
.. [Davenport1964] A. G. Davenport, "Note on the distribution of the largest
   value of a random function with application to gust loading", Proc. Inst.
   Civ. Eng. 28 (1964) 187-196.
.. [IEC61260] IEC 61260-1:2014, Electroacoustics - Octave-band and
   fractional-octave-band filters.
.. [1] R. Hildebrand, E. Keskinen, J. A. Romero Navarrete, "Vehicle vibrating on
   a soft compacting soil half-space", J. Terramechanics 45 (2008) 121-136.
"""

from vsoil.ground.band_spectra import (  # noqa: F401
    IEC_THIRD_OCTAVE_NOMINAL,
    band_spectra,
    dominant_velocity_frequency,
    passage_band_maxima,
    third_octave_bands,
)
from vsoil.ground.lamb import (  # noqa: F401  (re-exported: the Green's functions of the maps)
    BLEND,
    CONTACT_RADIUS,
    _DOCS,
    _EULER_GAMMA,
    _blend_weight,
    _dimensional,
    _eta_values,
    _medium,
    _nu_from_speeds,
    _switch_r0,
    attenuation_coefficient,
    eq47_amplitude_ratio,
    hybrid_point_load,
    normalized_point_load,
    normalized_rayleigh_pole,
    point_load_displacement,
    rayleigh_dominance_distance,
    rayleigh_far_field,
    rayleigh_only_error,
    rayleigh_only_point_load,
    wayside_from_contact_force,
)
from vsoil.ground.passage_field import (  # noqa: F401
    _green_table,
    lagrange4_stencil,
    moving_sources_field,
    wayside_field,
)
from vsoil.ground.soil import rayleigh_speed  # noqa: F401  (imported here before the split)
from vsoil.ground.wayside_map import (  # noqa: F401
    WaysideMap,
    _davenport,
    _g2,
    _psd_moments,
    doppler_check,
    wayside_map,
    wayside_map_reference,
)

__all__ = [
    "IEC_THIRD_OCTAVE_NOMINAL",
    "WaysideMap",
    "attenuation_coefficient",
    "band_spectra",
    "doppler_check",
    "eq47_amplitude_ratio",
    "hybrid_point_load",
    "lagrange4_stencil",
    "moving_sources_field",
    "normalized_point_load",
    "passage_band_maxima",
    "normalized_rayleigh_pole",
    "point_load_displacement",
    "rayleigh_dominance_distance",
    "rayleigh_far_field",
    "rayleigh_only_error",
    "rayleigh_only_point_load",
    "third_octave_bands",
    "wayside_field",
    "wayside_from_contact_force",
    "wayside_map",
    "wayside_map_reference",
]

