"""Site inputs from raw measurements: wave speeds from a geophone survey, roughness from a profile.

A case may give its soil's ``c_p``/``c_s`` and its roughness ``c_sp``/``n`` as numbers,
or point to measurements instead:

- ``soil.seismic_survey: {file, poisson_ratio | c_p, f_min, f_max}`` — SASW phase
  velocity of the Rayleigh wave between the receivers of a geophone CSV
  (:func:`vsoil.survey.sasw.wave_speeds_from_survey`), giving c_R, c_S and c_P. ``file`` may
  instead name field records of one source position (SEG-2 ``.dat``/``.sg2``, SEG-Y
  ``.sgy``/``.segy``, Seismic Unix ``.su``; a list of them or a glob pattern, one file
  per blow, :func:`vsoil.io.survey.read_survey`): they are brought to one sampling rate
  and stacked (:func:`vsoil.survey.gather.stack_by_source`), their traces checked
  (:func:`vsoil.survey.gather.require_usable_signal`: a record without usable signal is
  refused), the flagged traces left out and listed in ``derived.soil.qc``, and the
  pre-trigger (``t < 0``) is the default noise window; with an ``inversion`` block
  (field records only) the survey is kept in ``derived.soil.survey`` for the layered
  profile ensemble of :mod:`vsoil.study.survey`;
- ``roughness.profile: {file, omega_min, omega_max}`` — a measured surface profile
  (distance, elevation CSV) turned into S_xx by Welch's method and fitted with
  C_sp Omega^-N (:mod:`vsoil.survey.profile`), with its ISO 8608 class.

:func:`resolve_case` replaces those blocks by the numbers they yield and records
where each number came from in ``derived.soil`` / ``derived.roughness``, so the rest
of the pipeline sees an ordinary case. File paths are relative to ``base``.
"""

from __future__ import annotations

import copy
import glob
from pathlib import Path

from ..io.readers import read_geophone_csv, read_profile_csv
from ..io.survey import SUFFIX_FORMATS, read_survey

# (vsoil.survey.gather, .profile and .sasw, which need SciPy's signal module, are imported by the
# functions that use them: the config validation of every snakemake run imports this module)


def survey_files(file, base):
    """The files a ``soil.seismic_survey.file`` entry names: one path, a list, or a glob pattern.

    Parameters
    ----------
    file : str or list of str
        The entry, relative to ``base``.
    base : str or path-like
        Directory against which the names are resolved.

    Returns
    -------
    list of pathlib.Path
        The files (a pattern expanded in sorted order; a pattern matching nothing gives
        an empty list).
    """
    base = Path(base)
    names = [file] if isinstance(file, str) else list(file)
    out = []
    for name in names:
        if glob.has_magic(name):
            out += sorted(Path(p) for p in glob.glob(str(base / name)))
        else:
            out.append(base / name)
    return out


def _survey_records(survey, base):
    """t, records, offsets and provenance from field records (SEG-2, SEG-Y, SU) of one source position."""
    from vsoil.survey import gather

    files = survey_files(survey["file"], base)
    stacks = gather.stack_by_source(read_survey(files, prefer=survey.get("geometry")))
    if len(stacks) > 1:
        raise ValueError(f"{survey['file']}: records of {len(stacks)} source positions "
                         f"({', '.join(f'{s.source:g} m' for s in stacks)}); the SASW estimate takes one "
                         "source position: name its blows only")
    stack = stacks[0]
    report = gather.require_usable_signal(stack)
    good = gather.good_traces(stack, report)
    kw = {}
    if "noise_window" not in survey and stack.pretrigger.sum() >= gather.MIN_NOISE_SAMPLES:
        kw["noise_window"] = (float(stack.t[0]), -0.5 * stack.dt)
    info = {"records": [f.name for f in files], "source_x": stack.source, "qc": [str(f) for f in report.flags],
            "qc_verdict": report.verdict}
    return good.t, good.traces, good.offsets, kw, info


def is_field_record(file):
    """Whether a ``soil.seismic_survey.file`` entry names field records rather than a geophone CSV.

    Parameters
    ----------
    file : str or list of str
        The entry.

    Returns
    -------
    bool
        True for a list, a glob pattern (the CSV is one file), or a name ending in a SEG-2,
        SEG-Y or SU suffix.
    """
    if not isinstance(file, str) or glob.has_magic(file):
        return True
    return Path(file).suffix.lower() in SUFFIX_FORMATS


