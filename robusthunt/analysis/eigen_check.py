"""Accuracy of the numba eigen-solver against LAPACK over designs and index conditions (issue 16).

For random designs of the Table 2 box (:mod:`robusthunt.analysis.designspace`) and for the same
designs perturbed as ``std_par`` perturbs them, at every (speed, conicity) the four indices
use (read from ``robusthunt/data/paper/thresholds.csv`` and the model's ``index_settings.toml``), this compares

* the eigenvalues of :func:`robusthunt.model.eigen.eigvals_hqr` with ``scipy.linalg.eigvals``
  (:func:`robusthunt.model.eigen.eigvals_reference`), paired by the assignment of least total
  distance; the error of an eigenvalue is ``|s - s_ref| / |s_ref|``;
* the hunting ζ and frequency of the kernels with each solver (``solver`` ``"hqr"`` against
  ``"lapack"``): equal bit for bit, or how far apart, case by case.

``python -m robusthunt.cli.eigen_check --n-designs 10000`` runs the issue's check; the test
suite runs it on a few designs.
"""
from __future__ import annotations

import dataclasses

import numba as nb
import numpy as np
import scipy.optimize
from numba import prange

from ..model import batch_kernels, eigen, kernels, statespace, units
from .designspace import load_design_space
from .indices import evaluator


@dataclasses.dataclass
class CheckResult:
    """Outcome of :func:`check` (errors relative, ζ differences absolute).

    Parameters
    ----------
    n_designs : int
        Designs checked (box and perturbed).
    n_matrices : int
        State matrices solved (designs × conditions).
    conditions : list[tuple[float, float]]
        The ``(speed [km/h], conicity)`` conditions (:func:`conditions`).
    max_rel_error : float
        Largest relative eigenvalue error of the QR solver against the reference.
    worst : tuple[int, float, float]
        ``(design row, speed [km/h], conicity)`` of that largest error.
    n_zeta : int
        Hunting ζ values compared.
    n_zeta_identical : int
        Of them, bit-for-bit identical between LAPACK and the QR solver.
    zeta_differences : list[tuple[int, float, float, float, float]]
        ``(row, speed [km/h], λ, ζ_lapack, ζ_hqr)`` of each differing ζ.
    pick_differences : int
        Cases where the frequency of the picked mode differs by more than 1e-9 relative.
    n_fallback : int
        Matrices where the QR iteration did not converge (LAPACK fallback).
    reference : str, default 'scipy.linalg.eigvals'
        The reference eigenvalue solver's name.
    """

    n_designs: int
    n_matrices: int
    conditions: list[tuple[float, float]]
    max_rel_error: float
    worst: tuple[int, float, float]          # (design row, speed km/h, conicity) of the largest error
    n_zeta: int
    n_zeta_identical: int
    zeta_differences: list[tuple[int, float, float, float, float]]  # (row, km/h, λ, ζ_lapack, ζ_hqr)
    pick_differences: int                    # frequency of the picked mode differs by > 1e-9 relative
    n_fallback: int                          # matrices where the QR did not converge
    reference: str = "scipy.linalg.eigvals"

    @property
    def max_zeta_difference(self) -> float:
        """Largest absolute ζ difference, LAPACK against the QR solver (0 if none)."""
        return max((abs(d[4] - d[3]) for d in self.zeta_differences), default=0.0)


def conditions() -> list[tuple[float, float]]:
    """Every (speed [km/h], conicity) at which an index of Table 1 computes ζ, without repeats.

    Returns
    -------
    list[tuple[float, float]]
        The distinct ``(speed [km/h], conicity)`` pairs, in Table 1 order.
    """
    ev = evaluator()
    th = ev.thresholds
    out = [(th[i].speed_kmh, th[i].conicity) for i in ("zeta_low", "zeta_norm", "std_par")]
    out += [(th["std_lambda"].speed_kmh, float(c)) for c in ev.settings.conicities()]
    return list(dict.fromkeys(out))


def designs(n: int, n_perturbed: int, seed: int) -> np.ndarray:
    """n designs uniform in the Table 2 box, then the first ``n_perturbed`` of them perturbed.

    A perturbed design is a box design times one row of the ``std_par`` factors (drawn at
    random), as ``std_par`` evaluates it: up to 20 % outside the box.  Returns
    (n + n_perturbed, 6) in the paper's units.

    Parameters
    ----------
    n : int
        Box designs, uniform in the Table 2 ranges.
    n_perturbed : int
        Of them, how many also enter perturbed.
    seed : int
        Random seed.

    Returns
    -------
    np.ndarray
        Shape (n + n_perturbed, 6), paper units.
    """
    rng = np.random.default_rng(seed)
    box = load_design_space().scale(rng.random((n, 6)))
    factors = evaluator().settings.factors()
    return np.vstack([box, box[:n_perturbed] * factors[rng.integers(0, len(factors), n_perturbed)]])


def rel_error(s: np.ndarray, ref: np.ndarray) -> float:
    """Largest ``|s_i - ref_j| / |ref_j|`` over the pairing of least total distance (Hungarian).

    Parameters
    ----------
    s : np.ndarray
        Eigenvalues to check, shape (k,), 1/s.
    ref : np.ndarray
        Reference eigenvalues, shape (k,), 1/s.

    Returns
    -------
    float
        The largest relative error over the pairing.
    """
    r, c = scipy.optimize.linear_sum_assignment(np.abs(s[:, None] - ref[None, :]))
    return float(np.max(np.abs(s[r] - ref[c]) / np.abs(ref[c])))


