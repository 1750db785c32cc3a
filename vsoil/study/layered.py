"""The vehicle on layered ground: z_rms, a_w and wayside PPV over the profiles a site's survey allows.

A case gets layered-ground results when its soil names a layered profile
(``soil.layers``) or its survey is inverted to a profile ensemble
(``soil.seismic_survey.inversion``, :mod:`vsoil.study.survey`). For each profile
(:class:`vsoil.ground.layered.LayeredHalfSpace`):

- the elastic contact receptance of the layered ground (:func:`vsoil.ground.layered.receptance`,
  the Miller-Pursey definition of :func:`vsoil.ground.halfspace.receptance`) replaces the
  homogeneous one in the linear solve (:func:`vsoil.interaction.linear.solve` with ``receptance=``),
  and eq (14) with the soil's compaction loss factor applies to it as to the homogeneous
  one: a one-layer profile reproduces the homogeneous case;
- z_rms (eq 33, the case's convention) and the ISO 2631-1 a_w of the sprung mass follow as in
  the homogeneous solve; a case with ``rheology`` also gets the non-linear z_rms
  (:func:`vsoil.interaction.nonlinear.solve` with the same receptance, the case's linearization);
- the wayside PPV per distance from the path (worst over a +-30 m passage, the sweep's
  measure) comes from :func:`vsoil.ground.farfield.wayside_map` driven by the layered ground's
  point-load Green's function (:func:`vsoil.ground.layered.point_load_table`, with the wayside's
  low-strain loss factor as complex moduli in every layer, of which App. C's factor
  e^{-eta k_R r/2} is the Rayleigh-wave limit on a half-space; a ``soil.layers`` entry with
  ``q_s`` / ``q_p`` gives that layer eta_S = 1/Q_S and eta_P = 1/Q_P instead,
  :func:`wave_profile`);
- with ``layered.passage: true`` a case with a ``passage`` block also runs its time-domain
  passage (its seed, one pass) on each profile: the rational contact model is fitted to the
  layered receptance (:func:`vsoil.ground.rational.fit_layered`: the order chosen by the fit
  error, the static value from the band's low end, passivity checked) — rut mean and max,
  F_rms, a_w and lift-off per profile; where no stable passive fit reaches that function's
  tolerance, the stage stops with that error rather than run the passage on a poor model.

With an ensemble, ``layered.profiles`` of the accepted profiles are drawn (seeded, each
accepted profile equally likely) and every result comes with its 5 / 50 / 95 % band. The
homogeneous stages of the case are unchanged (the paper's cases have no layers).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vsoil.ground import layered
from vsoil.ground import rational
from .bands import BAND_PERCENTILES, ProfileBands, profile_band
from .passage import PASSAGE_SUMMARY, passage_summary
from .stages import case_frequencies, characterize_case, linear_solution, nonlinear_solution
from .sweep import solution_summary

__all__ = ["BAND_PERCENTILES", "profile_band", "LayeredStage", "case_profiles", "layered_stage", "profile_from_layers",
           "wave_profile"]

#: Distance-table points of the layered wayside Green's function [-].
N_DISTANCES = 96
#: Most frequencies of the wayside band the layered Green's function is evaluated at [-].
MAX_WAYSIDE_FREQUENCIES = 400


@dataclass
class LayeredStage(ProfileBands):
    """Results of a case on each of its layered profiles, and their bands.

    Parameters
    ----------
    profiles : list
        The elastic :class:`vsoil.ground.layered.LayeredHalfSpace` profiles.
    distances : numpy.ndarray
        Distances from the path of the PPV [m].
    z_rms : numpy.ndarray
        The rms sinkage per profile (eq 33, the case's convention) [m].
    a_w : numpy.ndarray
        ISO 2631-1 a_w of the sprung mass per profile [m/s^2].
    F_rms : numpy.ndarray
        The rms dynamic contact force per profile [N].
    ppv : numpy.ndarray
        PPV per profile and distance, shape (n_profiles, n_distances) [m/s].
    z_rms_nonlinear : numpy.ndarray
        The non-linear solve's rms sinkage per profile (eq 33, the case's convention;
        empty without ``rheology``) [m].
    passage : dict
        Time-domain passage per profile (empty without a ``passage`` block): arrays over
        the profiles of ``rut_mean``, ``rut_max`` [m], ``F_rms`` [N], ``a_w`` [m/s^2],
        ``liftoff_fraction`` [-].
    source : str
        Where the profiles come from (``soil.layers`` or the survey's ensemble).
    percentiles : tuple of float, optional
        Percentiles of the bands [%].
    """

    profiles: list
    distances: np.ndarray
    z_rms: np.ndarray
    a_w: np.ndarray
    F_rms: np.ndarray
    ppv: np.ndarray
    z_rms_nonlinear: np.ndarray
    passage: dict
    source: str
    percentiles: tuple = BAND_PERCENTILES


def profile_from_layers(layers, *, rho):
    """Build a layered profile from a config ``soil.layers`` list.

    Parameters
    ----------
    layers : list of mapping
        Top to bottom; each with ``c_p``, ``c_s`` [m/s], optionally ``rho`` [kg/m^3] and
        ``thickness`` [m] (every entry but the last, the half-space).
    rho : float
        Density of the entries without one (the soil tests, eq 2) [kg/m^3].

    Returns
    -------
    vsoil.ground.layered.LayeredHalfSpace
        The elastic profile.
    """
    return layered.LayeredHalfSpace(
        thickness=tuple(float(lay["thickness"]) for lay in layers[:-1]),
        c_p=tuple(float(lay["c_p"]) for lay in layers), c_s=tuple(float(lay["c_s"]) for lay in layers),
        rho=tuple(float(lay.get("rho", rho)) for lay in layers))


def case_profiles(case, survey=None):
    """Return the layered profiles of a case, or an empty list for a homogeneous one.

    Parameters
    ----------
    case : mapping
        A validated case.
    survey : xarray.Dataset, optional
        Its survey dataset (:func:`vsoil.io.datasets.survey_dataset`), for a case whose
        profiles come from the survey's ensemble.

    Returns
    -------
    list of vsoil.ground.layered.LayeredHalfSpace
        Elastic profiles: one from ``soil.layers``, or ``layered.profiles`` drawn from the
        survey's accepted models.

    Raises
    ------
    ValueError
        If the survey's ensemble holds no model within its acceptance misfit.
    """
    rho = float(characterize_case(case).rho)
    if case["soil"].get("layers"):
        return [profile_from_layers(case["soil"]["layers"], rho=rho)]
    if survey is None:
        return []
    opts = case.get("layered", {})
    n_models = survey.sizes["model"]
    if "misfit" in survey and "acceptance" in survey:
        m = np.asarray(survey["misfit"].values, float)
        within = int(np.count_nonzero(np.isfinite(m) & (m <= float(survey["acceptance"]))))
        if within == 0:
            best = float(np.min(survey["misfit"].values)) if survey["misfit"].size else float("nan")
            raise ValueError(f"the survey's profile ensemble holds no model within its acceptance misfit "
                             f"{float(survey['acceptance']):.4g} (best misfit {best:.4g}, {n_models} models): no "
                             "profile to draw; check the records and soil.seismic_survey (f_min, f_max, the inversion's "
                             "bounds and n_layers)")
    if n_models == 0:
        raise ValueError("the survey's profile ensemble is empty: no profile to draw")
    n = min(int(opts.get("profiles", 8)), n_models)
    rng = np.random.default_rng(int(opts.get("seed", 0)))
    pick = np.sort(rng.choice(n_models, size=n, replace=False))
    out = []
    for i in pick:
        h = survey["thickness"].values[i]
        out.append(layered.LayeredHalfSpace(
            thickness=tuple(float(v) for v in h[:-1]), c_p=tuple(float(v) for v in survey["c_p"].values[i]),
            c_s=tuple(float(v) for v in survey["c_s"].values[i]), rho=tuple(float(v) for v in survey["rho"].values)))
    return out


def wave_profile(profile, loss_factor, layers=None):
    """The profile with the loss factors of the wayside's wave path (complex moduli per layer).

    Each entry gets eta_S = 1/q_s and eta_P = 1/q_p where its ``soil.layers`` entry gives
    ``q_s`` / ``q_p``; without ``q_s`` eta_S is the wayside's ``loss_factor`` (the one
    loss factor of every layer, as before the keys existed), without ``q_p``
    eta_P = eta_S of that entry.

    Parameters
    ----------
    profile : vsoil.ground.layered.LayeredHalfSpace
        The elastic profile.
    loss_factor : float
        The wayside's low-strain loss factor, >= 0 [-].
    layers : list of mapping, optional
        The config ``soil.layers`` the profile was built from (one entry per layer);
        default none (every entry gets ``loss_factor``).

    Returns
    -------
    vsoil.ground.layered.LayeredHalfSpace
        The profile with ``eta`` (S) and ``eta_p`` (P) per entry [-].
    """
    n = len(profile.c_s)
    layers = list(layers) if layers else [{}] * n
    if len(layers) != n:
        raise ValueError(f"soil.layers has {len(layers)} entries, the profile {n}")
    eta_s = tuple(1.0 / float(lay["q_s"]) if "q_s" in lay else float(loss_factor) for lay in layers)
    eta_p = tuple(1.0 / float(lay["q_p"]) if "q_p" in lay else e for lay, e in zip(layers, eta_s))
    return layered.LayeredHalfSpace(thickness=profile.thickness, c_p=profile.c_p, c_s=profile.c_s,
                                    rho=profile.rho, eta=eta_s, eta_p=eta_p)


def layered_stage(case, profiles, *, distances=None, progress=None, source="soil.layers", passage=None):
    """Solve a case on each layered profile: z_rms, a_w, F_rms and wayside PPV.

    Parameters
    ----------
    case : mapping
        A validated case.
    profiles : sequence of vsoil.ground.layered.LayeredHalfSpace
        The elastic profiles.
    distances : array_like, optional
        Distances from the path of the PPV; default the |y| of the case's named wayside
        receivers [m].
    progress : callable, optional
        Called with a short text before each profile.
    source : str, optional
        Where the profiles come from, recorded in the result.
    passage : bool, optional
        Run the case's time-domain passage on each profile; default ``layered.passage``.

    Returns
    -------
    LayeredStage
        Per-profile results (bands by :meth:`LayeredStage.band`).

    Raises
    ------
    ValueError
        Without a profile, or a passage asked for without a ``passage`` block, or a
        profile whose receptance has no stable passive rational fit within the tolerance of
        :func:`vsoil.ground.rational.fit_layered`.
    """
    profiles = list(profiles)
    if not profiles:
        raise ValueError("layered_stage needs at least one profile")
    say = progress or (lambda text: None)
    soil = characterize_case(case)
    f = case_frequencies(case)
    way = case["wayside"]
    if distances is None:
        distances = sorted({abs(float(xy[1])) for xy in way["receivers"].values()}) or [10.0]
    distances = np.asarray(distances, float)
    band = np.nonzero((f >= way["f_min"]) & (f <= way["f_max"]))[0]
    if band.size > MAX_WAYSIDE_FREQUENCIES:
        band = band[np.unique(np.linspace(0, band.size - 1, MAX_WAYSIDE_FREQUENCIES).round().astype(int))]
    z, aw, frms, ppv, znl = [], [], [], [], []
    passage = bool(case.get("layered", {}).get("passage", False)) if passage is None else bool(passage)
    if passage and "passage" not in case:
        raise ValueError("layered.passage: the case has no passage block")
    td = {k: [] for k in PASSAGE_SUMMARY} if passage else {}
    convention = case["sinkage_convention"]
    for k, prof in enumerate(profiles):
        say(f"profile {k + 1} of {len(profiles)}: c_S {', '.join(f'{c:.0f}' for c in prof.c_s)} m/s")
        alpha = layered.receptance(f, prof, radius=case["contact_radius"])
        s = linear_solution(case, soil=soil, receptance=alpha)
        wave = wave_profile(prof, way["loss_factor"], case["soil"].get("layers") if source == "soil.layers" else None)
        point = solution_summary(case, s, distances, medium=(prof.c_p[0], prof.c_s[0], prof.rho[0]), band=band,
                                 green=lambda r, ff, wave=wave: layered.point_load_table(r, ff, wave),
                                 n_r=N_DISTANCES)
        z.append(point["z_rms"])
        aw.append(point["a_w"])
        frms.append(point["F_rms"])
        ppv.append(point["ppv"])
        if "rheology" in case:
            nl = nonlinear_solution(case, soil=soil, receptance=alpha)
            znl.append(nl.z_rms_df if convention == "per_hz" else nl.z_rms_domega)
        if td:
            try:
                fit = rational.fit_layered(prof, radius=case["contact_radius"])
            except RuntimeError as exc:
                raise ValueError(f"profile {k + 1} (c_S {list(prof.c_s)} m/s): the passage needs a rational "
                                 f"model of its contact stiffness: {exc}") from None
            for key, value in passage_summary(case, fit=fit).items():
                td[key].append(value)
    return LayeredStage(profiles=profiles, distances=distances, z_rms=np.array(z), a_w=np.array(aw),
                        F_rms=np.array(frms), ppv=np.array(ppv), z_rms_nonlinear=np.array(znl),
                        passage={k: np.array(v) for k, v in td.items()}, source=source)
