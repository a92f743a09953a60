"""``robusthunt …`` / ``python -m robusthunt …``: the command line.

Commands::

    evaluate   the four robust indices (Table 1) and critical speeds of one design
               (``--set s1`` from Table 3, or ``--kpx … --kncsy …``), or the whole
               Table 3 comparison (``--table3``) (:mod:`.evaluate`)
    doe, stats the design search and its statistics (:mod:`.search`)

The parser and the error handling are in :mod:`.main`: the package's own errors give a
one-line message and exit code 2 (``--debug``: the traceback).

The maintainers' command lines, one module each (``python -m robusthunt.cli.NAME``, the same
error path, :func:`robusthunt.cli.errors.side_main`)::

    shipped      reproduce | ship PATH | check | current | key   (:mod:`robusthunt.artefacts.shipped`)
    computed     ship        the cached computed tables            (:mod:`robusthunt.artefacts.computed`)
    rendered     stamp | check a rendered notebook                 (:mod:`robusthunt.artefacts.rendered`)
    outputs      list | --check ROOT the paper's outputs          (:mod:`robusthunt.paper.outputs`)
    readme       rewrite the README's generated blocks            (:mod:`robusthunt.artefacts.readme`)
    population   designs | check [MODEL]                          (:mod:`robusthunt.search.population`)
    eigen_check  HQR against LAPACK on many designs               (:mod:`robusthunt.analysis.eigen_check`)

No other module of the package parses arguments (``tests/test_structure.py``).

Layer 7, the top of ``model ← analysis ← search ← identification, beyond ← artefacts,
forensics ← paper ← cli``: may import every layer; nothing of the package imports it (but
``robusthunt/__main__.py``).
"""
from .errors import Parser, UsageError
from .main import build_parser, main

__all__ = ["main", "build_parser", "Parser", "UsageError"]
