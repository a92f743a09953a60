"""The numba batched path against the plain numpy/scipy reference path."""

import numpy as np
import pytest
import scipy.linalg

import robusthunt
from robusthunt.analysis import indices
from robusthunt.model import batch_kernels, kernels, linalg, modes, stability, statespace, units


def test_eigvals_equal_scipy():
    rng = np.random.default_rng(11)
    for n in (2, 7, 42):
        A = rng.standard_normal((n, n))
        got = np.sort_complex(kernels.eigvals(A))
        ref = np.sort_complex(scipy.linalg.eigvals(A))
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-11 * np.abs(ref).max())


def test_lu_factor_and_solve_equal_numpy():
    """The written-out complex LU of the energy shares against numpy's solve, with pivoting needed."""
    rng = np.random.default_rng(4)
    for n in (1, 8, 17):
        M = rng.standard_normal((n, n)) + 1j * rng.standard_normal((n, n))
        M[0, 0] = 1e-14                          # a zero-ish leading pivot: rows must be swapped
        b = rng.standard_normal((n, 3)) + 1j * rng.standard_normal((n, 3))
        ref = np.linalg.solve(M, b)
        F = M.copy()
        x = b.copy()
        linalg.lu_solve(F, linalg.lu_factor(F), x)
        np.testing.assert_allclose(x, ref, rtol=0, atol=1e-9 * np.abs(ref).max())


@pytest.mark.parametrize("kmh, lam", [(200, 0.05), (350, 0.17), (500, 0.30)])
def test_batched_zeta_equals_reference(random_designs, table3_designs, kmh, lam):
    d = np.vstack([random_designs, table3_designs])
    fast = robusthunt.hunting_zeta(d, kmh, lam)
    ref = stability.hunting_zeta_reference(d, kmh, lam)
    assert np.isfinite(ref).all()
    np.testing.assert_allclose(fast, ref, rtol=0, atol=1e-10)


def test_wheelset_share_equals_eigenvector_share(vehicle, rule, table3_designs):
    parts = statespace.system_parts(vehicle)
    A = statespace.state_matrix_for(parts, units.design_to_si(table3_designs[5]), 300 / 3.6, 0.2)
    m = modes.modes(A, parts.model, rule)
    groups = modes.group_index(parts.model)
    for k in range(0, len(m.s), 3):
        share = kernels.wheelset_share(A, m.s[k], parts.model.mass, groups)
        assert share == pytest.approx(m.shares[k, 0], abs=1e-7)


def test_frame_relative_equals_eigenvector_value(vehicle, rule, table3_designs):
    """The kernel's frames' relative energy against the reference from scipy's eigenvectors."""
    parts = statespace.system_parts(vehicle)
    A = statespace.state_matrix_for(parts, units.design_to_si(table3_designs[2]), 350 / 3.6, 0.28)
    m = modes.modes(A, parts.model, rule)
    groups = modes.group_index(parts.model)
    rel = modes.rigid_bogie_map(parts.model)
    seen = []
    for k in range(len(m.s)):
        _, _, fr = kernels.mode_shares(A, m.s[k], parts.model.mass, groups, rel)
        assert fr == pytest.approx(m.frame_relative[k], abs=1e-6, rel=1e-6)
        seen.append(fr)
    assert min(seen) < 0.1 and max(seen) > 0.9      # both bogie-like and frame modes are in the test


def test_frame_relative_criterion_picks_like_the_reference(vehicle, table3_designs):
    """A finite max_frame_relative: the kernel's pick is the scipy reference's (select_hunting)."""
    parts = statespace.system_parts(vehicle)
    rel = modes.rigid_bogie_map(parts.model)
    groups = modes.group_index(parts.model)
    differs = 0
    for frel in (0.3, 0.67, np.inf):
        r = modes.HuntingRule(0.0, 30.0, 0.001, 1.0, frel)
        for d in table3_designs:
            A = statespace.state_matrix_for(parts, units.design_to_si(d), 350 / 3.6, 0.28)
            m = modes.modes(A, parts.model, r)
            z, _, _, _ = kernels.hunting_pick_from_matrix(A, parts.model.mass, groups, rel, *r.as_row())
            assert z == pytest.approx(m.zeta[m.hunting], abs=1e-9)
            unc = modes.modes(A, parts.model, modes.HuntingRule(0.0, 30.0, 0.001, 1.0))
            differs += int(unc.hunting != m.hunting)
    assert differs > 0                               # the criterion changes some pick here


def test_zeta_multi_equals_single(random_designs):
    ev = indices.evaluator()
    lams = [0.05, 0.2]
    bases = np.array([ev.basis(350, l) for l in lams])
    theta = statespace.design_coefficients(units.design_to_si(random_designs))
    multi = batch_kernels.hunting_zeta_multi(bases, theta, *ev.kin)
    for j, l in enumerate(lams):
        np.testing.assert_array_equal(multi[:, j], robusthunt.hunting_zeta(random_designs, 350, l))


def _small_settings(n=40):
    return indices.IndexSettings(n_par=n, seed=5)


def test_std_par_kernel_equals_numpy_std_of_reference(random_designs):
    settings = _small_settings()
    ev = indices.evaluator(settings=settings)
    fast, used = ev.std_par(random_designs[:4])
    assert (used == settings.n_par).all()
    f = settings.factors()
    for i, d in enumerate(random_designs[:4]):
        z = stability.hunting_zeta_reference(d * f, 350, 0.17)
        assert fast[i] == pytest.approx(np.std(z, ddof=1), abs=1e-10)


def test_std_par_early_rejection_is_a_proven_bound(random_designs):
    settings = _small_settings(60)
    ev = indices.evaluator(settings=settings)
    exact, _ = ev.std_par(random_designs)
    thr = float(np.median(exact))
    bound, used = ev.std_par(random_designs, reject_above=thr)
    stopped = used < settings.n_par
    assert stopped.any()
    assert np.all(bound[stopped] > thr) and np.all(bound[stopped] <= exact[stopped] + 1e-12)
    np.testing.assert_array_equal(bound[~stopped], exact[~stopped])
    np.testing.assert_array_equal(bound <= thr, exact <= thr)   # same verdict


@pytest.mark.numba_threads
def test_thread_count_does_not_change_results(random_designs):
    import numba
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = robusthunt.hunting_zeta(random_designs, 350, 0.17)
        numba.set_num_threads(before)
        many = robusthunt.hunting_zeta(random_designs, 350, 0.17)
    finally:
        numba.set_num_threads(before)
    np.testing.assert_array_equal(one, many)
