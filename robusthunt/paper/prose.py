"""Numbers typed by hand in prose: find every digit of a LaTeX (or Markdown) text that no
macro produced.

The manuscript's rule is that every count or computed number in its prose is a macro of
``generated/numbers.tex`` (or sits in a generated table).  :func:`typed_numbers` strips what
is not prose (comments, the preamble, displayed equations, tabulars, the arguments of
``\\ref``, ``\\cite``, ``\\label``, ``\\input``, ``\\texttt`` ...), drops every macro name
(``\\nSets`` is a number written by code), and returns each number left, unless an entry
of the allow-list (:data:`ALLOWED`, or the caller's) explains it: a cross-reference by
number to the paper or to ourselves ("Section~5", "Tables 1--3", "Eq.~(3)"), a subscript
that names something ($s_1$, $I_{cx}$), a unit's power, a name with a digit in it
("3-D"), or a constant of the paper quoted as the paper prints it.

The same function reads the notebooks' Markdown (a Markdown cell is prose with inline
``$...$`` math); pass ``markdown=True`` to skip fenced and inline code.
"""
from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterable, Sequence

#: commands whose (first) braced argument is a name, a file, a key or a length, not prose;
#: the command and its arguments are removed before scanning
NON_PROSE_COMMANDS = ("label", "ref", "eqref", "pageref", "autoref", "cref", "Cref", "figref", "hyperref",
                      "cite", "citep", "citet", "citealp", "citeauthor", "input", "include",
                      "includegraphics", "bibliography", "bibliographystyle", "texttt", "url", "href",
                      "drawnby", "counterwithin", "vspace", "hspace", "setlength", "addtolength",
                      "begin", "end", "newcommand", "renewcommand", "usepackage", "documentclass",
                      "graphicspath", "caption*", "rule", "resizebox", "scalebox", "linespread",
                      "fontsize", "multicolumn", "cmidrule", "arraystretch")
#: environments whose whole body is not prose (displayed math, tabulars: a table's cells are
#: generated or structural; its caption, outside the tabular, is scanned)
NON_PROSE_ENVIRONMENTS = ("equation", "equation*", "align", "align*", "gather", "gather*", "multline",
                          "displaymath", "tabular", "tabular*", "longtable", "verbatim", "lstlisting",
                          "tabularx")


@dataclasses.dataclass(frozen=True)
class Allowed:
    """One entry of an allow-list: a pattern that, matched around a number, explains it.

    Parameters
    ----------
    pattern : str
        A regular expression; a number is allowed when a match of it covers the number.
        It is searched in the prose with its macro names (``\\times10^{5}``), not in the
        arguments of non-prose commands, which are blanked.
    reason : str
        Why such a number may be typed by hand.
    """

    pattern: str
    reason: str


#: the allow-list every scan uses (callers add their own with ``allowed=``)
ALLOWED: tuple[Allowed, ...] = (
    Allowed(r"(?:Sections?|Tables?|Figs?\.|Figures?|Eqs?\.|Appendix|Appendices|[Nn]otebooks?|cell|"
            r"Conditions?|Type|[Ss]tep|Part|part)(?:~|\s)*\(?\d+[a-z]?\)?(?:\.\d+)*"
            r"(?:\s*(?:--|,|and|or|&)\s*~?\(?\d+[a-z]?\)?(?:\.\d+)*)*",
            "a cross-reference by number (the paper's or ours: section, table, figure, equation, notebook)"),
    Allowed(r"\b[SAB](?:\.?\d+)\b", "our own numbering scheme of extra and appendix tables (S1, A.1, B.1)"),
    Allowed(r"[_^]\{?-?\d+\}?", "a subscript or superscript: an index that names ($s_1$) or a power ($m^2$)"),
    Allowed(r"\b\d[- ]?D\b", "a dimension named with a digit (2-D, 3-D)"),
    Allowed(r"(?<![\w.])0\s*=\s*lower,\s*1\s*=\s*upper", "the ends of a normalised axis (0 and 1 by definition)"),
    Allowed(r"\\times\s*10\^\{?-?\d+\}?", "the power of ten of a value written by a macro"),
    Allowed(r"\b2\s*\\pi\b", "the constant of a definition ($f = \\omega/2\\pi$)"),
    Allowed(r"\bn\s*-\s*1\b", "the divisor of the sample standard deviation ($n-1$)"),
)

_NUMBER = re.compile(r"(?<![A-Za-z\\])\d+(?:[.,]\d+)*")


@dataclasses.dataclass(frozen=True)
class Typed:
    """A number typed by hand in prose.

    Parameters
    ----------
    line : int
        Its line in the original text (1-based).
    number : str
        The number as written.
    context : str
        The scanned text around it (what the scanner saw, macros removed).
    """

    line: int
    number: str
    context: str


def _blank(text: str, start: int, end: int) -> str:
    """``text`` with ``[start, end)`` replaced by spaces (newlines kept: line numbers stay)."""
    return text[:start] + re.sub(r"[^\n]", " ", text[start:end]) + text[end:]


