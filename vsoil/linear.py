"""The coupled linear frequency-domain solve, eqs (24)-(33) of Hildebrand et al. (2008).

The roughness is an ideal displacement source between the soil and the tyre, which
act as two springs in series (eq 24). Every quantity is evaluated at all
frequencies at once.

Two representations are carried side by side:

- one-sided PSDs per Hz (``S_*``) [unit^2/Hz], from which z_rms follows without
  any choice of bandwidth;
- complex band amplitudes (``F``, ``Y_soil`` ... ) = transfer function x Y, with
  Y = sqrt(2 Delta f S_YY) (eq 23) for the grid's own band widths Delta f (the
  paper never states Delta f; the figures depend on it, z_rms does not).

Arrays and small dataclasses in and out (numpy only); the case-level stage that
reads a config case and packs a dataset is :func:`vsoil.study.stages.linear_stage`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import halfspace, roughness


def system_stiffness(K_soil, K_veh):
    """Series dynamic stiffness of soil and vehicle, eq (24) [N/m].

    .. math:: K_{sys} = \\frac{K_{soil} K_{veh}}{K_{soil} + K_{veh}}

    ``K_soil = inf`` (rigid ground) gives K_veh exactly.
    """
    K_soil = np.asarray(K_soil, complex)
    K_veh = np.asarray(K_veh, complex)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = 1.0 / (1.0 / K_soil + 1.0 / K_veh)
    return out


def contact_response(K_soil, K_veh, Y):
    """Contact force and the two displacements that share the roughness, eqs (25b)-(27b).

    Returns ``(F, Y_soil, Y_veh)`` with F = K_sys Y [N], Y_soil = F/K_soil,
    Y_veh = F/K_veh [m]; by construction Y_soil + Y_veh = Y.
    """
    K_sys = system_stiffness(K_soil, K_veh)
    F = K_sys * Y
    return F, F / K_soil, F / K_veh


def compaction_ratio(eps_c, eps_e):
    """Compaction per cycle over elastic displacement, eq (31b): eps_c/eps_e = pi eta [-]."""
    return np.asarray(eps_c, float) / np.asarray(eps_e, float)


def passage_cycles(frequency, *, radius, speed):
    """Load cycles received under the contact patch, eq (32): f 2r / V [-]."""
    return np.asarray(frequency, float) * 2.0 * radius / speed


def band_mean_square(frequency, psd, band):
    """Integral of a one-sided PSD over ``band = (f_lo, f_hi)`` [unit^2].

    Trapezoid rule on the grid points inside the band, with the band edges added
    by log-log interpolation of the PSD. The grid must cover the band.
    """
    f = np.asarray(frequency, float)
    psd = np.asarray(psd, float)
    lo, hi = float(band[0]), float(band[1])
    if lo < f[0] * (1 - 1e-12) or hi > f[-1] * (1 + 1e-12) or not lo < hi:
        raise ValueError(f"band [{lo}, {hi}] Hz is not inside the grid [{f[0]}, {f[-1]}] Hz")
    inside = (f > lo) & (f < hi)
    edges = np.log([lo, hi])
    with np.errstate(divide="ignore"):
        log_psd = np.log(np.maximum(psd, np.finfo(float).tiny))
    psd_edges = np.exp(np.interp(edges, np.log(f), log_psd))
    ff = np.concatenate([[lo], f[inside], [hi]])
    pp = np.concatenate([[psd_edges[0]], psd[inside], [psd_edges[1]]])
    return np.trapezoid(pp, ff, axis=-1)


@dataclass(frozen=True)
class InputSpectrum:
    """The roughness input at the contact on a frequency grid (eqs 22-23, 34-35).

    Attributes
    ----------
    frequency : numpy.ndarray
        Frequency grid [Hz].
    omega : numpy.ndarray
        Angular frequency 2 pi f [rad/s].
    delta_f : numpy.ndarray
        Band width of each grid point [Hz] (:func:`vsoil.roughness.log_bin_widths`).
    S_YY : numpy.ndarray
        One-sided roughness displacement PSD per Hz [m^2/Hz] (eq 22 with eqs 34-35).
    Y : numpy.ndarray
        Band amplitude sqrt(2 delta_f S_YY) [m] (eq 23).
    """

    frequency: np.ndarray
    omega: np.ndarray
    delta_f: np.ndarray
    S_YY: np.ndarray
    Y: np.ndarray


def input_spectrum(frequency, *, speed, radius, roughness_params):
    """The roughness input of the linear and non-linear solves on ``frequency`` [Hz].

    Parameters
    ----------
    frequency : array_like
        Strictly increasing positive frequencies [Hz].
    speed : float
        Vehicle speed V_veh [m/s].
    radius : float
        Contact radius r [m] (the contact filter of eq 35).
    roughness_params : mapping
        ``c_sp`` [m^2/(cycle/m)], ``n`` [-], ``contact_filter`` and ``n_filtered`` [-]
        (eqs 34-35).

    Returns
    -------
    InputSpectrum
    """
    f = np.asarray(frequency, float)
    delta_f = roughness.log_bin_widths(f)
    S_YY = roughness.temporal_psd(f, speed=speed, radius=radius, **roughness_params)
    return InputSpectrum(frequency=f, omega=2.0 * np.pi * f, delta_f=delta_f, S_YY=S_YY,
                         Y=roughness.band_amplitude(S_YY, delta_f))


@dataclass(frozen=True)
class Solution:
    """Arrays shared by the linear and non-linear solves over ``frequency`` [Hz] (SI units).

    Complex band amplitudes (``Y``, ``F``, ``Y_*``, ``z``) are transfer function x Y
    [m or N]; PSDs (``S_*``) are one-sided per Hz; stiffnesses ``K_*`` [N/m];
    ``alpha`` is the elastic half-space receptance [m/N]; ``z_rms_df`` and
    ``z_rms_domega`` [m] the rms sinkage of eq (33) in the per-Hz and literal
    readings over ``sinkage_band`` (f_lo, f_hi) [Hz].
    """

    frequency: np.ndarray
    delta_f: np.ndarray
    S_YY: np.ndarray
    Y: np.ndarray
    alpha: np.ndarray
    K_soil: np.ndarray
    K_veh: np.ndarray
    K_sys: np.ndarray
    F: np.ndarray
    Y_soil: np.ndarray
    Y_veh: np.ndarray
    Y_unsprung: np.ndarray
    Y_sprung: np.ndarray
    Y_c: np.ndarray
    z: np.ndarray
    Y_sprung_rigid: np.ndarray
    Y_unsprung_rigid: np.ndarray
    S_zz: np.ndarray
    z_rms_df: float
    z_rms_domega: float
    sinkage_band: tuple

    def psd(self, amplitude):
        """One-sided PSD per Hz of a band amplitude of this solution [unit^2/Hz].

        Parameters
        ----------
        amplitude : numpy.ndarray
            Complex band amplitude on this solution's grid [unit].

        Returns
        -------
        numpy.ndarray
            |amplitude|^2 / (2 delta_f) [unit^2/Hz].
        """
        return np.abs(amplitude) ** 2 / (2.0 * self.delta_f)


@dataclass(frozen=True)
class LinearSolution(Solution):
    """The linear solve (eqs 10-33): :class:`Solution` and the compaction ratio eps_c/eps_e [-]."""

    compaction_ratio: float


def solve(frequency, *, soil, vehicle, radius, speed, roughness_params, sinkage_band,
          receptance_method="fast"):
    """Linear vehicle-soil solve over ``frequency`` [Hz], eqs (10)-(33).

    Parameters
    ----------
    frequency : strictly increasing positive 1-D array [Hz]
    soil : :class:`vsoil.soil.SoilProperties`
    vehicle : :class:`vsoil.vehicle.Vehicle`
    radius : contact radius r [m]; speed : V_veh [m/s]
    roughness_params : mapping with ``c_sp`` [m^2/(cycle/m)], ``n`` [-],
        ``contact_filter`` and ``n_filtered`` (eqs 34-35)
    sinkage_band : (f_lo, f_hi) of the z_rms integral [Hz]
    receptance_method : passed to :func:`vsoil.halfspace.receptance`

    Returns
    -------
    LinearSolution
    """
    inp = input_spectrum(frequency, speed=speed, radius=radius, roughness_params=roughness_params)
    f, omega, delta_f, S_YY, Y = inp.frequency, inp.omega, inp.delta_f, inp.S_YY, inp.Y
    alpha = halfspace.receptance(
        f, c_p=float(soil.c_p), c_s=float(soil.c_s), rho=float(soil.rho), radius=radius,
        method=receptance_method,
    )
    K_soil = halfspace.soil_stiffness(alpha, float(soil.eta))
    K_veh = vehicle.dynamic_stiffness(omega)
    K_sys = system_stiffness(K_soil, K_veh)
    F, Y_soil, Y_veh = contact_response(K_soil, K_veh, Y)
    Y_U, Y_S = vehicle.body_responses(omega, Y_veh)
    Y_U_rigid, Y_S_rigid = vehicle.body_responses(omega, Y + 0j)
    ratio = float(compaction_ratio(soil.eps_c, soil.eps_e))
    Y_c = ratio * Y_soil
    z = Y_c * passage_cycles(f, radius=radius, speed=speed)
    S_zz = (ratio * passage_cycles(f, radius=radius, speed=speed)) ** 2 * (
        np.abs(K_sys / K_soil) ** 2 * S_YY
    )
    ms = band_mean_square(f, S_zz, sinkage_band)
    return LinearSolution(
        frequency=f, delta_f=delta_f, S_YY=S_YY, Y=Y, alpha=alpha, K_soil=K_soil,
        K_veh=K_veh, K_sys=K_sys, F=F, Y_soil=Y_soil, Y_veh=Y_veh, Y_unsprung=Y_U,
        Y_sprung=Y_S, Y_c=Y_c, z=z, Y_sprung_rigid=Y_S_rigid, Y_unsprung_rigid=Y_U_rigid,
        S_zz=S_zz, z_rms_df=float(np.sqrt(ms)), z_rms_domega=float(np.sqrt(2.0 * np.pi * ms)),
        compaction_ratio=ratio, sinkage_band=tuple(float(b) for b in sinkage_band),
    )


