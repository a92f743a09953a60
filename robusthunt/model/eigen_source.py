"""The HQR eigenvalue algorithm, written once, compiled for the CPU and for CUDA (issue 22, point 5).

Plain Python over arrays and indices: balancing (:func:`balance`, from
:mod:`robusthunt.model.eigen_balance`), Householder reduction to
Hessenberg form (:func:`hessenberg`) and the Francis double-shift QR iteration (:func:`hqr`,
its 2 × 2 blocks split by :func:`lanv2`) — EISPACK ``balanc``/``orthes``/``hqr`` as LAPACK
refines them in ``dgebal``, ``dgehd2``, ``dlahqr`` and ``dlanv2`` (Golub & Van Loan, *Matrix
Computations*, 4th ed., §7.4–7.5).  Nothing here allocates: every scratch vector is an
argument, so the same functions are CUDA device functions as well as numba CPU functions.

:func:`build` compiles them with one decorator: :mod:`robusthunt.model.eigen` with
``numba.njit`` (inlined, the order n a compile-time constant there), and
:mod:`robusthunt.search.eigen_cuda` with ``numba.cuda.jit(device=True)``.  Each build binds
the calls between the functions (:func:`hqr` calls :func:`lanv2`) to the compiled functions of
the same build; the plain functions of this module stay plain Python.
"""
from __future__ import annotations

import math
import types

import numpy as np

from .eigen_balance import SAFMIN, SFMAX1, SFMAX2, SFMIN1, SFMIN2, ULP, _scale_factor, balance  # noqa: F401


def hessenberg(H, n, v, w):
    """Reduce H in place to upper Hessenberg form by Householder similarities (``dgehd2``).

    Parameters
    ----------
    H : ndarray, shape (n, n)
        Real square matrix, overwritten by Qᵀ H Q (Q is not formed; entries below the
        first subdiagonal are set to 0).
    n : int
        Its order, ``H.shape[0]`` (inlined into the caller: a compile-time constant there
        when the caller passes one, which lets the compiler unroll and vectorise).
    v, w : ndarray, shape (n,)
        Scratch (the reflector and the row vector uᵀ H).
    """
    for k in range(n - 2):
        # reflector P = I - tau u uᵀ (u[k+1] = 1) with P H[k+1:, k] = beta e1
        alpha = H[k + 1, k]
        xnorm = 0.0
        for r in range(k + 2, n):
            xnorm += H[r, k] * H[r, k]
        if xnorm == 0.0:
            continue
        xnorm = math.sqrt(xnorm)
        beta = -math.copysign(math.hypot(alpha, xnorm), alpha)
        tau = (beta - alpha) / beta
        sc = 1.0 / (alpha - beta)
        v[k + 1] = 1.0
        for r in range(k + 2, n):
            v[r] = H[r, k] * sc
        H[k + 1, k] = beta
        for r in range(k + 2, n):
            H[r, k] = 0.0
        # from the right on every row: H[:, k+1:] -= tau (H[:, k+1:] u) uᵀ
        # The dot products add in four interleaved partial sums, combined as (d0 + d1) + (d2 + d3):
        # the order is the code's, so the compiler vectorises them without reassociating and every
        # CPU computes the same bits (measured: the reduction 1.5x faster than one running sum).
        # The element-wise loops index by unsigned integers so that they vectorise (see _sweep).
        k1 = np.uint64(k + 1)
        m = n - k - 1
        m4 = m - m % 4
        for r in range(n):
            d0 = 0.0
            d1 = 0.0
            d2 = 0.0
            d3 = 0.0
            for cc in range(0, m4, 4):
                c = k1 + np.uint64(cc)
                d0 += H[r, c] * v[c]
                c1 = c + np.uint64(1)
                c2 = c + np.uint64(2)
                c3 = c + np.uint64(3)
                d1 += H[r, c1] * v[c1]
                d2 += H[r, c2] * v[c2]
                d3 += H[r, c3] * v[c3]
            for cc in range(m4, m):
                c = k1 + np.uint64(cc)
                d0 += H[r, c] * v[c]
            d = ((d0 + d1) + (d2 + d3)) * tau
            for cc in range(m):
                c = k1 + np.uint64(cc)
                H[r, c] -= d * v[c]
        # from the left on the trailing rows: H[k+1:, k+1:] -= tau u (uᵀ H[k+1:, k+1:])
        for c in range(k + 1, n):
            w[c] = 0.0
        for r in range(k + 1, n):
            vr = v[r]
            for cc in range(m):
                c = k1 + np.uint64(cc)
                w[c] += vr * H[r, c]
        for r in range(k + 1, n):
            t = tau * v[r]
            for cc in range(m):
                c = k1 + np.uint64(cc)
                H[r, c] -= t * w[c]


