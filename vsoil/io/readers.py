"""Readers of field and laboratory files: geophone records, surface profiles, oedometer curves.

Each reader returns plain numpy arrays for the physics modules and raises
``ValueError`` naming the file (and the line or column where it can) on malformed
input. Formats:

- geophone records (:func:`read_geophone_csv`): ``time_s,offset_<x>m,...``;
- measured surface profiles (:func:`read_profile_csv`): ``distance_m,elevation_m``;
- oedometer curves (:func:`read_oedometer_csv`): force-controlled
  ``phi_N_per_s,t_s,x_m`` or displacement-controlled ``psi_m_per_s,F_N,x_m``, one row
  per sample, curves told apart by their rate.

``#`` comment lines and blank lines are allowed in all of them. A path that is a
directory or not a regular file (a device such as ``/dev/zero``, a FIFO, a socket) raises
``ValueError`` saying so (:func:`data_file_problem`) before anything is read.
"""

from __future__ import annotations

import csv
import math
import os
import re
import stat

import numpy as np

from .._docstrings import expand_module, library
from vsoil.survey.seismic import uniform_time_step

# (vsoil.survey.profile, which needs SciPy's signal module, is imported by read_profile_csv only:
# the config validation of every snakemake run imports this module)

#: Docstring entries shared by the CSV readers.
_DOCS = library(r"""
.. params_csv_path
Parameters
----------
path : str or path-like
    CSV file.
""")

_OFFSET_RE = re.compile(r"^offset_([-+0-9.eE]+)m$")

