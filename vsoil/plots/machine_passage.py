"""Figure of the time-domain machine passage: the rut after each axle and the contact forces."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

__all__ = ["machine_passage_figure"]


def machine_passage_figure(ds, *, title=""):
    """Plot the rut depth along the path after each wheel, per track, and the contact loads.

    Top row: one panel per track, the settlement just after each wheel of the track
    (``rut_after_wheel``, front first) -- the last curve is the rut after the machine. Bottom
    row: the contact load W + F of every wheel against its own position along the path, and
    the driver's-seat acceleration with its ISO 2631-1 a_w.

    Parameters
    ----------
    ds : xarray.Dataset
        Machine passage dataset (:func:`vsoil.io.datasets.machine_passage_dataset`).
    title : str, optional
        Figure title (suptitle); empty for none.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    x = ds["path_x"].values
    tracks = ds["track"].values
    names = [str(n) for n in ds["wheel"].values]
    track_of = ds["wheel_track"].values.astype(int)
    fig = Figure(figsize=(11.0, 7.5), layout="constrained")
    grid = fig.add_gridspec(2, max(2, tracks.size))
    for t in tracks:
        ax = fig.add_subplot(grid[0, int(t)])
        wheels = [k for k in range(len(names)) if track_of[k] == t]
        # front first: the wheel ahead passes a point first
        wheels.sort(key=lambda k: -float(ds["wheel_position"].values[k, 0]))
        for k in wheels:
            rut = ds["rut_after_wheel"].values[k]
            ax.plot(x, 1e3 * rut, lw=1, color=f"C{k}", label=f"after {names[k]}: mean {1e3 * rut.mean():.3g} mm")
        ax.invert_yaxis()
        ax.set_xlabel("Distance along the path x [m]")
        ax.set_ylabel("Rut depth (settlement) [mm]")
        ax.set_title(f"Track {int(t)} ({'y >= 0' if t == 0 else 'y < 0'}): rut after each wheel", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    a_f = fig.add_subplot(grid[1, 0])
    for k, name in enumerate(names):
        pos = ds["wheel_position"].values[k]
        on = (pos >= x[0]) & (pos <= x[-1])
        a_f.plot(pos[on], 1e-3 * ds["contact_load"].values[k][on], lw=0.6, color=f"C{k}",
                 label=f"{name}: lift-off {100 * float(ds['liftoff_fraction_time'].values[k]):.2g} % of the time")
    a_f.set_xlabel("Wheel position along the path [m]")
    a_f.set_ylabel("Contact load W + F [kN]")
    a_f.set_title("Contact load of each wheel", fontsize=10)
    a_f.grid(True, alpha=0.3)
    a_f.legend(fontsize=7)
    a_d = fig.add_subplot(grid[1, 1])
    t_ = ds["time"].values
    a_d.plot(t_, ds["driver_acceleration"].values, lw=0.6, color="k")
    a_d.set_xlabel("Time t [s]")
    a_d.set_ylabel("Seat acceleration [m/s^2]")
    a_d.set_title(f"Driver's seat: ISO 2631-1 a_w = {float(ds['a_w']):.3g} m/s^2", fontsize=10)
    a_d.grid(True, alpha=0.3)
    if title:
        fig.suptitle(title)
    return fig
