"""Many linear solves at once: eqs (10)-(33) of Hildebrand et al. (2008) over cases x frequency.

:func:`solve_many` is the batched form of :func:`vsoil.interaction.linear.solve`. Cases that
share a frequency grid (``frequency: {min, max, points}``) are stacked into
``(n_case, n_freq)`` arrays and every equation is evaluated on those arrays, in
chunks of cases that bound the working memory (no Python loop over frequency; the
only loops are over grid groups, chunks, the four vehicle models and the four
contact-filter readings).

The receptance (eqs 10-13) is the only expensive ingredient. It depends on the
soil only through (c_P, c_S, rho, r) and is computed **once per distinct soil and
grid**, either

``receptance="exact"``
    by :func:`vsoil.ground.halfspace.receptance` itself (the same call as
    :func:`vsoil.interaction.linear.solve`, so results agree to rounding), or
``receptance="table"``
    from an :class:`IntegralTable` of the dimensionless integral I(kappa, k_P r)
    (alpha = -A I, A = 2 c_P^2/(pi rho c_S^4 r), see
    :func:`vsoil.ground.halfspace.receptance_prefactor`), interpolated to a relative error
    <= ``table_rtol`` (default 1e-6) against the direct receptance (the table is
    :mod:`vsoil.study.receptance_table`, re-exported here); or
``receptance="auto"`` (default)
    "exact" while a grid group holds at most ``AUTO_TABLE_MIN_SOILS`` distinct
    soils, "table" above (the direct fast receptance costs ~25 ms per soil at
    2000 frequencies; a table ~25-100 such evaluations once, then ~1 ms per soil).

Memory: the result holds only the requested spectra (float64 or complex128,
``n_case x n_freq`` each); the working arrays of one chunk are bounded by
``chunk_bytes`` (default 64 MiB), so 1000 cases x 2000 frequencies with the
default spectra need ~0.2 GB in all.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from vsoil.ground import halfspace
from .._docstrings import expand_module
from vsoil.vehicle.roughness import CONTACT_FILTERS, contact_filter_fraction, log_bin_widths
from vsoil.vehicle.quarter_car import MODELS, vehicle_from_config
from .config import case_frequencies, validate_case
from .receptance_table import IntegralTable, integral_table
from .stages import characterize_case

__all__ = [
    "SPECTRA",
    "DEFAULT_SPECTRA",
    "AUTO_TABLE_MIN_SOILS",
    "BatchSolution",
    "FrequencyGroup",
    "IntegralTable",
    "integral_table",
    "solve_many",
]

#: Spectra :func:`solve_many` can return, name -> (unit, meaning). Amplitude names
#: are the fields of :class:`vsoil.interaction.linear.LinearSolution` (complex band amplitudes
#: or transfer functions); ``S_*`` are one-sided PSDs per Hz, |amplitude|^2/(2 Delta f)
#: (eq 23 inverted); ``T_*`` are moduli of displacement over roughness amplitude.
SPECTRA = {
    "S_YY": ("m^2/Hz", "roughness PSD seen by the vehicle, eq (22)"),
    "S_zz": ("m^2/Hz", "compaction PSD per passage, eqs (31)-(33)"),
    "S_FF": ("N^2/Hz", "contact force PSD, |F|^2/(2 df), eq (25b)"),
    "S_soil": ("m^2/Hz", "soil displacement PSD, |Y_soil|^2/(2 df), eq (26b)"),
    "S_veh": ("m^2/Hz", "tyre-base displacement PSD, |Y_veh|^2/(2 df), eq (27b)"),
    "S_unsprung": ("m^2/Hz", "unsprung-mass displacement PSD, eqs (28)-(30)"),
    "S_sprung": ("m^2/Hz", "sprung-mass displacement PSD, eqs (28)-(30)"),
    "S_c": ("m^2/Hz", "compaction-per-cycle PSD, |Y_c|^2/(2 df), eq (31)"),
    "T_soil": ("1", "|Y_soil/Y| = |K_sys/K_soil|, eq (26b)"),
    "T_veh": ("1", "|Y_veh/Y| = |K_sys/K_veh|, eq (27b)"),
    "T_unsprung": ("1", "|Y_unsprung/Y|, eqs (28)-(30)"),
    "T_sprung": ("1", "|Y_sprung/Y|, eqs (28)-(30)"),
    "T_sprung_rigid": ("1", "|Y_sprung/Y| on rigid ground"),
    "Y": ("m", "roughness band amplitude, eq (23)"),
    "alpha": ("m/N", "half-space receptance, eqs (10)-(13)"),
    "K_soil": ("N/m", "soil dynamic stiffness, eq (14)"),
    "K_veh": ("N/m", "vehicle dynamic stiffness, eqs (15)-(19)"),
    "K_sys": ("N/m", "series system stiffness, eq (24)"),
    "F": ("N", "contact force amplitude, eq (25b)"),
    "Y_soil": ("m", "soil displacement amplitude, eq (26b)"),
    "Y_veh": ("m", "tyre-base displacement amplitude, eq (27b)"),
    "Y_unsprung": ("m", "unsprung-mass amplitude, eqs (28)-(30)"),
    "Y_sprung": ("m", "sprung-mass amplitude, eqs (28)-(30)"),
    "Y_unsprung_rigid": ("m", "unsprung-mass amplitude on rigid ground"),
    "Y_sprung_rigid": ("m", "sprung-mass amplitude on rigid ground"),
    "Y_c": ("m", "compaction per cycle, eq (31)"),
    "z": ("m", "compaction per passage, eqs (32)-(33)"),
}

#: Spectra returned when ``spectra`` is not given (all float64).
DEFAULT_SPECTRA = ("S_YY", "S_zz", "S_FF", "S_soil", "T_soil", "T_unsprung", "T_sprung")

#: ``receptance="auto"`` switches to the interpolation table above this many
#: distinct soils (c_P, c_S, rho, r) in one grid group.
AUTO_TABLE_MIN_SOILS = 128

_CHUNK_BYTES = 64 * 2**20
_BYTES_PER_POINT = 16 * 24  # ~24 complex working arrays per (case, frequency)


# ---------------------------------------------------------------------------
# result containers
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class FrequencyGroup:
    """Cases of a batch that share one frequency grid.

    Parameters
    ----------
    frequency : numpy.ndarray
        Frequency grid, shape (n_freq,) [Hz].
    delta_f : numpy.ndarray
        Band widths of eq (23), shape (n_freq,) [Hz].
    cases : numpy.ndarray of int
        Positions of the group's cases in the batch, shape (n,).
    spectra : dict
        Name -> (n, n_freq) array, units in :data:`SPECTRA`.
    receptance : str
        ``"exact"`` or ``"table"``, how alpha was obtained.
    n_soils : int
        Number of distinct (c_P, c_S, rho, r) in the group.
    """

    frequency: np.ndarray
    delta_f: np.ndarray
    cases: np.ndarray
    spectra: dict
    receptance: str
    n_soils: int


@dataclass(frozen=True)
class BatchSolution:
    """Structure of arrays returned by :func:`solve_many`.

    Parameters
    ----------
    labels : tuple
        Labels (str), one per case, in input order.
    z_rms_df : numpy.ndarray
        RMS compaction per passage over the sinkage band, per-Hz convention
        (eq 33; as :class:`vsoil.interaction.linear.LinearSolution`), shape (n_case,) [m].
    z_rms_domega : numpy.ndarray
        The same in the literal per-rad/s convention, shape (n_case,) [m].
    compaction_ratio : numpy.ndarray
        Ratio eps_c/eps_e (eq 31b), shape (n_case,) [-].
    groups : tuple
        :class:`FrequencyGroup` of each frequency grid.
    group_of : numpy.ndarray of int
        Group of each case, shape (n_case,).
    row_of : numpy.ndarray of int
        Row of each case in its group, shape (n_case,).
    table_error : float or None, optional
        Error estimate of the interpolation table if one was used [-].
    _index : dict, optional
        Label -> position lookup, built by :func:`solve_many`.
    """

    labels: tuple
    z_rms_df: np.ndarray
    z_rms_domega: np.ndarray
    compaction_ratio: np.ndarray
    groups: tuple
    group_of: np.ndarray
    row_of: np.ndarray
    table_error: float | None = None
    _index: dict = field(default=None, repr=False, compare=False)

    def __len__(self):
        return len(self.labels)

    def _position(self, case):
        if isinstance(case, str):
            index = self._index if self._index is not None else {k: i for i, k in enumerate(self.labels)}
            if case not in index:
                raise KeyError(f"no case labelled {case!r}")
            return index[case]
        return int(case)

    def frequency(self, case):
        """Return the frequency grid of one case.

        Parameters
        ----------
        case : int or str
            Position or label of the case.

        Returns
        -------
        numpy.ndarray
            Frequencies [Hz].
        """
        return self.groups[self.group_of[self._position(case)]].frequency

    def spectrum(self, name, case):
        """Return one spectrum of one case.

        Parameters
        ----------
        name : str
            Spectrum name from :data:`SPECTRA`.
        case : int or str
            Position or label of the case.

        Returns
        -------
        numpy.ndarray
            The spectrum, shape (n_freq,), units in :data:`SPECTRA`.

        Raises
        ------
        KeyError
            If the spectrum was not requested or the label is unknown.
        """
        i = self._position(case)
        group = self.groups[self.group_of[i]]
        if name not in group.spectra:
            raise KeyError(f"spectrum {name!r} was not requested; have {sorted(group.spectra)}")
        return group.spectra[name][self.row_of[i]]

    def stacked(self, name):
        """Return one spectrum of all cases when they share one grid.

        Parameters
        ----------
        name : str
            Spectrum name from :data:`SPECTRA`.

        Returns
        -------
        numpy.ndarray
            Shape (n_case, n_freq), units in :data:`SPECTRA`.

        Raises
        ------
        ValueError
            If the cases use several frequency grids.
        """
        if len(self.groups) != 1:
            raise ValueError(f"the cases use {len(self.groups)} frequency grids; use .groups")
        return self.groups[0].spectra[name]


# ---------------------------------------------------------------------------
# the batched solve
# ---------------------------------------------------------------------------


@dataclass
class _Prepared:
    label: str
    case: dict
    soil: object
    vehicle: object
    grid: tuple
    soil_key: tuple


def _prepare(cases, labels, validate):
    if isinstance(cases, Mapping):
        items = list(cases.items())
        if labels is not None:
            raise ValueError("labels must not be given with a mapping of cases")
    else:
        if isinstance(cases, (str, bytes)) or not hasattr(cases, "__iter__"):
            raise ValueError(f"cases must be a sequence or mapping of case dicts, got {type(cases).__name__}")
        cases = list(cases)
        if labels is None:
            labels = [f"case{i}" for i in range(len(cases))]
        labels = [str(v) for v in labels]
        if len(labels) != len(cases):
            raise ValueError(f"{len(labels)} labels for {len(cases)} cases")
        items = list(zip(labels, cases))
    if not items:
        raise ValueError("solve_many needs at least one case")
    if len({k for k, _ in items}) != len(items):
        raise ValueError("case labels must be unique")
    soils = {}
    out = []
    for label, case in items:
        if validate:
            case = validate_case(case, where=str(label))
        skey = tuple(sorted(case["soil"].items()))
        if skey not in soils:
            soils[skey] = characterize_case(case)
        soil = soils[skey]
        fr = case["frequency"]
        grid = (float(fr["min"]), float(fr["max"]), int(fr["points"]))
        rkey = (float(soil.c_p), float(soil.c_s), float(soil.rho), float(case["contact_radius"]))
        out.append(_Prepared(str(label), case, soil, vehicle_from_config(case["vehicle"]), grid, rkey))
    return out


def _group_receptance(f, soil_keys, mode, table_rtol, receptance_method):
    """alpha for each distinct soil of a group, (n_soil, n_freq), and the mode used."""
    n_u = len(soil_keys)
    if mode == "auto":
        mode = "auto_table" if n_u > AUTO_TABLE_MIN_SOILS else "exact"  # exact if the table fails
    alpha = np.empty((n_u, f.size), complex)
    table = None
    if mode in ("table", "auto_table"):
        kap = [k[0] / k[1] for k in soil_keys]
        xs = [2.0 * np.pi * k[3] / k[0] for k in soil_keys]
        try:
            table = integral_table((min(kap), max(kap)), (min(xs) * f[0], max(xs) * f[-1]),
                                   rtol=table_rtol)
        except RuntimeError:
            if mode == "table":
                raise
    if table is not None:
        for j, (c_p, c_s, rho, r) in enumerate(soil_keys):
            alpha[j] = table.receptance(f, c_p=c_p, c_s=c_s, rho=rho, radius=r)
        return alpha, "table", table.error_estimate
    for j, (c_p, c_s, rho, r) in enumerate(soil_keys):
        alpha[j] = halfspace.receptance(f, c_p=c_p, c_s=c_s, rho=rho, radius=r, method=receptance_method)
    return alpha, "exact", None


def _col(values):
    return np.asarray(values, float)[:, None]


def _roughness_psd(f, prep):
    """S_YY (n, n_freq) [m^2/Hz], eqs (22), (34), (35), as vsoil.vehicle.roughness.temporal_psd."""
    V = _col([p.case["speed"] for p in prep])
    r = _col([p.case["contact_radius"] for p in prep])
    rough = [p.case["roughness"] for p in prep]
    c_sp = _col([q["c_sp"] for q in rough])
    n = _col([q["n"] for q in rough])
    n_f = _col([q.get("n_filtered", 5.0) for q in rough])
    kind = np.array([q.get("contact_filter", "a") for q in rough])
    f_crit = V / (2.0 * r)
    b = np.broadcast_to(n, (len(prep), f.size)).copy()
    for filt in CONTACT_FILTERS[1:]:
        rows = np.nonzero(kind == filt)[0]
        if rows.size == 0:
            continue
        fc = f_crit[rows]
        frac = contact_filter_fraction(f, fc, filt)
        b[rows] = np.where(f < fc, n[rows], n[rows] + frac * (n_f[rows] - n[rows]))
    bad = set(kind.tolist()) - set(CONTACT_FILTERS)
    if bad:
        raise ValueError(f"contact_filter must be one of {CONTACT_FILTERS}, got {sorted(bad)}")
    return c_sp * (f / V) ** (-b) / V


def _vehicle_transfer(omega, vehicles):
    """K_veh and the body transfer functions of each case, eqs (15)-(21), (28)-(30).

    Returns ``(K_veh, T_U, T_S)``, each (n, n_freq) complex: K_veh [N/m] at the
    tyre base, and Y_U = T_U Y_veh, Y_S = T_S Y_veh [-] (the body responses of
    :meth:`vsoil.vehicle.quarter_car.Vehicle.body_responses`, which are linear in Y_veh).
    """
    shape = (len(vehicles), omega.size)
    K = np.empty(shape, complex)
    T_U, T_S = np.empty(shape, complex), np.empty(shape, complex)
    models = np.array([v.model for v in vehicles])
    w2 = omega**2
    for model in MODELS:
        rows = np.nonzero(models == model)[0]
        if rows.size == 0:
            continue
        vs = [vehicles[i] for i in rows]
        M = _col([v.mass for v in vs])
        if model in ("rigid_wheel", "unsuspended_rigid"):  # eqs (15)-(16), (28)
            K[rows] = -M * w2 + 0j
            T_U[rows], T_S[rows] = 1.0, 1.0
            continue
        kt, et = _col([v.tire_stiffness for v in vs]), _col([v.tire_loss_factor for v in vs])
        k_star = kt * (1.0 + 1j * et)
        if model == "unsuspended_tire":  # eqs (17)-(18), (29)
            K[rows] = k_star * w2 / (w2 - kt / M * (1.0 + 1j * et))
            T_U[rows] = 1.0
            T_S[rows] = k_star / (k_star - M * w2)
            continue
        # quarter car, eqs (19)-(21), (30), in the series form of vsoil.vehicle.quarter_car
        Ms = _col([v.sprung_mass for v in vs])
        C = _col([v.suspension_damping for v in vs])
        ks = _col([v.suspension_stiffness for v in vs]) + 1j * omega * C
        above = -M * w2 - Ms * w2 * ks / (ks - Ms * w2)
        Kq = k_star * above / (k_star + above)
        K[rows] = Kq
        tu = 1.0 - Kq / k_star
        T_U[rows] = tu
        T_S[rows] = tu * ks / (ks - Ms * w2)
    return K, T_U, T_S


def _band_mean_square_rows(f, psd, lo, hi):
    """Row-wise :func:`vsoil.interaction.linear.band_mean_square`: trapezoid over (lo, hi) [unit^2].

    The grid points strictly inside each row's band plus the two band edges, whose
    PSD values are interpolated log-log, exactly as the per-case function.
    """
    m, n = psd.shape
    logf = np.log(f)
    with np.errstate(divide="ignore"):
        log_psd = np.log(np.maximum(psd, np.finfo(float).tiny))
    rows = np.arange(m)

    def edge(e):
        j = np.clip(np.searchsorted(logf, e, side="right") - 1, 0, n - 2)
        t = np.clip((e - logf[j]) / (logf[j + 1] - logf[j]), 0.0, 1.0)
        a, b = log_psd[rows, j], log_psd[rows, j + 1]
        return np.exp(a + t * (b - a))

    p_lo, p_hi = edge(np.log(lo)), edge(np.log(hi))
    i0 = np.searchsorted(f, lo, side="right")  # first point > lo
    i1 = np.searchsorted(f, hi, side="left") - 1  # last point < hi
    seg = np.diff(f) * (psd[:, 1:] + psd[:, :-1]) / 2.0  # (m, n-1)
    k = np.arange(n - 1)
    seg_in = (k >= i0[:, None]) & (k < i1[:, None])
    middle = np.where(seg_in, seg, 0.0).sum(axis=1)
    some = i0 <= i1
    i0c, i1c = np.minimum(i0, n - 1), np.clip(i1, 0, n - 1)
    first = (f[i0c] - lo) * (p_lo + psd[rows, i0c]) / 2.0
    last = (hi - f[i1c]) * (psd[rows, i1c] + p_hi) / 2.0
    return np.where(some, first + middle + last, (hi - lo) * (p_lo + p_hi) / 2.0)


def _solve_chunk(f, delta_f, prep, alpha, names):
    """All eqs (22)-(33) for one chunk of cases sharing ``f``; returns (spectra, ms, ratio)."""
    omega = 2.0 * np.pi * f
    S_YY = _roughness_psd(f, prep)
    Y = np.sqrt(2.0 * delta_f * S_YY)  # eq (23)
    eta = _col([float(p.soil.eta) for p in prep])
    K_soil = (1.0 + 1j * eta) / alpha  # eq (14)
    passive = np.array([p.case["soil"].get("loss_factor_form", "paper") == "passive" for p in prep])
    if passive.any():  # eq (14) with the sign of the reactance (vsoil.ground.halfspace.soil_stiffness)
        K_soil[passive] = halfspace.soil_stiffness(alpha[passive], eta[passive], form="passive")
    if not np.all(np.isfinite(K_soil)):
        raise ValueError("non-finite soil stiffness (receptance zero or non-finite)")
    K_veh, T_U, T_S = _vehicle_transfer(omega, [p.vehicle for p in prep])
    with np.errstate(invalid="ignore", divide="ignore"):
        K_sys = 1.0 / (1.0 / K_soil + 1.0 / K_veh)  # eq (24)
    F = K_sys * Y  # eq (25b)
    Y_soil, Y_veh = F / K_soil, F / K_veh  # eqs (26b), (27b)
    Y_U, Y_S = Y_veh * T_U, Y_veh * T_S  # eqs (28)-(30)
    Y_Ur, Y_Sr = Y * T_U, Y * T_S  # the same on rigid ground (Y_veh = Y)
    ratio = np.array([float(p.soil.eps_c) / float(p.soil.eps_e) for p in prep])  # eq (31b)
    r = _col([p.case["contact_radius"] for p in prep])
    V = _col([p.case["speed"] for p in prep])
    cycles = f * 2.0 * r / V  # eq (32)
    Y_c = ratio[:, None] * Y_soil  # eq (31)
    S_zz = (ratio[:, None] * cycles) ** 2 * (np.abs(K_sys / K_soil) ** 2 * S_YY)  # eq (33)
    lo = np.array([float(p.case["sinkage_band"][0]) for p in prep])
    hi = np.array([float(p.case["sinkage_band"][1]) for p in prep])
    ms = _band_mean_square_rows(f, S_zz, lo, hi)
    amp = dict(Y=Y, alpha=alpha, K_soil=K_soil, K_veh=K_veh, K_sys=K_sys, F=F, Y_soil=Y_soil,
               Y_veh=Y_veh, Y_unsprung=Y_U, Y_sprung=Y_S, Y_unsprung_rigid=Y_Ur,
               Y_sprung_rigid=Y_Sr, Y_c=Y_c)
    two_df = 2.0 * delta_f
    out = {}
    for name in names:
        if name == "S_YY":
            out[name] = S_YY
        elif name == "S_zz":
            out[name] = S_zz
        elif name == "z":
            out[name] = Y_c * cycles
        elif name in amp:
            out[name] = amp[name]
        elif name.startswith("S_"):
            src = {"FF": F, "soil": Y_soil, "veh": Y_veh, "unsprung": Y_U, "sprung": Y_S,
                   "c": Y_c}[name[2:]]
            out[name] = np.abs(src) ** 2 / two_df
        else:  # T_*
            src = {"soil": Y_soil, "veh": Y_veh, "unsprung": Y_U, "sprung": Y_S,
                   "sprung_rigid": Y_Sr}[name[2:]]
            out[name] = np.abs(src / Y)
    return out, ms, ratio


def solve_many(cases, *, labels=None, spectra=DEFAULT_SPECTRA, receptance="auto",
               table_rtol=1e-6, receptance_method="fast", chunk_size=None,
               chunk_bytes=_CHUNK_BYTES, validate=True):
    """Solve the linear model, eqs (10)-(33), for many cases at once, vectorised over cases and frequency.

    Parameters
    ----------
    cases : sequence of mapping, or mapping
        Case mappings, or a mapping label -> case: entries with the structure of
        ``cases:`` in the config (see config/README.md). Each is checked with
        :func:`vsoil.study.config.validate_case` unless ``validate=False``.
    labels : sequence of str, optional
        Labels of a sequence of cases (default ``case0, case1, ...``).
    spectra : sequence of str, optional
        Names from :data:`SPECTRA` to return per case (default
        :data:`DEFAULT_SPECTRA`). Each costs 8 (real) or 16 (complex) bytes per
        case and frequency.
    receptance : {"auto", "exact", "table"}, optional
        How the half-space receptance alpha (eqs 10-13) is obtained; see the
        module docstring. "exact" agrees with :func:`vsoil.interaction.linear.solve_validated`
        to rounding (~1e-15); "table" to ``table_rtol``.
    table_rtol : float, optional
        Relative error target of the interpolation table [-] (default 1e-6).
    receptance_method : {"fast", "contour"}, optional
        Method of :func:`vsoil.ground.halfspace.receptance` on the exact path.
    chunk_size : int, optional
        Cases solved together; default from ``chunk_bytes``.
    chunk_bytes : int, optional
        Working memory of one chunk in bytes (default 64 MiB).
    validate : bool, optional
        Run :func:`vsoil.study.config.validate_case` on every case (default). Pass
        ``False`` only for cases that already went through it.

    Returns
    -------
    BatchSolution
        The values z_rms_df, z_rms_domega [m] and compaction_ratio per case (input order),
        and per grid group the requested spectra as (n_case_in_group, n_freq)
        arrays.

    Raises
    ------
    ValueError
        Empty ``cases``; an invalid case (:class:`vsoil.config.ConfigError`, naming
        the case label and key); unknown spectrum or receptance mode; duplicate
        labels.
    """
    names = tuple(spectra)
    unknown = [s for s in names if s not in SPECTRA]
    if unknown:
        raise ValueError(f"unknown spectra {unknown}; choose from {sorted(SPECTRA)}")
    if receptance not in ("auto", "exact", "table"):
        raise ValueError(f"receptance must be 'auto', 'exact' or 'table', got {receptance!r}")
    prep = _prepare(cases, labels, validate)
    n_case = len(prep)
    grids = {}
    for i, p in enumerate(prep):
        grids.setdefault(p.grid, []).append(i)
    z2 = np.empty(n_case)
    ratio = np.empty(n_case)
    group_of = np.empty(n_case, int)
    row_of = np.empty(n_case, int)
    groups = []
    table_error = None
    for g, (grid, members) in enumerate(grids.items()):
        f = case_frequencies(prep[members[0]].case)
        delta_f = log_bin_widths(f)
        soil_index = {}
        for i in members:
            soil_index.setdefault(prep[i].soil_key, len(soil_index))
        alpha_u, mode, err = _group_receptance(f, list(soil_index), receptance, table_rtol,
                                               receptance_method)
        if err is not None:
            table_error = err if table_error is None else max(table_error, err)
        step = chunk_size or max(1, int(chunk_bytes // (_BYTES_PER_POINT * f.size)))
        out = {}
        for name in names:
            dtype = float if name.startswith(("S_", "T_")) else complex
            out[name] = np.empty((len(members), f.size), dtype)
        for c0 in range(0, len(members), step):
            idx = members[c0:c0 + step]
            chunk = [prep[i] for i in idx]
            alpha = alpha_u[[soil_index[p.soil_key] for p in chunk]]
            res, ms, rat = _solve_chunk(f, delta_f, chunk, alpha, names)
            for name in names:
                out[name][c0:c0 + len(idx)] = res[name]
            z2[idx], ratio[idx] = ms, rat
        group_of[members] = g
        row_of[members] = np.arange(len(members))
        groups.append(FrequencyGroup(f, delta_f, np.asarray(members), out, mode, len(soil_index)))
    labels_out = tuple(p.label for p in prep)
    return BatchSolution(
        labels=labels_out, z_rms_df=np.sqrt(z2), z_rms_domega=np.sqrt(2.0 * np.pi * z2),
        compaction_ratio=ratio, groups=tuple(groups), group_of=group_of, row_of=row_of,
        table_error=table_error, _index={k: i for i, k in enumerate(labels_out)},
    )


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())
