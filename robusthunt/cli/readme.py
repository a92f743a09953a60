"""``python -m robusthunt.cli.readme``: rewrite the README's generated blocks (:mod:`robusthunt.artefacts.readme`).

Errors take the one path of every command line (:func:`robusthunt.errors.run_command`).
"""
from __future__ import annotations

import argparse
import sys

from ..artefacts import readme
from ..errors import run_command


def main(argv: list[str] | None = None) -> int:
    """Rewrite the README's ``timings`` and ``scorecard`` blocks; print the README's path.

    Parameters
    ----------
    argv : list[str] | None, default None
        Command-line arguments (none are taken); ``None`` for ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0, or 2 with a one-line error.
    """
    parser = argparse.ArgumentParser(prog="python -m robusthunt.cli.readme",
                                     description=(readme.__doc__ or "").split("\n")[0])
    argv = list(sys.argv[1:] if argv is None else argv)
    parser.parse_args(argv)

    def body() -> int:
        print(readme.update())
        return 0

    return run_command("python -m robusthunt.cli.readme", body, argv)


if __name__ == "__main__":
    sys.exit(main())
