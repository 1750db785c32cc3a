"""Budgets: the memory and time each job of a study would take, checked before any job.

Every job's demand is estimated from the grid sizes, time steps and sweep size of the
config, with the simple models below (each a base cost plus a cost per element, the
coefficients measured on a 2-core machine and rounded up), and compared with the study's
``budget`` block (defaults: :data:`DEFAULT_BUDGET`). A study whose estimate exceeds the
budget is refused before any job, with the estimate, the key that drives it and the budget
key that would allow it. The estimates are upper-bound guides, not promises: they exist to
stop a mistyped grid (``euler_dt: [1e-13]``, ``field_x: [-20, 70, 1e8]``) from asking
for a terabyte or a month, not to schedule jobs.

======================  ==========================================  ===================
job                     drives the cost                             model
======================  ==========================================  ===================
linear / non-linear     ``frequency.points`` N                      2 kB, 0.5 ms per point
rheology (Fig. A2)      ``euler_t_end / euler_dt`` steps S per dt   80 B, 16 us per step
wayside maps            ``wayside.x.points * y.points`` receivers   200 B, 1 ms per receiver
passage                 ``length / dx`` samples                     20 kB, 40 ms per sample
passage field           ``field_x * field_y * frames`` values       32 B, 2 us per value
machine wayside         rows x (3 x.points + 400) x N x wheels      0.5 us each (coherent sum)
machine sweep           points x N x wheels                         0.15 ms each,
                        (+ survey profiles x points x N x wheels)   + SWEEP_PROFILE_SECONDS
                                                                    each on the profiles
machine rut sweep       points x rut_length/dx x wheels             RUT_SECONDS each,
                                                                    + RUT_BASE_SECONDS
                                                                    per point
survey records          traces x samples S; receiver pairs P x      RECORD_SECONDS per
                        samples of each stack                       sample, PAIR_SECONDS
                                                                    per pair sample
survey inversion        popsize x (2 n_layers - 1) x (maxiter + 1)  FORWARD_SECONDS per
                        + n_walk forward models                     model
layered ensemble        profiles x (base + frequency.points)        LAYERED_* per profile
sweep                   points (one job each)                       ``budget.jobs``
======================  ==========================================  ===================

The records are budgeted twice: before validation reads them (:func:`check_records`, from
their headers alone: :func:`vsoil.io.survey.record_shape`), since validation itself stacks
them and picks their dispersion, and in the survey job's estimate.

Every job also costs :data:`BASE_MEMORY` (interpreter, numpy, scipy, xarray) and
:data:`BASE_SECONDS`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..io.survey import record_shape

#: Budget of one study unless its config says otherwise: memory per job [GiB], wall time per
#: job [min], number of jobs.
DEFAULT_BUDGET = {"memory_gib": 8.0, "job_minutes": 60.0, "jobs": 20000}
BASE_MEMORY = 400e6  # B
BASE_SECONDS = 3.0  # s
_GIB = 2.0**30


@dataclass(frozen=True)
class Estimate:
    """The estimated demand of one job.

    Parameters
    ----------
    job : str
        The job (stage and case).
    key : str
        The config key that drives the estimate.
    memory : float
        Peak memory [B].
    seconds : float
        Wall time [s].
    """

    job: str
    key: str
    memory: float
    seconds: float


#: Measured on the shared 2-core machine (under load) and rounded up: the machine passage per
#: sample per wheel of the rut sweep (forwarder, 8 wheels); reading, checking and stacking the
#: records and their multichannel dispersion per sample; the SASW pairs per pair and sample; one
#: forward model of the inversion (disba, ~40 frequencies); the layered stage per profile and
#: per solved frequency (tests/test_config.py times none of these: they are guides, see above).
RUT_BASE_SECONDS, RUT_SECONDS = 15.0, 2e-3
RECORD_SECONDS = 5e-5
PAIR_SECONDS = 2e-6
FORWARD_SECONDS = 5e-3
LAYERED_BASE_SECONDS, LAYERED_POINT_SECONDS = 10.0, 0.06
#: The operator's sweep on each of a survey case's profiles (vsoil.study.machine.machine_grid_bands), per
#: point, solved frequency and wheel: the layered ground compliance (once per pressure and payload) and
#: the layered PPV field (measured on the shared machine, rounded up: see docs/machine.md).
SWEEP_PROFILE_SECONDS = 4e-3


def _grid_points(spec):
    return int(spec["points"])


def case_estimates(name, case):
    """Estimates of the jobs of one validated case.

    Parameters
    ----------
    name : str
        Case name (for the messages).
    case : dict
        A validated case (:func:`vsoil.study.config.validate_case`).

    Returns
    -------
    list of Estimate
        One estimate per job of the case.
    """
    where = f"cases.{name}"
    n_f = int(case["frequency"]["points"])
    out = [Estimate(f"linear {name}", f"{where}.frequency.points", 2e3 * n_f, 5e-4 * n_f)]
    if "rheology" in case:
        out.append(Estimate(f"nonlinear {name}", f"{where}.frequency.points", 2e3 * n_f, 5e-4 * n_f))
    proctor = case.get("rheology_tests", {}).get("proctor")
    if proctor and "rheology" in case:
        steps = [proctor["euler_t_end"] / dt for dt in proctor["euler_dt"]]
        out.append(Estimate(f"rheology {name}", f"{where}.rheology_tests.proctor.euler_dt",
                            80.0 * max(steps), 16e-6 * sum(steps)))
    way = case["wayside"]
    receivers = _grid_points(way["x"]) * _grid_points(way["y"])
    out.append(Estimate(f"wayside {name}", f"{where}.wayside.x/y.points", 200.0 * receivers, 1e-3 * receivers))
    if "machine" in case:  # measured: 4 wheels 0.29 us, 8 wheels 0.36 us; 0.5 and 0.7 s per sweep point
        wheels = sum(ax.get("tracks", 1) for ax in case["machine"]["axles"].values())
        units = _grid_points(way["y"]) * (3 * _grid_points(way["x"]) + 400) * n_f * wheels
        out.append(Estimate(f"machine wayside {name}", f"{where}.wayside.x/y.points", 64.0 * 256 * n_f,
                            5e-7 * units))
        grid = case["machine"].get("sweep")
        if grid is not None:
            points = len(grid["inflation_pressure"]) * len(grid["payload"]) * len(grid.get("speed", [0]))
            key, seconds = f"{where}.machine.sweep", 1.5e-4 * points * n_f * wheels
            if case.get("derived", {}).get("soil", {}).get("survey"):  # the sweep on each profile too
                profiles = int(case.get("layered", {}).get("profiles", 8))
                key = f"{where}.machine.sweep ({points} points) x {where}.layered.profiles ({profiles})"
                seconds += SWEEP_PROFILE_SECONDS * profiles * points * n_f * wheels
            out.append(Estimate(f"machine sweep {name}", key, 2e3 * n_f * wheels, seconds))
            if "passage" in case:  # the rut after the machine, a time-domain passage per point (sweep_rut)
                samples = float(grid["rut_length"]) / float(case["passage"]["dx"])
                out.append(Estimate(f"machine rut sweep {name}", f"{where}.machine.sweep (points) or "
                                    f"{where}.machine.sweep.rut_length", 2e4 * samples * wheels,
                                    points * (RUT_BASE_SECONDS + RUT_SECONDS * samples * wheels)))
    survey = case.get("derived", {}).get("soil", {}).get("survey")
    if survey:
        shape = [s for s in (record_shape(f) for f in survey.get("files", [])) if s is not None]
        out += survey_estimates(name, survey["inversion"], case.get("layered", {}).get("profiles", 8), n_f, shape)
    elif case["soil"].get("layers"):
        out.append(_layered_estimate(name, 1, n_f))
    if "passage" in case:
        p = case["passage"]
        samples = p["length"] / p["dx"]
        field = float(p["field_x"][2]) * float(p["field_y"][2]) * float(p["frames"])
        out.append(Estimate(f"passage {name}", f"{where}.passage.length/dx", 2e4 * samples, 4e-2 * samples))
        out.append(Estimate(f"passage {name} (field)", f"{where}.passage.field_x/field_y/frames",
                            32.0 * field, 2e-6 * field))
    return out


def _layered_estimate(name, profiles, n_f):
    where = f"cases.{name}"
    return Estimate(f"layered {name}", f"{where}.layered.profiles ({profiles}) x {where}.frequency.points ({n_f})",
                    2e4 * n_f, profiles * (LAYERED_BASE_SECONDS + LAYERED_POINT_SECONDS * n_f))


def survey_estimates(name, inversion, profiles, n_f, shape=()):
    """Estimates of a survey case's survey job (the inversion) and its layered ensemble.

    Parameters
    ----------
    name : str
        Case name.
    inversion : mapping
        ``soil.seismic_survey.inversion`` (``n_layers``; ``popsize``, ``maxiter``, ``n_walk``
        default to the schema's 15, 100, 1000).
    profiles : int
        ``layered.profiles`` drawn from the ensemble.
    n_f : int
        ``frequency.points``.
    shape : sequence of (int, int), optional
        ``(traces, samples)`` of the records, read again by the survey job.

    Returns
    -------
    list of Estimate
        The survey job (``popsize (2 n_layers - 1) (maxiter + 1) + n_walk`` forward models of
        :data:`FORWARD_SECONDS`) and the layered job.
    """
    models = int(inversion.get("popsize", 15)) * (2 * int(inversion["n_layers"]) - 1) * \
        (int(inversion.get("maxiter", 100)) + 1) + int(inversion.get("n_walk", 1000))
    seconds = FORWARD_SECONDS * models + (record_seconds(shape) if shape else 0.0)
    return [Estimate(f"survey {name}", f"cases.{name}.soil.seismic_survey.inversion.popsize/maxiter/n_walk "
                     f"({models} forward models)", 2e3 * models, seconds),
            _layered_estimate(name, int(profiles), int(n_f))]


def check_estimates(estimates, budget=None):
    """Refuse estimates over the per-job budget (as :func:`check_budget`, without the job count).

    Parameters
    ----------
    estimates : list of Estimate
        The jobs.
    budget : mapping, optional
        The study's ``budget`` block.

    Raises
    ------
    ValueError
        Naming the job, the key that drives it, the estimate and the budget key.
    """
    check_budget({"cases": {}, "budget": budget or {}}, 0, extra=estimates)


def record_seconds(shape):
    """Estimated time [s] to read, check, stack and pick the dispersion of records.

    Parameters
    ----------
    shape : list of (int, int)
        ``(traces, samples)`` of each record (:func:`vsoil.io.survey.record_shape`).

    Returns
    -------
    float
        :data:`RECORD_SECONDS` per sample plus :data:`PAIR_SECONDS` per receiver pair and
        sample of the stack (the largest record's receivers, every pair of them).
    """
    samples = sum(float(n) * float(s) for n, s in shape)
    n, s = max(shape, key=lambda x: x[0] * x[1])
    return RECORD_SECONDS * samples + PAIR_SECONDS * 0.5 * n * (n - 1) * s


def check_records(shape, budget=None):
    """Refuse records whose reading and dispersion would exceed the per-job time or memory budget.

    Checked from the headers before validation reads them.

    Parameters
    ----------
    shape : list of (int, int)
        ``(traces, samples)`` of each record.
    budget : mapping, optional
        The study's ``budget`` block.

    Raises
    ------
    ValueError
        Naming the traces and samples, the estimate and the budget key.
    """
    budget = {**DEFAULT_BUDGET, **(budget or {})}
    seconds = BASE_SECONDS + record_seconds(shape)
    memory = BASE_MEMORY + 3 * 8.0 * sum(float(n) * float(s) for n, s in shape)
    traces, samples = sum(n for n, _ in shape), max(s for _, s in shape)
    what = f"{len(shape)} record(s) of {traces} traces x up to {samples} samples"
    if not math.isfinite(seconds) or seconds > budget["job_minutes"] * 60.0:
        raise ValueError(f"over budget: {what} would take about {_format_seconds(seconds)} to read and pick "
                         f"(stacks, SASW pairs), more than budget.job_minutes = {budget['job_minutes']:g} min; "
                         "name fewer records or traces (or raise budget.job_minutes)")
    if memory > budget["memory_gib"] * _GIB:
        raise ValueError(f"over budget: {what} would need about {_format_bytes(memory)} of memory, more than "
                         f"budget.memory_gib = {budget['memory_gib']:g} GiB; name fewer records")


def _format_bytes(b):
    for unit, size in (("TiB", 2.0**40), ("GiB", _GIB), ("MiB", 2.0**20)):
        if b >= size:
            return f"{b / size:.3g} {unit}"
    return f"{b:.0f} B"


def _format_seconds(s):
    for unit, size in (("days", 86400.0), ("h", 3600.0), ("min", 60.0)):
        if s >= size:
            return f"{s / size:.3g} {unit}"
    return f"{s:.3g} s"


def check_budget(study, n_sweep_points=0, *, extra=()):
    """Refuse a study whose jobs would exceed its budget; return the estimates otherwise.

    Parameters
    ----------
    study : dict
        A validated study (its ``budget`` block, if any, overrides :data:`DEFAULT_BUDGET`).
    n_sweep_points : int
        Number of sweep points (one job each).
    extra : sequence of Estimate, optional
        Further estimates (e.g. of a survey case not resolved yet).

    Returns
    -------
    list of Estimate
        Every job's estimate (the sweep points not listed one by one).

    Raises
    ------
    ValueError
        Naming the job, the key that drives it, the estimate and the budget key.
    """
    budget = {**DEFAULT_BUDGET, **study.get("budget", {})}
    mem_limit = budget["memory_gib"] * _GIB
    time_limit = budget["job_minutes"] * 60.0
    estimates = [e for name, case in study["cases"].items() for e in case_estimates(name, case)] + list(extra)
    problems = []
    for e in estimates:
        memory, seconds = BASE_MEMORY + e.memory, BASE_SECONDS + e.seconds
        if not math.isfinite(memory) or memory > mem_limit:
            problems.append(f"{e.key}: the {e.job} job would need about {_format_bytes(memory)} of memory, "
                            f"more than budget.memory_gib = {budget['memory_gib']:g} GiB")
        if not math.isfinite(seconds) or seconds > time_limit:
            problems.append(f"{e.key}: the {e.job} job would take about {_format_seconds(seconds)}, "
                            f"more than budget.job_minutes = {budget['job_minutes']:g} min")
    jobs = n_sweep_points + sum(1 for e in estimates if "(field)" not in e.job)
    if jobs > budget["jobs"]:
        problems.append(f"sweep: {jobs} jobs, more than budget.jobs = {budget['jobs']}")
    if problems:
        raise ValueError("over budget (the estimates are explained in vsoil/study/budget.py; a larger "
                         "budget block in the config allows it):\n"
                         + "\n".join(problems))
    return estimates
