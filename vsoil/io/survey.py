"""Field shot records as a seismograph writes them: SEG-2, SEG-Y and Seismic Unix, read through ObsPy.

:func:`read_shot_gather` reads one record (one blow) into a :class:`vsoil.survey.gather.ShotGather`;
:func:`read_survey` reads several (several blows per source position, several source
positions: a list of paths or a glob pattern) into a list of gathers, one per file, to be
stacked with :func:`vsoil.survey.gather.stack_by_source`. The project's own CSV layout stays with
:func:`vsoil.io.readers.read_geophone_csv`.

Formats, by file suffix (or ``fmt``):

- SEG-2 (``.dat``, ``.sg2``, ``.seg2``; Pullan 1990 [1]_): trace values times the trace's
  ``DESCALING_FACTOR``; sampling from ``SAMPLE_INTERVAL`` [s]; start time from ``DELAY``
  [s] (the time of the first sample after the trigger, negative for a pre-trigger);
  geometry from ``RECEIVER_LOCATION`` and ``SOURCE_LOCATION`` [m] (first coordinate, the
  position along the line; in the trace descriptor, or for the source in the file
  descriptor);
- SEG-Y (``.sgy``, ``.segy``; SEG rev 1 [2]_) and Seismic Unix (``.su``, SEG-Y trace
  headers without the file headers): sampling from the trace header's sample interval
  [us]; start time from ``delay_recording_time`` [ms] times ``scalar_to_be_applied_to_times``
  (negative: recording started before the source); geometry from ``source_coordinate_x/y``
  and ``group_coordinate_x/y`` times ``scalar_to_be_applied_to_all_coordinates`` (SEG-Y
  rule: a positive scalar multiplies, a negative one divides, 0 means 1), projected on the
  line through the receivers, or, where all coordinates are 0, from the signed
  source-receiver ``offset`` header (source at 0). Feet (SEG-Y binary header
  ``measurement_system`` 2) are converted to metres.

Geometry sidecar. Where the headers give no geometry, a file beside the record gives it:
``<record>.geometry.csv`` (or ``<stem>.geometry.csv``)::

    # optional comments
    kind,x_m
    source,0.0
    receiver,5.0
    receiver,6.0
    ...

one ``source`` row and one ``receiver`` row per trace, in trace order, positions along the
line [m] (a ``.geometry.yaml`` with ``source_x_m: 0.0`` and ``receiver_x_m: [5.0, ...]``
works too). Where the headers give a geometry too, the two must agree: the source-receiver
offset of every trace within :data:`GEOMETRY_TOLERANCE` (one truth per quantity); otherwise
the record is refused, naming both values and both sources, unless the caller says which
wins (``prefer="sidecar"``: field notes correct a wrong header; ``prefer="headers"``; in a
config, ``soil.seismic_survey.geometry``). A ``geometry=`` argument overrides both. A record
without any geometry is refused, naming the file. A SEG-2 trace whose descriptor's sample
count contradicts the size of its data block is refused (:data:`SEG2_BLOCK_PADDING`).

Errors: a path that is not a regular file (:func:`vsoil.io.readers.data_file_problem`), a
file ObsPy cannot parse (truncated, wrong format), traces of unequal length or sampling,
or a geometry that does not match the trace count raise ``ValueError`` naming the file;
a missing file raises ``FileNotFoundError``.

References
----------
.. [1] D. E. Pullan, "Recommended standard for seismic (/radar) data files in the
   personal computer environment", Geophysics 55 (1990) 1260-1271.
.. [2] M. W. Norris, A. K. Faichney (eds.), "SEG Y rev 1 data exchange format", Society
   of Exploration Geophysicists, 2002.
"""

from __future__ import annotations

import csv
import errno
import glob
import os
import warnings
from pathlib import Path

import numpy as np
import yaml

from .readers import data_file_problem

# (vsoil.survey.gather, which needs SciPy's signal module, is imported by read_shot_gather only:
# the config validation of every snakemake run imports this module for record_shape)

#: File suffix -> ObsPy format name.
SUFFIX_FORMATS = {".dat": "SEG2", ".sg2": "SEG2", ".seg2": "SEG2", ".sgy": "SEGY", ".segy": "SEGY", ".su": "SU"}
#: Feet to metres (SEG-Y measurement system 2).
FOOT = 0.3048


