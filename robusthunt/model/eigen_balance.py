"""Balancing of the HQR eigenvalue algorithm (``dgebal`` 'S'), part of its one source.

:mod:`robusthunt.model.eigen_source` imports these functions and constants and compiles them
with the rest of the algorithm (:func:`robusthunt.model.eigen_source.build`): plain Python over
arrays and indices, nothing allocated, so they are CUDA device functions as well as numba CPU
functions.
"""
from __future__ import annotations

import math

import numpy as np

ULP = float(np.finfo(np.float64).eps)        # LAPACK dlamch('P'), 2**-52
SAFMIN = float(np.finfo(np.float64).tiny)    # dlamch('S')
SFMIN1 = SAFMIN / ULP                        # dgebal's limits on the scale factors
SFMAX1 = 1.0 / SFMIN1
SFMIN2 = SFMIN1 * 2.0
SFMAX2 = 1.0 / SFMIN2


def _scale_factor(c, r, ca, ra, si):
    """The power of 2 by which ``dgebal`` scales index i, from its column and row norms."""
    c = math.sqrt(c)
    r = math.sqrt(r)
    if c + r != c + r:       # NaN
        return -1.0
    if c == 0.0 or r == 0.0:
        return 1.0
    g = r / 2.0
    f = 1.0
    s = c + r
    while c < g and max(f, c, ca) < SFMAX2 and min(r, g, ra) > SFMIN2:
        f *= 2.0
        c *= 2.0
        ca *= 2.0
        r /= 2.0
        g /= 2.0
        ra /= 2.0
    g = c / 2.0
    while g >= r and max(r, ra) < SFMAX2 and min(f, c, g, ca) > SFMIN2:
        f /= 2.0
        c /= 2.0
        g /= 2.0
        ca /= 2.0
        r *= 2.0
        ra *= 2.0
    if c + r >= 0.95 * s:
        return 1.0
    if f < 1.0 and si < 1.0 and f * si <= SFMIN1:
        return 1.0
    if f > 1.0 and si > 1.0 and si >= SFMAX1 / f:
        return 1.0
    return f


def balance(H, n, scale):
    """Balance H in place by a diagonal similarity D⁻¹ H D with D = powers of 2 (``dgebal`` 'S').

    Parameters
    ----------
    H : ndarray, shape (n, n)
        Real square matrix, overwritten.  The eigenvalues do not change (the similarity
        is exact); the row and column 2-norms of each index are brought within a factor 2.
    n : int
        Its order, ``H.shape[0]`` (inlined into the caller: a compile-time constant there
        when the caller passes one, which lets the compiler unroll and vectorise).
    scale : ndarray, shape (n,)
        Scratch, out: the scale factors (powers of 2) of D.
    """
    for i in range(n):
        scale[i] = 1.0
    noconv = True
    while noconv:
        noconv = False
        for i in range(n):
            c = 0.0
            r = 0.0
            ca = 0.0
            ra = 0.0
            for j in range(n):
                x = H[j, i]
                c += x * x
                ca = max(ca, abs(x))
                y = H[i, j]
                r += y * y
                ra = max(ra, abs(y))
            f = _scale_factor(c, r, ca, ra, scale[i])
            if f < 0.0:              # NaN: stop (dgebal returns an error); the QR then fails
                return
            if f == 1.0:
                continue
            g = 1.0 / f
            scale[i] *= f
            noconv = True
            for j in range(n):
                H[i, j] *= g
                H[j, i] *= f
