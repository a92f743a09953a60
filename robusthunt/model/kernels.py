"""The numba per-matrix kernels: assemble A(θ) → eigenvalues → hunting rule, one design.

The batched kernels that run these over many designs in parallel are
:mod:`robusthunt.model.batch_kernels`.

Each kernel has a plain numpy/scipy reference it is tested against
(:func:`robusthunt.model.stability.hunting_zeta_reference`):

* A is built from the affine basis of :func:`robusthunt.model.statespace.affine_basis`,
  ``A = Σ_j θ_j B_j`` (no Python per design);
* eigenvalues only, by LAPACK ``dgeev`` (called through scipy's Cython LAPACK, since
  numba's own ``eigvals`` refuses real matrices with complex eigenvalues), or by the
  numba Francis QR of :mod:`robusthunt.model.eigen`: every kernel takes a ``solver`` code
  (:func:`robusthunt.model.eigen.solver_code`, default :data:`robusthunt.model.eigen.DEFAULT_SOLVER`, HQR);
* the hunting rule of :mod:`robusthunt.model.modes`: candidates in the frequency band are taken
  by decreasing ζ, and the eigenvector — needed only for the wheelset energy share — is
  computed for a candidate alone, by two steps of inverse iteration on the 17 × 17
  dynamic matrix T(s) (:func:`dynamic_matrix`), until one passes.

The kernels are cached on disk by numba (``__pycache__``): the first call in a fresh
checkout compiles them (tens of seconds), later processes load them.
"""
from __future__ import annotations

import llvmlite.binding as llvm
import numba as nb
import numpy as np
from numba import types
from numba.extending import get_cython_function_address

from . import eigen, linalg

# LAPACK dgeev from scipy, declared by symbol name so that the kernels can be cached
llvm.add_symbol("robusthunt_dgeev", get_cython_function_address("scipy.linalg.cython_lapack", "dgeev"))
_dgeev = types.ExternalFunction("robusthunt_dgeev", types.void(*([types.voidptr] * 14)))


@nb.njit(cache=True, nogil=True)
def eigvals(A):
    """Eigenvalues of a real square matrix (copied; LAPACK dgeev, no vectors) → complex (n,).

    Parameters
    ----------
    A : np.ndarray, shape (n, n)
        Real square matrix (not modified), e.g. the state matrix A [1/s].

    Returns
    -------
    np.ndarray of complex, shape (n,)
        Its eigenvalues.
    """
    n = A.shape[0]
    a = np.ascontiguousarray(A).copy()  # row-major A is column-major Aᵀ: same eigenvalues
    wr = np.empty(n)
    wi = np.empty(n)
    dummy = np.empty(1)
    lwork = 8 * n
    work = np.empty(lwork)
    ints = np.array([n, n, 1, 1, lwork, 0], dtype=np.int32)  # n, lda, ldvl, ldvr, lwork, info
    job = np.array([78], dtype=np.int8)  # 'N': no eigenvectors
    _dgeev(job.ctypes, job.ctypes, ints[0:].ctypes, a.ctypes, ints[1:].ctypes,
           wr.ctypes, wi.ctypes, dummy.ctypes, ints[2:].ctypes, dummy.ctypes, ints[3:].ctypes,
           work.ctypes, ints[4:].ctypes, ints[5:].ctypes)
    out = np.empty(n, dtype=np.complex128)
    if ints[5] != 0:
        out[:] = np.nan
        return out
    for i in range(n):
        out[i] = wr[i] + 1j * wi[i]
    return out


@nb.njit(cache=True, nogil=True)
def solve_eigvals(A, solver):
    """Eigenvalues of A by solver code ``solver`` (:func:`robusthunt.model.eigen.solver_code`) → complex (n,).

    ``eigen.LAPACK``: :func:`eigvals`; ``eigen.HQR``: :func:`robusthunt.model.eigen.eigvals_hqr`,
    falling back to :func:`eigvals` for a matrix where its QR iteration does not converge.

    Parameters
    ----------
    A : np.ndarray, shape (n, n)
        Real square matrix, e.g. the state matrix A [1/s].
    solver : int
        Solver code, ``eigen.LAPACK`` or ``eigen.HQR``.

    Returns
    -------
    np.ndarray of complex, shape (n,)
        The eigenvalues of A.
    """
    if solver == eigen.HQR:
        s, ok = eigen.eigvals_hqr(A)
        if ok:
            return s
    return eigvals(A)


