"""The time-domain passage of one config case: rut, wayside field and ride.

A case (one entry under ``cases:`` with a ``passage`` block, see ``config/README.md``)
is turned into the objects of the physics calls -- the soil
(:func:`vsoil.study.stages.characterize_case`, eqs 1-9), the quarter car
(:func:`vsoil.vehicle.vehicle_from_config`, eq 19), the seeded roughness profile
(:func:`vsoil.roughness.roughness_realization`, eqs 34-35), the contact radius [m]
and the speed [m/s] -- and passed to :func:`vsoil.passage.simulate_passage`,
:func:`vsoil.farfield.wayside_field` and :func:`vsoil.assessment.ride_assessment`.
The physics and its conventions are in :mod:`vsoil.passage` and ``docs/timedomain.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..assessment import ride_assessment
from ..farfield import wayside_field
from ..passage import PassageResult, simulate_passage
from ..roughness import roughness_realization
from ..vehicle import vehicle_from_config
from .config import validate_case
from .progress import progress_logger
from .stages import characterize_case

__all__ = ["PassageStage", "case_profile", "passage_inputs", "run_passage"]


def _validated(case):
    if not isinstance(case, dict):
        raise ValueError(f"case must be a mapping, got {type(case).__name__}")
    return validate_case(case)


def passage_inputs(case):
    """The keyword arguments ``soil``, ``vehicle``, ``radius``, ``speed`` of the passages of a case.

    Parameters
    ----------
    case : mapping
        One config case (validated here, :class:`vsoil.study.config.ConfigError` on
        bad input).

    Returns
    -------
    dict
        ``soil`` (:class:`vsoil.soil.SoilProperties` of eqs 1-9), ``vehicle``
        (:class:`vsoil.vehicle.Vehicle`), ``radius`` (contact radius [m]) and
        ``speed`` (V [m/s]), for :func:`vsoil.passage.ifft_passage` and
        :func:`vsoil.passage.simulate_passage`.
    """
    return _inputs(_validated(case))


def _inputs(case):
    return dict(soil=characterize_case(case), vehicle=vehicle_from_config(case["vehicle"]),
                radius=float(case["contact_radius"]), speed=float(case["speed"]))


def case_profile(case, *, length, dx, seed, method="random_phase"):
    """The seeded roughness profile of a case (its ``roughness`` block and contact radius).

    Parameters
    ----------
    case : mapping
        One config case (validated here).
    length : float
        Path length [m].
    dx : float
        Sample spacing [m].
    seed : int
        Seed of the random phases.
    method : {"random_phase", "gaussian"}
        See :func:`vsoil.roughness.roughness_realization`.

    Returns
    -------
    RoughnessProfile
    """
    return _profile(_validated(case), length=length, dx=dx, seed=seed, method=method)


def _profile(case, *, length, dx, seed, method="random_phase"):
    return roughness_realization(case["roughness"], length=length, dx=dx, seed=seed,
                                 radius=case["contact_radius"], method=method)


@dataclass(frozen=True)
class PassageStage:
    """A case's passage with its wayside field and ISO 2631-1 ride assessment.

    Attributes
    ----------
    result : PassageResult
        The state-space passage (:func:`vsoil.passage.simulate_passage`).
    field : tuple
        ``(frame_times [s], grid_x [m], grid_y [m], velocity [m/s])``, the velocity
        of :func:`vsoil.farfield.wayside_field` over (frame, y, x), positive down.
    ride : RideAssessment
        :func:`vsoil.assessment.ride_assessment` of the sprung-mass acceleration.
    seed : int
        Roughness seed of the case's ``passage`` block.
    """

    result: PassageResult
    field: tuple
    ride: object
    seed: int


def run_passage(case):
    """The time-domain passage of a config case (its ``passage`` block).

    Non-linear with the Keedwell rut when the case has ``rheology`` (linear state
    space otherwise): :func:`vsoil.passage.simulate_passage` over the profile of
    :func:`case_profile` (``passage.length`` [m], ``dx`` [m], ``seed``) with the
    ``passage.rule`` of the dashpot; the wayside particle velocity on the
    ``field_x`` x ``field_y`` grid [m] at ``frames`` instants within ``field_band``
    [Hz] (:func:`vsoil.farfield.wayside_field`); and the ISO 2631-1 ride of the
    sprung mass (:func:`vsoil.assessment.ride_assessment`, Wk weighting).

    Parameters
    ----------
    case : mapping
        One config case with a ``passage`` block and a ``quarter_car`` vehicle
        (validated here).

    Returns
    -------
    PassageStage
    """
    case = _validated(case)
    p = case["passage"]
    rheo = case.get("rheology")
    inputs = _inputs(case)
    profile = _profile(case, length=p["length"], dx=p["dx"], seed=p["seed"])
    result = simulate_passage(profile, **inputs, rheology=rheo, nonlinear=rheo is not None,
                              rule=p["rule"], progress=progress_logger("passage ODE"))
    soil = inputs["soil"]
    gx = np.linspace(p["field_x"][0], p["field_x"][1], int(p["field_x"][2]))
    gy = np.linspace(p["field_y"][0], p["field_y"][1], int(p["field_y"][2]))
    frames = np.linspace(result.time[0], result.time[-1], int(p["frames"]))
    velocity = wayside_field(result, gx, gy, frames, c_p=float(soil.c_p), c_s=float(soil.c_s),
                             rho=float(soil.rho), band=tuple(p["field_band"]))
    ride = ride_assessment(result.sprung_acceleration, 1.0 / result.dt)
    return PassageStage(result, (frames, gx, gy, velocity), ride, int(p["seed"]))

