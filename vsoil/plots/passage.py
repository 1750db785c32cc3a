"""Figures of the time-domain passage: rut profile, sinkage, contact force and ride."""

from __future__ import annotations

from matplotlib.figure import Figure


def passage_overview(ds, *, title=""):
    """Plot rut depth along the path, sinkage and contact force in time, raw and Wk-weighted sprung acceleration.

    Parameters
    ----------
    ds : xarray.Dataset
        Passage dataset.
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    from ..assessment import wk_filter  # scipy.signal: not for no_renderer's placeholder

    fig = Figure(figsize=(9.0, 6.5), layout="constrained")
    axs = fig.subplots(2, 2)
    t = ds["time"].values
    ax = axs[0, 0]
    ax.plot(ds["path_x"].values, 1e3 * ds["rut_depth"].values, "k-", lw=0.8)
    ax.set_xlabel("x along the path [m]")
    ax.set_ylabel("rut depth [mm] (down)")
    ax.set_title(f"rut: mean {1e3 * float(ds['rut_mean']):.2f} mm, max {1e3 * float(ds['rut_max']):.1f} mm",
                 fontsize=9)
    ax = axs[0, 1]
    y0 = float(ds["sinkage"].values[0])
    ax.plot(t, 1e3 * (ds["sinkage"].values - y0), "C3-", label="sinkage (compaction) since t = 0")
    ax.plot(t, 1e3 * (ds["soil_displacement"].values - y0), "C0-", lw=0.6,
            label="soil displacement under the tyre, same origin")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("[mm] (down)")
    ax.legend(fontsize=7)
    ax = axs[1, 0]
    ax.plot(t, 1e-3 * ds["contact_force"].values, "C2-", lw=0.6)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("dynamic contact force [kN]")
    ax = axs[1, 1]
    acc = ds["sprung_acceleration"].values
    fs = 1.0 / float(t[1] - t[0])
    ax.plot(t, acc, color="0.6", lw=0.6, label="sprung acceleration")
    ax.plot(t, wk_filter(acc, fs), "k-", lw=0.8, label="Wk weighted (ISO 2631-1)")
    if "a_w" in ds:
        ax.set_title(f"a_w = {float(ds['a_w']):.2f} m/s², VDV = {float(ds['vdv']):.2f} m/s^1.75",
                     fontsize=9)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("[m/s²]")
    ax.legend(fontsize=7)
    fig.suptitle(title or "Time-domain passage", fontsize=10)
    return fig


def no_renderer(message, size=(6.0, 3.5)):
    """Make a placeholder figure saying why no recording screenshot could be rendered.

    Parameters
    ----------
    message : str
        The reason.
    size : tuple of float, optional
        Figure size [in].

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = Figure(figsize=size, layout="constrained")
    ax = fig.add_subplot(1, 1, 1)
    ax.axis("off")
    ax.text(0.5, 0.5, "No recording screenshot:\n" + "\n".join(
        message[i:i + 70] for i in range(0, min(len(message), 350), 70)),
        ha="center", va="center", fontsize=9, wrap=True)
    return fig
