"""The count forensics (:mod:`robusthunt.forensics`) as LaTeX: macros and two tables.

:func:`macros` gives one macro per number (prefix ``fx``, the fragment ``forensics`` of
``numbers.tex``); :func:`funnel_tex` and :func:`counts_tex` the tables
``tables/forensics_funnel.tex`` and ``tables/forensics_counts.tex``.  Nothing is computed
here; everything comes from a :class:`robusthunt.forensics.Forensics`.
"""
from __future__ import annotations

import math

from ..analysis.thresholds import Thresholds
from ..forensics import QUANTILES, Forensics
from ..names import INDEX_TEX
from .latex import fmt, latex_table, macro_key, tex_escape, threshold_text

PREFIX = "fx"
_DIGITS = 4  # index values and thresholds: the shifts and cuts are finer than the paper's 0.01


def label(name: str) -> str:
    """The short name of a condition ("First Condition" → "First").

    Parameters
    ----------
    name : str
        A condition's name.

    Returns
    -------
    str
        Its first word.
    """
    return str(name).split()[0]


def _q(q: float) -> str:
    return f"q{round(100 * q):02d}"


def _pct(x: float, digits: int = 1) -> str:
    return fmt(100 * x, digits) if x == x else "n/a"


def macros(f: Forensics) -> dict[str, str]:
    """Every number of the forensics as a macro (name → LaTeX text), prefix ``fx``.

    Parameters
    ----------
    f : Forensics
        The forensics (:func:`robusthunt.forensics.analyse`).

    Returns
    -------
    dict[str, str]
        Macro name → LaTeX text.
    """
    m: dict[str, str] = {macro_key(PREFIX, "nDrawn"): fmt(int(f.n_sets))}
    for _, r in f.funnel.iterrows():
        s = r["stage"]
        m[macro_key(PREFIX, "reached", s)] = fmt(int(r["reached"]))
        m[macro_key(PREFIX, "passed", s)] = fmt(int(r["passed"]))
        m[macro_key(PREFIX, "passPct", s)] = _pct(r["pass_fraction"])
        m[macro_key(PREFIX, "lowerBounds", s)] = fmt(int(r["n_lower_bound"]))
        m[macro_key(PREFIX, "exactUpTo", s)] = _pct(r["exact_up_to"], 0)
        for q in QUANTILES:
            m[macro_key(PREFIX, s, "q", f"{round(100 * q):02d}")] = fmt(r[_q(q)], _DIGITS)
    for _, r in f.thresholds.iterrows():
        k = (PREFIX, "thr", label(r["name"]), r["bound"])
        m[macro_key(*k)] = fmt(r["threshold"], _DIGITS)
        m[macro_key(*k, "change")] = fmt(r["change"], _DIGITS, signed=True)
        m[macro_key(*k, "sharePct")] = _pct(r["passing_share_inside"], 2)
        m[macro_key(*k, "ownPub")] = fmt(int(r["own_sets_published"]))
        m[macro_key(*k, "ownOurs")] = fmt(int(r["own_sets_ours"]))
        m[macro_key(*k, "nOwn")] = fmt(int(r["n_own_sets"]))
    for _, r in f.offsets.iterrows():
        k = (PREFIX, "off", label(r["name"]))
        m[macro_key(*k)] = fmt(r["delta"], _DIGITS, signed=True)
        m[macro_key(*k, "count")] = fmt(r["count"], 0)
        m[macro_key(*k, "countPossible")] = fmt(r["count_possible"], 0)
        for col in ("mae_before", "mae_after", "tolerance"):
            m[macro_key(*k, col)] = fmt(r[col], _DIGITS)
        for col in ("n_table1_before", "n_table1_after", "n_own_before", "n_own_after", "n_sets"):
            m[macro_key(*k, col.replace("table1", "tableOne"))] = fmt(r[col], 0)
    for _, r in f.polylines.iterrows():
        k = (PREFIX, label(r["name"]))
        m[macro_key(*k, "count")] = fmt(int(r["count"]))
        m[macro_key(*k, "paperCount")] = fmt(int(r["paper_count"]))
        m[macro_key(*k, "polylines")] = fmt(int(r["n_polylines"]))
        m[macro_key(*k, "topPolyline")] = _tuple(r["top_polyline"])
        m[macro_key(*k, "topPolylineCount")] = fmt(int(r["top_count"]))
    for cond, (_, r) in zip(f.polylines["name"], f.implied.iterrows()):
        m[macro_key(PREFIX, "implied", label(cond))] = fmt(r["implied_n"], 0)
    for key in ("min", "max", "geomean"):
        m[macro_key(PREFIX, "implied", key)] = fmt(f.spread[key], 0)
    m[macro_key(PREFIX, "impliedRatio")] = fmt(f.spread["ratio"], 1)
    for _, r in f.positions.iterrows():
        m[macro_key(PREFIX, "pct", r["set"], r["index"])] = fmt(r["pct_ours"], 1)
        m[macro_key(PREFIX, "pctPub", r["set"], r["index"])] = fmt(r["pct_published"], 1)
    conds = [c for c in f.membership.columns if c.startswith("condition_")]
    names = dict(zip(f.polylines["condition"], f.polylines["name"]))
    for _, r in f.membership.iterrows():
        for c in conds:
            m[macro_key(PREFIX, "in", r["set"], label(names[int(c.split("_")[1])]))] = fmt(bool(r[c]))
    m[macro_key(PREFIX, "setsTableOne")] = fmt(int(f.membership["table1"].sum()))
    m[macro_key(PREFIX, "setsOwn")] = fmt(int(f.membership["own"].sum()))
    m[macro_key(PREFIX, "setsOwnList")] = ", ".join(f"$s_{{{s.lstrip('s')}}}$" for s in
                                                   f.membership.loc[~f.membership["own"], "set"]) or "none"
    for key, v in f.orders_summary.items():
        m[macro_key(PREFIX, "orders", key)] = fmt(v) if not isinstance(v, bool) else fmt(bool(v))
    for _, r in f.tightening.iterrows():
        k = (PREFIX, "tight", label(r["name"]))
        m[macro_key(*k, "factor")] = fmt(r["factor_min"], 3)
        m[macro_key(*k, "bindingSet")] = f"$s_{{{str(r['binding_set']).lstrip('s')}}}$"
        m[macro_key(*k, "bindingIndex")] = INDEX_TEX[r["binding_index"]]
        for col in ("count_at_one", "count_at_min", "count_envelope"):
            m[macro_key(*k, col)] = fmt(r[col], 0)
    m[macro_key(PREFIX, "tightening")] = tightening_text(f)
    c = f.conclusion
    m[macro_key(PREFIX, "conclusion")] = " ".join(tex_escape(s) for s in c["sentences"])
    m[macro_key(PREFIX, "conclusionFinal")] = tex_escape(c["sentences"][-1])
    m[macro_key(PREFIX, "singleExplanation")] = fmt(bool(c["any_single_explanation"]))
    return m


