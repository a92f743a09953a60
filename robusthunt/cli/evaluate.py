"""``python -m robusthunt evaluate``: the indices and critical speeds of one design, or the
Table 3 comparison (``--table3``)."""
from __future__ import annotations

import json
import math

import numpy as np

from ..analysis import table3
from ..analysis.models import Setup
from ..names import PARAMETER_NAMES, PARAMETER_UNITS
from ..store import jsonable
from .errors import UsageError

CONICITIES = (0.05, 0.17, 0.30)  # Appendix Table 1: the conicities of the model


def evaluate_design(design, setup: Setup) -> dict:
    """Indices [-] and critical speeds [km/h] of one design (paper units) with the model ``setup``, as plain data.

    Parameters
    ----------
    design : array_like, shape (6,)
        The design, paper units (kN/mm, kN s/m).
    setup : robusthunt.models.Setup
        The model.

    Returns
    -------
    dict
        The four indices and, per conicity, the critical speeds (hunting and any mode), km/h.
    """
    from ..analysis.indices import robust_indices
    from ..model.stability import critical_speed
    idx = robust_indices(design, setup).iloc[0].to_dict()
    crit = {}
    for lam in CONICITIES:
        crit[f"{lam:.2f}"] = {
            "hunting_kmh": float(critical_speed(design, lam, setup=setup)),
            "any_mode_kmh": float(critical_speed(design, lam, setup=setup, mode="any")),
        }
    return {"design": dict(zip(PARAMETER_NAMES, map(float, design))),
            "units": dict(zip(PARAMETER_NAMES, PARAMETER_UNITS)),
            "indices": {k: float(v) for k, v in idx.items()},
            "critical_speed": crit}


def clean(obj):
    """Plain JSON data: non-finite floats (an infinite critical speed: stable up to the
    scanned maximum; NaN: undefined) become null (:func:`robusthunt.store.jsonable`).

    Parameters
    ----------
    obj : object
        Nested dicts, lists and numbers.

    Returns
    -------
    object
        The plain JSON data.
    """
    return jsonable(obj, nonfinite_as_none=True)


def print_table3(setup: Setup, as_json: bool) -> None:
    """The Table 3 comparison with the model ``setup``: published (paper) vs ours, difference, MAE per index.

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model.
    as_json : bool
        Print JSON instead of a table.
    """
    frame, mae = table3.comparison(setup)
    if as_json:
        rows = frame.rename(columns={"published": "paper"})[["set", "index", "paper", "ours", "difference"]]
        print(json.dumps(clean({"rows": rows.to_dict(orient="records"), "mae": mae.to_dict()}), allow_nan=False))
        return
    import pandas as pd
    wide = table3.wide(frame).rename(columns={"published": "paper"}, level=1)
    with pd.option_context("display.width", 200, "display.max_columns", 20):
        print("Table 3: published (paper) vs computed (ours); difference = ours - paper")
        print(wide.round(3).to_string())
        print("\nMean absolute difference per index:")
        print(mae.round(4).to_string())


def design_from_args(args) -> np.ndarray:
    """The design of ``--set`` or of the six parameter options (paper units).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``evaluate`` options.

    Returns
    -------
    np.ndarray
        Shape (6,), paper units; :class:`UsageError` for a bad combination.
    """
    given = [getattr(args, c) for c in PARAMETER_NAMES]
    if args.set:
        if any(g is not None for g in given):
            raise UsageError("give either --set or the six parameters, not both")
        published = table3.load_published()
        design = table3.design_of(args.set, published)
        if design is None:
            raise UsageError(f"--set: unknown set {args.set!r}; known: {', '.join(published['set'])}")
        return design
    missing = [c for c, g in zip(PARAMETER_NAMES, given) if g is None]
    if missing:
        raise UsageError(f"missing --{missing[0]} (give --set NAME, or all of --kpx --kpy --csx --csy --kncsx --kncsy)")
    for c, g in zip(PARAMETER_NAMES, given):
        if not (math.isfinite(g) and g > 0):
            raise UsageError(f"--{c}: must be a positive number, got {g}")
    return np.array(given, float)


def cmd_evaluate(args) -> int:
    """Run ``evaluate``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``evaluate`` options (with ``setup``).

    Returns
    -------
    int
        Exit status (0).
    """
    from ..model.vehicle import load_vehicle
    setup = args.setup.replace(vehicle=load_vehicle(args.vehicle)) if args.vehicle else args.setup
    if args.table3:
        print_table3(setup, args.json)
        return 0
    out = evaluate_design(design_from_args(args), setup)
    if args.json:
        print(json.dumps(clean(out), allow_nan=False))
        return 0
    print("design: " + ", ".join(f"{k}={v:g} {u}" for (k, v), u in zip(out["design"].items(), PARAMETER_UNITS)))
    for k, v in out["indices"].items():
        print(f"  {k:<11} {v: .4f}")
    for lam, c in out["critical_speed"].items():
        print(f"  critical speed at conicity {lam}: hunting {c['hunting_kmh']:.1f} km/h, "
              f"any mode {c['any_mode_kmh']:.1f} km/h")
    return 0


def add_commands(subparsers) -> None:
    """Add ``evaluate`` to the ``python -m robusthunt`` subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The subparsers of the main parser.
    """
    ev = subparsers.add_parser("evaluate", help="indices and critical speeds of one design, or the Table 3 comparison")
    ev.add_argument("--set", help="a typical set of Table 3 (s1..s6)")
    for c, u in zip(PARAMETER_NAMES, PARAMETER_UNITS):
        ev.add_argument(f"--{c}", type=float, help=f"{c} [{u}]")
    ev.add_argument("--table3", action="store_true", help="compare s1-s6 with the published Table 3")
    ev.add_argument("--vehicle", help="vehicle file (default: the vehicle of --model)")
    ev.add_argument("--json", action="store_true", help="print JSON")
    ev.set_defaults(func=cmd_evaluate)
