"""Count forensics, part 1b: the offsets of one index that give a published count.

:func:`offset_counts` counts the designs meeting a condition with one index shifted by δ,
:func:`offset_for_count` finds the δ closest to 0 at which the certain count equals a
given count, and :func:`count_offsets` gives, per Section 3.2 condition, the δ of its
index that reproduces the paper's count.  See
:mod:`robusthunt.forensics` (stored values: NaN after the stage a design failed at,
early-rejection lower bounds of ``std_par``); the funnel and the thresholds are
:mod:`.counts`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..analysis.thresholds import SingleIndexCondition, Thresholds, load_conditions
from ..names import INDEX_NAMES
from ..search import discrete
from .counts import _known, _paper_count, _sets_in, exact, set_conditions, target_count


def offset_counts(results: pd.DataFrame, index: str, delta, lo: float, hi: float,
                  thresholds: Thresholds, order: Sequence[str] | None = None,
                  n_par: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Designs meeting ``lo <= v + delta <= hi`` on ``index`` and Table 1 on the other three.

    Parameters
    ----------
    results : DataFrame
        Search results.
    index : str
        The index shifted by ``delta`` [-] (scalar or array of shifts).
    delta : float or array_like
        The shift(s) added to ``index``, dimensionless.
    lo, hi : float
        The range applied to the shifted index (condition ∩ Table 1).
    thresholds, order, n_par : Thresholds, sequence of str, int, optional
        Table 1, the search's evaluation order and ``std_par`` perturbations.

    Returns
    -------
    (ndarray, ndarray)
        Per shift: the count that is certain (every other index stored and passing, the
        value exact) and the count that is possible (no other index known to fail; a
        lower bound counted when ``bound + delta <= hi``).  Equal when the stored values
        decide the count.
    """
    comp, kpass, kfail = _known(results, thresholds, order)
    others = [i for i in INDEX_NAMES if i != index]
    sure = np.logical_and.reduce([kpass[i] for i in others])
    maybe = ~np.logical_or.reduce([kfail[i] for i in others]) & comp[index]
    v = results[index].to_numpy(float)
    ex = exact(results, index, n_par)
    certain = np.sort(v[sure & ex])
    lower = np.sort(v[maybe & ex])
    bounds = np.sort(v[maybe & ~ex & np.isfinite(v)])
    d = np.atleast_1d(np.asarray(delta, float))

    def inside(s):
        return np.searchsorted(s, hi - d, "right") - np.searchsorted(s, lo - d, "left")
    return inside(certain), inside(lower) + np.searchsorted(bounds, hi - d, "right")


def offset_for_count(results: pd.DataFrame, index: str, count: int, lo: float, hi: float,
                     thresholds: Thresholds, order: Sequence[str] | None = None,
                     n_par: int | None = None) -> dict:
    """The shift δ of ``index`` closest to 0 at which the certain count equals ``count``.

    Parameters
    ----------
    results : pd.DataFrame
        Search results.
    index : str
        The shifted index.
    count : int
        The count wanted.
    lo : float
        Lower end of the range applied to the shifted index.
    hi : float
        Upper end of that range.
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).
    order : Sequence[str] | None, default None
        The search's evaluation order.
    n_par : int | None, default None
        Perturbations of ``std_par``.

    Returns
    -------
    dict
        ``delta`` (midpoint of the interval of shifts giving ``count``), ``from``, ``to``
        (that open interval), ``count`` and ``count_possible`` at ``delta``; NaN when no
        shift gives ``count``.
    """
    comp, kpass, _ = _known(results, thresholds, order)
    sure = np.logical_and.reduce([kpass[i] for i in INDEX_NAMES if i != index])
    v = results[index].to_numpy(float)[sure & exact(results, index, n_par)]
    edges = np.unique(np.concatenate([b - v for b in (lo, hi) if math.isfinite(b)]))
    out = {"delta": math.nan, "from": math.nan, "to": math.nan, "count": math.nan, "count_possible": math.nan}
    if edges.size == 0:
        return out
    mids = (edges[:-1] + edges[1:]) / 2
    n, _ = offset_counts(results, index, mids, lo, hi, thresholds, order, n_par)
    hit = np.flatnonzero(n == count)
    if hit.size == 0:
        return out
    dist = np.minimum(np.abs(edges[hit]), np.abs(edges[hit + 1]))
    dist[(edges[hit] < 0) & (edges[hit + 1] > 0)] = 0.0
    k = hit[np.argmin(dist)]
    delta = float(mids[k])
    c, p = offset_counts(results, index, delta, lo, hi, thresholds, order, n_par)
    return {"delta": delta, "from": float(edges[k]), "to": float(edges[k + 1]), "count": int(c[0]),
            "count_possible": int(p[0])}


