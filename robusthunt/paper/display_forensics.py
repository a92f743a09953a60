"""The count forensics (:func:`robusthunt.forensics.analyse`) for notebook 03: the filter stage by
stage, what would give the paper's count of each condition, and the tightening scan.
"""

from __future__ import annotations

import math

import pandas as pd

from .display_text import Table, cell_text


def _bound_change(rows: pd.DataFrame) -> str:
    return "; ".join(f"{b} {cell_text(float(p), 3)} → {cell_text(float(t), 3)}"
                     for b, p, t in zip(rows["bound"], rows["paper_value"], rows["threshold"]))


def _count(x):
    """A count as an int, or NaN where there is none (a small search may leave a row empty)."""
    x = float(x)
    return math.nan if math.isnan(x) else int(round(x))


def _span(lo, hi) -> str:
    """A range of ζ-like values as text, 3 decimals: "a to b", "≤ b" when unbounded below."""
    lo, hi = float(lo), float(hi)
    if math.isinf(lo):
        return f"≤ {cell_text(hi, 3)}"
    return f"{cell_text(lo, 3)} to {cell_text(hi, 3)}"


def forensics_tables(fx) -> list[Table]:
    """The count forensics (:func:`robusthunt.forensics.analyse`) as two labelled tables: the
    filter stage by stage, and per condition what would give the paper's count.

    Parameters
    ----------
    fx : robusthunt.forensics.Forensics
        The analysis.

    Returns
    -------
    list of Table
        The stage table and the per-condition table.
    """
    fun = fx.funnel
    q = fx.funnel_quantiles
    own = q[q["stage"] == q["index"]].set_index("stage")
    stages = pd.DataFrame({
        "stage (index)": fun["stage"],
        "range (-)": [_span(a, b) for a, b in zip(fun["min"], fun["max"])],
        "reached (designs)": fun["reached"].astype(int), "passed (designs)": fun["passed"].astype(int),
        "pass share": fun["pass_fraction"].astype(float),
        "median of the index (-)": [float(own.loc[s, "q50"]) for s in fun["stage"]],
        "5–95 % of the index (-)": [_span(own.loc[s, "q05"], own.loc[s, "q95"]) for s in fun["stage"]],
        "stopped early, lower bound (designs)": fun["n_lower_bound"].astype(int)})
    off = fx.offsets.set_index("condition")
    poly = fx.polylines.set_index("condition")
    implied = fx.implied.set_index("condition")
    rows = []
    for c, g in fx.thresholds.groupby("condition", sort=True):
        o = off.loc[c]
        rows.append({"condition": o["name"], "index": o["index"], "ours (designs)": _count(o["our_count"]),
                     "paper (designs)": _count(o["paper_count"]),
                     "bound giving the paper's count: paper → needed (-)": _bound_change(g),
                     "or an offset of the index (-)": float(o["delta"]),
                     "Table 3 MAE of the index, before → after (-)":
                         f"{cell_text(float(o['mae_before']), 3)} → {cell_text(float(o['mae_after']), 3)} "
                         f"(tolerance {cell_text(float(o['tolerance']), 3)})",
                     "sets passing Table 1, before → after":
                         f"{cell_text(_count(o['n_table1_before']))} → {cell_text(_count(o['n_table1_after']))}",
                     "distinct polylines": _count(poly.loc[c, "n_polylines"]),
                     "implied sample size (designs)": _count(implied.loc[c, "implied_n"])})
    return [Table(stages, "The filter stage by stage: designs reaching and passing each index, and that index's "
                          "spread among the designs reaching it."),
            Table(pd.DataFrame(rows), "What would give the paper's count of each condition: the condition's bound, "
                                      "an offset of its index and what that offset does to Table 3, the distinct "
                                      "discrete polylines, and the number of designs the paper's count implies.")]


def show_tightening(fx) -> None:
    """Show (not save: the paper has no such figure) the count of each condition and the typical
    sets still passing against one shared extra tightening of the other thresholds
    (``fx.tightening_scan``), the paper's counts as dashed lines.

    Parameters
    ----------
    fx : robusthunt.forensics.Forensics
        The analysis.

    Returns
    -------
    None
        Two panels are displayed: designs per condition (log scale), typical sets passing.
    """
    import tempfile

    import matplotlib.pyplot as plt

    from .plots import finish

    scan = fx.tightening_scan
    names = dict(zip(fx.polylines["condition"], fx.polylines["name"]))
    paper = dict(zip(fx.polylines["condition"], fx.polylines["paper_count"]))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.4), constrained_layout=True)
    for k, name in names.items():
        line, = ax1.plot(scan["factor"], scan[f"count_{k}"].clip(lower=0.5), marker=".", label=name)
        ax1.axhline(paper[k], color=line.get_color(), ls="--", lw=0.8)
        ax2.plot(scan["factor"], scan[f"sets_pass_{k}"], marker=".", color=line.get_color(), label=name)
    ax1.set_yscale("log")
    ax1.set_xlabel("factor on the other thresholds' ranges (-)")
    ax1.set_ylabel("designs in the condition")
    ax1.set_title("count (dashed: the paper's)")
    ax2.set_xlabel("factor on the other thresholds' ranges (-)")
    ax2.set_ylabel("typical sets passing (sets)")
    ax2.set_title("typical sets still passing")
    for ax in (ax1, ax2):
        ax.invert_xaxis()
    ax1.legend(fontsize="small")
    with tempfile.TemporaryDirectory() as tmp:     # finish() saves, displays and closes; the files are dropped
        finish(fig, tmp, "forensics_tightening")


__all__ = ["forensics_tables", "show_tightening"]