def lanv2(a, b, c, d):
    """Eigenvalues (rt1r, rt1i, rt2r, rt2i) of the real 2 × 2 block [[a, b], [c, d]] (``dlanv2``).

    The block is brought to standard Schur form by a rotation, so that a complex pair
    comes out as ``a ± i·sqrt(|b|)·sqrt(|c|)`` with equal real parts.

    Parameters
    ----------
    a, b, c, d : float
        The block's entries, row by row.

    Returns
    -------
    tuple of float
        ``(rt1r, rt1i, rt2r, rt2i)``: real and imaginary parts of the two eigenvalues.
    """
    eps = ULP
    if c != 0.0 and b == 0.0:
        a, d = d, a
        b = -c
        c = 0.0
    elif c != 0.0 and not (a - d == 0.0 and math.copysign(1.0, b) != math.copysign(1.0, c)):
        temp = a - d
        p = 0.5 * temp
        bcmax = max(abs(b), abs(c))
        bcmis = min(abs(b), abs(c)) * math.copysign(1.0, b) * math.copysign(1.0, c)
        scale = max(abs(p), bcmax)
        z = (p / scale) * p + (bcmax / scale) * bcmis
        if z >= 4.0 * eps:
            # real eigenvalues
            z = p + math.copysign(math.sqrt(scale) * math.sqrt(z), p)
            a = d + z
            d = d - (bcmax / z) * bcmis
            b = b - c
            c = 0.0
        else:
            # complex or nearly equal real eigenvalues: make the diagonal equal
            sigma = b + c
            tau = math.hypot(sigma, temp)
            cs = math.sqrt(0.5 * (1.0 + abs(sigma) / tau))
            sn = -(p / (tau * cs)) * math.copysign(1.0, sigma)
            aa = a * cs + b * sn
            bb = -a * sn + b * cs
            cc = c * cs + d * sn
            dd = -c * sn + d * cs
            a = aa * cs + cc * sn
            b = bb * cs + dd * sn
            c = -aa * sn + cc * cs
            d = -bb * sn + dd * cs
            temp = 0.5 * (a + d)
            a = d = temp
            if c != 0.0:
                if b != 0.0:
                    if math.copysign(1.0, b) == math.copysign(1.0, c):
                        # real eigenvalues after all
                        sab = math.sqrt(abs(b))
                        sac = math.sqrt(abs(c))
                        p = math.copysign(sab * sac, c)
                        a = temp + p
                        d = temp - p
                        b = b - c
                        c = 0.0
                else:
                    b = -c
                    c = 0.0
    if c == 0.0:
        return a, 0.0, d, 0.0
    im = math.sqrt(abs(b)) * math.sqrt(abs(c))
    return a, im, d, -im


def _clear_below(H, n):
    """Set the entries below the first subdiagonal of H to 0 (what :func:`hessenberg` leaves there
    is not read; :func:`hqr` writes these entries while it chases a bulge)."""
    for j in range(n - 3):
        H[j + 2, j] = 0.0
        H[j + 3, j] = 0.0
    if n >= 3:
        H[n - 1, n - 3] = 0.0


def _deflation_point(H, n, l, i):
    """Lowest k in (l, i] below which H[k, k-1] is negligible (the deflation test of ``dlahqr``), or l."""
    ulp = ULP
    smlnum = SAFMIN * (n / ulp)
    k = i
    while k > l:
        hk = abs(H[k, k - 1])
        if hk <= smlnum:
            break
        tst = abs(H[k - 1, k - 1]) + abs(H[k, k])
        if tst == 0.0:
            if k - 2 >= 0:
                tst += abs(H[k - 1, k - 2])
            if k + 1 <= n - 1:
                tst += abs(H[k + 1, k])
        if hk <= ulp * tst:
            ab = max(hk, abs(H[k - 1, k]))
            ba = min(hk, abs(H[k - 1, k]))
            dk = abs(H[k - 1, k - 1] - H[k, k])
            aa = max(abs(H[k, k]), dk)
            bb = min(abs(H[k, k]), dk)
            s = aa + ab
            if ba * (ab / s) <= max(smlnum, ulp * (bb * (aa / s))):
                break
        k -= 1
    return k


