"""Small dense linear algebra written out for the numba kernels: complex LU with partial pivoting.

:func:`robusthunt.model.kernels.mode_shares` solves with the 17 × 17 dynamic matrix twice (inverse
iteration) and with the 8 × 8 massless-node block once per candidate mode; numba's
``np.linalg.solve`` copies, checks and factorises on every call, which cost half of a share's
time (measured 24 → 12 µs per call with these).
"""
from __future__ import annotations

import numba as nb
import numpy as np


@nb.njit(cache=True, nogil=True)
def lu_factor(M):
    """LU factorisation with partial pivoting of a small complex matrix, in place (``zgetf2``).

    The pivot of each column is its entry of largest ``|Re| + |Im|`` (LAPACK's choice); rows
    are swapped in M, ``piv[k]`` is the row swapped with row k.

    Parameters
    ----------
    M : np.ndarray of complex, shape (n, n)
        The matrix, overwritten by L (unit diagonal, below) and U.

    Returns
    -------
    np.ndarray of int, shape (n,)
        The pivot rows.
    """
    n = M.shape[0]
    piv = np.empty(n, dtype=np.int64)
    for k in range(n):
        p = k
        best = -1.0
        for r in range(k, n):
            a = abs(M[r, k].real) + abs(M[r, k].imag)
            if a > best:
                best = a
                p = r
        piv[k] = p
        if p != k:
            for c in range(n):
                M[k, c], M[p, c] = M[p, c], M[k, c]
        d = M[k, k]
        if d == 0:
            continue
        inv = 1.0 / d
        for r in range(k + 1, n):
            f = M[r, k] * inv
            M[r, k] = f
            for c in range(k + 1, n):
                M[r, c] -= f * M[k, c]
    return piv


@nb.njit(cache=True, nogil=True)
def lu_solve(M, piv, b):
    """Solve M x = b in place with the factors of :func:`lu_factor` (b: (n, k)).

    Parameters
    ----------
    M : np.ndarray of complex, shape (n, n)
        The factors from :func:`lu_factor`.
    piv : np.ndarray of int, shape (n,)
        The pivot rows from :func:`lu_factor`.
    b : np.ndarray of complex, shape (n, k)
        Right-hand sides, overwritten by the solutions.
    """
    n = M.shape[0]
    m = b.shape[1]
    for k in range(n):
        p = piv[k]
        if p != k:
            for j in range(m):
                b[k, j], b[p, j] = b[p, j], b[k, j]
    for r in range(n):
        for c in range(r):
            f = M[r, c]
            for j in range(m):
                b[r, j] -= f * b[c, j]
    for r in range(n - 1, -1, -1):
        for c in range(r + 1, n):
            f = M[r, c]
            for j in range(m):
                b[r, j] -= f * b[c, j]
        inv = 1.0 / M[r, r]
        for j in range(m):
            b[r, j] *= inv
