"""The package's figure style and saving, and the figures of the design search (Figs. 2-10).

Every function takes data that the package has already computed (arrays or DataFrames,
no model evaluation happens here) and returns a :class:`matplotlib.figure.Figure` drawn
in the single style :data:`robusthunt.paths.STYLE`.  :func:`save` writes a figure as PDF
(for LaTeX) and PNG (for the notebooks and the README).  The figures of the eigenvalue
analysis (Figs. 11-13, the mode shares) are in :mod:`robusthunt.paper.plots_stability`.

Units: design parameters in the paper's units (kpx, kpy, kncsx, kncsy [kN/mm]; csx, csy
[kN s/m]); speeds in km/h; frequencies in Hz; ζ = ``Re(s)/|s|`` dimensionless, negative =
stable.  Interval numbers 1-5 are the Min ... Max intervals of Table 2.
"""
from __future__ import annotations

import contextlib
from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from .. import paths
from ..analysis.thresholds import load_conditions
from ..names import INDEX_TEX as INDEX_SYMBOLS
from ..names import LEVELS
from ..names import PARAMETER_NAMES as PARAMS
from ..names import PARAMETER_TEX as SYMBOLS
from ..names import PARAMETER_UNIT as UNITS
from ..search.discrete import load_paper_counts

HUNTING_COLOUR = "#D55E00"
OTHER_COLOUR = "#0072B2"


def param_label(name: str, unit: bool = True, p_number: bool = False) -> str:
    """Axis label of a design parameter, e.g. ``$k_{px}$ (kN/mm)`` or ``p1 $k_{px}$``.

    Parameters
    ----------
    name : str
        The parameter (``PARAMS``).
    unit : bool, default True
        Append the unit.
    p_number : bool, default False
        Prefix p1 ... p6 (Fig. 3).

    Returns
    -------
    str
        The label (LaTeX).
    """
    lab = SYMBOLS[name]
    if p_number:
        lab = f"p{PARAMS.index(name) + 1}\n{lab}"
    return f"{lab} ({UNITS[name]})" if unit else lab


@contextlib.contextmanager
def style():
    """Context in which figures use ``robusthunt.mplstyle``.

    Yields
    ------
    None
        Nothing; the style holds inside the ``with`` block.
    """
    with plt.style.context(str(paths.STYLE)):
        yield


def use_style() -> None:
    """Make ``robusthunt.mplstyle`` the default for the rest of the session (notebooks)."""
    plt.style.use(str(paths.STYLE))