@nb.njit(cache=True, parallel=True)
def _batch_errors(basis, theta):
    """Per design: largest relative error of hqr against LAPACK dgeev, paired greedily
    (each LAPACK eigenvalue with the nearest unpaired hqr one), and whether hqr converged."""
    n = theta.shape[0]
    err = np.empty(n)
    ok = np.empty(n, dtype=np.bool_)
    for i in prange(n):
        A = kernels.assemble(basis, theta[i])
        s, ok[i] = eigen.eigvals_hqr(A)
        ref = kernels.eigvals(A)
        used = np.zeros(s.shape[0], dtype=np.bool_)
        worst = 0.0
        for j in range(ref.shape[0]):
            best, kb = np.inf, -1
            for k in range(s.shape[0]):
                if not used[k] and abs(s[k] - ref[j]) < best:
                    best, kb = abs(s[k] - ref[j]), k
            used[kb] = True
            worst = max(worst, best / abs(ref[j]))
        err[i] = worst
    return err, ok


def check(n_designs: int = 20, n_perturbed: int | None = None, seed: int = 16,
          scipy_reference: bool = True) -> CheckResult:
    """Run the comparison on ``n_designs`` box designs and ``n_perturbed`` perturbed ones.

    Parameters
    ----------
    n_designs : int
        Designs drawn in the Table 2 box.
    n_perturbed : int, optional
        How many of them are also evaluated perturbed (default a quarter).
    seed : int
        Seed of the draw.
    scipy_reference : bool
        Reference eigenvalues by ``scipy.linalg.eigvals`` paired by the Hungarian algorithm
        (one matrix at a time in Python); False: LAPACK ``dgeev`` through
        :func:`robusthunt.model.kernels.eigvals` (the same LAPACK routine, on Aᵀ) inside a
        parallel numba loop, paired greedily (fast: for 10,000 designs).

    Returns
    -------
    CheckResult
    """
    ev = evaluator()
    d = designs(n_designs, n_designs // 4 if n_perturbed is None else n_perturbed, seed)
    theta = statespace.design_coefficients(units.design_to_si(d))
    conds = conditions()
    worst, where, n_mat, fallback = 0.0, (0, 0.0, 0.0), 0, 0
    z_diff, pick, n_same, n_z = [], 0, 0, 0
    for kmh, lam in conds:
        basis = ev.basis(kmh, lam)
        if scipy_reference:
            err = np.zeros(len(theta))
            for i, t in enumerate(theta):
                A = kernels.assemble(basis, t)
                s, ok = eigen.eigvals_hqr(A)
                fallback += not ok
                err[i] = rel_error(s, eigen.eigvals_reference(A)) if ok else 0.0
        else:
            err, ok = _batch_errors(basis, theta)
            fallback += int((~ok).sum())
            err[~ok] = 0.0
        if err.max() > worst:
            worst, where = float(err.max()), (int(err.argmax()), kmh, lam)
        n_mat += len(theta)
        zl, fl = batch_kernels.hunting_zeta_batch(basis, theta, *ev.kin, eigen.LAPACK)
        zh, fh = batch_kernels.hunting_zeta_batch(basis, theta, *ev.kin, eigen.HQR)
        same = (zl == zh) | (np.isnan(zl) & np.isnan(zh))
        n_same += int(same.sum())
        n_z += len(zl)
        z_diff += [(int(i), kmh, lam, float(zl[i]), float(zh[i])) for i in np.flatnonzero(~same)]
        both = np.isfinite(fl) & np.isfinite(fh)
        pick += int(np.sum(np.abs(fl[both] - fh[both]) > 1e-9 * np.abs(fl[both]))
                    + np.sum(np.isnan(fl) != np.isnan(fh)))
    return CheckResult(len(d), n_mat, conds, worst, where, n_z, n_same, z_diff, pick, fallback,
                       "scipy.linalg.eigvals" if scipy_reference else "kernels.eigvals (dgeev)")


def report(res: CheckResult) -> str:
    """A few lines for the terminal.

    Parameters
    ----------
    res : CheckResult
        The outcome of :func:`check`.

    Returns
    -------
    str
        The report, lines joined by newlines.
    """
    lines = [f"{res.n_designs} designs (box + perturbed) x {len(res.conditions)} conditions "
             f"= {res.n_matrices} matrices",
             f"max relative eigenvalue error hqr vs {res.reference}: {res.max_rel_error:.2e} "
             f"(design row {res.worst[0]}, {res.worst[1]:g} km/h, conicity {res.worst[2]:g})",
             f"QR not converged (LAPACK fallback): {res.n_fallback}",
             f"hunting ζ: {res.n_zeta_identical} of {res.n_zeta} identical bit for bit; "
             f"{len(res.zeta_differences)} differ, "
             f"largest |Δζ| {res.max_zeta_difference:.2e}; picks differing: {res.pick_differences}"]
    big = [z for z in res.zeta_differences if not abs(z[4] - z[3]) <= 1e-12]
    lines.append(f"|Δζ| > 1e-12: {len(big)} cases" + (":" if big else ""))
    for row, kmh, lam, zl, zh in big:
        lines.append(f"  design row {row}, {kmh:g} km/h, λ {lam:g}: ζ lapack {zl!r}, hqr {zh!r}, Δ {zh - zl:.2e}")
    return "\n".join(lines)
