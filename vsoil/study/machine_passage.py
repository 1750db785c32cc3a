"""The time-domain passage of a machine case: every wheel over the path, the rear on the front's rut.

A machine case (``machine:`` block, :mod:`vsoil.study.machine`) with a ``passage`` block (the
keys of the quarter-car passage, ``config/README.md``; ``passes`` must be 1; the wayside
field keys ``field_x``, ``field_y``, ``frames`` and ``field_band`` give :func:`machine_passage_field`) is turned into the objects of
:func:`vsoil.interaction.machine_passage.simulate_machine_passage`: the machine and its static wheel
loads (:func:`vsoil.study.machine.machine_from_case`), the soil (eqs 1-9), the seeded profile of
the first track at the smallest contact radius (eqs 34-35) and, with two tracks, the second
track's profile (``machine.track_coherence``: ``identical``, or ``isotropic``: the coherency
gamma of :func:`vsoil.vehicle.machine.isotropic_coherence` between the first track and an independent
realization of seed + 1, rfft line by line), the per-wheel contact-filter gains of a wheel of
another radius (as :func:`vsoil.vehicle.machine.solve`), the rheology and the remaining-compactability
closure of every wheel's own radius (eq 1).

Rut band (:func:`machine_rut_bands`): a case whose survey is inverted to a profile ensemble
also runs the passage, on the same roughness, on each profile of the machine stage's draw
(:func:`rut_band_profiles`, :func:`vsoil.study.layered.case_profiles`), every contact fitted to
that profile's layered receptance (:func:`vsoil.ground.rational.fit_layered`); the mean and
largest rut depth per track, the rut along the path and a_w get their 5 / 50 / 95 % bands
over the profiles. The nominal passage stays on the case's own ground.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from vsoil.vehicle import machine as mc
from .._docstrings import expand_module, library
from vsoil.ground.compaction import proctor_hardening
from vsoil.ground.farfield import moving_sources_field
from vsoil.ground.moving_load import moving_load_field
from vsoil.ground.rational import fit_layered
from vsoil.interaction.machine_passage import simulate_machine_passage, track_of
from vsoil.vehicle.roughness import roughness_realization
from .config import validate_case
from .bands import BAND_PERCENTILES, ProfileBands
from .layered import case_profiles, profile_from_layers, wave_profile
from .machine_case import check_profiles_speed, machine_from_case, wheel_names
from .progress import progress_logger
from .stages import characterize_case

__all__ = ["MachineRutBands", "machine_passage_field", "machine_passage_inputs", "machine_rut_bands",
           "run_machine_passage", "rut_after_machine", "rut_band_profiles"]

_DOCS = library("""
.. length_seed
length : float, optional
    Path length [m]; default ``passage.length``.
seed : int, optional
    Roughness seed; default ``passage.seed``.
.. ground_profile
ground_profile : vsoil.ground.layered.LayeredHalfSpace, optional
    Elastic layered profile to run the passage on instead of the case's ground (e.g. one
    drawn from a survey's ensemble, :func:`vsoil.study.layered.case_profiles`): every
    contact fitted to its layered receptance (:func:`vsoil.ground.rational.fit_layered`);
    default ``soil.layers``, or the half-space of the case's c_p, c_s without them.
