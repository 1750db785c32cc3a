"""Case-level stages: a validated config case -> physics calls -> results and datasets.

These are the only functions that read a case mapping (one entry under ``cases:`` of
a study, see ``config/README.md``); the physics modules they call take arrays and
small dataclasses.
"""

from __future__ import annotations

import copy

import numpy as np

from vsoil.ground import halfspace
from vsoil.interaction import linear
from vsoil.interaction import nonlinear
from vsoil.vehicle import roughness
from .._docstrings import expand_module
from vsoil.ground.soil import characterize
from vsoil.vehicle.quarter_car import vehicle_from_config
from .config import ConfigError, case_frequencies, validate_case


def characterize_case(case):
    """Derive the soil properties of a validated case (eqs 1-9).

    {params_case}

    Returns
    -------
    vsoil.ground.soil.SoilProperties
        Derived soil properties.
    """
    s = case["soil"]
    return characterize(
        water_content=s["water_content"], dry_unit_weight=s["dry_unit_weight"],
        max_dry_unit_weight=s["max_dry_unit_weight"], c_p=s["c_p"], c_s=s["c_s"],
        density_reading=s["density_reading"], specific_energy=s["specific_energy"],
        allow_negative_poisson=s["allow_negative_poisson"],
    )


def linear_solution(case, soil=None, receptance_method="fast", receptance=None):
    """Run :func:`vsoil.interaction.linear.solve` for a case already passed through :func:`vsoil.study.config.validate_case`.

    {params_case}
    {stage_options}
    receptance : array_like, optional
        Elastic contact receptance in place of the homogeneous half-space's, passed to
        :func:`vsoil.interaction.linear.solve` [m/N].

    Returns
    -------
    vsoil.interaction.linear.LinearSolution
        The linear spectra.
    """
    soil = characterize_case(case) if soil is None else soil
    return linear.solve(
        case_frequencies(case), soil=soil, vehicle=vehicle_from_config(case["vehicle"]),
        radius=case["contact_radius"], speed=case["speed"], roughness_params=case["roughness"],
        sinkage_band=case["sinkage_band"], receptance_method=receptance_method,
        loss_factor_form=case["soil"]["loss_factor_form"], receptance=receptance,
    )


def linear_stage(case, *, soil=None, receptance_method="fast"):
    """Solve one config case and return an ``xarray.Dataset`` over ``frequency`` [Hz].

    ``case`` has the structure of one entry under ``cases:`` in the config; it is
    validated first (``ValueError`` naming the key on bad input). The dataset
    holds the complex band amplitudes ``K_soil, K_veh, K_sys, F, Y_soil, Y_veh,
    Y_unsprung, Y_sprung, Y_c, z``, the PSDs and the scalar ``z_rms`` [m] in the
    case's ``sinkage_convention`` (both conventions are stored too).

    Parameters
    ----------
    case : mapping
        One entry under ``cases:``.
    {stage_options}

    Returns
    -------
    xarray.Dataset
        The linear dataset (:func:`vsoil.io.datasets.linear_dataset`).
    """
    from ..io.datasets import linear_dataset  # xarray: not for the config validation, which imports this module

    case = validate_case(case)
    solution = linear_solution(case, soil=soil, receptance_method=receptance_method)
    return linear_dataset(solution, case, soil if soil is not None else characterize_case(case))


def _rheology_of(case, where="case"):
    if "rheology" not in case:
        raise ConfigError(f"{where}.rheology: missing (a, B, m of eq 36 are required by the "
                          "non-linear solve)")
    return case["rheology"]


def nonlinear_solution(case, soil=None, receptance_method="fast", **options):
    """Run :func:`vsoil.interaction.nonlinear.solve` for a case already passed through :func:`vsoil.study.config.validate_case`.

    ``options`` override the case's ``linearization`` and ``nonlinear`` settings and
    pass ``initial``, ``on_failure``, ``statistical_amplitude``.

    Parameters
    ----------
    case : mapping
        Validated case with a ``rheology`` block.
    {stage_options}
    **options
        Keyword arguments of :func:`vsoil.interaction.nonlinear.solve`.

    Returns
    -------
    vsoil.interaction.nonlinear.NonlinearSolution
        The non-linear spectra and iteration record.
    """
    rheology = _rheology_of(case)
    soil = characterize_case(case) if soil is None else soil
    nl = case.get("nonlinear", {})
    kw = dict(linearization=case.get("linearization", "per_bin"),
              tolerance=nl.get("tolerance", 1e-10), max_iterations=nl.get("max_iterations", 500),
              phi=nl.get("phi", "exact"))
    kw.update(options)
    return nonlinear.solve(
        case_frequencies(case), soil=soil, vehicle=vehicle_from_config(case["vehicle"]),
        radius=case["contact_radius"], speed=case["speed"], roughness_params=case["roughness"],
        sinkage_band=case["sinkage_band"], rheology=rheology,
        receptance_method=receptance_method, **kw,
    )