def tightening_text(f: Forensics) -> str:
    """The paragraph on the shared tightening, as the forensics found it (LaTeX, macro ``fxTightening``).

    The tightening keeps every typical set passing Table 1 (:func:`robusthunt.forensics.population.tightening`);
    where our indices already fail a set, no tightening can, and the text says so with the
    sets that fail instead of quoting factors that were not computed.

    Parameters
    ----------
    f : Forensics
        The forensics.

    Returns
    -------
    str
        LaTeX sentences.
    """
    n_sets = len(f.membership)
    failing = f.membership.loc[~f.membership["table1"].astype(bool), "set"]
    t = f.tightening.set_index("name")
    head = (r"One shared extra tightening of the other three Table~1 ranges (two-sided ranges shrunk about "
            r"their middle, upper bounds scaled)")
    if len(failing) or not t["factor_min"].map(math.isfinite).all():
        listed = ", ".join(rf"$s_{{{str(x).lstrip('s')}}}$" for x in failing) or "none"
        return (rf"{head} cannot keep all {fmt(n_sets)} typical sets passing: by our indices "
                rf"{fmt(n_sets - len(failing))} of them pass Table~1 without it (failing: {listed}), so the counts it "
                r"would leave are not computed.")
    by = t["count_at_min"].idxmax()  # the condition whose count stays largest
    others = [n for n in t.index if n != by]
    r = t.loc[by]
    return (rf"{head} keeps all {fmt(n_sets)} typical sets passing down to a factor of {fmt(r['factor_min'], 3)} "
            rf"for the {tex_escape(by)} (bound by $s_{{{str(r['binding_set']).lstrip('s')}}}$'s "
            rf"{INDEX_TEX[r['binding_index']]}), where {fmt(r['count_at_min'], 0)} designs remain; the "
            + " and ".join(tex_escape(label(n)) for n in others) + " counts reach "
            + " and ".join(fmt(t.loc[n, "count_at_min"], 0) for n in others) + " (factors "
            + ", ".join(fmt(t.loc[n, "factor_min"], 3) for n in others) + "). Even cutting each other range to "
            rf"the span of the {fmt(n_sets)} sets' values leaves "
            + ", ".join(fmt(t.loc[n, "count_envelope"], 0) for n in t.index) + " designs ("
            + ", ".join(tex_escape(label(n)) for n in t.index) + ").")


