"""The batched numba kernels: many designs at once, in parallel (``prange``).

Each kernel runs the per-matrix kernels of :mod:`robusthunt.model.kernels` (A(θ) from the
affine basis → eigenvalues → hunting rule) over a batch of designs and is tested against
the plain numpy/scipy reference (:func:`robusthunt.model.stability.hunting_zeta_reference`):
hunting ζ of a batch (:func:`hunting_zeta_batch`), of several bases
(:func:`hunting_zeta_multi`), under several rules (:func:`hunting_zeta_rules`), the picked
mode (:func:`hunting_pick_batch`) and std(ζ_par) with exact early rejection
(:func:`std_par_batch`).  Designs run in parallel with ``prange``; every design's
arithmetic is the same whatever the thread count, so results are bit-identical for 1 or
many threads.  Cached on disk by numba like the per-matrix kernels.
"""
from __future__ import annotations

import numba as nb
import numpy as np
from numba import prange

from . import eigen
from .kernels import assemble, hunting_from_matrix, hunting_pick_from_matrix, hunting_rules_from_matrix, theta_of


@nb.njit(cache=True, parallel=True)
def hunting_pick_batch(bases, theta, mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel,
                       solver=eigen.DEFAULT_CODE):
    """(ζ, f [Hz], wheelset share, frame share) of the hunting mode of each design at each basis → (n, nb, 4).

    Parameters
    ----------
    bases : np.ndarray, shape (nb, p, N, N)
        One affine basis per (speed, conicity) condition.
    theta : np.ndarray, shape (n, p)
        θ of each design.
    mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel : see hunting_pick_from_matrix
        The masses and groups of the coordinates, the rigid-bogie map and the hunting rule.
    solver : int, optional
        Solver code; default ``eigen.DEFAULT_CODE`` (:data:`robusthunt.model.eigen.DEFAULT_SOLVER`).

    Returns
    -------
    np.ndarray, shape (n, nb, 4)
        ``(ζ, f [Hz], wheelset share, frame share)``; NaN where no hunting mode.
    """
    n = theta.shape[0]
    m = bases.shape[0]
    out = np.empty((n, m, 4))
    for k in prange(n * m):
        i = k // m
        j = k % m
        out[i, j, :] = np.array(hunting_pick_from_matrix(assemble(bases[j], theta[i]), mass, groups, rel, f_min,
                                                         f_max, min_share, max_frame, max_frel, solver))
    return out


@nb.njit(cache=True, parallel=True)
def hunting_zeta_rules(bases, theta, mass, groups, rel, rules, solver=eigen.DEFAULT_CODE):
    """Hunting ζ of each design (rows of θ) at each basis under each rule → (n, nb, r).

    Parameters
    ----------
    bases : np.ndarray, shape (nb, p, N, N)
        One affine basis per condition.
    theta : np.ndarray, shape (n, p)
        θ of each design.
    mass, groups, rel : see hunting_pick_from_matrix
        Mass matrix diagonal [kg, kg m²], group of each coordinate and the rigid-bogie map.
    rules : np.ndarray, shape (r, 5)
        Rows ``(f_min [Hz], f_max [Hz], min_share, max_frame, max_frel)``.
    solver : int, optional
        Solver code; default ``eigen.DEFAULT_CODE`` (:data:`robusthunt.model.eigen.DEFAULT_SOLVER`).

    Returns
    -------
    np.ndarray, shape (n, nb, r)
        Hunting ζ; NaN where none.
    """
    n = theta.shape[0]
    m = bases.shape[0]
    out = np.empty((n, m, rules.shape[0]))
    for k in prange(n * m):
        i = k // m
        j = k % m
        out[i, j, :] = hunting_rules_from_matrix(assemble(bases[j], theta[i]), mass, groups, rel, rules, solver)
    return out


@nb.njit(cache=True, parallel=True)
def hunting_zeta_batch(basis, theta, mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel,
                       solver=eigen.DEFAULT_CODE):
    """Hunting ζ and frequency for each row of θ (n, p) at one speed/conicity basis.

    Parameters
    ----------
    basis : np.ndarray, shape (p, N, N)
        Affine basis at one speed and conicity.
    theta : np.ndarray, shape (n, p)
        θ of each design.
    mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel : see hunting_pick_from_matrix
        The masses and groups of the coordinates, the rigid-bogie map and the hunting rule.
    solver : int, optional
        Solver code; default ``eigen.DEFAULT_CODE`` (:data:`robusthunt.model.eigen.DEFAULT_SOLVER`).

    Returns
    -------
    zeta : np.ndarray
        Hunting ζ, shape (n,); NaN where none.
    freq : np.ndarray
        Hunting frequency, Hz, shape (n,).
    """
    n = theta.shape[0]
    z = np.empty(n)
    f = np.empty(n)
    for i in prange(n):
        z[i], f[i] = hunting_from_matrix(assemble(basis, theta[i]), mass, groups, rel, f_min, f_max, min_share,
                                         max_frame, max_frel, solver)
    return z, f


