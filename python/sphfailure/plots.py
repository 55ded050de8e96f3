"""Matplotlib figures of SPH-FAILURE snapshots (Agg backend, PNG/PDF/SVG files).

* :func:`scatter_frame` -- 2-D scatter of the nodes of a frame coloured by a
  column (density, damage, strain, ...), or by fragment id with a categorical
  colormap (``color="fragment"`` computes the fragments of the frame).
* :func:`plot_mass_distributions` -- cumulative fragment mass distributions of
  several runs on one plot, with an optional vertical marker, e.g. the
  Grady-Kipp size converted to a mass with :func:`grady_kipp_marker_mass`.

Figures are built on a :class:`~matplotlib.backends.backend_agg.FigureCanvasAgg`
without pyplot, so the global matplotlib backend is left alone.  Every
function writes the figure to ``output`` (format from the file extension) when
given and returns the :class:`matplotlib.figure.Figure`.
"""

from __future__ import annotations

import numpy as np

__all__ = ["scatter_frame", "fragment_colors", "plot_mass_distributions",
           "grady_kipp_marker_mass", "format_time", "axis_label", "frame_title"]

FAILED_COLOR = (0.82, 0.82, 0.82, 1.0)


def format_time(t, units="si"):
    """A simulated time for a title: ``"t = 37.5 us"`` (seconds of the si and cgs
    unit styles in s, ms, us or ns by magnitude; ps / fs for metal / real)."""
    units = (units or "si").lower()
    if units in ("si", "cgs"):
        for scale, name in ((1.0, "s"), (1e-3, "ms"), (1e-6, "us"), (1e-9, "ns")):
            if abs(t) >= scale or name == "ns":
                return f"t = {t / scale:.4g} {name}"
    unit = {"metal": "ps", "real": "fs"}.get(units)
    return f"t = {t:.4g}" + (f" {unit}" if unit else "")


def axis_label(column, units="si"):
    """``"x (m)"``: a dump column with the unit of its quantity in the LAMMPS
    unit style ``units`` (the bare name when the quantity is unknown or a
    pure number)."""
    from .catalog import column_quantity, unit_of

    u = unit_of(column_quantity(column), units)
    return f"{column} ({u})" if u and u != "1" else column


