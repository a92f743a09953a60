"""Alias of :mod:`robusthunt.paper`, kept so that old imports (``robusthunt.report.fmt``)
keep working.

Everything that lived here has one home in the :mod:`robusthunt.paper` subpackage:
notebook parameters (:mod:`~robusthunt.paper.params`), the search cache
(:mod:`~robusthunt.paper.cache`), numbers.tex and LaTeX (:mod:`~robusthunt.paper.latex`),
tables (:mod:`~robusthunt.paper.tables`), verdicts (:mod:`~robusthunt.paper.verdicts`),
the matching rules (:mod:`~robusthunt.paper.rules`) and the Table 3 comparison
(:mod:`robusthunt.table3`).  New code imports from there.
"""
# ruff: noqa: F401  (re-exports: the alias is their point)
from __future__ import annotations

from .names import INDEX_NAMES, INDEX_TEX, UNIT_TEX
from .names import PARAMETER_TEX as PARAM_TEX
from .paper.cache import SearchResult, cached_search, refilter
from .paper.latex import (
                          check_macro_name,
                          condition_macros,
                          fmt,
                          fmt_bound,
                          index_settings_macros,
                          latex_table,
                          macro_key,
                          parse_numbers,
                          read_fragments,
                          tex_escape,
                          threshold_macros,
                          threshold_text,
                          update_numbers,
                          write_numbers,
                          write_tex,
)
from .paper.params import (
                          CONDITION_PARAMETERS,
                          DEFAULT_SEED,
                          PAPER_N_SETS,
                          PARAMETERS,
                          QUICK_N_SETS,
                          THRESHOLD_PARAMETERS,
                          OutputFolders,
                          ParameterError,
                          check_parameters,
                          condition_list,
                          effective_n_sets,
                          parameter_table,
                          search_thresholds,
)
from .paper.rules import RuleCheck, hunting_curve, rule_checks_search, rule_checks_sets
from .paper.tables import (
                          appendix_table_tex,
                          counts_report_tex,
                          critical_speeds_tex,
                          model_assumptions_tex,
                          modes_frame,
                          modes_tex,
                          polylines_tex,
                          rules_report_tex,
                          sensitivity_tex,
                          stages_tex,
                          table1_tex,
                          table2_tex,
                          table3_report_tex,
                          table3_tex,
)
from .paper.verdicts import (
                          NOT,
                          PARTLY,
                          REPRODUCED,
                          count_verdict,
                          table3_tolerance,
                          value_verdict,
                          verdict_counts,
                          verdict_tex,
)
from .table3 import compare as table3_frame

#: tolerance of each Table 3 index (from ``data/verdict_criteria.toml``)
TABLE3_TOLERANCE = table3_tolerance()

__all__ = [n for n in dir() if not n.startswith("_") and n != "annotations"]
