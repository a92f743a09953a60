"""Linear Kalker wheel–rail forces for speed v and equivalent conicity λ (Section 2.1).

For a wheelset with lateral displacement y and yaw ψ running at speed v on straight
track, with f11 (longitudinal) and f22 (lateral) creep coefficients per wheel, contact
semi-distance l0, rolling radius r0 and equivalent conicity λ (Wickens' linear model
with spin creep and gravitational stiffness left out, as the paper gives no spin
coefficients, contact-angle parameter or profile curvatures):

    F_y = -2 f22 (ẏ / v - ψ)
    M_z = -2 f11 l0 (l0 ψ̇ / v + λ y / r0)

Written as M q̈ + C q̇ + K q = 0 the terms are

    C[y, y] += 2 f22 / v        C[ψ, ψ] += 2 f11 l0² / v
    K[y, ψ] += -2 f22           K[ψ, y] += 2 f11 l0 λ / r0

K is not symmetric: these are the circulatory terms that make hunting possible.
Units: f [N], l0, r0 [m], v [m/s]; C in N s/m (N m s/rad), K in N/m (N/rad, N m/m).
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def wheelset_creep(f11: float, f22: float, l0: float, r0: float, speed: float, conicity: float
                   ) -> tuple[np.ndarray, np.ndarray]:
    """(K, C) 2×2 creep matrices of one wheelset in coordinates (y, ψ); speed in m/s.

    Parameters
    ----------
    f11 : float
        Longitudinal creep coefficient per wheel, N.
    f22 : float
        Lateral creep coefficient per wheel, N.
    l0 : float
        Lateral semi-distance of the contact points, m.
    r0 : float
        Rolling radius, m.
    speed : float
        Running speed v, m/s (must be positive).
    conicity : float
        Equivalent conicity λ, dimensionless.

    Returns
    -------
    K : np.ndarray
        Creep stiffness, shape (2, 2), in (y, ψ): ``K[y, ψ] = -2 f22`` [N/rad], ``K[ψ, y] = 2 f11 l0 λ /
        r0`` [N m/m]; not symmetric (module docstring).
    C : np.ndarray
        Creep damping, shape (2, 2), diagonal: ``2 f22 / v`` [N s/m] and ``2 f11 l0² / v`` [N m s/rad].
    """
    if not speed > 0:
        raise ValueError(f"speed must be positive, got {speed} m/s")
    k = np.array([[0.0, -2.0 * f22], [2.0 * f11 * l0 * conicity / r0, 0.0]])
    c = np.array([[2.0 * f22 / speed, 0.0], [0.0, 2.0 * f11 * l0 ** 2 / speed]])
    return k, c


def creep_matrices(ndof: int, wheelsets: Sequence[tuple[int, int]], f11: float, f22: float,
                   l0: float, r0: float, speed: float, conicity: float) -> tuple[np.ndarray, np.ndarray]:
    """(K, C) creep matrices of all wheelsets, scattered into an ndof system.

    Parameters
    ----------
    ndof : int
        Number of body coordinates of the system.
    wheelsets : Sequence[tuple[int, int]]
        ``(y_index, psi_index)`` of each wheelset in the coordinates.
    f11 : float
        Longitudinal creep coefficient per wheel, N.
    f22 : float
        Lateral creep coefficient per wheel, N.
    l0 : float
        Lateral semi-distance of the contact points, m.
    r0 : float
        Rolling radius, m.
    speed : float
        Running speed v, m/s.
    conicity : float
        Equivalent conicity λ, dimensionless.

    Returns
    -------
    K : np.ndarray
        Creep stiffness of all wheelsets, shape (ndof, ndof), SI.
    C : np.ndarray
        Creep damping of all wheelsets, shape (ndof, ndof), SI.
    """
    kw, cw = wheelset_creep(f11, f22, l0, r0, speed, conicity)
    K = np.zeros((ndof, ndof))
    C = np.zeros((ndof, ndof))
    for iy, ipsi in wheelsets:
        ii = np.array([iy, ipsi])
        K[np.ix_(ii, ii)] += kw
        C[np.ix_(ii, ii)] += cw
    return K, C
