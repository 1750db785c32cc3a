"""Building damage from short-term vibration, DIN 4150-3 [1]: the Table 1 foundation guideline values.

The guideline peak particle velocity v_i [mm/s] at a building's foundation against the
dominant frequency (three lines: commercial, dwellings, sensitive), and the comparison of a
predicted peak with it. vsoil predicts *free-field* ground vibration; a comparison of that
with these values is a screening indicator only, see ``docs/assessment.md``.
:mod:`vsoil.assessment` re-exports every name.

References
----------
.. [1] DIN 4150-3:2016-12 (and 1999-02), Erschuetterungen im Bauwesen - Teil 3:
   Einwirkungen auf bauliche Anlagen (Table 1, short-term vibration).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vsoil.assessment.iso2631_1 import _frequency


#: DIN 4150-3 Table 1, foundation, short-term vibration: guideline v_i [mm/s]
#: at the corner frequencies 1, 10, 50, 100 Hz, linear in between (Bild 1).
#: Line 1 commercial/industrial, line 2 dwellings, line 3 sensitive/listed.
DIN4150_3_CORNER_FREQUENCIES = (1.0, 10.0, 50.0, 100.0)
DIN4150_3_FOUNDATION = {
    1: (20.0, 20.0, 40.0, 50.0),
    2: (5.0, 5.0, 15.0, 20.0),
    3: (3.0, 3.0, 8.0, 10.0),
}
#: DIN 4150-3 Table 1, last column: plane of the topmost floor, horizontal, all
#: frequencies [mm/s] (not used by :func:`din4150_3_guideline`).
DIN4150_3_TOP_FLOOR = {1: 40.0, 2: 15.0, 3: 8.0}


_BUILDING_CLASS_ALIASES = {
    "1": 1, "commercial": 1, "industrial": 1,
    "2": 2, "residential": 2, "dwelling": 2, "dwellings": 2,
    "3": 3, "sensitive": 3, "listed": 3,
}


def _building_class(building_class):
    key = str(building_class).strip().lower()
    if isinstance(building_class, bool) or key not in _BUILDING_CLASS_ALIASES:
        raise ValueError(
            f"unknown building_class {building_class!r}; use 1/'commercial', "
            "2/'residential' or 3/'sensitive'"
        )
    return _BUILDING_CLASS_ALIASES[key]


def din4150_3_guideline(frequency, building_class):
    """Return the DIN 4150-3 Table 1 foundation guideline value v_i.

    Short-term vibration, any direction at the foundation, as a function of the
    dominant frequency: constant from 1 to 10 Hz, linear from 10 to 50 Hz and
    from 50 to 100 Hz (Bild 1 of [1]); above 100 Hz the 100 Hz value is used
    (Table 1 footnote: "at least" the 100 Hz values).

    Parameters
    ----------
    frequency : array_like
        Dominant frequency, >= 1 Hz (the table starts at 1 Hz) [Hz].
    building_class : int or str
        1 / "commercial" (industrial), 2 / "residential" (dwellings),
        3 / "sensitive" (listed, vibration-sensitive).

    Returns
    -------
    float or numpy.ndarray
        Guideline peak particle velocity [mm/s].
    """
    cls = _building_class(building_class)
    f = _frequency(frequency)
    if np.any(f < 1.0):
        raise ValueError(f"DIN 4150-3 Table 1 starts at 1 Hz, got frequency {frequency!r}")
    v = np.interp(f, DIN4150_3_CORNER_FREQUENCIES, DIN4150_3_FOUNDATION[cls])
    return float(v) if v.ndim == 0 else v


@dataclass(frozen=True)
class Din4150_3Check:
    """Result of :func:`din4150_3_check`.

    Parameters
    ----------
    ppv : float
        Peak particle velocity :term:`PPV` [mm/s].
    frequency : float
        Dominant frequency [Hz].
    building_class : int
        1, 2 or 3.
    guideline : float
        DIN 4150-3 Table 1 value [mm/s].
    ratio : float
        Ratio ppv / guideline [-].
    complies : bool
        Whether ppv <= guideline.
    """

    ppv: float              #: peak particle velocity [mm/s]
    frequency: float        #: dominant frequency [Hz]
    building_class: int     #: 1, 2 or 3
    guideline: float        #: DIN 4150-3 Table 1 value [mm/s]
    ratio: float            #: ppv / guideline [-]
    complies: bool          #: ppv <= guideline


def din4150_3_check(ppv, dominant_frequency, building_class):
    """Compare a peak particle velocity with DIN 4150-3 Table 1 (foundation).

    Parameters
    ----------
    ppv : float
        Maximum of the three velocity components' peaks, v_i, >= 0 [mm/s].
    dominant_frequency : float
        Dominant frequency of that component, >= 1 [Hz].
    building_class : int or str
        See :func:`din4150_3_guideline`.

    Returns
    -------
    Din4150_3Check
        Guideline value, ratio and verdict.
    """
    v = float(ppv)
    if not np.isfinite(v) or v < 0:
        raise ValueError(f"ppv must be finite and non-negative [mm/s], got {ppv!r}")
    cls = _building_class(building_class)
    g = din4150_3_guideline(float(dominant_frequency), cls)
    return Din4150_3Check(v, float(dominant_frequency), cls, g, v / g, bool(v <= g))
