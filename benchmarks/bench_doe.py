"""Benchmark of the design search (issue 3, Section 2.3): run by ``make bench``, not by tests.

Prints, from one run on this machine:

1. solves/s of the batched numba kernel (assemble A(θ), LAPACK ``dgeev`` without vectors,
   hunting rule with inverse iteration for the candidates only), all threads and 1 thread;
2. solves/s of the plain numpy/scipy per-design loop
   (:func:`robusthunt.model.stability.hunting_zeta_reference`: assemble, ``scipy.linalg.eig`` with
   eigenvectors, energy shares of every mode, the rule) and the ratio kernel / loop;
3. the bare LAPACK floor on the same 42×42 matrices: ``scipy.linalg.eigvals`` and
   :func:`robusthunt.model.kernels.eigvals` (``dgeev``, no vectors), one call at a time;
4. a pilot search (``--pilot`` designs): pass fraction of each stage, eigen-solves per
   design, and the projected time of a paper-size search (50,000 designs) from it;
5. the measured time of an actual search of ``--n-sets`` designs (``--n-sets 50000`` is the
   paper-size search), and, with ``--results FILE``, the time stored in an earlier run's file.

"Solve" = one hunting ζ = one eigenvalue problem of the 42×42 state matrix.  Timings on a
shared machine are disturbed by whatever else runs; the load average is printed.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

PAPER_N = 50_000


def _timeit(fn, min_time: float = 1.0):
    """Best-of-repeats seconds per call of ``fn`` (repeats until ``min_time`` is spent)."""
    fn()
    best, spent = np.inf, 0.0
    while spent < min_time or best == np.inf:
        t = time.perf_counter()
        fn()
        dt = time.perf_counter() - t
        best, spent = min(best, dt), spent + dt
    return best


def solves_of(df, n_conicities: int) -> int:
    """Eigen-solves a results table cost: 1 per ζ_low/ζ_norm, n_conicities per std_λ, std_par_n."""
    return int(df["zeta_low"].notna().sum() + df["zeta_norm"].notna().sum()
               + n_conicities * df["std_lambda"].notna().sum() + df["std_par_n"].fillna(0).sum())


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-sets", type=int, default=500, help="size of the measured search (default 500; 50000 = paper)")
    ap.add_argument("--pilot", type=int, default=250, help="designs in the pilot search (default 250)")
    ap.add_argument("--seed", type=int, default=2023)
    ap.add_argument("--matrices", type=int, default=200, help="matrices for the kernel/LAPACK timings")
    ap.add_argument("--workers", type=int, default=None, help="numba threads (default all)")
    ap.add_argument("--results", type=Path, default=None, help="also report the time stored in this results file")
    args = ap.parse_args(argv)

    import numba
    import scipy.linalg

    from robusthunt.analysis.indices import evaluator
    from robusthunt.model import batch_kernels, kernels, stability
    from robusthunt.search import doe, searchsetup

    if args.workers:
        numba.set_num_threads(args.workers)
    threads = numba.get_num_threads()
    print(f"machine: {os.cpu_count()} CPUs, numba threads {threads}, load average {os.getloadavg()[0]:.2f} "
          f"(timings are disturbed by other work on a shared machine)")
    print(f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', '(unset)')}; "
          "dgeev on a 42x42 matrix is unblocked LAPACK (no threaded BLAS-3), so it does not oversubscribe")

    ev = evaluator()
    cond = ev.thresholds["zeta_norm"]
    designs = searchsetup.sample(args.matrices, args.seed)
    basis = ev.basis(cond.speed_kmh, cond.conicity)
    theta = ev._theta(designs)
    As = [kernels.assemble(basis, t) for t in theta]
    print(f"state matrix: {As[0].shape[0]}x{As[0].shape[1]}; {len(As)} designs at {cond.speed_kmh:g} km/h, conicity "
          f"{cond.conicity:g}")

    # 1. the batched kernel
    batch_kernels.hunting_zeta_batch(basis, theta[:2], *ev.kin)
    t_all = _timeit(lambda: batch_kernels.hunting_zeta_batch(basis, theta, *ev.kin))
    numba.set_num_threads(1)
    t_one = _timeit(lambda: batch_kernels.hunting_zeta_batch(basis, theta, *ev.kin))
    numba.set_num_threads(threads)
    k_all, k_one = len(As) / t_all, len(As) / t_one

    # 2. the plain numpy/scipy loop (fewer designs: it is slow)
    m = max(10, len(As) // 4)
    t_ref = _timeit(lambda: stability.hunting_zeta_reference(designs[:m], cond.speed_kmh, cond.conicity), 0.5)
    ref = m / t_ref
    z_k = batch_kernels.hunting_zeta_batch(basis, theta[:m], *ev.kin)[0]
    z_r = stability.hunting_zeta_reference(designs[:m], cond.speed_kmh, cond.conicity)
    agree = np.nanmax(np.abs(z_k - z_r))

    # 3. the bare LAPACK floor, one call at a time
    t_sp = _timeit(lambda: [scipy.linalg.eigvals(A, check_finite=False) for A in As])
    t_kv = _timeit(lambda: [kernels.eigvals(A) for A in As])
    sp, kv = len(As) / t_sp, len(As) / t_kv

    print("\n== eigen-solves per second (hunting ζ of one design) ==")
    print(f"batched numba kernel, {threads} threads : {k_all:9.0f} solves/s  ({1e6 / k_all:6.0f} µs wall per solve)")
    print(f"batched numba kernel, 1 thread    : {k_one:9.0f} solves/s  ({1e6 / k_one:6.0f} µs per solve)")
    print(f"plain numpy/scipy loop (reference): {ref:9.0f} solves/s  ({1e6 / ref:6.0f} µs per solve)"
          f"   [max |Δζ| kernel vs reference {agree:.1e}]")
    print(f"ratio kernel/loop: {k_all / ref:.1f}x ({threads} threads), {k_one / ref:.1f}x (1 thread)")
    print(f"bare LAPACK floor, scipy.linalg.eigvals : {sp:9.0f} calls/s  ({1e6 / sp:6.0f} µs per call, 1 thread)")
    print(f"bare LAPACK floor, kernels.eigvals      : {kv:9.0f} calls/s  ({1e6 / kv:6.0f} µs per call, 1 thread)")
    print(f"kernel (1 thread) / LAPACK floor: {k_one / kv:.2f} (1.0 = no overhead beyond dgeev)")

    # 4. pilot search → projection
    n_conic = ev.settings.n_conicities
    t = time.perf_counter()
    pilot = doe.run(n_sets=args.pilot, seed=args.seed + 1, progress=False)
    t_pilot = time.perf_counter() - t
    s_pilot = solves_of(pilot, n_conic)
    print(f"\n== pilot search: {args.pilot} designs (seed {args.seed + 1}) in {t_pilot:.1f} s, "
          f"{s_pilot} solves = {s_pilot / t_pilot:.0f} solves/s ==")
    print(doe.stage_counts(pilot).to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    per_design = s_pilot / args.pilot
    full_std_par = pilot["std_par_n"].notna().sum() * ev.settings.n_par
    saved = (full_std_par - pilot["std_par_n"].fillna(0).sum()) / max(1, full_std_par)
    print(f"solves per design: {per_design:.0f}; std_par solves saved by the exact early rejection: {saved:.1%}")
    proj = PAPER_N * per_design / (s_pilot / t_pilot)
    floor = PAPER_N * per_design / (kv * threads)
    print(f"projected paper-size search ({PAPER_N} designs, {PAPER_N * per_design / 1e6:.1f}M solves): "
          f"{proj / 60:.1f} min at the pilot's rate; LAPACK floor on {threads} cores: {floor / 60:.1f} min")

    # 5. measured search
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        df = doe.run(n_sets=args.n_sets, seed=args.seed, out=Path(tmp) / "bench.parquet", progress=sys.stderr.isatty())
        t_run = time.perf_counter() - t
    s_run = solves_of(df, n_conic)
    print(f"\n== measured search: {args.n_sets} designs (seed {args.seed}) in {t_run:.1f} s = {t_run / 60:.2f} min, "
          f"{s_run} solves = {s_run / t_run:.0f} solves/s; {int(df['passed'].sum())} passed ==")
    if args.n_sets < PAPER_N:
        print(f"scaled to {PAPER_N} designs: {t_run * PAPER_N / args.n_sets / 60:.1f} min")
    if args.results is not None:
        res, cfg = doe.load_results(args.results)
        run = cfg.get("run", {})
        print(f"\n== {args.results}: {len(res)} designs, {solves_of(res, cfg['index_settings']['n_conicities'])} "
              f"solves; "
              f"stored time of its last session {run.get('elapsed_s_this_session', float('nan')) / 60:.1f} min "
              f"(chunks resumed {run.get('chunks_resumed')}) ==")
    return 0


if __name__ == "__main__":
    sys.exit(main())
