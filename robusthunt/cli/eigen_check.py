"""``python -m robusthunt.cli.eigen_check [--n-designs 10000]``: the HQR-against-LAPACK accuracy check
(:mod:`robusthunt.analysis.eigen_check`).

Errors take the one path of every command line (:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import sys
import time

from ..analysis import eigen_check
from .errors import side_main


def _arguments(ap: argparse.ArgumentParser) -> None:
    ap.add_argument("--n-designs", type=int, default=10_000, help="box designs (default 10000)")
    ap.add_argument("--n-perturbed", type=int, default=None, help="of them also perturbed (default a quarter)")
    ap.add_argument("--seed", type=int, default=16)
    ap.add_argument("--scipy", action="store_true",
                    help="reference scipy.linalg.eigvals (slow) instead of kernels.eigvals")
    ap.add_argument("--out", default=None, help="CSV file for every ζ difference")


def _body(args: argparse.Namespace) -> int:
    t = time.perf_counter()
    res = eigen_check.check(args.n_designs, args.n_perturbed, args.seed, scipy_reference=args.scipy)
    print(eigen_check.report(res))
    if args.out is not None:
        import pandas as pd
        pd.DataFrame(res.zeta_differences, columns=["design_row", "speed_kmh", "conicity", "zeta_lapack", "zeta_hqr"]
                     ).to_csv(args.out, index=False)
        print(f"every ζ difference: {args.out}")
    print(f"({time.perf_counter() - t:.0f} s)")
    ok = res.max_rel_error <= 1e-10 and res.max_zeta_difference <= 1e-12 and res.pick_differences == 0
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


main = side_main("robusthunt.cli.eigen_check", eigen_check.__doc__, _arguments, _body,
                 "0 on PASS (errors within 1e-10 relative, ``|Δζ|`` within 1e-12, same picks), 1 otherwise")

if __name__ == "__main__":
    sys.exit(main())
