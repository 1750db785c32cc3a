"""Machine stage: a case's ``machine:`` block -> :func:`vsoil.vehicle.machine.solve` on the case's grid.

A case may describe the whole machine (``machine:``, schema ``$defs.case.machine``) instead of
the quarter car (``vehicle:`` + ``contact_radius``). This module turns that block into a
:class:`vsoil.vehicle.machine.Machine` and solves it on the case's soil, roughness and frequency grid
(docs/machine.md). The same builder does the cross-key checks of the config layer
(:func:`machine_from_case` with the config's ``fail``), so a valid case builds and solves.

The stage is three modules: :mod:`vsoil.study.machine_response` (the solve on one ground, the
wayside field, the PPV at a distance), :mod:`vsoil.study.machine_sweep` (the operator's sweep and
its bands) and this one (the survey bands and :func:`machine_stage`, which runs them all); every
name of the two parts is re-exported here.

Survey bands (:func:`machine_bands`): a machine case whose survey is inverted to a profile
ensemble (``soil.seismic_survey.inversion``) is solved, as above, on the homogeneous speeds of the
survey (its nominal result) and on each of ``layered.profiles`` profiles drawn from the ensemble
(:func:`vsoil.study.layered.case_profiles`): z_rms per wheel, a_w at the seat and the PPV per
distance from the path on each, with their 5 / 50 / 95 % bands. The profiles are drawn, and the
speed checked against the slowest layer's c_R among them
(:func:`vsoil.study.machine_case.check_profiles_speed`), before any solve; the same draw gives
the rut band of the time-domain passage (:func:`vsoil.study.machine_passage.machine_rut_bands`)
and, for a case with ``machine.sweep``, the bands of the operator's sweep
(:func:`vsoil.study.machine_sweep.machine_grid_bands`: z_rms per wheel, a_w and the PPV at ``ppv_distance`` per grid
point; the sweep's rut stays nominal only).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from vsoil.ground import machine_field
from .._docstrings import expand_module
from .bands import BAND_PERCENTILES, ProfileBands
from .config import validate_case
from .machine_case import (  # noqa: F401  (machine_from_case, wheel_names, check_machine_case: re-exported)
    check_machine_case, check_profiles_speed, machine_from_case, wheel_names)
from .machine_response import (  # noqa: F401  (re-exported)
    SWEEP_PASSAGE, MachineWayside, _field_inputs, inflation_sweep, machine_solution, machine_wayside,
    ppv_at_distance, wayside_profile)
from .machine_sweep import (  # noqa: F401  (re-exported)
    MachineGrid, MachineGridBands, grid_band_lines, machine_grid_bands, machine_grid_sweep, sweep_rut)
from .progress import LOGGER
from .stages import characterize_case
from .wayside import _axis


@dataclass(frozen=True)
class MachineBands(ProfileBands):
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
    percentiles: tuple = BAND_PERCENTILES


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

    Per profile the ground coupling of that profile (:func:`~vsoil.study.machine_response.machine_solution` with
    ``profile=``) and the layered wayside field with the wayside's loss factor in every
    layer (:func:`~vsoil.study.machine_response.wayside_profile`, :func:`ppv_profile`).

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


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())

