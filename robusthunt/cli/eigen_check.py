"""``python -m robusthunt.cli.eigen_check [--n-designs 10000]``: the HQR-against-LAPACK accuracy check
(:mod:`robusthunt.analysis.eigen_check`).
"""
from __future__ import annotations

import argparse
import sys
import time

from ..analysis import eigen_check


def main(argv=None) -> int:
    """Command line: run :func:`check` and print :func:`report` (``--help`` for the options).

    Parameters
    ----------
    argv : list of str, optional
        Arguments; ``None`` for ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0 on PASS (errors within 1e-10 relative, ``|Δζ|`` within 1e-12, same picks), 1 otherwise.
    """
    ap = argparse.ArgumentParser(prog="python -m robusthunt.cli.eigen_check",
                                 description=(eigen_check.__doc__ or "").splitlines()[0])
    ap.add_argument("--n-designs", type=int, default=10_000, help="box designs (default 10000)")
    ap.add_argument("--n-perturbed", type=int, default=None, help="of them also perturbed (default a quarter)")
    ap.add_argument("--seed", type=int, default=16)
    ap.add_argument("--scipy", action="store_true",
                    help="reference scipy.linalg.eigvals (slow) instead of kernels.eigvals")
    ap.add_argument("--out", default=None, help="CSV file for every ζ difference")
    args = ap.parse_args(argv)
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


if __name__ == "__main__":
    sys.exit(main())