@nb.njit(cache=True, nogil=True)
def assemble(basis, theta):
    """A = Σ_j θ_j B_j for one coefficient vector θ (basis shape (p, N, N)).

    Parameters
    ----------
    basis : np.ndarray, shape (p, N, N)
        Affine basis B_j (:func:`robusthunt.model.statespace.affine_basis`).
    theta : np.ndarray, shape (p,)
        Coefficient vector θ (:func:`robusthunt.model.statespace.design_coefficients`).

    Returns
    -------
    np.ndarray, shape (N, N)
        The state matrix A(θ), 1/s.
    """
    p, n, _ = basis.shape
    A = np.zeros((n, n))
    for j in range(p):
        t = theta[j]
        if t != 0.0:
            for r in range(n):
                for c in range(n):
                    A[r, c] += t * basis[j, r, c]
    return A


@nb.njit(cache=True, nogil=True)
def dynamic_matrix(A, s, ndof):
    """T(s) = s² I − s A22 − A21 − A23 (sI − A33)⁻¹ A31, the Schur complement of A − sI.

    For the state layout of :mod:`robusthunt.model.statespace` (y = [q, q̇, z], A12 = I,
    A11 = A13 = A32 = 0) an eigenvector x of A with eigenvalue s has x1 = q-part with
    T(s) x1 = 0, x2 = s x1 and x3 = (sI − A33)⁻¹ A31 x1.  T is ndof × ndof (17) instead
    of 42 × 42.

    Parameters
    ----------
    A : np.ndarray, shape (2 ndof + m, 2 ndof + m)
        State matrix in the layout of :mod:`robusthunt.model.statespace`.
    s : complex
        Eigenvalue (or a shift near one), 1/s.
    ndof : int
        Number of body coordinates.

    Returns
    -------
    np.ndarray of complex, shape (ndof, ndof)
        T(s).
    """
    n = ndof
    m = A.shape[0] - 2 * n
    T = np.empty((n, n), dtype=np.complex128)
    for r in range(n):
        for c in range(n):
            T[r, c] = -s * A[n + r, n + c] - A[n + r, c]
        T[r, r] += s * s
    if m > 0:
        S = -A[2 * n:, 2 * n:].astype(np.complex128)
        for i in range(m):
            S[i, i] += s
        W = A[2 * n:, :n].astype(np.complex128)
        linalg.lu_solve(S, linalg.lu_factor(S), W)                                    # (sI − A33)⁻¹ A31
        for r in range(n):
            for i in range(m):
                a = A[n + r, 2 * n + i]
                if a != 0.0:
                    for c in range(n):
                        T[r, c] -= a * W[i, c]
    return T


@nb.njit(cache=True, nogil=True)
def mode_shares(A, s, mass, groups, rel):
    """Kinetic-energy shares (wheelsets, frames) and the frames' relative energy in the mode of ``s``.

    The displacement shape φ (q-part of the eigenvector) is the null vector of the
    17 × 17 :func:`dynamic_matrix`, found by two steps of inverse iteration with the
    shift ``s (1 + 1e-10)`` (shifted so the factorised matrix is not exactly singular), one
    :func:`robusthunt.model.linalg.lu_factor` for both (the linear algebra written out: no allocation-heavy
    ``np.linalg.solve`` per step, about 4x faster per call).
    Group 0 is the wheelsets, group 1 the frames (:data:`robusthunt.model.car.GROUPS`).

    Parameters
    ----------
    A : np.ndarray, shape (nstate, nstate)
        State matrix, 1/s.
    s : complex
        Eigenvalue of A whose mode is wanted, 1/s.
    mass : np.ndarray, shape (ndof,)
        Mass matrix diagonal, kg or kg m².
    groups : np.ndarray of int, shape (ndof,)
        Group of each coordinate (0 wheelset, 1 frame, 2 carbody).
    rel : np.ndarray, shape (ndof, ndof)
        The rigid-bogie map R (:func:`robusthunt.model.modes.rigid_bogie_map`): ``R φ`` is each
        frame's motion relative to the line through its two wheelsets.

    Returns
    -------
    wheelset : float
        Kinetic-energy share of the wheelsets (0–1).
    frame : float
        Kinetic-energy share of the frames (0–1).
    frame_relative : float
        ``Σ m |R φ|² / Σ m |φ|²`` (:func:`robusthunt.model.modes.frame_relative`, may exceed 1).
    """
    ndof = mass.shape[0]
    T = dynamic_matrix(A, s * (1.0 + 1e-10) + 1e-12, ndof)
    piv = linalg.lu_factor(T)              # one factorisation for both steps
    x = np.ones((ndof, 1), dtype=np.complex128)
    for _ in range(2):
        linalg.lu_solve(T, piv, x)
        x /= np.sqrt(np.sum(np.abs(x) ** 2))
    ew = 0.0
    ef = 0.0
    et = 0.0
    for i in range(ndof):
        e = mass[i] * (x[i, 0].real ** 2 + x[i, 0].imag ** 2)
        et += e
        if groups[i] == 0:
            ew += e
        elif groups[i] == 1:
            ef += e
    er = 0.0
    for r in range(ndof):
        acc = 0.0 + 0.0j
        for c in range(ndof):
            if rel[r, c] != 0.0:
                acc += rel[r, c] * x[c, 0]
        er += mass[r] * (acc.real ** 2 + acc.imag ** 2)
    if et > 0:
        return ew / et, ef / et, er / et
    return 0.0, 0.0, 0.0


