"""One mode followed over conicity: the tracked-branch reading of std(ζ_λ).

The model's std(ζ_λ) is the spread of an *envelope*: at each conicity the hunting rule
(:class:`robusthunt.model.modes.HuntingRule`) picks the least damped of the modes it admits, and
where two admitted modes cross the pick jumps from one branch to the other.  The paper may as
well mean the spread of *one* mode.  The tracked branch is that reading:

1. **Start.**  At the conicity of ζ_norm (Table 1: 0.17) the rule picks the hunting mode
   (the same pick as ζ_norm's, by ``numpy.linalg.eig`` instead of the kernels' solver).
2. **Continuation.**  From the start the branch is continued to the neighbouring conicity of
   the std(ζ_λ) grid, then to the next, upwards to ``conicity_max`` and downwards to
   ``conicity_min``.  At each step it goes to the oscillatory mode (``Im s > OSCILLATORY_TOL·|s|``,
   any frequency, any energy share: the branch is followed, not re-picked) of least cost ::

       cost = (1 − MAC) + w · |s_next − s_prev| / |s_prev|,

   with MAC the mass-weighted modal assurance criterion of the body displacements φ (the
   first ndof entries of the eigenvectors; M the diagonal mass matrix, so that lateral [m] and
   angular [rad] coordinates weigh by their kinetic energy) ::

       MAC(a, b) = |aᴴ M b|² / ((aᴴ M a)(bᴴ M b)),

   and ``w`` the eigenvalue weight of ``data/readings.toml``.  MAC is 1 for the same shape and
   0 for M-orthogonal shapes, whatever the eigenvectors' scaling and phase; the eigenvalue
   term breaks ties between similar shapes.  The energy shares of two modes of the same shape
   are equal, so MAC also carries the energy-share similarity.
3. **Value.**  ζ = ``Re s / |s|`` of the branch at every grid conicity (the start counts when it is
   a grid point); std(ζ_λ) is their std with the model's ddof.  A design with no hunting mode at
   the start, or a step with no oscillatory mode left, gets NaN (never passes).

ζ_norm itself is not changed by this reading: it is the start's pick.
"""
from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..model import modes, statespace, units

#: a grid conicity within this distance of the start is the start
SAME_CONICITY = 1e-12


def mass_mac(a: np.ndarray, b: np.ndarray, mass: np.ndarray) -> np.ndarray:
    """Mass-weighted MAC of one shape per design against each candidate shape (module docstring).

    Parameters
    ----------
    a : np.ndarray
        Shapes, shape (d, ndof), complex.
    b : np.ndarray
        Candidate shapes, shape (d, ndof, N), complex.
    mass : np.ndarray
        Mass matrix diagonal, shape (ndof,) [kg, kg m²].

    Returns
    -------
    np.ndarray
        MAC in [0, 1], shape (d, N) (0 for a zero shape).
    """
    cross = np.einsum("di,i,dik->dk", a.conj(), mass, b)
    na = np.einsum("di,i,di->d", a.conj(), mass, a).real
    nb = np.einsum("dik,i,dik->dk", b.conj(), mass, b).real
    den = na[:, None] * nb
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(den > 0, np.abs(cross) ** 2 / den, 0.0)


