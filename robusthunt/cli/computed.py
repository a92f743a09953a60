"""``python -m robusthunt.cli.computed``: the command line of :mod:`robusthunt.artefacts.computed`.

Errors take the one path of every command line (:func:`robusthunt.errors.run_command`).
"""
from __future__ import annotations

import argparse
import sys

from ..artefacts import computed as _module
from ..artefacts.computed import ship
from ..errors import run_command

_DESCRIPTION = (_module.__doc__ or "").split("\n")[0]


def main(argv: list[str] | None = None) -> int:
    """``python -m robusthunt.cli.computed ship``: ship the current cached tables.

    Parameters
    ----------
    argv : list[str] | None, default None
        Command-line arguments; ``None`` for ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status of :func:`robusthunt.errors.run_command` (0; 2 with a one-line error).
    """
    parser = argparse.ArgumentParser(prog="python -m robusthunt.cli.computed", description=_DESCRIPTION)
    parser.add_argument("command", choices=("ship",))
    argv = list(sys.argv[1:] if argv is None else argv)
    parser.parse_args(argv)

    def body() -> int:
        for e in ship():
            print(f"shipped {e['file']} ({e['note']}, key {e['config_key']})")
        return 0

    return run_command("python -m robusthunt.cli.computed", body, argv)


if __name__ == "__main__":
    sys.exit(main())
