"""Figures of the eigenvalue analysis (Figs. 11-13 and notebook 01), from computed data.

:func:`root_loci` draws the root loci of the typical sets over speed or conicity (Figs. 11,
12), :func:`zeta_contours` their hunting-ζ maps over speed and conicity (Fig. 13),
:func:`mode_shares` the kinetic-energy shares of each mode of one design (notebook 01).
No model evaluation happens here; the figures are drawn in the package style of
:mod:`robusthunt.paper.plots`.

Units: speeds in km/h; frequencies in Hz; conicity and ζ = ``Re(s)/|s|`` dimensionless,
negative = stable.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from .plots import HUNTING_COLOUR, OTHER_COLOUR, style


# ----------------------------------------------------------------------------- Figs. 11, 12
def _label_panels(axes, n_used: int, xlabel: str, ylabel: str) -> None:
    """Hide the unused panels of a grid; label the bottom row and the left column."""
    for ax in axes.flat[n_used:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel(xlabel)
    for ax in axes[:, 0]:
        ax.set_ylabel(ylabel)


def root_loci(loci: Mapping[str, pd.DataFrame], by: str, *, marker: str = "+", f_max_hz: float = 15.0,
              zeta_range: tuple[float, float] = (-0.7, 0.15), ncols: int = 3) -> Figure:
    """Figs. 11 and 12: root loci of each design, ζ on x, damped frequency on y.

    The rule's hunting mode at each step is drawn in orange, the other modes in blue.

    Parameters
    ----------
    loci : Mapping[str, pd.DataFrame]
        set name -> long DataFrame from :func:`robusthunt.model.stability.root_locus_speed`
        or :func:`~robusthunt.model.stability.root_locus_conicity` (columns ``by``, zeta,
        freq_hz, hunting).
    by : str
        ``"speed_kmh"`` (Fig. 11) or ``"conicity"`` (Fig. 12); the marker size grows
        with it, as in the paper.
    marker : str, default '+'
        ``"+"`` (Fig. 11) or ``"o"`` (Fig. 12).
    f_max_hz : float, default 15.0
        modes above this frequency are not drawn.
    zeta_range : tuple[float, float], default (-0.7, 0.15)
        x-axis limits.
    ncols : int, default 3
        Panels per row.

    Returns
    -------
    Figure
        The figure.
    """
    if by not in ("speed_kmh", "conicity"):
        raise ValueError(f"by must be 'speed_kmh' or 'conicity', got {by!r}")
    names = list(loci)
    nrows = int(np.ceil(len(names) / ncols))
    what = "speed" if by == "speed_kmh" else "conicity"
    with style():
        fig, axes = plt.subplots(nrows, ncols, figsize=(6.5, 2.3 * nrows + 0.3), sharex=True, sharey=True,
                                 squeeze=False)
        for ax, name in zip(axes.flat, names):
            df = loci[name]
            df = df[(df["freq_hz"] <= f_max_hz) & (df["freq_hz"] > 0)]
            p = df[by].to_numpy(float)
            lo, hi = float(np.min(p)), float(np.max(p))
            size = 3 + 30 * (p - lo) / max(hi - lo, 1e-12)
            hunt = df["hunting"].to_numpy(bool)
            face = "none" if marker == "o" else None
            for mask, colour, label in ((~hunt, OTHER_COLOUR, "other modes"), (hunt, HUNTING_COLOUR, "hunting mode")):
                kw = {"facecolors": "none", "edgecolors": colour} if face == "none" else {"c": colour}
                ax.scatter(df["zeta"].to_numpy()[mask], df["freq_hz"].to_numpy()[mask], s=size[mask], marker=marker,
                           linewidths=0.6, alpha=0.8, label=label, **kw)
            ax.axvline(0, color="black", lw=0.7)
            ax.set_xlim(*zeta_range)
            ax.set_ylim(0, f_max_hz)
            ax.set_title(name)
        _label_panels(axes, len(names), r"$\zeta$ = Re($s$)/|$s$| (-)", "damped frequency (Hz)")
        rng = (f"{lo:g}-{hi:g} km/h" if by == "speed_kmh" else f"{lo:g}-{hi:g}")
        h, l = axes.flat[0].get_legend_handles_labels()
        fig.legend(h, l, loc="outside lower center", ncols=2, title=f"larger symbol = larger {what} ({rng})",
                   title_fontsize=7)
    return fig


# ----------------------------------------------------------------------------- Fig. 13
def zeta_contours(maps: Mapping[str, np.ndarray], speeds_kmh, conicities, *, ncols: int = 3,
                  levels: Sequence[float] | None = None,
                  marks: Sequence[tuple[float, float]] = ((200.0, 0.05), (350.0, 0.17))) -> Figure:
    """Fig. 13: contours of the hunting ζ over equivalent conicity (x) and speed (y).

    White areas: no mode fits the hunting rule (ζ undefined).

    Parameters
    ----------
    maps : Mapping[str, np.ndarray]
        set name -> (len(speeds_kmh), len(conicities)) array from
        :func:`robusthunt.model.stability.zeta_map`.
    speeds_kmh : array_like
        Speeds of the maps, km/h.
    conicities : array_like
        Equivalent conicities of the maps.
    ncols : int, default 3
        Panels per row.
    levels : Sequence[float] | None, default None
        contour levels of ζ (a common colour scale for every panel); the ζ = 0
        line (stability boundary) is drawn in black; thin lines every 0.1.
    marks : Sequence[tuple[float, float]], optional
        (speed [km/h], conicity) points marked with a cross (default: the
        conditions of ζ_low and ζ_norm in Table 1).

    Returns
    -------
    Figure
        The figure.
    """
    v = np.asarray(speeds_kmh, float)
    lam = np.asarray(conicities, float)
    names = list(maps)
    for n in names:
        if np.shape(maps[n]) != (len(v), len(lam)):
            raise ValueError(f"map {n!r} has shape {np.shape(maps[n])}, expected {(len(v), len(lam))}")
    allz = np.concatenate([np.ravel(maps[n]) for n in names])
    allz = allz[np.isfinite(allz)]
    if levels is None:
        lo = max(np.floor(np.percentile(allz, 2) * 20) / 20, -0.8) if len(allz) else -0.5
        hi = np.ceil(max(allz.max(), 0.05) * 20) / 20 if len(allz) else 0.1
        levels = np.round(np.arange(lo, hi + 1e-9, 0.05), 3)
    nrows = int(np.ceil(len(names) / ncols))
    with style():
        fig, axes = plt.subplots(nrows, ncols, figsize=(6.5, 2.2 * nrows + 0.2), sharex=True, sharey=True,
                                 squeeze=False)
        cs = None
        for ax, name in zip(axes.flat, names):
            z = np.asarray(maps[name], float)
            norm = matplotlib.colors.TwoSlopeNorm(vmin=min(levels[0], -1e-3), vcenter=0.0, vmax=max(levels[-1], 1e-3))
            cs = ax.contourf(lam, v, z, levels=levels, cmap="RdBu_r", norm=norm, extend="both")
            ax.contour(lam, v, z, levels=[l for l in levels if abs(l) > 1e-12 and round(l * 20) % 2 == 0],
                       colors="0.3", linewidths=0.3)
            if np.nanmin(z) < 0 < np.nanmax(z):
                ax.contour(lam, v, z, levels=[0.0], colors="black", linewidths=1.3)
            for (pv, pl) in marks:
                ax.plot(pl, pv, marker="x", color="black", ms=4, mew=1.0)
            ax.set_title(name)
            ax.grid(False)
        _label_panels(axes, len(names), r"equivalent conicity $\lambda_e$ (-)", r"speed $v$ (km/h)")
        if cs is not None:
            cb = fig.colorbar(cs, ax=axes, shrink=0.9, pad=0.01, aspect=35)
            cb.set_label(r"hunting $\zeta$ (-); black line: $\zeta$ = 0; $\times$: Table 1 conditions")
    return fig


# ----------------------------------------------------------------------------- modes (notebook 01)
def mode_shares(table: pd.DataFrame, title: str = "") -> Figure:
    """Kinetic-energy shares (wheelsets, frames, carbody) of each mode, with f and ζ.

    Parameters
    ----------
    table : pd.DataFrame
        one row per mode, columns freq_hz, zeta, share_wheelset, share_frame,
        share_carbody and hunting (bool), ordered as they should appear.
    title : str, default ''
        Figure title.

    Returns
    -------
    Figure
        The figure.
    """
    groups = ("wheelset", "frame", "carbody")
    with style():
        fig, ax = plt.subplots(figsize=(6.5, 2.6))
        x = np.arange(len(table))
        bottom = np.zeros(len(table))
        for g in groups:
            vals = table[f"share_{g}"].to_numpy(float)
            ax.bar(x, vals, bottom=bottom, width=0.75, label=f"{g}s" if g != "carbody" else g)
            bottom += vals
        labels = [f"{f:.2f} Hz\n{z:+.2f}" + ("\nhunting" if h else "")
                  for f, z, h in zip(table["freq_hz"], table["zeta"], table["hunting"])]
        ax.set_xticks(x)
        ax.set_xticklabels(labels, fontsize=5.5)
        ax.set_ylabel("kinetic-energy share (-)")
        ax.set_xlabel(r"mode: damped frequency, $\zeta$")
        ax.set_ylim(0, 1.0)
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, 1.18), ncols=3)
        if title:
            ax.set_title(title, pad=16)
    return fig
