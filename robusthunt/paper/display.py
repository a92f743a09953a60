"""Display frames of the notebooks: the paper's value beside ours, verdict tables, summaries.

Every function builds a :class:`pandas.DataFrame` (or an IPython Markdown object) from
computed results and from the published values read by the package's loaders
(``robusthunt.analysis.table3``, ``robusthunt.analysis.thresholds``, ``robusthunt.search.discrete``,
``robusthunt.model.vehicle.paper_table``), so that the notebooks type no numbers and define no
functions.  Nothing here is written to the paper: the LaTeX side is
:mod:`robusthunt.paper.tables`.
"""

from __future__ import annotations

import html as htmllib
import math
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from .. import paths
from ..analysis import models
from ..analysis.models import Setup
from ..model import units
from ..model import vehicle as vehicle_mod
from ..names import INDEX_NAMES, INDEX_TEX, PARAMETER_TEX
from .rules.registry import RuleCheck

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
        text = f"{xf:,.{decimals}f}"
        return text.rstrip("0").rstrip(".") if decimals else text      # 136,190 keeps its zero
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
    # an identified value (notebook 00) that replaces a printed one: same unit, same value as ours
    identified = [i for i in (vehicle_mod.identified_table(vehicle.source) if getattr(vehicle, "source", None) else [])
                  if isinstance(i.get("value"), float)]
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
        by = [i["name"] for i in identified if i.get("unit") == unit and np.isclose(float(i["value"]), ours, rtol=1e-9)]
        if by and not same:
            note = f"identified ({by[0]})"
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


# ----------------------------------------------------------------------------- readable text

#: LaTeX commands of the rule checks, the scorecard and the evidence texts, as Unicode
TEX_SYMBOLS = {r"\zeta": "ζ", r"\lambda": "λ", r"\rho": "ρ", r"\chi": "χ", r"\Delta": "Δ", r"\sigma": "σ",
               r"\mu": "μ", r"\eta": "η", r"\xi": "ξ", r"\psi": "ψ", r"\phi": "φ", r"\pm": "±", r"\to": "→",
               r"\times": "×", r"\cdot": "·", r"\geq": "≥", r"\leq": "≤", r"\ge": "≥", r"\le": "≤",
               r"\neq": "≠", r"\approx": "≈", r"\infty": "∞", r"\%": "%", r"\,": "\u2009", r"\;": " ",
               r"\ ": " ", r"\allowbreak": "", r"\&": "&", r"\_": "_"}
#: text-mode commands whose argument is kept (HTML tag of the argument, None: plain)
_TEX_WRAPPERS = {"mathrm": None, "text": None, "mathit": "i", "textit": "i", "emph": "i", "textbf": "b",
                 "mathbf": "b", "texttt": "code", "operatorname": None}
_WRAPPER_RE = re.compile(r"\\(" + "|".join(_TEX_WRAPPERS) + r")\{([^{}]*)\}")
_SCRIPT_RE = re.compile(r"([_^])(\{([^{}]*)\}|(\\[A-Za-z]+|\w))")


def _command(cmd: str) -> str:
    """The pattern of a LaTeX command: a word command not followed by a letter (``\\le``, not
    ``\\left``), a symbol command (``\\,``) as it is."""
    return re.escape(cmd) + (r"(?![A-Za-z])" if cmd[1:].isalpha() else "")


def _tex_math(tex: str, html: bool) -> str:
    """The inside of one ``$...$`` as text (``html``: sub/superscripts as tags)."""
    def script(m: re.Match) -> str:
        body = m.group(3) if m.group(3) is not None else m.group(4)
        if not html:
            return ("_" if m.group(1) == "_" else "^") + body
        tag = "sub" if m.group(1) == "_" else "sup"
        return f"<{tag}>{body}</{tag}>"
    for cmd in sorted(TEX_SYMBOLS, key=len, reverse=True):   # \leq before \le
        tex = re.sub(_command(cmd), lambda _m, s=TEX_SYMBOLS[cmd]: s, tex)
    prev = None
    while prev != tex:                                        # nested wrappers and scripts, innermost first
        prev = tex
        tex = _WRAPPER_RE.sub(lambda m: _wrap(m.group(2), m.group(1), html), tex)
        tex = _SCRIPT_RE.sub(script, tex)
    tex = re.sub(r"(?<![A-Za-z])-", "−", tex)
    tex = re.sub(r"\\([A-Za-z]+)", r"\1", tex)          # a command without a symbol: its name
    return tex.replace("{", "").replace("}", "")


