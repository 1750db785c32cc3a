"""Datasets of the ground profile: the seismic survey (records, dispersion, inverted ensemble) and the layered stage."""

from __future__ import annotations

import os

import numpy as np
import xarray as xr

from vsoil.io.datasets.attributes import _base_attrs


def survey_dataset(stage, case):
    """Pack a survey stage (records -> dispersion -> layered profile ensemble) into an ``xarray.Dataset``.

    Coordinates ``frequency`` [Hz] and ``phase_velocity`` [m/s] of the phase-shift image of
    the stack; ``curve_frequency`` [Hz] of the multichannel curve (mean, sd and count over
    the blows); ``data_frequency`` [Hz] of the points inverted; ``model`` and ``layer`` of
    the accepted profiles (``thickness``, ``c_s``, ``c_p`` [m, m/s], ``misfit`` [1]);
    ``depth`` [m] and ``percentile`` [%] of the c_S bands; the SASW pair estimates (the
    second method) flattened on ``sasw_point``; the resolved depths and the trace checks.

    Parameters
    ----------
    stage : vsoil.study.survey.SurveyStage
        Result of :func:`vsoil.study.survey.survey_stage`.
    case : mapping
        Validated case, recorded in the attributes.

    Returns
    -------
    xarray.Dataset
        The dispersion image, both methods' curves and the profile ensemble.
    """
    import json

    res, img, cur = stage.result, stage.image, stage.curve
    f, c, sd = stage.data
    coords = {
        "frequency": ("frequency", img.f, {"units": "Hz", "long_name": "frequency of the dispersion image"}),
        "phase_velocity": ("phase_velocity", img.c, {"units": "m s-1", "long_name": "trial Rayleigh phase velocity"}),
        "curve_frequency": ("curve_frequency", cur.f, {"units": "Hz", "long_name": "frequency of the multichannel picks"}),
        "data_frequency": ("data_frequency", f, {"units": "Hz", "long_name": "frequency of the points inverted"}),
        "model": ("model", np.arange(res.c_s.shape[0]), {"units": "1", "long_name": "accepted profile, by increasing misfit"}),
        "layer": ("layer", np.arange(1, res.c_s.shape[1] + 1), {"units": "1", "long_name": "layer from the surface; the last is the half-space"}),
        "depth": ("depth", res.depth, {"units": "m", "positive": "down", "long_name": "depth below the surface"}),
        "percentile": ("percentile", np.asarray(res.percentiles, float), {"units": "1", "long_name": "percentile of the band [%]"}),
    }
    sasw_f = np.concatenate([p.f[p.accepted] for p in stage.pairs]) if stage.pairs else np.zeros(0)
    sasw_c = np.concatenate([p.c[p.accepted] for p in stage.pairs]) if stage.pairs else np.zeros(0)
    sasw_dx = (np.concatenate([np.full(int(p.accepted.sum()), p.x2 - p.x1) for p in stage.pairs])
               if stage.pairs else np.zeros(0))
    data = {
        "dispersion_energy": (("frequency", "phase_velocity"), img.normalized(), {
            "units": "1", "long_name": "phase-shift transform energy of the stack, normalized at each frequency "
                                       "(Park, Miller & Xia 1998)"}),
        "curve_c": (("curve_frequency",), cur.c, {"units": "m s-1", "long_name": "mean fundamental-mode pick over the blows (NaN: no pick)"}),
        "curve_sd": (("curve_frequency",), cur.sd, {"units": "m s-1", "long_name": "sample standard deviation of the picks over the blows (NaN: fewer than two)"}),
        "curve_count": (("curve_frequency",), cur.count.astype(np.int32), {"units": "1", "long_name": "blows with an accepted pick"}),
        "data_c": (("data_frequency",), c, {"units": "m s-1", "long_name": "phase velocity inverted"}),
        "data_sd": (("data_frequency",), sd, {"units": "m s-1", "long_name": "its standard deviation, floored at SD_FLOOR c"}),
        "best_c": (("data_frequency",), res.c_best, {"units": "m s-1", "long_name": "phase velocity of the best profile"}),
        "thickness": (("model", "layer"), res.thickness, {"units": "m", "long_name": "layer thickness (0: the half-space)"}),
        "c_s": (("model", "layer"), res.c_s, {"units": "m s-1", "long_name": "S-wave speed of the layer"}),
        "c_p": (("model", "layer"), res.c_p, {"units": "m s-1", "long_name": "P-wave speed of the layer"}),
        "misfit": (("model",), res.misfit, {"units": "1", "long_name": "rms of (c_model - c_obs)/sd (Wathelet et al. 2004)"}),
        "c_s_band": (("percentile", "depth"), res.c_s_band, {"units": "m s-1", "long_name": "percentiles of c_S over the acceptable profiles"}),
        "rho": (("layer",), np.broadcast_to(np.asarray(res.rho, float), res.c_s.shape[1:]).copy(),
                {"units": "kg m-3", "long_name": "density of the layer (soil tests, eq 2)"}),
        "sasw_frequency": (("sasw_point",), sasw_f, {"units": "Hz", "long_name": "frequency of an accepted SASW bin"}),
        "sasw_c": (("sasw_point",), sasw_c, {"units": "m s-1", "long_name": "SASW phase velocity of the bin (receiver pairs, 2 pi count from the multichannel curve)"}),
        "sasw_spacing": (("sasw_point",), sasw_dx, {"units": "m", "long_name": "receiver spacing of the bin's pair"}),
    }
    for name, value, long_name in (
        ("acceptance", res.acceptance, "misfit level below which a profile is accepted"),
        ("best_misfit", res.best_misfit, "misfit of the best profile"),
        ("error_scale", res.error_scale, "Birge ratio by which the picks' sd are scaled for the acceptance "
                                         "(1: the best profile fits within the picks' noise)"),
    ):
        data[name] = ((), float(value), {"units": "1", "long_name": long_name})
    for name, value, long_name in (
        ("resolved_depth", res.resolved_depth, "depth of investigation, lambda_max / 2"),
        ("resolved_depth_conservative", res.resolved_depth_conservative, "depth of investigation, lambda_max / 3"),
        ("lambda_min", res.lambda_min, "shortest wavelength of the data"),
        ("lambda_max", res.lambda_max, "longest wavelength of the data"),
    ):
        data[name] = ((), float(value), {"units": "m", "long_name": long_name})
    attrs = _base_attrs(case, "survey")
    attrs.update(records=json.dumps([os.path.basename(str(p)) for p in stage.files]),
                 source_x=float(stage.stack.source), n_blows=len(stage.picks),
                 receivers_used=json.dumps([float(x) for x in stage.stack.receivers]),
                 trace_checks=json.dumps([str(fl) for fl in stage.quality.flags]),
                 polarity_corrected_at_m=json.dumps([float(x) for x in stage.reversed_receivers]),
                 trace_verdict=str(stage.quality.verdict), velocity_prior=str(res.velocity),
                 inversion_seed=int(res.seed), n_evaluated=int(res.n_evaluated), mode=int(res.mode))
    return xr.Dataset(data, coords=coords, attrs=attrs)


