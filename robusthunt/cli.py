"""``python -m robusthunt …``: argument parsing and error messages only.

Commands:
    evaluate   the four robust indices (Table 1) and critical speeds of one design
               (``--set s1`` from Table 3, or ``--kpx … --kncsy …``), or the whole
               Table 3 comparison (``--table3``)
    doe, stats the design search and its statistics (``robusthunt/cli_search.py``)

Bad arguments and bad data files give a one-line error and exit code 2.
"""
from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np

from . import units


class UsageError(Exception):
    """A bad command line; printed as one line, exit code 2."""


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage dump) raised as :class:`UsageError`."""

    def error(self, message):
        raise UsageError(message)


CONICITIES = (0.05, 0.17, 0.30)  # Appendix Table 1: the conicities of the model


def evaluate_design(design, vehicle=None) -> dict:
    """Indices and critical speeds of one design (paper units) as plain data."""
    from . import critical_speed, robust_indices
    idx = robust_indices(design, vehicle=vehicle).iloc[0].to_dict()
    crit = {}
    for lam in CONICITIES:
        crit[f"{lam:.2f}"] = {
            "hunting_kmh": float(critical_speed(design, lam, vehicle=vehicle)),
            "any_mode_kmh": float(critical_speed(design, lam, vehicle=vehicle, mode="any")),
        }
    return {"design": dict(zip(units.DESIGN_COLUMNS, map(float, design))),
            "units": dict(zip(units.DESIGN_COLUMNS, units.DESIGN_UNITS)),
            "indices": {k: float(v) for k, v in idx.items()},
            "critical_speed": crit}


def table3_comparison(vehicle=None):
    """Our indices of s1–s6 beside the published Table 3 → (long DataFrame, MAE per index)."""
    import pandas as pd
    from . import paths, robust_indices
    from .tables import read_csv
    cols = ["set", *units.DESIGN_COLUMNS, "zeta_low", "zeta_norm", "std_par", "std_lambda"]
    paper = read_csv(paths.PAPER_TABLE3, cols)
    ours = robust_indices(paper[list(units.DESIGN_COLUMNS)].to_numpy(), vehicle=vehicle)
    rows = []
    for i, s in enumerate(paper["set"]):
        for name in ours.columns:
            p, o = float(paper.loc[i, name]), float(ours.loc[i, name])
            rows.append({"set": s, "index": name, "paper": p, "ours": o, "difference": o - p})
    long = pd.DataFrame(rows)
    mae = long.assign(abs_diff=long.difference.abs()).groupby("index", sort=False)["abs_diff"].mean()
    return long, mae


def table3_wide(long):
    """The long comparison as one row per set, columns (index, paper/ours/difference)."""
    from .indices import INDEX_NAMES
    wide = long.pivot(index="set", columns="index", values=["paper", "ours", "difference"])
    wide = wide.swaplevel(axis=1)
    cols = [(i, k) for i in INDEX_NAMES for k in ("paper", "ours", "difference")]
    return wide[cols]


def _clean(obj):
    """Plain JSON data: non-finite floats (an infinite critical speed: stable up to the
    scanned maximum; NaN: undefined) become null."""
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    return obj


def cmd_evaluate(args) -> int:
    from .vehicle import load_vehicle
    vehicle = load_vehicle(args.vehicle) if args.vehicle else None
    if args.table3:
        long, mae = table3_comparison(vehicle)
        if args.json:
            print(json.dumps(_clean({"rows": long.to_dict(orient="records"), "mae": mae.to_dict()}), allow_nan=False))
        else:
            wide = table3_wide(long)
            import pandas as pd
            with pd.option_context("display.width", 200, "display.max_columns", 20):
                print("Table 3: published (paper) vs computed (ours); difference = ours - paper")
                print(wide.round(3).to_string())
                print("\nMean absolute difference per index:")
                print(mae.round(4).to_string())
        return 0
    design = _design_from_args(args)
    out = evaluate_design(design, vehicle)
    if args.json:
        print(json.dumps(_clean(out), allow_nan=False))
    else:
        print("design: " + ", ".join(f"{k}={v:g} {u}" for (k, v), u in zip(out["design"].items(), units.DESIGN_UNITS)))
        for k, v in out["indices"].items():
            print(f"  {k:<11} {v: .4f}")
        for lam, c in out["critical_speed"].items():
            print(f"  critical speed at conicity {lam}: hunting {c['hunting_kmh']:.1f} km/h, any mode {c['any_mode_kmh']:.1f} km/h")
    return 0


def _design_from_args(args) -> np.ndarray:
    given = [getattr(args, c) for c in units.DESIGN_COLUMNS]
    if args.set:
        if any(g is not None for g in given):
            raise UsageError("give either --set or the six parameters, not both")
        from . import paths
        from .tables import read_csv
        t3 = read_csv(paths.PAPER_TABLE3, ["set", *units.DESIGN_COLUMNS, "zeta_low", "zeta_norm", "std_par", "std_lambda"])
        row = t3[t3["set"] == args.set]
        if row.empty:
            raise UsageError(f"--set: unknown set {args.set!r}; known: {', '.join(t3['set'])}")
        return row[list(units.DESIGN_COLUMNS)].to_numpy(float)[0]
    missing = [c for c, g in zip(units.DESIGN_COLUMNS, given) if g is None]
    if missing:
        raise UsageError(f"missing --{missing[0]} (give --set NAME, or all of --kpx --kpy --csx --csy --kncsx --kncsy)")
    for c, g in zip(units.DESIGN_COLUMNS, given):
        if not (math.isfinite(g) and g > 0):
            raise UsageError(f"--{c}: must be a positive number, got {g}")
    return np.array(given, float)


def build_parser() -> Parser:
    parser = Parser(prog="python -m robusthunt", description="Robust hunting stability of high-speed trains.")
    sub = parser.add_subparsers(dest="command", parser_class=Parser)
    ev = sub.add_parser("evaluate", help="indices and critical speeds of one design, or the Table 3 comparison")
    ev.add_argument("--set", help="a typical set of Table 3 (s1..s6)")
    for c, u in zip(units.DESIGN_COLUMNS, units.DESIGN_UNITS):
        ev.add_argument(f"--{c}", type=float, help=f"{c} [{u}]")
    ev.add_argument("--table3", action="store_true", help="compare s1-s6 with the published Table 3")
    ev.add_argument("--vehicle", help="vehicle file (default data/vehicle.toml)")
    ev.add_argument("--json", action="store_true", help="print JSON")
    ev.set_defaults(func=cmd_evaluate)
    try:
        from . import cli_search
    except ImportError:
        cli_search = None
    if cli_search is not None:
        cli_search.add_commands(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    from .tables import DataFileError
    from .vehicle import VehicleFileError
    try:
        args = build_parser().parse_args(argv)
        if not getattr(args, "func", None):
            raise UsageError("choose a command: evaluate, doe, stats (see --help)")
        return args.func(args)
    except UsageError as exc:
        print(f"robusthunt: error: {exc}", file=sys.stderr)
        return 2
    except (VehicleFileError, DataFileError, ValueError, KeyError, OSError) as exc:
        print(f"robusthunt: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("robusthunt: interrupted", file=sys.stderr)
        return 130
