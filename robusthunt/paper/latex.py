"""LaTeX text: number formatting, ``numbers.tex`` macros, escaping and booktabs tables.

* **Macros** (:func:`update_numbers`): each notebook stores the numbers the manuscript
  quotes as a JSON fragment ``generated/numbers-<section>.json``; ``numbers.tex`` is
  rebuilt from all fragments, one ``\\newcommand`` per number.
* **Tables** (:func:`latex_table`, :func:`write_tex`): one booktabs table per file.
* **Thresholds as the paper prints them** (:func:`fmt_bound`, :func:`threshold_text`).
"""
from __future__ import annotations

import json
import math
import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

import numpy as np

from .. import paths
from ..analysis.indices import IndexSettings
from ..analysis.thresholds import SingleIndexCondition, Thresholds
from ..names import INDEX_NAMES
from ..store import write_text_atomic

_MACRO = re.compile(r"^[A-Za-z]+$")


def check_macro_name(name: str) -> str:
    """A LaTeX macro name: letters only (no digits, no underscores).

    Parameters
    ----------
    name : str
        The candidate name.

    Returns
    -------
    str
        ``name``; ``ValueError`` unless it is letters only.
    """
    if not isinstance(name, str) or not _MACRO.match(name):
        raise ValueError(f"macro name {name!r}: must be letters only (LaTeX control words), e.g. 'nPassed'")
    return name


_DIGIT_WORDS = ("Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine")


def macro_key(*parts) -> str:
    """Join parts into a macro name: ``macro_key("zetaLow", "s", 1)`` → ``zetaLowSOne``.

    Parameters
    ----------
    *parts : str or int
        Words and numbers (numbers spelled out: 1 → ``One``).

    Returns
    -------
    str
        The macro name, letters only.
    """
    out = ""
    for p in parts:
        s = str(p)
        s = "".join(_DIGIT_WORDS[int(ch)] if ch.isdigit() else ch for ch in s)
        s = re.sub(r"[^A-Za-z]+(.)", lambda m: m.group(1).upper(), s)
        s = re.sub(r"[^A-Za-z]", "", s)
        out += s[:1].upper() + s[1:] if out else s
    return check_macro_name(out)


def fmt(x, digits: int = 3, signed: bool = False, thousands: bool = True) -> str:
    """A number as LaTeX text: fixed decimals, thousands separated by a thin space.

    Integers print without decimals; NaN → ``n/a``; ±inf → ``$>$ limit``-free ``$\\infty$``.

    Parameters
    ----------
    x : float, int, bool or None
        The value.
    digits : int, default 3
        Decimals of a float.
    signed : bool, default False
        Print a ``+`` for positive values.
    thousands : bool, default True
        Separate thousands with a thin space.

    Returns
    -------
    str
        The LaTeX text.
    """
    if x is None:
        return "n/a"
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    if isinstance(x, (int, np.integer)):
        s = f"{int(x):,}" if thousands else str(int(x))
        return s.replace(",", r"\,")
    xf = float(x)
    if math.isnan(xf):
        return "n/a"
    if math.isinf(xf):
        return r"$\infty$" if xf > 0 else r"$-\infty$"
    s = f"{xf:{'+' if signed else ''},.{digits}f}" if thousands else f"{xf:{'+' if signed else ''}.{digits}f}"
    s = s.replace(",", r"\,")
    return s.replace("-", "$-$") if s.startswith("-") else s