def layered_dataset(stage, case):
    """Pack a layered stage (a case on each of its layered profiles) into an ``xarray.Dataset``.

    Coordinates ``profile``, ``layer``, ``distance`` [m] and ``percentile`` [%]; per profile
    ``z_rms`` [m], ``a_w`` [m s-2], ``F_rms`` [N], ``ppv`` over ``distance`` [m s-1] (and
    ``z_rms_nonlinear`` [m] for a case with rheology, ``passage_<name>`` for a case with a
    passage), the
    profile's ``thickness``, ``c_p``, ``c_s``, ``rho``; the 5 / 50 / 95 % bands
    ``<name>_band`` over the profiles.

    Parameters
    ----------
    stage : vsoil.study.layered.LayeredStage
        Result of :func:`vsoil.study.layered.layered_stage`.
    case : mapping
        Validated case, recorded in the attributes.

    Returns
    -------
    xarray.Dataset
        The per-profile results and their bands.
    """
    n_lay = max(len(p.c_s) for p in stage.profiles)

    def per_layer(values, pad):
        return np.array([list(v) + [pad] * (n_lay - len(v)) for v in values], float)

    coords = {
        "profile": ("profile", np.arange(len(stage.profiles)), {"units": "1", "long_name": "layered profile"}),
        "layer": ("layer", np.arange(1, n_lay + 1), {"units": "1", "long_name": "layer from the surface; the last is the half-space"}),
        "distance": ("distance", stage.distances, {"units": "m", "long_name": "distance of the receivers from the path"}),
        "percentile": ("percentile", np.asarray(stage.percentiles, float), {"units": "1", "long_name": "percentile of the band [%]"}),
    }
    data = {
        "thickness": (("profile", "layer"), per_layer([list(p.thickness) + [0.0] for p in stage.profiles], 0.0),
                      {"units": "m", "long_name": "layer thickness (0: the half-space)"}),
        "c_p": (("profile", "layer"), per_layer([p.c_p for p in stage.profiles], 0.0), {"units": "m s-1", "long_name": "P-wave speed of the layer"}),
        "c_s": (("profile", "layer"), per_layer([p.c_s for p in stage.profiles], 0.0), {"units": "m s-1", "long_name": "S-wave speed of the layer"}),
        "rho": (("profile", "layer"), per_layer([p.rho for p in stage.profiles], 0.0), {"units": "kg m-3", "long_name": "density of the layer"}),
    }
    for name, values, dims, units, long_name in (
        ("z_rms", stage.z_rms, ("profile",), "m", "rms dynamic sinkage on the layered ground (eq 33, the case's convention)"),
        ("a_w", stage.a_w, ("profile",), "m s-2", "ISO 2631-1 Wk-weighted rms acceleration of the sprung mass"),
        ("F_rms", stage.F_rms, ("profile",), "N", "rms dynamic contact force over the solved band"),
        ("ppv", stage.ppv, ("profile", "distance"), "m s-1", "wayside peak particle velocity, worst over a +-30 m passage"),
    ) + ((("z_rms_nonlinear", stage.z_rms_nonlinear, ("profile",), "m",
           "rms sinkage of the non-linear solve on the layered ground (eq 33, the case's convention)"),)
         if len(stage.z_rms_nonlinear) else ()) + tuple(
        (f"passage_{key}", stage.passage[key], ("profile",), units, f"time-domain passage on the layered ground: {text}")
        for key, units, text in (("rut_mean", "m", "mean rut depth"), ("rut_max", "m", "largest rut depth"),
                                 ("F_rms", "N", "rms dynamic contact force"),
                                 ("a_w", "m s-2", "ISO 2631-1 a_w of the sprung mass"),
                                 ("liftoff_fraction", "1", "fraction of the time lifted off"))
        if key in stage.passage):
        data[name] = (dims, np.asarray(values, float), {"units": units, "long_name": long_name})
        data[f"{name}_band"] = (("percentile",) + dims[1:], stage.band(values),
                                {"units": units, "long_name": f"{long_name}: percentiles over the profiles"})
    attrs = _base_attrs(case, "layered ground")
    attrs.update(profile_source=stage.source, n_profiles=len(stage.profiles))
    return xr.Dataset(data, coords=coords, attrs=attrs)
