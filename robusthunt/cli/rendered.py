"""``python -m robusthunt.cli.rendered``: the command line of :mod:`robusthunt.artefacts.rendered`.

Errors take the one path of every command line (:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..artefacts import rendered as _module
from ..artefacts.rendered import check, stamp
from .errors import side_main


def _arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="command", required=True)
    for name, what in (("stamp", "write the stamp into an executed notebook"),
                       ("check", "check an executed notebook against its source and key (exit 1 on problems)")):
        p = sub.add_parser(name, help=what)
        p.add_argument("notebook", type=Path)
        p.add_argument("source", type=Path, help="the jupytext source notebooks/NN_*.py")
        p.add_argument("key", help="configuration key; 'paper' = the paper-size search's key")
        if name == "stamp":
            p.add_argument("--quick", choices=("true", "false"), default=None,
                           help="default: the quick parameter papermill used")
            p.add_argument("--output", default=None,
                           help="the rendering's final name, recorded as papermill's output_path")


def _body(args: argparse.Namespace) -> int:
    if args.command == "stamp":
        quick = None if args.quick is None else args.quick == "true"
        info = stamp(args.notebook, args.source, args.key, quick, args.output)
        print(f"stamped {args.notebook}: key {info['config_key']}, quick {str(info['quick']).lower()}")
        return 0
    problems = check(args.notebook, args.source, args.key)
    for p in problems:
        print(p)
    if not problems:
        print(f"{args.notebook}: current")
    return 1 if problems else 0


main = side_main("robusthunt.cli.rendered", _module.__doc__, _arguments, _body,
                 "0; 1 for problems found by ``check``")

if __name__ == "__main__":
    sys.exit(main())
