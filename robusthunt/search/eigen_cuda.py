"""GPU variant of :mod:`robusthunt.model.eigen` with numba.cuda: one matrix per thread (issue 16).

The same algorithm (balance → Householder Hessenberg → Francis double-shift QR, eigenvalues
only) from the same source, :mod:`robusthunt.model.eigen_source`, compiled as CUDA device
functions; the scratch vectors are slices of arrays passed in (no allocation on the device).
:func:`eigvals_batch` solves a batch (m, n, n) → complex (m, n) and a convergence flag per
matrix; a matrix that did not converge is solved again on the host by LAPACK
(:func:`robusthunt.model.kernels.eigvals`).

The project never needs a GPU: without one this module is exercised through numba's CUDA
simulator (``NUMBA_ENABLE_CUDASIM=1``, see ``tests/test_eigen.py``), and
``benchmarks/bench_gpu.py`` (``make bench-gpu``) times it where a GPU is present.  Importing
it needs numba's CUDA target (built into numba 0.68; newer numba: the ``numba-cuda`` package).
"""
from __future__ import annotations

import numpy as np
from numba import cuda

from ..model import eigen_source

_device = eigen_source.build(cuda.jit(device=True))
_balance = _device["balance"]
_hessenberg = _device["hessenberg"]
_hqr = _device["hqr"]


@cuda.jit
def _kernel(work, scratch, wr, wi, ok):
    t = cuda.grid(1)
    if t >= work.shape[0]:
        return
    H = work[t]
    n = H.shape[0]
    _balance(H, n, scratch[t, 0])
    _hessenberg(H, n, scratch[t, 0], scratch[t, 1])
    ok[t] = _hqr(H, n, wr[t], wi[t])


def eigvals_batch(As: np.ndarray, threads_per_block: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues of each matrix of a batch on the GPU (or the CUDA simulator).

    Parameters
    ----------
    As : ndarray, shape (m, n, n)
        Real square matrices (copied to the device; not modified).
    threads_per_block : int
        CUDA block size.

    Returns
    -------
    s : ndarray, complex, shape (m, n)
        Eigenvalues; rows where the QR iteration did not converge are LAPACK's.
    ok : ndarray of bool, shape (m,)
        Whether the GPU's QR iteration converged for each matrix.
    """
    from ..model import kernels

    As = np.ascontiguousarray(As, dtype=np.float64)
    m, n, _ = As.shape
    work = cuda.to_device(As)
    scratch = cuda.device_array((m, 2, n))
    wr = cuda.device_array((m, n))
    wi = cuda.device_array((m, n))
    ok = cuda.device_array(m, dtype=np.bool_)
    blocks = (m + threads_per_block - 1) // threads_per_block
    _kernel[blocks, threads_per_block](work, scratch, wr, wi, ok)
    s = wr.copy_to_host() + 1j * wi.copy_to_host()
    good = ok.copy_to_host()
    for k in np.flatnonzero(~good):
        s[k] = kernels.eigvals(As[k])
    return s, good


def self_check(m: int = 3) -> int:
    """Solve m state matrices (random designs, ζ_norm condition) and compare with scipy.

    Returns 0 when every eigenvalue agrees to 1e-10 relative (printed), 1 otherwise.

    Parameters
    ----------
    m : int, default 3
        Number of state matrices.

    Returns
    -------
    int
        Exit status: 0 when all agree, 1 otherwise.
    """
    from ..analysis import eigen_check
    from ..analysis.indices import evaluator
    from ..model import eigen, kernels
    from . import searchsetup

    ev = evaluator()
    cond = ev.thresholds["zeta_norm"]
    basis = ev.basis(cond.speed_kmh, cond.conicity)
    As = np.array([kernels.assemble(basis, t) for t in ev._theta(searchsetup.sample(m, 7))])
    s, ok = eigvals_batch(As)
    err = max(eigen_check.rel_error(s[k], eigen.eigvals_reference(As[k])) for k in range(m))
    print(f"eigen_cuda: {m} matrices, converged {int(ok.sum())}, max relative error vs scipy {err:.2e}")
    return 0 if ok.all() and err <= 1e-10 else 1
