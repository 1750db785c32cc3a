"""Figure of the time-domain machine passage: the rut after each axle and the contact forces."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from .passage import robust_rut_limit, rut_axis, settlement_bound

__all__ = ["machine_passage_figure"]


def machine_passage_figure(ds, *, title=""):
    """Plot the rut depth along the path after each wheel, per track, and the contact loads.

    Top row: one panel per track, the settlement just after each wheel of the track
    (``rut_after_wheel``, front first) -- the last curve is the rut after the machine -- on a
    robust scale (:func:`vsoil.plots.passage.rut_axis`: spikes marked with their depth at the
    axis edge) with the bound c_max = eps_max h_c of each wheel (eq 1); with a rut band
    (``rut_band``: the passage on a survey's profiles) its 5-95 % range along the path shaded,
    the bands of the mean and largest depth in the legend. Bottom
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
    cmax = settlement_bound(ds) if bool(ds.attrs.get("nonlinear", 1)) else None
    if cmax is not None:
        cmax = np.broadcast_to(np.asarray(cmax, float), (len(names),))
    fig = Figure(figsize=(11.0, 9.5), layout="constrained")
    grid = fig.add_gridspec(2, max(2, tracks.size))
    for t in tracks:
        ax = fig.add_subplot(grid[0, int(t)])
        wheels = [k for k in range(len(names)) if track_of[k] == t]
        # front first: the wheel ahead passes a point first
        wheels.sort(key=lambda k: -float(ds["wheel_position"].values[k, 0]))
        ruts = 1e3 * ds["rut_after_wheel"].values
        bounds = sorted({round(1e3 * float(cmax[k]), 9) for k in wheels}) if cmax is not None else []
        top = max(robust_rut_limit(ruts[k], bounds[-1] if bounds else None) for k in wheels)
        for k in wheels:
            rut_axis(ax, x, ruts[k], color=f"C{k}", top=top, bound=None, downward=True,
                     label=f"after {names[k]}: mean {ruts[k].mean():.3g} mm, max {ruts[k].max():.3g} mm")
        if "rut_band" in ds:  # the rut after the machine over the survey's profiles
            band = 1e3 * ds["rut_band"].values[:, int(t)]
            mean = 1e3 * ds["rut_mean_band"].values[:, int(t)]
            peak = 1e3 * ds["rut_max_band"].values[:, int(t)]
            ax.fill_between(x, np.minimum(band[0], top), np.minimum(band[-1], top), color="0.5", alpha=0.35, lw=0,
                            zorder=0, label=f"5-95 % band over {ds.sizes['profile']} survey profiles: mean "
                                            f"{mean[1]:.4g} [{mean[0]:.4g}, {mean[-1]:.4g}] mm, max {peak[1]:.4g} "
                                            f"[{peak[0]:.4g}, {peak[-1]:.4g}] mm")
        for i, b in enumerate(bounds):  # one bound per patch size: name the wheels it belongs to
            if b <= top:
                under = ", ".join(names[k] for k in wheels if round(1e3 * float(cmax[k]), 9) == b)
                ax.axhline(b, color="k", ls=("--", ":", "-.")[i % 3], lw=0.8,
                           label=f"bound c_max = eps_max h_c of {under} = {b:.1f} mm (eq 1)")
        beyond = [b for b in bounds if b > top]
        if beyond:  # in the legend, not on the axis
            ax.plot([], [], " ", label=f"bound c_max = eps_max h_c (eq 1) = {', '.join(f'{b:.0f}' for b in beyond)} mm, "
                                       "deeper than the axis")
        ax.set_xlabel("Distance along the path x [m]")
        ax.set_ylabel("Rut depth (settlement) [mm], positive down")
        ax.set_title(f"Track {int(t)} ({'y >= 0' if t == 0 else 'y < 0'}): rut after each wheel", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.16))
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
