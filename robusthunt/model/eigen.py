"""Eigenvalues of a small real matrix in numba: Hessenberg reduction + Francis double-shift QR.

The alternative to LAPACK ``dgeev`` (:func:`robusthunt.model.kernels.eigvals`) of issue 16, for the
42 × 42 state matrices of :mod:`robusthunt.model.statespace`, eigenvalues only.  Three steps, the
classic algorithm of EISPACK ``balanc``/``orthes``/``hqr`` as LAPACK refines it in ``dgebal``,
``dgehd2`` and ``dlahqr`` (Golub & Van Loan, *Matrix Computations*, 4th ed., §7.4–7.5):

1. optional balancing (``balance``): a diagonal similarity by powers of 2 (exact in
   floating point) that makes row and column norms alike (Parlett & Reinsch 1969);
2. Householder reduction to upper Hessenberg form (``hessenberg``), no Q formed;
3. the implicit double-shift (Francis) QR iteration on the active block with deflation
   at negligible subdiagonals (``hqr``), the 2 × 2 blocks split by ``lanv2``.

The algorithm is written once, in :mod:`robusthunt.model.eigen_source`; this module compiles it
for the CPU with ``numba.njit`` (:mod:`robusthunt.search.eigen_cuda` for CUDA).  Every loop is
written out (no BLAS call), a row-major array is walked along its rows, and the order n is fixed
at compile time for n = :data:`FIXED_N` (any other n runs the same code with n at run time).
:func:`eigvals_hqr` returns the eigenvalues and a flag; where the QR iteration does not converge
(``30 · max(10, n)`` iterations, as ``dlahqr``) the caller falls back to LAPACK
(:func:`robusthunt.model.kernels.solve_eigvals`).  :func:`eigvals_reference` is the plain scipy
path the tests compare against.

Solvers are named in the Python API (:data:`SOLVERS`) and passed into the numba kernels as
an integer code (:func:`solver_code`).
"""
from __future__ import annotations

import numba as nb
import numpy as np
import scipy.linalg

from . import eigen_source

#: solver names accepted by the Python API, in the order of their integer codes
SOLVERS: tuple[str, ...] = ("lapack", "hqr")
LAPACK = 0
HQR = 1
#: the solver every kernel, evaluator, search and command line uses unless told otherwise: the one
#: place to change it.  HQR: its paper-size search equals the LAPACK search in every verdict, stage
#: and count, every index within 1e-11 (``python -m robusthunt.cli.shipped agree``, recorded in
#: data/measurements.toml); LAPACK stays the reference, selectable as ``solver="lapack"``.  Every
#: cached artefact computed with the default solver keys it (:mod:`robusthunt.key`).
DEFAULT_SOLVER = "hqr"
DEFAULT_CODE = SOLVERS.index(DEFAULT_SOLVER)
#: the matrix size the kernel is specialised for at compile time (the state size 2·17 + 8 of
#: :mod:`robusthunt.model.statespace` for the default vehicle); any other size takes the general path
FIXED_N = 42

# Floating-point contraction (a·b + c as one fused multiply-add) is allowed, nothing else of
# fastmath: no reassociation, NaN and inf kept.  Measured (interleaved, CPU time of the thread)
# about 1.15x faster than strict IEEE with the same accuracy against LAPACK; every matrix still
# gets the same arithmetic whatever the thread count.
FASTMATH = {"contract"}


def solver_code(solver: str | int) -> int:
    """Integer code of a solver name for the numba kernels.

    Parameters
    ----------
    solver : str or int
        ``"lapack"`` (LAPACK ``dgeev``) or ``"hqr"`` (this module), or a code already.

    Returns
    -------
    int
        :data:`LAPACK` or :data:`HQR`.
    """
    if isinstance(solver, (int, np.integer)) and not isinstance(solver, bool) and 0 <= solver < len(SOLVERS):
        return int(solver)
    if isinstance(solver, str) and solver in SOLVERS:
        return SOLVERS.index(solver)
    raise ValueError(f"solver: must be one of {SOLVERS}, got {solver!r}")


def eigvals_reference(A: np.ndarray) -> np.ndarray:
    """Eigenvalues by ``scipy.linalg.eigvals`` (LAPACK ``dgeev``): the tests' reference.

    Parameters
    ----------
    A : ndarray, shape (n, n)
        Real square matrix (for the state matrices: units 1/s and 1/s²).

    Returns
    -------
    ndarray, complex, shape (n,)
        The eigenvalues, unordered.
    """
    return scipy.linalg.eigvals(np.asarray(A, float), check_finite=False)


def _cpu(f):
    """numba CPU build of one function of :mod:`robusthunt.model.eigen_source`: inlined into its
    caller (so that n is a compile-time constant there), but for the rarely called ``lanv2``."""
    return nb.njit(cache=True, nogil=True, fastmath=FASTMATH, inline="never" if f.__name__ == "lanv2" else "always")(f)


#: the CPU build of every function of :mod:`robusthunt.model.eigen_source`, by name
CPU = eigen_source.build(_cpu)
balance = CPU["balance"]
hessenberg = CPU["hessenberg"]
hqr = CPU["hqr"]

@nb.njit(cache=True, nogil=True, fastmath=FASTMATH)
def _hessenberg_fixed(H, v, w):
    """``hessenberg`` for n = :data:`FIXED_N`, a compile-time constant.

    No reassociation of its sums: a vectorised dot product adds in an order that depends on the
    CPU's vector width, and so would the eigenvalues' last bits.  Measured: the HQR search
    computed on an AVX-512 machine with reassociated dot products did not reproduce bit for bit on
    an AVX2 one (differences of 1e-14 in ζ); without it every x86-64 CPU with FMA computes the
    same bits, and the Hessenberg step is about 2 % of a solve."""
    hessenberg(H, FIXED_N, v, w)


@nb.njit(cache=True, nogil=True, inline="always", fastmath=FASTMATH)
def _solve(A, n, balanced):
    """:func:`eigvals_hqr` for order n (inlined: n may be a compile-time constant)."""
    H = np.empty((n, n))
    for r in range(n):
        for c in range(n):
            H[r, c] = A[r, c]
    v = np.empty(n)
    w = np.empty(n)
    if balanced:
        balance(H, n, v)
    if n == FIXED_N:
        _hessenberg_fixed(H, v, w)
    else:
        hessenberg(H, n, v, w)
    wr = np.empty(n)
    wi = np.empty(n)
    ok = hqr(H, n, wr, wi)
    out = np.empty(n, dtype=np.complex128)
    if not ok:
        out[:] = np.nan
        return out, False
    for i in range(n):
        out[i] = wr[i] + 1j * wi[i]
    return out, True


@nb.njit(cache=True, nogil=True, fastmath=FASTMATH)
def eigvals_hqr(A, balanced=True):
    """Eigenvalues of a real square matrix: [balance →] Hessenberg → Francis QR.

    Parameters
    ----------
    A : ndarray, shape (n, n)
        Real square matrix (not modified).
    balanced : bool
        Balance first (:func:`balance`, as ``dgeev`` does).

    Returns
    -------
    s : ndarray, complex, shape (n,)
        The eigenvalues (NaN where the QR iteration did not converge).
    ok : bool
        False when the QR iteration did not converge (the caller falls back to LAPACK).
    """
    if A.shape[0] == FIXED_N:
        return _solve(A, FIXED_N, balanced)
    return _solve(A, A.shape[0], balanced)