def _tuple(t) -> str:
    return "(" + ", ".join(str(int(x)) for x in t) + ")" if t is not None else "n/a"


def funnel_tex(f: Forensics, thresholds: Thresholds) -> str:
    """The funnel: reached, passed and the quantiles of each stage's index (lower bounds marked).

    Parameters
    ----------
    f : Forensics
        The forensics.
    thresholds : Thresholds
        Table 1.

    Returns
    -------
    str
        The LaTeX table.
    """
    rows = []
    for _, r in f.funnel.iterrows():
        cells = []
        for q in QUANTILES:
            x = fmt(r[_q(q)], 3)
            cells.append(rf"$\geq${x}" if q > r["exact_up_to"] else x)
        s = r["stage"]
        rows.append([INDEX_TEX[s], threshold_text(thresholds[s].min, thresholds[s].max), fmt(int(r["reached"])),
                     fmt(int(r["passed"])), _pct(r["pass_fraction"]), *cells])
    head = ["Stage", "Threshold", "Reached", "Passed", r"\%"] + [fmt(100 * q, 0) + r"\,\%" for q in QUANTILES]
    return latex_table(head, rows, "llrrr" + "r" * len(QUANTILES),
                       caption="The sequential filter stage by stage (evaluation order) with the quantiles of each "
                       "stage's index among the designs that reached it.", label="tab:forensics-funnel",
                       notes=r"$\geq$: a lower bound (designs that fail $\mathrm{std}(\zeta_{par})$ stop early at a "
                       "proven lower bound of their value).", size=r"\footnotesize")


