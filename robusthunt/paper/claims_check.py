"""The checker of the claims registry (:mod:`robusthunt.paper.claims`): what the abstract and the
Conclusions of the manuscript type by hand.

Every statement about agreement there is a claim macro, whose qualifier words and numbers are
generated from the verdicts.  :func:`check_text` reports what is typed instead: a number
(:func:`robusthunt.paper.prose.typed_numbers`), a count spelled out (:data:`NUMBER_WORDS`), a
qualifier word (:data:`QUALIFIERS`) or a macro that a claim supersedes (``Claim.supersedes``: a
bare verdict count such as ``\\physWithinFitTol``, whose sentence would be typed around it)::

    python -m robusthunt.cli.claims                 # paper/main.tex; exit 1 naming each finding
"""
from __future__ import annotations

import dataclasses
import re
from collections.abc import Mapping

from ..errors import RobusthuntError
from . import prose
from .claims import REGISTRY, Claim

#: qualifier words that state agreement; in the abstract and the Conclusions only a claim may write them
QUALIFIERS = ("predictive", "predict", "predicts", "reproduced", "reproduce", "reproduces", "agree", "agrees",
              "agreement", "fixed", "no frame", "every", "all", "none", "passes", "pass", "fails", "fail", "hold",
              "holds", "closely", "within")
#: counts spelled out (a count is a macro's, as a digit is)
NUMBER_WORDS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven",
                "twelve", "twice", "both", "half", "single")
#: compound names in which a number word is no count (the paper's terms)
NAMED = (r"single-index", r"one set at a time")


def sections(tex: str) -> dict[str, tuple[int, str]]:
    """The abstract and the Conclusions of a manuscript, with the line each starts on.

    Parameters
    ----------
    tex : str
        The LaTeX source (``paper/main.tex``).

    Returns
    -------
    dict
        ``abstract`` (the ``abstract`` environment) and ``conclusions`` (from ``\\section{Conclusions}``
        up to the next ``\\section``, ``\\appendix`` or ``\\bibliography``) → (first line, text).
    """
    a = re.search(r"\\begin\{abstract\}(.*?)\\end\{abstract\}", tex, re.S)
    c = re.search(r"\\section\{Conclusions\}(.*?)(?=\\section|\\appendix|\\bibliographystyle|\\end\{document\})",
                  tex, re.S)
    if a is None or c is None:
        raise RobusthuntError("no abstract environment or no \\section{Conclusions} in the manuscript")
    return {name: (tex.count("\n", 0, m.start(1)) + 1, m.group(1)) for name, m in (("abstract", a), ("conclusions", c))}


@dataclasses.dataclass(frozen=True)
class Finding:
    """A word or number of the abstract or the Conclusions that no claim produced.

    Parameters
    ----------
    part : str
        ``abstract`` or ``conclusions``.
    line : int
        Its line in the manuscript.
    what : str
        ``number``, ``number word``, ``qualifier`` or ``superseded macro``.
    text : str
        The word, number or macro.
    """

    part: str
    line: int
    what: str
    text: str


def check_text(tex: str, registry: Mapping[str, Claim] | None = None) -> list[Finding]:
    """Every number, spelled-out count, qualifier word and superseded macro typed in the abstract and
    the Conclusions.

    Parameters
    ----------
    tex : str
        The manuscript's LaTeX source.
    registry : Mapping, optional
        The claims (default :data:`REGISTRY`).

    Returns
    -------
    list of Finding
        Empty when every agreement word and number there is a claim's.
    """
    registry = REGISTRY if registry is None else registry
    superseded = {m for c in registry.values() for m in c.supersedes}
    found = []
    for part, (first, body) in sections(tex).items():
        # a document wrapper so that prose.strip_non_prose keeps the body; \ref, \cite ... are blanked
        scanned = prose.strip_non_prose(r"\begin{document}" + body + r"\end{document}")
        for t in prose.typed_numbers(r"\begin{document}" + body + r"\end{document}"):
            found.append(Finding(part, first + t.line - 1, "number", t.number))
        for m in re.finditer(r"\\([A-Za-z]+)", scanned):
            if m.group(1) in superseded:
                found.append(Finding(part, first + scanned.count("\n", 0, m.start()), "superseded macro", m.group(1)))
        words = re.sub(r"\\[A-Za-z]+", lambda m: " " * len(m.group(0)), scanned)
        for pat in NAMED:
            words = re.sub(pat, lambda m: " " * len(m.group(0)), words, flags=re.I)
        for what, vocab in (("qualifier", QUALIFIERS), ("number word", NUMBER_WORDS)):
            for w in vocab:
                word = re.escape(w).replace(r"\ ", r"\s+")
                for m in re.finditer(rf"(?<![A-Za-z-]){word}(?![A-Za-z-])", words, re.I):
                    found.append(Finding(part, first + words.count("\n", 0, m.start()), what, m.group(0)))
    return sorted(found, key=lambda f: (f.line, f.text))
