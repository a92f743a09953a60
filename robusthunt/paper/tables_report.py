"""The LaTeX tables of Section 3 and of the sensitivity report: the polylines, the critical speeds and
the one-value-at-a-time sensitivity (re-exported by :mod:`robusthunt.paper.tables`).
"""
from __future__ import annotations

import math

import pandas as pd

from ..names import INDEX_NAMES, INDEX_TEX, PARAMETER_NAMES, PARAMETER_TEX
from .latex import fmt, latex_table, tex_escape


def polylines_tex(poly: pd.DataFrame, top: int = 10) -> str:
    """The most frequent discrete polylines of the passing designs (Fig. 3b).

    Parameters
    ----------
    poly : pd.DataFrame
        Polylines with counts (:func:`robusthunt.search.discrete.polylines`).
    top : int, default 10
        How many rows.

    Returns
    -------
    str
        The LaTeX table.
    """
    head = ["Rank"] + [PARAMETER_TEX[c] for c in PARAMETER_NAMES] + ["Count", r"Share (\%)"]
    rows = [[str(i + 1)] + [str(int(r[c])) for c in PARAMETER_NAMES] + [fmt(int(r["count"])), fmt(100 * r["share"], 1)]
            for i, (_, r) in enumerate(poly.head(top).iterrows())]
    if not rows:
        rows = [["--"] + ["--"] * 6 + ["0", "--"]]
    return latex_table(head, rows, "r" + "c" * 6 + "rr",
                       caption=f"The {min(top, len(poly))} most frequent discrete polylines (interval numbers 1--5 of "
                       f"Table 2) among the passing designs; {len(poly)} distinct polylines in all.",
                       label="tab:polylines", size=r"\footnotesize")


def critical_speeds_tex(crit: pd.DataFrame) -> str:
    """Critical speeds [km/h] of the typical sets: columns (conicity, 'hunting'|'any').

    Parameters
    ----------
    crit : pd.DataFrame
        Critical speeds by set, columns (conicity, kind).

    Returns
    -------
    str
        The LaTeX table.
    """
    lams = sorted({c[0] for c in crit.columns})
    head1 = [""] + [rf"\multicolumn{{2}}{{c}}{{$\lambda_e$ = {fmt(l, 2)}}}" for l in lams]
    head2 = ["Set"] + ["hunting", "any mode"] * len(lams)

    def cell(x):
        return r"$>$\,800" if math.isinf(x) else fmt(x, 0)

    rows = [[rf"$s_{{{str(s).lstrip('s')}}}$"] + [cell(crit.loc[s, (l, m)]) for l in lams for m in ("hunting", "any")]
            for s in crit.index]
    return latex_table([head1, head2], rows, "l" + "rr" * len(lams),
                       caption=r"Linear critical speeds (km/h) of the typical sets: the lowest speed at which the "
                       r"hunting mode, or any mode, becomes unstable (scanned 20--800\,km/h).",
                       label="tab:critical", size=r"\footnotesize")


def sensitivity_tex(sens: pd.DataFrame) -> str:
    """Reproduction report, part 4: MAE [-] against Table 3 per assumption variant
    (:func:`robusthunt.analysis.assumptions.assumption_sensitivity`).

    Parameters
    ----------
    sens : pd.DataFrame
        MAE per variant and index.

    Returns
    -------
    str
        The LaTeX table.
    """
    return latex_table(
        ["Variant (one unstated value changed)", *[INDEX_TEX[i] for i in INDEX_NAMES]],
        [[tex_escape(r["variant"]), *[fmt(r[i], 3) for i in INDEX_NAMES]] for _, r in sens.iterrows()],
        "l" + "r" * len(INDEX_NAMES),
        caption="Mean absolute difference from the published Table 3 when one value the paper does not give "
                "is changed (data/sensitivity.toml); the first row is the model in use.",
        label="tab:sensitivity")
