r"""Inversion of a Rayleigh-wave dispersion curve to an ensemble of layered c_S profiles.

A surface-wave survey (SASW, :mod:`vsoil.survey.sasw`, or a multichannel picker) gives the
phase velocity :math:`c_R(f)` with a standard deviation :math:`\sigma(f)`; a layered
site makes it dispersive, and the survey exists to find the layers. This module fits
a stack of horizontal, homogeneous, isotropic elastic layers over a half-space
(:class:`LayeredProfile`) to the curve and returns not one answer but the ensemble of
profiles that explain the data (:func:`invert_dispersion`).

Forward model. :func:`rayleigh_phase_velocity` computes the phase velocity of the
fundamental (or a higher) Rayleigh mode of the layered half-space with **disba**
(Luu [4]_), a numba port of Herrmann's *surf96* (Computer Programs in Seismology:
Dunkin's compound-matrix form of the Thomson-Haskell propagator, root bracketing in
phase velocity and refinement to :math:`10^{-6}` relative). disba is the one field
library this physics module uses. It is imported lazily, inside the functions that
need it: importing disba loads ``matplotlib.pyplot`` (its velocity-model plotting) and
numba loads ``yaml``, which the physics layer must not pull in at import
(tests/test_layers.py). disba works in km, km/s and g/cm³ with periods :math:`T=1/f`
sorted ascending; the conversion is done here, the interface is SI.

Misfit (Wathelet et al. [1]_, as in the *dinver* code, and recommended by Foti et
al. [2]_):

.. math:: m = \sqrt{\frac1N\sum_{i=1}^{N}
          \left(\frac{c_\mathrm{model}(f_i)-c_\mathrm{obs}(f_i)}{\sigma_i}\right)^2},

so that a model that fits within the error bars has :math:`m\approx1`. A frequency
at which the model has no root of the requested mode (a higher mode below its
cut-off, or a failed fundamental-mode search) is charged a residual of
:data:`MISSING_RESIDUAL` standard deviations instead of crashing the search.

Parametrization. Each layer has its c_S and (except the half-space) its thickness
as free parameters, :math:`2n-1` for :math:`n` layers. c_P follows from an assumed
Poisson's ratio, :math:`c_P=c_S\sqrt{2(1-\nu)/(1-2\nu)}`, or is fixed per layer
from a refraction survey (then c_S is bounded by :math:`c_P/\sqrt2`, i.e.
:math:`\nu\ge0`); the density is given (soil tests), as the Rayleigh curve is barely
sensitive to it. ``velocity="increasing"`` (default) allows only profiles whose c_S
does not decrease with depth (a normally dispersive site, the usual prior of
[1]_ and [2]_); ``velocity="free"`` allows low-velocity layers (a stiff crust over
soft clay). Fundamental-mode data constrain a low-velocity layer weakly, because
energy shifts to higher modes there [2]_; the ensemble of a free inversion shows
that as a wide band.

Search. :func:`scipy.optimize.differential_evolution` (Storn & Price [3]_) in the
bounded parameter box, with the monotonicity as a linear constraint. It was chosen
over evodcinv (whose CPSO comes from a further package, stochopy) because it needs
nothing beyond scipy, is seeded and deterministic (one worker, ``rng=seed``),
honours linear constraints without penalties, and with 75 members x <= 100
generations finds the global minimum of the normally dispersive 3-layer tests (2-6 s
with the walk, on a loaded 2-core machine; docs/inversion.md); no
local polish is run (the misfit has mode-jump edges, and every model the search
evaluated is kept instead). Every evaluated model is recorded; the ensemble is the
set with :math:`m\le m_\mathrm{acc}`. By default (``acceptance="chi2"``) a model is
acceptable where either of two chi-square statements holds for it, with :math:`N` data,
:math:`p=2n-1` parameters and confidence :math:`q` (0.95):

.. math:: N m^2 \le s^2\,\chi^2_{N}(q) \quad\text{or}\quad
          N m^2 \le N m_\mathrm{min}^2 + s^2\,\chi^2_{p}(q),
          \qquad s^2 = \max\Bigl(1,\ \frac{N m_\mathrm{min}^2}{N-p}\Bigr).

The first is the goodness-of-fit test of one model (Parker [6]_, ch. 2: the models
the data cannot reject; with meaningful :math:`\sigma` the true model's :math:`N m^2`
follows :math:`\chi^2_N`, so it passes with probability :math:`q` without any
linearisation); the second the :math:`\Delta\chi^2` region of the parameters around the
best model (Press et al. [5]_, §15.6), which is the larger one where the best model
fits worse than the data's noise. :math:`s` is the Birge ratio: where the best model
misfits by more than its degrees of freedom allow, the misfit is read as modelling
error (an assumed Poisson's ratio, a leaky mode that a normal-mode code cannot
follow, too few layers) of the size of the residuals, and every :math:`\sigma` is
scaled by :math:`s` (as the Particle Data Group scales the errors of inconsistent
measurements): the bands widen with the misfit instead of staying confident
(``error_scale`` on the result). A number instead is an absolute level (e.g. 1:
within the error bars [1]_).

Sampling the acceptable region. The models a differential evolution evaluates crowd
around its optimum, so percentiles over them understate the spread of the acceptable
models. After the search, ``n_walk`` further models are drawn by a random walk whose
stationary distribution is uniform over the acceptable region (a Metropolis walk
with a uniform target: a Gaussian step is taken if it stays inside the bounds, the
velocity prior and :math:`m\le m_\mathrm{acc}`, else the walker stays; several
walkers start from accepted models, with Gaussian steps shaped by the covariance of
the accepted models and scaled during a burn-in towards a 25-50 % acceptance rate). The percentile bands (5/50/95 %) of c_S against
depth are taken over the walk's states: a uniform sample of the acceptable models,
each with equal weight, not a Bayesian posterior. (For a linear problem the
region is an ellipsoid of radius :math:`\sqrt{\chi^2_p(q)}` standard errors, and the
5-95 % range of a uniform sample of it spans about :math:`\pm2` standard errors of
each parameter for :math:`p=5`.) The ensemble returned holds every evaluated model
with :math:`m\le m_\mathrm{acc}`, from the search and the walk.

Where it is. The layered site and its forward model are
:mod:`vsoil.survey.layered_dispersion`, the result and the walk of the bands
:mod:`vsoil.survey.ensemble`; this module is the search, and gathers their names.

Depth of investigation. A Rayleigh wave of wavelength :math:`\lambda=c/f` senses
the top :math:`\approx\lambda/3`-:math:`\lambda/2`; Foti et al. [2]_ take the
resolved depth as :math:`\lambda_\mathrm{max}/2` (optimistic) to
:math:`\lambda_\mathrm{max}/3` (conservative), and the shortest wavelength limits the
thinnest resolvable top layer to the order of :math:`\lambda_\mathrm{min}/3`. Below
the resolved depth the profile reflects the bounds, not the data.

All quantities SI: frequency [Hz], speeds [m/s], thickness and depth [m],
density [kg/m³].

References
----------
.. [1] M. Wathelet, D. Jongmans, M. Ohrnberger, "Surface-wave inversion using a
   direct search algorithm and its application to ambient vibration measurements",
   Near Surface Geophysics 2 (2004) 211-221.
.. [2] S. Foti et al., "Guidelines for the good practice of surface wave analysis: a
   product of the InterPACIFIC project", Bull. Earthquake Eng. 16 (2018) 2367-2420.
.. [3] R. Storn, K. Price, "Differential evolution - a simple and efficient heuristic
   for global optimization over continuous spaces", J. Global Optim. 11 (1997)
   341-359.
.. [4] K. Luu, disba: numba-accelerated computation of surface wave dispersion
   (2021), https://github.com/keurfonluu/disba ; R. B. Herrmann, "Computer Programs
   in Seismology", Saint Louis University (surf96).
.. [5] W. H. Press et al., *Numerical Recipes*, 3rd ed., Cambridge 2007, §15.6.
.. [6] R. L. Parker, *Geophysical Inverse Theory*, Princeton University Press 1994, ch. 2
   (the acceptable models of a misfit criterion).
"""

