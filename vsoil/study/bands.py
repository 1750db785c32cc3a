"""Bands over the profiles of a survey's ensemble: the percentiles of per-profile results.

A study stage that runs a case on every profile drawn from a survey's profile ensemble
(:func:`vsoil.study.layered.case_profiles`) reports each result with its 5 / 50 / 95 % band over
those profiles. :func:`profile_band` computes one; :class:`ProfileBands` gives the per-profile
results of a stage (the layered quarter car, the machine, its sweep, its passage) the same
:meth:`ProfileBands.band`. numpy only, so that every stage can import it at no cost.
"""

from __future__ import annotations

import numpy as np

#: Percentiles of the bands [%].
BAND_PERCENTILES = (5.0, 50.0, 95.0)


def profile_band(values, percentiles=BAND_PERCENTILES):
    """Return the percentiles of per-profile values over the profiles (first axis).

    Parameters
    ----------
    values : numpy.ndarray
        Values with the profiles on the first axis [any unit].
    percentiles : sequence of float, optional
        Percentiles [%]; default :data:`BAND_PERCENTILES`.

    Returns
    -------
    numpy.ndarray
        The percentiles on the first axis [unit of ``values``].
    """
    return np.percentile(np.asarray(values, float), percentiles, axis=0)


class ProfileBands:
    """Mixin of per-profile results: :meth:`band` over their ``percentiles`` attribute [%]."""

    def band(self, values):
        """Return the percentiles ``percentiles`` of per-profile values over the profiles (:func:`profile_band`).

        Parameters
        ----------
        values : numpy.ndarray
            Values with the profiles on the first axis [any unit].

        Returns
        -------
        numpy.ndarray
            Percentiles ``percentiles`` on the first axis [unit of ``values``].
        """
        return profile_band(values, self.percentiles)
