"""Trial, not kept: lock-step HQR, the solver of robusthunt.model.eigen on LANES matrices at once (issue 23).

The matrices are stored side by side with the matrix as the innermost, contiguous axis
(``H[row, column, lane]``), so that every update of balancing, the Hessenberg reduction and
a QR sweep is one vector operation across the lanes.  Each lane keeps its own control: its
own scale factors, reflectors, deflation points, shifts and iteration counts (the functions of
:mod:`robusthunt.model.eigen_source`, called on the lane's strided view); a lane whose step
is shorter, or that has no step at all, is masked (its coefficients are 0, so its entries
stay as they are).  Each lane therefore gets the scalar solver's arithmetic, entry by entry
(but for the sign of a zero where a 2-reflector is applied as a 3-reflector with a zero third
component).

``python benchmarks/lockstep_trial.py`` times it against the scalar solver and LAPACK (thread CPU
time, interleaved, one process) and checks it against LAPACK.  Measured 2026-12-20 (load 5-8):
265 µs per matrix against 165 µs for the scalar HQR and 218 µs for LAPACK (200 matrices, 8
lanes), and its numba compilation took 6 minutes: slower, so the package keeps the scalar
solver (benchmarks/eigen_results.md says why).
"""
from __future__ import annotations

import math

import numba as nb
import numpy as np

from robusthunt.model import eigen

#: matrices solved together (8 doubles: one AVX-512 register per entry)
LANES = 8

_scale_factor = eigen.CPU["_scale_factor"]
_clear_below = eigen.CPU["_clear_below"]
_deflation_point = eigen.CPU["_deflation_point"]
_shifts = eigen.CPU["_shifts"]
_bulge_start = eigen.CPU["_bulge_start"]
_reflector = eigen.CPU["_reflector"]
_store = eigen.CPU["_store"]
_OPTS = dict(cache=True, nogil=True, fastmath=eigen.FASTMATH)


@nb.njit(inline="always", **_OPTS)
def _balance(H, n, scale, live):
    """:func:`robusthunt.model.eigen_source.balance` on every live lane of H (n+1, n+1, LANES)."""
    L = LANES
    scale[:, :] = 1.0
    c = np.empty(L)
    r = np.empty(L)
    ca = np.empty(L)
    ra = np.empty(L)
    f = np.empty(L)
    g = np.empty(L)
    noconv = True
    while noconv:
        noconv = False
        for i in range(n):
            c[:] = 0.0
            r[:] = 0.0
            ca[:] = 0.0
            ra[:] = 0.0
            for j in range(n):
                for b in range(L):
                    x = H[j, i, b]
                    c[b] += x * x
                    ca[b] = max(ca[b], abs(x))
                    y = H[i, j, b]
                    r[b] += y * y
                    ra[b] = max(ra[b], abs(y))
            changed = False
            for b in range(L):
                fb = _scale_factor(c[b], r[b], ca[b], ra[b], scale[i, b]) if live[b] else 1.0
                if fb < 0.0:
                    live[b] = False
                    fb = 1.0
                f[b] = fb
                g[b] = 1.0
                if fb != 1.0:
                    g[b] = 1.0 / fb
                    scale[i, b] *= fb
                    changed = True
            if changed:
                noconv = True
                for j in range(n):
                    for b in range(L):
                        H[i, j, b] *= g[b]
                        H[j, i, b] *= f[b]


@nb.njit(inline="always", **_OPTS)
def _hessenberg(H, n, v, w):
    """:func:`robusthunt.model.eigen_source.hessenberg` on every lane of H (n+1, n+1, LANES)."""
    L = LANES
    tau = np.empty(L)
    sc = np.empty(L)
    d = np.empty(L)
    t = np.empty(L)
    for k in range(n - 2):
        d[:] = 0.0
        for r in range(k + 2, n):
            for b in range(L):
                d[b] += H[r, k, b] * H[r, k, b]
        for b in range(L):
            if d[b] == 0.0:
                tau[b] = 0.0
                sc[b] = 0.0
            else:
                alpha = H[k + 1, k, b]
                beta = -math.copysign(math.hypot(alpha, math.sqrt(d[b])), alpha)
                tau[b] = (beta - alpha) / beta
                sc[b] = 1.0 / (alpha - beta)
                H[k + 1, k, b] = beta
            v[k + 1, b] = 1.0
        for r in range(k + 2, n):
            for b in range(L):
                v[r, b] = H[r, k, b] * sc[b]
                if tau[b] != 0.0:
                    H[r, k, b] = 0.0
        for r in range(n):
            d[:] = 0.0
            for c in range(k + 1, n):
                for b in range(L):
                    d[b] += H[r, c, b] * v[c, b]
            for b in range(L):
                d[b] *= tau[b]
            for c in range(k + 1, n):
                for b in range(L):
                    H[r, c, b] -= d[b] * v[c, b]
        for c in range(k + 1, n):
            for b in range(L):
                w[c, b] = 0.0
        for r in range(k + 1, n):
            for c in range(k + 1, n):
                for b in range(L):
                    w[c, b] += v[r, b] * H[r, c, b]
        for r in range(k + 1, n):
            for b in range(L):
                t[b] = tau[b] * v[r, b]
            for c in range(k + 1, n):
                for b in range(L):
                    H[r, c, b] -= t[b] * w[c, b]