def nonlinear_stage(case, *, soil=None, receptance_method="fast", **options):
    """Solve one config case with the non-linear model and return an ``xarray.Dataset`` over frequency.

    ``case`` is one entry under ``cases:`` with a ``rheology`` block; it is validated
    first (:class:`vsoil.study.config.ConfigError`, a ``ValueError`` naming the key, on bad or
    missing input). Variables: those of :func:`linear_stage` (K_soil,
    K_veh, K_sys, F, Y_soil, Y_veh, Y_unsprung, Y_sprung, Y_c, z, S_* PSDs, z_rms ...)
    plus ``C_eq``, ``Y_hs``, ``F_amplitude``, ``eta_equivalent``, ``eta_compaction``,
    ``iterations``, ``converged`` (int8 0/1), ``contraction`` and scalar iteration
    statistics.

    Parameters
    ----------
    case : mapping
        One entry under ``cases:`` with a ``rheology`` block.
    {stage_options}
    **options
        As in :func:`nonlinear_solution`.

    Returns
    -------
    xarray.Dataset
        The non-linear dataset (:func:`vsoil.io.datasets.nonlinear_dataset`).
    """
    case = validate_case(case)
    _rheology_of(case)
    soil = characterize_case(case) if soil is None else soil
    from ..io.datasets import nonlinear_dataset

    solution = nonlinear_solution(case, soil=soil, receptance_method=receptance_method, **options)
    return nonlinear_dataset(solution, case, soil)


def _point_values(case, soil, f0, rel_width, F_stat, pars, tolerance, max_iterations):
    """Exact per_bin / statistical / linear values at the frequencies f0 for a log grid
    of relative band width ``rel_width`` (Delta f / f) and statistical amplitude F_stat."""
    f0 = np.asarray(f0, float)
    w = 2 * np.pi * f0
    veh = vehicle_from_config(case["vehicle"])
    S = roughness.temporal_psd(f0, speed=case["speed"], radius=case["contact_radius"],
                               **case["roughness"])
    Y = roughness.band_amplitude(S, rel_width * f0)
    alpha = halfspace.receptance(f0, c_p=float(soil.c_p), c_s=float(soil.c_s),
                                 rho=float(soil.rho), radius=case["contact_radius"])
    Kv = veh.dynamic_stiffness(w)
    it = nonlinear.iterate_contact_force(Y, Kv, alpha, w, **pars, tolerance=tolerance,
                               max_iterations=max_iterations)
    K_bin = it.K_soil
    K_stat = nonlinear.soil_stiffness(alpha, F_stat, w, **pars)
    K_lin = halfspace.soil_stiffness(alpha, float(soil.eta))
    out = {}
    for label, K in (("per_bin", K_bin), ("statistical", K_stat), ("linear", K_lin)):
        Ksys = linear.system_stiffness(K, Kv)
        _, Ys = veh.body_responses(w, Ksys / Kv)
        out[label] = {"soil_ratio": np.abs(Ksys / K), "sprung_ratio": np.abs(Ys),
                      "eta_equivalent": nonlinear.loss_factor(K),
                      "eta_compaction": nonlinear.compaction_loss_factor(K, alpha)}
    return out