from __future__ import annotations

import math

import numpy as np
from scipy import optimize, stats

from vsoil.checks import positive, positive_scalar, series
from vsoil.checks import poisson_ratio as _check_nu
from vsoil.survey.ensemble import *  # noqa: F401,F403  (public names of the parts, before the split one module)
from vsoil.survey.ensemble import InversionResult, _band, _uniform_walk, _widened
from vsoil.survey.layered_dispersion import *  # noqa: F401,F403
from vsoil.survey.layered_dispersion import (_G_CM3, _KM, DC_FRACTION, RESOLVED_DEPTH_FRACTIONS, LayeredProfile,
                                             _curve_km, _disba, _layer_array, rayleigh_phase_velocity)
from vsoil.survey.sasw import p_to_s_ratio

__all__ = ["LayeredProfile", "rayleigh_phase_velocity", "InversionResult", "invert_dispersion",
           "resolved_depth", "fit_test_level", "MISSING_RESIDUAL", "DC_FRACTION", "PERCENTILES"]

#: Residual, in standard deviations, charged at a frequency where the model has no
#: root of the requested mode [-].
MISSING_RESIDUAL = 100.0


def _bounds(name, value, n, default):
    if value is None:
        value = default
    b = np.asarray(value, dtype=float)
    if b.shape == (2,):
        b = np.tile(b, (n, 1))
    if b.shape != (n, 2):
        raise ValueError(f"{name} must be (lo, hi) or one (lo, hi) per layer ({n}), got shape {b.shape}")
    b = positive(name, b)
    if np.any(b[:, 0] > b[:, 1]):
        raise ValueError(f"{name} need lo <= hi, got {b.tolist()}")
    return b