def _wrap(body: str, command: str, html: bool) -> str:
    tag = _TEX_WRAPPERS[command]
    return f"<{tag}>{body}</{tag}>" if html and tag else body


def tex_text(tex: str, html: bool = False) -> str:
    """LaTeX text (a rule check's statement or evidence, a scorecard claim) as readable text:
    math as Unicode (ζ, λ, ρ, ±, →, a true minus), sub- and superscripts as ``<sub>``/``<sup>``
    (``html``) or ``_low`` (plain), ``--`` as an en dash; no ``$`` is left.

    Parameters
    ----------
    tex : str
        The LaTeX text.
    html : bool, default False
        True: HTML (the text outside the tags escaped); False: plain Unicode text.

    Returns
    -------
    str
        The text.
    """
    text = str(tex)
    parts = re.split(r"(?<!\\)\$", text)
    out = []
    for i, part in enumerate(parts):
        if html:
            part = htmllib.escape(part, quote=False)
        if i % 2:
            out.append(_tex_math(part, html))
        else:
            part = part.replace("---", "—").replace("--", "–")
            part = _WRAPPER_RE.sub(lambda m: _wrap(m.group(2), m.group(1), html), part)
            for cmd in sorted(TEX_SYMBOLS, key=len, reverse=True):
                part = re.sub(_command(cmd), lambda _m, s=TEX_SYMBOLS[cmd]: s, part)
            out.append(part)
    return "".join(out).replace(r"\$", "$")


def symbol(name: str, html: bool = True) -> str:
    """An index or design parameter's symbol (``zeta_low`` → ζ<sub>low</sub>), other names unchanged.

    Parameters
    ----------
    name : str
        A name of :data:`robusthunt.names.INDEX_NAMES` or ``PARAMETER_NAMES``, or any label.
    html : bool, default True
        HTML (subscripts as tags) or plain text.

    Returns
    -------
    str
        The symbol, or ``name`` itself.
    """
    tex = INDEX_TEX.get(name, PARAMETER_TEX.get(name))
    return tex_text(tex, html) if tex else (htmllib.escape(str(name), quote=False) if html else str(name))


#: Decimals of a table column by what it holds (the first pattern found in the lower-cased column
#: name wins): conicities 2, ζ and standard deviations 3, shares and ratios 2, frequencies 2, speeds and
#: seconds 0.
DECIMALS = (("conicit", 2), ("share", 2), ("fraction", 2), ("ratio", 2), ("tv_distance", 2), ("rho", 2),
            ("hypervolume", 3),
            ("freq", 2), ("hz", 2), ("speed", 0), ("km/h", 0), ("seconds", 0), ("(s)", 0), ("percentile", 1),
            ("[%]", 1), ("(%)", 1), ("zeta", 3), ("ζ", 3), ("std", 3), ("mae", 3), ("(-)", 3), ("real", 2),
            ("imag", 2), ("loss", 1))


def column_decimals(column) -> int | None:
    """Decimals of a column by its name (:data:`DECIMALS`); None when nothing matches.

    Parameters
    ----------
    column : str or tuple
        The column label (a tuple: its levels joined).

    Returns
    -------
    int | None
        The decimals.
    """
    label = " ".join(map(str, column)) if isinstance(column, tuple) else str(column)
    label = label.lower()
    for pattern, digits in DECIMALS:
        if pattern in label:
            return digits
    return None


