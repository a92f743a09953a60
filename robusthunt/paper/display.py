"""Display helpers of the notebooks, gathered under one name (``from robusthunt.paper import display as
show``): the paper's value beside ours, verdict tables, summaries, readable tables.

Every helper builds a :class:`pandas.DataFrame`, a :class:`~robusthunt.paper.display_text.Table` or
an IPython Markdown object from computed results and from the published values read by the package's
loaders, so that the notebooks type no numbers and define no functions.  Nothing here is written to the
paper: the LaTeX side is :mod:`robusthunt.paper.tables`.  Each helper lives in the module of its job:

* :mod:`robusthunt.paper.display_text`: numbers, LaTeX and symbols as readable text, and ``Table``;
* :mod:`robusthunt.paper.display_frames`: the paper's values beside ours (Appendix Table 1, Table 1,
  the conditions and their counts, Table 3);
* :mod:`robusthunt.paper.display_checks`: rule checks, the scorecard, verdicts and the summaries;
* :mod:`robusthunt.paper.display_model`: the model described from its files (rule, named models,
  coordinates, changed values);
* :mod:`robusthunt.paper.display_notebook`: a notebook's parameters and the macros it wrote;
* :mod:`robusthunt.paper.display_forensics`: the count forensics of notebook 03;
* :mod:`robusthunt.paper.display_beyond`: notebook 05's hypervolumes and fronts.

This module only re-exports them (it defines nothing), so that the notebooks' one import keeps working.
"""

from __future__ import annotations

from .display_beyond import front_sizes, hypervolume_table
from .display_checks import (
    AGREEING,
    VERDICT_ORDER,
    checks_table,
    difference_note,
    identification_summary,
    scorecard_table,
    search_summary,
    statement_verdicts,
    summary_markdown,
    vehicle_summary,
    verdicts_of,
)
from .display_forensics import forensics_tables, show_tightening
from .display_frames import (
    CHANGED,
    SAME,
    conditions_frame,
    counts_frame,
    identified_frame,
    search_size_frame,
    table3_frame,
    table3_verdicts,
    thresholds_frame,
    vehicle_frame,
)
from .display_model import MODEL_ROLES, coordinates_markdown, models_markdown, rule_text, vehicle_markdown
from .display_notebook import macros_line, parameters_markdown
from .display_text import (
    DECIMALS,
    TEX_SYMBOLS,
    TEXT_CELL,
    Table,
    cell_text,
    column_decimals,
    plain,
    symbol,
    tex_text,
)

__all__ = ["plain", "vehicle_frame", "thresholds_frame", "conditions_frame", "search_size_frame", "counts_frame",
           "identified_frame", "table3_frame", "table3_verdicts", "verdicts_of",
           "summary_markdown",
           "difference_note", "vehicle_summary", "search_summary", "macros_line", "SAME", "CHANGED", "tex_text",
           "symbol",
           "column_decimals", "cell_text", "Table", "checks_table", "statement_verdicts", "parameters_markdown",
           "scorecard_table", "forensics_tables", "show_tightening", "rule_text",
           "models_markdown", "coordinates_markdown", "vehicle_markdown", "MODEL_ROLES",
           "identification_summary", "AGREEING",
           "hypervolume_table", "front_sizes", "TEXT_CELL", "VERDICT_ORDER", "TEX_SYMBOLS", "DECIMALS"]