def _figure(figsize):
    """A Figure on an Agg canvas, independent of pyplot and of the global backend."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    return fig, fig.add_subplot(1, 1, 1)


def fragment_colors(frag_ids, cmap="tab20"):
    """RGBA colour per node for fragment ids: one categorical colour per fragment
    (cycling through the colours of ``cmap``, fragments ordered by id), failed nodes
    (id 0) grey.  Returns ``(colors (N, 4), number of fragments)``."""
    import matplotlib

    frag_ids = np.asarray(frag_ids)
    uniq = np.unique(frag_ids[frag_ids > 0])
    cm = matplotlib.colormaps[cmap]
    if hasattr(cm, "colors") and cm.N <= 32:  # qualitative map: its own colours
        palette = np.asarray(cm.colors, dtype=float)
    else:  # continuous map: 20 well separated samples
        palette = cm(np.linspace(0.0, 1.0, 20))
    if cmap == "tab20":  # dark shades first, then the light ones: neighbours differ more
        palette = np.concatenate([palette[0::2], palette[1::2]])
    palette = np.column_stack([palette[:, :3], np.ones(len(palette))])
    colors = np.tile(np.array(FAILED_COLOR), (len(frag_ids), 1))
    if len(uniq):
        rank = np.searchsorted(uniq, frag_ids[frag_ids > 0])
        colors[frag_ids > 0] = palette[rank % len(palette)]
    return colors, len(uniq)


def scatter_frame(frame, color="rho", output=None, x="x", y="y", cmap=None, categorical=None,
                  size=None, vmin=None, vmax=None, title=None, fragment_kwargs=None,
                  figsize=(8, 4.5), dpi=150, equal=True, units=None):
    """2-D scatter of the nodes of ``frame`` coloured by column ``color``.

    Axes and colour bar are labelled with the units of their columns in the
    LAMMPS unit style ``units`` (default: the frame's ``ITEM: UNITS``, else
    ``si``); the default title names the colour column and the frame's
    simulated time (the step when the frame has no time).

    ``color="fragment"`` (when the frame has no such column) computes the
    fragment ids with :func:`sphfailure.fragments.analyse_frame`
    (``fragment_kwargs`` passed on).  Fragment ids are drawn with a
    categorical colormap (``tab20`` by default; failed nodes grey);
    ``categorical=True`` forces that for any integer-valued column.
    ``size``: marker size in points^2 (default from the number of nodes).
    """
    from .dumps import DumpColumnError

    if units is None:
        units = getattr(frame, "units", None) or "si"
    for c in (x, y):
        if c not in frame:
            raise DumpColumnError(getattr(frame, "path", "<frame>"), c,
                                  getattr(frame, "columns", tuple(frame)), "axis of the plot")
    if color in frame:
        values = np.asarray(frame[color])
    elif color in ("fragment", "fragments"):
        from .fragments import analyse_frame

        values, _ = analyse_frame(frame, **(fragment_kwargs or {}))
    else:
        raise DumpColumnError(getattr(frame, "path", "<frame>"), color,
                              getattr(frame, "columns", tuple(frame)),
                              "colour column ('fragment' computes fragment ids)")
    if categorical is None:
        categorical = color.lower().startswith("frag") or "fragment" in color.lower()
    n = len(values)
    if size is None:
        size = float(np.clip(2.0e4 / max(n, 1), 0.2, 30.0))
    fig, ax = _figure(figsize)
    xs, ys = np.asarray(frame[x]), np.asarray(frame[y])
    if categorical:
        cols, nfrag = fragment_colors(values, cmap or "tab20")
        ax.scatter(xs, ys, c=cols, s=size, linewidths=0)
        ax.text(0.01, 0.99, f"{nfrag} fragments", transform=ax.transAxes, va="top",
                fontsize=9)
    else:
        sc = ax.scatter(xs, ys, c=values.astype(float), s=size, linewidths=0,
                        cmap=cmap or "viridis", vmin=vmin, vmax=vmax)
        fig.colorbar(sc, ax=ax, label=axis_label(color, units))
    ax.set_xlabel(axis_label(x, units))
    ax.set_ylabel(axis_label(y, units))
    if equal:
        ax.set_aspect("equal", adjustable="datalim")
    if title is None:
        title = frame_title(frame, color, units)
    ax.set_title(title)
    fig.tight_layout()
    if output is not None:
        fig.savefig(output, dpi=dpi)
    return fig


def frame_title(frame, what, units=None):
    """``"<what>, t = 37.5 us"`` from the frame's simulated time, or
    ``"<what>, step N"`` when the frame has none."""
    if units is None:
        units = getattr(frame, "units", None) or "si"
    t = getattr(frame, "time", None)
    if t is not None:
        return f"{what}, {format_time(t, units)}"
    step = getattr(frame, "step", None)
    return f"{what}" + (f", step {step}" if step is not None else "")


def grady_kipp_marker_mass(size, factor, power=1.0):
    """Mass marking a Grady-Kipp size on a mass axis: ``factor * size**power``.

    E.g. a 2-D rod of width w and thickness t: ``factor = rho0 * w * t``,
    ``power = 1``; a 3-D cube of the size: ``factor = rho0``, ``power = 3``.
    """
    return float(factor) * float(size) ** float(power)


def plot_mass_distributions(runs, output=None, marker=None, marker_label=None, normalise=False,
                            logx=True, title=None, xlabel=None, figsize=(6.5, 4.5), dpi=150,
                            mass_unit=None):
    """Cumulative mass distributions of several runs on one plot.

    ``runs``: sequence of ``(label, masses, fractions)`` (as returned by
    :func:`sphfailure.fragments.cumulative_mass_distribution`), or of
    ``(label, FragmentTable)``, or ``(label, masses, fractions, total_mass)``.
    Drawn as step functions.  ``normalise``
    divides each run's masses by its total mass (the marker by the first
    run's total).  ``marker``: a mass (same units as the x axis before
    normalisation) drawn as a vertical dashed line.  ``mass_unit`` (e.g.
    ``"kg"``) labels the mass axis when the masses are not normalised.
    """
    fig, ax = _figure(figsize)
    first_total = None
    for run in runs:
        total = None
        if len(run) == 2:
            label, table = run
            m, F = table.cumulative_mass_distribution()
            total = float(table.total_mass)
        elif len(run) in (3, 4):
            label, m, F = run[:3]
            m, F = np.asarray(m, dtype=float), np.asarray(F, dtype=float)
            if len(run) == 4:
                total = float(run[3])
        else:
            raise ValueError("each run must be (label, FragmentTable), (label, masses, "
                             "fractions) or (label, masses, fractions, total_mass)")
        if normalise:
            if total is None:
                raise ValueError(f"run '{label}': normalise needs the total mass; pass "
                                 "(label, masses, fractions, total_mass) or a FragmentTable")
            m = m / total
        if first_total is None:
            first_total = total
        xs = np.concatenate([[m[0] if len(m) else 0.0], m])
        ys = np.concatenate([[0.0], F])
        ax.step(xs, ys, where="post", label=label)
    if marker is not None:
        mk = float(marker) / (first_total if normalise and first_total else 1.0)
        ax.axvline(mk, color="k", ls="--", lw=1,
                   label=marker_label if marker_label is not None else "marker")
    if logx:
        ax.set_xscale("log")
    ax.set_xlabel(xlabel or ("fragment mass / total mass" if normalise else
                             "fragment mass" + (f" ({mass_unit})" if mass_unit else "")))
    ax.set_ylabel("cumulative mass fraction")
    ax.set_ylim(0, 1.05)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    if output is not None:
        fig.savefig(output, dpi=dpi)
    return fig
