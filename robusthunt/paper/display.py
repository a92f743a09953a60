"""Display frames of the notebooks: the paper's value beside ours, verdict tables, summaries.

Every function builds a :class:`pandas.DataFrame` (or an IPython Markdown object) from
computed results and from the published values read by the package's loaders
(``robusthunt.analysis.table3``, ``robusthunt.analysis.thresholds``, ``robusthunt.search.discrete``,
``robusthunt.model.vehicle.paper_table``), so that the notebooks type no numbers and define no
functions.  Nothing here is written to the paper: the LaTeX side is
:mod:`robusthunt.paper.tables`.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from .. import paths
from ..analysis import models
from ..analysis.models import Setup
from ..model import units
from ..names import INDEX_NAMES
from .rules.registry import RuleCheck, _markdown_text

if TYPE_CHECKING:
    from IPython.display import Markdown

#: Order in which verdicts are listed in the summaries (others follow in order of appearance).
VERDICT_ORDER = ("reproduced", "consistent", "partly", "inconclusive", "not reproduced", "not consistent")

#: How a paper entry of a vehicle file maps to the value the model uses (a Vehicle attribute).
_MODEL_ATTRIBUTE = {"I_cx": "I_c_roll", "I_cz": "I_c_yaw", "f_11": "f11", "f_22": "f22"}

SAME, CHANGED = "as in the paper", "changed"


def plain(x, digits: int | None = None) -> str:
    """A number as plain text: integers with thousands separators, else ``digits`` decimals
    (None: four significant digits, never in exponent notation for ``abs(x)`` in [1e-4, 1e9)).

    Parameters
    ----------
    x : float, int or None
        The value.
    digits : int | None, default None
        Decimals; ``None`` for four significant digits.

    Returns
    -------
    str
        The text.
    """
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    xf = float(x)
    if math.isinf(xf):
        return "∞" if xf > 0 else "−∞"
    if digits is not None:
        return f"{xf:,.{digits}f}"
    if xf == round(xf) and abs(xf) < 1e15:
        return f"{int(round(xf)):,}"
    if 1e-4 <= abs(xf) < 1e9:
        decimals = max(0, 3 - int(math.floor(math.log10(abs(xf)))))
        return f"{xf:,.{decimals}f}".rstrip("0").rstrip(".")
    return f"{xf:.4g}"


def _clean_definition(text: str) -> str:
    """A ``[paper]`` definition without the file's "(as printed ...)" remarks."""
    if "(" in text and "as printed" in text[text.index("("):]:
        text = text[:text.index("(")].rstrip()
    return text


def vehicle_frame(paper_rows: Sequence[Mapping], setup: Setup | None = None) -> pd.DataFrame:
    """Appendix Table 1 (``vehicle.paper_table()``) beside the values our model uses.

    Parameters
    ----------
    paper_rows : sequence of dict
        The ``[paper]`` entries of the vehicle file (name, value, unit, definition), in the
        printed units.
    setup : Setup | None, default None
        The model (its vehicle's SI values are converted back to the printed unit); ``None`` for the
        default model.

    Returns
    -------
    DataFrame
        One row per entry: symbol, definition, unit, paper, ours (the value the model uses,
        same unit), difference (ours - paper) and whether it is the paper's value.  The
        numbers are formatted text (thousands separators, no exponent notation).
    """
    vehicle = models.resolve(setup).vehicle
    rows = []
    for r in paper_rows:
        name, unit, paper = r["name"], r["unit"], float(r["value"])
        attr = _MODEL_ATTRIBUTE.get(name, name)
        ours = float(getattr(vehicle, attr)) / units.factor(unit) if hasattr(vehicle, attr) else float("nan")
        same = bool(np.isclose(ours, paper, rtol=1e-9, atol=0.0))
        note = SAME if same else CHANGED
        if name in ("I_cx", "I_cz") and not same and getattr(vehicle, "carbody_inertias_exchanged", 0):
            note = "exchanged (identified)"
        if name in ("f_11", "f_22") and not same:
            note = "× creep factor (identified)"
        rows.append({"symbol": name, "definition": _clean_definition(str(r.get("definition", ""))), "unit": unit,
                     "paper": plain(paper), "ours": plain(ours),
                     "difference": plain(ours - paper) if not same else "0", "status": note})
    return pd.DataFrame(rows)


def identified_frame(rows: Sequence[Mapping]) -> pd.DataFrame:
    """The ``[identified]`` entries (``vehicle.identified_table()``) with readable values:
    name, value (4 significant digits, integers as such), unit, prior, candidates, at bound, source.

    Parameters
    ----------
    rows : Sequence[Mapping]
        Rows of :func:`robusthunt.model.vehicle.identified_table`.

    Returns
    -------
    pd.DataFrame
        One row per entry, formatted text.
    """
    out = []
    for r in rows:
        cands = r.get("range", r.get("values"))
        out.append({"name": r["name"], "value": plain(r["value"]), "unit": r.get("unit", ""),
                    "prior": plain(r["prior"]) if "prior" in r else "",
                    "range or candidates": ", ".join(plain(c) for c in cands) if cands is not None else "",
                    "at a bound": {True: "yes", False: "no"}.get(r.get("at_bound"), ""), "source": r.get("source", "")})
    return pd.DataFrame(out)