def _braced_end(text: str, i: int) -> int:
    """The index just after the braced group that opens at ``text[i] == '{'``."""
    depth = 0
    for j in range(i, len(text)):
        if text[j] == "{" and (j == 0 or text[j - 1] != "\\"):
            depth += 1
        elif text[j] == "}" and text[j - 1] != "\\":
            depth -= 1
            if depth == 0:
                return j + 1
    return len(text)


def strip_non_prose(text: str, markdown: bool = False) -> str:
    """The text with everything that is not prose blanked out (same length, same lines).

    Parameters
    ----------
    text : str
        LaTeX source (a whole document: only the part between ``\\begin{document}`` and
        ``\\end{document}`` is kept, where both are there) or Markdown.
    markdown : bool, default False
        Markdown: blank fenced code blocks, inline code and HTML comments too.

    Returns
    -------
    str
        The text to scan: comments, non-prose environments and the arguments of
        :data:`NON_PROSE_COMMANDS` blanked (macro names are kept: the allow-list may
        name them, e.g. ``\\times10^5``).
    """
    if markdown:
        for pat in (r"```.*?```", r"~~~.*?~~~", r"`[^`\n]*`", r"<!--.*?-->"):
            for m in reversed(list(re.finditer(pat, text, re.S))):
                text = _blank(text, m.start(), m.end())
    else:
        for m in reversed(list(re.finditer(r"(?<!\\)%.*$", text, re.M))):
            text = _blank(text, m.start(), m.end())
        b, e = text.find(r"\begin{document}"), text.find(r"\end{document}")
        if b >= 0:
            text = _blank(text, 0, b)
        if e >= 0:
            text = _blank(text, e, len(text))
    for env in NON_PROSE_ENVIRONMENTS:
        pat = re.compile(rf"\\begin\{{{re.escape(env)}\}}.*?\\end\{{{re.escape(env)}\}}", re.S)
        for m in reversed(list(pat.finditer(text))):
            text = _blank(text, m.start(), m.end())
    for m in reversed(list(re.finditer(r"\\\[.*?\\\]|\$\$.*?\$\$", text, re.S))):
        text = _blank(text, m.start(), m.end())
    names = "|".join(re.escape(c) for c in sorted(NON_PROSE_COMMANDS, key=len, reverse=True))
    pat = re.compile(rf"\\(?:{names})(?![A-Za-z])\*?")
    while (m := pat.search(text)) is not None:
        end = m.end()
        while True:  # the optional [..] and braced {..} arguments that follow
            rest = re.match(r"\s*", text[end:])
            k = end + (rest.end() if rest else 0)
            if k < len(text) and text[k] == "[":
                close = text.find("]", k)
                end = close + 1 if close >= 0 else len(text)
            elif k < len(text) and text[k] == "{":
                end = _braced_end(text, k)
            else:
                break
        text = _blank(text, m.start(), end)
    return text


def _blank_macros(text: str) -> str:
    """``text`` with every macro name blanked (a macro's number is written by code)."""
    for m in reversed(list(re.finditer(r"\\[A-Za-z]+", text))):
        text = _blank(text, m.start(), m.end())
    return text


def typed_numbers(text: str, allowed: Sequence[Allowed] = (), markdown: bool = False,
                  context: int = 40) -> list[Typed]:
    """Every number in the prose of ``text`` that no macro produced and no allow-list entry explains.

    Parameters
    ----------
    text : str
        LaTeX source (or Markdown with ``markdown=True``).
    allowed : sequence of Allowed, default ()
        Entries added to :data:`ALLOWED` for this text (e.g. the paper's own constants,
        quoted with a citation).
    markdown : bool, default False
        Read ``text`` as Markdown (see :func:`strip_non_prose`).
    context : int, default 40
        Characters of context on each side in each result.

    Returns
    -------
    list of Typed
        One entry per number left, in the order of the text; empty when every number is
        a macro's or allowed.

    Examples
    --------
    >>> [t.number for t in typed_numbers(r"\\begin{document}Of 50 designs, \\nPassed{} pass (Table~1).\\end{document}")]
    ['50']
    """
    prose = strip_non_prose(text, markdown=markdown)
    scanned = _blank_macros(prose)
    covered: list[tuple[int, int]] = []
    for entry in (*ALLOWED, *allowed):
        covered += [(m.start(), m.end()) for m in re.finditer(entry.pattern, prose)]
    found = []
    for m in _NUMBER.finditer(scanned):
        if any(a <= m.start() and m.end() <= b for a, b in covered):
            continue
        line = scanned.count("\n", 0, m.start()) + 1
        around = re.sub(r"\s+", " ", scanned[max(0, m.start() - context):m.end() + context]).strip()
        found.append(Typed(line, m.group(0), around))
    return found


def report(found: Iterable[Typed], name: str = "") -> str:
    """The numbers found, one a line, for an assertion message.

    Parameters
    ----------
    found : iterable of Typed
        :func:`typed_numbers`.
    name : str, default ''
        The file's name, put before each line number.

    Returns
    -------
    str
        ``name:line: number  (context)`` lines.
    """
    return "\n".join(f"{name}:{t.line}: {t.number}   ({t.context})" for t in found)