def resolve_case(case, base):
    """Return a copy of a case with ``soil.seismic_survey`` and ``roughness.profile`` resolved.

    Parameters
    ----------
    case : mapping
        The case as read from the config.
    base : str or path-like
        Directory against which the data files are resolved.

    Returns
    -------
    dict
        The case with numbers in place of the measurement blocks, and their
        provenance in ``derived.soil`` / ``derived.roughness``.

    Raises
    ------
    ValueError
        Naming the file on malformed data (the caller adds the key).
    """
    case = copy.deepcopy(case)
    base = Path(base)
    survey = case["soil"].pop("seismic_survey", None)
    if survey is not None:
        records_info = None
        if is_field_record(survey["file"]):
            t, records, offsets, kw, records_info = _survey_records(survey, base)
        else:
            t, records, offsets = read_geophone_csv(base / survey["file"])
            kw = {}
        nyquist = 0.5 / float(t[1] - t[0])
        if survey["f_max"] > nyquist:
            raise ValueError(f"{survey['file']}: f_max = {survey['f_max']:g} Hz exceeds the Nyquist frequency "
                             f"{nyquist:g} Hz of the records (sampled every {float(t[1] - t[0]):g} s): no phase "
                             "velocity exists there; lower seismic_survey.f_max")
        kw.update({"poisson_ratio": survey["poisson_ratio"]} if "poisson_ratio" in survey else {"c_p": survey["c_p"]})
        if "noise_window" in survey:
            kw["noise_window"] = tuple(survey["noise_window"])
        from vsoil.survey import sasw

        speeds = sasw.wave_speeds_from_survey(t, records, offsets, band=(survey["f_min"], survey["f_max"]), **kw)
        case["soil"].update(c_p=round(float(speeds.c_p), 6), c_s=round(float(speeds.c_s), 6))
        case.setdefault("derived", {})["soil"] = {
            "source": f"SASW phase velocity, {survey['file']}",
            "c_r": float(speeds.c_r), "c_r_std": float(speeds.c_r_std),
            "c_s_std": float(speeds.c_s_std), "nu": float(speeds.nu), "nu_source": speeds.nu_source,
        }
        if records_info is not None:
            case["derived"]["soil"].update(records_info)
        if "inversion" in survey:
            if records_info is None:
                raise ValueError(f"{survey['file']}: the inversion to layers reads field records (SEG-2, "
                                 "SEG-Y, SU), not the geophone CSV")
            # the layered profile ensemble is a stage of its own (vsoil.study.survey): it needs the records
            case["derived"]["soil"]["survey"] = {
                "files": [str(p.resolve()) for p in survey_files(survey["file"], base)],
                "inversion": copy.deepcopy(survey["inversion"]), "f_min": survey["f_min"], "f_max": survey["f_max"],
                **({"geometry": survey["geometry"]} if "geometry" in survey else {}),
                **({"poisson_ratio": survey["poisson_ratio"]} if "poisson_ratio" in survey else {"c_p": survey["c_p"]})}
            # the dispersion curve decides whether the inversion can run: pick it now, before any job
            from .survey import survey_dispersion

            survey_dispersion(case["derived"]["soil"]["survey"])
    prof = case["roughness"].pop("profile", None)
    if prof is not None:
        from vsoil.survey import profile

        distance, elevation = read_profile_csv(base / prof["file"])
        omega, psd = profile.profile_psd(distance, elevation)
        dof = profile.welch_dof(distance.size)  # removes the ~4 % log-periodogram bias
        fit = profile.fit_power_law(omega, psd, (prof["omega_min"], prof["omega_max"]), dof=dof)
        iso = profile.iso8608_class(omega, psd, dof=dof)  # ISO's own band around n0
        case["roughness"].update(c_sp=float(fit.c_sp), n=float(fit.n))
        case.setdefault("derived", {})["roughness"] = {
            "source": f"Welch PSD of {prof['file']}", "c_sp_std": float(fit.c_sp_std),
            "n_std": float(fit.n_std), "iso8608_class": iso.road_class, "gd_n0": float(iso.gd_n0),
        }
    return case
