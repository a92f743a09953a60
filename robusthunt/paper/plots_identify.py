"""Figures of the identification (notebooks/00_identification), from its computed result.

Compute apart from draw: :func:`robusthunt.identification.identify.identify` computes the profiles; this
module only draws them, in the package style of :mod:`robusthunt.paper.plots`.
"""
from __future__ import annotations

from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from .plots import HUNTING_COLOUR, OTHER_COLOUR, style


def identification_profiles(result: Mapping) -> Figure:
    """Profiles of the identification (notebook 00): loss against each candidate value.

    Top row: each continuous candidate, its profile loss (the other continuous values
    optimised again) with the interval of values the fit evidence cannot tell apart
    shaded and the identified value marked.  Bottom row: the least loss with each
    discrete alternative fixed (log scale; the identified one filled).

    Parameters
    ----------
    result : Mapping
        An identification result (:func:`robusthunt.identification.identify.identify`).

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    cont = result["profiles"]["continuous"]
    disc = result["profiles"]["discrete"]
    ncol = max(len(cont), 1)
    with style():
        fig = plt.figure(figsize=(3.2 * max(ncol, 2), 5.6))
        grid = fig.add_gridspec(2, max(ncol, 2))
        for j, (field, p) in enumerate(cont.items()):
            ax = fig.add_subplot(grid[0, j])
            ax.plot(p["grid"], p["profile"], "-o", ms=3, color=OTHER_COLOUR)
            ax.axvspan(*p["interval"], color=HUNTING_COLOUR, alpha=0.15, lw=0)
            ax.axvline(p["value"], color=HUNTING_COLOUR, lw=1)
            ax.set_xlabel(f"{field} ({p['unit']})" + (" — at bound" if p["at_bound"] else ""))
            ax.set_ylabel("profile loss" if j == 0 else "")
            ax.set_yscale("log")
        ax = fig.add_subplot(grid[1, :])
        labels, losses, chosen = [], [], []
        for field, p in disc.items():
            for value, row in p["alternatives"].items():
                labels.append(f"{field}={value}")
                losses.append(row["loss"])
                chosen.append(str(p["value"]) == value)
        x = np.arange(len(labels))
        ax.bar(x, losses, color=[HUNTING_COLOUR if c else "white" for c in chosen], edgecolor=OTHER_COLOUR)
        ax.set_xticks(x, labels, rotation=60, ha="right", fontsize=7)
        ax.set_yscale("log")
        ax.set_ylabel("least loss")
        fig.tight_layout()
    return fig
