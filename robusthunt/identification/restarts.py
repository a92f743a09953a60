"""The refinement's restarts: a derivative-free local search from several grid points.

The fit loss is not smooth in the continuous values where the picked mode switches family,
so one local search from the best grid point may stop in a side valley.  :func:`refine_from_starts`
runs :func:`robusthunt.identification.fit.refine` from the best grid point of each of the
``refine_restarts`` best discrete combinations (:func:`starts`) and keeps the least loss.
"""
from __future__ import annotations

import numpy as np

from .fit import Context, Grid, refine


def starts(grid: Grid, sets: np.ndarray, n: int) -> list[tuple[int, int, int, int]]:
    """The ``n`` grid indices of least total loss over ``sets``, each with other discrete values.

    The restarts of the refinement (:func:`refine_from_starts`): the best grid point of each of
    the ``n`` best discrete combinations (structure, rule, settings), best first, so that a
    start is not a neighbour of another on the same continuous grid.

    Parameters
    ----------
    grid : Grid
        The grid of losses.
    sets : np.ndarray
        Boolean mask (or indices) of the sets counted.
    n : int
        Number of starts (fewer when the grid has fewer combinations).

    Returns
    -------
    list of tuple of int
        ``(struct, point, rule, settings)`` indices.
    """
    total = grid.loss[..., sets].sum(axis=-1)
    out, seen = [], set()
    for flat in np.argsort(total, axis=None, kind="stable"):
        s, g, r, k = (int(x) for x in np.unravel_index(int(flat), total.shape))
        if (s, r, k) not in seen:
            seen.add((s, r, k))
            out.append((s, g, r, k))
            if len(out) == n:
                break
    return out


def refine_from_starts(ctx: Context, grid: Grid, sets: np.ndarray) -> tuple[dict, float, int, bool, list[dict]]:
    """:func:`refine` from each of ``refine_restarts`` starts (:func:`starts`); the least loss wins.

    The loss is not smooth in the continuous values where the picked mode switches family, so
    one local search may stop in a side valley; the restarts begin in the best grid points of
    different discrete combinations.

    Parameters
    ----------
    ctx : Context
        The search's context (``settings.refine_restarts``, default 1).
    grid : Grid
        The grid of losses.
    sets : np.ndarray
        Mask of the sets whose loss is minimised.

    Returns
    -------
    choice, loss, evaluations, converged
        As :func:`refine`, of the best start (evaluations summed over the starts).
    starts : list[dict]
        Per start: its grid index, grid loss, refined loss and whether it converged.
    """
    n = int(ctx.candidates.settings.get("refine_restarts", 1))
    best, runs, total = None, [], 0
    for idx in starts(grid, sets, n):
        choice, loss, nfev, ok = refine(ctx, grid, idx, sets)
        total += nfev
        runs.append({"start": list(idx), "grid_loss": float(grid.loss[idx][sets].sum()), "loss": loss,
                     "converged": ok})
        if best is None or loss < best[1]:
            best = (choice, loss, ok, idx)
    return best[0], best[1], total, best[2], runs