#: Decimals of the columns of the notebooks' frames, by the start of the column name.
ROUNDING = (("freq", 2), ("zeta", 3), ("std", 3), ("share", 3), ("speed", 0), ("real", 2), ("imag", 2))


def rounded(frame: pd.DataFrame) -> pd.DataFrame:
    """A copy with sensible decimals per column: frequencies 2, ζ and std 3, shares 3, speeds 0.

    Parameters
    ----------
    frame : pd.DataFrame
        A table with some of those columns.

    Returns
    -------
    pd.DataFrame
        The rounded copy.
    """
    dec = {c: d for c in frame.columns for p, d in ROUNDING if isinstance(c, str) and c.startswith(p)}
    return frame.round(dec)


def thresholds_frame(ours, paper) -> pd.DataFrame:
    """Table 1 thresholds: the paper's (``thresholds.load_thresholds()``) beside those in use.

    Parameters
    ----------
    ours, paper : Thresholds
        The thresholds of this run and the published Table 1 (``robusthunt/data/paper/thresholds.csv``).

    Returns
    -------
    DataFrame
        One row per index and bound: speed (km/h), conicity (-), paper (-), ours (-),
        difference (-), rounded to 3 decimals (unbounded sides are left out).
    """
    rows = []
    for idx in INDEX_NAMES:
        for bound in ("min", "max"):
            p, o = float(getattr(paper[idx], bound)), float(getattr(ours[idx], bound))
            if math.isinf(p) and math.isinf(o):
                continue
            rows.append({"index": idx, "bound": bound, "speed (km/h)": round(paper[idx].speed_kmh),
                         "conicity (-)": round(paper[idx].conicity, 2), "paper (-)": round(p, 3),
                         "ours (-)": round(o, 3), "difference (-)": round(o - p, 3)})
    return pd.DataFrame(rows)


def conditions_frame(ours, paper) -> pd.DataFrame:
    """The single-index conditions of Section 3.2: the paper's bounds beside those in use.

    Parameters
    ----------
    ours, paper : list of SingleIndexCondition
        This run's conditions and ``thresholds.load_conditions()``
        (``robusthunt/data/paper/single_index_conditions.csv``).

    Returns
    -------
    DataFrame
        One row per condition and finite bound: paper (-), ours (-), difference (-), 3 decimals.
    """
    rows = []
    for o, p in zip(ours, paper):
        for bound in ("min", "max"):
            pv, ov = float(getattr(p, bound)), float(getattr(o, bound))
            if math.isinf(pv) and math.isinf(ov):
                continue
            rows.append({"condition": p.name, "index": p.index, "bound": bound, "paper (-)": round(pv, 3),
                         "ours (-)": round(ov, 3), "difference (-)": round(ov - pv, 3)})
    return pd.DataFrame(rows)


def search_size_frame(n_ours: int, n_paper: int, n_passed: int) -> pd.DataFrame:
    """Designs drawn by the paper and by us, and how many of ours pass Table 1 (integers).

    Parameters
    ----------
    n_ours : int
        Designs we drew.
    n_paper : int
        Designs the paper drew.
    n_passed : int
        Of ours, those passing Table 1.

    Returns
    -------
    pd.DataFrame
        Columns quantity, "paper (designs)", "ours (designs)", "difference (designs)".
    """
    return pd.DataFrame([{"quantity": "designs drawn", "paper (designs)": int(n_paper), "ours (designs)": int(n_ours),
                          "difference (designs)": int(n_ours) - int(n_paper)},
                         {"quantity": "designs passing Table 1", "paper (designs)": pd.NA,
                          "ours (designs)": int(n_passed), "difference (designs)": pd.NA}])


def counts_frame(count_rows: Sequence[Mapping], n_paper: int) -> pd.DataFrame:
    """Designs per single-index condition: the paper's count beside ours (scaled to its sample).

    Parameters
    ----------
    count_rows : sequence of dict
        Rows with name, published, ours, n_sets, scaled, ratio, verdict
        (``verdicts.count_verdict`` per condition, ``published`` from ``robusthunt/data/paper/counts.csv``).
    n_paper : int
        The paper's number of designs drawn (50,000).

    Returns
    -------
    DataFrame
        Integers for counts, ratio to 2 decimals.
    """
    return pd.DataFrame([{"condition": r["name"], f"paper (of {n_paper:,})": int(r["published"]),
                          "ours (designs)": int(r["ours"]), "ours drawn": int(r["n_sets"]),
                          f"ours scaled (of {n_paper:,})": int(round(r["scaled"])),
                          "difference (scaled - paper)": int(round(r["scaled"])) - int(r["published"]),
                          "ratio (scaled / paper)": round(float(r["ratio"]), 2), "verdict": r["verdict"]}
                         for r in count_rows])


