"""The machine on one ground: its solve, the wayside field and the PPV at a distance.

Part of the machine stage (:mod:`vsoil.study.machine`, which re-exports every name here).

A case may describe the whole machine (``machine:``, schema ``$defs.case.machine``) instead of
the quarter car (``vehicle:`` + ``contact_radius``). It turns that block into a
:class:`vsoil.vehicle.machine.Machine` and solves it on the case's soil, roughness and frequency grid
(docs/machine.md). The same builder does the cross-key checks of the config layer
(:func:`machine_from_case` with the config's ``fail``), so a valid case builds and solves.

Wheel statics. The sprung mass a wheel carries is its share of the body weight on equal
supports, the least-squares (minimum-norm) solution of T^T T b = (1, 0[, 0]); for two axles on
one track it is M b/L and M a/L, and a single axle under the centre of mass carries M/n_wheels
(its pitch is not restrained, and needs none). It turns ``suspension_frequency`` and
``suspension_damping_ratio`` into k_susp and C_susp with eqs (20, 21), as
:func:`vsoil.vehicle.quarter_car.vehicle_from_config` does for the quarter car. The wheel load for the
contact patch is then the statics of the body on its springs in series (k_susp, k_tire),
plus the unsprung weight m_w g; for the statically determinate layouts it is again the share.

Layered ground: a case with ``soil.layers`` is solved on that profile
(:func:`vsoil.ground.coupling.layered_ground_coupling` in :func:`machine_solution`, so also in
:func:`inflation_sweep` and :func:`vsoil.study.machine_sweep.machine_grid_sweep`), and its wayside field (so also the
sweep's PPV) is the layered point load's (``profile=`` of :mod:`vsoil.ground.machine_field`,
the wayside's loss factor, or ``q_s``/``q_p`` of a layer, as complex moduli:
:func:`vsoil.study.layered.wave_profile`). Its time-domain passage fits every contact to the
layered receptance (:mod:`vsoil.study.machine_passage`).

Wayside field (:func:`machine_wayside`): the contact forces of every wheel, per uncorrelated
input component, drive the point load (Lamb's, or the layered ground's) from each wheel's position, summed coherently
(:mod:`vsoil.ground.machine_field`), on the receiver grid and at the named receivers of the case's
``wayside:`` block (the quarter car's keys), with the DIN 4150-3 screening per receiver row and
per named receiver.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import assessment
from vsoil.ground import coupling
from vsoil.ground import machine_field
from vsoil.vehicle import machine as mc
from .._docstrings import expand_module
from .config import case_frequencies
from .machine_case import _at_pressure, machine_from_case
from .stages import characterize_case
from .wayside import _axis


def machine_solution(case, soil=None, receptance_method="fast", ground=None, profile=None):
    """Run :func:`vsoil.vehicle.machine.solve` for a validated machine case.

    On a layered site (``soil.layers``) the ground compliance is that of the layered
    profile (:func:`vsoil.ground.coupling.layered_ground_coupling`, the soil's eq (14) loss factor);
    otherwise the half-space's of the case's c_p, c_s (:func:`vsoil.ground.coupling.ground_coupling`).

    Parameters
    ----------
    case : mapping
        Validated case with a ``machine`` block.
    {stage_options}
    ground : vsoil.ground.coupling.GroundCoupling, optional
        Ground compliance built for the same frequency grid and contacts (e.g. the
        ``solution.ground`` of the same machine at another speed).
    profile : vsoil.ground.layered.LayeredHalfSpace, optional
        Elastic layered profile to solve on instead of the case's soil (e.g. one of a
        survey's ensemble); default ``soil.layers`` if the case has it.

    Returns
    -------
    solution : vsoil.vehicle.machine.MachineSolution
        The spectra of the solve.
    machine : vsoil.vehicle.machine.Machine
        The machine solved.
    loads : numpy.ndarray
        Static wheel loads of the contact patches [N].
    """
    soil = characterize_case(case) if soil is None else soil
    machine, loads = machine_from_case(case)
    spec = case["machine"]
    speed = float(case["speed"])
    coherence = None
    if machine.has_roll and spec["track_coherence"] == "isotropic":
        width, n = float(spec["track_width"]), float(case["roughness"]["n"])
        coherence = lambda f: mc.isotropic_coherence(np.asarray(f) / speed, width, n)  # noqa: E731
    f = case_frequencies(case)
    layers = case["soil"].get("layers")
    if ground is None and (layers or profile is not None):  # layered ground: its disk receptances and Green's function
        from .layered import profile_from_layers

        profile = profile_from_layers(layers, rho=float(soil.rho)) if profile is None else profile
        ground = coupling.layered_ground_coupling(f, profile=profile,
                                            eta=float(soil.eta), positions=machine.positions(),
                                            radii=machine.radii(), loss_factor_form=case["soil"]["loss_factor_form"],
                                            cross=spec["ground_cross"])
    solution = mc.solve(f, machine=machine, soil=soil, speed=speed,
                        roughness_params=case["roughness"], sinkage_band=case["sinkage_band"],
                        coherence=coherence, receptance_method=receptance_method,
                        loss_factor_form=case["soil"]["loss_factor_form"], cross=spec["ground_cross"],
                        ground=ground)
    return solution, machine, loads


def inflation_sweep(case, soil=None, receptance_method="fast"):
    """Solve a machine case with every tyre at each pressure of ``machine.inflation_sweep``.

    Each pressure changes the contact radii (A = W/(p_i + p_c), :mod:`vsoil.vehicle.tyre`), hence
    the disk receptances, the ground coupling and the contact filters; the loads do not change.

    Parameters
    ----------
    case : mapping
        Validated machine case with ``machine.inflation_sweep``.
    {stage_options}

    Returns
    -------
    pressure : numpy.ndarray
        The inflation pressures [Pa].
    z_rms : numpy.ndarray
        RMS sinkage per passage, shape (n_pressures, n_wheels) [m].
    a_w : numpy.ndarray
        ISO 2631-1 W_k-weighted r.m.s. acceleration at the driver's seat per pressure [m/s^2].
    radius : numpy.ndarray
        Contact radii, shape (n_pressures, n_wheels) [m].
    """
    soil = characterize_case(case) if soil is None else soil
    pressure = np.asarray(case["machine"]["inflation_sweep"], float)
    z_rms, a_w, radius = [], [], []
    for p in pressure:
        solution, machine, _ = machine_solution(_at_pressure(case, p), soil=soil,
                                                receptance_method=receptance_method)
        z_rms.append(solution.z_rms)
        a_w.append(solution.a_w_driver)
        radius.append(machine.radii())
    return pressure, np.array(z_rms), np.array(a_w), np.array(radius)


@dataclass(frozen=True)
class MachineWayside:
    """The machine's wayside field: maps, band spectra and DIN 4150-3 screening.

    Parameters
    ----------
    map : vsoil.ground.farfield.WaysideMap
        Maps on the receiver grid (coherent sum of the contacts).
    receivers : dict
        Named receivers ``name -> (x, y)`` [m].
    bands : dict
        1/3-octave spectra at the receivers (:func:`vsoil.ground.machine_field.machine_band_spectra`).
    dominant_frequency : numpy.ndarray
        Frequency of the largest velocity PSD per receiver row, machine abreast [Hz].
    din_guideline : numpy.ndarray
        DIN 4150-3 guide value per row [mm/s].
    din_ratio : numpy.ndarray
        Worst PPV over x / guide value, per row [-].
    receiver_ppv : numpy.ndarray
        PPV at each named receiver over the grid's passage [m/s].
    receiver_frequency : numpy.ndarray
        Dominant frequency at each named receiver [Hz].
    receiver_checks : list of vsoil.assessment.Din4150_3Check
        DIN 4150-3 check at each named receiver.
    loss_factor : float
        Low-strain loss factor used [-].
    building_class : int
        DIN 4150-3 building class.
    """

    map: object
    receivers: dict
    bands: dict
    dominant_frequency: np.ndarray
    din_guideline: np.ndarray
    din_ratio: np.ndarray
    receiver_ppv: np.ndarray
    receiver_frequency: np.ndarray
    receiver_checks: list
    loss_factor: float
    building_class: int


def wayside_profile(case, soil, profile=None):
    """The layered profile of a case's wayside field, with its wave-path loss factors, or None.

    Parameters
    ----------
    case : mapping
        Validated case.
    soil : vsoil.ground.soil.SoilProperties
        Its soil (the density of layers without one) [kg/m^3].
    profile : vsoil.ground.layered.LayeredHalfSpace, optional
        An elastic profile (e.g. of a survey's ensemble); default ``soil.layers``.

    Returns
    -------
    vsoil.ground.layered.LayeredHalfSpace or None
        The profile with the wayside's ``loss_factor`` (or the layers' ``q_s``/``q_p``) as
        complex moduli (:func:`vsoil.study.layered.wave_profile`); None on a homogeneous soil.
    """
    from .layered import profile_from_layers, wave_profile

    layers = case["soil"].get("layers")
    if profile is None and not layers:
        return None
    spec = layers if profile is None else None
    profile = profile_from_layers(layers, rho=float(soil.rho)) if profile is None else profile
    return wave_profile(profile, float(case["wayside"]["loss_factor"]), spec)


def _field_inputs(case, solution, machine, soil, profile=None):
    """Band frequencies, force amplitudes per sqrt(Hz) and the keywords of vsoil.ground.machine_field."""
    from .layered import MAX_WAYSIDE_FREQUENCIES

    way = case["wayside"]
    f = solution.frequency
    band = np.nonzero((f >= way["f_min"]) & (f <= way["f_max"]))[0]
    wave = wayside_profile(case, soil, profile)
    if wave is not None and band.size > MAX_WAYSIDE_FREQUENCIES:
        # the layered Green's table costs ~ distances x frequencies: at most MAX_WAYSIDE_FREQUENCIES of the band,
        # evenly spread over its indices, as the quarter car's layered stage (the PSD is smooth in f)
        band = band[np.unique(np.linspace(0, band.size - 1, MAX_WAYSIDE_FREQUENCIES).round().astype(int))]
    amp = solution.F[:, :, band] / np.sqrt(2.0 * solution.delta_f[band])
    pos = machine.positions()
    kw = dict(wheel_x=pos[:, 0], wheel_y=pos[:, 1], min_distance=machine.radii())
    if wave is None:
        kw.update(c_p=float(soil.c_p), c_s=float(soil.c_s), rho=float(soil.rho), eta=float(way["loss_factor"]))
    else:
        kw["profile"] = wave
    return f[band], amp, kw


def _din_frequency(f_dom):
    """Dominant frequency within DIN 4150-3 Table 1's 1-100 Hz [Hz]."""
    return np.clip(f_dom, 1.0, 100.0)


def machine_wayside(case, solution, machine, soil):
    """Compute the wayside field of a solved machine case: maps, receivers, DIN 4150-3 screening.

    The case's ``wayside`` block (the quarter car's keys, config/README.md) gives the grid, the
    receivers, the band, the loss factor and the building class. The machine's reference point
    (its centre of mass) passes from ``wayside.x.min`` to ``wayside.x.max``.

    Parameters
    ----------
    case : mapping
        Validated machine case.
    solution : vsoil.vehicle.machine.MachineSolution
        Its solution (:func:`machine_solution`).
    machine : vsoil.vehicle.machine.Machine
        The machine solved.
    soil : vsoil.ground.soil.SoilProperties
        Soil properties of the case.

    Returns
    -------
    MachineWayside
        Maps, spectra and the DIN 4150-3 screening.
    """
    way = case["wayside"]
    f, amp, kw = _field_inputs(case, solution, machine, soil)
    x, y = _axis(way["x"]), _axis(way["y"])
    passage = (float(x[0]), float(x[-1]))
    wmap = machine_field.machine_wayside_map(x, y, f, amp, speed=case["speed"], **kw)
    receivers = {name: tuple(map(float, xy)) for name, xy in way["receivers"].items()}
    bands = machine_field.machine_band_spectra(receivers, f, amp, **kw, passage=passage)
    cls = int(way["building_class"])
    f_dom = _din_frequency(machine_field.machine_dominant_frequency(np.zeros(y.size), y, f, amp, **kw))
    guide = assessment.din4150_3_guideline(f_dom, cls)
    rx = np.array([xy[0] for xy in receivers.values()])
    ry = np.array([xy[1] for xy in receivers.values()])
    r_ppv = np.array([machine_field.machine_wayside_map([a], [b], f, amp, speed=case["speed"], passage=passage,
                                                        estimate_interpolation_error=False, **kw).ppv[0, 0]
                      for a, b in zip(rx, ry)])
    r_f = _din_frequency(machine_field.machine_dominant_frequency(np.zeros(ry.size), ry, f, amp, **kw))
    checks = [assessment.din4150_3_check(v * 1e3, fd, cls) for v, fd in zip(r_ppv, r_f)]
    return MachineWayside(map=wmap, receivers=receivers, bands=bands, dominant_frequency=f_dom,
                          din_guideline=guide, din_ratio=wmap.ppv.max(axis=0) * 1e3 / guide, receiver_ppv=r_ppv,
                          receiver_frequency=r_f, receiver_checks=checks, loss_factor=float(way["loss_factor"]),
                          building_class=cls)


#: Passage of the sweep's PPV receiver, abreast of its centre (as the quarter car's sweep) [m].
SWEEP_PASSAGE = (-30.0, 30.0)


def ppv_at_distance(case, solution, machine, soil, distance, profile=None):
    """Compute the PPV and its DIN 4150-3 screening at ``distance`` from the path, abreast of the passage centre.

    Parameters
    ----------
    case : mapping
        Validated machine case (its ``wayside`` band, loss factor and building class).
    solution : vsoil.vehicle.machine.MachineSolution
        Its solution.
    machine : vsoil.vehicle.machine.Machine
        The machine solved.
    soil : vsoil.ground.soil.SoilProperties
        Soil properties of the case.
    distance : float
        Receiver distance y from the path, left side (y > 0) [m].
    profile : vsoil.ground.layered.LayeredHalfSpace, optional
        Elastic layered profile of the field (e.g. one of a survey's ensemble); default the
        case's ground.

    Returns
    -------
    vsoil.assessment.Din4150_3Check
        PPV [mm/s] over a :data:`SWEEP_PASSAGE` passage, its dominant frequency [Hz],
        the guide value and the ratio.
    """
    f, amp, kw = _field_inputs(case, solution, machine, soil, profile)
    ppv = machine_field.machine_wayside_map([0.0], [float(distance)], f, amp, speed=case["speed"],
                                            passage=SWEEP_PASSAGE, estimate_interpolation_error=False, **kw).ppv
    f_dom = _din_frequency(machine_field.machine_dominant_frequency([0.0], [float(distance)], f, amp, **kw))[0]
    return assessment.din4150_3_check(float(ppv[0, 0]) * 1e3, f_dom, case["wayside"]["building_class"])


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())