def cell_text(value, digits: int | None = None, html: bool = False) -> str:
    """One table cell as text: integers with thousands separators, booleans yes/no, floats with
    ``digits`` decimals (None: integers as such, else :func:`plain`), missing values "–", LaTeX
    text through :func:`tex_text`, index and parameter names as their symbols.

    Parameters
    ----------
    value : object
        The cell.
    digits : int | None, default None
        Decimals of a float.
    html : bool, default False
        HTML or plain text.

    Returns
    -------
    str
        The text.
    """
    if isinstance(value, (list, tuple, np.ndarray)):
        return ", ".join(cell_text(v, digits, html) for v in value)
    if value is None or value is pd.NA or (isinstance(value, (float, np.floating)) and math.isnan(value)):
        return "–"
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (int, np.integer)):
        return f"{int(value):,}".replace("-", "−")
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if math.isinf(v):
            return "∞" if v > 0 else "−∞"
        if digits is None:                 # a small value (a p-value): three significant digits
            small = f"{v:.2e}" if abs(v) < 1e-3 else f"{v:.3g}"
            return (small if 0 < abs(v) < 1e-2 else plain(v)).replace("-", "−")
        return f"{v:,.{digits}f}".replace("-", "−")
    text = str(value)
    if text in INDEX_TEX or text in PARAMETER_TEX:
        return symbol(text, html)
    return tex_text(text, html)


#: a text column with a cell longer than this (characters) is left-aligned in HTML (statements, evidence)
TEXT_CELL = 24


def _is_count(v) -> bool:
    """A float that is a whole number of at least 1 (a count in a column of ζ-like values)."""
    return isinstance(v, (float, np.floating)) and math.isfinite(v) and abs(v) >= 1 and float(v).is_integer()


class Table:
    """A table for a notebook: every row and column shown (no truncation), numbers formatted by
    what they are (:func:`column_decimals`, or ``digits``), LaTeX as readable text, a caption.

    Displays as HTML (``_repr_html_``) and as plain text (``repr``), both complete.

    Parameters
    ----------
    frame : pd.DataFrame
        The values.
    caption : str, default ""
        What the table shows (plain text; units belong in the column names).
    digits : Mapping[str, int] | int | None, default None
        Decimals per column (or for every float column); the rest by :func:`column_decimals`.
    index : bool, default False
        Show the frame's index (its row labels).
    """

    def __init__(self, frame: pd.DataFrame, caption: str = "", digits: Mapping[str, int] | int | None = None,
                 index: bool = False):
        self.frame = frame
        self.caption = caption
        self.digits = digits
        self.index = index

    def _decimals(self, column) -> int | None:
        if isinstance(self.digits, int):
            return self.digits
        if isinstance(self.digits, Mapping) and column in self.digits:
            return self.digits[column]
        return column_decimals(column)

    def text_frame(self, html: bool = False) -> pd.DataFrame:
        """The table as a frame of formatted text.

        Parameters
        ----------
        html : bool, default False
            HTML or plain text cells and labels.

        Returns
        -------
        pd.DataFrame
            Same shape and labels (labels formatted too).
        """
        f = self.frame
        cols = {}
        for j, c in enumerate(f.columns):
            d = self._decimals(c)
            col = f.iloc[:, j]
            integral = d is None and col.dtype.kind == "f" and bool(
                np.all(np.isnan(col.to_numpy(float)) | (col.to_numpy(float) == np.round(col.to_numpy(float)))))
            auto = d is not None and d >= 3 and not isinstance(self.digits, int) and not (
                isinstance(self.digits, Mapping) and c in self.digits)
            cols[j] = [cell_text(int(v) if (integral or (auto and _is_count(v))) and not (
                isinstance(v, float) and not math.isfinite(v)) else v, d, html) for v in col]
            if html and col.dtype == object and any(isinstance(v, str) and len(v) > TEXT_CELL for v in col):
                cols[j] = [f'<div style="text-align: left">{t}</div>' for t in cols[j]]   # prose reads left-aligned
        out = pd.DataFrame({j: v for j, v in cols.items()}, index=range(len(f)))

        def label(x):
            return tuple(label(y) for y in x) if isinstance(x, tuple) else cell_text(x, None, html) if not (
                isinstance(x, str) and x == "") else ""
        out.columns = pd.MultiIndex.from_tuples([label(c) for c in f.columns]) if isinstance(
            f.columns, pd.MultiIndex) else [label(c) for c in f.columns]
        if self.index and isinstance(f.index, pd.MultiIndex):
            out.index = pd.MultiIndex.from_tuples([label(i) for i in f.index],
                                                  names=[label(n) if n is not None else None for n in f.index.names])
        elif self.index:
            out.index = [label(i) for i in f.index]
            out.index.name = label(f.index.name) if f.index.name is not None else None
        return out

    def _repr_html_(self) -> str:
        body = self.text_frame(html=True).to_html(escape=False, index=self.index, border=0, na_rep="–",
                                                  classes="robusthunt-table", max_rows=None, max_cols=None)
        if self.caption:
            caption = f'<caption style="text-align: left">{htmllib.escape(self.caption)}</caption>'
            body = body.replace("<thead>", f"{caption}\n<thead>", 1)
        return body

    def __repr__(self) -> str:
        text = self.text_frame().to_string(index=self.index, max_rows=None, max_cols=None, max_colwidth=None)
        return f"{self.caption}\n{text}" if self.caption else text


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