@nb.njit(cache=True, nogil=True)
def wheelset_share(A, s, mass, groups):
    """Kinetic-energy share of the wheelsets (group 0) in the mode of eigenvalue ``s``.

    Parameters
    ----------
    A : np.ndarray, shape (nstate, nstate)
        State matrix, 1/s.
    s : complex
        Eigenvalue of A whose mode is wanted, 1/s.
    mass : np.ndarray, shape (ndof,)
        Mass matrix diagonal, kg or kg m².
    groups : np.ndarray of int, shape (ndof,)
        Group of each coordinate (0 wheelset).

    Returns
    -------
    float
        Kinetic-energy share of the wheelsets (0–1).
    """
    return mode_shares(A, s, mass, groups, np.zeros((mass.shape[0], mass.shape[0])))[0]


@nb.njit(cache=True, nogil=True)
def hunting_pick_from_matrix(A, mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel,
                             solver=eigen.DEFAULT_CODE):
    """(ζ, frequency [Hz], wheelset share, frame share) of the hunting mode of A; NaNs if none.

    Candidates in the band are taken by decreasing ζ; the first whose wheelset share is
    >= ``min_share``, whose frame share is <= ``max_frame`` and whose frames' relative energy is
    <= ``max_frel`` is the hunting mode
    (:func:`robusthunt.model.modes.select_hunting` is the reference).

    Parameters
    ----------
    A : np.ndarray, shape (nstate, nstate)
        State matrix, 1/s.
    mass : np.ndarray, shape (ndof,)
        Mass matrix diagonal, kg or kg m².
    groups : np.ndarray of int, shape (ndof,)
        Group of each coordinate (0 wheelset, 1 frame, 2 carbody).
    rel : np.ndarray, shape (ndof, ndof)
        The rigid-bogie map (:func:`mode_shares`).
    f_min, f_max : float
        Frequency band of the hunting rule, Hz.
    min_share : float
        Minimum wheelset kinetic-energy share.
    max_frame : float
        Maximum frame kinetic-energy share.
    max_frel : float
        Maximum energy of the frames' motion relative to rigid bogies over the mode's (``inf``: none).
    solver : int, optional
        Solver code (:func:`robusthunt.model.eigen.solver_code`); default ``eigen.DEFAULT_CODE``.

    Returns
    -------
    tuple of float
        ``(ζ, f [Hz], wheelset share, frame share)`` of the hunting mode; all NaN if none.
    """
    s = solve_eigvals(A, solver)
    n = s.shape[0]
    z = np.empty(n)
    two_pi = 2.0 * np.pi
    for i in range(n):
        f = s[i].imag / two_pi
        if s[i].imag > 0.0 and f >= f_min and f <= f_max:
            z[i] = s[i].real / abs(s[i])
        else:
            z[i] = -np.inf
    order = np.argsort(-z)
    for k in range(n):
        i = order[k]
        if z[i] == -np.inf:
            break
        ws, fs, fr = mode_shares(A, s[i], mass, groups, rel)
        if ws >= min_share and fs <= max_frame and fr <= max_frel:
            return z[i], s[i].imag / two_pi, ws, fs
    return np.nan, np.nan, np.nan, np.nan


@nb.njit(cache=True, nogil=True)
def hunting_from_matrix(A, mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel, solver=eigen.DEFAULT_CODE):
    """(ζ, frequency [Hz]) of the hunting mode of A by the rule; (NaN, NaN) if none.

    Parameters
    ----------
    A : np.ndarray, shape (nstate, nstate)
        State matrix, 1/s.
    mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel : see hunting_pick_from_matrix
        The masses and groups of the coordinates, the rigid-bogie map and the hunting rule.
    solver : int, optional
        Solver code; default ``eigen.DEFAULT_CODE`` (:data:`robusthunt.model.eigen.DEFAULT_SOLVER`).

    Returns
    -------
    tuple of float
        ``(ζ, f [Hz])`` of the hunting mode; ``(NaN, NaN)`` if none.
    """
    z, f, _, _ = hunting_pick_from_matrix(A, mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel, solver)
    return z, f


