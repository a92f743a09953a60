"""``robusthunt identify``: the identification of the unstated model values (issue #7)."""
from __future__ import annotations

import json
import sys


def add_commands(subparsers) -> None:
    """Register the ``identify`` command.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The subparsers of the main parser.
    """
    p = subparsers.add_parser("identify", help="identify the values the paper leaves out for the model of --model "
                                               "(identified or physical; cached in its identification.json)")
    p.add_argument("--force", action="store_true", help="recompute even if the stored result is current")
    p.add_argument("--out", default=None, help="the result file (default the model's identification.json)")
    p.add_argument("--json", action="store_true", help="print the whole result as JSON")
    p.add_argument("--write-model", action="store_true",
                   help="write the model's generated identified.toml (beside its vehicle file) from the result")
    p.set_defaults(func=cmd_identify)


def cmd_identify(args) -> int:
    """Print the identified values, the Table 3 MAE in sample / left out / handbook.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``identify`` options.

    Returns
    -------
    int
        Exit status (0).
    """
    from ..identification import identify
    from .errors import UsageError
    name = args.setup.name
    if name not in identify.IDENTIFICATIONS:
        raise UsageError(f"--model {name}: not an identified model (identified ones: "
                         f"{', '.join(identify.IDENTIFICATIONS)})")
    candidates, result_file, holdout = identify.IDENTIFICATIONS[name]
    res = identify.cached_identification(args.out if args.out is not None else result_file, force=args.force,
                                         candidates_path=candidates, holdout=holdout)
    if args.write_model:
        from .. import paths
        from ..identification import evidence, vehicle_file
        named = vehicle_file.relative_name(args.out if args.out is not None else result_file)
        cands = evidence.load_candidates(candidates)
        out = vehicle_file.write_identified(paths.model_files(name)[0], res, cands, named)
        print(f"wrote {out}", file=sys.stderr)
    if args.json:
        print(json.dumps(res, indent=1, sort_keys=True))
        return 0
    print(f"identification {res['key']} ({res['n_combinations']} combinations x {res['n_grid_points']} grid points, "
          f"{res['seconds']:.0f} s when computed)")
    for k, v in res["chosen"].items():
        print(f"  {k:28s} {v!r:>22}   (handbook {res['prior'][k]!r})")
    print(f"  {'Table 3 MAE':28s} {'in sample':>10} {'left out':>10} {'handbook':>10}")
    for k in res["mae"]:
        print(f"  {k:28s} {res['mae'][k]:10.4f} {res['cv_mae'][k]:10.4f} {res['prior_mae'][k]:10.4f}")
    if not res["predictive"]:
        limit = float(identify.acceptance()["cv_ratio_max"])
        bad = [k for k, r in res["cv_ratio"].items() if r > limit]
        print(f"  the fit is not predictive for: {', '.join(bad)} (left-out MAE > {limit:g} x in-sample)")
    return 0
