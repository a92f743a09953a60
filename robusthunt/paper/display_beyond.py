"""Notebook 05's search results beyond the paper: the hypervolume of each run and the sizes of the
non-dominated fronts.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import pandas as pd

from .display_text import Table

if TYPE_CHECKING:
    from IPython.display import Markdown


def hypervolume_table(hv_summary: Mapping[str, Mapping[str, Sequence[float]]], methods: Mapping[str, str]) -> Table:
    """Notebook 05's hypervolumes (:func:`robusthunt.paper.beyond_report.hypervolumes`) as a table: one
    row per run, one column per point of the budget, 3 decimals.

    Parameters
    ----------
    hv_summary : Mapping
        ``{when: {method: [hypervolume of each run]}}``.
    methods : Mapping[str, str]
        Run label → method (:func:`robusthunt.paper.beyond_report.run_labels`), in the order of the runs.

    Returns
    -------
    Table
        Columns run, then one "hypervolume <when> (-)" per point.
    """
    labels = {m: [lab for lab, mm in methods.items() if mm == m] for m in dict.fromkeys(methods.values())}
    rows = {lab: {"run": lab} for labs in labels.values() for lab in labs}
    for when, by_method in hv_summary.items():
        for m, values in by_method.items():
            for lab, v in zip(labels.get(m, []), values):
                rows[lab][f"hypervolume {when} (-)"] = float(v)
    return Table(pd.DataFrame(list(rows.values())), "Normalised hypervolume of the feasible designs found, per run.",
                 digits=3)


def front_sizes(n_ga: int, n_doe: int) -> Markdown:
    """One sentence: how many non-dominated designs each method's feasible designs hold.

    Parameters
    ----------
    n_ga, n_doe : int
        Sizes of the NSGA-II front and of the front of the DOE's feasible designs.

    Returns
    -------
    IPython.display.Markdown
        The sentence.
    """
    from IPython.display import Markdown

    return Markdown(f"Non-dominated designs: {n_ga:,} on the NSGA-II front, {n_doe:,} among the DOE's feasible "
                    f"designs.")


__all__ = ["hypervolume_table", "front_sizes"]
