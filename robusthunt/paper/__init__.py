"""The paper side of robusthunt: what the notebooks use to write the paper's outputs.

One module per job:

* :mod:`.params`   — notebook parameters: declaration, validation, output folders;
* :mod:`.cache`    — the design-search cache (and :func:`~.cache.refilter`);
* :mod:`.latex`    — number formatting, ``numbers.tex`` macros, booktabs tables;
* :mod:`.tables`   — the paper's and the reproduction report's LaTeX tables;
* :mod:`.verdicts` — reproduced / partly / not, with the criteria of
  ``data/verdict_criteria.toml``;
* :mod:`.rules`    — the registry of the published matching rules;
* :mod:`.plots`    — the figures, in the style ``robusthunt.mplstyle``;
* :mod:`.outputs`  — the one registry of the figures, tables and macros the paper needs.

Import the submodules (``from robusthunt.paper import latex``); this package itself
imports nothing, so that light users (the Makefile's output list) stay fast.

Layer 6 of ``model ← analysis ← search ← identification, beyond ← artefacts, forensics ←
paper ← cli``: may import every layer below it and itself, never :mod:`robusthunt.cli`.
"""