#: Most layers (the half-space included) ``n_layers="auto"`` tries.
MAX_LAYERS = 4
#: Confidence of the chi-square test by which ``n_layers="auto"`` accepts a layer count [-].
FIT_CONFIDENCE = 0.95


def _model_modes(label):
    """The model's modes a data point of a mode label is fitted by: 0 -> (0,), k >= 1 -> 1..k+1."""
    return (0,) if label == 0 else tuple(range(1, label + 2))


def _mode_labels(mode, size):
    arr = np.asarray(mode)
    if arr.ndim == 0:
        arr = np.full(size, arr.item())
    if arr.shape != (size,):
        raise ValueError(f"mode must be an integer or one label per data point ({size}), got shape {arr.shape}")
    if arr.dtype == bool or not np.issubdtype(arr.dtype, np.integer) or np.any(arr < 0):
        raise ValueError(f"mode labels must be integers >= 0, got {np.unique(arr).tolist()}")
    return arr.astype(int)


def invert_dispersion(f, c, sd, *, n_layers, density, poisson_ratio=None, c_p=None,
                      c_s_bounds=None, thickness_bounds=None, velocity="increasing",
                      mode=0, acceptance="chi2", confidence=0.95, popsize=15, maxiter=100,
                      tol=0.01, n_walk=1000, seed=0, depth_max=None, n_depth=301, max_layers=MAX_LAYERS):
    r"""Invert Rayleigh phase velocities (one or several modes) to an ensemble of layered c_S profiles.

    Parameters
    ----------
    f : array_like
        Frequencies > 0 [Hz]; a frequency may repeat only under different mode labels.
    c : array_like
        Observed phase velocities at ``f`` [m/s].
    sd : array_like
        Standard deviations of ``c``, > 0 [m/s].
    n_layers : int or "auto"
        Number of layers, the half-space included (>= 1, ``2 n_layers - 1`` parameters,
        fewer than the data points); ``"auto"``: the data choose it. Counts 1, 2, ... up to
        ``max_layers`` are inverted until one past the least Bayesian information
        criterion :math:`N\ln m_\mathrm{min}^2+p\ln N` (Schwarz 1978, with the residuals'
        common scale estimated, so that an overall error of the picks' sd does not change
        the choice); that count is the ensemble's, and the bands are taken over its acceptable
        models and those of the next count, where that one's best misfit passes the
        chi-square test :math:`N m_\mathrm{min}^2\le\chi^2_{N-p}(0.95)` (the data do not
        tell them apart). ``passed`` tells whether the chosen count passes it.
    density : float or array_like
        Density :term:`rho`, a scalar or one per layer (soil tests) [kg/m^3].
    poisson_ratio : float or array_like, optional
        Assumed Poisson's ratio (scalar or per layer) in [0, 0.5): c_P follows c_S [-].
    c_p : float or array_like, optional
        Fixed P-wave speed per layer (refraction survey) [m/s]; exactly one of
        ``poisson_ratio`` and ``c_p`` is required.
    c_s_bounds : array_like, optional
        ``(lo, hi)`` for every layer, or one pair per layer [m/s]; default
        ``(0.5 min c, 2 max c)``.
    thickness_bounds : array_like, optional
        ``(lo, hi)`` for every layer above the half-space, or one pair per layer [m];
        default :math:`(\lambda_\mathrm{min}/3, \lambda_\mathrm{max}/2)`.
    velocity : {"increasing", "free", "auto"}, optional
        Prior on c_S with depth: non-decreasing (normally dispersive), free
        (low-velocity layers allowed), or, with ``n_layers="auto"``, both: the free one's
        result where it lowers :math:`N m_\mathrm{min}^2` by more than :math:`\chi^2_1(0.95)`.
    mode : int or array_like of int, optional
        Mode label of the data, one for all or one per point: 0 the fundamental, k >= 1 a
        higher mode (a ridge with k others below it, :func:`vsoil.survey.masw.pick_ridges`;
        a spurious ridge below makes k too large, a missed mode too small), fitted by the
        nearest of the model's modes 1 to k + 1.
    acceptance : {"chi2"} or float, optional
        ``"chi2"``: accept every model the goodness-of-fit test keeps,
        :math:`N m^2\le s^2\chi^2_N(q)`, or the :math:`\Delta\chi^2` region holds,
        :math:`N m^2\le N m_\mathrm{min}^2+s^2\chi^2_p(q)`, with :math:`s` the Birge
        ratio (module docstring); a float: accept :math:`m\le` that level (at least the
        best model is always kept) [-].
    confidence : float, optional
        Confidence :math:`q` of the ``"chi2"`` rule, in (0, 1) [-].
    popsize : int
        Population size per parameter of the differential evolution.
    maxiter : int
        Maximum number of generations.
    tol : float, optional
        Relative convergence tolerance of the differential evolution [-].
    n_walk : int
        Number of models the uniform random walk over the acceptable region evaluates
        after the search (module docstring); 0 to skip it, then the bands are taken over
        the search's accepted models.
    seed : int
        Seed of the search: the same inputs and seed give the same ensemble.
    depth_max : float, optional
        Deepest depth of the bands; default 1.5 :math:`\lambda_\mathrm{max}/2` or the
        deepest upper thickness bound, whichever is deeper [m].
    n_depth : int
        Number of depths of the bands.
    max_layers : int, optional
        Most layers ``n_layers="auto"`` tries.

    Returns
    -------
    InversionResult
        The accepted models with their misfits, the best, the c_S percentile bands
        (widened to the prior below the resolved depth) and the resolved depth; with
        ``"auto"`` the best misfit of every layer count tried.

    Raises
    ------
    ValueError
        On non-finite or non-positive ``f``, ``c``, ``sd`` or densities, arrays of
        different lengths, repeated frequencies within a mode, no more data than
        parameters, neither or both of ``poisson_ratio`` and ``c_p``, invalid bounds or
        options.
    """
    f = positive("f", series("f", f, promote_scalar=True))
    labels = _mode_labels(mode, f.size)
    for k in np.unique(labels):
        fk = f[labels == k]
        if np.unique(fk).size != fk.size:
            raise ValueError(f"f must not repeat a frequency within mode label {k}")
    c = positive("c", series("c", c))
    sd = positive("sd", series("sd", sd))
    if not (c.size == f.size == sd.size):
        raise ValueError(f"f, c and sd must have the same length, got {f.size}, {c.size}, {sd.size}")
    if n_layers == "auto":
        if isinstance(max_layers, bool) or not isinstance(max_layers, (int, np.integer)) or max_layers < 1:
            raise ValueError(f"max_layers must be an integer >= 1, got {max_layers!r}")
        counts = [n for n in range(1, int(max_layers) + 1) if 2 * n - 1 < f.size]
        if not counts:
            raise ValueError(f"{f.size} data points cannot constrain even one layer's c_S")
    elif isinstance(n_layers, bool) or not isinstance(n_layers, (int, np.integer)) or n_layers < 1:
        raise ValueError(f"n_layers must be an integer >= 1 or 'auto', got {n_layers!r}")
    else:
        counts = [int(n_layers)]
    kw = dict(density=density, poisson_ratio=poisson_ratio, c_p=c_p, c_s_bounds=c_s_bounds,
              thickness_bounds=thickness_bounds, velocity=velocity, acceptance=acceptance, confidence=confidence,
              popsize=popsize, maxiter=maxiter, tol=tol, n_walk=n_walk, seed=seed, depth_max=depth_max,
              n_depth=n_depth)
    if velocity not in ("increasing", "free", "auto"):
        raise ValueError(f"velocity must be 'increasing', 'free' or 'auto', got {velocity!r}")
    if n_layers != "auto":
        if velocity == "auto":
            raise ValueError("velocity='auto' chooses the prior with the layer count: it needs n_layers='auto'")
        return _invert_fixed(f, c, sd, labels, counts[0], **kw)
    for name in ("density", "poisson_ratio", "c_p"):
        if np.ndim(kw[name]):
            raise ValueError(f"{name} must be one value for all layers with n_layers='auto', "
                             f"got {np.shape(kw[name])[0]} values")
    for name in ("c_s_bounds", "thickness_bounds"):
        if kw[name] is not None and np.shape(kw[name]) != (2,):
            raise ValueError(f"{name} must be one (lo, hi) pair for all layers with n_layers='auto', "
                             f"got shape {np.shape(kw[name])}")
    if velocity == "auto":
        # a low-velocity layer only where the data ask for it: the free prior replaces the
        # non-decreasing one when it lowers chi-square by more than chi2_1(0.95) (a likelihood-
        # ratio test of one constraint)
        inc = _invert_auto(f, c, sd, labels, counts, dict(kw, velocity="increasing"))
        free = _invert_auto(f, c, sd, labels, counts, dict(kw, velocity="free"))
        gain = f.size * (inc.best_misfit ** 2 - free.best_misfit ** 2)
        return free if gain > float(stats.chi2.ppf(FIT_CONFIDENCE, 1)) else inc
    return _invert_auto(f, c, sd, labels, counts, kw)