_FILE_KINDS = ((stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
               (stat.S_ISFIFO, "a FIFO"), (stat.S_ISSOCK, "a socket"))


def data_file_problem(path):
    """Why ``path`` is not a readable data file, or ``None`` if it is a regular file.

    ``"not found"``, ``"is a directory"`` or ``"is not a regular file (a character
    device)"`` (block device, FIFO, socket): a directory or ``/dev/zero`` given as a data
    file is named as such, not reported missing (and a device is never read).

    Parameters
    ----------
    path : str or path-like
        The data file named in a config.

    Returns
    -------
    str or None
        The problem, worded to follow the file name in a message; ``None`` for a regular file.
    """
    try:
        mode = os.stat(path).st_mode
    except (FileNotFoundError, NotADirectoryError):
        return "not found (a broken symbolic link)" if os.path.islink(path) else "not found"
    except OSError as exc:  # e.g. a name longer than the file system allows (ENAMETOOLONG), a loop
        return f"cannot be opened ({os.strerror(exc.errno) if exc.errno else exc})"
    if stat.S_ISDIR(mode):
        return "is a directory"
    if not stat.S_ISREG(mode):
        kind = next((name for test, name in _FILE_KINDS if test(mode)), "a special file")
        return f"is not a regular file ({kind})"
    return None


def _open_data(path):
    """``open(path)`` for a reader, refusing a directory or a device with a ValueError."""
    problem = data_file_problem(path)
    if problem is not None and not problem.startswith("not found"):
        raise ValueError(f"{path}: {problem}, not a data file")
    return open(path, newline="")  # a missing file: FileNotFoundError naming it


def read_geophone_csv(path):
    r"""Read geophone records from the project CSV format.

    Format (documented in ``docs/rheology.md``): optional comment lines starting
    with ``#``; a header ``time_s,offset_<x>m,offset_<x>m,...`` where ``<x>`` is the
    source distance in metres (e.g. ``offset_2.5m``); then one row per sample with
    the time [s] and the vertical particle velocity [m/s] at each receiver.

    {params_csv_path}

    Returns
    -------
    t : numpy.ndarray
        Time [s].
    records : numpy.ndarray
        Shape ``(n_receivers, n_samples)`` [m/s].
    offsets : numpy.ndarray
        Distances [m].
    """
    with _open_data(path) as fh:
        rows = [r for r in csv.reader(line for line in fh if not line.lstrip().startswith("#"))
                if r and any(c.strip() for c in r)]
    if not rows:
        raise ValueError(f"{path}: empty geophone CSV")
    header = [h.strip() for h in rows[0]]
    if header[0] != "time_s":
        raise ValueError(f"{path}: first column must be 'time_s', got {header[0]!r}")
    if len(header) < 2:
        raise ValueError(f"{path}: no receiver columns 'offset_<x>m'")
    offsets = []
    for h in header[1:]:
        mt = _OFFSET_RE.match(h)
        if not mt:
            raise ValueError(f"{path}: column {h!r} is not of the form 'offset_<x>m'")
        offsets.append(float(mt.group(1)))
    for i, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            raise ValueError(f"{path}: data row {i - 1}: rows must have {len(header)} columns, got {len(r)}")
    try:
        data = np.array([[float(c) for c in r] for r in rows[1:]], dtype=float)
    except ValueError as exc:
        raise ValueError(f"{path}: non-numeric value ({exc})")
    if data.size == 0:
        raise ValueError(f"{path}: header only, no samples")
    if data.ndim != 2 or data.shape[1] != len(header):
        raise ValueError(f"{path}: rows must have {len(header)} columns")
    t = data[:, 0]
    records = data[:, 1:].T
    if not np.all(np.isfinite(data)):
        raise ValueError(f"{path}: contains NaN or inf")
    offsets = np.array(offsets)
    if np.any(offsets <= 0):
        raise ValueError(f"{path}: offsets must be > 0 m")
    uniform_time_step(t)
    return t, records, offsets


def read_profile_csv(path):
    r"""Read a measured surface profile.

    Format::

        # optional comment lines start with '#'; blank lines are ignored
        distance_m,elevation_m
        0.00,0.001234
        0.05,0.001310
        ...

    ``distance_m`` is the position along the track [m], strictly increasing with a
    uniform step (relative tolerance :data:`vsoil.survey.profile.SPACING_RTOL`, which covers the
    rounding of written values); ``elevation_m`` is the surface height [m] (any datum). At least
    :data:`vsoil.survey.profile.MIN_PROFILE_SAMPLES` rows.

    {params_csv_path}

    Returns
    -------
    distance : numpy.ndarray
        Positions [m].
    elevation : numpy.ndarray
        Heights [m].

    Raises
    ------
    ValueError
        Naming the file and the line (1-based, counting comments) for an empty file,
        a wrong header, a row without two fields, a non-numeric, NaN or inf value, too
        few rows, a non-increasing or non-uniform distance.
    """
    from vsoil.survey.profile import MIN_PROFILE_SAMPLES, PROFILE_HEADER, SPACING_RTOL

    with _open_data(path) as fh:
        lines = fh.read().splitlines()
    rows = [(i, ln) for i, ln in enumerate(lines, start=1)
            if ln.strip() and not ln.lstrip().startswith("#")]
    if not rows:
        raise ValueError(f"{path}: empty profile CSV (no header, no data)")
    hline, header = rows[0]
    names = tuple(h.strip() for h in header.split(","))
    if names != PROFILE_HEADER:
        raise ValueError(f"{path}, line {hline}: header must be {','.join(PROFILE_HEADER)}, "
                         f"got {header.strip()!r}")
    data = []
    lineno = []
    for i, ln in rows[1:]:
        fields = [c.strip() for c in ln.split(",")]
        if len(fields) != 2:
            raise ValueError(f"{path}, line {i}: expected 2 fields (distance_m,elevation_m), "
                             f"got {len(fields)}: {ln.strip()!r}")
        try:
            vals = [float(c) for c in fields]
        except ValueError:
            raise ValueError(f"{path}, line {i}: non-numeric value in {ln.strip()!r}") from None
        if not all(math.isfinite(v) for v in vals):
            raise ValueError(f"{path}, line {i}: NaN or inf in {ln.strip()!r}")
        data.append(vals)
        lineno.append(i)
    if len(data) < MIN_PROFILE_SAMPLES:
        raise ValueError(f"{path}: {len(data)} samples; a profile needs at least "
                         f"{MIN_PROFILE_SAMPLES} for a spectrum")
    arr = np.asarray(data, dtype=float)
    x, z = arr[:, 0], arr[:, 1]
    d = np.diff(x)
    bad = np.nonzero(d <= 0)[0]
    if bad.size:
        j = int(bad[0])
        raise ValueError(f"{path}, line {lineno[j + 1]}: distance_m must increase strictly "
                         f"({x[j + 1]:g} after {x[j]:g})")
    dx = (x[-1] - x[0]) / (x.size - 1)
    off = np.nonzero(np.abs(d - dx) > SPACING_RTOL * dx)[0]
    if off.size:
        j = int(off[0])
        raise ValueError(f"{path}, line {lineno[j + 1]}: non-uniform spacing: step {d[j]:g} m "
                         f"against the mean {dx:g} m; resample the profile to a uniform grid")
    return x, z


OEDOMETER_HEADERS = {"force": ("phi_N_per_s", "t_s", "x_m"), "displacement": ("psi_m_per_s", "F_N", "x_m")}


def read_oedometer_csv(path, kind="force"):
    """Read oedometer curves (format in the module docstring) as :func:`vsoil.ground.rheology.fit_oedometer` input.

    {params_csv_path}
    kind : {"force", "displacement"}, optional
        Force-controlled (``phi_N_per_s,t_s,x_m``) or displacement-controlled
        (``psi_m_per_s,F_N,x_m``) test.

    Returns
    -------
    list of dict
        One curve per loading rate, ``{"phi", "t", "x"}`` or ``{"psi", "F", "x"}``.

    Raises
    ------
    ValueError
        Naming the file and the line on malformed input.
    """
    if kind not in OEDOMETER_HEADERS:
        raise ValueError(f"{path}: kind must be 'force' or 'displacement', got {kind!r}")
    with _open_data(path) as fh:
        rows = [r for r in csv.reader(line for line in fh if not line.lstrip().startswith("#")) if r]
    if not rows:
        raise ValueError(f"{path}: empty oedometer CSV")
    header = tuple(h.strip() for h in rows[0])
    if header != OEDOMETER_HEADERS[kind]:
        raise ValueError(f"{path}: header must be {','.join(OEDOMETER_HEADERS[kind])} for a "
                         f"{kind}-controlled test, got {','.join(header)}")
    try:
        data = np.array([[float(c) for c in r] for r in rows[1:]], dtype=float)
    except ValueError as exc:
        raise ValueError(f"{path}: non-numeric value ({exc})") from None
    if data.ndim != 2 or data.shape[0] == 0 or data.shape[1] != 3:
        raise ValueError(f"{path}: expected rows of 3 numbers after the header")
    if not np.all(np.isfinite(data)):
        raise ValueError(f"{path}: contains NaN or inf")
    rate, ind = ("phi", "t") if kind == "force" else ("psi", "F")
    return [{rate: r, ind: data[data[:, 0] == r, 1], "x": data[data[:, 0] == r, 2]}
            for r in np.unique(data[:, 0])]


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals(), _DOCS)