def _shifts(H, l, i, kdefl):
    """The two shifts of the next sweep: the eigenvalues of the trailing 2 × 2 of the active block,
    or every 10th sweep an exceptional shift (``dlahqr``)."""
    # shifts: the eigenvalues of the trailing 2 × 2, or an exceptional shift
    if kdefl % 20 == 0:
        s = abs(H[i, i - 1]) + abs(H[i - 1, i - 2])
        h11 = 0.75 * s + H[i, i]
        h12 = -0.4375 * s
        h21 = s
        h22 = h11
    elif kdefl % 10 == 0:
        s = abs(H[l + 1, l]) + abs(H[l + 2, l + 1])
        h11 = 0.75 * s + H[l, l]
        h12 = -0.4375 * s
        h21 = s
        h22 = h11
    else:
        h11 = H[i - 1, i - 1]
        h21 = H[i, i - 1]
        h12 = H[i - 1, i]
        h22 = H[i, i]
    s = abs(h11) + abs(h12) + abs(h21) + abs(h22)
    if s == 0.0:
        rt1r = rt1i = rt2r = rt2i = 0.0
    else:
        h11, h21, h12, h22 = h11 / s, h21 / s, h12 / s, h22 / s
        tr = (h11 + h22) / 2.0
        det = (h11 - tr) * (h22 - tr) - h12 * h21
        rtdisc = math.sqrt(abs(det))
        if det >= 0.0:
            rt1r = tr * s
            rt2r = rt1r
            rt1i = rtdisc * s
            rt2i = -rt1i
        else:
            rt1r = tr + rtdisc
            rt2r = tr - rtdisc
            if abs(rt1r - h22) <= abs(rt2r - h22):
                rt1r *= s
                rt2r = rt1r
            else:
                rt2r *= s
                rt1r = rt2r
            rt1i = rt2i = 0.0
    return rt1r, rt1i, rt2r, rt2i


def _bulge_start(H, l, i, rt1r, rt1i, rt2r, rt2i):
    """Where the next sweep starts (two consecutive small subdiagonals) and its first column."""
    ulp = ULP
    # look for two consecutive small subdiagonals: start the bulge at m
    m = i - 2
    while True:
        h21s = H[m + 1, m]
        s = abs(H[m, m] - rt2r) + abs(rt2i) + abs(h21s)
        h21s = H[m + 1, m] / s
        v0 = h21s * H[m, m + 1] + (H[m, m] - rt1r) * ((H[m, m] - rt2r) / s) - rt1i * (rt2i / s)
        v1 = h21s * (H[m, m] + H[m + 1, m + 1] - rt1r - rt2r)
        v2 = h21s * H[m + 2, m + 1]
        s = abs(v0) + abs(v1) + abs(v2)
        v0, v1, v2 = v0 / s, v1 / s, v2 / s
        if m == l:
            break
        h00 = abs(H[m, m - 1]) * (abs(v1) + abs(v2))
        h01 = abs(v0) * (abs(H[m - 1, m - 1]) + abs(H[m, m]) + abs(H[m + 1, m + 1]))
        if h00 <= ulp * h01:
            break
        m -= 1
    return m, v0, v1, v2


def _reflector(v0, v1, v2):
    """Householder reflector ``I - t1 u uᵀ``, u = (1, u1, u2), taking (v0, v1, v2) to (beta, 0, 0) (``dlarfg``).

    ``|beta|`` is ``sqrt(v0² + v1² + v2²)`` where the sum of squares is safely in range, else
    ``hypot`` (measured: ``hypot`` on every step cost about 12 % of the whole solve)."""
    xn = v1 * v1 + v2 * v2
    if xn == 0.0:
        return v0, v1, v2, 0.0
    sq = v0 * v0 + xn
    if sq > SFMIN1 and sq < SFMAX1:
        beta = -math.copysign(math.sqrt(sq), v0)
    else:
        beta = -math.copysign(math.hypot(v0, math.sqrt(xn)), v0)
    sc = 1.0 / (v0 - beta)
    return beta, v1 * sc, v2 * sc, (beta - v0) / beta


