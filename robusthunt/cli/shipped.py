"""``python -m robusthunt.cli.shipped``: the command line of :mod:`robusthunt.artefacts.shipped`.

Errors take the one path of every command line (:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..analysis import models
from ..artefacts import shipped as _module
from ..artefacts.agreement import AGREEMENT_ATOL, agreement, agrees
from ..artefacts.rekey import SAMPLE_SIZE, rekey
from ..artefacts.shipped import MANIFEST_NAME, REPRODUCE_OUT, SHIPPED, lookup, paper_key, read_manifest, reproduce, ship
from ..model import eigen
from .errors import side_main


def _arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("reproduce", help="rerun the paper-size search (resumable) and compare with the shipped file")
    p.add_argument("--out", type=Path, default=None,
                   help=f"results file (default {REPRODUCE_OUT}; another model's: reproduce-<model>.parquet)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p = sub.add_parser("ship", help="copy a finished results parquet into data/shipped/ and write the manifest")
    p.add_argument("path", type=Path)
    p.add_argument("--wall-time", type=float, default=None, help="wall time in s (default: the file's last session)")
    p.add_argument("--machine", default=None, help="machine description (default: this machine)")
    sub.add_parser("check", help="verify the sha256 of every shipped file")
    sub.add_parser("current", help="exit 0 if the paper-size search of the current configuration is shipped "
                                   "(and verifies), 1 if not, 2 if its file is corrupt")
    sub.add_parser("key", help="print the configuration key of the paper-size search")
    p = sub.add_parser("rekey", help="re-key a results file (old or new metadata format) under the key of its values, "
                                     "after recomputing a sample of its rows bit for bit; writes data/shipped/")
    p.add_argument("path", type=Path)
    p.add_argument("--sample", type=int, default=SAMPLE_SIZE, help=f"designs recomputed (default {SAMPLE_SIZE})")
    p = sub.add_parser("agree", help="compare the shipped paper-size searches of the two eigenvalue solvers "
                                     "(verdicts, failure stages, counts, every index within --atol)")
    p.add_argument("--atol", type=float, default=AGREEMENT_ATOL,
                   help=f"largest |difference| allowed in an index (default {AGREEMENT_ATOL:g})")
    for name in ("reproduce", "current", "key", "rekey", "agree"):
        sub.choices[name].add_argument("--model", choices=models.names(), default=None,
                                       help=f"the model (default {models.DEFAULT})")


def _body(args: argparse.Namespace) -> int:
    setup = models.load(args.model) if getattr(args, "model", None) else None
    if args.command == "reproduce":
        diffs = reproduce(args.out, progress=not args.no_progress, setup=setup)
        if diffs:
            print(f"{len(diffs)} difference(s) from the shipped results:")
            for d in diffs:
                print("  " + d)
            return 1
        print("identical")
        return 0
    if args.command == "ship":
        entry = ship(args.path, wall_time_s=args.wall_time, machine=args.machine)
        print(f"shipped {SHIPPED / entry['file']} (key {entry['config_key']}); manifest {SHIPPED / MANIFEST_NAME}")
        return 0
    if args.command == "rekey":
        entry = rekey(args.path, setup, n_sample=args.sample)
        print(f"re-keyed {args.path} -> {SHIPPED / entry['file']} (key {entry['config_key']}; rows "
              f"{entry['checked_rows']} recomputed bit for bit); manifest {SHIPPED / MANIFEST_NAME}")
        return 0
    if args.command == "key":
        print(paper_key(setup))
        return 0
    if args.command == "agree":
        return _agree(setup, args.atol)
    if args.command == "current":
        key = paper_key(setup)
        found = lookup(key)
        print(f"shipped: {found}" if found else f"no shipped results for the current configuration (key {key})")
        return 0 if found else 1
    entries = read_manifest()
    for e in entries:
        lookup(e["config_key"])
        print(f"ok {e['file']} (key {e['config_key']})")
    if not entries:
        print(f"nothing shipped ({SHIPPED / MANIFEST_NAME} has no entries)")
    return 0


def _agree(setup, atol: float) -> int:
    import pandas as pd

    files = {}
    for solver in eigen.SOLVERS:
        key = paper_key(setup, solver)
        files[solver] = lookup(key)
        if files[solver] is None:
            print(f"no shipped paper-size search with solver {solver} (key {key})")
            return 1
    report = agreement(pd.read_parquet(files["lapack"]), pd.read_parquet(files["hqr"]))
    print(f"lapack: {files['lapack'].name}; hqr: {files['hqr'].name}")
    for k, v in report.items():
        print(f"  {k} = {v!r}")
    msgs = agrees(report, atol)
    for m in msgs:
        print("  disagrees: " + m)
    print("agree" if not msgs else "disagree", f"(atol {atol:g})")
    return 0 if not msgs else 1


main = side_main("robusthunt.cli.shipped", _module.__doc__, _arguments, _body,
                 "0; 1 for differences (``reproduce``), nothing shipped (``current``) or solvers that "
                 "disagree (``agree``)")

if __name__ == "__main__":
    sys.exit(main())