@nb.njit(inline="always", **_OPTS)
def _sweep(H, on, lo, hi, mb, vs, co, ends):
    """One QR sweep on each lane with ``on``: lane b chases its bulge down rows mb[b]..hi[b] of its
    active block lo[b]..hi[b], starting from the vector vs[:, b]; the lanes step together."""
    L = LANES
    kmin = 1 << 30
    kmax = -1
    for b in range(L):
        if on[b]:
            kmin = min(kmin, mb[b])
            kmax = max(kmax, hi[b])
    for k in range(kmin, kmax):
        rmax = -1
        cmin = 1 << 30
        cmax = -1
        for b in range(L):
            m = mb[b]
            i = hi[b]
            co[:, b] = 0.0             # t1, t2, t3, u1, u2: a masked lane's reflector is the identity
            ends[0, b] = -1
            ends[1, b] = 1 << 30
            ends[2, b] = -1
            if not on[b] or k < m or k >= i:
                continue
            three = k < i - 1
            if k > m:
                v0 = H[k, k - 1, b]
                v1 = H[k + 1, k - 1, b]
                v2 = H[k + 2, k - 1, b] if three else 0.0
            else:
                v0 = vs[0, b]
                v1 = vs[1, b]
                v2 = vs[2, b]
            v0, v1, v2, t1 = _reflector(v0, v1, v2)
            if k > m:
                H[k, k - 1, b] = v0
                H[k + 1, k - 1, b] = 0.0
                if three:
                    H[k + 2, k - 1, b] = 0.0
            elif m > lo[b]:
                H[k, k - 1, b] *= 1.0 - t1
            co[0, b] = t1
            co[1, b] = t1 * v1
            co[3, b] = v1
            if three:
                co[2, b] = t1 * v2
                co[4, b] = v2
            ends[0, b] = i
            ends[1, b] = lo[b]
            ends[2, b] = min(k + 3, i)
            rmax = max(rmax, i)
            cmin = min(cmin, lo[b])
            cmax = max(cmax, ends[2, b])
        for j in range(k, rmax + 1):
            for b in range(L):
                sm = H[k, j, b] + co[3, b] * H[k + 1, j, b] + co[4, b] * H[k + 2, j, b]
                on_j = j <= ends[0, b]
                H[k, j, b] -= sm * (co[0, b] if on_j else 0.0)
                H[k + 1, j, b] -= sm * (co[1, b] if on_j else 0.0)
                H[k + 2, j, b] -= sm * (co[2, b] if on_j else 0.0)
        for j in range(cmin, cmax + 1):
            for b in range(L):
                sm = H[j, k, b] + co[3, b] * H[j, k + 1, b] + co[4, b] * H[j, k + 2, b]
                on_j = j >= ends[1, b] and j <= ends[2, b]
                H[j, k, b] -= sm * (co[0, b] if on_j else 0.0)
                H[j, k + 1, b] -= sm * (co[1, b] if on_j else 0.0)
                H[j, k + 2, b] -= sm * (co[2, b] if on_j else 0.0)


@nb.njit(inline="always", **_OPTS)
def _hqr(H, n, wr, wi, ok, live):
    """:func:`robusthunt.model.eigen_source.hqr` on every live lane; ``ok[b]``: lane b converged."""
    L = LANES
    itmax = 30 * max(10, n)
    lo = np.zeros(L, dtype=np.int64)
    hi = np.full(L, n - 1, dtype=np.int64)
    mb = np.zeros(L, dtype=np.int64)
    its = np.zeros(L, dtype=np.int64)
    kdefl = np.zeros(L, dtype=np.int64)
    on = np.zeros(L, dtype=np.bool_)
    vs = np.empty((3, L))
    co = np.empty((5, L))
    ends = np.empty((3, L), dtype=np.int64)
    for b in range(L):
        ok[b] = False
        _clear_below(H[:, :, b], n)
    while True:
        busy = False
        for b in range(L):
            on[b] = False
            Hb = H[:, :, b]
            while live[b]:
                i = hi[b]
                if i < 0:
                    live[b] = False
                    ok[b] = True
                    break
                if its[b] > itmax:
                    live[b] = False
                    break
                its[b] += 1
                l = _deflation_point(Hb, n, lo[b], i)
                lo[b] = l
                if l > 0:
                    Hb[l, l - 1] = 0.0
                if l >= i - 1:
                    _store(Hb, l, i, wr[b], wi[b])
                    kdefl[b] = 0
                    its[b] = 0
                    hi[b] = l - 1
                    lo[b] = 0
                    continue
                kdefl[b] += 1
                rt1r, rt1i, rt2r, rt2i = _shifts(Hb, l, i, kdefl[b])
                mb[b], vs[0, b], vs[1, b], vs[2, b] = _bulge_start(Hb, l, i, rt1r, rt1i, rt2r, rt2i)
                on[b] = True
                busy = True
                break
        if not busy:
            return
        _sweep(H, on, lo, hi, mb, vs, co, ends)


