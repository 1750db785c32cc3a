"""Figures of the whole machine: contact forces per wheel, body, ride, wayside PPV map, operator's sweep, survey bands."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter, ScalarFormatter

from .._docstrings import expand_module

from .linear import FREQ_LIM
from .wayside import ppv_map


def _freq_axis(ax, ylabel):
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(*FREQ_LIM)
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="major", alpha=0.3)


#: Decades shown below the largest value of a PSD panel.
DECADES = 10


def _limit(ax, *arrays):
    """Show the top :data:`DECADES` decades of the curves (the contact filter makes the PSDs fall
    by tens of decades at high frequency)."""
    top = max(float(np.nanmax(_positive(a))) for a in arrays)
    if np.isfinite(top):
        ax.set_ylim(top * 10.0**-DECADES, top * 10.0)


def _positive(values):
    """Values with zeros masked, for log axes."""
    values = np.asarray(values, float)
    return np.where(values > 0, values, np.nan)


def machine_overview(ds, *, title=""):
    """Plot the contact-force PSD per wheel, the body bounce and pitch PSDs and the seat acceleration.

    Parameters
    ----------
    ds : xarray.Dataset
        Machine dataset (:func:`vsoil.io.datasets.machine_dataset`).
    {title_figure}
    """
    f = ds["frequency"].values
    fig = Figure(figsize=(10.0, 7.0), layout="constrained")
    (a_f, a_z), (a_b, a_d) = fig.subplots(2, 2)
    for k, name in enumerate(ds["wheel"].values):
        a_f.plot(f, _positive(ds["S_FF"].values[k]), color=f"C{k}", lw=1, label=str(name))
        z_rms = float(ds["z_rms"].values[k])
        a_z.plot(f, _positive(ds["S_zz"].values[k]), color=f"C{k}", lw=1,
                 label=f"{name}: z_rms = {z_rms * 1e3:.3g} mm")
    _freq_axis(a_f, "S_FF [N^2/Hz]")
    _limit(a_f, ds["S_FF"].values)
    a_f.set_title("Contact-force PSD per wheel", fontsize=10)
    a_f.legend(fontsize=8)
    _freq_axis(a_z, "S_zz [m^2/Hz]")
    _limit(a_z, ds["S_zz"].values)
    a_z.set_title("Sinkage PSD per passage of each wheel", fontsize=10)
    a_z.legend(fontsize=8)
    a_b.plot(f, _positive(ds["S_bounce"].values), "k-", lw=1, label="bounce [m^2/Hz]")
    a_b.plot(f, _positive(ds["S_pitch"].values), "C3-", lw=1, label="pitch [rad^2/Hz]")
    if "S_roll" in ds:
        a_b.plot(f, _positive(ds["S_roll"].values), "C2-", lw=1, label="roll [rad^2/Hz]")
    _freq_axis(a_b, "body PSD")
    _limit(a_b, ds["S_bounce"].values, ds["S_pitch"].values)
    a_b.set_title("Body bounce and pitch", fontsize=10)
    a_b.legend(fontsize=8)
    a_d.plot(f, _positive(ds["S_driver_acceleration"].values), "k-", lw=1)
    lo, hi = ds["a_w"].attrs.get("ride_band_Hz", (0.5, 80.0))
    a_d.axvspan(lo, hi, color="C0", alpha=0.08, label=f"ISO 2631-1 band {lo:g}-{hi:g} Hz")
    _freq_axis(a_d, "S_a [(m/s^2)^2/Hz]")
    _limit(a_d, ds["S_driver_acceleration"].values)
    a_d.set_title(f"Seat acceleration: a_w = {float(ds['a_w']):.3g} m/s^2 "
                  f"(rigid ground {float(ds['a_w_rigid']):.3g})", fontsize=10)
    a_d.legend(fontsize=8)
    if title:
        fig.suptitle(title)
    return fig


def pressure_sweep(pressure, z_rms, a_w, wheel_names, *, title=""):
    """Plot z_rms per wheel and a_w at the seat against the tyre inflation pressure.

    Parameters
    ----------
    pressure : array_like
        Inflation pressures, shape (n_p,) [Pa].
    z_rms : array_like
        RMS sinkage per passage, shape (n_p, n_wheels) [m].
    a_w : array_like
        W_k-weighted seat acceleration, shape (n_p,) [m/s^2].
    wheel_names : sequence of str
        One name per wheel.
    {title_figure}
    """
    p = np.asarray(pressure, float) * 1e-3
    z = np.asarray(z_rms, float) * 1e3
    fig = Figure(figsize=(9.0, 3.8), layout="constrained")
    a_z, a_a = fig.subplots(1, 2)
    for k, name in enumerate(wheel_names):
        a_z.plot(p, z[:, k], "o-", color=f"C{k}", label=str(name))
    a_z.set_xlabel("Inflation pressure [kPa]")
    a_z.set_ylabel("z_rms per passage [mm]")
    a_z.legend(fontsize=8)
    a_z.grid(True, alpha=0.3)
    a_a.plot(p, a_w, "ko-")
    a_a.set_xlabel("Inflation pressure [kPa]")
    a_a.set_ylabel("a_w at the seat [m/s^2]")
    a_a.grid(True, alpha=0.3)
    if title:
        fig.suptitle(title)
    return fig


def machine_wayside_map(ds, *, title=""):
    """Plot the machine's PPV map [mm/s] with its wheels, and the DIN 4150-3 ratio per receiver row.

    Parameters
    ----------
    ds : xarray.Dataset
        Machine dataset with its wayside field (:func:`vsoil.io.datasets.machine_dataset`).
    {title_figure}
    """
    fig = ppv_map(ds, title=title or "PPV of the whole machine (all contacts summed coherently)")
    ax = fig.axes[0]
    ax.plot(ds["wheel_x"].values, ds["wheel_y"].values, "wo", ms=4, mec="k", label="wheels (machine at x = 0)")
    for name, xr_, yr_, v, q in zip(ds["receiver"].values, ds["receiver_x"].values, ds["receiver_y"].values,
                                    ds["receiver_ppv"].values, ds["receiver_din4150_3_ratio"].values):
        ax.annotate(f"{v * 1e3:.3g} mm/s ({q:.2g} x DIN)", (xr_, yr_), color="c", fontsize=7, xytext=(3, -9),
                    textcoords="offset points")
    ax.legend(fontsize=7, loc="upper right")
    return fig


def operator_sweep(pressure, payload, speed, sinkage, a_w, ppv, *, distance, rut=None, bands=None, title=""):
    """Plot the operator's trade-off against inflation pressure: rut or sinkage, a_w and PPV, a line per load and speed.

    Parameters
    ----------
    pressure : array_like
        Inflation pressures, shape (n_p,) [Pa].
    payload : array_like
        Payloads, shape (n_l,) [kg].
    speed : array_like
        Speeds, shape (n_v,) [m/s].
    sinkage : array_like
        RMS dynamic sinkage per passage, worst wheel, shape (n_p, n_l, n_v) [m]; drawn when
        ``rut`` is None.
    a_w : array_like
        W_k-weighted seat acceleration, shape (n_p, n_l, n_v) [m/s^2].
    ppv : array_like
        PPV at ``distance``, shape (n_p, n_l, n_v) [m/s].
    distance : float
        Receiver distance of the PPV [m].
    rut : array_like, optional
        Rut depth after the machine, shape (n_p, n_l, n_v) [m] (the time-domain passage);
        without it the first panel is the frequency-domain z_rms.
    bands : mapping, optional
        5 / 50 / 95 % bands over a survey's profiles, each of shape (3, n_p, n_l, n_v):
        ``"a_w"`` [m/s^2], ``"ppv"`` [m/s] and ``"sinkage"`` (worst wheel's z_rms) [m],
        shaded between 5 and 95 % around each line (the rut has no band: nominal only).
    {title_figure}
    """
    p = np.asarray(pressure, float) * 1e-5
    fig = Figure(figsize=(12.0, 4.0), layout="constrained")
    axes = fig.subplots(1, 3)
    if rut is None:
        first = np.asarray(sinkage, float) * 1e3
        label = "z_rms per passage, worst wheel [mm]\n(frequency-domain dynamic sinkage, not the rut)"
    else:
        first = np.asarray(rut, float) * 1e3
        label = "rut depth after the machine [mm]"
    panels = ((first, label), (np.asarray(a_w, float), "a_w at the driver's seat [m/s^2]"),
              (np.asarray(ppv, float) * 1e3, f"PPV at {distance:g} m [mm/s]"))
    bands = bands or {}
    shaded = ((None if rut is not None else bands.get("sinkage"), 1e3), (bands.get("a_w"), 1.0),
              (bands.get("ppv"), 1e3))
    styles = ("-", "--", ":", "-.")
    for ax, (values, ylabel), (band, scale) in zip(axes, panels, shaded):
        for j, m in enumerate(payload):
            for k, v in enumerate(speed):
                ax.plot(p, values[:, j, k], marker="o", ms=3, ls=styles[k % len(styles)], color=f"C{j}",
                        label=f"payload {m:g} kg, {v * 3.6:.3g} km/h")
                if band is not None:
                    lo, hi = np.asarray(band, float)[[0, -1], :, j, k] * scale
                    ax.fill_between(p, lo, hi, color=f"C{j}", alpha=0.15, lw=0)
        if band is not None:
            ax.set_title("shaded: 5-95 % over the survey's profiles", fontsize=8)
        ax.set_xlabel("Inflation pressure [bar]")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7, handlelength=3.5)
    if title:
        fig.suptitle(title)
    return fig


def machine_bands(ds, *, title=""):
    """Draw the machine's bands over a survey's profiles: PPV against distance, z_rms per wheel, a_w.

    Parameters
    ----------
    ds : xarray.Dataset
        Machine dataset with the band variables (``ppv_band``, ``profile_ppv``,
        ``z_rms_band``, ``profile_z_rms``, ``a_w_band``, ``profile_a_w``;
        :func:`vsoil.io.datasets.machine_dataset` with ``bands=``).
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Three panels: PPV [mm/s] against distance (5-95 % band, median, each profile, the
        nominal homogeneous field's receiver rows), z_rms per wheel [mm] and a_w [m/s^2]
        (each profile and the 5 / 50 / 95 % marks).
    """
    fig = Figure(figsize=(12.0, 4.0), layout="constrained")
    ax_p, ax_z, ax_a = fig.subplots(1, 3, width_ratios=(2.0, 1.4, 0.8))
    d = ds["band_distance"].values
    lo, med, hi = 1e3 * ds["ppv_band"].values
    ax_p.fill_between(d, lo, hi, color="C0", alpha=0.25, label="5-95 % over the profiles")
    for row in 1e3 * ds["profile_ppv"].values:
        ax_p.plot(d, row, color="C0", lw=0.6, alpha=0.5)
    ax_p.plot(d, med, color="C0", lw=2.0, label="median")
    if "ppv" in ds and "y" in ds["ppv"].dims:
        y = ds["y"].values
        nominal = 1e3 * ds["ppv"].max(dim="x").values
        keep = y > 0
        ax_p.plot(y[keep], nominal[keep], "k--", lw=1.0, label="nominal (homogeneous) ground: map, worst over x")
    ax_p.set_xscale("log")
    ax_p.set_yscale("log")
    ax_p.xaxis.set_major_formatter(ScalarFormatter())
    ax_p.xaxis.set_minor_formatter(NullFormatter())
    ax_p.set_xlabel("Distance from the path [m]")
    ax_p.set_ylabel("PPV [mm/s]")
    ax_p.grid(True, which="both", alpha=0.3)
    ax_p.legend(fontsize=8)
    wheels = [str(w) for w in ds["wheel"].values]
    k = np.arange(len(wheels))
    z = 1e3 * ds["profile_z_rms"].values
    zb = 1e3 * ds["z_rms_band"].values
    for row in z:
        ax_z.plot(k, row, "o", color="C1", ms=3, alpha=0.5)
    ax_z.errorbar(k, zb[1], yerr=[zb[1] - zb[0], zb[2] - zb[1]], fmt="s", color="k", capsize=4,
                  label="median, 5-95 %")
    ax_z.set_xticks(k, wheels, rotation=30, fontsize=8)
    ax_z.set_ylabel("z_rms [mm]")
    ax_z.grid(True, alpha=0.3)
    ax_z.legend(fontsize=8)
    a = ds["profile_a_w"].values
    ab = ds["a_w_band"].values
    ax_a.plot(np.zeros(a.size), a, "o", color="C2", ms=3, alpha=0.5)
    ax_a.errorbar([0.0], [ab[1]], yerr=[[ab[1] - ab[0]], [ab[2] - ab[1]]], fmt="s", color="k", capsize=4)
    ax_a.set_xticks([0.0], ["seat"])
    ax_a.set_ylabel("a_w [m/s$^2$]")
    ax_a.grid(True, alpha=0.3)
    fig.suptitle(title or f"The machine over {ds.sizes['profile']} profiles of the survey's ensemble")
    return fig


# The docstrings' {key} lines are shared entries (vsoil._docstrings), filled in here.
expand_module(globals())
