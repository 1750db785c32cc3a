"""A site's layered profile from its surface-wave survey: records, dispersion, inversion.

A case whose ``soil.seismic_survey`` names field records (SEG-2, SEG-Y, SU) and has an
``inversion`` block gets, besides the homogeneous c_R / c_S / c_P of
:mod:`vsoil.study.site`, a layered profile ensemble:

1. the blows are read with their geometry (:func:`vsoil.io.survey.read_survey`), brought to
   one sampling rate and stacked; the stack's traces are checked
   (:func:`vsoil.survey.gather.trace_quality`): a reversed geophone gets its polarity corrected, the
   dead, clipped and noisy traces are left out of every blow, and a survey without usable
   signal is refused (:func:`vsoil.survey.gather.require_usable_signal`);
2. the multichannel phase-shift transform (Park, Miller & Xia 1998) of the stack gives the
   ridges of its image (:func:`vsoil.survey.masw.pick_ridges`: fundamental and higher
   modes, followed across frequency within the array's resolved wavelengths, each pick with
   its jackknife standard deviation); the scatter of the same picks over the blows (Foti
   et al. 2018, sec. 5) and a floor widen that where they are larger; the SASW receiver pairs of the stack
   (:func:`vsoil.survey.sasw.phase_velocity`, 2 pi count from the multichannel curve) are the second,
   independent estimate, kept for the figure and the dataset;
3. the picks (all modes, labelled) are inverted to an ensemble of layered profiles
   (:func:`vsoil.survey.inversion.invert_dispersion`, disba forward model, differential
   evolution; ``layer_count: data`` lets the data choose the count up to ``n_layers``),
   with the resolved depth.

Standard deviation of a point: the largest of its jackknife standard deviation, the
sample standard deviation of the same pick over the blows, and a floor of
:data:`SD_FLOOR` of the velocity (blows so alike that their scatter says nothing of the
uncertainty of the pick itself).

Refusal: the stages downstream of a survey case (:func:`ensemble_consumers`: the layered
stage, or a machine case's bands and rut band) draw their profiles from the accepted models,
so a survey whose inversion accepts no model within its tolerance (misfit <= the acceptance
level, finite) is refused in the survey job itself (:func:`check_ensemble`), before survey.nc
is written, and no downstream job starts on it. Nothing of it is knowable at validation: the
acceptance level is never below the best misfit (``chi2``: sqrt(m_min^2 + chi2_p(q)/N),
:func:`vsoil.survey.inversion.invert_dispersion`), so the ensemble is empty only when every
evaluated model's misfit is non-finite (no Rayleigh mode of any model at the picked
frequencies), which only the inversion shows. The same job refuses a best profile that fails
the chi-square fit test (N m^2 above chi2_{N-p}(0.95), :func:`vsoil.survey.inversion.fit_test_level`):
the accepted region is then the Birge-widened one around a ground that does not explain the
picks; ``inversion.poor_fit: widen`` goes on with it, and survey.nc records ``error_scale``.

Limits: one source position per survey (several blows).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from vsoil.survey import gather
from vsoil.survey import inversion
from vsoil.survey import masw
from vsoil.survey import sasw
from ..io.survey import read_survey
from .stages import characterize_case

__all__ = ["SD_FLOOR", "SurveyStage", "check_ensemble", "ensemble_consumers", "survey_block", "survey_dispersion",
           "survey_stage"]

#: Smallest standard deviation of a dispersion point, as a fraction of its velocity [-]:
#: the coefficient of variation below which Foti et al. (2018, sec. 5.3) find picks of
#: repeated field shots do not fall.
SD_FLOOR = 0.02
#: Inversion options of the config block that are passed on as they are.
_INVERSION_KEYS = ("n_layers", "velocity", "c_s_bounds", "thickness_bounds", "seed", "n_walk", "popsize",
                   "maxiter")


@dataclass
class SurveyStage:
    """Everything the survey stage found, from the records to the profile ensemble.

    Parameters
    ----------
    stack : vsoil.survey.gather.ShotGather
        Stack of the blows, flagged traces left out.
    quality : vsoil.survey.gather.QualityReport
        Trace checks of the full stack after the polarity correction (the traces left
        out, with their reasons).
    reversed_receivers : list of float
        Positions of the geophones found reversed (and nothing else) by the first check,
        whose polarity was corrected [m].
    image : vsoil.survey.masw.DispersionImage
        Phase-shift transform of the stack.
    picks : list
        Fundamental-mode picks (:class:`vsoil.survey.masw.DispersionPicks`) of each blow.
    curve : vsoil.survey.masw.DispersionCurve
        Mean and scatter of the picks over the blows.
    data : tuple of numpy.ndarray
        ``(f, c, sd)`` entering the inversion: the curve's points with at least one
        pick, sd floored at :data:`SD_FLOOR` c.
    pairs : list
        SASW results (:class:`vsoil.survey.sasw.PhaseVelocity`) of the stack's receiver pairs
        (the second method).
    result : vsoil.survey.inversion.InversionResult
        The profile ensemble.
    files : list of str
        The records read.
    ridges : vsoil.survey.masw.RidgePicks, optional
        Ridges (modes) of the stack's image, with the resolved wavelengths.
    modes : numpy.ndarray, optional
        Mode label of each point of ``data`` (0 the fundamental).
    """

    stack: object
    quality: object
    reversed_receivers: list
    image: object
    picks: list
    curve: object
    data: tuple
    pairs: list
    result: object
    files: list
    ridges: object = None
    modes: object = None


def survey_block(case):
    """Return the survey the case's profile ensemble comes from, or None.

    Parameters
    ----------
    case : mapping
        A resolved case (:func:`vsoil.study.site.resolve_case` keeps the survey of a
        ``soil.seismic_survey`` with an ``inversion`` block in ``derived.soil.survey``).

    Returns
    -------
    dict or None
        ``files`` (absolute paths), ``inversion`` options, ``poisson_ratio`` or ``c_p``,
        ``f_min``, ``f_max``; None for a case without one.
    """
    return case.get("derived", {}).get("soil", {}).get("survey")


def _sasw_pairs(stack, reference, band):
    """SASW phase velocities of the stack's receiver pairs, 2 pi count from the reference curve."""
    t, off = stack.t, stack.offsets
    noise = (float(t[0]), -0.5 * stack.dt) if stack.pretrigger.sum() >= gather.MIN_NOISE_SAMPLES else None
    out = []
    for i, j in combinations(range(len(off)), 2):
        try:
            pv = sasw.phase_velocity(t, stack.traces[i], stack.traces[j], float(off[i]), float(off[j]),
                                     noise_window=noise, reference=reference)
        except ValueError:
            continue  # a pair without an accepted bin: the multichannel curve stands alone there
        sel = pv.accepted & (pv.f >= band[0]) & (pv.f <= band[1])
        if sel.any():
            pv.accepted = sel  # the band of the survey only
            out.append(pv)
    return out


