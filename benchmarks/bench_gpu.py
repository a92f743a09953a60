"""GPU timing of the eigen-solver (robusthunt/search/eigen_cuda.py, one matrix per thread): ``make bench-gpu``.

Solves a batch of 42×42 state matrices (random designs, ζ_norm condition) on the GPU, checks
them against LAPACK, and prints the GPU throughput beside the CPU solvers' measured in the
same process (LAPACK ``dgeev`` and the numba Francis QR, all numba threads).  The first GPU
call (compilation) is not timed; host↔device copies are included in the GPU time.  Exits 0
with a message where no CUDA GPU is available (the project never needs one).
"""
from __future__ import annotations

import argparse
import sys
import time

import numpy as np


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, nargs="+", default=[1024, 8192, 65536], help="matrices per GPU call")
    ap.add_argument("--threads-per-block", type=int, default=64)
    ap.add_argument("--reps", type=int, default=5)
    args = ap.parse_args(argv)
    try:
        from numba import cuda
        available = cuda.is_available()
    except Exception as exc:  # noqa: BLE001 (no CUDA target at all)
        print(f"bench-gpu: numba.cuda unavailable ({exc}); nothing to time")
        return 0
    if not available:
        print("bench-gpu: no CUDA GPU found; nothing to time (the project never needs one)")
        return 0
    import numba

    from robusthunt.analysis import eigen_check
    from robusthunt.analysis.indices import evaluator
    from robusthunt.model import eigen, kernels
    from robusthunt.search import eigen_cuda, searchsetup

    name = cuda.get_current_device().name
    print(f"GPU: {name.decode() if isinstance(name, bytes) else name}")
    ev = evaluator()
    cond = ev.thresholds["zeta_norm"]
    basis = ev.basis(cond.speed_kmh, cond.conicity)

    @numba.njit(parallel=True)
    def cpu_batch(As, solver):
        out = np.empty((As.shape[0], As.shape[1]), dtype=np.complex128)
        for k in numba.prange(As.shape[0]):
            out[k] = kernels.solve_eigvals(As[k], solver)
        return out

    for m in args.batch:
        theta = ev._theta(searchsetup.sample(m, 2023))
        As = np.array([kernels.assemble(basis, t) for t in theta])
        eigen_cuda.eigvals_batch(As[:64], args.threads_per_block)   # compile
        gpu = []
        for _ in range(args.reps):
            t = time.perf_counter()
            s, ok = eigen_cuda.eigvals_batch(As, args.threads_per_block)
            gpu.append(time.perf_counter() - t)
        err = max(eigen_check.rel_error(s[k], eigen.eigvals_reference(As[k])) for k in range(0, m, max(1, m // 50)))
        line = (f"batch {m:6d}: GPU {m / np.median(gpu):10.0f} solves/s (converged {int(ok.sum())}/{m}, "
                f"max rel err {err:.1e})")
        n_cpu = min(m, 4096)
        for name, code in (("LAPACK", eigen.LAPACK), ("HQR", eigen.HQR)):
            cpu_batch(As[:2], code)
            t = time.perf_counter()
            cpu_batch(As[:n_cpu], code)
            rate = n_cpu / (time.perf_counter() - t)
            line += f"; CPU {name} {rate:8.0f} solves/s ({numba.get_num_threads()} threads)"
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