def table3_frame(frame: pd.DataFrame) -> pd.DataFrame:
    """Table 3 (a ``table3.compare`` frame) as one row per set: paper / ours / difference per index.

    Parameters
    ----------
    frame : pd.DataFrame
        A :func:`robusthunt.analysis.table3.compare` frame.

    Returns
    -------
    DataFrame
        Columns (index, "paper (-)" | "ours (-)" | "difference (-)"), ζ and std rounded to 3 decimals.
    """
    w = frame.pivot(index="set", columns="index", values=["published", "ours", "difference"]).swaplevel(axis=1)
    w = w[[(i, k) for i in INDEX_NAMES for k in ("published", "ours", "difference")]].round(3)
    w.columns = pd.MultiIndex.from_tuples([(i, {"published": "paper (-)"}.get(k, f"{k} (-)")) for i, k in w.columns])
    return w


def table3_verdicts(frame: pd.DataFrame) -> pd.DataFrame:
    """Verdict of each Table 3 value: one row per set, one column per index.

    Parameters
    ----------
    frame : pd.DataFrame
        A :func:`robusthunt.analysis.table3.compare` frame.

    Returns
    -------
    pd.DataFrame
        One row per set, one column per index.
    """
    return frame.pivot(index="set", columns="index", values="verdict")[list(INDEX_NAMES)]


def checks_frame(checks: Sequence[RuleCheck]) -> pd.DataFrame:
    """Rule checks as a table: rule, where, the paper states, our evidence, verdict.

    Parameters
    ----------
    checks : Sequence[RuleCheck]
        The rule checks.

    Returns
    -------
    pd.DataFrame
        One row per check.
    """
    return pd.DataFrame([{"rule": c.key, "where": c.where, "the paper states": _markdown_text(c.statement),
                          "our evidence": _markdown_text(c.evidence), "verdict": c.verdict} for c in checks])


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
            return {f"{s} {i}": v for s, i, v in zip(items["set"], items["index"], items["verdict"])}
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


def summary_markdown(groups: Mapping[str, Mapping[str, str]], notes: Iterable[str] = ()) -> Markdown:
    """A short Markdown summary of what agrees and what does not (IPython Markdown).

    Parameters
    ----------
    groups : mapping
        Group label → {item name: verdict}.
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
        bad = [k for k, v in items.items() if v not in ("reproduced", "consistent", SAME)]
        tail = f"; not fully agreeing: {', '.join(bad)}" if bad and len(bad) <= 12 else (
            f"; {len(bad)} not fully agreeing" if bad else "; all agree")
        lines.append(f"- **{label}** ({len(items)}): {parts}{tail}.")
    lines += [f"- {n}" for n in notes]
    return Markdown("\n".join(lines))


def vehicle_summary(vehicle_table: pd.DataFrame, n_assumed: int, n_identified: int, hunt=None):
    """Notebook 01's summary: Appendix Table 1 values used as printed or changed, the values
    the paper does not give, and the hunting mode of the nominal design (a row of
    ``tables.modes_frame`` or None).

    Parameters
    ----------
    vehicle_table : pd.DataFrame
        A :func:`vehicle_frame` table.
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
    """Notebook 02's summary: Table 1 bounds as published or changed (a :func:`thresholds_frame`),
    the sample size against the paper's, and how many designs pass.

    Parameters
    ----------
    threshold_table : pd.DataFrame
        A :func:`thresholds_frame` table.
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
    items = {f"{r['index']} {r['bound']}": SAME if r["difference (-)"] == 0 else CHANGED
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
    return f"{label}: " + ", ".join(f"{k} {v:.{digits}f}" for k, v in values.items()) + "."


def macros_line(numbers: Mapping[str, str], generated: str | Path, section: str):
    """One line (Markdown) saying how many macros were written to which file (path relative
    to the repository root when inside it, else to the current directory).

    Parameters
    ----------
    numbers : Mapping[str, str]
        The macros written.
    generated : str | Path
        The ``generated`` folder.
    section : str
        The fragment's name (e.g. ``"03"``).

    Returns
    -------
    IPython.display.Markdown
        The line.
    """
    from IPython.display import Markdown

    path = Path(generated).resolve() / f"numbers-{section}.json"
    try:
        rel = path.relative_to(paths.ROOT)
    except ValueError:
        rel = Path(os.path.relpath(path))
        if rel.parts and rel.parts[0] == "..":      # outside the repository and the current directory
            rel = path.relative_to(path.parent.parent.parent)
    return Markdown(f"{len(numbers)} macros written to `{rel.as_posix()}` (collected in "
                    f"`{(rel.parent / 'numbers.tex').as_posix()}`).")


__all__ = ["plain", "vehicle_frame", "thresholds_frame", "conditions_frame", "search_size_frame", "counts_frame",
           "identified_frame", "rounded", "table3_frame", "table3_verdicts", "checks_frame", "verdicts_of",
           "summary_markdown",
           "difference_note", "vehicle_summary", "search_summary", "macros_line", "SAME", "CHANGED"]