def _invert_auto(f, c, sd, labels, counts, kw):
    """The layer count chosen by the data (:func:`invert_dispersion`, ``n_layers="auto"``)."""
    tried, results, bics = [], [], []
    for n in counts:
        res = _invert_fixed(f, c, sd, labels, n, **kw)
        tried.append((n, res.best_misfit))
        results.append(res)
        # BIC with the residuals' common scale estimated (N ln m^2): an overall error of the
        # picks' sd (a floor, say) shifts every count alike and does not change the choice
        bics.append(f.size * math.log(max(res.best_misfit, 1e-12) ** 2) + (2 * n - 1) * math.log(f.size))
        if len(bics) - 1 > int(np.argmin(bics)):
            break  # one count past the least BIC
    best = int(np.argmin(bics))
    chosen = results[best]

    passing = [chosen] + [r for r in results[best + 1:best + 2] if r.passed]
    chosen.layer_counts = tuple(tried)
    if len(passing) > 1:
        # every count that fits holds acceptable models: the bands are taken over all of them
        # (each count's uniform sample with equal weight per state), padded to the most layers
        # with zero-thickness copies of the half-space
        n_max = max(r.n_layers for r in passing)
        hs, cs = [], []
        for r in passing:
            pad = n_max - r.n_layers
            hs.append(np.pad(r.band_thickness, ((0, 0), (0, pad))))
            cs.append(np.pad(r.band_c_s, ((0, 0), (0, pad)), mode="edge"))
        chosen.band_thickness, chosen.band_c_s = np.vstack(hs), np.vstack(cs)
        chosen.prior_c_s = (min(r.prior_c_s[0] for r in passing), max(r.prior_c_s[1] for r in passing))
        chosen.depth = np.linspace(0.0, max(float(r.depth[-1]) for r in passing), chosen.depth.size)
        chosen.c_s_band = chosen.band_at(chosen.depth)
    chosen.pooled_counts = tuple(r.n_layers for r in passing)
    return chosen