def survey_format(path):
    """The ObsPy format name of a record from its suffix.

    Parameters
    ----------
    path : str or path-like
        The record.

    Returns
    -------
    str
        ``"SEG2"``, ``"SEGY"`` or ``"SU"``.
    """
    suffix = Path(path).suffix.lower()
    if suffix not in SUFFIX_FORMATS:
        raise ValueError(f"{path}: unknown record suffix {suffix!r}; expected one of "
                         f"{', '.join(sorted(SUFFIX_FORMATS))} (or give fmt=)")
    return SUFFIX_FORMATS[suffix]


def _sidecar(path):
    """The first present sidecar of ``path`` (module docstring), or None.

    A candidate name longer than the file system allows (a record name of 243 characters
    plus ``.geometry.csv``) cannot exist: it is skipped, not an error.
    """
    p = Path(path)
    names = [p.name + ".geometry", p.stem + ".geometry"]
    for name in names:
        for ext in (".csv", ".yaml", ".yml"):
            cand = p.with_name(name + ext)
            try:
                if cand.exists():
                    return cand
            except OSError as exc:
                if exc.errno != errno.ENAMETOOLONG:
                    raise
    return None


def read_geometry_sidecar(path):
    """Read a geometry sidecar (format in the module docstring).

    Parameters
    ----------
    path : str or path-like
        ``<record>.geometry.csv`` or ``.yaml``.

    Returns
    -------
    dict
        ``{"source": float, "receivers": numpy.ndarray}``, positions along the line [m].
    """
    problem = data_file_problem(path)
    if problem is not None:
        raise ValueError(f"{path}: geometry sidecar {problem}")
    path = Path(path)
    if path.suffix.lower() in (".yaml", ".yml"):
        with open(path) as fh:
            try:
                doc = yaml.safe_load(fh)
            except yaml.YAMLError as exc:
                raise ValueError(f"{path}: not valid YAML ({exc})") from None
        if not isinstance(doc, dict) or "source_x_m" not in doc or "receiver_x_m" not in doc:
            raise ValueError(f"{path}: a geometry YAML needs source_x_m and receiver_x_m")
        source, receivers = doc["source_x_m"], doc["receiver_x_m"]
    else:
        with open(path, newline="") as fh:
            rows = [[c.strip() for c in r] for r in csv.reader(ln for ln in fh if not ln.lstrip().startswith("#"))
                    if r and any(c.strip() for c in r)]
        if not rows or [h.lower() for h in rows[0]] != ["kind", "x_m"]:
            raise ValueError(f"{path}: a geometry CSV starts with the header kind,x_m")
        source, receivers = [], []
        for i, r in enumerate(rows[1:], start=1):
            if len(r) != 2 or r[0].lower() not in ("source", "receiver"):
                raise ValueError(f"{path}: row {i}: expected 'source,<x>' or 'receiver,<x>', got {','.join(r)!r}")
            (source if r[0].lower() == "source" else receivers).append(r[1])
        if len(source) != 1:
            raise ValueError(f"{path}: needs exactly one source row, got {len(source)}")
        source = source[0]
    try:
        src = float(source)
        rec = np.asarray(receivers, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"{path}: positions must be numbers") from None
    if rec.size == 0 or not (np.all(np.isfinite(rec)) and np.isfinite(src)):
        raise ValueError(f"{path}: needs finite source and receiver positions")
    return {"source": src, "receivers": rec}


def _scaled(value, scalar):
    """SEG-Y scalar rule: positive multiplies, negative divides, 0 means 1."""
    scalar = int(scalar)
    if scalar > 0:
        return value * scalar
    if scalar < 0:
        return value / -scalar
    return value


#: Bytes per sample of the SEG-2 data format codes (Pullan 1990, trace descriptor byte 12).
_SEG2_SAMPLE_BYTES = {1: 2.0, 2: 4.0, 3: 2.5, 4: 4.0, 5: 8.0}