@nb.njit(inline="always", **_OPTS)
def _solve(As, n, out, ok):
    L = LANES
    H = np.zeros((n + 1, n + 1, L))     # a row and a column of padding: what a masked 3-reflector reads
    m = As.shape[0]
    live = np.empty(L, dtype=np.bool_)
    for b in range(L):
        live[b] = b < m
        if b < m:
            for r in range(n):
                for c in range(n):
                    H[r, c, b] = As[b, r, c]
    v = np.empty((n + 1, L))
    w = np.empty((n + 1, L))
    _balance(H, n, v, live)
    _hessenberg(H, n, v, w)
    wr = np.empty((L, n))
    wi = np.empty((L, n))
    done = np.empty(L, dtype=np.bool_)
    _hqr(H, n, wr, wi, done, live)
    for b in range(m):
        ok[b] = done[b]
        for i in range(n):
            out[b, i] = wr[b, i] + 1j * wi[b, i] if done[b] else np.nan


@nb.njit(**_OPTS)
def eigvals_lockstep(As, out, ok):
    """Eigenvalues of up to :data:`LANES` real matrices at once (lock-step HQR).

    Parameters
    ----------
    As : ndarray, shape (m, n, n), m <= LANES
        Real square matrices (not modified).
    out : ndarray, complex, shape (m, n)
        Out: the eigenvalues of each (NaN where its QR iteration did not converge).
    ok : ndarray of bool, shape (m,)
        Out: whether each converged (the caller falls back to LAPACK where not).
    """
    if As.shape[1] == eigen.FIXED_N:
        _solve(As, eigen.FIXED_N, out, ok)
    else:
        _solve(As, As.shape[1], out, ok)


def main() -> int:
    """Time the lock-step solver against the scalar HQR and LAPACK; 0 when it agrees with LAPACK."""
    import os
    import time

    from robusthunt.analysis.indices import evaluator
    from robusthunt.model import kernels
    from robusthunt.search import searchsetup

    nb.set_num_threads(1)
    ev = evaluator()
    basis = ev.basis(350, 0.17)
    As = np.array([kernels.assemble(basis, t) for t in ev._theta(searchsetup.sample(200, 2023))])

    @nb.njit
    def scalar(As, out):
        for k in range(As.shape[0]):
            out[k] = eigen.eigvals_hqr(As[k])[0]

    @nb.njit
    def lock(As, out, ok):
        for g in range(0, As.shape[0], LANES):
            e = min(g + LANES, As.shape[0])
            eigvals_lockstep(As[g:e], out[g:e], ok[g:e])

    @nb.njit
    def lapack(As, out):
        for k in range(As.shape[0]):
            out[k] = kernels.eigvals(As[k])

    o1, o2, o3 = (np.empty((len(As), As.shape[1]), complex) for _ in range(3))
    ok = np.zeros(len(As), np.bool_)
    scalar(As, o1)
    lock(As, o2, ok)
    lapack(As, o3)
    err = max(np.max(np.abs(np.sort_complex(a) - np.sort_complex(r)) / np.abs(np.sort_complex(r)))
              for a, r in zip(o2, o3))
    print(f"lock-step: converged {int(ok.sum())}/{len(As)}, sorted relative error vs LAPACK {err:.1e}")
    fns = {"LAPACK": lambda: lapack(As, o3), "scalar HQR": lambda: scalar(As, o1),
           "lock-step HQR": lambda: lock(As, o2, ok)}
    res = {k: [] for k in fns}
    for _ in range(int(os.environ.get("REPS", "11"))):
        for k, f in fns.items():
            t = time.thread_time()
            f()
            res[k].append(time.thread_time() - t)
    for k, v in res.items():
        print(f"{k:14s}: median {1e6 * np.median(v) / len(As):7.1f} µs, min {1e6 * np.min(v) / len(As):7.1f} µs CPU")
    return 0 if ok.all() and err <= 1e-10 else 1


if __name__ == "__main__":
    raise SystemExit(main())
