r"""Layered elastic sites and the Rayleigh phase velocities of their modes (disba).

A stack of horizontal, homogeneous, isotropic elastic layers over a half-space
(:class:`LayeredProfile`) and the phase velocity of its fundamental (or a higher)
Rayleigh mode, :func:`rayleigh_phase_velocity`: the forward model of the dispersion
inversion (:mod:`vsoil.survey.inversion`).

Forward model. The phase velocity is computed with **disba** (Luu [4]_), a numba port
of Herrmann's *surf96* (Computer Programs in Seismology: Dunkin's compound-matrix form
of the Thomson-Haskell propagator, root bracketing in phase velocity and refinement to
:math:`10^{-6}` relative). disba is the one field library this physics module uses. It
is imported lazily, inside the functions that need it: importing disba loads
``matplotlib.pyplot`` (its velocity-model plotting) and numba loads ``yaml``, which the
physics layer must not pull in at import (tests/test_layers.py). disba works in km,
km/s and g/cm³ with periods :math:`T=1/f` sorted ascending; the conversion is done
here, the interface is SI.

Depth of investigation. A Rayleigh wave of wavelength :math:`\lambda=c/f` senses
the top :math:`\approx\lambda/3`-:math:`\lambda/2`; Foti et al. [2]_ take the
resolved depth as :math:`\lambda_\mathrm{max}/2` (optimistic) to
:math:`\lambda_\mathrm{max}/3` (conservative), :func:`resolved_depth`.

All quantities SI: frequency [Hz], speeds [m/s], thickness and depth [m],
density [kg/m³].

References
----------
.. [2] S. Foti et al., "Guidelines for the good practice of surface wave analysis: a
   product of the InterPACIFIC project", Bull. Earthquake Eng. 16 (2018) 2367-2420.
.. [4] K. Luu, disba: numba-accelerated computation of surface wave dispersion
   (2021), https://github.com/keurfonluu/disba ; R. B. Herrmann, "Computer Programs
   in Seismology", Saint Louis University (surf96).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vsoil.checks import finite, positive, series
from vsoil.checks import poisson_ratio as _check_nu
from vsoil.survey.sasw import p_to_s_ratio

__all__ = ["LayeredProfile", "rayleigh_phase_velocity", "resolved_depth", "DC_FRACTION",
           "RESOLVED_DEPTH_FRACTIONS"]

#: disba's root-search step in phase velocity, as a fraction of the model's slowest c_S
#: [-] (disba's default 5 m/s suits crustal speeds; soft soil needs a finer step not to
#: step over two close roots). The root is then refined to 1e-6 relative; on the 3-layer
#: test site a step of 0.04 % of c_S gives the same curve within 1.4e-6.
DC_FRACTION = 0.01
#: Resolved depth as a fraction of the longest wavelength: (conservative, optimistic), Foti et al. (2018).
RESOLVED_DEPTH_FRACTIONS = (1.0 / 3.0, 1.0 / 2.0)
_KM = 1.0e-3  # m -> km, m/s -> km/s
_G_CM3 = 1.0e-3  # kg/m^3 -> g/cm^3


# --------------------------------------------------------------------------- model
def _layer_array(name, value, n):
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,):
        raise ValueError(f"{name} must be a scalar or have one value per layer ({n}), got shape {arr.shape}")
    return arr


@dataclass(frozen=True, eq=False)
class LayeredProfile:
    """Horizontally layered elastic site: layers over a half-space.

    Parameters
    ----------
    thickness : array_like
        Thickness of each layer, top first; the last entry is the half-space and must
        be 0 (or inf) [m].
    c_s : array_like
        S-wave speed :term:`c_S` of each layer [m/s].
    c_p : array_like
        P-wave speed :term:`c_P` of each layer, with :math:`c_P\\ge\\sqrt2\\,c_S`
        (Poisson's ratio >= 0) [m/s].
    rho : array_like
        Density :term:`rho` of each layer [kg/m^3].
    """

    thickness: np.ndarray
    c_s: np.ndarray
    c_p: np.ndarray
    rho: np.ndarray

    def __post_init__(self):
        h = np.atleast_1d(np.asarray(self.thickness, dtype=float))
        if h.ndim != 1 or h.size == 0:
            raise ValueError(f"thickness must be a non-empty 1-D array, got shape {h.shape}")
        n = h.size
        if not (h[-1] == 0.0 or h[-1] == np.inf):
            raise ValueError(f"the last layer is the half-space: its thickness must be 0 (or inf), got {h[-1]!r}")
        h = h.copy()
        h[-1] = 0.0
        if n > 1:
            positive("thickness (layers above the half-space)", h[:-1])
        c_s = positive("c_s", _layer_array("c_s", self.c_s, n))
        c_p = positive("c_p", _layer_array("c_p", self.c_p, n))
        rho = positive("rho", _layer_array("rho", self.rho, n))
        if np.any(c_p < math.sqrt(2.0) * c_s * (1.0 - 1e-12)):
            raise ValueError(f"c_p/c_s = {c_p / c_s} < sqrt(2) implies a negative Poisson's ratio")
        for name, arr in (("thickness", h), ("c_s", c_s), ("c_p", c_p), ("rho", rho)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @classmethod
    def from_poisson(cls, thickness, c_s, rho, poisson_ratio):
        """Build a profile whose c_P follows from c_S and Poisson's ratio.

        Parameters
        ----------
        thickness : array_like
            Layer thicknesses, last 0 for the half-space [m].
        c_s : array_like
            S-wave speed of each layer [m/s].
        rho : array_like
            Density, a scalar or one per layer [kg/m^3].
        poisson_ratio : float or array_like
            Poisson's ratio :term:`nu`, a scalar or one per layer, in [0, 0.5) [-].

        Returns
        -------
        LayeredProfile
            The profile, :math:`c_P=c_S\\sqrt{2(1-\\nu)/(1-2\\nu)}`.
        """
        n = np.atleast_1d(np.asarray(thickness, dtype=float)).size
        nu = _layer_array("poisson_ratio", poisson_ratio, n)
        for v in nu:
            _check_nu(v)
        c_s = _layer_array("c_s", c_s, n)
        return cls(thickness, c_s, c_s * p_to_s_ratio(nu), rho)

    @property
    def n_layers(self):
        """Number of layers, the half-space included."""
        return int(self.thickness.size)

    @property
    def interfaces(self):
        """Depths of the layer boundaries below the surface [m], one fewer than layers."""
        return np.cumsum(self.thickness[:-1])

    @property
    def poisson_ratio(self):
        """Poisson's ratio of each layer, eq (3) [-]."""
        r2 = (self.c_p / self.c_s) ** 2
        return (r2 - 2.0) / (2.0 * (r2 - 1.0))

    def c_s_at(self, z):
        """Evaluate the S-wave speed at depths (a boundary belongs to the layer below).

        Parameters
        ----------
        z : array_like
            Depths below the surface, >= 0 [m].

        Returns
        -------
        numpy.ndarray
            S-wave speed at ``z`` [m/s].
        """
        z = finite("z", z, minimum=0.0)
        return self.c_s[np.searchsorted(self.interfaces, z, side="right")]

    def phase_velocity(self, f, *, mode=0):
        """Compute the Rayleigh phase velocity of this profile (:func:`rayleigh_phase_velocity`).

        Parameters
        ----------
        f : array_like
            Frequencies > 0 [Hz].
        mode : int, optional
            Mode number, 0 for the fundamental.

        Returns
        -------
        numpy.ndarray
            Phase velocity, nan where the mode does not exist [m/s].
        """
        return rayleigh_phase_velocity(self, f, mode=mode)


# --------------------------------------------------------------------------- forward
def _disba():
    # imported here: disba loads matplotlib.pyplot and numba loads yaml (module docstring)
    from disba import DispersionError, PhaseDispersion
    return PhaseDispersion, DispersionError


def _curve_km(periods, h_km, vp_km, vs_km, rho_g, mode, dc):
    """disba phase velocity [km/s] at ascending ``periods``; nan where the mode is absent.

    Raises disba's DispersionError when the fundamental-mode search fails.
    """
    PhaseDispersion, _ = _disba()
    pd = PhaseDispersion(h_km, vp_km, vs_km, rho_g, dc=dc)
    cd = pd(periods, mode=mode, wave="rayleigh")
    out = np.full(periods.size, np.nan)
    if cd.period.size:
        out[np.searchsorted(periods, cd.period)] = cd.velocity
    return out


def _frequencies(f):
    f = positive("f", series("f", f, promote_scalar=True))
    if np.unique(f).size != f.size:
        raise ValueError("f must not repeat a frequency")
    return f


def rayleigh_phase_velocity(profile, f, *, mode=0):
    """Compute the Rayleigh-wave phase velocity of a layered half-space with disba.

    Parameters
    ----------
    profile : LayeredProfile
        The site.
    f : array_like
        Frequencies > 0, any order, no repeats [Hz].
    mode : int, optional
        Mode number: 0 the fundamental, 1 the first higher mode, ...

    Returns
    -------
    numpy.ndarray
        Phase velocity at ``f`` (same order), nan where the mode does not exist (below
        a higher mode's cut-off, or where disba's root search fails) [m/s].

    Raises
    ------
    ValueError
        If ``f`` is not a finite positive series or ``mode`` not an integer >= 0.
    """
    if not isinstance(profile, LayeredProfile):
        raise ValueError(f"profile must be a LayeredProfile, got {type(profile).__name__}")
    f = _frequencies(f)
    if isinstance(mode, bool) or not isinstance(mode, (int, np.integer)) or mode < 0:
        raise ValueError(f"mode must be an integer >= 0, got {mode!r}")
    order = np.argsort(-f)  # ascending period
    periods = 1.0 / f[order]
    args = (profile.thickness * _KM, profile.c_p * _KM, profile.c_s * _KM, profile.rho * _G_CM3)
    dc = DC_FRACTION * float(profile.c_s.min()) * _KM
    _, DispersionError = _disba()
    try:
        c_sorted = _curve_km(periods, *args, int(mode), dc)
    except DispersionError:
        # the fundamental search failed somewhere: retry frequency by frequency
        c_sorted = np.full(periods.size, np.nan)
        for i, t in enumerate(periods):
            try:
                c_sorted[i] = _curve_km(np.array([t]), *args, int(mode), dc)[0]
            except DispersionError:
                pass
    out = np.empty(f.size)
    out[order] = c_sorted / _KM
    return out


def resolved_depth(f, c):
    """Compute the depth range resolved by a dispersion curve, lambda_max/3 to lambda_max/2.

    Parameters
    ----------
    f : array_like
        Frequencies [Hz].
    c : array_like
        Phase velocities at ``f`` [m/s].

    Returns
    -------
    conservative : float
        :math:`\\lambda_\\mathrm{max}/3` (Foti et al. 2018) [m].
    optimistic : float
        :math:`\\lambda_\\mathrm{max}/2` [m].
    """
    f = positive("f", series("f", f))
    c = positive("c", series("c", c))
    lam_max = float(np.max(c / f))
    return RESOLVED_DEPTH_FRACTIONS[0] * lam_max, RESOLVED_DEPTH_FRACTIONS[1] * lam_max