def fit_test_level(n_data, n_par):
    """Return the level of the chi-square fit test of a best model, chi2_{N-p}(FIT_CONFIDENCE).

    A best model of misfit m (the rms of the residuals in standard deviations) passes where
    N m^2 is at most this level (Parker 1994, ch. 2): the picks cannot reject it.

    Parameters
    ----------
    n_data : int
        Number of picks N [-].
    n_par : int
        Number of parameters p of the profile (c_S of each layer and the thicknesses) [-].

    Returns
    -------
    float
        The level [-].
    """
    return float(stats.chi2.ppf(FIT_CONFIDENCE, int(n_data) - int(n_par)))


def _passes_fit_test(m_min, n_data, n_par):
    """Whether the best model passes the chi-square test N m_min^2 <= :func:`fit_test_level`."""
    return n_data * m_min ** 2 <= fit_test_level(n_data, n_par)


def _acceptance_level(m_min, n_data, n_par, acceptance, confidence):
    """Acceptance misfit level and Birge ratio s of the ensemble (module docstring, "Search").

    ``acceptance="chi2"``: the larger of the goodness-of-fit level sqrt(s^2 chi2_N(q) / N) and the
    Delta-chi-square level sqrt(m_min^2 + s^2 chi2_p(q) / N), s^2 = max(1, N m_min^2 / (N - p));
    a number: that level (at least m_min), s = 1.
    """
    if acceptance != "chi2":
        return max(float(acceptance), m_min), 1.0
    scale2 = max(1.0, n_data * m_min ** 2 / (n_data - n_par))
    fit = scale2 * float(stats.chi2.ppf(confidence, n_data)) / n_data
    region = m_min ** 2 + scale2 * float(stats.chi2.ppf(confidence, n_par)) / n_data
    return math.sqrt(max(fit, region)), math.sqrt(scale2)


