"""``python -m robusthunt.cli.claims``: the command line of the claims registry (:mod:`robusthunt.paper.claims`).

Checks that the abstract and the Conclusions of a manuscript type no number, count or qualifier
word by hand (:func:`robusthunt.paper.claims_check.check_text`), or, with ``--write``, rewrites the
claims fragment ``numbers-claims.json`` of a generated folder from the results there
(:func:`robusthunt.paper.claims_files.write`).  Errors take the one path of every command line
(:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .. import paths
from ..paper.claims_check import check_text
from ..paper.claims_files import write
from .errors import side_main


def _arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("manuscript", nargs="?", type=Path, default=paths.PAPER / "main.tex",
                        help="the LaTeX source to check (default paper/main.tex)")
    parser.add_argument("--write", metavar="GENERATED", type=Path, default=None,
                        help="rewrite the claims fragment of this generated folder instead of checking")


def _body(args: argparse.Namespace) -> int:
    if args.write is not None:
        print(write(args.write))
        return 0
    found = check_text(args.manuscript.read_text(encoding="utf-8"))
    for f in found:
        print(f"{args.manuscript}:{f.line}: {f.what} {f.text!r} ({f.part}): write it with a claim of "
              "robusthunt.paper.claims")
    return 1 if found else 0


main = side_main("robusthunt.cli.claims", __doc__, _arguments, _body, "0; 1 for text typed by hand")

if __name__ == "__main__":
    sys.exit(main())
