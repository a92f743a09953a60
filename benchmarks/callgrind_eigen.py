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

import numba

from robusthunt.model import kernels

#: the AVX2 feature set of a Haswell core (valgrind knows no AVX-512)
HASWELL_FEATURES = ("+64bit,+avx,+avx2,+bmi,+bmi2,+cmov,+cx16,+f16c,+fma,+fsgsbase,+lzcnt,+movbe,+mmx,+popcnt,"
                    "+sse,+sse2,+sse3,+sse4.1,+sse4.2,+ssse3,+xsave")

@numba.njit(cache=True)
def _loop(As, n, solver):
    """Sum of the first eigenvalue's real part over ``n`` solves (cached, so valgrind never compiles it)."""
    acc = 0.0
    for k in range(n):
        acc += kernels.solve_eigvals(As[k], solver)[0].real
    return acc


def _child(n: int, solver: int) -> None:
    import numpy as np

    from robusthunt.analysis.indices import evaluator
    from robusthunt.search import searchsetup

    ev = evaluator()
    cond = ev.thresholds["zeta_norm"]
    basis = ev.basis(cond.speed_kmh, cond.conicity)
    theta = ev._theta(searchsetup.sample(max(n, 1), 2023))
    As = np.array([kernels.assemble(basis, t) for t in theta])

    _loop(As, 0, solver)   # loaded from numba's cache, filled outside valgrind
    _loop(As, n, solver)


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
    from robusthunt.model import eigen
    # name and features fixed, so that numba's cache (filled outside valgrind) is also valid inside it
    env = {**os.environ, "NUMBA_CPU_NAME": "haswell", "NUMBA_CPU_FEATURES": HASWELL_FEATURES,
           "NUMBA_CACHE_DIR": tempfile.mkdtemp(prefix="cg-numba-"),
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
