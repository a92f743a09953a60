"""``python -m robusthunt.cli.readings [--designs N] [--out FILE] [--readings FILE]``: the readings report of the
conventions the paper leaves open (:mod:`robusthunt.forensics.readings_report`), regenerated from
the default model's current files and ``data/readings.toml``.

Progress goes to stderr, the table to stdout.  Errors take the one path of every command line
(:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..forensics import readings_report
from .errors import side_main


def _arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--designs", type=int, default=None,
                        help="a trial on the first N designs of the sample (not written)")
    parser.add_argument("--out", type=Path, default=None,
                        help=f"the report file (default {readings_report.REPORT})")
    parser.add_argument("--readings", type=Path, default=None,
                        help="the readings file (default data/readings.toml)")


def _body(args: argparse.Namespace) -> int:
    report = readings_report.run(args.designs, args.out,
                                 progress=lambda line: print(line, file=sys.stderr, flush=True),
                                 readings=args.readings)
    print(readings_report.table_text(report))
    return 0


main = side_main("robusthunt.cli.readings", __doc__, _arguments, _body, "0")

if __name__ == "__main__":
    raise SystemExit(main())