def survey_dispersion(blk):
    """Read a survey's records, check their traces and pick its multichannel dispersion curve.

    Parameters
    ----------
    blk : mapping
        The survey (:func:`survey_block`).

    Returns
    -------
    dict
        ``stack`` (checked, polarity corrected, flagged traces out), ``quality``,
        ``reversed_receivers`` [m], ``image``, ``picks`` (per blow), ``curve``, ``band``
        [Hz] and ``data`` = (f [Hz], c [m/s], sd [m/s]) for the inversion.

    Raises
    ------
    ValueError
        If the records yield no usable dispersion, or fewer points than the inversion's
        parameters.
    """
    blows = gather.common_sampling(read_survey(blk["files"], prefer=blk.get("geometry")))
    stack = gather.stack_by_source(blows)
    if len(stack) != 1:
        raise ValueError(f"the survey holds {len(stack)} source positions; one is supported")
    stack = stack[0]
    # a geophone wired the wrong way round carries the signal with its sign flipped: its
    # polarity is corrected (and reported) rather than the trace dropped, which would
    # double the spacing there; dead, clipped and noisy traces are left out
    first = gather.trace_quality(stack)
    flipped = [i for i in first.flagged("reversed") if all(fl.reason == "reversed" for fl in first.flags
                                                           if fl.index == i)]
    first_receivers = stack.receivers
    sign = np.ones(stack.n_receivers)
    sign[flipped] = -1.0
    blows = [b.with_traces(b.traces * sign[:, None]) for b in blows]
    stack = stack.with_traces(stack.traces * sign[:, None])
    quality = gather.require_usable_signal(stack)
    keep = quality.good
    stack = gather.good_traces(stack, quality)
    band = (float(blk["f_min"]), float(blk["f_max"]))
    image = masw.phase_shift_transform(stack.t, stack.traces, stack.offsets, f_band=band)
    try:
        ridges = masw.pick_ridges(image)
    except ValueError as exc:
        raise ValueError(f"no usable dispersion in [{band[0]:g}, {band[1]:g}] Hz: {exc}") from None
    blow_ridges = []
    for b in blows:
        try:
            blow_ridges.append(masw.pick_ridges(masw.phase_shift_transform(b.t, b.traces[keep], b.offsets[keep],
                                                                           f_band=band)))
        except ValueError:
            continue  # a blow without a usable ridge adds no scatter
    picks = [r.as_dispersion_picks() for r in blow_ridges] or [ridges.as_dispersion_picks()]
    curve = masw.dispersion_statistics(picks)
    f, c, sd, mode = ridges.inversion_data(sd_floor=SD_FLOOR)
    sd = np.fmax(sd, _blow_scatter(f, c, mode, blow_ridges))
    n_par = 2 * (1 if blk["inversion"].get("layer_count") == "data" else int(blk["inversion"]["n_layers"])) - 1
    if f.size <= n_par:
        raise ValueError(f"{f.size} dispersion points in [{band[0]:g}, {band[1]:g}] Hz cannot constrain the "
                         f"{n_par} parameters of {blk['inversion']['n_layers']} layers: widen f_min/f_max or "
                         "ask for fewer layers")
    return dict(stack=stack, quality=quality, reversed_receivers=[float(x) for x in first_receivers[flipped]],
                image=image, picks=picks, curve=curve, band=band, data=(f, c, sd), modes=mode, ridges=ridges)