@nb.njit(cache=True, nogil=True)
def hunting_rules_from_matrix(A, mass, groups, rel, rules, solver=eigen.DEFAULT_CODE):
    """ζ of the hunting mode of A under each of several rules → (r,); NaN where none.

    ``rules`` is (r, 5): rows (f_min [Hz], f_max [Hz], min_share, max_frame, max_frel).  One eigen-solve
    serves every rule; a candidate's wheelset share is computed once, when first
    needed.  For one rule the result equals :func:`hunting_from_matrix` bit for bit
    (same ζ arithmetic, same candidate order).

    Parameters
    ----------
    A : np.ndarray, shape (nstate, nstate)
        State matrix, 1/s.
    mass, groups, rel : see hunting_pick_from_matrix
        Mass matrix diagonal [kg, kg m²], group of each coordinate and the rigid-bogie map.
    rules : np.ndarray, shape (r, 5)
        Rows ``(f_min [Hz], f_max [Hz], min_share, max_frame, max_frel)``.
    solver : int, optional
        Solver code; default ``eigen.DEFAULT_CODE`` (:data:`robusthunt.model.eigen.DEFAULT_SOLVER`).

    Returns
    -------
    np.ndarray, shape (r,)
        Hunting ζ under each rule; NaN where none.
    """
    s = solve_eigvals(A, solver)
    n = s.shape[0]
    r = rules.shape[0]
    f_lo = rules[0, 0]
    f_hi = rules[0, 1]
    for j in range(1, r):
        f_lo = min(f_lo, rules[j, 0])
        f_hi = max(f_hi, rules[j, 1])
    z = np.empty(n)
    f = np.empty(n)
    two_pi = 2.0 * np.pi
    for i in range(n):
        f[i] = s[i].imag / two_pi
        if s[i].imag > 0.0 and f[i] >= f_lo and f[i] <= f_hi:
            z[i] = s[i].real / abs(s[i])
        else:
            z[i] = -np.inf
    order = np.argsort(-z)
    share = np.full(n, -1.0)
    frame = np.full(n, -1.0)
    frel = np.full(n, -1.0)
    out = np.full(r, np.nan)
    for j in range(r):
        for k in range(n):
            i = order[k]
            if z[i] == -np.inf:
                break
            if f[i] < rules[j, 0] or f[i] > rules[j, 1]:
                continue
            if share[i] < 0.0:
                share[i], frame[i], frel[i] = mode_shares(A, s[i], mass, groups, rel)
            if share[i] >= rules[j, 2] and frame[i] <= rules[j, 3] and frel[i] <= rules[j, 4]:
                out[j] = z[i]
                break
    return out


@nb.njit(cache=True, nogil=True)
def max_zeta_from_matrix(A, solver=eigen.DEFAULT_CODE):
    """Largest ζ = ``Re(s)/|s|`` over all eigenvalues of A (any mode).

    Parameters
    ----------
    A : np.ndarray, shape (n, n)
        State matrix, 1/s.
    solver : int, optional
        Solver code; default ``eigen.DEFAULT_CODE`` (:data:`robusthunt.model.eigen.DEFAULT_SOLVER`).

    Returns
    -------
    float
        The largest ζ over all eigenvalues (0 for a zero eigenvalue).
    """
    s = solve_eigvals(A, solver)
    best = -np.inf
    for i in range(s.shape[0]):
        a = abs(s[i])
        z = s[i].real / a if a > 0 else 0.0
        if z > best:
            best = z
    return best


@nb.njit(cache=True, nogil=True)
def theta_of(d):
    """θ = (1, kpx, kpy, kncsx, kncsy, kncsx/csx, kncsy/csy) of one SI design (6,).

    Parameters
    ----------
    d : np.ndarray, shape (6,)
        Design in SI (N/m, N s/m), columns of :data:`robusthunt.model.units.DESIGN_COLUMNS`.

    Returns
    -------
    np.ndarray, shape (7,)
        θ, as :func:`robusthunt.model.statespace.design_coefficients`.
    """
    t = np.empty(7)
    t[0] = 1.0
    t[1] = d[0]
    t[2] = d[1]
    t[3] = d[4]
    t[4] = d[5]
    t[5] = d[4] / d[2]
    t[6] = d[5] / d[3]
    return t