def save(fig: Figure, folder: str | Path, name: str, formats: Sequence[str] = ("pdf", "png")) -> list[Path]:
    """Write ``fig`` as ``folder/name.pdf`` and ``folder/name.png``; returns the paths.

    Parameters
    ----------
    fig : Figure
        The figure.
    folder : str | Path
        The output folder.
    name : str
        The file name without extension.
    formats : Sequence[str], default ('pdf', 'png')
        File formats.

    Returns
    -------
    list[Path]
        The paths written.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    with style():
        for ext in formats:
            p = folder / f"{name}.{ext}"
            meta = {"CreationDate": None} if ext == "pdf" else {"Software": None}
            fig.savefig(p, metadata=meta)
            out.append(p)
    return out


def finish(fig: Figure, folder: str | Path, name: str, display_dpi: int = 110) -> list[Path]:
    """Save ``fig`` (:func:`save`), show it once if running in IPython, and close it.

    The notebook shows a PNG at ``display_dpi`` (smaller than the saved one, so that the
    rendered notebooks stay light).

    Parameters
    ----------
    fig : Figure
        The figure.
    folder : str | Path
        The output folder.
    name : str
        The file name without extension.
    display_dpi : int, default 110
        Resolution of the shown PNG.

    Returns
    -------
    list[Path]
        The paths written.
    """
    out = save(fig, folder, name)
    try:
        from IPython import get_ipython
        from IPython.display import Image, display
        if get_ipython() is not None:
            import io
            buf = io.BytesIO()
            with style():
                fig.savefig(buf, format="png", dpi=display_dpi)
            display(Image(data=buf.getvalue(), format="png"))
    except ImportError:  # pragma: no cover - IPython is in the locked environment
        pass
    plt.close(fig)
    return out


# ----------------------------------------------------------------------------- helpers
def _check_rows(a, ncol: int, what: str) -> np.ndarray:
    a = np.asarray(a, float)
    if a.ndim != 2 or a.shape[1] != ncol:
        raise ValueError(f"{what} must have shape (n, {ncol}), got {a.shape}")
    return a


def _parallel(ax, values: np.ndarray, *, ylim=(0, 1), highlight: Mapping[str, Sequence[float]] | None = None,
              colour_values: np.ndarray | None = None, cmap="viridis", lw=0.6, alpha=None, p_numbers=True,
              colour: str | None = None):
    """Polylines of ``values`` (n, 6) over the six parameters on ``ax``: one colour
    (``colour``), or coloured by ``colour_values`` (default: by design)."""
    n = len(values)
    x = np.arange(6)
    if n:
        segs = np.stack([np.column_stack([x, row]) for row in values])
        a = alpha if alpha is not None else float(np.clip(4.0 / np.sqrt(n), 0.05, 0.9))
        if colour is not None:
            lc = LineCollection(segs, colors=colour, linewidths=lw, alpha=a)
        else:
            lc = LineCollection(segs, cmap=cmap, linewidths=lw, alpha=a)
            lc.set_array(np.asarray(colour_values if colour_values is not None else np.linspace(0, 1, n), float))
        ax.add_collection(lc)
    for k, (name, row) in enumerate((highlight or {}).items()):
        ax.plot(x, row, color="black", lw=1.6, ls=["-", "--", ":", "-."][k % 4], marker="o", ms=2.5, label=name,
                zorder=5)
    ax.set_xlim(-0.2, 5.2)
    ax.set_ylim(*ylim)
    ax.set_xticks(x)
    ax.set_xticklabels([param_label(p, unit=False, p_number=p_numbers) for p in PARAMS])
    ax.grid(axis="y", alpha=0.3)
    ax.grid(axis="x", alpha=0.8, color="0.5")
    if highlight:
        ax.legend(loc="upper right", ncols=len(highlight), fontsize=6.5, frameon=True, framealpha=0.85,
                  edgecolor="none")
    return ax


# ----------------------------------------------------------------------------- Fig. 3
def design_results(normalised, polylines: pd.DataFrame, title_a: str | None = None, colour=None,
                   colour_label: str = "") -> Figure:
    """Fig. 3: (a) normalised parameters of the passing designs, (b) their discrete polylines.

    Parameters
    ----------
    normalised : array_like
        (n, 6) designs mapped to [0, 1] per parameter (0 = lower end of the Table 2 range, 1 = upper end).
    polylines : pd.DataFrame
        one row per distinct 6-tuple of intervals, columns ``PARAMS`` (1-5)
        and ``count`` (number of passing designs with that tuple).
    title_a : str | None, default None
        Title of panel (a); default the number of designs.
    colour : array_like or None
        Optional value per design (e.g. its ζ_norm) that colours the polylines of (a), with a colour bar
        labelled ``colour_label``; the lowest values are drawn on top.  Default: one colour per design.
    colour_label : str, default ''
        Label of that colour bar.

    Returns
    -------
    Figure
        The figure.
    """
    values = _check_rows(normalised, 6, "normalised")
    with style():
        fig, (a, b) = plt.subplots(1, 2, figsize=(6.5, 2.7))
        if colour is not None and len(values):
            c = np.asarray(colour, float)
            if c.shape != (len(values),):
                raise ValueError(f"colour must have one value per design ({len(values)}), got shape {c.shape}")
            order = np.argsort(-c, kind="stable")
            _parallel(a, values[order], colour_values=c[order], cmap="viridis")
            sm = matplotlib.cm.ScalarMappable(norm=matplotlib.colors.Normalize(c.min(), c.max()), cmap="viridis")
            cb = fig.colorbar(sm, ax=a, pad=0.01, aspect=30)
            cb.set_label(colour_label)
        else:
            _parallel(a, values)
        a.set_ylabel("normalised value (0 = min, 1 = max of range)")
        a.set_title(title_a or f"(a) {len(values)} passing designs")
        counts = polylines["count"].to_numpy(float) if len(polylines) else np.zeros(0)
        order = np.argsort(counts, kind="stable")
        if len(polylines):
            tuples = polylines[list(PARAMS)].to_numpy(float)[order]
            counts = counts[order]
            segs = np.stack([np.column_stack([np.arange(6), row]) for row in tuples])
            single = counts <= 1
            if single.any():  # polylines that occur once: thin grey background
                b.add_collection(LineCollection(segs[single], colors="0.55", linewidths=0.5,
                                                alpha=float(np.clip(4.0 / np.sqrt(single.sum()), 0.08, 0.6))))
            many = ~single
            if many.any():
                top = max(counts.max(), 2)
                norm = matplotlib.colors.Normalize(vmin=2, vmax=top)
                lc = LineCollection(segs[many], cmap="plasma_r", norm=norm, alpha=0.85,
                                    linewidths=0.8 + 2.4 * (counts[many] - 2) / max(top - 2, 1))
                lc.set_array(counts[many])
                b.add_collection(lc)
                cb = fig.colorbar(lc, ax=b, pad=0.01, aspect=30)
                cb.set_label("occurrences of the polyline (grey: once)")
        b.set_xlim(-0.2, 5.2)
        b.set_ylim(0.7, 5.3)
        b.set_xticks(np.arange(6))
        b.set_xticklabels([param_label(p, unit=False, p_number=True) for p in PARAMS])
        b.set_yticks(range(1, 6))
        b.set_yticklabels([f"{k} {lev}" for k, lev in enumerate(LEVELS, 1)])
        b.set_ylabel("discrete interval (Table 2)")
        b.grid(axis="x", alpha=0.8, color="0.5")
        b.set_title(f"(b) {len(polylines)} distinct discrete polylines")
    return fig


# ----------------------------------------------------------------------------- Figs. 4, 5, 10
def bar3d_counts(counts, x_param: str, y_param: str, outer_param: str, title: str | None = None) -> Figure:
    """Figs. 4, 5, 10: 3-D bar histograms of passing designs per interval pair.


    One 3-D panel per interval of ``outer_param`` (same vertical scale), and a sixth panel
    with the total count per interval of ``outer_param``.

    Parameters
    ----------
    counts : array_like
        (5, 5, 5) integer array; ``counts[k, i, j]`` = designs with ``outer_param`` in interval k+1,
        ``x_param`` in interval i+1 and ``y_param`` in interval j+1.
    x_param, y_param, outer_param : str
        Parameter names (``PARAMS``).
    title : str | None, default None
        Figure title.

    Returns
    -------
    Figure
        The figure.
    """
    c = np.asarray(counts)
    if c.shape != (5, 5, 5):
        raise ValueError(f"counts must have shape (5, 5, 5), got {c.shape}")
    zmax = max(int(c.max()), 1)
    xi, yi = np.meshgrid(np.arange(1, 6), np.arange(1, 6), indexing="ij")
    cmap = plt.get_cmap("viridis")
    with style():
        fig = plt.figure(figsize=(6.5, 4.3), layout="constrained")
        for k in range(5):
            ax = fig.add_subplot(2, 3, k + 1, projection="3d")
            h = c[k].ravel().astype(float)
            colours = cmap(h / zmax)
            ax.bar3d(xi.ravel() - 0.35, yi.ravel() - 0.35, np.zeros(25), 0.7, 0.7, h, color=colours,
                     shade=True, edgecolor="0.3", linewidth=0.2)
            ax.set_zlim(0, zmax)
            ax.set_xticks(range(1, 6))
            ax.set_yticks(range(1, 6))
            ax.tick_params(labelsize=6, pad=-2)
            ax.set_xlabel(f"{SYMBOLS[x_param]} interval", fontsize=7, labelpad=-6)
            ax.set_ylabel(f"{SYMBOLS[y_param]} interval", fontsize=7, labelpad=-6)
            ax.set_title(f"{SYMBOLS[outer_param]} interval {k + 1} ({LEVELS[k]}): {int(c[k].sum())}", fontsize=7.5)
            ax.view_init(elev=28, azim=-55)
            ax.set_box_aspect((1, 1, 0.8), zoom=0.9)
        ax = fig.add_subplot(2, 3, 6)
        totals = c.sum(axis=(1, 2))
        ax.bar(np.arange(1, 6), totals, color=cmap(0.45), width=0.7)
        for k, t in enumerate(totals, 1):
            ax.annotate(str(int(t)), (k, t), ha="center", va="bottom", fontsize=6.5)
        ax.set_xticks(range(1, 6))
        ax.set_xlabel(f"{SYMBOLS[outer_param]} interval")
        ax.set_ylabel("passing designs")
        ax.set_title(f"total per {SYMBOLS[outer_param]} interval", fontsize=7.5)
        ax.set_ylim(0, max(totals.max(), 1) * 1.15)
        fig.suptitle((title + ": " if title else "") + "bar height = number of passing designs in the cell",
                     fontsize=8)
    return fig


# ----------------------------------------------------------------------------- Fig. 6
def index_boxplots(groups: Mapping[str, pd.DataFrame],
                   thresholds: Mapping[str, tuple[float, float]] | None = None) -> Figure:
    """Fig. 6: box plots of the four indices, one box per single-index condition.

    Parameters
    ----------
    groups : Mapping[str, pd.DataFrame]
        ordered mapping label -> DataFrame with columns zeta_low, zeta_norm,
        std_par, std_lambda (the designs of that condition).
    thresholds : Mapping[str, tuple[float, float]] | None, default None
        optional index -> (min, max) of Table 1, drawn as dotted lines.

    Returns
    -------
    Figure
        The figure.
    """
    names = list(INDEX_SYMBOLS)
    labels = list(groups)
    with style():
        fig, axes = plt.subplots(1, 4, figsize=(6.5, 2.4))
        for ax, idx in zip(axes, names):
            data = [np.asarray(groups[g][idx], float) for g in labels]
            data = [d[np.isfinite(d)] for d in data]
            pos = np.arange(1, len(labels) + 1)
            nonempty = [i for i, d in enumerate(data) if len(d)]
            if nonempty:
                bp = ax.boxplot([data[i] for i in nonempty], positions=pos[nonempty], widths=0.55, patch_artist=True,
                                flierprops={"marker": "+", "markersize": 3, "markeredgecolor": "0.4"},
                                medianprops={"color": "black", "linewidth": 1.0})
                for patch, i in zip(bp["boxes"], nonempty):
                    patch.set_facecolor(plt.rcParams["axes.prop_cycle"].by_key()["color"][i % 8])
                    patch.set_alpha(0.55)
            for i, d in enumerate(data):
                if not len(d):
                    ax.annotate("none", (pos[i], 0.5), xycoords=("data", "axes fraction"), ha="center", fontsize=6)
            if thresholds and idx in thresholds:
                for bound in thresholds[idx]:
                    if bound is not None and np.isfinite(bound):
                        ax.axhline(bound, color="0.3", ls=":", lw=0.8)
            ax.set_xticks(pos)
            ax.set_xticklabels(labels, rotation=0)
            ax.set_title(INDEX_SYMBOLS[idx])
            ax.set_xlim(0.4, len(labels) + 0.6)
        axes[0].set_ylabel("index value (-)")
        fig.supxlabel("single-index condition", fontsize=8)
    return fig


# ----------------------------------------------------------------------------- Figs. 7-9
def paper_count(title: str) -> int | None:
    """The paper's count of designs of the single-index condition a title names first.

    Parameters
    ----------
    title : str
        A figure title that starts with a condition's name (``"First Condition, ..."``,
        the names of ``robusthunt/data/paper/single_index_conditions.csv``).

    Returns
    -------
    int or None
        Its published count (``robusthunt/data/paper/counts.csv``); None when the title names
        no condition.
    """
    counts = load_paper_counts().set_index("condition")["paper_count"]
    for c in load_conditions():
        if title.startswith(c.name) and c.number in counts.index:
            return int(counts[c.number])
    return None


def condition_designs(normalised, bins, highlight: Mapping[str, Sequence[float]] | None = None,
                      title: str = "", published: int | None = None) -> Figure:
    """Figs. 7-9: the passing designs of one single-index condition and their distribution.

    (a) polylines, titled with our count and the paper's ("691 designs (paper: 39)");
    (b) number of designs per interval of each parameter (a 5 × 6 grid).

    Parameters
    ----------
    normalised : array_like
        (n, 6) designs of the condition, normalised to [0, 1] per parameter.
    bins : array_like
        (n, 6) their interval numbers 1-5.
    highlight : Mapping[str, Sequence[float]] | None, default None
        name -> normalised 6-vector drawn in black (the paper's typical sets).
    title : str, default ''
        Figure title.
    published : int, optional
        The paper's count of the condition; default :func:`paper_count` of ``title`` (none
        shown when the title names no condition).

    Returns
    -------
    Figure
        The figure.
    """
    values = _check_rows(normalised, 6, "normalised")
    b = np.asarray(bins, int).reshape(-1, 6)
    published = published if published is not None else paper_count(title)
    if len(b) != len(values):
        raise ValueError("normalised and bins must have the same number of rows")
    grid = np.array([[np.sum(b[:, p] == k) for p in range(6)] for k in range(1, 6)])
    with style():
        fig, (a, h) = plt.subplots(1, 2, figsize=(6.5, 2.7), width_ratios=(1.15, 1))
        _parallel(a, values, highlight=highlight, lw=0.8, colour="#56B4E9")
        a.set_ylabel("normalised value (0 = min, 1 = max of range)")
        paper = f" (paper: {published:,})" if published is not None else ""
        a.set_title(f"(a) {len(values):,} designs{paper}{': ' + title if title else ''}")
        im = h.imshow(grid, origin="lower", cmap="Blues", aspect="auto", vmin=0, vmax=max(grid.max(), 1),
                      extent=(-0.5, 5.5, 0.5, 5.5))
        for k in range(5):
            for p in range(6):
                v = grid[k, p]
                h.text(p, k + 1, str(v), ha="center", va="center", fontsize=6.5,
                       color="white" if v > 0.6 * max(grid.max(), 1) else "black")
        h.set_xticks(range(6))
        h.set_xticklabels([param_label(p, unit=False, p_number=True) for p in PARAMS])
        h.set_yticks(range(1, 6))
        h.set_yticklabels([f"{k} {lev}" for k, lev in enumerate(LEVELS, 1)])
        h.set_ylabel("discrete interval (Table 2)")
        h.grid(False)
        h.set_title("(b) designs per interval")
        cb = fig.colorbar(im, ax=h, pad=0.01, aspect=30)
        cb.set_label("number of designs")
    return fig


# ----------------------------------------------------------------------------- Fig. 2 (counts)
def search_funnel(stages: pd.DataFrame, n_sets: int) -> Figure:
    """The sequential filter of Fig. 2 as numbers: designs reaching and passing each index.

    Parameters
    ----------
    stages : pd.DataFrame
        one row per stage in evaluation order, columns stage (index name),
        reached, passed (:func:`robusthunt.search.doe.stage_counts`).
    n_sets : int
        designs drawn.

    Returns
    -------
    Figure
        The figure.
    """
    with style():
        fig, ax = plt.subplots(figsize=(6.5, 1.9))
        names = ["drawn"] + [INDEX_SYMBOLS[s] for s in stages["stage"]]
        vals = [n_sets] + [int(p) for p in stages["passed"]]
        y = np.arange(len(names))[::-1]
        ax.barh(y, vals, color=[OTHER_COLOUR] + [HUNTING_COLOUR if i == len(vals) - 2 else "#56B4E9"
                                                 for i in range(len(vals) - 1)], height=0.65)
        for yi, v in zip(y, vals):
            ax.annotate(f"{v:,} ({100 * v / max(n_sets, 1):.1f} %)", (v, yi), xytext=(3, 0), textcoords="offset points",
                        va="center", fontsize=7)
        ax.set_yticks(y)
        ax.set_yticklabels(["designs drawn"]
                           + [f"pass {n}" + (" and all before" if i else "") for i, n in enumerate(names[1:])])
        ax.set_xlabel("number of designs")
        ax.set_xlim(0, n_sets * 1.25)
        ax.grid(axis="y", visible=False)
    return fig


__all__ = ["PARAMS", "SYMBOLS", "UNITS", "INDEX_SYMBOLS", "LEVELS", "param_label", "style", "use_style", "save",
           "finish", "design_results", "bar3d_counts", "index_boxplots", "condition_designs", "search_funnel",
           "HUNTING_COLOUR", "OTHER_COLOUR"]