def bin_width_study(case, points=(250, 500, 1000, 2000, 4000, 8000), *, tolerance=None,
                    max_iterations=None, phi=None):
    r"""Study the grid (band-width) dependence of the non-linear solve, per_bin vs statistical.

    For each number of log-spaced points over the case's frequency range, both
    linearizations are solved. The per_bin band amplitude is
    :math:`\sqrt{2\Delta f S_{YY}}` with :math:`\Delta f/f = \rho^{1/2}-\rho^{-1/2}`,
    :math:`\rho = (f_{max}/f_{min})^{1/(n-1)}`, so it shrinks as the grid is refined.

    Values at bounce and hop (:func:`vsoil.interaction.nonlinear.resonance_frequencies`) are evaluated exactly at
    those frequencies with each grid's band width (not interpolated).

    Parameters
    ----------
    case : dict
        A config case with ``rheology`` (validated here).
    points : sequence of int, optional
        Grid sizes.
    tolerance : float, optional
        Override of the case's ``nonlinear.tolerance`` [-].
    max_iterations : int, optional
        Override of the case's ``nonlinear.max_iterations``.
    phi : {"exact", "approx"}, optional
        Override of the case's ``nonlinear.phi``.

    Returns
    -------
    dict
        ``points`` (n,), ``rel_width`` (n,) [-], ``f_bounce``, ``f_hop`` [Hz],
        ``linear`` {name: value}, and for ``per_bin`` and ``statistical``:
        ``z_rms`` (n,) [m] (case convention), ``F_rms`` (n,) [N],
        ``soil_ratio``, ``sprung_ratio``, ``eta_equivalent``, ``eta_compaction``
        each (n, 2) at (bounce, hop) [-], ``iterations`` (n, 3) min/median/max,
        and ``curves``: per grid, (frequency [Hz], |Y_soil/Y| [-], eta_equivalent [-]).
    """
    case = validate_case(case)
    rheo = _rheology_of(case)
    nl = case["nonlinear"]
    tol = nl["tolerance"] if tolerance is None else tolerance
    mx = nl["max_iterations"] if max_iterations is None else max_iterations
    ph = nl["phi"] if phi is None else phi
    soil = characterize_case(case)
    veh = vehicle_from_config(case["vehicle"])
    fb, fh = nonlinear.resonance_frequencies(veh)
    pars = dict(a=rheo["a"], B=rheo["B"], m=rheo["m"], radius=case["contact_radius"], phi=ph)
    fr = case["frequency"]
    n_pts = np.asarray(points, int)
    rho = (fr["max"] / fr["min"]) ** (1.0 / (n_pts - 1.0))
    rel = np.sqrt(rho) - 1.0 / np.sqrt(rho)
    convention = case["sinkage_convention"]
    res = {"points": n_pts, "rel_width": rel, "f_bounce": fb, "f_hop": fh,
           "convention": convention}
    keys = ("soil_ratio", "sprung_ratio", "eta_equivalent", "eta_compaction")
    for lin in nonlinear.LINEARIZATIONS:
        res[lin] = {"z_rms": np.empty(n_pts.size), "F_rms": np.empty(n_pts.size),
                    "F_statistical": np.full(n_pts.size, np.nan),
                    "iterations": np.empty((n_pts.size, 3)), "curves": [],
                    **{k: np.empty((n_pts.size, 2)) for k in keys}}
    for i, n in enumerate(n_pts):
        c = copy.deepcopy(case)
        c["frequency"]["points"] = int(n)
        sols = {lin: nonlinear_solution(c, soil=soil, linearization=lin, tolerance=tol,
                                     max_iterations=mx, phi=ph) for lin in nonlinear.LINEARIZATIONS}
        F_stat = sols["statistical"].info["F_statistical"]
        pv = _point_values(c, soil, [fb, fh], rel[i], F_stat, pars, tol, mx)
        for lin, s in sols.items():
            r = res[lin]
            r["z_rms"][i] = s.z_rms_df if convention == "per_hz" else s.z_rms_domega
            r["F_rms"][i] = s.F_rms
            r["iterations"][i] = s.iteration_stats
            if lin == "statistical":
                r["F_statistical"][i] = F_stat
            for k in keys:
                r[k][i] = pv[lin][k]
            r["curves"].append((s.frequency, np.abs(s.Y_soil / s.Y), s.eta_equivalent))
        if i == 0:
            res["linear"] = {k: pv["linear"][k] for k in keys}
    lin_sol = linear_solution(case, soil=soil)
    res["linear"]["z_rms"] = lin_sol.z_rms_df if convention == "per_hz" else lin_sol.z_rms_domega
    return res


def bin_width_rows(study):
    """Flatten the grid study of :func:`bin_width_study` into table rows (one per grid and linearization).

    Columns: ``linearization``, ``points``, ``rel_width`` (Delta f/f) [-], ``z_rms`` [m],
    ``soil_ratio_bounce``/``_hop`` (|Y_soil/Y|), ``sprung_ratio_bounce``/``_hop`` (|Y_S/Y|),
    ``eta_equivalent_bounce``/``_hop``, ``eta_compaction_bounce``/``_hop`` [-] and
    ``iterations_max``; the linear model is the last row (points = 0).

    Parameters
    ----------
    study : dict
        Result of :func:`bin_width_study`.

    Returns
    -------
    list of dict
        The table rows.
    """
    rows = []
    quantities = ("soil_ratio", "sprung_ratio", "eta_equivalent", "eta_compaction")
    for lin in nonlinear.LINEARIZATIONS:
        part = study[lin]
        for i, n in enumerate(study["points"]):
            row = {"linearization": lin, "points": int(n), "rel_width": float(study["rel_width"][i]),
                   "z_rms": float(part["z_rms"][i])}
            for q in quantities:
                row[f"{q}_bounce"], row[f"{q}_hop"] = (float(v) for v in part[q][i])
            row["iterations_max"] = int(part["iterations"][i][2])
            rows.append(row)
    lin = study["linear"]
    row = {"linearization": "linear", "points": 0, "rel_width": float("nan"), "z_rms": float(lin["z_rms"])}
    for q in quantities:
        row[f"{q}_bounce"], row[f"{q}_hop"] = (float(v) for v in lin[q])
    row["iterations_max"] = 0
    rows.append(row)
    return rows


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())