def parameters_markdown(params: Mapping[str, object], namespace: Mapping[str, object]) -> Markdown:
    """What the parameter cells above do not show, said once: the parameters left None there whose
    value came from ``data/`` (e.g. the seed of ``robusthunt/data/paper/search.toml``), and the
    values the checks converted.  The two cells above (the defaults and papermill's injected
    values) show the rest; no parameter is listed a second time.

    Parameters
    ----------
    params : Mapping[str, object]
        The checked parameters (:func:`robusthunt.paper.params.check_parameters`).
    namespace : Mapping[str, object]
        The notebook's ``globals()``: the raw values of the cells.

    Returns
    -------
    IPython.display.Markdown
        One sentence.
    """
    from IPython.display import Markdown

    filled = [f"`{k}` = {htmllib.escape(str(v), quote=False)}" for k, v in params.items()
              if v is not None and namespace.get(k) is None]
    if not filled:
        return Markdown("Parameters: as in the cells above (this notebook's defaults, then papermill's injected "
                        "values); a parameter left None takes the value of `data/`.")
    return Markdown("Parameters: as in the cells above; those left None there take the value of `data/`: "
                    + ", ".join(filled) + ".")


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


def _bound_change(rows: pd.DataFrame) -> str:
    return "; ".join(f"{b} {cell_text(float(p), 3)} → {cell_text(float(t), 3)}"
                     for b, p, t in zip(rows["bound"], rows["paper_value"], rows["threshold"]))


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
        rows.append({"condition": o["name"], "index": o["index"], "ours (designs)": int(o["our_count"]),
                     "paper (designs)": int(o["paper_count"]),
                     "bound giving the paper's count: paper → needed (-)": _bound_change(g),
                     "or an offset of the index (-)": float(o["delta"]),
                     "Table 3 MAE of the index, before → after (-)":
                         f"{cell_text(float(o['mae_before']), 3)} → {cell_text(float(o['mae_after']), 3)} "
                         f"(tolerance {cell_text(float(o['tolerance']), 3)})",
                     "sets passing Table 1, before → after":
                         f"{int(o['n_table1_before'])} → {int(o['n_table1_after'])}",
                     "distinct polylines": int(poly.loc[c, "n_polylines"]),
                     "implied sample size (designs)": int(round(float(implied.loc[c, "implied_n"])))})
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


def rule_text(rule) -> str:
    """A hunting-mode rule (:class:`robusthunt.model.modes.HuntingRule`) in words, from its values:
    the frequency band, the wheelsets' least kinetic-energy share and, where the rule has one,
    the frames' largest share (its frame clause).

    Parameters
    ----------
    rule : HuntingRule
        The rule.

    Returns
    -------
    str
        One clause, e.g. "a mode of 0.5–12 Hz whose wheelsets carry a kinetic-energy share of at
        least 0.02 and whose bogie frames carry at most 0.8 of it".
    """
    text = (f"a mode of {plain(rule.f_min_hz)}–{plain(rule.f_max_hz)} Hz whose wheelsets carry a kinetic-energy "
            f"share of at least {plain(rule.min_wheelset_share)}")
    if rule.max_frame_share < 1.0:
        text += f" and whose bogie frames carry at most {plain(rule.max_frame_share)} of it"
    return text