def _blow_scatter(f, c, mode, blow_ridges):
    """Sample standard deviation over the blows of the pick nearest each point (same label, same bin) [m/s].

    0 where fewer than two blows have a pick there.
    """
    out = np.zeros(f.size)
    for i, (fi, ci, mi) in enumerate(zip(f, c, mode)):
        vals = []
        for rp in blow_ridges:
            near = [r.c[np.argmin(np.abs(r.f - fi))] for r in rp.ridges
                    if r.mode == mi and np.min(np.abs(r.f - fi)) < 1e-9 * max(fi, 1.0) + 1e-9]
            if near:
                vals.append(min(near, key=lambda v: abs(v - ci)))
        if len(vals) >= 2:
            out[i] = float(np.std(vals, ddof=1))
    return out


def ensemble_consumers(case):
    """Return the stages downstream of a survey case that draw their profiles from its ensemble.

    Parameters
    ----------
    case : mapping
        A resolved case.

    Returns
    -------
    list of str
        The stages (rule names, with what they draw): a machine case's ``machine_survey``
        bands and, with a ``passage`` block, the ``machine_passage`` rut band; another case's
        ``layered`` stage. Empty for a case without a survey to invert.
    """
    if survey_block(case) is None:
        return []
    if "machine" in case:
        out = ["machine_survey (bands of z_rms, a_w and PPV)"]
        if "passage" in case:
            out.append("machine_passage (the rut band)")
        return out
    return ["layered (bands of z_rms, a_w and PPV)"]