def count_offsets(results: pd.DataFrame, ours: pd.DataFrame, published: pd.DataFrame,
                  thresholds: Thresholds, conditions: Sequence[SingleIndexCondition] | None = None,
                  paper_counts: pd.DataFrame | None = None, order: Sequence[str] | None = None,
                  n_par: int | None = None) -> pd.DataFrame:
    """Per condition: the offset δ of its index that reproduces the paper's count (scaled to
    the designs drawn, :func:`target_count`) with the paper's thresholds
    (:func:`offset_for_count`), and what δ does to Table 3 (NaN where no δ does).

    Table 3 columns: ``mae_before`` / ``mae_after`` (mean of ``abs(ours - published)`` of that index
    over the six sets, δ added to ours), ``tolerance`` (``data/verdict_criteria.toml``),
    ``n_table1_*`` (sets passing Table 1) and ``n_own_*`` (sets passing Table 1 and their
    own condition, :func:`set_conditions`), before and after.

    Parameters
    ----------
    results : pd.DataFrame
        Search results.
    ours : pd.DataFrame
        Our four indices of s1–s6.
    published : pd.DataFrame
        The published Table 3.
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).
    conditions : Sequence[SingleIndexCondition] | None, default None
        The Section 3.2 conditions; ``None`` for the data file's.
    paper_counts : pd.DataFrame | None, default None
        The published counts; ``None`` for the data file's.
    order : Sequence[str] | None, default None
        The search's evaluation order.
    n_par : int | None, default None
        Perturbations of ``std_par``.

    Returns
    -------
    pd.DataFrame
        One row per condition: the offset (:func:`offset_for_count`) and the Table 3 columns described
        above.
    """
    from ..analysis.verdicts import table3_tolerance
    conditions = conditions if conditions is not None else load_conditions()
    paper_counts = paper_counts if paper_counts is not None else discrete.load_paper_counts()
    tol = table3_tolerance()
    own = set_conditions()
    sets = [str(s) for s in published["set"]]
    by_number = {c.number: c for c in conditions}

    def own_ok(t):
        ok = _sets_in(t, thresholds)
        for j, s in enumerate(sets):
            c = by_number.get(own.get(s))
            ok[j] &= c is not None and bool(c.passes([float(t[c.index].iloc[j])])[0])
        return int(ok.sum())

    rows = []
    for c in conditions:
        t1 = thresholds[c.index]
        lo, hi = max(c.min, t1.min), min(c.max, t1.max)
        target = target_count(_paper_count(paper_counts, c.number), len(results))
        r = offset_for_count(results, c.index, target, lo, hi, thresholds, order, n_par)
        shifted = ours.copy()
        shifted[c.index] = shifted[c.index].to_numpy(float) + r["delta"]
        pub = published[c.index].to_numpy(float)
        found = not math.isnan(r["delta"])
        rows.append({"condition": c.number, "name": c.name, "index": c.index,
                     "paper_count": _paper_count(paper_counts, c.number), "target_count": target,
                     "our_count": int(offset_counts(results, c.index, 0.0, lo, hi, thresholds, order, n_par)[0][0]),
                     **r, "mae_before": float(np.mean(np.abs(ours[c.index].to_numpy(float) - pub))),
                     "mae_after": float(np.mean(np.abs(shifted[c.index].to_numpy(float) - pub))),
                     "tolerance": float(tol[c.index]), "n_sets": len(sets),
                     "n_table1_before": int(_sets_in(ours, thresholds).sum()),
                     "n_table1_after": int(_sets_in(shifted, thresholds).sum()) if found else math.nan,
                     "n_own_before": own_ok(ours), "n_own_after": own_ok(shifted) if found else math.nan})
    return pd.DataFrame(rows)
