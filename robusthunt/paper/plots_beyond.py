"""Figures of notebook 05 (beyond the paper): Sobol' bars, the std(ζ_par) sample check,
evaluations-to-K curves, hypervolume curves, the Pareto front and the Table 2 interval
shares of DOE vs NSGA-II.

Every function takes results already computed by :mod:`robusthunt.beyond.gsa` /
:mod:`robusthunt.beyond.moo` (no model evaluation here) and returns a Figure in the package style
(``robusthunt.mplstyle``, the style helpers of :mod:`robusthunt.paper.plots`); save with
:func:`robusthunt.paper.plots.finish` / ``save``.
Units: design parameters in the paper's units; indices dimensionless.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from .plots import INDEX_SYMBOLS, LEVELS, PARAMS, SYMBOLS, style

METHOD_COLOURS = {"DOE": "#0072B2", "NSGA-II": "#D55E00"}


def _colour(label: str) -> str:
    for k, c in METHOD_COLOURS.items():
        if label.startswith(k):
            return c
    return "#555555"


def sobol_bars(sobol: pd.DataFrame, outputs: Sequence[str] | None = None) -> Figure:
    """One panel per output: S1 and ST of each parameter as bars with their ± conf intervals.

    ``sobol``: the frame of :func:`robusthunt.beyond.gsa.sobol_indices` / ``vehicle_sobol``.

    Parameters
    ----------
    sobol : pd.DataFrame
        The frame of :func:`robusthunt.beyond.gsa.sobol_indices` / ``vehicle_sobol``.
    outputs : Sequence[str] | None, default None
        The outputs to draw; ``None`` for all, in the frame's order.

    Returns
    -------
    Figure
        The figure.
    """
    outputs = list(outputs) if outputs is not None else list(dict.fromkeys(sobol["output"]))
    with style():
        fig, axes = plt.subplots(1, len(outputs), figsize=(3.0 * len(outputs), 2.8), sharey=True, squeeze=False)
        for ax, out in zip(axes[0], outputs):
            g = sobol[sobol["output"] == out].set_index("parameter")
            names = [p for p in PARAMS if p in g.index] or list(g.index)
            g = g.loc[names]
            x = np.arange(len(names))
            ax.bar(x - 0.2, g["S1"], 0.38, yerr=g["S1_conf"], capsize=2, label="first order $S_1$", color="#56B4E9")
            ax.bar(x + 0.2, g["ST"], 0.38, yerr=g["ST_conf"], capsize=2, label="total $S_T$", color="#E69F00")
            ax.set_xticks(x, [SYMBOLS.get(n, n) for n in names], rotation=45)
            ax.axhline(0, color="k", lw=0.6)
            ax.set_title(INDEX_SYMBOLS.get(out, out))
        axes[0, 0].set_ylabel("Sobol' index (-)")
        axes[0, 0].legend(loc="upper left", fontsize="small")
    return fig


def std_par_check(frames: Mapping[int, pd.DataFrame], full: int, thresholds: Sequence[float] = (0.045, 0.035)
                  ) -> Figure:
    """std(ζ_par) with reduced vs ``full`` samples, one panel per reduced sample size.

    ``frames``: {reduced sample size: frame of :func:`robusthunt.beyond.gsa.compare_std_par_samples`};
    the diagonal and the thresholds (dashed) are drawn.

    Parameters
    ----------
    frames : Mapping[int, pd.DataFrame]
        Reduced sample size → frame of :func:`robusthunt.beyond.gsa.compare_std_par_samples`.
    full : int
        The full sample size.
    thresholds : Sequence[float], default (0.045, 0.035)
        The std(ζ_par) cut-offs drawn (dashed).

    Returns
    -------
    Figure
        The figure.
    """
    with style():
        fig, axes = plt.subplots(1, len(frames), figsize=(3.2 * len(frames), 3.1), squeeze=False)
        for ax, (reduced, frame) in zip(axes[0], frames.items()):
            a, b = frame["full"].to_numpy(float), frame["reduced"].to_numpy(float)
            ax.scatter(a, b, s=10, color="#0072B2")
            lim = [np.nanmin([a, b]) * 0.95, np.nanmax([a, b]) * 1.05]
            ax.plot(lim, lim, "k-", lw=0.7)
            for t in thresholds:
                ax.axvline(t, color="#999999", ls="--", lw=0.7)
                ax.axhline(t, color="#999999", ls="--", lw=0.7)
            ax.set_xlabel(rf"std($\zeta_{{par}}$), {full} samples")
            ax.set_ylabel(rf"std($\zeta_{{par}}$), {reduced} samples")
    return fig


def found_curves(curves: Mapping[str, Mapping[str, pd.DataFrame]], ks: Mapping[str, int] | None = None) -> Figure:
    """Distinct designs found vs evaluations, one panel per condition.

    ``curves``: {condition label: {run label ("DOE seed 1", "NSGA-II seed 2"…): frame of
    :func:`robusthunt.beyond.moo_compare.found_curve`}}; ``ks``: {condition label: K} drawn as a line.

    Parameters
    ----------
    curves : Mapping[str, Mapping[str, pd.DataFrame]]
        Condition label → run label → frame of :func:`robusthunt.beyond.moo_compare.found_curve`.
    ks : Mapping[str, int] | None, default None
        Condition label → K, drawn as a line; ``None`` for none.

    Returns
    -------
    Figure
        The figure.
    """
    with style():
        fig, axes = plt.subplots(1, len(curves), figsize=(3.2 * len(curves), 2.9), squeeze=False)
        for ax, (cond, runs) in zip(axes[0], curves.items()):
            for label, c in runs.items():
                ax.step(c["evaluation"], c["n_found"], where="post", color=_colour(label), lw=1.0, alpha=0.8,
                        label=label.split(" seed")[0])
            if ks and cond in ks:
                ax.axhline(ks[cond], color="k", ls=":", lw=0.8)
            ax.set_title(cond)
            ax.set_xlabel("evaluations")
        axes[0, 0].set_ylabel("distinct designs found")
        h, l = axes[0, 0].get_legend_handles_labels()
        seen = dict(zip(l, h))
        axes[0, 0].legend(seen.values(), seen.keys(), loc="upper left", fontsize="small")
    return fig


def hypervolume_curves(curves: Mapping[str, pd.DataFrame]) -> Figure:
    """Normalised hypervolume vs evaluations ({run label: frame of
    :func:`robusthunt.beyond.moo_compare.hypervolume_curve`}).

    Parameters
    ----------
    curves : Mapping[str, pd.DataFrame]
        Run label → frame of :func:`robusthunt.beyond.moo_compare.hypervolume_curve`.

    Returns
    -------
    Figure
        The figure.
    """
    with style():
        fig, ax = plt.subplots(figsize=(4.0, 2.9))
        for label, c in curves.items():
            ax.plot(c["evaluation"], c["hypervolume"], color=_colour(label), lw=1.0, label=label.split(" seed")[0])
        h, l = ax.get_legend_handles_labels()
        seen = dict(zip(l, h))
        ax.legend(seen.values(), seen.keys(), fontsize="small")
        ax.set_xlabel("evaluations")
        ax.set_ylabel("hypervolume (share of the Table 1 box)")
    return fig


def pareto_front(sets: Mapping[str, pd.DataFrame], objectives: Sequence[str] = ("zeta_norm", "std_par", "std_lambda")
                 ) -> Figure:
    """Pairwise projections of feasible designs / fronts ({label: frame with the objective columns}).

    Parameters
    ----------
    sets : Mapping[str, pd.DataFrame]
        Label → frame with the objective columns.
    objectives : Sequence[str], optional
        The three objective columns.

    Returns
    -------
    Figure
        The figure.
    """
    pairs = [(objectives[i], objectives[j]) for i in range(len(objectives)) for j in range(i + 1, len(objectives))]
    with style():
        fig, axes = plt.subplots(1, len(pairs), figsize=(3.2 * len(pairs), 3.0), squeeze=False)
        for ax, (x, y) in zip(axes[0], pairs):
            for label, df in sets.items():
                ax.scatter(df[x], df[y], s=8, alpha=0.6, color=_colour(label), label=label)
            ax.set_xlabel(INDEX_SYMBOLS.get(x, x))
            ax.set_ylabel(INDEX_SYMBOLS.get(y, y))
        axes[0, 0].legend(fontsize="small")
    return fig


def interval_shares(bins: pd.DataFrame) -> Figure:
    """Share of designs in each Table 2 interval, DOE vs NSGA-II, one panel per parameter
    (``bins`` of :func:`robusthunt.beyond.moo_compare.matching_rules_compare`).

    Parameters
    ----------
    bins : pd.DataFrame
        The ``bins`` frame of :func:`robusthunt.beyond.moo_compare.matching_rules_compare`.

    Returns
    -------
    Figure
        The figure.
    """
    params = [p for p in PARAMS if p in set(bins["parameter"])]
    with style():
        fig, axes = plt.subplots(1, len(params), figsize=(2.0 * len(params), 2.6), sharey=True, squeeze=False)
        for ax, p in zip(axes[0], params):
            g = bins[bins["parameter"] == p].sort_values("interval")
            x = np.arange(5)
            ax.bar(x - 0.2, g["doe_share"], 0.38, color=METHOD_COLOURS["DOE"], label="DOE")
            ax.bar(x + 0.2, g["ga_share"], 0.38, color=METHOD_COLOURS["NSGA-II"], label="NSGA-II")
            ax.set_xticks(x, LEVELS, rotation=90, fontsize="small")
            ax.set_title(SYMBOLS.get(p, p))
        axes[0, 0].set_ylabel("share of feasible designs")
        axes[0, 0].legend(fontsize="small")
    return fig
