"""The ``doe`` and ``stats`` subcommands of ``python -m robusthunt`` (Sections 2.3, 3)::

    python -m robusthunt doe [--n-sets 50000] [--seed 2023] [--out data/results/doe.parquet]
        [--resume] [--workers N] [--scheduler ADDR | --dask local]
        [--threshold zeta_norm=-0.25,-0.15] [--order zeta_low,zeta_norm,std_lambda,std_par]
        [--method random|lhs|sobol] [--chunk-size 250] [--no-early-reject] [--no-progress]
        [--index-settings TOML] [--vehicle TOML] [--solver lapack|hqr]
    python -m robusthunt stats data/results/doe.parquet [--top 10]

Bad arguments raise :class:`robusthunt.cli.UsageError` (one line, exit code 2).
"""
from __future__ import annotations

import argparse
import math
import sys

from .. import paths
from ..analysis.designspace import PAPER_N_SETS, PAPER_SEED
from ..analysis.indices import load_index_settings
from ..model import eigen
from ..model.vehicle import load_vehicle
from ..names import INDEX_ORDER
from ..search import discrete, doe, searchsetup
from .errors import UsageError


def parse_threshold(text: str) -> tuple[str, tuple[float, float]]:
    """``name=lo,hi`` (either bound may be empty = unbounded) → (name, (lo, hi)).

    Parameters
    ----------
    text : str
        ``INDEX=MIN,MAX``, e.g. ``zeta_norm=-0.25,-0.15``.

    Returns
    -------
    name : str
        The index.
    range : tuple of float
        ``(lo, hi)``, infinite where empty.
    """
    if "=" not in text:
        raise UsageError(f"--threshold {text!r}: expected INDEX=MIN,MAX (e.g. zeta_norm=-0.25,-0.15)")
    name, rng = (s.strip() for s in text.split("=", 1))
    if name not in INDEX_ORDER:
        raise UsageError(f"--threshold {text!r}: unknown index {name!r}; known: {', '.join(INDEX_ORDER)}")
    parts = [p.strip() for p in rng.split(",")]
    if len(parts) != 2:
        raise UsageError(f"--threshold {text!r}: expected two bounds MIN,MAX (one may be empty)")
    bounds = []
    for p, default in zip(parts, (-math.inf, math.inf)):
        if not p:
            bounds.append(default)
            continue
        try:
            v = float(p)
        except ValueError:
            raise UsageError(f"--threshold {text!r}: {p!r} is not a number") from None
        if math.isnan(v):
            raise UsageError(f"--threshold {text!r}: NaN is not a bound")
        bounds.append(v)
    if bounds[0] > bounds[1]:
        raise UsageError(f"--threshold {text!r}: range upside down (min {bounds[0]} > max {bounds[1]})")
    return name, (bounds[0], bounds[1])