#: What distinguishes each named model (its role; the values come from its files)
MODEL_ROLES = {"physical": "the default: its rule was fixed by the physics before any fit, and the vehicle values "
                           "the paper leaves out were identified under it",
               "identified": "the first identification, kept beside it: its rule and its conicity grid were fitted",
               "handbook": "nothing fitted: handbook values for what the paper leaves out"}


def models_markdown(setups: Mapping[str, Setup]) -> Markdown:
    """The named models, one bullet each, from their own files: folder, hunting rule
    (:func:`rule_text`) and how the two robustness indices are sampled.

    Parameters
    ----------
    setups : Mapping[str, Setup]
        Model name → its set-up (:func:`robusthunt.analysis.models.load`).

    Returns
    -------
    IPython.display.Markdown
        The bullets.
    """
    from IPython.display import Markdown

    lines = []
    for name, s in setups.items():
        folder = Path(os.path.relpath(s.vehicle.source, paths.ROOT)).parent.as_posix() if getattr(
            s.vehicle, "source", None) else ""
        st = s.settings
        lines.append(f"* **{name}** (`{folder}/`), {MODEL_ROLES.get(name, 'a named model')}. Hunting: "
                     f"{rule_text(s.rule)}. std(ζ<sub>λ</sub>) over {st.n_conicities:,} conicities from "
                     f"{plain(st.conicity_min)} to {plain(st.conicity_max)} (ddof {st.ddof_lambda}); "
                     f"std(ζ<sub>par</sub>) over {st.n_par:,} perturbations of ±{plain(100 * st.relative_range)} % "
                     f"(ddof {st.ddof_par}).")
    return Markdown("\n".join(lines))


def coordinates_markdown(mdl, parts) -> Markdown:
    """Notebook 01's sentence on the coordinates and states, from the built model.

    Parameters
    ----------
    mdl : robusthunt.model.car.CarModel
        The model (``ndof``, ``node_names``).
    parts : robusthunt.model.statespace.SystemParts
        Its state-space parts (``nstate``).

    Returns
    -------
    IPython.display.Markdown
        The sentence.
    """
    from IPython.display import Markdown

    n_nodes = len(mdl.node_names)
    return Markdown(f"{mdl.ndof} body coordinates plus one massless node per Maxwell damper ({n_nodes}): "
                    f"{mdl.ndof + n_nodes} coordinates. The nodes are kept as first-order states (the dashpot "
                    f"elongations), so the state vector has 2·{mdl.ndof} + {n_nodes} = {parts.nstate} entries.")


def vehicle_markdown(vehicle_table: pd.DataFrame) -> Markdown:
    """Which values of Appendix Table 1 the model uses as printed and which it changes, from a
    :func:`vehicle_frame` table (so that no sentence says more than the table).

    Parameters
    ----------
    vehicle_table : pd.DataFrame
        A :func:`vehicle_frame` table.

    Returns
    -------
    IPython.display.Markdown
        The sentence.
    """
    from IPython.display import Markdown

    changed = vehicle_table[vehicle_table["status"] != SAME]
    text = f"The model uses {len(vehicle_table) - len(changed)} of the {len(vehicle_table)} values as printed"
    if len(changed):
        text += "; it changes " + "; ".join(
            f"{r['symbol']} ({r['definition'][:1].lower() + r['definition'][1:]}: {r['paper']} → {r['ours']} "
            f"{r['unit']}, {r['status']})" for _, r in changed.iterrows())
    return Markdown(text + ".")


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


__all__ = ["plain", "vehicle_frame", "thresholds_frame", "conditions_frame", "search_size_frame", "counts_frame",
           "identified_frame", "table3_frame", "table3_verdicts", "verdicts_of",
           "summary_markdown",
           "difference_note", "vehicle_summary", "search_summary", "macros_line", "SAME", "CHANGED", "tex_text",
           "symbol",
           "column_decimals", "cell_text", "Table", "checks_table", "statement_verdicts", "parameters_markdown",
           "scorecard_table", "forensics_tables", "show_tightening", "rule_text",
           "models_markdown", "coordinates_markdown", "vehicle_markdown", "MODEL_ROLES",
           "identification_summary", "AGREEING",
           "hypervolume_table", "front_sizes", "TEXT_CELL"]
