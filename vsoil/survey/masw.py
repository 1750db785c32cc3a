r"""Rayleigh dispersion from a multichannel shot gather: the phase-shift transform (MASW).

The multichannel analysis of surface waves of Park, Miller & Xia [1]_, from a shot gather to
its dispersion picks with their uncertainty, following the practice of Foti et al. [2]_: the
phase-shift transform E(f, c) of the gather (a normalized, vertically stacked slant stack in
the frequency domain), the fundamental-mode ridge followed across frequency within the
array's resolution limits, every mode's ridge with a jackknife uncertainty per pick, and the
mean and scatter of the picks over several gathers. The equations are in the parts.

Where it is. This module gathers the names of three parts, one topic each:
:mod:`vsoil.survey.phase_shift` (the transform and its image),
:mod:`vsoil.survey.fundamental_picks` (the fundamental-mode picks, their statistics
over gathers and the chain) and :mod:`vsoil.survey.ridges` (every mode of one image,
each pick with its jackknife uncertainty, and the array's resolution limits).

All quantities SI: time [s], distance [m], frequency [Hz], velocity [m/s].

References
----------
.. [1] C. B. Park, R. D. Miller, J. Xia, "Imaging dispersion curves of surface waves
   on multi-channel record", SEG Technical Program Expanded Abstracts (1998) 1377-1380.
.. [2] S. Foti, F. Hollender, F. Garofalo, et al., "Guidelines for the good practice of
   surface wave analysis: a product of the InterPACIFIC project", Bull. Earthquake
   Eng. 16 (2018) 2367-2420.
"""

# the public names of the parts (this module was one file before the split)
from vsoil.survey.fundamental_picks import *  # noqa: F401,F403
from vsoil.survey.fundamental_picks import __all__ as _picks_all
from vsoil.survey.phase_shift import *  # noqa: F401,F403
from vsoil.survey.phase_shift import __all__ as _transform_all
from vsoil.survey.ridges import *  # noqa: F401,F403
from vsoil.survey.ridges import __all__ as _ridges_all

__all__ = [*_transform_all, *_picks_all, *_ridges_all]
