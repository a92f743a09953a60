"""The numba Francis-QR eigen-solver (robusthunt.model.eigen) against LAPACK through scipy (issues 16, 23).

Sample sizes are small here (the accuracy test below: 16 box + 8 perturbed designs at every index
condition); ``python -m robusthunt.cli.eigen_check`` runs the full check, 10,000 + 2,500 designs
× 8 conditions = 100,000 matrices (about half an hour; result in benchmarks/eigen_results.md)."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from robusthunt.analysis import eigen_check, indices
from robusthunt.model import eigen, kernels, statespace, units
from robusthunt.search import doe, searchsetup

ROOT = Path(__file__).resolve().parent.parent
N_DESIGNS = int(os.environ.get("ROBUSTHUNT_EIGEN_TEST_DESIGNS", "16"))


def _max_rel(s, ref):
    return eigen_check.rel_error(np.asarray(s), np.asarray(ref))


@pytest.mark.parametrize("n", [1, 2, 3, 4, 7, 20, 42, 43])
def test_random_matrices_any_order(n):
    """General path (n != 42) and the compile-time n = 42 path, Gaussian matrices."""
    rng = np.random.default_rng(n)
    for _ in range(5):
        A = rng.standard_normal((n, n)) * 10.0 ** rng.uniform(-3, 3)
        s, ok = eigen.eigvals_hqr(A)
        assert ok
        ref = scipy.linalg.eigvals(A)
        np.testing.assert_allclose(np.sort_complex(s), np.sort_complex(ref), rtol=0, atol=1e-11 * np.abs(ref).max())


def test_matrices_that_need_exceptional_shifts():
    """A cyclic permutation (eigenvalues: the n-th roots of unity) stalls the standard shifts;
    a triangular matrix is its own Schur form; the zero matrix."""
    n = 12
    P = np.roll(np.eye(n), 1, axis=0)
    s, ok = eigen.eigvals_hqr(P)
    assert ok
    roots = np.exp(2j * np.pi * np.arange(n) / n)
    assert _max_rel(s, roots) < 1e-12
    T = np.triu(np.random.default_rng(1).standard_normal((9, 9)))
    assert _max_rel(eigen.eigvals_hqr(T)[0], np.diag(T).astype(complex)) < 1e-14
    z, ok = eigen.eigvals_hqr(np.zeros((5, 5)))
    assert ok and np.all(z == 0)


def test_non_convergence_falls_back_to_lapack():
    A = np.random.default_rng(2).standard_normal((6, 6))
    A[2, 3] = np.nan
    s, ok = eigen.eigvals_hqr(A)
    assert not ok and np.isnan(s).all()
    got = kernels.solve_eigvals(A, eigen.HQR)
    ref = kernels.solve_eigvals(A, eigen.LAPACK)
    np.testing.assert_array_equal(got, ref)   # the LAPACK result, whatever it is for NaN input


def test_one_source_for_cpu_and_cuda():
    """The CPU solver is compiled from robusthunt.model.eigen_source (not a copy of it), and so is the
    CUDA one (its module builds from the same functions: no solver code of its own)."""
    from robusthunt.model import eigen_source
    for f in eigen_source.FUNCTIONS:
        assert eigen.CPU[f.__name__].py_func.__code__ is f.__code__
    cuda_src = (ROOT / "robusthunt" / "search" / "eigen_cuda.py").read_text(encoding="utf-8")
    assert "eigen_source.build(cuda.jit(device=True))" in cuda_src and "def _hqr" not in cuda_src


def test_solver_names():
    assert eigen.solver_code("lapack") == eigen.LAPACK
    assert eigen.solver_code("hqr") == eigen.HQR
    assert eigen.SOLVERS[eigen.DEFAULT_CODE] == eigen.DEFAULT_SOLVER
    with pytest.raises(ValueError, match="solver"):
        eigen.solver_code("magma")
    with pytest.raises(ValueError, match="solver"):
        indices.evaluator(solver="qr")


def test_conditions_are_read_from_the_data():
    ev = indices.evaluator()
    conds = eigen_check.conditions()
    for name in ("zeta_low", "zeta_norm", "std_par"):
        assert (ev.thresholds[name].speed_kmh, ev.thresholds[name].conicity) in conds
    lam = [c for v, c in conds if v == ev.thresholds["std_lambda"].speed_kmh]
    assert set(np.round(ev.settings.conicities(), 12)) <= set(np.round(lam, 12))


def test_state_matrices_agree_with_lapack_at_every_condition():
    """Box and perturbed designs, every (speed, conicity) of the indices: eigenvalues to 1e-10
    relative of scipy.linalg.eigvals, hunting ζ to 1e-12 with the same mode picked."""
    res = eigen_check.check(N_DESIGNS, N_DESIGNS // 2, seed=3)
    assert res.n_fallback == 0
    assert res.max_rel_error <= 1e-10, eigen_check.report(res)
    assert res.pick_differences == 0, eigen_check.report(res)
    # ζ to 1e-12 of LAPACK; where hqr and dgeev on Aᵀ (kernels.eigvals) are further apart,
    # dgeev on A (scipy) is the one hqr is compared with: LAPACK's own A/Aᵀ spread is ~1e-12
    # (10,000-design check: README), so there the independent reference decides.
    ev = indices.evaluator()
    d = eigen_check.designs(N_DESIGNS, N_DESIGNS // 2, 3)
    theta = statespace.design_coefficients(units.design_to_si(d))
    for row, kmh, lam, zl, zh in res.zeta_differences:
        if abs(zh - zl) <= 1e-12:
            continue
        A = kernels.assemble(ev.basis(kmh, lam), theta[row])
        s = scipy.linalg.eigvals(A)
        z = s.real / np.abs(s)
        assert np.min(np.abs(z - zh)) <= 1e-12, (row, kmh, lam, zl, zh)


def test_fast_check_matches_scipy_check():
    """The numba-batched check (used for 10,000 designs) against the scipy/Hungarian one."""
    fast = eigen_check.check(4, 1, seed=5, scipy_reference=False)
    slow = eigen_check.check(4, 1, seed=5, scipy_reference=True)
    assert fast.max_rel_error <= 1e-10 and slow.max_rel_error <= 1e-10
    assert fast.zeta_differences == slow.zeta_differences


def test_small_search_same_with_both_solvers():
    """A small search (few std_par samples): same passing sets, stages and failures."""
    settings = indices.IndexSettings(n_par=40, seed=9)
    runs = {s: doe.run(n_sets=60, seed=11, progress=False, settings=settings, solver=s) for s in eigen.SOLVERS}
    a, b = runs["lapack"], runs["hqr"]
    assert a["passed"].sum() > 0
    np.testing.assert_array_equal(a["passed"], b["passed"])
    np.testing.assert_array_equal(a["failed_at"], b["failed_at"])
    np.testing.assert_array_equal(a["std_par_n"].to_numpy(), b["std_par_n"].to_numpy())
    # the indices agree to rounding: ζ comes from eigenvalues that agree to ~1e-10 relative, and a
    # standard deviation over 26 conicities (the default, physical model) carries about 1.4e-12
    # of it (designs 23, 27 here; 1.8e-12 on the 2,000-design benchmark, benchmarks/eigen_results.md)
    for col in searchsetup.INDEX_COLUMNS:
        np.testing.assert_allclose(b[col], a[col], rtol=0, atol=1e-11)
    assert doe.stage_counts(a).equals(doe.stage_counts(b))
    # the solver is always recorded (and keyed): the rows of the two solvers differ in the last bits
    assert a.attrs["robusthunt"]["eigen_solver"] == "lapack" and b.attrs["robusthunt"]["eigen_solver"] == "hqr"


def test_cuda_variant_in_the_simulator():
    """robusthunt.search.eigen_cuda under NUMBA_ENABLE_CUDASIM=1 (a subprocess: the flag must be set
    before numba.cuda is imported), a few matrices against scipy.linalg.eigvals."""
    code = "import sys; from robusthunt.search import eigen_cuda; sys.exit(eigen_cuda.self_check(2))"
    env = {**os.environ, "NUMBA_ENABLE_CUDASIM": "1"}
    probe = subprocess.run([sys.executable, "-c", "import numba.cuda"], env=env, capture_output=True, text=True)
    if probe.returncode != 0:
        pytest.skip(f"numba.cuda not importable ({probe.stderr.strip().splitlines()[-1:]}); "
                    "the CUDA variant needs numba's CUDA target (numba <= 0.60 built in, else the numba-cuda package)")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr


def test_unsigned_indices_change_no_bit():
    """The sweep indexes by ``np.uint64`` so that its row updates vectorise; built with signed
    indices instead (``np.uint64`` → ``np.int64``), every eigenvalue is the same bit for bit."""
    import types

    import numba as nb

    from robusthunt.model import eigen_source
    signed_np = types.ModuleType("signed_numpy")
    signed_np.uint64 = np.int64
    signed = eigen_source.build(eigen._cpu, np=signed_np)
    hqr_signed, hqr = signed["hqr"], eigen.hqr
    n = eigen.FIXED_N

    @nb.njit
    def both(Hs, a, b):
        wr = np.empty(n)
        wi = np.empty(n)
        for k in range(Hs.shape[0]):
            H = Hs[k].copy()
            hqr(H, n, wr, wi)
            a[k, :, 0], a[k, :, 1] = wr, wi
            H = Hs[k].copy()
            hqr_signed(H, n, wr, wi)
            b[k, :, 0], b[k, :, 1] = wr, wi

    ev = indices.evaluator()
    Hs = []
    for kmh, lam in ((200, 0.05), (350, 0.17), (350, 0.30)):
        basis = ev.basis(kmh, lam)
        for t in ev._theta(eigen_check.designs(20, 0, 11)):
            H = kernels.assemble(basis, t)
            v, w = np.empty(n), np.empty(n)
            eigen.balance(H, n, v)
            eigen.hessenberg(H, n, v, w)
            Hs.append(H)
    Hs = np.array(Hs)
    a, b = np.empty((len(Hs), n, 2)), np.empty((len(Hs), n, 2))
    both(Hs, a, b)
    assert np.isfinite(a).all()
    assert np.array_equal(a.view(np.uint64), b.view(np.uint64))
