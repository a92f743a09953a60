"""``python -m robusthunt.cli.outputs``: the command line of :mod:`robusthunt.paper.outputs`.

Errors take the one path of every command line (:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import sys

from ..paper import outputs as _module
from ..paper.outputs import NOTEBOOKS, files, missing
from .errors import side_main


def _arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--notebook", choices=NOTEBOOKS, help="only this notebook's outputs")
    parser.add_argument("--check", metavar="ROOT", help="check that every output exists under ROOT and is not empty")


def _body(args: argparse.Namespace) -> int:
    if args.check is None:
        print("\n".join(files(args.notebook)))
        return 0
    bad = missing(args.check, args.notebook)
    if bad:
        print(f"outputs missing or empty under {args.check}: {', '.join(bad)}", file=sys.stderr)
        return 1
    return 0


main = side_main("robusthunt.cli.outputs", _module.__doc__, _arguments, _body,
                 "0; 1 if a file is missing")

if __name__ == "__main__":
    sys.exit(main())