def update_numbers(folder: str | Path, section: str, values: Mapping[str, str]) -> Path:
    """Store a notebook's macros and rebuild ``folder/numbers.tex`` from every fragment.

    Returns the path of ``numbers.tex``.  A name defined in two fragments is an error.

    Parameters
    ----------
    folder : str | Path
        the ``generated`` folder of the output (``paper/generated``).
    section : str
        fragment name (one per notebook, e.g. ``"03"``).
    values : Mapping[str, str]
        macro name (letters only) -> LaTeX text (already formatted, see :func:`fmt`).

    Returns
    -------
    Path
        The path of ``numbers.tex``.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    vals = {}
    for k, v in values.items():
        check_macro_name(k)
        if not isinstance(v, str):
            raise TypeError(f"macro {k}: value must be formatted LaTeX text (str), got {type(v).__name__}")
        vals[k] = v
    frag = folder / f"numbers-{section}.json"
    write_text_atomic(frag, json.dumps(vals, indent=1, sort_keys=True, ensure_ascii=False) + "\n")
    return write_numbers(folder)


def read_fragments(folder: str | Path) -> dict[str, dict[str, str]]:
    """All macro fragments of ``folder`` → {section: {name: text}}.

    Parameters
    ----------
    folder : str | Path
        The ``generated`` folder.

    Returns
    -------
    dict[str, dict[str, str]]
        Section → macro name → LaTeX text.
    """
    out = {}
    for p in sorted(Path(folder).glob("numbers-*.json")):
        out[p.stem.removeprefix("numbers-")] = json.loads(p.read_text(encoding="utf-8"))
    return out


def write_numbers(folder: str | Path) -> Path:
    """(Re)write ``folder/numbers.tex`` from the fragments in ``folder``.

    Parameters
    ----------
    folder : str | Path
        The ``generated`` folder.

    Returns
    -------
    Path
        The path of ``numbers.tex``.
    """
    folder = Path(folder)
    seen: dict[str, str] = {}
    lines = ["% Generated by the notebooks (robusthunt.paper.latex.update_numbers); do not edit.",
             "% One macro per number quoted in paper/main.tex."]
    for section, vals in read_fragments(folder).items():
        lines.append(f"% --- from notebook {section}")
        for k in sorted(vals):
            if k in seen:
                raise ValueError(f"macro \\{k} defined by notebook {seen[k]} and by notebook {section}")
            seen[k] = section
            lines.append(f"\\newcommand{{\\{k}}}{{{vals[k]}}}")
    path = folder / "numbers.tex"
    return write_text_atomic(path, "\n".join(lines) + "\n")


def parse_numbers(path: str | Path) -> dict[str, str]:
    """Read back ``numbers.tex`` → {macro name: text} (for tests and checks).

    Parameters
    ----------
    path : str | Path
        A ``numbers.tex`` file.

    Returns
    -------
    dict[str, str]
        Macro name → LaTeX text.
    """
    out = {}
    for m in re.finditer(r"^\\newcommand\{\\([A-Za-z]+)\}\{(.*)\}$", Path(path).read_text(encoding="utf-8"), re.M):
        out[m.group(1)] = m.group(2)
    return out


_TEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
                "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}


def tex_escape(text) -> str:
    """Plain text → LaTeX (escapes & % $ # _ { } ~ ^ \\).

    Parameters
    ----------
    text : str
        Plain text.

    Returns
    -------
    str
        The LaTeX text.
    """
    return "".join(_TEX_SPECIAL.get(ch, ch) for ch in str(text))


def path_tex(path: str | Path) -> str:
    """A file's path as the manuscript shows it: relative to the repository root, in
    ``\\texttt``, breakable after each ``/``.

    Parameters
    ----------
    path : str | Path
        The file (absolute, or relative to the repository root).

    Returns
    -------
    str
        The LaTeX text, e.g. ``\\texttt{robusthunt/\\allowbreak data/...}``; a path outside the
        repository is shown whole.
    """
    p = Path(path)
    try:
        p = p.resolve().relative_to(paths.ROOT)
    except ValueError:
        pass
    return r"\texttt{" + breakable(p.as_posix()) + "}"


def breakable(text) -> str:
    """Plain text → LaTeX (:func:`~robusthunt.paper.latex.tex_escape`) that may break after each ``/``
    (a file path in a narrow column).

    Parameters
    ----------
    text : str
        Plain text.

    Returns
    -------
    str
        The LaTeX text.
    """
    return tex_escape(text).replace("/", r"/\allowbreak ")


def latex_table(header: Sequence[str] | Sequence[Sequence[str]], rows: Sequence[Sequence[str]], colspec: str,
                caption: str | None = None, label: str | None = None, notes: str | None = None,
                long: bool = False, size: str = r"\small", midrules_after: Iterable[int] = ()) -> str:
    """A booktabs table.  Cells are LaTeX already (use :func:`tex_escape` for plain text).

    Parameters
    ----------
    header : Sequence[str] | Sequence[Sequence[str]]
        one header row, or several (e.g. a grouping row with ``\\multicolumn``).
    rows : Sequence[Sequence[str]]
        body rows; each must have as many cells as ``colspec`` has columns.
    colspec : str
        tabular column specification, e.g. ``"lrrr"``.
    caption : str | None, default None
        The table's caption (LaTeX); ``None`` for none.
    label : str | None, default None
        Its ``\\label``; ``None`` for none.
    notes : str | None, default None
        A note under the table (LaTeX); ``None`` for none.
    long : bool, default False
        a ``longtable`` (page-breaking) instead of ``table`` + ``tabular``.
    size : str, default '\\small'
        Font size command, e.g. ``\\small``.
    midrules_after : Iterable[int], default ()
        body row indices after which to draw a ``\\midrule``.

    Returns
    -------
    str
        The LaTeX source of the table.
    """
    ncol = len(re.findall(r"[lcrpXmb](?:\{[^}]*\})?", re.sub(r"@\{[^}]*\}|>\{[^}]*\}|<\{[^}]*\}", "", colspec)))
    heads = [header] if header and isinstance(header[0], str) else list(header)
    for r in rows:
        if len(r) != ncol:
            raise ValueError(f"row {list(r)!r} has {len(r)} cells, the table has {ncol} columns")
    mids = set(midrules_after)
    body = []
    for i, r in enumerate(rows):
        body.append(" & ".join(r) + r" \\")
        if i in mids and i != len(rows) - 1:
            body.append(r"\midrule")
    head = [" & ".join(h) + r" \\" for h in heads]
    out = ["% Generated by robusthunt.paper.latex.latex_table; do not edit."]
    if long:
        out += [r"\begingroup" + size, rf"\begin{{longtable}}{{{colspec}}}"]
        if caption:
            out.append(rf"\caption{{{caption}}}" + (rf"\label{{{label}}}" if label else "") + r"\\")
        out += [r"\toprule", *head, r"\midrule", r"\endfirsthead", r"\toprule", *head, r"\midrule", r"\endhead",
                r"\bottomrule", r"\endlastfoot", *body, r"\end{longtable}"]
        if notes:
            out.append(rf"\par\footnotesize {notes}\par")
        out.append(r"\endgroup")
    else:
        out += [r"\begin{table}[htbp]", r"\centering", size]
        if caption:
            out.append(rf"\caption{{{caption}}}" + (rf"\label{{{label}}}" if label else ""))
        out += [rf"\begin{{tabular}}{{{colspec}}}", r"\toprule", *head, r"\midrule", *body, r"\bottomrule",
                r"\end{tabular}"]
        if notes:
            out.append(rf"\par\smallskip\parbox{{0.95\linewidth}}{{\footnotesize {notes}}}")
        out.append(r"\end{table}")
    return "\n".join(out) + "\n"


def write_tex(folder: str | Path, name: str, text: str) -> Path:
    """Write ``folder/name.tex``; returns the path.

    Parameters
    ----------
    folder : str | Path
        The output folder.
    name : str
        The file's name without ``.tex``.
    text : str
        The LaTeX source.

    Returns
    -------
    Path
        The path.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    p = folder / f"{name}.tex"
    p.write_text(text, encoding="utf-8")
    return p


def fmt_bound(x: float) -> str:
    """A threshold as the paper prints it: at least 2 and at most 3 decimals (-0.40, 0.045).

    Parameters
    ----------
    x : float
        The threshold.

    Returns
    -------
    str
        The text.
    """
    if not math.isfinite(x):
        return fmt(x)
    s = f"{x:.3f}"
    if s.endswith("0"):
        s = s[:-1]
    return s.replace("-", "$-$") if s.startswith("-") else s


def threshold_text(lo: float, hi: float) -> str:
    """A range as the paper writes it: ``[-0.40, 0.05]``, ``$\\leq$ 0.045`` or ``$\\geq$ ...``.

    Parameters
    ----------
    lo : float
        Lower bound (``-inf``: none).
    hi : float
        Upper bound (``inf``: none).

    Returns
    -------
    str
        The LaTeX text.
    """
    if math.isfinite(lo) and math.isfinite(hi):
        return f"[{fmt_bound(lo)}, {fmt_bound(hi)}]"
    if math.isfinite(hi):
        return rf"$\leq$ {fmt_bound(hi)}"
    if math.isfinite(lo):
        return rf"$\geq$ {fmt_bound(lo)}"
    return "any"


def threshold_macros(thresholds: Thresholds, prefix: str = "thr") -> dict[str, str]:
    """Macros of the thresholds in use: ``\\thrZetaLowMin`` ... and the ranges ``\\thrZetaLow``.

    Parameters
    ----------
    thresholds : Thresholds
        Table 1 (possibly overridden).
    prefix : str, default 'thr'
        Prefix of the macro names.

    Returns
    -------
    dict[str, str]
        Macro name → LaTeX text.
    """
    out = {}
    for i in INDEX_NAMES:
        c = thresholds[i]
        out[macro_key(prefix, i)] = threshold_text(c.min, c.max)
        for bound, x in (("min", c.min), ("max", c.max)):
            if math.isfinite(x):
                out[macro_key(prefix, i, bound)] = fmt_bound(x)
        out[macro_key(prefix, i, "speed")] = fmt(c.speed_kmh, 0)
        out[macro_key(prefix, i, "conicity")] = fmt(c.conicity, 2)
    return out


def index_settings_macros(st: IndexSettings) -> dict[str, str]:
    """Macros of how the robustness indices are sampled (the index settings ``st`` of a model).

    Parameters
    ----------
    st : IndexSettings
        The index settings.

    Returns
    -------
    dict[str, str]
        Macro name → LaTeX text.
    """
    return {"nParSamples": fmt(st.n_par), "parRangePercent": fmt(100 * st.relative_range, 0),
            "lambdaRange": f"{fmt(st.conicity_min, 2)}--{fmt(st.conicity_max, 2)}", "nLambda": fmt(st.n_conicities),
            "lambdaStep": fmt((st.conicity_max - st.conicity_min) / max(st.n_conicities - 1, 1), 2)}


def condition_macros(conditions: Sequence[SingleIndexCondition]) -> dict[str, str]:
    """Macros of the single-index conditions: ``\\condOne`` = the range text, etc.

    Parameters
    ----------
    conditions : Sequence[SingleIndexCondition]
        The Section 3.2 conditions.

    Returns
    -------
    dict[str, str]
        Macro name → LaTeX text.
    """
    return {macro_key("cond", c.number): threshold_text(c.min, c.max) for c in conditions}



#: an overfull box in a LaTeX log: ``Overfull \hbox (37.0pt too wide) in paragraph at lines 3--4``
_OVERFULL = re.compile(r"^Overfull \\([hv])box \((-?[\d.]+)pt too (?:wide|high)\) (.*)$", re.M)


def overfull_boxes(log: str, hbox_tolerance_pt: float = 1.0) -> list[tuple[str, float, str]]:
    """The overfull boxes of a LaTeX log that a reader would see.

    Every overfull ``\\vbox`` counts (material below the page's bottom edge); an overfull
    ``\\hbox`` counts when it sticks out by more than ``hbox_tolerance_pt`` (TeX reports
    boxes a fraction of a point too wide that no reader can see).

    Parameters
    ----------
    log : str
        The text of a ``.log`` file of pdfLaTeX.
    hbox_tolerance_pt : float, default 1.0
        How far an ``\\hbox`` may stick out, in pt.

    Returns
    -------
    list of (str, float, str)
        ``(kind, amount_pt, where)``: ``"hbox"`` or ``"vbox"``, how far it sticks out, the
        rest of the log line (e.g. ``"in paragraph at lines 12--14"``, ``"has occurred while
        \\output is active"``); empty when the build fits its pages.

    Examples
    --------
    >>> overfull_boxes("Overfull \\\\hbox (0.5pt too wide) in paragraph at lines 1--2\\n"
    ...                "Overfull \\\\vbox (3.0pt too high) has occurred while \\\\output is active\\n")
    [('vbox', 3.0, 'has occurred while \\\\output is active')]
    """
    found = [(f"{m.group(1)}box", float(m.group(2)), m.group(3).strip()) for m in _OVERFULL.finditer(log)]
    return [f for f in found if f[0] == "vbox" or f[1] > hbox_tolerance_pt]
