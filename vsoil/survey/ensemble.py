r"""The ensemble of an inversion: its result, the uniform walk over the acceptable models, the bands.

:class:`InversionResult` holds the layered profiles that fit a dispersion curve
(:func:`vsoil.survey.inversion.invert_dispersion`), their misfits and the c_S
percentile bands against depth.

Sampling the acceptable region. The models a differential evolution evaluates crowd
around its optimum, so percentiles over them understate the spread of the acceptable
models. After the search, further models are drawn by a random walk whose
stationary distribution is uniform over the acceptable region (a Metropolis walk
with a uniform target: a Gaussian step is taken if it stays inside the bounds, the
velocity prior and :math:`m\le m_\mathrm{acc}`, else the walker stays; several
walkers start from accepted models, with Gaussian steps shaped by the covariance of
the accepted models and scaled during a burn-in towards a 25-50 % acceptance rate).
The percentile bands (:data:`PERCENTILES`) of c_S against depth are taken over the
walk's states: a uniform sample of the acceptable models, each with equal weight, not
a Bayesian posterior. Below the conservative resolved depth
(:func:`vsoil.survey.layered_dispersion.resolved_depth`) the band widens to the prior.

The travel-time average c_S over the top z (:meth:`vsoil.survey.ensemble.InversionResult.average_c_s_band`,
the :math:`V_{S,30}` quantity with z in place of 30 m) is what a short line constrains
where its few picks leave a layer's c_S-thickness trade-off open: in the average the
trade-off cancels.

All quantities SI: speeds [m/s], thickness and depth [m], density [kg/m³].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from vsoil.checks import finite
from vsoil.survey.layered_dispersion import LayeredProfile

__all__ = ["PERCENTILES", "WALKERS", "BURN_IN", "InversionResult"]

#: Percentiles of the c_S-depth band [%].
PERCENTILES = (5.0, 50.0, 95.0)

@dataclass(eq=False)
class InversionResult:
    """Ensemble of layered profiles that fit a dispersion curve (:func:`invert_dispersion`).

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies of the data [Hz].
    c : numpy.ndarray
        Observed phase velocities [m/s].
    sd : numpy.ndarray
        Their standard deviations [m/s].
    mode : int
        Rayleigh mode the data were fitted as (0 the fundamental).
    thickness : numpy.ndarray
        Layer thicknesses of the accepted models, shape (n_models, n_layers), last
        column 0 (half-space) [m].
    c_s : numpy.ndarray
        S-wave speeds of the accepted models, shape (n_models, n_layers) [m/s].
    c_p : numpy.ndarray
        P-wave speeds of the accepted models, shape (n_models, n_layers) [m/s].
    rho : numpy.ndarray
        Densities, shape (n_layers,) [kg/m^3].
    misfit : numpy.ndarray
        Misfit of each accepted model, ascending [-].
    acceptance : float
        Misfit level below which a model was accepted [-].
    best : LayeredProfile
        The model of least misfit.
    c_best : numpy.ndarray
        Phase velocity of ``best`` at ``f`` [m/s].
    depth : numpy.ndarray
        Depth grid of the bands [m].
    c_s_band : numpy.ndarray
        Percentiles :data:`PERCENTILES` of c_S at ``depth`` over the uniform sample of
        the acceptable region (``band_thickness``, ``band_c_s``), widened to ``prior_c_s``
        below the resolved depth, shape (3, n_depth) [m/s].
    band_thickness : numpy.ndarray
        Layer thicknesses of the states of the uniform walk the bands are taken over
        (repeats included; the accepted models when there was no walk) [m].
    band_c_s : numpy.ndarray
        Their S-wave speeds [m/s].
    lambda_min : float
        Shortest wavelength of the data [m].
    lambda_max : float
        Longest wavelength of the data [m].
    resolved_depth : float
        :math:`\\lambda_\\mathrm{max}/2`, the optimistic depth of investigation [m].
    resolved_depth_conservative : float
        :math:`\\lambda_\\mathrm{max}/3` [m].
    n_evaluated : int
        Number of models the search evaluated.
    velocity : str
        ``"increasing"`` or ``"free"``, the prior on c_S with depth.
    seed : int
        Seed of the search.
    percentiles : tuple of float
        Percentiles of the rows of ``c_s_band`` [%].
    data_mode : numpy.ndarray of int
        Mode label of each data point (0 the fundamental; k >= 1 fitted by the nearest
        of the model's modes 1 to k + 1).
    prior_c_s : tuple of float
        ``(lo, hi)`` of the c_S bounds: below the resolved depth the band widens to it
        (from :math:`\\lambda_\\mathrm{max}/3` to :math:`\\lambda_\\mathrm{max}/2`, linearly) [m/s].
    layer_counts : tuple
        ``(n_layers, best misfit)`` of every count ``n_layers="auto"`` tried.
    pooled_counts : tuple
        The layer counts whose acceptable models the bands are taken over (with
        ``n_layers="auto"``, the chosen count and the next where it passes the chi-square
        test; the ensemble arrays hold the chosen count).
    passed : bool
        Whether the best misfit passes the chi-square test
        :math:`N m_\\mathrm{min}^2\\le\\chi^2_{N-p}(0.95)` (with ``n_layers="auto"``, the
        chosen count's).
    error_scale : float
        Birge ratio :math:`s=\\max(1, N m_\\mathrm{min}^2/(N-p))^{1/2}` by which the
        acceptance scaled the data's standard deviations: above 1 the best model misfits
        by more than the data's noise, and the excess is taken as modelling error
        (:mod:`vsoil.survey.inversion`, "Search") [-].
    """

    f: np.ndarray
    c: np.ndarray
    sd: np.ndarray
    mode: int
    thickness: np.ndarray
    c_s: np.ndarray
    c_p: np.ndarray
    rho: np.ndarray
    misfit: np.ndarray
    acceptance: float
    best: LayeredProfile
    c_best: np.ndarray
    depth: np.ndarray
    c_s_band: np.ndarray
    band_thickness: np.ndarray
    band_c_s: np.ndarray
    lambda_min: float
    lambda_max: float
    resolved_depth: float
    resolved_depth_conservative: float
    n_evaluated: int
    velocity: str
    seed: int
    percentiles: tuple = field(default=PERCENTILES)
    data_mode: np.ndarray | None = None
    prior_c_s: tuple = (0.0, math.inf)
    layer_counts: tuple = ()
    pooled_counts: tuple = ()
    passed: bool = True
    error_scale: float = 1.0

    @property
    def n_layers(self):
        """Number of layers of the ensemble, the half-space included."""
        return int(self.c_s.shape[1])

    def resolved(self, z):
        """Tell whether depths lie above the conservative resolved depth lambda_max/3.

        Parameters
        ----------
        z : array_like
            Depths [m].

        Returns
        -------
        numpy.ndarray of bool
            True where ``z`` <= :attr:`resolved_depth_conservative`.
        """
        return np.atleast_1d(finite("z", z, minimum=0.0)) <= self.resolved_depth_conservative

    @property
    def best_misfit(self):
        """Misfit of the best model [-]."""
        return float(self.misfit[0])

    @property
    def size(self):
        """Number of accepted models."""
        return int(self.misfit.size)

    def profile(self, i):
        """Return accepted model ``i`` (0 is the best) as a profile.

        Parameters
        ----------
        i : int
            Index into the ensemble, sorted by misfit.

        Returns
        -------
        LayeredProfile
            The model.
        """
        return LayeredProfile(self.thickness[i], self.c_s[i], self.c_p[i], self.rho)

    def band_at(self, z):
        """Compute the c_S percentiles of the ensemble at given depths.

        Parameters
        ----------
        z : array_like
            Depths [m].

        Returns
        -------
        numpy.ndarray
            Percentiles of c_S, shape (3, len(z)) [m/s].
        """
        z = np.atleast_1d(finite("z", z, minimum=0.0))
        return _widened(_band(self.band_thickness, self.band_c_s, z), z, self.resolved_depth_conservative,
                        self.resolved_depth, self.prior_c_s)

    def average_c_s_band(self, z):
        r"""Compute the percentiles of the travel-time average c_S over the top ``z`` of the ensemble.

        .. math:: \bar c_S(z) = z \Big/ \int_0^z \frac{\mathrm d\zeta}{c_S(\zeta)}
           = z \Big/ \sum_i \frac{h_i(z)}{c_{S,i}},

        with :math:`h_i(z)` the part of layer :math:`i` above :math:`z` (the quantity of
        :math:`V_{S,30}`, with :math:`z` in place of 30 m). Over the states the bands are taken
        over (:attr:`band_thickness`, :attr:`band_c_s`), not widened to the prior: it is meant
        for :math:`z` within the resolved depth, where a short line constrains this average
        better than one layer's c_S (the layers' c_S-thickness trade-off cancels in it).

        Parameters
        ----------
        z : float
            Depth of the average, > 0 [m].

        Returns
        -------
        numpy.ndarray
            Percentiles :data:`PERCENTILES` of :math:`\bar c_S(z)`, shape (3,) [m/s].

        Raises
        ------
        ValueError
            If ``z`` is not finite and > 0.
        """
        return np.percentile(_average_c_s(self.band_thickness, self.band_c_s, z), PERCENTILES)


def _average_c_s(thickness, c_s, z):
    """Travel-time average c_S over the top z of each model, shape (n_models,) [m/s] (rows: layers, last the half-space)."""
    z = float(np.asarray(finite("z", z, minimum=0.0)))
    if z <= 0.0:
        raise ValueError(f"z must be > 0, got {z}")
    thickness = np.atleast_2d(np.asarray(thickness, dtype=float))
    c_s = np.atleast_2d(np.asarray(c_s, dtype=float))
    tops = np.zeros_like(thickness)
    tops[:, 1:] = np.cumsum(thickness[:, :-1], axis=1)
    bottoms = np.concatenate([tops[:, 1:], np.full((tops.shape[0], 1), np.inf)], axis=1)
    part = np.clip(np.minimum(bottoms, z) - tops, 0.0, None)
    return z / np.sum(part / c_s, axis=1)


def _c_s_grid(thickness, c_s, z):
    """c_S of every model at every depth, shape (n_models, n_z)."""
    tops = np.zeros_like(thickness)
    tops[:, 1:] = np.cumsum(thickness[:, :-1], axis=1)
    idx = np.sum(z[None, None, :] >= tops[:, :, None], axis=1) - 1
    return np.take_along_axis(c_s, idx, axis=1)


def _band(thickness, c_s, z):
    return np.percentile(_c_s_grid(thickness, c_s, z), PERCENTILES, axis=0)


#: Number of walkers of the uniform walk over the acceptable region.
WALKERS = 8
#: Fraction of the walk's evaluations spent adapting its step (burn-in, states discarded).
BURN_IN = 0.2


def _uniform_walk(objective, records_x, records_m, level, bounds, increasing, n, n_eval, rng):
    """Record indices of the states of random walkers uniform over {m <= level}, after burn-in."""
    if n_eval == 0:
        return np.zeros(0, dtype=int)
    ms = np.asarray(records_m)
    xs = np.asarray(records_x)
    inside = np.nonzero(ms <= level)[0]
    k = min(WALKERS, inside.size)
    cur = rng.choice(inside, size=k, replace=False)
    cur_x = xs[cur].copy()
    width = bounds[:, 1] - bounds[:, 0]
    # steps shaped by the covariance of the accepted models (the region is elongated
    # along the c_S-thickness trade-offs), regularised by a small fraction of the box
    cov = np.cov(xs[inside], rowvar=False) if inside.size > xs.shape[1] else np.zeros((width.size,) * 2)
    chol = np.linalg.cholesky(np.atleast_2d(cov) + np.diag((1e-3 * width) ** 2))
    step = np.full(k, 0.5)
    tried = np.zeros(k)
    taken = np.zeros(k)
    states = []
    evals = 0
    n_burn = int(BURN_IN * n_eval)
    for _ in range(50 * n_eval):  # proposals outside the bounds or the prior cost no evaluation
        w = len(states) % k
        prop = cur_x[w] + step[w] * (chol @ rng.standard_normal(width.size))
        if (np.all(prop >= bounds[:, 0]) and np.all(prop <= bounds[:, 1])
                and not (increasing and np.any(np.diff(prop[:n]) < 0))):
            m = objective(prop)
            evals += 1
            tried[w] += 1
            if m <= level:
                cur[w] = len(records_m) - 1
                cur_x[w] = prop
                taken[w] += 1
        states.append(cur[w] if evals > n_burn else -1)
        if evals <= n_burn and tried[w] >= 10:  # adapt towards 25-50 % acceptance
            rate = taken[w] / tried[w]
            step[w] *= 1.5 if rate > 0.5 else (1 / 1.5 if rate < 0.25 else 1.0)
            tried[w] = taken[w] = 0.0
        if evals >= n_eval:
            break
    states = np.array(states, dtype=int)
    return states[states >= 0]


def _widened(band, z, z_cons, z_opt, prior):
    """The band widened to the prior c_S range below the resolved depth (linearly from z_cons to z_opt)."""
    w = np.clip((np.asarray(z, float) - z_cons) / max(z_opt - z_cons, 1e-12), 0.0, 1.0)
    out = np.array(band, dtype=float)
    out[0] = (1 - w) * out[0] + w * np.minimum(out[0], prior[0])
    out[-1] = (1 - w) * out[-1] + w * np.maximum(out[-1], prior[1])
    return out
