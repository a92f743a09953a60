"""``python -m robusthunt.cli.rendered``: the command line of :mod:`robusthunt.artefacts.rendered`.

Errors take the one path of every command line (:func:`robusthunt.errors.run_command`).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..artefacts import rendered as _module
from ..artefacts.rendered import check, stamp
from ..errors import run_command

_DESCRIPTION = (_module.__doc__ or "").split("\n")[0]


def main(argv: list[str] | None = None) -> int:
    """Command line: ``stamp`` or ``check`` a rendered notebook (``--help`` for the arguments).

    Parameters
    ----------
    argv : list[str] | None, default None
        Command-line arguments; ``None`` for ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0, 1 for problems found by ``check``, 2 for an error.
    """
    parser = argparse.ArgumentParser(prog="python -m robusthunt.cli.rendered", description=_DESCRIPTION)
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
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(argv)

    def body() -> int:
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

    return run_command("python -m robusthunt.cli.rendered", body, argv)


if __name__ == "__main__":
    sys.exit(main())
