"""``python -m robusthunt.cli.computed ship``: ship the cached computed tables (:mod:`robusthunt.artefacts.computed`).

Errors take the one path of every command line (:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import sys

from ..artefacts import computed as _module
from ..artefacts.computed import ship
from .errors import side_main


def _body(args: argparse.Namespace) -> int:
    for e in ship():
        print(f"shipped {e['file']} ({e['note']}, key {e['config_key']})")
    return 0


def _arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("command", choices=("ship",))


main = side_main("robusthunt.cli.computed", _module.__doc__, _arguments, _body,
                 "0")

if __name__ == "__main__":
    sys.exit(main())