def _positive(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        v = 0
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return v


def _nonneg(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        v = -1
    if v < 0:
        raise argparse.ArgumentTypeError(f"expected a non-negative integer, got {text!r}")
    return v


def add_commands(subparsers) -> None:
    """Add ``doe`` and ``stats`` to the ``python -m robusthunt`` subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The subparsers of the main parser.
    """

    p = subparsers.add_parser("doe", help="the design search of Section 2.3 (Fig. 2)")
    p.add_argument("--n-sets", type=_positive, default=PAPER_N_SETS,
                   help=f"number of random designs (default {PAPER_N_SETS}, the paper's, Section 2.3)")
    p.add_argument("--seed", type=_nonneg, default=PAPER_SEED,
                   help=f"seed of the design sample (default {PAPER_SEED}: robusthunt/data/paper/search.toml)")
    p.add_argument("--out", default=str(paths.DOE_RESULTS), help="results parquet (default data/results/doe.parquet)")
    p.add_argument("--resume", action="store_true", help="continue an interrupted run with the same options")
    p.add_argument("--workers", type=_positive, help="numba threads (with --dask local: worker processes)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--scheduler", metavar="ADDR", help="address of a running dask.distributed scheduler")
    g.add_argument("--dask", choices=["local"], help="'local': start a dask LocalCluster on this machine")
    p.add_argument("--threshold", action="append", default=[], metavar="INDEX=MIN,MAX",
                   help="override a Table 1 range, e.g. zeta_norm=-0.25,-0.15 (repeatable; empty bound = none)")
    p.add_argument("--order", help=f"evaluation order, comma-separated (default {','.join(INDEX_ORDER)})")
    p.add_argument("--method", choices=searchsetup.METHODS, default="random",
                   help="sampling: random (paper), lhs, sobol")
    p.add_argument("--chunk-size", type=_positive, default=searchsetup.DEFAULT_CHUNK,
                   help=f"designs per chunk (default {searchsetup.DEFAULT_CHUNK})")
    p.add_argument("--no-early-reject", action="store_true",
                   help="compute the full std_par of every design reaching it (default: exact early rejection)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--index-settings", metavar="TOML", help="index sampling settings (default: those of --model)")
    p.add_argument("--vehicle", metavar="TOML", help="vehicle file (default: the vehicle of --model)")
    p.add_argument("--solver", choices=eigen.SOLVERS, default=eigen.DEFAULT_SOLVER,
                   help=f"eigenvalue solver (default {eigen.DEFAULT_SOLVER}; lapack: LAPACK dgeev, the reference; "
                        "hqr: robusthunt.model.eigen; recorded in the run's configuration and its key)")
    p.set_defaults(func=cmd_doe)

    s = subparsers.add_parser("stats", help="pass counts, single-index conditions and polylines of a search")
    s.add_argument("results", nargs="?", default=str(paths.DOE_RESULTS), help="results parquet")
    s.add_argument("--top", type=_positive, default=10, help="how many polylines to list (default 10)")
    s.set_defaults(func=cmd_stats)


def cmd_doe(args) -> int:
    """Run the search and print the stage and condition counts.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``doe`` options (with ``setup``).

    Returns
    -------
    int
        Exit status (0).
    """
    overrides = dict(parse_threshold(t) for t in args.threshold)
    try:
        order = doe.check_order(args.order) if args.order is not None else None
    except doe.DoeError as exc:
        raise UsageError(f"--{exc}") from None
    setup = args.setup
    if args.index_settings:
        setup = setup.replace(settings=load_index_settings(args.index_settings))
    if args.vehicle:
        setup = setup.replace(vehicle=load_vehicle(args.vehicle))
    df = doe.run(n_sets=args.n_sets, seed=args.seed, out=args.out, resume=args.resume, workers=args.workers,
                 thresholds=overrides or None, order=order, method=args.method, scheduler=args.scheduler,
                 dask_local=args.dask == "local", chunk_size=args.chunk_size, progress=not args.no_progress,
                 early_reject=not args.no_early_reject, setup=setup, solver=args.solver)
    cfg = df.attrs.get("robusthunt", {})
    run = cfg.get("run", {})
    if df.attrs.get("robusthunt_reused"):
        print(f"{args.out} is already complete with this configuration: {len(df)} designs, "
              f"{int(df['passed'].sum())} passed (nothing computed)")
    else:
        print(f"wrote {args.out}: {len(df)} designs, {int(df['passed'].sum())} passed"
              + (f" ({run['elapsed_s_this_session']:.1f} s this session)" if "elapsed_s_this_session" in run else ""))
    _print_summary(df, cfg, top=5)
    return 0


def _print_summary(df, cfg, top: int) -> None:
    import pandas as pd
    order = cfg.get("order") or None
    with pd.option_context("display.width", 160, "display.max_columns", 20):
        print("\nStages (Fig. 2, in evaluation order):")
        print(discrete.stage_counts(df, order).to_string(index=False, float_format=lambda x: f"{x:.4f}"))
        print("\nSingle-index conditions (Section 3.2) among the passing designs, vs the paper:")
        cmp = discrete.compare_counts(discrete.condition_results(df))
        cols = ["condition", "name", "index", "min", "max", "our_count", "paper_count", "ratio"]
        print(cmp[cols].to_string(index=False, float_format=lambda x: f"{x:g}"))
        passed = df[df["passed"].astype(bool)]
        lines = discrete.polylines(passed)
        print(f"\nMost frequent discrete polylines of the {len(passed)} passing designs "
              f"(intervals 1-5 = Min..Max; {len(lines)} distinct):")
        print(lines.head(top).to_string(index=False, float_format=lambda x: f"{x:.4f}"))


def cmd_stats(args) -> int:
    """Print the statistics of a results file (no computation).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``stats`` options.

    Returns
    -------
    int
        Exit status (0).
    """
    df, cfg = doe.load_results(args.results)
    run = cfg.get("run", {})
    print(f"{args.results}: {len(df)} designs (seed {cfg.get('seed')}, method {cfg.get('method')}, "
          f"package {cfg.get('package_version')}, vehicle sha256 {str(cfg.get('vehicle_sha256'))[:12]}…)"
          + (f"; last session {run['elapsed_s_this_session']:.1f} s" if "elapsed_s_this_session" in run else ""))
    thr = cfg.get("thresholds", {})
    if thr:
        def fmt(v):
            return "-inf" if v is None else f"{v:g}"

        print("thresholds: " + "; ".join(f"{k} [{fmt(v[2])}, {fmt(v[3]) if v[3] is not None else 'inf'}]"
                                          for k, v in thr.items()))
    _print_summary(df, cfg, top=args.top)
    sys.stdout.flush()
    return 0