""")


def _validated(case):
    if not isinstance(case, dict):
        raise ValueError(f"case must be a mapping, got {type(case).__name__}")
    case = validate_case(case)
    if "machine" not in case or "passage" not in case:
        raise ValueError("the machine passage needs a machine case (machine:) with a passage block")
    return case


def _second_track(case, profile, p, radius):
    """The second track's profile, or None (identical tracks)."""
    spec = case["machine"]
    if spec["track_coherence"] == "identical":
        return None
    other = roughness_realization(case["roughness"], length=p["length"], dx=p["dx"], seed=int(p["seed"]) + 1,
                                  radius=radius)
    k = np.arange(profile.height.size // 2 + 1) / profile.length  # cycle/m
    gamma = np.ones_like(k)
    gamma[1:] = mc.isotropic_coherence(k[1:], float(spec["track_width"]), float(case["roughness"]["n"]))
    Y = gamma * np.fft.rfft(profile.height) + np.sqrt(np.clip(1.0 - gamma**2, 0.0, None)) * np.fft.rfft(other.height)
    return dataclasses.replace(profile, height=np.fft.irfft(Y, n=profile.height.size), seed=int(p["seed"]) + 1)


def _input_gain(case, machine, profile):
    """sqrt(S_YY(r_w) / S_YY(r_ref)) of eq (35) on the profile's rfft lines, per wheel (1 on the mean line)."""
    speed = float(case["speed"])
    f = np.arange(1, profile.height.size // 2 + 1) * speed / profile.length
    gain = np.ones((machine.n_wheels, f.size + 1))
    gain[:, 1:] = mc.contact_filter_gain(f, radii=machine.radii(), reference_radius=float(machine.radii().min()),
                                         speed=speed, roughness_params=case["roughness"])
    return gain


def _wheel_closures(case, machine):
    """The remaining-compactability closure (eq 1) of every wheel's contact radius."""
    soil, rheo = case["soil"], case.get("rheology")
    m = float(rheo["m"]) if rheo is not None else 0.5
    return [proctor_hardening(dry_unit_weight=soil["dry_unit_weight"], max_dry_unit_weight=soil["max_dry_unit_weight"],
                              radius=float(r), m=m, exponent=float(case["passage"]["hardening_exponent"]))
            for r in machine.radii()]


def machine_passage_inputs(case, *, length=None, seed=None, ground_profile=None):
    """The keyword arguments of :func:`vsoil.interaction.machine_passage.simulate_machine_passage` for a case.

    Parameters
    ----------
    case : mapping
        A machine case with a ``passage`` block (validated here,
        :class:`vsoil.study.config.ConfigError` on bad input).
    {length_seed}
    {ground_profile}

    Returns
    -------
    dict
        ``profile``, ``second_profile``, ``machine``, ``soil``, ``fits`` (the rational
        contact models on layered ground, :func:`vsoil.ground.rational.fit_layered`; None on a
        homogeneous soil, where the passage fits the half-space), ``speed`` [m/s],
        ``wheel_loads`` [N], ``input_gain`` [-] and the model options (``rheology``,
        ``nonlinear``, ``rule``, ``law_order``, ``contact``, ``static_load``, ``hardening``,
        ``compactability``, ``steps_per_patch``).
    """
    case = _validated(case)
    p = dict(case["passage"])
    if length is not None:
        p["length"] = float(length)
    if seed is not None:
        p["seed"] = int(seed)
    machine, loads = machine_from_case(case)
    r_ref = float(machine.radii().min())
    profile = roughness_realization(case["roughness"], length=p["length"], dx=p["dx"], seed=p["seed"], radius=r_ref)
    second = _second_track(case, profile, p, r_ref) if int(track_of(machine).max()) == 1 else None
    rheo = case.get("rheology")
    hard = p["static_load"] == "hardening"
    closures = _wheel_closures(case, machine)
    soil = characterize_case(case)
    layers = _layered_ground(case, soil) if ground_profile is None else ground_profile
    fits = None
    if layers is not None:
        # the contact of every wheel fitted to the layered receptance of its own patch radius
        # (vsoil.ground.rational.fit_layered: order by fit error, passive), one fit per radius
        cache = {}
        for r in machine.radii():
            if float(r) not in cache:
                cache[float(r)] = fit_layered(layers, radius=float(r))
        fits = [cache[float(r)] for r in machine.radii()]
    return dict(profile=profile, second_profile=second, machine=machine, soil=soil, fits=fits,
                speed=float(case["speed"]), wheel_loads=np.asarray(loads, float),
                input_gain=_input_gain(case, machine, profile), rheology=rheo, nonlinear=rheo is not None,
                rule=p["rule"], law_order=p["law"], contact=p["contact"],
                static_load="included" if hard else "dynamic_only", hardening=hard,
                compactability=closures if hard else None, steps_per_patch=p.get("steps_per_patch"))


def run_machine_passage(case, *, length=None, seed=None, progress=True, ground_profile=None):
    """The time-domain machine passage of a case (its ``machine`` and ``passage`` blocks).

    Non-linear with the Keedwell rut when the case has ``rheology`` (linear otherwise):
    :func:`vsoil.interaction.machine_passage.simulate_machine_passage` with the inputs of
    :func:`machine_passage_inputs`.

    Parameters
    ----------
    case : mapping
        A machine case with a ``passage`` block (validated here).
    {length_seed}
    progress : bool, optional
        Log the integration's progress (:func:`vsoil.study.progress.progress_logger`).
    {ground_profile}

    Returns
    -------
    MachinePassageResult
        The passage; ``info["wheel_names"]`` holds the wheel names of the case.
    """
    case = _validated(case)
    kw = machine_passage_inputs(case, length=length, seed=seed, ground_profile=ground_profile)
    result = simulate_machine_passage(kw.pop("profile"), **kw,
                                      progress=progress_logger("machine passage") if progress else None)
    result.info["wheel_names"] = wheel_names(case)
    if result.nonlinear:
        # the bound c_max of each wheel (eq 1) and, per wheel, whether the rut it leaves passes it: the
        # axles are the passes, so under an explicit dynamic_only several of them may leave eq 1's validity
        cmax = [c.settlement_max for c in _wheel_closures(case, kw["machine"])]
        over = [float(np.mean(np.asarray(rut) > c)) for rut, c in zip(result.rut_after_wheel, cmax)]
        result.info["validity"] = dict(closure=case["passage"]["static_load"], settlement_max_m=cmax,
                                       overcompacted_fraction=over,
                                       wheels_outside_validity=[k for k, v in enumerate(over) if v > 0.0])
    return result


def machine_passage_field(case, result):
    """The wayside particle velocity of a machine passage: every contact, summed coherently.

    :func:`vsoil.ground.farfield.moving_sources_field` of the wheels' dynamic contact forces at
    their positions (``result.wheel_position``, ``result.wheel_xy``) on the case's
    ``passage.field_x`` x ``field_y`` grid [m], at ``frames`` instants over the record,
    within ``field_band`` [Hz]; the smallest source distance is the smallest contact radius.
    On layered ground (``soil.layers``) the field is that of the moving loads on the layered
    half-space (:func:`vsoil.ground.moving_load.moving_load_field`, its dynamic part, with the
    wayside loss factors of :func:`vsoil.study.layered.wave_profile`).

    Parameters
    ----------
    case : mapping
        The machine case of the passage (validated here).
    result : MachinePassageResult
        Its passage (:func:`run_machine_passage`).

    Returns
    -------
    tuple
        ``(frame_times [s], grid_x [m], grid_y [m], velocity [m/s])``, the velocity over
        (frame, y, x), positive down.
    """
    case = _validated(case)
    p = case["passage"]
    soil = characterize_case(case)
    gx = np.linspace(p["field_x"][0], p["field_x"][1], int(p["field_x"][2]))
    gy = np.linspace(p["field_y"][0], p["field_y"][1], int(p["field_y"][2]))
    frames = np.linspace(result.time[0], result.time[-1], int(p["frames"]))
    if _layered_ground(case, soil) is not None:
        return frames, gx, gy, _layered_passage_field(case, soil, result, gx, gy, frames)
    velocity = moving_sources_field(result.time, result.wheel_position, result.wheel_xy[:, 1], result.contact_force,
                                    gx, gy, frames, c_p=float(soil.c_p), c_s=float(soil.c_s), rho=float(soil.rho),
                                    r_min=float(np.min(result.radius)), band=tuple(p["field_band"]))
    return frames, gx, gy, velocity


def _layered_ground(case, soil):
    """The elastic layered profile of a machine case on ``soil.layers``, or None."""
    layers = case["soil"].get("layers")
    return profile_from_layers(layers, rho=float(soil.rho)) if layers else None


def _layered_passage_field(case, soil, result, gx, gy, frames):
    """Dynamic wayside velocity [m/s] of a machine passage on layered ground at ``frames`` (frame, y, x).

    The contact forces are brought to a record sampled at four times the upper field band by
    keeping their Fourier lines in ``field_band`` (the record is periodic, as the moving-load
    field takes it), then :func:`vsoil.ground.moving_load.moving_load_field` gives the field of
    the moving loads; its dynamic part (total minus the moving static loads) is read at the
    frames by linear interpolation in time.
    """
    p = case["passage"]
    lo, hi = (float(b) for b in p["field_band"])
    t, F = result.time, np.asarray(result.contact_force, float)
    n, dt = t.size, float(t[1] - t[0])
    n_out = max(int(np.ceil(n * dt * 4.0 * hi)), 16)
    spec = np.fft.rfft(F - F.mean(axis=1, keepdims=True), axis=1)
    f = np.fft.rfftfreq(n, dt)
    spec[:, (f < lo) | (f > hi)] = 0.0
    keep = min(spec.shape[1], n_out // 2 + 1)
    dyn = np.fft.irfft(spec[:, :keep], n=n_out, axis=1) * (n_out / n)
    forces = dyn + F.mean(axis=1, keepdims=True)
    t_out = t[0] + np.arange(n_out) * (n * dt / n_out)
    speed = float(case["speed"])
    wave = wave_profile(_layered_ground(case, soil), case["wayside"]["loss_factor"], case["soil"]["layers"])
    field = moving_load_field(t_out, forces, result.wheel_position[:, 0] - speed * t[0], result.wheel_xy[:, 1],
                              gx, gy, wave, speed, start_x=speed * t[0], f_max=hi,
                              r_min=float(np.min(result.radius)))
    v = field.velocity - field.velocity_quasi_static
    idx = np.clip(np.searchsorted(t_out, frames) - 1, 0, n_out - 2)
    w = ((frames - t_out[idx]) / (t_out[idx + 1] - t_out[idx]))[:, None, None]
    return (1.0 - w) * v[idx] + w * v[idx + 1]


def rut_after_machine(case, *, length=None, seed=None):
    """Mean and largest rut depth after the whole machine for a case, per track and overall.

    Parameters
    ----------
    case : mapping
        A machine case with a ``passage`` block (validated here); e.g. one tyre pressure of a
        sweep over ``inflation_pressure``.
    {length_seed}

    Returns
    -------
    dict
        ``mean`` and ``max`` [m] over all tracks, ``mean_per_track``, ``max_per_track`` [m]
        (lists, track 0 = y >= 0), ``mean_after_first_axle`` [m] (the rut the front wheels
        leave, averaged over their tracks) and ``result`` (the
        :class:`vsoil.interaction.machine_passage.MachinePassageResult`).
    """
    res = run_machine_passage(case, length=length, seed=seed, progress=False)
    x = res.wheel_position[:, 0]
    front = np.flatnonzero(x == x.max())
    return dict(mean=float(res.rut.mean()), max=float(res.rut.max()),
                mean_per_track=[float(v) for v in res.rut.mean(axis=1)],
                max_per_track=[float(v) for v in res.rut.max(axis=1)],
                mean_after_first_axle=float(res.rut_after_wheel[front].mean()), result=res)


@dataclasses.dataclass(frozen=True)
class MachineRutBands(ProfileBands):
    """The time-domain machine passage on each profile of a survey's ensemble: the rut and its bands.

    Parameters
    ----------
    profiles : list
        The elastic :class:`vsoil.ground.layered.LayeredHalfSpace` profiles.
    path_x : numpy.ndarray
        Path grid [m].
    rut : numpy.ndarray
        Settlement (rut depth) of each track after the whole machine, positive down,
        (profile, track, path_x) [m].
    rut_after_wheel_mean : numpy.ndarray
        Mean settlement of each wheel's track just after the wheel, (profile, wheel) [m].
    a_w : numpy.ndarray
        ISO 2631-1 a_w at the driver's seat per profile [m/s^2].
    wall_time : numpy.ndarray
        Wall time of each profile's passage, the contact fits included [s].
    source : str
        Where the profiles come from.
    percentiles : tuple of float, optional
        Percentiles of the bands [%].
    """

    profiles: list
    path_x: np.ndarray
    rut: np.ndarray
    rut_after_wheel_mean: np.ndarray
    a_w: np.ndarray
    wall_time: np.ndarray
    source: str
    percentiles: tuple = BAND_PERCENTILES

    @property
    def rut_mean(self):
        """Mean rut depth per profile and track, (profile, track) [m]."""
        return self.rut.mean(axis=2)

    @property
    def rut_max(self):
        """Largest rut depth per profile and track, (profile, track) [m]."""
        return self.rut.max(axis=2)


def rut_band_profiles(case, survey):
    """The profiles of a machine passage's rut band: the machine stage's draw from the survey's ensemble.

    :func:`vsoil.study.layered.case_profiles` (``layered.profiles`` drawn with
    ``layered.seed``: the same profiles as the machine stage's bands,
    :func:`vsoil.study.machine.machine_bands`), checked against the speed at once
    (:func:`vsoil.study.machine_case.check_profiles_speed`), before any passage runs.

    Parameters
    ----------
    case : mapping
        A machine case with a ``passage`` block (validated here).
    survey : xarray.Dataset or None
        Its survey dataset (:func:`vsoil.io.datasets.survey_dataset`); None: no band.

    Returns
    -------
    list of vsoil.ground.layered.LayeredHalfSpace
        The profiles; empty without a survey.

    Raises
    ------
    ValueError
        If the ensemble holds no model within its acceptance misfit, or the speed is refused
        on the profiles.
    """
    case = _validated(case)
    if survey is None:
        return []
    profiles = case_profiles(case, survey)
    check_profiles_speed(case, profiles)
    return profiles


def machine_rut_bands(case, profiles, *, progress=None, source="the survey's profile ensemble"):
    """Run the time-domain machine passage of a case on each layered profile: the rut per track.

    Per profile :func:`run_machine_passage` with ``ground_profile=`` that profile (every
    contact fitted to the profile's layered receptance, :func:`vsoil.ground.rational.fit_layered`),
    on the case's roughness realization (``passage.seed``, the same on every profile), so the
    band is the spread the survey leaves in the ground alone. Before any passage the speed
    is checked against the slowest layer's c_R of the profiles
    (:func:`vsoil.study.machine_case.check_profiles_speed`).

    Parameters
    ----------
    case : mapping
        A machine case with a ``passage`` block (validated here).
    profiles : sequence of vsoil.ground.layered.LayeredHalfSpace
        The elastic profiles (e.g. :func:`vsoil.study.layered.case_profiles` of the survey,
        the draw the machine stage's bands use).
    progress : callable, optional
        Called with a short text before and after each profile's passage.
    source : str, optional
        Where the profiles come from, recorded in the result.

    Returns
    -------
    MachineRutBands
        Per-profile ruts (bands by :meth:`MachineRutBands.band`).

    Raises
    ------
    ValueError
        Without a profile, or with a speed refused on the profiles.
    """
    case = _validated(case)
    profiles = list(profiles)
    if not profiles:
        raise ValueError("machine_rut_bands needs at least one profile")
    check_profiles_speed(case, profiles)
    say = progress or (lambda text: None)
    ruts, after, a_w, wall = [], [], [], []
    path_x = None
    for k, prof in enumerate(profiles):
        say(f"rut band: machine passage on profile {k + 1} of {len(profiles)} (c_S "
            f"{', '.join(f'{c:.0f}' for c in prof.c_s)} m/s)")
        t0 = time.perf_counter()
        res = run_machine_passage(case, progress=False, ground_profile=prof)
        wall.append(time.perf_counter() - t0)
        ruts.append(np.asarray(res.rut, float))
        after.append(np.asarray(res.rut_after_wheel, float).mean(axis=1))
        a_w.append(float(res.a_w))
        path_x = np.asarray(res.path_x, float)
        say(f"rut band: profile {k + 1} of {len(profiles)} in {wall[-1]:.1f} s: rut after the machine "
            f"{', '.join(f'{1e3 * v:.3g}' for v in ruts[-1].mean(axis=1))} mm (mean per track), max "
            f"{', '.join(f'{1e3 * v:.3g}' for v in ruts[-1].max(axis=1))} mm")
    rut = np.array(ruts)
    if not np.all(np.isfinite(rut)):
        bad = sorted({int(i) for i in np.nonzero(~np.isfinite(rut))[0]})
        raise ValueError(f"the machine passage on profiles {bad} gave a non-finite rut")
    return MachineRutBands(profiles=profiles, path_x=path_x, rut=rut, rut_after_wheel_mean=np.array(after),
                           a_w=np.array(a_w), wall_time=np.array(wall), source=source)


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