#: A SEG-2 trace's data block (size Y in its descriptor) holds its NS samples, padded by at most
#: this many bytes minus one (to a 4-byte word); any other Y contradicts NS and is refused.
SEG2_BLOCK_PADDING = 4

#: Offsets |x_receiver - x_source| [m] of a record's headers and of its sidecar may differ by this
#: much (the 1 cm of a taped line); beyond it the record is refused unless ``prefer`` says which wins.
GEOMETRY_TOLERANCE = 0.01


def _seg2_truncation(path):
    """Why a SEG-2 file is shorter than its trace descriptors say, or None.

    ObsPy reads whatever bytes a truncated file still holds, so a cut-off last trace would
    come back short but silently; the block sizes of the descriptors are checked here.
    """
    size = os.path.getsize(path)
    with open(path, "rb") as fh:
        head = fh.read(32)
        if len(head) < 32:
            return f"{size} bytes, shorter than a SEG-2 file descriptor block (32)"
        endian = "<" if head[:2] == b"\x55\x3a" else ">" if head[:2] == b"\x3a\x55" else None
        if endian is None:
            return "no SEG-2 file descriptor block id (0x3a55)"
        m, n = np.frombuffer(head, dtype=f"{endian}u2", count=2, offset=4)
        block = fh.read(int(m))
        if len(block) < 4 * int(n):
            return f"the file ends inside its trace pointer sub-block ({n} traces)"
        pointers = np.frombuffer(block, dtype=f"{endian}u4", count=int(n))
        for i, ptr in enumerate(pointers):
            fh.seek(int(ptr))
            desc = fh.read(32)
            if len(desc) < 32:
                return f"the file ends in the descriptor of trace {i + 1} of {n}"
            x = int(np.frombuffer(desc, dtype=f"{endian}u2", count=1, offset=2)[0])
            y = int(np.frombuffer(desc, dtype=f"{endian}u4", count=1, offset=4)[0])
            ns = int(np.frombuffer(desc, dtype=f"{endian}u4", count=1, offset=8)[0])
            code = desc[12]
            if code not in _SEG2_SAMPLE_BYTES:
                return f"trace {i + 1}: unknown data format code {code}"
            need = int(np.ceil(ns * _SEG2_SAMPLE_BYTES[code]))
            if not need <= y < need + SEG2_BLOCK_PADDING:
                held = int(y // _SEG2_SAMPLE_BYTES[code])
                return (f"trace {i + 1} of {n}: its descriptor says {ns} samples (NUMBER_OF_SAMPLES, "
                        f"{need} bytes) but its data block holds {y} bytes ({held} samples of format code "
                        f"{code}); the two disagree beyond the {SEG2_BLOCK_PADDING - 1}-byte word padding, so "
                        "part of every trace would be dropped or read from the next block")
            end = int(ptr) + x + need
            if end > size:
                return (f"truncated: trace {i + 1} of {n} needs {ns} samples up to byte {end}, "
                        f"the file has {size} bytes")
    return None


def _seg2_geometry(stream, path):
    rec, src = [], []
    for tr in stream:
        hdr = tr.stats.seg2
        if "RECEIVER_LOCATION" not in hdr or "SOURCE_LOCATION" not in hdr:
            return None
        try:
            rec.append(float(str(hdr["RECEIVER_LOCATION"]).split()[0]))
            src.append(float(str(hdr["SOURCE_LOCATION"]).split()[0]))
        except (ValueError, IndexError):
            raise ValueError(f"{path}: unreadable RECEIVER_LOCATION/SOURCE_LOCATION "
                             f"{hdr['RECEIVER_LOCATION']!r}/{hdr['SOURCE_LOCATION']!r}") from None
    if np.ptp(src) > 0:
        raise ValueError(f"{path}: traces name different SOURCE_LOCATION values {sorted(set(src))}; "
                         "one record is one source position")
    return {"source": src[0], "receivers": np.array(rec)}


def _seg2_start(stream, path):
    delays = {float(tr.stats.seg2.get("DELAY", 0.0)) for tr in stream}
    if len(delays) > 1:
        raise ValueError(f"{path}: traces have different DELAY values {sorted(delays)}")
    intervals = {float(tr.stats.seg2["SAMPLE_INTERVAL"]) for tr in stream if "SAMPLE_INTERVAL" in tr.stats.seg2}
    if len(intervals) > 1:
        raise ValueError(f"{path}: traces have different SAMPLE_INTERVAL values {sorted(intervals)}")
    return delays.pop()


def _segy_headers(stream, fmt):
    key = "segy" if fmt == "SEGY" else "su"
    return [tr.stats[key].trace_header for tr in stream]


def _segy_geometry(stream, fmt, path):
    hdrs = _segy_headers(stream, fmt)
    unit = 1.0
    if fmt == "SEGY":
        binary = stream.stats.binary_file_header
        if int(binary.get("measurement_system", 1) or 1) == 2:
            unit = FOOT
    sx = np.array([_scaled(h.source_coordinate_x, h.scalar_to_be_applied_to_all_coordinates) for h in hdrs], float)
    sy = np.array([_scaled(h.source_coordinate_y, h.scalar_to_be_applied_to_all_coordinates) for h in hdrs], float)
    gx = np.array([_scaled(h.group_coordinate_x, h.scalar_to_be_applied_to_all_coordinates) for h in hdrs], float)
    gy = np.array([_scaled(h.group_coordinate_y, h.scalar_to_be_applied_to_all_coordinates) for h in hdrs], float)
    off = np.array([h.distance_from_center_of_the_source_point_to_the_center_of_the_receiver_group
                    for h in hdrs], float)
    if np.any(sx) or np.any(sy) or np.any(gx) or np.any(gy):
        if np.ptp(sx) > 0 or np.ptp(sy) > 0:
            raise ValueError(f"{path}: traces have different source coordinates; one record is one source position")
        rx, ry = gx - gx[0], gy - gy[0]
        if np.any(ry) and len(hdrs) > 1:
            far = int(np.argmax(np.hypot(rx, ry)))
            u = np.array([rx[far], ry[far]]) / np.hypot(rx[far], ry[far])
        else:
            u = np.array([1.0, 0.0])
        receivers = gx * u[0] + gy * u[1]
        source = float(sx[0] * u[0] + sy[0] * u[1])
        return {"source": source * unit, "receivers": receivers * unit}
    if np.any(off):
        return {"source": 0.0, "receivers": off * unit}
    return None


def _segy_start(stream, fmt, path):
    hdrs = _segy_headers(stream, fmt)
    delays = set()
    for h in hdrs:
        scalar = int(h.get("scalar_to_be_applied_to_times", 0) or 0) if fmt == "SEGY" else 0
        delays.add(_scaled(float(h.delay_recording_time), scalar) * 1e-3)
    if len(delays) > 1:
        raise ValueError(f"{path}: traces have different delay recording times {sorted(delays)} s")
    return delays.pop()


def _agreeing_geometry(path, side_geo, side, head, fmt, prefer, n_traces):
    """One geometry from a record's headers and its sidecar: they must agree (one truth per quantity).

    The source-receiver offsets of each trace are compared (a shift of the whole line, e.g. a
    survey datum in the headers, changes no offset); beyond :data:`GEOMETRY_TOLERANCE` the record
    is refused naming both values and both sources, unless ``prefer`` is ``"headers"``.
    """
    if prefer == "headers":
        return head, "the headers"
    a = np.abs(np.asarray(head["receivers"], float) - float(head["source"]))
    b = np.abs(np.asarray(side_geo["receivers"], float) - float(side_geo["source"]))
    if a.size != b.size:
        raise ValueError(f"{path}: {n_traces} traces but {b.size} receiver positions in {side} (the {fmt} "
                         f"headers give {a.size}); correct one, or choose which wins "
                         "(seismic_survey.geometry: headers or sidecar)")
    diff = np.abs(a - b)
    if np.max(diff) > GEOMETRY_TOLERANCE:
        i = int(np.argmax(diff))
        raise ValueError(f"{path}: trace {i + 1}: the {fmt} headers put the receiver at offset {a[i]:g} m from the "
                         f"source, the sidecar {side} at {b[i]:g} m (they differ by {diff[i]:g} m > "
                         f"{GEOMETRY_TOLERANCE} m, and the wave speeds scale with the offsets); correct one, or "
                         "choose which wins (seismic_survey.geometry: headers or sidecar)")
    return side_geo, str(side)


def read_shot_gather(path, *, fmt=None, geometry=None, prefer=None):
    """Read one SEG-2, SEG-Y or SU record into a shot gather with its geometry (module docstring).

    Parameters
    ----------
    path : str or path-like
        The record.
    fmt : {"SEG2", "SEGY", "SU"}, optional
        The format; from the suffix if omitted.
    geometry : mapping, optional
        ``{"source": x_s, "receivers": [x_1, ...]}`` [m], overriding sidecar and headers.
    prefer : {None, "sidecar", "headers"}, optional
        Which geometry wins when the headers and a sidecar both give one and their offsets
        differ by more than :data:`GEOMETRY_TOLERANCE`; None (default) refuses the record,
        naming both values and both sources.

    Returns
    -------
    ShotGather
        Time from the trigger (the record's delay carried into ``t``), traces, receiver and
        source positions, labelled with the file name.
    """
    fmt = survey_format(path) if fmt is None else str(fmt).upper()
    if fmt not in ("SEG2", "SEGY", "SU"):
        raise ValueError(f"{path}: fmt must be SEG2, SEGY or SU, got {fmt!r}")
    problem = data_file_problem(path)
    if problem is not None:
        if problem.startswith("not found"):
            raise FileNotFoundError(f"{path}: {problem}")
        raise ValueError(f"{path}: {problem}, not a seismic record")
    if os.path.getsize(path) == 0:
        raise ValueError(f"{path}: empty file, not a {fmt} record")
    if fmt == "SEG2" and (why := _seg2_truncation(path)) is not None:
        raise ValueError(f"{path}: not a readable SEG2 record: {why}")
    import obspy

    kwargs = {"unpack_trace_headers": True} if fmt in ("SEGY", "SU") else {}
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # ObsPy's SEG-2 notes on custom headers and DELAY
            stream = obspy.read(str(path), format=fmt, **kwargs)
    except Exception as exc:  # ObsPy raises many kinds (struct.error, SEGYError, ValueError ...)
        raise ValueError(f"{path}: not a readable {fmt} record, truncated or corrupt "
                         f"({type(exc).__name__}: {' '.join(str(exc).split())})") from None
    if len(stream) == 0:
        raise ValueError(f"{path}: {fmt} record without traces")
    npts = {tr.stats.npts for tr in stream}
    if len(npts) > 1:
        raise ValueError(f"{path}: traces of different lengths {sorted(npts)}; a shot record has one length")
    rates = {float(tr.stats.sampling_rate) for tr in stream}
    if len(rates) > 1:
        raise ValueError(f"{path}: traces sampled at different rates {sorted(rates)} Hz")
    if fmt == "SEG2":
        data = np.array([np.asarray(tr.data, dtype=float) * float(tr.stats.seg2.get("DESCALING_FACTOR", 1.0))
                         for tr in stream])
        t0 = _seg2_start(stream, path)
        head = _seg2_geometry(stream, path)
    else:
        data = np.array([np.asarray(tr.data, dtype=float) for tr in stream])
        t0 = _segy_start(stream, fmt, path)
        head = _segy_geometry(stream, fmt, path)
    if data.shape[1] == 0:
        raise ValueError(f"{path}: traces without samples")
    if not np.all(np.isfinite(data)):
        raise ValueError(f"{path}: traces contain NaN or inf (corrupt samples)")
    if prefer not in (None, "sidecar", "headers"):
        raise ValueError(f"prefer must be None, 'sidecar' or 'headers', got {prefer!r}")
    side = _sidecar(path) if geometry is None else None
    if geometry is not None:
        geo, where = {"source": float(geometry["source"]),
                      "receivers": np.asarray(geometry["receivers"], dtype=float)}, "the geometry given"
    elif side is not None and head is not None and prefer != "sidecar":
        geo, where = _agreeing_geometry(path, read_geometry_sidecar(side), side, head, fmt, prefer, data.shape[0])
    elif side is not None:
        geo, where = read_geometry_sidecar(side), str(side)
    elif head is not None:
        geo, where = head, "the headers"
    else:
        raise ValueError(f"{path}: no geometry: the {fmt} headers give no source and receiver positions "
                         f"and there is no sidecar {Path(path).name}.geometry.csv (kind,x_m rows) beside it")
    if geo["receivers"].size != data.shape[0]:
        raise ValueError(f"{path}: {data.shape[0]} traces but {geo['receivers'].size} receiver positions "
                         f"in {where}")
    dt = 1.0 / rates.pop()
    t = t0 + np.arange(data.shape[1]) * dt
    try:
        from vsoil.survey.gather import ShotGather

        return ShotGather(t, data, geo["receivers"], geo["source"], Path(path).name)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


_SEGY_SAMPLE_BYTES = {1: 4, 2: 4, 3: 2, 5: 4, 6: 8, 8: 1, 9: 8, 10: 4, 11: 2, 12: 8, 15: 3, 16: 1}


def record_shape(path, *, fmt=None):
    """(traces, samples per trace) of a record from its headers alone, without reading its data.

    For the budget checked before a record is read (:mod:`vsoil.study.budget`): SEG-2 from its
    file and trace descriptors; SEG-Y from the binary header (samples per trace, format code)
    and the file size; SU from the first trace header and the file size.

    Parameters
    ----------
    path : str or path-like
        The record.
    fmt : {"SEG2", "SEGY", "SU"}, optional
        The format; from the suffix if omitted.

    Returns
    -------
    tuple of int or None
        ``(n_traces, n_samples)`` (the largest trace for SEG-2), or None when the headers are
        unreadable (the reader then names the problem).
    """
    fmt = survey_format(path) if fmt is None else str(fmt).upper()
    try:
        size = os.path.getsize(path)
        with open(path, "rb") as fh:
            if fmt == "SEG2":
                head = fh.read(32)
                endian = "<" if head[:2] == b"\x55\x3a" else ">" if head[:2] == b"\x3a\x55" else None
                if endian is None:
                    return None
                m, n = np.frombuffer(head, dtype=f"{endian}u2", count=2, offset=4)
                pointers = np.frombuffer(fh.read(int(m)), dtype=f"{endian}u4", count=int(n))
                ns = 0
                for ptr in pointers:
                    fh.seek(int(ptr))
                    ns = max(ns, int(np.frombuffer(fh.read(12), dtype=f"{endian}u4", count=1, offset=8)[0]))
                return int(n), ns
            if fmt == "SEGY":
                fh.seek(3200)
                binary = fh.read(400)
                ns = int.from_bytes(binary[20:22], "big")
                code = int.from_bytes(binary[24:26], "big")
                extended = int.from_bytes(binary[304:306], "big", signed=True)
                trace = 240 + ns * _SEGY_SAMPLE_BYTES.get(code, 4)
                return max(0, (size - 3600 - 3200 * max(extended, 0)) // trace), ns
            header = fh.read(240)  # SU: native byte order, samples as 4-byte floats
            for order in ("little", "big"):
                ns = int.from_bytes(header[114:116], order)
                if ns and size % (240 + 4 * ns) == 0:
                    return size // (240 + 4 * ns), ns
            return None
    except (OSError, ValueError, IndexError):
        return None


def read_survey(paths, *, fmt=None, prefer=None):
    """Read several records (blows, source positions) into a list of shot gathers.

    Parameters
    ----------
    paths : str or path-like or sequence of them
        Records, or a glob pattern (``"line1/*.dat"``), expanded in sorted order.
    fmt : {"SEG2", "SEGY", "SU"}, optional
        The format of all of them; from each suffix if omitted.
    prefer : {None, "sidecar", "headers"}, optional
        Which of headers and sidecar wins where they disagree (:func:`read_shot_gather`).

    Returns
    -------
    list of ShotGather
        One per file, in the order given.
    """
    if isinstance(paths, (str, os.PathLike)):
        text = str(paths)
        if glob.has_magic(text):
            files = sorted(glob.glob(text))
            if not files:
                raise ValueError(f"{text}: no record matches the pattern")
        else:
            files = [text]
    else:
        files = [str(p) for p in paths]
    if not files:
        raise ValueError("no records given")
    return [read_shot_gather(f, fmt=fmt, prefer=prefer) for f in files]
