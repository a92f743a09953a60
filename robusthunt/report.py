"""Alias of :mod:`robusthunt.paper`, kept so that old imports (``robusthunt.report.fmt``)
keep working.

Everything that lived here has one home in the :mod:`robusthunt.paper` subpackage:
notebook parameters (:mod:`~robusthunt.paper.params`), the search cache
(:mod:`~robusthunt.paper.cache`), numbers.tex and LaTeX (:mod:`~robusthunt.paper.latex`),
tables (:mod:`~robusthunt.paper.tables`), verdicts (:mod:`~robusthunt.paper.verdicts`),
the matching rules (:mod:`~robusthunt.paper.rules`) and the Table 3 comparison
(:mod:`robusthunt.table3`).  New code imports from there.
"""
from __future__ import annotations

from .paper.verdicts import (
                          table3_tolerance,
)

#: tolerance of each Table 3 index (from ``data/verdict_criteria.toml``)
TABLE3_TOLERANCE = table3_tolerance()

__all__ = [n for n in dir() if not n.startswith("_") and n != "annotations"]
