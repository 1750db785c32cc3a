"""Vibration in buildings, ISO 2631-2:2003 [1]: the frequency weighting W_m (1-80 Hz).

The weighting of Annex A with the ISO 8041 parameters [2] (:data:`WM_PARAMETERS`), applied
to the acceleration of a floor (combined axes). vsoil predicts free-field ground vibration;
a comparison of its W_m-weighted acceleration with building criteria is a screening
indicator only (``docs/assessment.md``). :mod:`vsoil.assessment` re-exports every name.

References
----------
.. [1] ISO 2631-2:2003, Mechanical vibration and shock - Evaluation of human exposure to
   whole-body vibration - Part 2: Vibration in buildings (1 Hz to 80 Hz) (Annex A: the
   frequency weighting W_m).
.. [2] ISO 8041:2005, Human response to vibration - Measuring instrumentation
   (table of weighting-filter parameters, reproduced in the Larson Davis
   HVM200 reference manual, Table 3.1; W_m: f1 = 10^-0.1 Hz, f2 = 100 Hz,
   f3 = f4 = 1/(0.028 x 2 pi) Hz, Q4 = 0.5, no upward step, K = 1).
"""

from __future__ import annotations

import math

import numpy as np

from vsoil.assessment.iso2631_1 import _frequency


#: ISO 2631-2:2003 W_m weighting (combined axes, buildings) with the ISO 8041:2005
#: parameters [2]: band limits f1, Q1, f2, Q2 [Hz, -] and the acceleration-velocity
#: transition f3, f4, Q4 [Hz, -]; no upward step; gain K [-].
WM_PARAMETERS = {
    "f1": 10.0 ** -0.1, "Q1": 1.0 / math.sqrt(2.0),
    "f2": 100.0, "Q2": 1.0 / math.sqrt(2.0),
    "f3": 1.0 / (0.028 * 2.0 * math.pi), "f4": 1.0 / (0.028 * 2.0 * math.pi), "Q4": 0.5,
    "K": 1.0,
}


def wm_weighting(frequency):
    r"""Compute the complex frequency response of the ISO 2631-2 W_m weighting (buildings).

    ISO 2631-2:2003 Annex A [1] with the ISO 8041 parameters [2] (:data:`WM_PARAMETERS`):
    the band-limiting high and low passes and the acceleration-velocity transition,

    .. math::
        H = \frac{s^2}{s^2 + \omega_1 s/Q_1 + \omega_1^2}\,
        \frac{\omega_2^2}{s^2 + \omega_2 s/Q_2 + \omega_2^2}\,
        \frac{1 + s/\omega_3}{1 + s/(Q_4\omega_4) + s^2/\omega_4^2},\qquad s = 2\pi i f .

    With f3 = f4 and Q4 = 1/2 the transition is 1/(1 + s/omega_4): W_m weights acceleration
    flat below 5.68 Hz and like velocity above (|W_m| -> f4/f).

    Parameters
    ----------
    frequency : array_like
        Frequency, >= 0 [Hz].

    Returns
    -------
    numpy.ndarray
        W_m(f), complex; ``abs()`` gives the weighting factor [-].
    """
    f = _frequency(frequency)
    p = WM_PARAMETERS
    s = 2j * np.pi * f
    w1, w2, w3, w4 = (2.0 * np.pi * p[k] for k in ("f1", "f2", "f3", "f4"))
    high = s**2 / (s**2 + w1 / p["Q1"] * s + w1**2)
    low = w2**2 / (s**2 + w2 / p["Q2"] * s + w2**2)
    transition = (1.0 + s / w3) / (1.0 + s / (p["Q4"] * w4) + (s / w4) ** 2)
    return p["K"] * high * low * transition