def check_ensemble(result, consumers, poor_fit="refuse"):
    """Refuse an inversion whose ensemble holds no model within its tolerance, when stages need it.

    Two ways to have none: no model's misfit is finite and within the acceptance level, or the
    best profile fails the chi-square fit test (``result.passed`` False: N m^2 above
    chi2_{N-p}(0.95), so no layered profile of the search explains the picks within their
    uncertainty; the bands would be the Birge-widened region around a wrong ground). The
    second is refused unless ``poor_fit`` is ``"widen"``.

    Parameters
    ----------
    result : vsoil.survey.inversion.InversionResult
        The inversion (``misfit`` of the models kept, ``acceptance`` level, ``passed``).
    consumers : sequence of str
        The stages that need the ensemble (:func:`ensemble_consumers`); none: nothing checked.
    poor_fit : {"refuse", "widen"}, optional
        ``soil.seismic_survey.inversion.poor_fit``.

    Raises
    ------
    ValueError
        Naming the best misfit, the tolerance (acceptance level, or the chi-square level), the
        models evaluated and the stages that would have drawn from the ensemble.
    """
    if not consumers:
        return
    misfit = np.asarray(result.misfit, float)
    level = float(result.acceptance)
    best = float(np.min(misfit)) if misfit.size else float("nan")
    if np.any(np.isfinite(misfit) & (misfit <= level)):
        if result.passed or poor_fit == "widen":
            return
        n, n_par = result.f.size, 2 * result.n_layers - 1
        raise ValueError(f"the survey's best profile fails the chi-square fit test: N m^2 = {n * best ** 2:.4g} > "
                         f"chi2_{n - n_par}(0.95) = {inversion.fit_test_level(n, n_par):.4g} ({n} picks, "
                         f"{n_par} parameters, best misfit {best:.4g}, Birge ratio {result.error_scale:.3g}): no "
                         f"{result.n_layers}-layer profile of the search explains the picks within their "
                         f"uncertainty, and {', '.join(consumers)} would draw profiles from it. Check the picks "
                         "(dispersion.png: a higher or leaky mode taken as the fundamental), try "
                         "inversion.velocity: free (a low-velocity layer) or layer_count: data, or set "
                         "inversion.poor_fit: widen to go on with the bands widened by the Birge ratio")
    raise ValueError(f"the survey's inversion accepted no model within its tolerance: best misfit {best:.4g} vs "
                     f"acceptance level {level:.4g} ({misfit.size} models kept of {result.n_evaluated} evaluated); "
                     f"{', '.join(consumers)} need(s) profiles drawn from the ensemble, so the survey stops here: "
                     "check the records and soil.seismic_survey (f_min, f_max, the inversion's c_s_bounds, "
                     "thickness_bounds, n_layers)")


def survey_stage(case, *, progress=None):
    """Run the survey of a case to its layered profile ensemble.

    Parameters
    ----------
    case : mapping
        A resolved case with ``derived.soil.survey`` (:func:`survey_block`).
    progress : callable, optional
        Called with a short text before each step (reading, dispersion, inversion).

    Returns
    -------
    SurveyStage
        Records, dispersion (both methods) and the profile ensemble.

    Raises
    ------
    ValueError
        If the case has no survey to invert, its records yield no usable dispersion, or its
        ensemble holds no model within tolerance while a downstream stage needs it
        (:func:`check_ensemble`).
    """
    blk = survey_block(case)
    if blk is None:
        raise ValueError("the case has no soil.seismic_survey with an inversion block")
    say = progress or (lambda text: None)
    say(f"reading {len(blk['files'])} record(s); multichannel dispersion (phase-shift transform)")
    d = survey_dispersion(blk)
    stack, curve, band, (f, c, sd), mode = d["stack"], d["curve"], d["band"], d["data"], d["modes"]
    say("SASW receiver pairs (second method)")
    pairs = _sasw_pairs(stack, (curve.f[np.isfinite(curve.c)], curve.c[np.isfinite(curve.c)]), band)
    opts = {k: blk["inversion"][k] for k in _INVERSION_KEYS if k in blk["inversion"]}
    for key in ("c_s_bounds", "thickness_bounds"):
        if key in opts:
            opts[key] = tuple(opts[key])
    elastic = {"poisson_ratio": blk["poisson_ratio"]} if "poisson_ratio" in blk else {"c_p": blk["c_p"]}
    if blk["inversion"].get("layer_count") == "data":
        opts["max_layers"], opts["n_layers"] = opts["n_layers"], "auto"
    say(f"inversion to {opts['n_layers']} layers ({f.size} dispersion points, mode labels "
        f"{sorted(set(mode.tolist()))})")
    rho = float(characterize_case(case).rho)  # eq (2), from the soil tests
    result = inversion.invert_dispersion(f, c, sd, mode=mode, density=rho, **elastic, **opts)
    check_ensemble(result, ensemble_consumers(case), blk["inversion"].get("poor_fit", "refuse"))
    return SurveyStage(stack=stack, quality=d["quality"], reversed_receivers=d["reversed_receivers"],
                       image=d["image"], picks=d["picks"], curve=curve, data=(f, c, sd), pairs=pairs, result=result,
                       files=[str(p) for p in blk["files"]], ridges=d["ridges"], modes=mode)
