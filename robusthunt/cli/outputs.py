"""``python -m robusthunt.cli.outputs``: the command line of :mod:`robusthunt.paper.outputs`.

Errors take the one path of every command line (:func:`robusthunt.errors.run_command`).
"""
from __future__ import annotations

import argparse
import sys

from ..errors import run_command
from ..paper import outputs as _module
from ..paper.outputs import NOTEBOOKS, files, missing

_DESCRIPTION = (_module.__doc__ or "").split("\n\n")[0]


def main(argv: list[str] | None = None) -> int:
    """List the outputs (one path a line), or ``--check ROOT`` them (exit 1 if any is missing).

    Parameters
    ----------
    argv : list[str] | None, default None
        Command-line arguments; ``None`` for ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0, or 1 if a file is missing.
    """
    parser = argparse.ArgumentParser(prog="python -m robusthunt.cli.outputs", description=_DESCRIPTION)
    parser.add_argument("--notebook", choices=NOTEBOOKS, help="only this notebook's outputs")
    parser.add_argument("--check", metavar="ROOT", help="check that every output exists under ROOT and is not empty")
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(argv)

    def body() -> int:
        if args.check is None:
            print("\n".join(files(args.notebook)))
            return 0
        bad = missing(args.check, args.notebook)
        if bad:
            print(f"outputs missing or empty under {args.check}: {', '.join(bad)}", file=sys.stderr)
            return 1
        return 0

    return run_command("python -m robusthunt.cli.outputs", body, argv)


if __name__ == "__main__":
    sys.exit(main())
