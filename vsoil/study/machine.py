"""Machine stage: a case's ``machine:`` block -> :func:`vsoil.vehicle.machine.solve` on the case's grid.

A case may describe the whole machine (``machine:``, schema ``$defs.case.machine``) instead of
the quarter car (``vehicle:`` + ``contact_radius``). This module turns that block into a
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
:func:`inflation_sweep` and :func:`machine_grid_sweep`), and its wayside field (so also the
sweep's PPV) is the layered point load's (``profile=`` of :mod:`vsoil.ground.machine_field`,
the wayside's loss factor, or ``q_s``/``q_p`` of a layer, as complex moduli:
:func:`vsoil.study.layered.wave_profile`). Its time-domain passage fits every contact to the
layered receptance (:mod:`vsoil.study.machine_passage`).

Survey bands (:func:`machine_bands`): a machine case whose survey is inverted to a profile
ensemble (``soil.seismic_survey.inversion``) is solved, as above, on the homogeneous speeds of the
survey (its nominal result) and on each of ``layered.profiles`` profiles drawn from the ensemble
(:func:`vsoil.study.layered.case_profiles`): z_rms per wheel, a_w at the seat and the PPV per
distance from the path on each, with their 5 / 50 / 95 % bands. The profiles are drawn, and the
speed checked against the slowest layer's c_R among them
(:func:`vsoil.study.machine_case.check_profiles_speed`), before any solve; the same draw gives
the rut band of the time-domain passage (:func:`vsoil.study.machine_passage.machine_rut_bands`)
and, for a case with ``machine.sweep``, the bands of the operator's sweep
(:func:`machine_grid_bands`: z_rms per wheel, a_w and the PPV at ``ppv_distance`` per grid
point; the sweep's rut stays nominal only).

Wayside field (:func:`machine_wayside`): the contact forces of every wheel, per uncorrelated
input component, drive the point load (Lamb's, or the layered ground's) from each wheel's position, summed coherently
(:mod:`vsoil.ground.machine_field`), on the receiver grid and at the named receivers of the case's
``wayside:`` block (the quarter car's keys), with the DIN 4150-3 screening per receiver row and
per named receiver.

Operator's sweep (:func:`machine_grid_sweep`, ``machine.sweep``): a grid over the inflation
pressure of every tyre, a payload on the body and the speed; per point z_rms per wheel, a_w at
the seat and the PPV at ``ppv_distance`` from the path with its DIN 4150-3 screening; for a case
with a ``passage`` block also the mean rut depth after the whole machine, from a time-domain
passage of all wheels per point (:func:`sweep_rut`); without one the figure shows z_rms, the
frequency-domain dynamic sinkage, labelled as such.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .. import assessment
from vsoil.ground import coupling
from vsoil.ground import machine_field
from vsoil.vehicle import machine as mc
from .._docstrings import expand_module
from .config import case_frequencies, validate_case
from .machine_case import (  # noqa: F401  (machine_from_case, wheel_names, check_machine_case: re-exported)
    _at_pressure, _grid_axes, _grid_point, check_machine_case, check_profiles_speed, machine_from_case, wheel_names)
from .progress import LOGGER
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


@dataclass(frozen=True)
class MachineBands:
    """The machine on each profile of a survey's ensemble, and the 5 / 50 / 95 % bands.

    Parameters
    ----------
    profiles : list
        The elastic :class:`vsoil.ground.layered.LayeredHalfSpace` profiles.
    distances : numpy.ndarray
        Distances y from the path of the PPV [m].
    z_rms : numpy.ndarray
        RMS dynamic sinkage per passage, (profile, wheel) [m].
    a_w : numpy.ndarray
        ISO 2631-1 a_w at the seat per profile [m/s^2].
    ppv : numpy.ndarray
        PPV per profile and distance, over a :data:`SWEEP_PASSAGE` passage, abreast of its
        centre, (profile, distance) [m/s].
    dominant_frequency : numpy.ndarray
        Frequency of the largest velocity PSD per profile and distance, machine abreast [Hz].
    source : str
        Where the profiles come from.
    percentiles : tuple of float, optional
        Percentiles of the bands [%].
    """

    profiles: list
    distances: np.ndarray
    z_rms: np.ndarray
    a_w: np.ndarray
    ppv: np.ndarray
    dominant_frequency: np.ndarray
    source: str
    percentiles: tuple = (5.0, 50.0, 95.0)

    def band(self, values):
        """Return the percentiles of per-profile values over the profiles (first axis).

        Parameters
        ----------
        values : numpy.ndarray
            Values with the profiles on the first axis [any unit].

        Returns
        -------
        numpy.ndarray
            Percentiles ``percentiles`` on the first axis [unit of ``values``].
        """
        from .layered import profile_band

        return profile_band(values, self.percentiles)


def band_distances(case):
    """Return the distances from the path of the machine's PPV band: the receiver rows of ``wayside.y``.

    Parameters
    ----------
    case : mapping
        Validated machine case.

    Returns
    -------
    numpy.ndarray
        The distinct |y| > 0 of the ``wayside.y`` axis, increasing [m].
    """
    y = np.abs(_axis(case["wayside"]["y"]))
    return np.unique(y[y > 0])


def ppv_profile(case, solution, machine, soil, distances, profile=None):
    """Compute the PPV at several distances from the path, abreast of a :data:`SWEEP_PASSAGE` passage.

    Parameters
    ----------
    case : mapping
        Validated machine case (its ``wayside`` band and loss factor).
    solution : vsoil.vehicle.machine.MachineSolution
        Its solution.
    machine : vsoil.vehicle.machine.Machine
        The machine solved.
    soil : vsoil.ground.soil.SoilProperties
        Soil properties of the case.
    distances : array_like
        Receiver distances y > 0 from the path (left side) [m].
    profile : vsoil.ground.layered.LayeredHalfSpace, optional
        Elastic layered profile of the field; default the case's ground.

    Returns
    -------
    ppv : numpy.ndarray
        PPV per distance [m/s].
    dominant_frequency : numpy.ndarray
        Frequency of the largest velocity PSD per distance, machine abreast [Hz].
    """
    d = np.asarray(distances, float).ravel()
    f, amp, kw = _field_inputs(case, solution, machine, soil, profile)
    ppv = machine_field.machine_wayside_map([0.0], d, f, amp, speed=case["speed"], passage=SWEEP_PASSAGE,
                                            estimate_interpolation_error=False, **kw).ppv[0]
    f_dom = machine_field.machine_dominant_frequency(np.zeros(d.size), d, f, amp, **kw)
    return ppv, f_dom


def machine_bands(case, profiles, *, soil=None, distances=None, progress=None, source="the survey's profile ensemble",
                  receptance_method="fast"):
    """Solve a machine case on each layered profile: z_rms per wheel, a_w at the seat and PPV per distance.

    Per profile the ground coupling of that profile (:func:`machine_solution` with
    ``profile=``) and the layered wayside field with the wayside's loss factor in every
    layer (:func:`wayside_profile`, :func:`ppv_profile`).

    Parameters
    ----------
    case : mapping
        Validated machine case.
    profiles : sequence of vsoil.ground.layered.LayeredHalfSpace
        The elastic profiles (e.g. :func:`vsoil.study.layered.case_profiles`).
    soil : vsoil.ground.soil.SoilProperties, optional
        The case's soil (density of the roughness and compaction); default characterized.
    distances : array_like, optional
        PPV distances from the path; default :func:`band_distances` [m].
    progress : callable, optional
        Called with a short text before each profile.
    source : str, optional
        Where the profiles come from, recorded in the result.
    {stage_options}

    Returns
    -------
    MachineBands
        Per-profile results (bands by :meth:`MachineBands.band`).
    """
    profiles = list(profiles)
    if not profiles:
        raise ValueError("machine_bands needs at least one profile")
    soil = characterize_case(case) if soil is None else soil
    say = progress or (lambda text: None)
    d = band_distances(case) if distances is None else np.asarray(distances, float).ravel()
    z, aw, ppv, fd = [], [], [], []
    for k, prof in enumerate(profiles):
        say(f"machine on profile {k + 1} of {len(profiles)}: c_S {', '.join(f'{c:.0f}' for c in prof.c_s)} m/s")
        sol, machine, _ = machine_solution(case, soil=soil, receptance_method=receptance_method, profile=prof)
        p, f_dom = ppv_profile(case, sol, machine, soil, d, profile=prof)
        z.append(sol.z_rms)
        aw.append(sol.a_w_driver)
        ppv.append(p)
        fd.append(f_dom)
    return MachineBands(profiles=profiles, distances=d, z_rms=np.array(z), a_w=np.array(aw), ppv=np.array(ppv),
                        dominant_frequency=np.array(fd), source=source)


@dataclass(frozen=True)
class MachineGrid:
    """The operator's sweep over inflation pressure x payload x speed (``machine.sweep``).

    Parameters
    ----------
    pressure : numpy.ndarray
        Inflation pressures of every tyre [Pa].
    payload : numpy.ndarray
        Payloads on the body [kg].
    speed : numpy.ndarray
        Speeds [m/s].
    z_rms : numpy.ndarray
        RMS dynamic sinkage per passage, (pressure, payload, speed, wheel) [m].
    a_w : numpy.ndarray
        ISO 2631-1 a_w at the seat, (pressure, payload, speed) [m/s^2].
    ppv : numpy.ndarray
        PPV at ``distance`` [m/s].
    dominant_frequency : numpy.ndarray
        Its dominant frequency [Hz].
    din_ratio : numpy.ndarray
        PPV / DIN 4150-3 guide value [-].
    contact_radius : numpy.ndarray
        Contact radii, (pressure, payload, speed, wheel) [m].
    distance : float
        Receiver distance of the PPV [m].
    rut : numpy.ndarray or None
        Mean rut depth after the machine, (pressure, payload, speed) [m], from
        :func:`sweep_rut` (time-domain passages); None for a case without ``passage``.
    """

    pressure: np.ndarray
    payload: np.ndarray
    speed: np.ndarray
    z_rms: np.ndarray
    a_w: np.ndarray
    ppv: np.ndarray
    dominant_frequency: np.ndarray
    din_ratio: np.ndarray
    contact_radius: np.ndarray
    distance: float
    rut: np.ndarray | None


def sweep_rut(case):
    """The rut function of the operator's sweep for a case, or None without a ``passage`` block.

    Per grid point the time-domain passage of the whole machine
    (:func:`vsoil.study.machine_passage.rut_after_machine`, the rear wheels on the front
    wheels' rut) over ``machine.sweep.rut_length`` [m] of the case's roughness (seed
    ``passage.seed``, the same realization at every point); the value is the mean rut depth
    after the machine over the tracks [m] (the largest depth of one realization is good to
    only ~25 %, its mean to a few per cent, docs/timedomain.md).

    Parameters
    ----------
    case : mapping
        Validated machine case with ``machine.sweep``.

    Returns
    -------
    callable or None
        ``rut(point_case, soil=soil)`` -> mean rut depth after the machine [m]; None when
        the case has no ``passage`` block.
    """
    if "passage" not in case:
        return None
    from .machine_passage import rut_after_machine

    length = float(case["machine"]["sweep"]["rut_length"])
    return lambda point, soil=None: rut_after_machine(point, length=length)["mean"]


def machine_grid_sweep(case, soil=None, receptance_method="fast", rut=None, profile=None):
    """Solve a machine case at every point of ``machine.sweep``: pressure x payload x speed.

    Each point (:func:`_grid_point`): every tyre at the pressure (the patch from the
    static load, A = W/(p_i + p_c)), the payload on the body at the centre of mass (the
    statics give the new wheel loads, hence the patches), the base machine's suspension
    springs and dampers, and the speed (roughness input and passage time). The ground
    compliance is built once per pressure and payload and reused across the speeds.

    Parameters
    ----------
    case : mapping
        Validated machine case with ``machine.sweep``.
    {stage_options}
    rut : callable, optional
        ``rut(point_case, soil=soil)`` -> rut depth after the machine [m]
        (:func:`sweep_rut`); None: no rut.
    profile : vsoil.ground.layered.LayeredHalfSpace, optional
        Elastic layered profile to sweep on instead of the case's soil (e.g. one of a survey's
        ensemble, :func:`machine_grid_bands`): the ground compliance
        (:func:`machine_solution` with ``profile=``) and the PPV's field
        (:func:`ppv_at_distance` with ``profile=``) of that profile. Not with ``rut``.

    Returns
    -------
    MachineGrid
        The sweep's measures on the grid.

    Raises
    ------
    ValueError
        If both ``rut`` and ``profile`` are given (the rut's passage is the case's ground's).
    """
    if rut is not None and profile is not None:
        raise ValueError("machine_grid_sweep: rut and profile together are not supported: the sweep's rut "
                         "passages run on the case's ground only (nominal), give rut=None with a profile")
    soil = characterize_case(case) if soil is None else soil
    P, L, V = _grid_axes(case)
    base, _ = machine_from_case(case)
    n = base.n_wheels
    z, r = np.empty((P.size, L.size, V.size, n)), np.empty((P.size, L.size, V.size, n))
    a_w, ppv, f_dom, ratio = (np.empty((P.size, L.size, V.size)) for _ in range(4))
    ruts = np.empty((P.size, L.size, V.size)) if rut is not None else None
    distance = float(case["machine"]["sweep"]["ppv_distance"])
    for i, p in enumerate(P):
        for j, m in enumerate(L):
            ground = None
            for k, v in enumerate(V):
                point = _grid_point(case, base, p, m, v)
                sol, machine, _ = machine_solution(point, soil=soil, receptance_method=receptance_method,
                                                   ground=ground, profile=profile)
                ground = sol.ground
                z[i, j, k], r[i, j, k], a_w[i, j, k] = sol.z_rms, machine.radii(), sol.a_w_driver
                check = ppv_at_distance(point, sol, machine, soil, distance, profile=profile)
                ppv[i, j, k], f_dom[i, j, k], ratio[i, j, k] = check.ppv * 1e-3, check.frequency, check.ratio
                if ruts is not None:
                    ruts[i, j, k] = float(np.max(rut(point, soil=soil)))
    return MachineGrid(pressure=P, payload=L, speed=V, z_rms=z, a_w=a_w, ppv=ppv, dominant_frequency=f_dom,
                       din_ratio=ratio, contact_radius=r, distance=distance, rut=ruts)


@dataclass(frozen=True)
class MachineGridBands:
    """The operator's sweep on each profile of a survey's ensemble, and its 5 / 50 / 95 % bands.

    Parameters
    ----------
    profiles : list
        The elastic :class:`vsoil.ground.layered.LayeredHalfSpace` profiles.
    pressure : numpy.ndarray
        Inflation pressures of every tyre [Pa].
    payload : numpy.ndarray
        Payloads on the body [kg].
    speed : numpy.ndarray
        Speeds [m/s].
    z_rms : numpy.ndarray
        RMS dynamic sinkage per passage, (profile, pressure, payload, speed, wheel) [m].
    a_w : numpy.ndarray
        ISO 2631-1 a_w at the seat, (profile, pressure, payload, speed) [m/s^2].
    ppv : numpy.ndarray
        PPV at ``distance`` over a :data:`SWEEP_PASSAGE` passage, (profile, pressure,
        payload, speed) [m/s].
    distance : float
        Receiver distance of the PPV [m].
    source : str
        Where the profiles come from.
    percentiles : tuple of float, optional
        Percentiles of the bands [%].
    """

    profiles: list
    pressure: np.ndarray
    payload: np.ndarray
    speed: np.ndarray
    z_rms: np.ndarray
    a_w: np.ndarray
    ppv: np.ndarray
    distance: float
    source: str
    percentiles: tuple = (5.0, 50.0, 95.0)

    def band(self, values):
        """Return the percentiles of per-profile values over the profiles (first axis).

        Parameters
        ----------
        values : numpy.ndarray
            Values with the profiles on the first axis [any unit].

        Returns
        -------
        numpy.ndarray
            Percentiles ``percentiles`` on the first axis [unit of ``values``].
        """
        from .layered import profile_band

        return profile_band(values, self.percentiles)


def machine_grid_bands(case, profiles, *, soil=None, progress=None, source="the survey's profile ensemble",
                       receptance_method="fast"):
    """Run the operator's sweep (``machine.sweep``) on each layered profile: z_rms, a_w and PPV per point.

    Per profile :func:`machine_grid_sweep` with ``profile=``: every point's ground
    compliance and PPV field are the profile's, the compliance built once per pressure and
    payload and reused across the speeds (as the nominal sweep). The rut of the sweep is
    not run per profile (a time-domain passage per point per profile): it stays the nominal
    sweep's (:func:`sweep_rut`).

    Parameters
    ----------
    case : mapping
        Validated machine case with ``machine.sweep``.
    profiles : sequence of vsoil.ground.layered.LayeredHalfSpace
        The elastic profiles (the machine stage's draw, :func:`vsoil.study.layered.case_profiles`).
    soil : vsoil.ground.soil.SoilProperties, optional
        The case's soil (density of the roughness and compaction); default characterized.
    progress : callable, optional
        Called with a short text before each profile.
    source : str, optional
        Where the profiles come from, recorded in the result.
    {stage_options}

    Returns
    -------
    MachineGridBands
        Per-profile sweeps (bands by :meth:`MachineGridBands.band`).

    Raises
    ------
    ValueError
        If ``profiles`` is empty or the case has no ``machine.sweep``.
    """
    profiles = list(profiles)
    if not profiles:
        raise ValueError("machine_grid_bands needs at least one profile")
    if "sweep" not in case["machine"]:
        raise ValueError("machine_grid_bands needs a case with machine.sweep")
    soil = characterize_case(case) if soil is None else soil
    say = progress or (lambda text: None)
    grids = []
    for k, prof in enumerate(profiles):
        t0 = time.perf_counter()
        grids.append(machine_grid_sweep(case, soil=soil, receptance_method=receptance_method, profile=prof))
        say(f"operator's sweep on profile {k + 1} of {len(profiles)} (c_S {', '.join(f'{c:.0f}' for c in prof.c_s)} "
            f"m/s): {grids[-1].a_w.size} points in {time.perf_counter() - t0:.2f} s")
    g = grids[0]
    return MachineGridBands(profiles=profiles, pressure=g.pressure, payload=g.payload, speed=g.speed,
                            z_rms=np.array([x.z_rms for x in grids]), a_w=np.array([x.a_w for x in grids]),
                            ppv=np.array([x.ppv for x in grids]), distance=g.distance, source=source)


def machine_stage(case, *, soil=None, receptance_method="fast", survey=None):
    """Validate a machine case, solve it, compute its wayside field and sweeps; return its ``xarray.Dataset``.

    On a layered site (``soil.layers``) the solve, the wayside field and the sweep are the
    layered profile's. With ``survey`` (a case whose survey is inverted to a profile
    ensemble) the machine is also solved on ``layered.profiles`` profiles drawn from it
    (:func:`machine_bands`): z_rms, a_w and PPV per distance with their bands.

    Parameters
    ----------
    case : mapping
        One entry under ``cases:`` with a ``machine`` block.
    {stage_options}
    survey : xarray.Dataset, optional
        The case's survey dataset (:func:`vsoil.io.datasets.survey_dataset`).

    Returns
    -------
    xarray.Dataset
        The machine dataset (:func:`vsoil.io.datasets.machine_dataset`).
    """
    from ..io.datasets import machine_dataset

    case = validate_case(case)
    soil = characterize_case(case) if soil is None else soil
    profiles = None
    if survey is not None:  # drawn and checked against the speed before any solve
        from .layered import case_profiles

        profiles = case_profiles(case, survey)
        check_profiles_speed(case, profiles)
    t0 = time.perf_counter()
    solution, machine, loads = machine_solution(case, soil=soil, receptance_method=receptance_method)
    LOGGER.info("solved %d wheels x %d frequencies in %.3f s; z_rms = %s m; a_w = %.4g m/s^2 (rigid %.4g)",
                machine.n_wheels, solution.frequency.size, time.perf_counter() - t0,
                ", ".join(f"{z:.4g}" for z in solution.z_rms), solution.a_w_driver, solution.a_w_driver_rigid)
    sweep = wayside = grid = None
    if "inflation_sweep" in case["machine"]:
        t0 = time.perf_counter()
        sweep = inflation_sweep(case, soil=soil, receptance_method=receptance_method)
        LOGGER.info("inflation sweep of %d pressures in %.3f s; a_w = %s m/s^2", sweep[0].size,
                    time.perf_counter() - t0, ", ".join(f"{a:.4g}" for a in sweep[2]))
    t0 = time.perf_counter()  # the half-space's or the layered profile's field (vsoil.ground.machine_field)
    wayside = machine_wayside(case, solution, machine, soil)
    LOGGER.info("wayside field of %d contacts on %d x %d receivers in %.3f s: max PPV %.4g mm/s, worst DIN "
                "4150-3 ratio %.3g, interpolation error %.2g; receivers %s", machine.n_wheels,
                wayside.map.x.size, wayside.map.y.size, time.perf_counter() - t0, 1e3 * wayside.map.ppv.max(),
                wayside.din_ratio.max(), wayside.map.interpolation_error,
                ", ".join(f"{n} {1e3 * v:.4g} mm/s" for n, v in zip(wayside.receivers, wayside.receiver_ppv)))
    if "sweep" in case["machine"]:
        t0 = time.perf_counter()
        rut = sweep_rut(case)
        grid = machine_grid_sweep(case, soil=soil, receptance_method=receptance_method, rut=rut)
        LOGGER.info("operator's sweep of %d points in %.3f s (rut: %s)", grid.a_w.size, time.perf_counter() - t0,
                    "time-domain machine passages" if rut is not None else "none (no passage block), z_rms shown")
    bands = None
    if profiles is not None:
        t0 = time.perf_counter()
        bands = machine_bands(case, profiles, soil=soil, progress=LOGGER.info,
                              receptance_method=receptance_method)
        lo, med, hi = bands.band(bands.a_w)
        plo, pmed, phi = bands.band(bands.ppv[:, 0])
        LOGGER.info("%d profiles of the survey's ensemble in %.3f s: a_w %.4g [%.4g, %.4g] m/s^2; PPV at %g m "
                    "%.4g [%.4g, %.4g] mm/s", len(bands.profiles), time.perf_counter() - t0, med, lo, hi,
                    bands.distances[0], 1e3 * pmed, 1e3 * plo, 1e3 * phi)
    grid_bands = None
    if profiles is not None and grid is not None:  # the sweep on the same profiles (its rut stays nominal)
        t0 = time.perf_counter()
        grid_bands = machine_grid_bands(case, profiles, soil=soil, progress=LOGGER.info,
                                        receptance_method=receptance_method)
        LOGGER.info("operator's sweep on %d profiles x %d points in %.3f s; 5 / 50 / 95 %% bands (the sweep's rut "
                    "is nominal only):", len(profiles), grid.a_w.size, time.perf_counter() - t0)
        for line in grid_band_lines(grid_bands):
            LOGGER.info("  %s", line)
    return machine_dataset(solution, machine, case, soil, wheel_names=wheel_names(case), loads=loads,
                           sweep=sweep, wayside=wayside, grid=grid, bands=bands, grid_bands=grid_bands)


def grid_band_lines(grid_bands):
    """Format the sweep's bands per grid point: PPV, a_w and the worst wheel's z_rms, median [5 %, 95 %].

    Parameters
    ----------
    grid_bands : MachineGridBands
        The sweep on the profiles (:func:`machine_grid_bands`).

    Returns
    -------
    list of str
        One line per point (pressure [bar], payload [kg], speed [km/h]).
    """
    b = grid_bands
    ppv, aw, z = b.band(b.ppv) * 1e3, b.band(b.a_w), b.band(b.z_rms.max(axis=-1)) * 1e3
    lines = []
    for i, p in enumerate(b.pressure):
        for j, m in enumerate(b.payload):
            for k, v in enumerate(b.speed):
                at = (slice(None), i, j, k)
                lines.append(f"{p * 1e-5:.3g} bar, payload {m:g} kg, {v * 3.6:.3g} km/h: "
                             f"PPV at {b.distance:g} m {_band_text(ppv[at])} mm/s; a_w {_band_text(aw[at])} m/s^2; "
                             f"z_rms worst wheel {_band_text(z[at])} mm")
    return lines


def _band_text(band):
    """'median [low, high]' of a (low, median, high) band."""
    lo, med, hi = band
    return f"{med:.4g} [{lo:.4g}, {hi:.4g}]"


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())