def _sweep(H, l, i, m, v0, v1, v2):
    """One implicit double-shift QR sweep: chase the bulge down rows m..i of the active block."""
    # the double-shift QR sweep: chase the bulge down rows m..i
    for k in range(m, i):
        three = k < i - 1
        if k > m:
            v0 = H[k, k - 1]
            v1 = H[k + 1, k - 1]
            v2 = H[k + 2, k - 1] if three else 0.0
        v0, v1, v2, t1 = _reflector(v0, v1, v2)
        if k > m:
            H[k, k - 1] = v0
            H[k + 1, k - 1] = 0.0
            if three:
                H[k + 2, k - 1] = 0.0
        elif m > l:
            H[k, k - 1] *= 1.0 - t1
        t2 = t1 * v1
        # The updates index by unsigned integers (``np.uint64``): then numba emits no negative-index
        # wraparound, the addresses are affine in the loop counter and the compiler vectorises the
        # row updates (contiguous in j).  The arithmetic of every element is unchanged: the
        # eigenvalues are bit for bit those of the signed loops (tests/test_eigen.py).
        uk = np.uint64(k)
        if three:
            t3 = t1 * v2
            for jj in range(i + 1 - k):
                j = uk + np.uint64(jj)
                sm = H[uk, j] + v1 * H[uk + 1, j] + v2 * H[uk + 2, j]
                H[uk, j] -= sm * t1
                H[uk + 1, j] -= sm * t2
                H[uk + 2, j] -= sm * t3
            for jj in range(min(k + 3, i) + 1 - l):
                j = np.uint64(l + jj)
                sm = H[j, uk] + v1 * H[j, uk + 1] + v2 * H[j, uk + 2]
                H[j, uk] -= sm * t1
                H[j, uk + 1] -= sm * t2
                H[j, uk + 2] -= sm * t3
        else:
            for jj in range(i + 1 - k):
                j = uk + np.uint64(jj)
                sm = H[uk, j] + v1 * H[uk + 1, j]
                H[uk, j] -= sm * t1
                H[uk + 1, j] -= sm * t2
            for jj in range(i + 1 - l):
                j = np.uint64(l + jj)
                sm = H[j, uk] + v1 * H[j, uk + 1]
                H[j, uk] -= sm * t1
                H[j, uk + 1] -= sm * t2


def _store(H, l, i, wr, wi):
    """Write the eigenvalues of the deflated 1 × 1 or 2 × 2 block l..i into wr, wi."""
    if l == i:
        wr[i] = H[i, i]
        wi[i] = 0.0
    else:
        wr[i - 1], wi[i - 1], wr[i], wi[i] = lanv2(H[i - 1, i - 1], H[i - 1, i], H[i, i - 1], H[i, i])


def hqr(H, n, wr, wi):
    """Eigenvalues of an upper Hessenberg H by the Francis double-shift QR (``dlahqr``).

    Parameters
    ----------
    H : ndarray, shape (n, n)
        Upper Hessenberg, overwritten (only the active blocks are updated: eigenvalues only).
    n : int
        Its order, ``H.shape[0]`` (inlined into the caller: a compile-time constant there
        when the caller passes one, which lets the compiler unroll and vectorise).
    wr, wi : ndarray, shape (n,)
        Out: real and imaginary parts of the eigenvalues.

    Returns
    -------
    bool
        True when every eigenvalue converged within ``30 · max(10, n)`` iterations per
        eigenvalue; False otherwise (then ``wr, wi`` are incomplete).
    """
    itmax = 30 * max(10, n)
    _clear_below(H, n)
    kdefl = 0
    i = n - 1
    while i >= 0:
        l = 0
        converged = False
        for _its in range(itmax + 1):
            l = _deflation_point(H, n, l, i)
            if l > 0:
                H[l, l - 1] = 0.0
            if l >= i - 1:
                converged = True
                break
            kdefl += 1
            rt1r, rt1i, rt2r, rt2i = _shifts(H, l, i, kdefl)
            m, v0, v1, v2 = _bulge_start(H, l, i, rt1r, rt1i, rt2r, rt2i)
            _sweep(H, l, i, m, v0, v1, v2)
        if not converged:
            return False
        _store(H, l, i, wr, wi)
        kdefl = 0
        i = l - 1
    return True


#: the algorithm's functions, each after the functions it calls
FUNCTIONS = (_scale_factor, balance, hessenberg, lanv2, _clear_below, _deflation_point, _shifts, _bulge_start,
             _reflector, _sweep, _store, hqr)


def build(decorate, **names) -> dict:
    """Compile :data:`FUNCTIONS` with ``decorate``; calls between them go to the compiled ones.

    Parameters
    ----------
    decorate : callable
        ``decorate(function) -> compiled``, e.g. ``numba.njit(...)`` or
        ``numba.cuda.jit(device=True)``; it may read ``function.__name__`` to choose options.
    **names
        Globals of this module replaced in the build (a test builds the sweep with signed
        indices by replacing ``np`` with a module whose ``uint64`` is ``np.int64``).

    Returns
    -------
    dict
        ``{name: compiled function}`` for each of :data:`FUNCTIONS`.
    """
    namespace = {**globals(), **names}
    built = {}
    for f in FUNCTIONS:
        g = types.FunctionType(f.__code__, namespace, f.__name__, f.__defaults__, f.__closure__)
        g.__qualname__, g.__doc__, g.__module__ = f.__qualname__, f.__doc__, f.__module__
        namespace[f.__name__] = built[f.__name__] = decorate(g)
    return built
