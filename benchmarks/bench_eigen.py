"""Benchmark of the numba eigen-solver against LAPACK (issues 16, 23): run by ``make bench``, not by tests.

Prints, from one process on this machine, both solvers side by side:

1. per solve, one thread: the bare eigenvalue call (``numpy.linalg.eigvals`` and
   ``kernels.eigvals``, both LAPACK ``dgeev``, against the scalar HQR ``eigen.eigvals_hqr``)
   and the whole hunting-ζ kernel (``hunting_zeta_batch`` with ``solver`` LAPACK / HQR:
   assembly, solve, the rule with its energy shares), on the same 42×42 state matrices;
   repetitions interleaved, the median and the minimum of the CPU time of the thread
   (``time.thread_time``: time the thread was not running because the shared machine was
   busy does not count) and the wall-clock median; the ratio LAPACK / HQR (> 1: HQR faster)
   and each kernel against bare numpy LAPACK (issue 23's target: the default kernel at
   most 0.5).  The lock-step (batched) HQR was tried and is slower; it is not in the
   package (``benchmarks/lockstep_trial.py`` times it);
2. a search of ``--n-sets`` designs (default 2,000) with each solver: times, ratio, and
   whether the passing sets, the failure stages and every count are identical;
3. the projected paper-size search (50,000 designs) of each solver from the 400/1,400-design
   slope, as issue 16 measures it: ``t400 + (50000 - 400) * (t1400 - t400) / 1000``.

The searches are timed by the wall clock and by the CPU time of the process (which does not
count the time the shared machine gave to other work: its ratios are the ones to compare).

``--quick`` skips 2 and 3, ``--projection-only`` runs 3 alone.  Timings on a shared machine are
disturbed by whatever else runs; the load average is printed.
"""
from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

PAPER_N = 50_000


def interleaved(fns: dict, reps: int) -> dict:
    """{name: (median thread s, min thread s, median wall s)} of each call, repetitions interleaved."""
    for f in fns.values():
        f()
    cpu = {k: [] for k in fns}
    wall = {k: [] for k in fns}
    for _ in range(reps):
        for k, f in fns.items():
            t, w = time.thread_time(), time.perf_counter()
            f()
            cpu[k].append(time.thread_time() - t)
            wall[k].append(time.perf_counter() - w)
    return {k: (float(np.median(cpu[k])), float(np.min(cpu[k])), float(np.median(wall[k]))) for k in fns}


def timed_search(n: int, seed: int, solver: str, settings=None):
    """(wall s, CPU s of the process, results) of one search; the CPU time does not count the time the
    shared machine ran other work, so the ratios of the CPU times are the ones to compare."""
    from robusthunt.search import doe
    t, c = time.perf_counter(), time.process_time()
    df = doe.run(n_sets=n, seed=seed, progress=False, solver=solver, settings=settings)
    return time.perf_counter() - t, time.process_time() - c, df


