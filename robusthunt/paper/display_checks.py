"""Verdicts for the notebooks: the paper's rule checks and the scorecard as tables, the verdicts
of checks, Table 3 and counts, and the short Markdown summaries of what agrees and what does not.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING

import pandas as pd

from .display_frames import CHANGED, SAME
from .display_text import Table, plain, symbol, tex_text
from .rules.registry import RuleCheck

if TYPE_CHECKING:
    from IPython.display import Markdown

#: Order in which verdicts are listed in the summaries (others follow in order of appearance).
VERDICT_ORDER = ("reproduced", "consistent", "partly", "inconclusive", "not reproduced", "not consistent")


def verdicts_of(items) -> dict[str, str]:
    """{name: verdict} of rule checks, a ``table3.compare`` frame or count rows.

    Parameters
    ----------
    items : sequence of RuleCheck, pandas.DataFrame or sequence of dict
        Rule checks, a :func:`robusthunt.analysis.table3.compare` frame or count rows.

    Returns
    -------
    dict[str, str]
        Name → verdict.
    """
    if isinstance(items, pd.DataFrame):
        if {"set", "index"} <= set(items.columns):
            return {f"{s} {symbol(str(i))}": v for s, i, v in zip(items["set"], items["index"], items["verdict"])}
        return dict(zip(items.iloc[:, 0].astype(str), items["verdict"]))
    out = {}
    for c in items:
        if isinstance(c, RuleCheck):
            out[c.key] = c.verdict
        else:
            out[str(c["name"])] = c["verdict"]
    return out


def _ordered(counts: Mapping[str, int]) -> list[str]:
    return [v for v in VERDICT_ORDER if v in counts] + [v for v in counts if v not in VERDICT_ORDER]


#: verdicts that agree fully (a summary lists every other item under its verdict)
AGREEING = ("reproduced", "consistent", SAME, "predictive", "passes", "meets")


def summary_markdown(groups: Mapping[str, Mapping[str, str]], notes: Iterable[str] = ()) -> Markdown:
    """A short Markdown summary of what agrees and what does not (IPython Markdown): per group
    the count of each verdict, then every item that does not fully agree, listed under its
    verdict (the items are the statements themselves, see :func:`statement_verdicts`).

    Parameters
    ----------
    groups : mapping
        Group label → {item (a statement or a name): verdict}.
    notes : iterable of str
        Further computed sentences (e.g. from :func:`difference_note`), one bullet each.

    Returns
    -------
    IPython.display.Markdown
        The summary, for display.
    """
    from IPython.display import Markdown

    lines = []
    for label, items in groups.items():
        counts: dict[str, int] = {}
        for v in items.values():
            counts[v] = counts.get(v, 0) + 1
        parts = ", ".join(f"{counts[v]} {v}" for v in _ordered(counts))
        bad = {v: [k for k, w in items.items() if w == v] for v in _ordered(counts) if v not in AGREEING}
        lines.append(f"- **{label}** ({len(items)}): {parts}{'' if bad else '; all agree'}.")
        for v, ks in bad.items():       # short names on one line, statements one per line
            lines += [f"  - *{v}*: {', '.join(ks)}"] if max(map(len, ks)) <= 30 else [f"  - *{v}*: {k}" for k in ks]
    lines += [f"- {n}" for n in notes]
    return Markdown("\n".join(lines))


def vehicle_summary(vehicle_table: pd.DataFrame, n_assumed: int, n_identified: int, hunt=None):
    """Notebook 01's summary: Appendix Table 1 values used as printed or changed, the values
    the paper does not give, and the hunting mode of the nominal design (a row of
    ``tables.modes_frame`` or None).

    Parameters
    ----------
    vehicle_table : pd.DataFrame
        A :func:`~robusthunt.paper.display_frames.vehicle_frame` table.
    n_assumed : int
        Number of ``[assumed]`` values.
    n_identified : int
        Number of ``[identified]`` values.
    hunt : pandas.Series or None
        The nominal design's hunting mode (a row of ``tables.modes_frame``), or ``None``.

    Returns
    -------
    IPython.display.Markdown
        The summary (:func:`summary_markdown`).
    """
    notes = [f"{n_assumed} values the paper does not give are taken from handbooks and {n_identified} are "
             f"identified from its evidence (notebook 00)."]
    notes.append(f"Hunting mode of the nominal design: {hunt['freq_hz']:.2f} Hz, ζ = {hunt['zeta']:.3f}, wheelset "
                 f"share {hunt['share_wheelset']:.2f}." if hunt is not None
                 else "No mode of the nominal design fits the hunting rule.")
    return summary_markdown({"Appendix Table 1 values used by the model":
                             dict(zip(vehicle_table["symbol"], vehicle_table["status"]))}, notes)


def search_summary(threshold_table: pd.DataFrame, n_sets: int, n_paper: int, n_passed: int):
    """Notebook 02's summary: Table 1 bounds as published or changed (a
    :func:`~robusthunt.paper.display_frames.thresholds_frame`), the sample size against the paper's,
    and how many designs pass.

    Parameters
    ----------
    threshold_table : pd.DataFrame
        A :func:`~robusthunt.paper.display_frames.thresholds_frame` table.
    n_sets : int
        Designs we drew.
    n_paper : int
        Designs the paper drew.
    n_passed : int
        Of ours, those passing Table 1.

    Returns
    -------
    IPython.display.Markdown
        The summary (:func:`summary_markdown`).
    """
    items = {f"{symbol(r['index'])} {r['bound']}": SAME if r["difference (-)"] == 0 else CHANGED
             for _, r in threshold_table.iterrows()}
    notes = [f"{n_sets:,} designs drawn ({'as in the paper' if n_sets == n_paper else f'the paper drew {n_paper:,}'});"
             f" {n_passed:,} pass all four indices ({100 * n_passed / n_sets:.1f} %). The paper gives no count of "
             f"the designs passing Table 1: they are compared per condition in notebook 03."]
    return summary_markdown({"Table 1 thresholds": items}, notes)


def difference_note(label: str, values: Mapping[str, float], digits: int = 3) -> str:
    """One sentence: mean absolute difference per item, e.g. Table 3's per index.

    Parameters
    ----------
    label : str
        What is compared, e.g. ``"Table 3"``.
    values : Mapping[str, float]
        Item → mean absolute difference.
    digits : int, default 3
        Decimals.

    Returns
    -------
    str
        The sentence.
    """
    return f"{label}: " + ", ".join(f"{symbol(str(k))} {v:.{digits}f}" for k, v in values.items()) + "."



def checks_table(checks: Sequence[RuleCheck], caption: str = "") -> Table:
    """Rule checks as a readable table: where, the paper states, our evidence, verdict (math as text).

    Parameters
    ----------
    checks : Sequence[RuleCheck]
        The rule checks.
    caption : str, default ""
        The table's caption.

    Returns
    -------
    Table
        One row per check.
    """
    return Table(pd.DataFrame([{"where in the paper": c.where, "the paper states": c.statement,
                                "our evidence": c.evidence, "verdict": c.verdict} for c in checks]), caption)


def statement_verdicts(checks: Sequence[RuleCheck]) -> dict[str, str]:
    """{statement (readable, with where the paper states it): verdict} of rule checks, for
    :func:`summary_markdown`.

    Parameters
    ----------
    checks : Sequence[RuleCheck]
        The rule checks.

    Returns
    -------
    dict[str, str]
        Statement → verdict.
    """
    return {f"{tex_text(c.statement, html=True)} ({c.where})": c.verdict for c in checks}



def scorecard_table(card: pd.DataFrame, caption: str = "") -> Table:
    """The scorecard (:func:`robusthunt.paper.scorecard.build`) as a readable table: the paper's
    item or statement, our result, verdict, the role of its evidence.

    Parameters
    ----------
    card : pd.DataFrame
        The scorecard, one row per item (columns item, kind, where, claim, ours, verdict, role).
    caption : str, default ""
        The table's caption.

    Returns
    -------
    Table
        One row per item.
    """
    rows = [{"the paper": r["item"] if r["kind"] in ("table", "figure", "count") else f"{r['where']}: {r['claim']}",
             "our result": r["ours"] or "–", "verdict": r["verdict"], "role of the evidence": r["role"]}
            for _, r in card.iterrows()]
    return Table(pd.DataFrame(rows), caption)


def identification_summary(result: Mapping, candidates: pd.DataFrame) -> Markdown:
    """Notebook 00's summary: per index whether the adopted model predicts it in cross-validation,
    which typical sets pass Table 1 and meet their own condition with it, and the discrete values chosen.

    Parameters
    ----------
    result : Mapping
        The adopted model's identification (:func:`robusthunt.identification.identify.load_result`).
    candidates : pd.DataFrame
        Its candidates table (:func:`robusthunt.paper.identification.candidates`, columns candidate,
        value, chosen).

    Returns
    -------
    IPython.display.Markdown
        The summary (:func:`summary_markdown`).
    """
    from . import identification as ident

    pred = ident.predictive(result)
    sets = ident.set_verdicts(result)
    passes = next(c for c in sets.columns if c.startswith("passes") and "(identified)" in c)
    meets = next(c for c in sets.columns if c.startswith("meets") and "(identified)" in c)
    chosen = candidates[candidates["chosen"].astype(bool)]
    groups = {"Indices of Table 3, cross-validated": {symbol(str(i)): "predictive" if p else "not predictive"
                                                     for i, p in pred["predictive"].items()},
              "Typical sets passing Table 1": {str(s): "passes" if v else "fails" for s, v in sets[passes].items()},
              "Typical sets meeting their own condition": {str(s): "meets" if v else "misses"
                                                           for s, v in sets[meets].items()}}
    notes = ["Discrete values chosen: " + ", ".join(f"{c} = {plain(v)}" for c, v in
                                                    zip(chosen["candidate"], chosen["value"])) + "."]
    return summary_markdown(groups, notes)


__all__ = ["VERDICT_ORDER", "verdicts_of", "AGREEING", "summary_markdown", "vehicle_summary", "search_summary",
           "difference_note", "checks_table", "statement_verdicts", "scorecard_table", "identification_summary"]
