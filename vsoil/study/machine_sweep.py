"""The operator's sweep of a machine case and its bands over a survey's profiles.

Part of the machine stage (:mod:`vsoil.study.machine`, which re-exports every name here).

Operator's sweep (:func:`machine_grid_sweep`, ``machine.sweep``): a grid over the inflation
pressure of every tyre, a payload on the body and the speed; per point z_rms per wheel, a_w at
the seat and the PPV at ``ppv_distance`` from the path with its DIN 4150-3 screening; for a case
with a ``passage`` block also the mean rut depth after the whole machine, from a time-domain
passage of all wheels per point (:func:`sweep_rut`); without one the figure shows z_rms, the
frequency-domain dynamic sinkage, labelled as such.

Sweep bands (:func:`machine_grid_bands`): with a survey's profile ensemble the sweep runs on each
drawn profile too; z_rms per wheel, a_w at the seat and the PPV at ``ppv_distance`` per grid point
come with their 5 / 50 / 95 % bands; the sweep's rut stays nominal only.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .._docstrings import expand_module
from .bands import BAND_PERCENTILES, ProfileBands
from .machine_case import _grid_axes, _grid_point, machine_from_case
from .machine_response import machine_solution, ppv_at_distance
from .stages import characterize_case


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
        (:func:`~vsoil.study.machine_response.machine_solution` with ``profile=``) and the PPV's field
        (:func:`~vsoil.study.machine_response.ppv_at_distance` with ``profile=``) of that profile. Not with ``rut``.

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
class MachineGridBands(ProfileBands):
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
    percentiles: tuple = BAND_PERCENTILES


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