def continue_branch(s0: np.ndarray, phi0: np.ndarray, steps, mass: np.ndarray,
                    eigenvalue_weight: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Follow one eigenpair per design through a sequence of eigen-solutions (step 2 of the module docstring).

    Parameters
    ----------
    s0 : np.ndarray
        Start eigenvalue of each design, shape (d,), 1/s; NaN for no start (the branch is NaN).
    phi0 : np.ndarray
        Start shape (body displacements), shape (d, ndof), complex.
    steps : iterable of (np.ndarray, np.ndarray)
        In path order, each step's eigenvalues (d, N) and body displacements (d, ndof, N) of all
        eigenpairs, in any order.
    mass : np.ndarray
        Mass matrix diagonal, shape (ndof,).
    eigenvalue_weight : float
        ``w`` of the cost (module docstring), >= 0.

    Returns
    -------
    s : np.ndarray
        The branch's eigenvalue at each step, shape (d, K), complex; NaN where lost.
    index : np.ndarray
        Index of the branch's eigenpair in each step's arrays, shape (d, K), int; -1 where lost.
    mac : np.ndarray
        MAC between the branch's shapes of consecutive steps, shape (d, K); NaN where lost.
    """
    s_prev = np.asarray(s0, complex).copy()
    phi_prev = np.asarray(phi0, complex).copy()
    out_s, out_i, out_m = [], [], []
    for s, phi in steps:
        s, phi = np.asarray(s, complex), np.asarray(phi, complex)
        alive = np.isfinite(s_prev)
        osc = np.imag(s) > modes.OSCILLATORY_TOL * np.abs(s)
        m = mass_mac(np.where(alive[:, None], phi_prev, 0), phi, mass)
        with np.errstate(divide="ignore", invalid="ignore"):
            dist = np.abs(s - s_prev[:, None]) / np.abs(s_prev)[:, None]
        cost = np.where(osc & alive[:, None], (1.0 - m) + eigenvalue_weight * dist, np.inf)
        k = np.argmin(cost, axis=1)
        ok = np.isfinite(cost[np.arange(len(k)), k])
        rows = np.arange(len(k))
        s_prev = np.where(ok, s[rows, k], np.nan + 0j)
        phi_prev = np.where(ok[:, None], phi[rows, :, k], 0)
        out_s.append(s_prev.copy())
        out_i.append(np.where(ok, k, -1))
        out_m.append(np.where(ok, m[rows, k], np.nan))
    return np.stack(out_s, axis=1), np.stack(out_i, axis=1), np.stack(out_m, axis=1)


def rule_start(s: np.ndarray, phi: np.ndarray, mass: np.ndarray, groups: np.ndarray,
               rule: modes.HuntingRule, rel: np.ndarray | None = None) -> np.ndarray:
    """Index of the rule's hunting mode of each design (-1 if none) among all its eigenpairs.

    Parameters
    ----------
    s : np.ndarray
        Eigenvalues, shape (d, N), 1/s.
    phi : np.ndarray
        Body displacements, shape (d, ndof, N).
    mass : np.ndarray
        Mass matrix diagonal, shape (ndof,).
    groups : np.ndarray
        Group index of each body coordinate (:func:`robusthunt.model.modes.group_index`).
    rule : robusthunt.model.modes.HuntingRule
        The hunting-mode rule.
    rel : np.ndarray | None, default None
        The rigid-bogie map (:func:`robusthunt.model.modes.rigid_bogie_map`), shape (ndof, ndof);
        needed when the rule tests ``max_frame_relative``.

    Returns
    -------
    np.ndarray
        Shape (d,), int: the pick of :func:`robusthunt.model.modes.select_hunting` among the
        oscillatory eigenpairs, as an index into the design's N eigenpairs; -1 if none.
    """
    out = np.full(len(s), -1, dtype=np.int64)
    for j in range(len(s)):
        osc = np.flatnonzero(np.imag(s[j]) > modes.OSCILLATORY_TOL * np.abs(s[j]))
        frel = None if rel is None else modes.frame_relative(phi[j][:, osc], mass, rel)
        pick = modes.select_hunting(s[j, osc], modes.energy_shares(phi[j][:, osc], mass, groups), rule, frel)
        if pick >= 0:
            out[j] = osc[pick]
    return out


def tracked_zeta(parts: statespace.SystemParts, rule: modes.HuntingRule, designs, speed_kmh: float,
                 conicities, start_conicity: float, eigenvalue_weight: float,
                 basis: Callable[[float, float], np.ndarray] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """ζ of the tracked branch of each design at each conicity (module docstring).

    Parameters
    ----------
    parts : robusthunt.model.statespace.SystemParts
        The vehicle's design-independent parts.
    rule : robusthunt.model.modes.HuntingRule
        The rule that picks the start.
    designs : array_like
        Designs, shape (n, 6), paper units.
    speed_kmh : float
        Running speed of std(ζ_λ), km/h.
    conicities : array_like
        The std(ζ_λ) grid, shape (K,).
    start_conicity : float
        The conicity of the start (ζ_norm's).
    eigenvalue_weight : float
        ``w`` of the continuation's cost.
    basis : callable, optional
        ``basis(speed_kmh, conicity)`` → the affine basis of A (e.g. a cached
        :meth:`robusthunt.analysis.indices.Evaluator.basis`); ``None`` builds it.

    Returns
    -------
    zeta : np.ndarray
        Shape (n, K), ζ of the branch at each grid conicity (NaN where lost or no start).
    mac : np.ndarray
        Shape (n,), the smallest MAC between consecutive steps of the branch (NaN where lost).
    """
    if basis is None:
        def basis(kmh, lam):
            return statespace.affine_basis(parts, float(units.kmh_to_ms(kmh)), float(lam))
    grid = np.asarray(conicities, float)
    theta = statespace.design_coefficients(units.design_to_si(np.atleast_2d(np.asarray(designs, float))))
    n, ndof = len(theta), parts.ndof
    mass, groups = parts.model.mass, modes.group_index(parts.model)

    def solve(lam):
        w, V = np.linalg.eig(np.einsum("dj,jab->dab", theta, basis(speed_kmh, lam)))
        return w, V[:, :ndof, :]

    s_start, phi_start = solve(start_conicity)
    pick = rule_start(s_start, phi_start, mass, groups, rule, modes.rigid_bogie_map(parts.model))
    has = pick >= 0
    rows = np.arange(n)
    s0 = np.where(has, s_start[rows, np.maximum(pick, 0)], np.nan + 0j)
    phi0 = phi_start[rows, :, np.maximum(pick, 0)]
    zeta = np.full((n, len(grid)), np.nan)
    mac_min = np.full(n, np.nan)
    at_start = np.abs(grid - start_conicity) <= SAME_CONICITY
    zeta[:, at_start] = modes.zeta(s0)[:, None]
    up = [k for k in np.argsort(grid) if grid[k] > start_conicity and not at_start[k]]
    down = [k for k in np.argsort(grid)[::-1] if grid[k] < start_conicity and not at_start[k]]
    for path in (up, down):
        if not path:
            continue
        s, _, mac = continue_branch(s0, phi0, (solve(grid[k]) for k in path), mass, eigenvalue_weight)
        zeta[:, path] = modes.zeta(s)
        with np.errstate(invalid="ignore"):
            mac_min = np.fmin(mac_min, np.min(mac, axis=1))
    lost = ~np.all(np.isfinite(zeta), axis=1)
    mac_min[lost] = np.nan
    return zeta, mac_min