def counts_tex(f: Forensics) -> str:
    """Per condition (columns): counts, polylines, implied sample size, the threshold and the
    offset that give the paper's count and what they do, and the shared tightening.

    Parameters
    ----------
    f : Forensics
        The forensics.

    Returns
    -------
    str
        The LaTeX table.
    """
    conds = list(f.polylines.itertuples(index=False))
    poly = f.polylines.set_index("condition")
    imp = f.implied.set_index("condition")
    off = f.offsets.set_index("condition")
    tig = f.tightening.set_index("condition")
    thr = {(r["condition"], r["bound"]): r for _, r in f.thresholds.iterrows()}

    def row(title, cell):
        return [title] + [cell(c.condition) for c in conds]

    def thr_cell(bound):
        def cell(k):
            r = thr.get((k, bound))
            return "--" if r is None else f"{fmt(r['threshold'], _DIGITS)} ({fmt(r['paper_value'], 3)})"
        return cell

    def own_cell(k):
        rs = [r for (kk, _), r in thr.items() if kk == k]
        return " / ".join(f"{int(r['own_sets_published'])} of {int(r['n_own_sets'])}" for r in rs)

    def off_count(k):
        c, p = off.loc[k, "count"], off.loc[k, "count_possible"]
        return fmt(c, 0) if c == p or math.isnan(float(p)) else f"{fmt(c, 0)}--{fmt(p, 0)}"

    rows = [
        row("Index", lambda k: INDEX_TEX[off.loc[k, "index"]]),
        row("Paper's count", lambda k: fmt(int(poly.loc[k, "paper_count"]))),
        row(f"Paper's count per {fmt(int(f.n_sets))} designs",
            lambda k: fmt(int(off.loc[k, "target_count"]))),
        row(f"Our count (of {fmt(int(f.n_sets))})", lambda k: fmt(int(poly.loc[k, "count"]))),
        row("Distinct discrete polylines", lambda k: fmt(int(poly.loc[k, "n_polylines"]))),
        row("Most frequent polyline (designs)",
            lambda k: f"{_tuple(poly.loc[k, 'top_polyline'])} ({fmt(int(poly.loc[k, 'top_count']))})"),
        row("Implied sample size", lambda k: fmt(imp.loc[k, "implied_n"], 0)),
        row("Upper bound giving the paper's count (paper's)", thr_cell("max")),
        row("Lower bound giving the paper's count (paper's)", thr_cell("min")),
        row("Own typical sets kept (published values)", own_cell),
        row(r"Offset $\delta$ giving the paper's count", lambda k: fmt(off.loc[k, "delta"], _DIGITS, signed=True)),
        row("Count at $\\delta$ (certain--possible)", off_count),
        row("Table 3 MAE of the index: before, after (tolerance)",
            lambda k: f"{fmt(off.loc[k, 'mae_before'], 3)}, {fmt(off.loc[k, 'mae_after'], 3)} "
                      f"({fmt(off.loc[k, 'tolerance'], 2)})"),
        row("Sets passing Table 1: before, after",
            lambda k: f"{fmt(off.loc[k, 'n_table1_before'], 0)}, {fmt(off.loc[k, 'n_table1_after'], 0)}"),
        row("Sets in their own condition: before, after",
            lambda k: f"{fmt(off.loc[k, 'n_own_before'], 0)}, {fmt(off.loc[k, 'n_own_after'], 0)}"),
        row("Shared tightening of the other ranges: smallest factor",
            lambda k: fmt(tig.loc[k, "factor_min"], 3)),
        row("\\quad count there", lambda k: fmt(tig.loc[k, "count_at_min"], 0)),
        row("Other ranges cut to the six sets' span: count", lambda k: fmt(tig.loc[k, "count_envelope"], 0)),
    ]
    head = ["", *[tex_escape(label(c.name)) for c in conds]]
    return latex_table(head, rows, r"p{0.42\linewidth}" + "r" * len(conds),
                       caption="Count forensics per single-index condition: what would give the paper's counts, and "
                       "what it does to Table 3.", label="tab:forensics-counts", size=r"\footnotesize",
                       midrules_after=[6, 9, 14],
                       notes="Thresholds and offsets are counted among the designs that pass Table 1 (other bound "
                       "kept); an offset is added to our values of the condition's index. Certain--possible: designs "
                       "whose other indices were not computed (they failed earlier) could enter the shifted range.")


def tables(f: Forensics, thresholds: Thresholds) -> dict[str, str]:
    """Both tables by file name (``forensics_funnel``, ``forensics_counts``).

    Parameters
    ----------
    f : Forensics
        The forensics.
    thresholds : Thresholds
        Table 1.

    Returns
    -------
    dict[str, str]
        File name → LaTeX table.
    """
    return {"forensics_funnel": funnel_tex(f, thresholds), "forensics_counts": counts_tex(f)}

