"""Instruction counts per solve under valgrind's callgrind (issue 16): an alternative to timings
on a busy machine.  ``python benchmarks/callgrind_eigen.py`` runs three processes under
``valgrind --tool=callgrind`` (no solve, N LAPACK solves, N HQR solves) and prints the
instructions per solve of each solver and their ratio.

Valgrind knows no AVX-512, so numba compiles for ``NUMBA_CPU_NAME=haswell`` (AVX2) there and
OpenBLAS picks its AVX2 kernels: the counts are of those builds.  Instructions are not cycles
(a vector instruction counts once), so the ratio is a cross-check of the timings, not a
replacement.
"""
from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile


def _child(n: int, solver: int) -> None:
    import numba
    import numpy as np

    from robusthunt import doe, kernels
    from robusthunt.indices import evaluator

    ev = evaluator()
    cond = ev.thresholds["zeta_norm"]
    basis = ev.basis(cond.speed_kmh, cond.conicity)
    theta = ev._theta(doe.sample(max(n, 1), 2023))
    As = np.array([kernels.assemble(basis, t) for t in theta])

    @numba.njit(cache=False)
    def loop(As, n, solver):
        acc = 0.0
        for k in range(n):
            acc += kernels.solve_eigvals(As[k], solver)[0].real
        return acc

    loop(As, 0, solver)   # compile outside the counted difference: both runs compile the same
    loop(As, n, solver)


def _count(n: int, solver: int, env: dict) -> int:
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cg.out")
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", sys.executable, __file__,
                        "--child", str(n), str(solver)], env=env, check=True, capture_output=True)
        text = open(out).read()
    return int(re.search(r"^summary:\s+(\d+)", text, re.M).group(1))


def main(argv=None) -> int:
    if argv is None and len(sys.argv) > 1 and sys.argv[1] == "--child":
        _child(int(sys.argv[2]), int(sys.argv[3]))
        return 0
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=200, help="solves per counted run")
    args = ap.parse_args(argv)
    from robusthunt import eigen
    env = {**os.environ, "NUMBA_CPU_NAME": "haswell", "NUMBA_CACHE_DIR": tempfile.mkdtemp(prefix="cg-numba-"),
           "OPENBLAS_NUM_THREADS": "1"}
    for code in (eigen.LAPACK, eigen.HQR):   # fill the haswell numba cache outside valgrind
        subprocess.run([sys.executable, __file__, "--child", "2", str(code)], env=env, check=True)
    counts = {}
    for name, code in (("LAPACK", eigen.LAPACK), ("HQR", eigen.HQR)):
        base = _count(0, code, env)
        counts[name] = (_count(args.n, code, env) - base) / args.n
        print(f"{name:6s}: {counts[name]:12.0f} instructions per solve (callgrind, haswell build)")
    print(f"ratio LAPACK / HQR (instructions): {counts['LAPACK'] / counts['HQR']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
