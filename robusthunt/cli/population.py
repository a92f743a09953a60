"""``python -m robusthunt.cli.population designs|check [MODEL]``: the population check of a
hunting-mode rule (:mod:`robusthunt.search.population`).
"""
from __future__ import annotations

import json
import sys

from ..analysis.models import DEFAULT
from ..search import population


def main(argv: list[str] | None = None) -> int:
    """``python -m robusthunt.cli.population designs|check [MODEL]``.

    Parameters
    ----------
    argv : list[str] | None, default None
        Command-line arguments; ``None`` for ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0, or 2 for a usage error.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["designs"]:
        print(population.write_designs())
        return 0
    if argv[:1] == ["check"]:
        print(json.dumps(population.model_report(argv[1] if len(argv) > 1 else DEFAULT), indent=1))
        return 0
    print("usage: python -m robusthunt.cli.population designs | check [MODEL]", file=sys.stderr)
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
