"""A table of the dimensionless receptance integral of the disk on a half-space, eqs (10)-(13).

The receptance of a rigid disk of radius r on a homogeneous half-space is alpha = -A I(kappa, x)
with A = 2 c_P^2/(pi rho c_S^4 r) (:func:`vsoil.ground.halfspace.receptance_prefactor`) and a
dimensionless integral I of kappa = c_P/c_S and x = k_P r alone. :class:`IntegralTable`
tabulates I once (a cubic spline in a mapped x, barycentric Chebyshev interpolation in kappa)
to a measured relative error <= ``rtol`` against :func:`vsoil.ground.halfspace.receptance`,
so that a batch of many soils (:func:`vsoil.study.batch.solve_many`, ``receptance="table"``)
costs one table and then ~1 ms per soil; :func:`integral_table` returns a cached one.
:mod:`vsoil.study.batch` re-exports both names.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy import interpolate, special

from vsoil.ground import halfspace
from .._docstrings import expand_module


def _x_of_s(s, c):
    """Solve ln x + c x = s for x > 0 (vectorised Newton in ln x, Lambert-W start)."""
    s = np.asarray(s, float)
    with np.errstate(over="ignore"):
        arg = c * np.exp(s)
    guess = np.where(np.isfinite(arg), special.lambertw(np.where(np.isfinite(arg), arg, 1.0)).real / c,
                     s / c)
    y = np.log(guess)
    for _ in range(50):
        g = y + c * np.exp(y) - s
        step = g / (1.0 + c * np.exp(y))
        y -= step
        if np.max(np.abs(step)) < 1e-15 * max(1.0, np.max(np.abs(y))):
            break
    return np.exp(y)


class IntegralTable:
    """Tabulated dimensionless receptance integral I(kappa, x), x = k_P r, kappa = c_P/c_S.

    alpha(f) = -A I(kappa, 2 pi f r / c_P) with A the prefactor of eq (10)
    (:func:`vsoil.ground.halfspace.receptance_prefactor`), so one table serves every
    soil whose Poisson's ratio nu = (kappa^2 - 2)/(2(kappa^2 - 1)) and k_P r lie
    inside it, whatever its rho and r.

    Parameters
    ----------
    kappa_range : tuple of float
        Range ``(kappa_min, kappa_max)`` of c_P/c_S, both > 1 [-].
    x_range : tuple of float
        Range ``(x_min, x_max)``, 0 < x_min < x_max, of k_P r = omega r / c_P [-].
    rtol : float, optional
        Target relative error of the interpolated I (and so of alpha) [-].
    step : float, optional
        Node spacing of the x grid in the mapped coordinate s (see Notes) [-].
    max_nodes : int, optional
        Largest number of kappa intervals (a power of 2) before giving up.

    Attributes
    ----------
    kappa_nodes : numpy.ndarray
        Chebyshev-Lobatto nodes in kappa [-].
    x_nodes : numpy.ndarray
        Nodes in k_P r [-].
    error_estimate : float
        Max(error at the kappa check points, x-spline error at the midpoints of
        the x grid for the two extreme kappas) [-], <= rtol; measured, not a
        rigorous bound (``tests/test_batch.py`` checks random soils against it).
    kappa_level_errors : list of (int, float)
        Measured error of each refinement level.
    n_evaluations : int
        Calls of the fast receptance made to build the table.

    Notes
    -----
    *x direction*: nodes uniform in s = ln x + zeta_0,max x, i.e. log-spaced
    (relative step ``step``) for k_P r << 1/zeta_0 and uniformly spaced
    (step/zeta_0) at large k_P r, where I oscillates with wavenumbers 2, 2 kappa
    and 2 zeta_0 (branch points zeta = 1, kappa and the Rayleigh pole); a
    not-a-knot cubic spline in s. Measured (nu = 0.479 and 0.49, k_P r up to 40):
    relative error 1.6e-9 at step 0.02; the default 0.04 gives ~3e-8.

    *kappa direction*: Chebyshev-Lobatto nodes in kappa (not in nu: the
    oscillations cos(2 kappa x) are uniform in kappa; for nu in [0.25, 0.49] and
    k_P r <= 8, 64 Chebyshev intervals give 4.5e-8 in kappa but 3e-2 in nu), with
    barycentric interpolation. The number of intervals (16, 32, ...) is doubled
    (nested nodes) until the interpolant matches the direct integral to ``rtol``
    at every x on up to 8 check kappas (midpoints, in the Chebyshev angle, of
    node intervals spread over the range, end intervals included).

    Every tabulated value comes from :func:`vsoil.ground.halfspace.receptance`
    (``method="fast"``) with c_P = kappa, c_S = 1, rho = 1, r = 1.
    """

    def __init__(self, kappa_range, x_range, *, rtol=1e-6, step=0.07, max_nodes=512):
        k_lo, k_hi = (float(v) for v in kappa_range)
        x_lo, x_hi = (float(v) for v in x_range)
        if not (1.0 < k_lo < k_hi and np.isfinite(k_hi)):
            raise ValueError(f"kappa_range must satisfy 1 < min < max, got {kappa_range!r}")
        if not (0.0 < x_lo < x_hi and np.isfinite(x_hi)):
            raise ValueError(f"x_range must satisfy 0 < min < max, got {x_range!r}")
        self.kappa_range = (k_lo, k_hi)
        self.x_range = (x_lo, x_hi)
        self.rtol = float(rtol)
        self.n_evaluations = 0
        # zeta_0 = kappa / (c_R/c_S) grows with kappa; take the larger end to be safe
        self._c = max(halfspace.rayleigh_pole(k_lo), halfspace.rayleigh_pole(k_hi))
        for _ in range(4):
            s = self._s_grid(step)
            x = _x_of_s(s, self._c)
            x[0], x[-1] = x_lo, x_hi
            s = self._s(x)
            err_x = self._x_error(s, x, (k_lo, k_hi))
            if err_x <= 0.5 * self.rtol:
                break
            step *= 0.5
        self.step = step
        self.x_nodes, self._s_nodes = x, s
        kappa, values, err_k = self._kappa_levels(x, max_nodes)
        self.kappa_nodes = kappa
        self.error_estimate = max(err_x, err_k)
        n = kappa.size - 1
        w = np.ones(n + 1)
        w[1::2] = -1.0
        w[0] *= 0.5
        w[-1] *= 0.5
        self._bary_w = w
        coef = interpolate.CubicSpline(s, values, axis=0).c  # (4, n_x - 1, n_kappa), not-a-knot
        self._coef_shape = coef.shape[:2]
        self._coef_re = np.ascontiguousarray(coef.real.reshape(-1, coef.shape[2]))
        self._coef_im = np.ascontiguousarray(coef.imag.reshape(-1, coef.shape[2]))

    # -- construction helpers --------------------------------------------------
    def _s(self, x):
        return np.log(x) + self._c * x

    def _s_grid(self, step):
        s0, s1 = self._s(self.x_range[0]), self._s(self.x_range[1])
        return np.linspace(s0, s1, int(np.ceil((s1 - s0) / step)) + 1)

    def _direct(self, x, kappa):
        """I(kappa, x) from the fast receptance (c_P = kappa, c_S = rho = r = 1)."""
        self.n_evaluations += 1
        f = x * kappa / (2.0 * np.pi)
        alpha = halfspace.receptance(f, c_p=kappa, c_s=1.0, rho=1.0, radius=1.0)
        return -alpha / (2.0 * kappa**2 / np.pi)

    def _x_error(self, s, x, kappas):
        sm = 0.5 * (s[1:] + s[:-1])
        xm = _x_of_s(sm, self._c)
        sm = self._s(xm)
        err = 0.0
        for k in kappas:
            spline = interpolate.CubicSpline(s, self._direct(x, k))
            ref = self._direct(xm, k)
            err = max(err, float(np.max(np.abs(spline(sm) / ref - 1.0))))
        return err

    def _kappa_levels(self, x, max_nodes):
        k_lo, k_hi = self.kappa_range
        mid, half = 0.5 * (k_lo + k_hi), 0.5 * (k_hi - k_lo)

        def nodes(n):
            return mid + half * np.cos(np.pi * np.arange(n + 1) / n)

        n = 16
        vals = np.array([self._direct(x, k) for k in nodes(n)])
        self.kappa_level_errors = []  # (n, measured error of the n-interval interpolant)
        while True:
            # check points: midpoints (in the Chebyshev angle) of up to 8 node intervals,
            # spread over the range, ends included -- where the interpolation error peaks
            j = np.unique(np.linspace(0, n - 1, min(n, 8)).round().astype(int))
            check = mid + half * np.cos(np.pi * (j + 0.5) / n)
            lam = np.array([self._bary_weights(nodes(n), k) for k in check])
            ref = np.array([self._direct(x, k) for k in check])
            err = float(np.max(np.abs((lam @ vals) / ref - 1.0)))
            self.kappa_level_errors.append((n, err))
            if err <= self.rtol:
                break
            if 2 * n > max_nodes:
                raise RuntimeError(
                    f"IntegralTable: kappa interpolation did not reach rtol={self.rtol:g} with "
                    f"{n} Chebyshev intervals (kappa {k_lo:g}-{k_hi:g}, k_P r {self.x_range[1]:g})"
                )
            new = np.array([self._direct(x, k) for k in nodes(2 * n)[1::2]])  # nested nodes
            merged = np.empty((2 * n + 1, x.size), complex)
            merged[0::2], merged[1::2] = vals, new
            vals, n = merged, 2 * n
        # descending Chebyshev order: keep it (barycentric weights below match)
        return nodes(n), vals.T.copy(), err

    @staticmethod
    def _bary_weights(nodes, t):
        n = nodes.size - 1
        w = np.ones(n + 1)
        w[1::2] = -1.0
        w[0] *= 0.5
        w[-1] *= 0.5
        d = t - nodes
        hit = np.nonzero(d == 0.0)[0]
        if hit.size:
            out = np.zeros(n + 1)
            out[hit[0]] = 1.0
            return out
        c = w / d
        return c / c.sum()

    # -- evaluation --------------------------------------------------------------
    def integral(self, kappa, x):
        """Interpolate I(kappa, x) for one kappa and an array of x = k_P r.

        Parameters
        ----------
        kappa : float
            Speed ratio c_P/c_S inside the table range [-].
        x : array_like
            Dimensionless frequency k_P r inside the table range [-].

        Returns
        -------
        numpy.ndarray
            I(kappa, x), complex [-].

        Raises
        ------
        ValueError
            If kappa or x lies outside the table.
        """
        kappa = float(kappa)
        x = np.asarray(x, float)
        k_lo, k_hi = self.kappa_range
        tol = 1e-12 * k_hi
        if not (k_lo - tol <= kappa <= k_hi + tol):
            raise ValueError(f"kappa = {kappa} outside the table range [{k_lo}, {k_hi}]")
        x_lo, x_hi = self.x_range
        if x.size and (x.min() < x_lo * (1 - 1e-12) or x.max() > x_hi * (1 + 1e-12)):
            raise ValueError(f"k_P r outside the table range [{x_lo}, {x_hi}]")
        lam = self._bary_weights(self.kappa_nodes, kappa)
        # the spline is linear in its data: combine the coefficients, then evaluate
        coef = (self._coef_re @ lam + 1j * (self._coef_im @ lam)).reshape(self._coef_shape)
        return interpolate.PPoly(coef, self._s_nodes, extrapolate=True)(self._s(x))

    def receptance(self, frequency, *, c_p, c_s, rho, radius):
        """Interpolate the receptance alpha (eqs 10-13).

        Parameters
        ----------
        frequency : array_like
            Frequency > 0 [Hz].
        {disk_on_half_space}

        Returns
        -------
        numpy.ndarray
            Receptance :term:`alpha`, complex [m/N].
        """
        pref = halfspace.receptance_prefactor(c_p=c_p, c_s=c_s, rho=rho, radius=radius)
        x = 2.0 * np.pi * float(radius) / float(c_p) * np.asarray(frequency, float)
        return -pref * self.integral(float(c_p) / float(c_s), x)


def _snap_kappa(lo, hi):
    q = 0.125
    lo_s = np.floor(lo / q) * q
    lo_s = lo_s if lo_s > 1.0 else 1.0 + 0.5 * (lo - 1.0)
    hi_s = max(np.ceil(hi / q) * q, lo_s + q)
    return float(lo_s), float(hi_s)


def _snap_x(lo, hi):
    q = 4.0  # lattice 2^(k/4)
    return (float(2.0 ** (np.floor(q * np.log2(lo)) / q)),
            float(2.0 ** (np.ceil(q * np.log2(hi * (1 + 1e-12))) / q)))


@lru_cache(maxsize=4)
def _cached_table(kappa_range, x_range, rtol):
    return IntegralTable(kappa_range, x_range, rtol=rtol)


def integral_table(kappa_range, x_range, *, rtol=1e-6):
    """Return a cached :class:`IntegralTable` covering ``kappa_range`` x ``x_range``.

    The ranges are widened to a lattice (kappa to multiples of 1/8, k_P r to
    powers of 2^(1/4)) so that similar batches reuse one table.

    Parameters
    ----------
    kappa_range : tuple of float
        Range of c_P/c_S [-].
    x_range : tuple of float
        Range of k_P r [-].
    rtol : float, optional
        Target relative error [-].

    Returns
    -------
    IntegralTable
        The (possibly shared) table.
    """
    return _cached_table(_snap_kappa(*kappa_range), _snap_x(*x_range), float(rtol))


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())
