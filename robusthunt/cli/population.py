"""``python -m robusthunt.cli.population designs|check [MODEL]``: the population check of a
hunting-mode rule (:mod:`robusthunt.search.population`).

Errors take the one path of every command line (:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import json

from ..analysis import models
from ..search import population
from .errors import side_main


def _arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("designs", help="write the population's designs (data/population_designs.csv)")
    p = sub.add_parser("check", help="run the population check of a model's rule and print its report (JSON)")
    p.add_argument("model", nargs="?", choices=models.names(), default=models.DEFAULT,
                   help=f"the model (default {models.DEFAULT})")


def _body(args: argparse.Namespace) -> int:
    if args.command == "designs":
        print(population.write_designs())
    else:
        print(json.dumps(population.model_report(args.model), indent=1))
    return 0


main = side_main("robusthunt.cli.population", population.__doc__, _arguments, _body,
                 "0")

if __name__ == "__main__":
    raise SystemExit(main())