@nb.njit(cache=True, parallel=True)
def hunting_zeta_multi(bases, theta, mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel,
                       solver=eigen.DEFAULT_CODE):
    """Hunting ζ for each design (rows of θ) at each of several bases → (n, nb).

    Parameters
    ----------
    bases : np.ndarray, shape (nb, p, N, N)
        One affine basis per condition.
    theta : np.ndarray, shape (n, p)
        θ of each design.
    mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel : see hunting_pick_from_matrix
        The masses and groups of the coordinates, the rigid-bogie map and the hunting rule.
    solver : int, optional
        Solver code; default ``eigen.DEFAULT_CODE`` (:data:`robusthunt.model.eigen.DEFAULT_SOLVER`).

    Returns
    -------
    np.ndarray, shape (n, nb)
        Hunting ζ; NaN where none.
    """
    n = theta.shape[0]
    m = bases.shape[0]
    out = np.empty((n, m))
    for k in prange(n * m):
        i = k // m
        j = k % m
        out[i, j] = hunting_from_matrix(assemble(bases[j], theta[i]), mass, groups, rel, f_min, f_max, min_share,
                                        max_frame, max_frel, solver)[0]
    return out


@nb.njit(cache=True, parallel=True)
def std_par_batch(basis, designs_si, factors, mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel,
                  ddof, reject_above,
                  solver=eigen.DEFAULT_CODE):
    """Standard deviation of hunting ζ over the perturbed designs ``design * factors[k]``.

    Returns (std, n_used).  If ``reject_above`` is finite, a design stops as soon as
    its partial sum of squared deviations ``SS_k`` proves ``std > reject_above``:
    the full SS_N about the full mean is >= SS_k about the partial mean, so
    ``sqrt(SS_k / (N - ddof))`` is a lower bound of the final std.  Then the bound is
    returned with ``n_used < N``.  A NaN ζ makes the std NaN.

    Parameters
    ----------
    basis : np.ndarray, shape (p, N, N)
        Affine basis at the condition of std(ζ_par) (Table 1).
    designs_si : np.ndarray, shape (n, 6)
        Designs in SI (N/m, N s/m).
    factors : np.ndarray, shape (N, 6)
        Perturbation factors, e.g. uniform in [0.8, 1.2] (Section 2.2).
    mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel : see hunting_pick_from_matrix
        The masses and groups of the coordinates, the rigid-bogie map and the hunting rule.
    ddof : int
        Delta degrees of freedom of the std (divisor ``N - ddof``).
    reject_above : float
        Stop a design once its std provably exceeds this; ``inf`` to compute all.
    solver : int, optional
        Solver code; default ``eigen.DEFAULT_CODE`` (:data:`robusthunt.model.eigen.DEFAULT_SOLVER`).

    Returns
    -------
    std : np.ndarray
        std(ζ_par) per design, shape (n,) (a lower bound where stopped early; NaN if a ζ is NaN).
    n_used : np.ndarray of int
        Perturbed designs evaluated per design, shape (n,).
    """
    n = designs_si.shape[0]
    N = factors.shape[0]
    out = np.empty(n)
    used = np.empty(n, dtype=np.int64)
    limit = reject_above * reject_above * (N - ddof)
    for i in prange(n):
        mean = 0.0
        ss = 0.0
        k = 0
        bad = False
        while k < N:
            d = designs_si[i] * factors[k]
            z = hunting_from_matrix(assemble(basis, theta_of(d)), mass, groups, rel, f_min, f_max, min_share,
                                    max_frame, max_frel, solver)[0]
            k += 1
            if np.isnan(z):
                bad = True
                break
            delta = z - mean          # Welford's update
            mean += delta / k
            ss += delta * (z - mean)
            if ss > limit:
                break
        used[i] = k
        out[i] = np.nan if bad else np.sqrt(ss / (N - ddof))
    return out, used
