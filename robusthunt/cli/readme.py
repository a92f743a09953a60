"""``python -m robusthunt.cli.readme``: rewrite the README's generated blocks (:mod:`robusthunt.artefacts.readme`).

Errors take the one path of every command line (:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import sys

from ..artefacts import readme
from .errors import side_main


def _body(args: argparse.Namespace) -> int:
    print(readme.update())
    return 0


main = side_main("robusthunt.cli.readme", readme.__doc__, lambda parser: None, _body,
                 "0")

if __name__ == "__main__":
    sys.exit(main())