def same_search(a, b) -> tuple[bool, float]:
    """(passing sets, failure stages, std_par counts and stage counts identical; max |Δ index|)."""
    from robusthunt.search import doe, searchsetup
    same = (np.array_equal(a["passed"], b["passed"]) and np.array_equal(a["failed_at"], b["failed_at"])
            and np.array_equal(a["std_par_n"].fillna(-1).to_numpy(), b["std_par_n"].fillna(-1).to_numpy())
            and doe.stage_counts(a).equals(doe.stage_counts(b)))
    diff = max(float(np.nanmax(np.abs(a[c].to_numpy() - b[c].to_numpy()), initial=0.0))
               for c in searchsetup.INDEX_COLUMNS)
    return same, diff


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--matrices", type=int, default=200, help="matrices of the per-solve timing")
    ap.add_argument("--reps", type=int, default=15, help="interleaved repetitions")
    ap.add_argument("--n-sets", type=int, default=2000, help="designs of the compared search")
    ap.add_argument("--seed", type=int, default=2023)
    ap.add_argument("--quick", action="store_true", help="per-solve timings only")
    ap.add_argument("--no-projection", action="store_true", help="skip the 400/1,400-design searches")
    ap.add_argument("--projection-only", action="store_true", help="only the 400/1,400-design searches (3.)")
    args = ap.parse_args(argv)

    import numba

    from robusthunt.analysis.indices import evaluator
    from robusthunt.model import batch_kernels, eigen, kernels
    from robusthunt.search import doe, searchsetup

    threads = numba.get_num_threads()
    print(f"machine: {os.cpu_count()} CPUs, numba threads {threads}, load average {os.getloadavg()[0]:.2f} "
          f"(shared machine: timings disturbed by other work); default solver {eigen.DEFAULT_SOLVER}")
    ev = evaluator()
    cond = ev.thresholds["zeta_norm"]
    basis = ev.basis(cond.speed_kmh, cond.conicity)
    theta = ev._theta(searchsetup.sample(args.matrices, args.seed))
    As = np.array([kernels.assemble(basis, t) for t in theta])
    m = len(As)

    @numba.njit
    def loop(As, solver):
        acc = 0.0
        for k in range(As.shape[0]):
            acc += kernels.solve_eigvals(As[k], solver)[0].real
        return acc

    def numpy_loop():
        for A in As:
            np.linalg.eigvals(A)

    if args.projection_only:
        return projection(args.seed)
    numba.set_num_threads(1)
    try:
        res = interleaved({
            "eigvals numpy": numpy_loop,
            "eigvals LAPACK": lambda: loop(As, eigen.LAPACK),
            "eigvals HQR": lambda: loop(As, eigen.HQR),
            "hunting ζ LAPACK": lambda: batch_kernels.hunting_zeta_batch(basis, theta, *ev.kin, eigen.LAPACK),
            "hunting ζ HQR": lambda: batch_kernels.hunting_zeta_batch(basis, theta, *ev.kin, eigen.HQR),
        }, args.reps)
    finally:
        numba.set_num_threads(threads)
    print(f"\n== per solve, 1 thread, {m} matrices {As.shape[1]}x{As.shape[2]} at {cond.speed_kmh:g} km/h, "
          f"λ {cond.conicity:g}; {args.reps} interleaved repetitions ==")
    for k, (med, mn, wall) in res.items():
        print(f"{k:18s}: median {1e6 * med / m:7.1f} µs CPU, min {1e6 * mn / m:7.1f} µs CPU, median "
              f"{1e6 * wall / m:7.1f} µs wall")
    for what in ("eigvals", "hunting ζ"):
        lp, hq = res[f"{what} LAPACK"], res[f"{what} HQR"]
        print(f"ratio LAPACK / HQR, {what}: {lp[0] / hq[0]:.2f} (median CPU), {lp[1] / hq[1]:.2f} (min CPU), "
              f"{lp[2] / hq[2]:.2f} (median wall)")
    bare = res["eigvals numpy"]
    for s in eigen.SOLVERS:
        k = res[f"hunting ζ {'LAPACK' if s == 'lapack' else 'HQR'}"]
        mark = " (the default)" if s == eigen.DEFAULT_SOLVER else ""
        print(f"hunting-ζ kernel {s}{mark} / bare numpy eigvals: {k[0] / bare[0]:.2f} (median CPU), "
              f"{k[1] / bare[1]:.2f} (min CPU); issue 23's target <= 0.5")
    if args.quick:
        return 0

    print(f"\n== search of {args.n_sets} designs (seed {args.seed}, {threads} threads), each solver ==")
    t = {}
    cpu = {}
    runs = {}
    for s in eigen.SOLVERS:
        t[s], cpu[s], runs[s] = timed_search(args.n_sets, args.seed, s)
        print(f"{s:6s}: {t[s]:7.1f} s wall, {cpu[s]:7.1f} s CPU, {int(runs[s]['passed'].sum())} passed")
    same, diff = same_search(runs["lapack"], runs["hqr"])
    print(f"ratio LAPACK / HQR: {cpu['lapack'] / cpu['hqr']:.2f} (CPU), {t['lapack'] / t['hqr']:.2f} (wall); "
          f"passing sets, stages and counts identical: {same}; max |Δ index value| {diff:.2e}")
    print(doe.stage_counts(runs["hqr"]).to_string(index=False))
    if args.no_projection:
        return 0

    return projection(args.seed)


def projection(seed: int) -> int:
    """3.: the projected paper-size search of each solver, 400/1,400-design searches interleaved."""
    from robusthunt.model import eigen
    print(f"\n== projected paper-size search ({PAPER_N} designs) from the 400/1,400-design slope ==")
    ts = {(n, s): timed_search(n, seed, s)[:2] for n in (400, 1400) for s in eigen.SOLVERS}  # interleaved
    proj = {}
    for s in eigen.SOLVERS:
        for j, clock in ((1, "CPU"), (0, "wall")):
            t400, t1400 = ts[400, s][j], ts[1400, s][j]
            p = t400 + (PAPER_N - 400) * (t1400 - t400) / 1000
            if j == 1:
                proj[s] = p
            print(f"{s:6s} ({clock:4s}): 400 designs {t400:6.1f} s, 1,400 designs {t1400:6.1f} s → {p / 60:.1f} min")
    print(f"ratio of the projections LAPACK / HQR (CPU): {proj['lapack'] / proj['hqr']:.2f}")
    d = eigen.DEFAULT_SOLVER
    for s in eigen.SOLVERS:
        mark = " (the default)" if s == d else ""
        print(f"default model, solver {s}{mark}: projected {proj[s] / 60:.1f} min CPU; against LAPACK's projection "
              f"in this run: {proj[s] / proj['lapack']:.2f} (issue 23's target for the default <= 0.5)")
    print(f"load average at the end {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
