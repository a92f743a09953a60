"""Readable text of the notebooks: numbers as plain text, LaTeX as Unicode or HTML, index and
parameter names as their symbols, and :class:`Table`, a complete table with every number formatted by
what it is.

The frames, checks and descriptions of the other ``display_*`` modules are shown through these;
:mod:`robusthunt.paper.display` gathers them for the notebooks.
"""

from __future__ import annotations

import html as htmllib
import math
import re
from collections.abc import Mapping

import numpy as np
import pandas as pd

from ..names import INDEX_TEX, PARAMETER_TEX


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


__all__ = ["plain", "TEX_SYMBOLS", "tex_text", "symbol", "DECIMALS", "column_decimals", "cell_text", "TEXT_CELL",
           "Table"]