def _invert_fixed(f, c, sd, labels, n_layers, *, density, poisson_ratio, c_p, c_s_bounds, thickness_bounds,
                  velocity, acceptance, confidence, popsize, maxiter, tol, n_walk, seed, depth_max, n_depth):
    """:func:`invert_dispersion` for one layer count (inputs checked there)."""
    n = int(n_layers)
    n_par = 2 * n - 1
    if f.size <= n_par:
        raise ValueError(f"{f.size} data points cannot constrain {n_par} parameters ({n} layers): "
                         f"at least {n_par + 1} are needed")
    if velocity not in ("increasing", "free"):
        raise ValueError(f"velocity must be 'increasing' or 'free', got {velocity!r}")
    rho = positive("density", _layer_array("density", density, n))
    if (poisson_ratio is None) == (c_p is None):
        raise ValueError("c_P needs exactly one of poisson_ratio (assumed) or c_p (refraction)")
    lam = c / f
    lam_depth = lam[labels == 0] if np.any(labels == 0) else lam
    lam_min, lam_max = float(lam.min()), float(lam_depth.max())
    cs_b = _bounds("c_s_bounds", c_s_bounds, n, (0.5 * c.min(), 2.0 * c.max()))
    if poisson_ratio is not None:
        nu = _layer_array("poisson_ratio", poisson_ratio, n)
        for v in nu:
            _check_nu(v)
        kappa = p_to_s_ratio(nu)
        cp_fixed = None
    else:
        cp_fixed = positive("c_p", _layer_array("c_p", c_p, n))
        cs_b[:, 1] = np.minimum(cs_b[:, 1], cp_fixed / math.sqrt(2.0))  # nu >= 0
        if np.any(cs_b[:, 0] > cs_b[:, 1]):
            raise ValueError(f"c_s_bounds {cs_b.tolist()} leave no c_S <= c_p/sqrt(2) for c_p = {cp_fixed}")
    if velocity == "increasing" and np.any(np.maximum.accumulate(cs_b[:, 0]) > cs_b[:, 1]):
        raise ValueError(f"c_s_bounds {cs_b.tolist()} admit no profile whose c_S does not decrease with depth")
    h_b = (_bounds("thickness_bounds", thickness_bounds, n - 1, (lam_min / 3.0, lam_max / 2.0))
           if n > 1 else np.zeros((0, 2)))
    if acceptance != "chi2":
        acceptance = positive_scalar("acceptance", acceptance)
    if not 0.0 < float(confidence) < 1.0:
        raise ValueError(f"confidence must lie in (0, 1), got {confidence!r}")
    for name, v, lo in (("popsize", popsize, 2), ("maxiter", maxiter, 2), ("n_depth", n_depth, 2),
                        ("n_walk", n_walk, 0)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
            raise ValueError(f"{name} must be an integer >= {lo}, got {v!r}")
    tol = positive_scalar("tol", tol)

    # disba inputs per mode label, ascending period
    groups = []
    for k in np.unique(labels):
        idx = np.nonzero(labels == k)[0]
        idx = idx[np.argsort(-f[idx])]
        groups.append((int(k), idx, 1.0 / f[idx]))
    c_km = c * _KM
    sd_km = sd * _KM
    rho_g = rho * _G_CM3
    _, DispersionError = _disba()
    records_x = []
    records_m = []

    def model(x):
        vs = x[:n]
        h = np.zeros(n)
        h[:-1] = x[n:]
        vp = vs * kappa if cp_fixed is None else cp_fixed
        return h, vs, vp

    def residuals(x):
        h, vs, vp = model(x)
        args = (h * _KM, vp * _KM, vs * _KM, rho_g)
        dc = DC_FRACTION * float(vs.min()) * _KM
        r = np.full(f.size, MISSING_RESIDUAL)
        for k, idx, periods in groups:
            cands = []
            for m in _model_modes(k):
                try:
                    cands.append(np.abs(_curve_km(periods, *args, m, dc) - c_km[idx]) / sd_km[idx])
                except DispersionError:
                    pass
            if cands:
                rk = np.fmin.reduce(cands) if len(cands) > 1 else cands[0]
                r[idx] = np.where(np.isfinite(rk), rk, MISSING_RESIDUAL)
        return r

    def objective(x):
        r = residuals(x)
        m = math.sqrt(float(np.mean(r * r)))
        records_x.append(np.array(x, dtype=float))
        records_m.append(m)
        return m

    bounds = np.vstack([cs_b, h_b])
    constraints = ()
    if velocity == "increasing" and n > 1:
        a = np.zeros((n - 1, n_par))
        for i in range(n - 1):
            a[i, i], a[i, i + 1] = -1.0, 1.0
        constraints = (optimize.LinearConstraint(a, 0.0, np.inf),)
    rng = np.random.default_rng(seed)
    optimize.differential_evolution(objective, bounds, popsize=int(popsize), maxiter=int(maxiter), tol=tol,
                                    rng=rng, polish=False, init="latinhypercube",
                                    constraints=constraints, updating="immediate", workers=1)

    def level_of(m_min):
        return _acceptance_level(m_min, f.size, n_par, acceptance, confidence)[0]

    level = level_of(min(records_m))
    walk = _uniform_walk(objective, records_x, records_m, level, bounds, velocity == "increasing", n,
                         int(n_walk), rng)
    xs = np.array(records_x)
    ms = np.array(records_m)
    level, scale = _acceptance_level(float(ms.min()), f.size, n_par, acceptance, confidence)
    keep = np.nonzero(ms <= level)[0]
    keep = keep[np.argsort(ms[keep], kind="stable")]
    thick = np.zeros((keep.size, n))
    thick[:, :-1] = xs[keep, n:]
    cs = xs[keep, :n]
    # bands over the walk's states (uniform over the acceptable region), else the ensemble
    states = walk[ms[walk] <= level]
    if states.size > 1:
        band_h = np.zeros((states.size, n))
        band_h[:, :-1] = xs[states, n:]
        band_cs = xs[states, :n]
    else:
        band_h, band_cs = thick, cs
    cp = cs * kappa[None, :] if cp_fixed is None else np.tile(cp_fixed, (keep.size, 1))
    best = LayeredProfile(thick[0], cs[0], cp[0], rho)
    res_cons, res_opt = (RESOLVED_DEPTH_FRACTIONS[0] * lam_max, RESOLVED_DEPTH_FRACTIONS[1] * lam_max)
    if depth_max is None:
        depth_max = max(1.5 * res_opt, 1.05 * float(h_b[:, 1].sum()) if n > 1 else 0.0)
    depth_max = positive_scalar("depth_max", depth_max)
    z = np.linspace(0.0, depth_max, int(n_depth))
    prior = (float(cs_b[:, 0].min()), float(cs_b[:, 1].max()))
    c_best = np.full(f.size, np.nan)
    for k, idx, _ in groups:
        # the model mode each point was fitted by (the nearest of 1..k+1 for a higher mode)
        cands = [rayleigh_phase_velocity(best, f[idx], mode=m) for m in _model_modes(k)]
        cands = np.array(cands)
        dist = np.where(np.isfinite(cands), np.abs(cands - c[idx][None]), np.inf)
        pick = np.argmin(dist, axis=0)
        c_best[idx] = cands[pick, np.arange(idx.size)]
    return InversionResult(
        f=f, c=c, sd=sd, mode=int(labels.min()), thickness=thick, c_s=cs, c_p=cp, rho=rho, misfit=ms[keep],
        acceptance=level, best=best, c_best=c_best,
        depth=z, c_s_band=_widened(_band(band_h, band_cs, z), z, res_cons, res_opt, prior),
        band_thickness=band_h, band_c_s=band_cs,
        lambda_min=lam_min, lambda_max=lam_max,
        resolved_depth=res_opt, resolved_depth_conservative=res_cons, n_evaluated=int(ms.size),
        velocity=velocity, seed=seed, data_mode=labels.copy(), prior_c_s=prior, error_scale=scale,
        passed=_passes_fit_test(float(ms.min()), f.size, n_par))

