r"""Rayleigh dispersion from a multichannel shot gather: the phase-shift transform (MASW).

Phase-shift transform of Park, Miller & Xia [1]_. A line of receivers at source
distances :math:`x_j` records :math:`u_j(t)`; with numpy's :math:`e^{-i2\pi ft}` FFT
convention a wave travelling away from the source with phase velocity :math:`c(f)`
has :math:`U_j(f)=A_j(f)\,e^{-i2\pi f x_j/c(f)}`. Each spectrum is normalized to unit
amplitude (this removes spreading, attenuation and the source spectrum), and the
phases are shifted back for trial velocities :math:`c`:

.. math:: E(f,c) = \frac1N\Bigl|\sum_{j=1}^{N} \frac{U_j(f)}{|U_j(f)|}\,
          e^{+i2\pi f x_j/c}\Bigr| \in [0,1],

which is 1 where :math:`c` equals the phase velocity of a single plane wave and
smaller where modes interfere or noise dominates ("normalized energy"; the display
normalizes each frequency by its maximum). Several blows at one source position are
stacked in the frequency domain (sum of :math:`U_j`) before the normalization, i.e. a
vertical stack.

Fundamental-mode picks. Per frequency, the ridge of maximum :math:`E` is followed
from the most coherent frequency towards both ends, each step taking the highest
local maximum within a relative velocity step of the previous pick (continuity), and
accepting it where :math:`E\ge` a threshold and the wavelength lies within what the
array resolves: :math:`\lambda\le` ``max_wavelength`` :math:`\times` the aperture
:math:`L=x_N-x_1` (array resolution, Foti et al. [2]_ sec. 5) and
:math:`\lambda\ge` ``min_wavelength`` :math:`\times\Delta x` (spatial aliasing,
:math:`\lambda\ge2\Delta x`).

Uncertainty. Foti et al. [2]_ recommend estimating the dispersion curve from several
source offsets (and shots) and reporting its mean and standard deviation per
frequency, which include the near-field and lateral-variation scatter that one gather
cannot show; :func:`dispersion_statistics` does that over the picks of several
gathers, :func:`multichannel_dispersion` runs the whole chain.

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
