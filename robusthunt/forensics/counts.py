"""Count forensics, part 1: the funnel, and the thresholds and offsets that give a count.

See :mod:`robusthunt.forensics` (stored values: NaN after the stage a design failed at,
early-rejection lower bounds of ``std_par``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..analysis import models
from ..analysis.thresholds import SingleIndexCondition, Thresholds, in_range, load_conditions, load_thresholds
from ..identification.evidence import load_evidence
from ..names import INDEX_NAMES
from ..search import discrete

QUANTILES: tuple[float, ...] = (0.05, 0.25, 0.50, 0.75, 0.95)


def _qname(q: float) -> str:
    return f"q{round(100 * q):02d}"


def _order(order) -> tuple[str, ...]:
    return discrete.check_order(order)


def reached(results: pd.DataFrame, order: Sequence[str] | None = None) -> dict[str, np.ndarray]:
    """Which designs reached (had computed) each stage, from ``failed_at`` (evaluation order).

    Parameters
    ----------
    results : pd.DataFrame
        Search results (:data:`robusthunt.doe.COLUMNS`).
    order : Sequence[str] | None, default None
        The search's evaluation order; ``None`` for the default.

    Returns
    -------
    dict
        Stage (index name) → boolean mask over the rows of ``results``.
    """
    fails = results["failed_at"].astype(str).to_numpy()
    alive = np.ones(len(results), bool)
    out = {}
    for name in _order(order):
        out[name] = alive.copy()
        alive &= fails != name
    return out


def exact(results: pd.DataFrame, index: str, n_par: int | None = None) -> np.ndarray:
    """Mask of the stored values of ``index`` that are exact (finite, and for ``std_par``
    computed over all ``n_par`` perturbations, not an early-rejection lower bound).

    Parameters
    ----------
    results : pd.DataFrame
        Search results.
    index : str
        The index name.
    n_par : int | None, default None
        Perturbations of ``std_par`` of the search; ``None`` for the default model's.

    Returns
    -------
    np.ndarray
        Boolean mask over the rows of ``results``.
    """
    v = np.isfinite(results[index].to_numpy(float))
    if index != "std_par":
        return v
    n_par = n_par if n_par is not None else models.load().settings.n_par
    n = results["std_par_n"].astype("Int64").fillna(-1).to_numpy(np.int64)
    return v & (n == n_par)


def _quantiles(v: np.ndarray, ex: np.ndarray, quantiles: Sequence[float]) -> dict:
    """Quantiles of the finite values and ``exact_up_to`` (levels above it use lower bounds)."""
    fin = np.isfinite(v)
    bound = fin & ~ex
    vals = np.sort(v[fin])
    qs = np.quantile(vals, list(quantiles)) if vals.size else np.full(len(quantiles), math.nan)
    out = {_qname(q): float(x) for q, x in zip(quantiles, qs)}
    if not bound.any():
        out["exact_up_to"] = 1.0
    else:  # the sorted values below the smallest bound are exact
        k = int((v[fin & ex] < v[bound].min()).sum())
        out["exact_up_to"] = (k - 1) / (vals.size - 1) if vals.size > 1 and k > 0 else 0.0
    return out


# --------------------------------------------------------------------------- 1. funnel
def funnel(results: pd.DataFrame, thresholds: Thresholds | None = None, order: Sequence[str] | None = None,
           quantiles: Sequence[float] = QUANTILES, n_par: int | None = None) -> pd.DataFrame:
    """The sequential filter stage by stage (Fig. 2) with quantiles of each stage's index.

    Parameters
    ----------
    results : DataFrame
        Search results (:data:`robusthunt.doe.COLUMNS`).
    thresholds : Thresholds, optional
        Table 1 (for the ranges shown); default ``data/thresholds.csv``.
    order : sequence of str, optional
        Evaluation order of the search (its configuration's ``order``).
    quantiles : sequence of float
        Levels in [0, 1] of the quantiles of the stage's index among the designs that
        reached the stage (finite values; numpy's linear interpolation).
    n_par : int, optional
        Perturbations of ``std_par`` (the search's index settings).

    Returns
    -------
    DataFrame
        One row per stage in evaluation order: stage, min, max (Table 1 range), reached,
        passed, pass_fraction, share_of_drawn (passed / designs drawn), n_missing (NaN
        among reached: no hunting mode), n_lower_bound (early-rejection bounds), the
        quantiles ``q05`` … and ``exact_up_to``: the highest quantile level whose value
        uses exact values only (levels above it are lower bounds).
    """
    thresholds = thresholds if thresholds is not None else load_thresholds()
    fails = results["failed_at"].astype(str).to_numpy()
    rows = []
    for name, mask in reached(results, order).items():
        v = results.loc[mask, name].to_numpy(float)
        ex = exact(results, name, n_par)[mask]
        fin = np.isfinite(v)
        bound = fin & ~ex
        n_reached, n_failed = int(mask.sum()), int((fails[mask] == name).sum())
        row = {"stage": name, "min": thresholds[name].min, "max": thresholds[name].max, "reached": n_reached,
               "passed": n_reached - n_failed,
               "pass_fraction": (n_reached - n_failed) / n_reached if n_reached else math.nan,
               "share_of_drawn": (n_reached - n_failed) / len(results) if len(results) else math.nan,
               "n_missing": int((~fin).sum()), "n_lower_bound": int(bound.sum())}
        row.update(_quantiles(v, ex, quantiles))
        rows.append(row)
    return pd.DataFrame(rows)


def funnel_quantiles(results: pd.DataFrame, order: Sequence[str] | None = None,
                     quantiles: Sequence[float] = QUANTILES, n_par: int | None = None) -> pd.DataFrame:
    """Quantiles of every index stored for all designs that reached each stage, and of all
    four among the designs that passed (stage ``"passed"``).

    At a stage, the indices of that stage and of the earlier ones are stored for every
    design that reached it (the later ones only for those that went on): the table shows
    those.  Columns: stage, index, n (finite values), the quantiles, ``exact_up_to``.

    Parameters
    ----------
    results : pd.DataFrame
        Search results.
    order : Sequence[str] | None, default None
        The search's evaluation order; ``None`` for the default.
    quantiles : Sequence[float], default QUANTILES
        Quantile levels in [0, 1].
    n_par : int | None, default None
        Perturbations of ``std_par`` of the search.

    Returns
    -------
    pd.DataFrame
        One row per (stage, index): stage, index, n, the quantiles, exact_up_to.
    """
    order = _order(order)
    masks = reached(results, order)
    masks["passed"] = results["passed"].astype(bool).to_numpy()
    rows = []
    for k, (stage, mask) in enumerate(masks.items()):
        for name in (order[:k + 1] if stage != "passed" else order):
            v = results.loc[mask, name].to_numpy(float)
            rows.append({"stage": stage, "index": name, "n": int(np.isfinite(v).sum()),
                         **_quantiles(v, exact(results, name, n_par)[mask], quantiles)})
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- 2. thresholds
def threshold_for_count(values, count: int, lo: float, hi: float, bound: str) -> dict:
    """The threshold on one bound of ``[lo, hi]`` at which exactly ``count`` values lie inside.

    Parameters
    ----------
    values : array_like
        Index values [-] (NaN ignored).
    count : int
        The wanted number of values with ``lo <= v <= hi`` after moving the bound.
    lo, hi : float
        The range; the bound not moved is kept.
    bound : {"max", "min"}
        Which bound moves.

    Returns
    -------
    dict
        ``threshold`` (the midpoint of the thresholds that give ``count``), ``from`` and
        ``to`` (that interval: ``[from, to)`` for max, ``(from, to]`` for min); NaN when no
        threshold gives ``count`` (too few values, or tied values at the cut).
    """
    v = np.asarray(values, float)
    v = np.sort(v[np.isfinite(v)])
    nan = {"threshold": math.nan, "from": math.nan, "to": math.nan}
    if bound == "max":
        w = v[v >= lo]
    elif bound == "min":
        w = v[v <= hi][::-1]
    else:
        raise ValueError(f"bound: must be 'max' or 'min', got {bound!r}")
    n = len(w)
    if count < 0 or count > n:
        return nan
    inner = w[count - 1] if count > 0 else (-math.inf if bound == "max" else math.inf)
    outer = w[count] if count < n else (math.inf if bound == "max" else -math.inf)
    if inner == outer:
        return nan
    a, b = sorted((inner, outer))
    if not math.isfinite(inner):  # count 0: just past the first value
        t = float(np.nextafter(outer, inner))
    elif not math.isfinite(outer):  # every value inside
        t = float(inner)
    else:
        t = (a + b) / 2
    return {"threshold": float(t), "from": float(a), "to": float(b)}


def set_conditions() -> dict[str, int]:
    """The Section 3.2 condition each typical set was picked from (``data/evidence.toml``).

    Returns
    -------
    dict[str, int]
        Set name → condition number.
    """
    ev = load_evidence()
    rows = ev[ev["kind"] == "condition"]
    return {str(r["set"]): int(r["condition"]) for _, r in rows.iterrows()}


def _paper_count(paper_counts: pd.DataFrame, number: int) -> int:
    return int(paper_counts.loc[paper_counts["condition"] == number, "paper_count"].iloc[0])


def target_count(paper_count: int, n_sets: int) -> int:
    """The paper's count scaled to ``n_sets`` drawn designs (nearest integer).

    The paper's counts are among ``published_n_sets`` designs (``[counts]`` of
    ``data/verdict_criteria.toml``); for a paper-size search the target is the count itself.

    Parameters
    ----------
    paper_count : int
        The published count.
    n_sets : int
        Designs drawn by our search.

    Returns
    -------
    int
        The scaled count.
    """
    from ..analysis.verdicts import criteria
    return int(round(paper_count * n_sets / criteria()["counts"]["published_n_sets"]))


def _sets_in(values: pd.DataFrame, thresholds: Thresholds, cond_index: str | None = None,
             lo: float = -math.inf, hi: float = math.inf) -> np.ndarray:
    """Rows of a table of indices that pass Table 1 and (optionally) ``lo <= index <= hi``."""
    ok = np.ones(len(values), bool)
    for i in INDEX_NAMES:
        ok &= thresholds[i].passes(values[i].to_numpy(float))
    if cond_index is not None:
        ok &= in_range(values[cond_index].to_numpy(float), lo, hi)
    return ok


def count_thresholds(results: pd.DataFrame, ours: pd.DataFrame, published: pd.DataFrame,
                     thresholds: Thresholds | None = None, conditions: Sequence[SingleIndexCondition] | None = None,
                     paper_counts: pd.DataFrame | None = None) -> pd.DataFrame:
    """For each condition and each finite bound: the threshold that gives the paper's count.

    Counted among the designs that pass Table 1, the other bound kept; the count aimed at
    (``target_count``) is the paper's scaled to the designs drawn (:func:`target_count`).  ``own_sets_ours`` /
    ``own_sets_published``: how many of the typical sets picked from that condition
    (:func:`set_conditions`) would still meet it, by our indices (and Table 1) / by the
    published Table 3 values.  ``ours`` and ``published`` are tables of the four indices
    of s1–s6 (index = set or a ``set`` column, rows in the same order).

    Parameters
    ----------
    results : pd.DataFrame
        Search results.
    ours : pd.DataFrame
        Our four indices of s1–s6.
    published : pd.DataFrame
        The published Table 3.
    thresholds : Thresholds | None, default None
        Table 1; ``None`` for ``data/thresholds.csv``.
    conditions : Sequence[SingleIndexCondition] | None, default None
        The Section 3.2 conditions; ``None`` for ``data/single_index_conditions.csv``.
    paper_counts : pd.DataFrame | None, default None
        The published counts; ``None`` for ``data/paper_counts.csv``.

    Returns
    -------
    pd.DataFrame
        One row per condition and bound: the threshold (:func:`threshold_for_count`), its interval,
        target_count, own_sets_ours, own_sets_published, n_own_sets.
    """
    thresholds = thresholds if thresholds is not None else load_thresholds()
    conditions = conditions if conditions is not None else load_conditions()
    paper_counts = paper_counts if paper_counts is not None else discrete.load_paper_counts()
    passed = results[results["passed"].astype(bool)]
    own = set_conditions()
    sets = [str(s) for s in published["set"]]
    rows = []
    for c in conditions:
        v = passed[c.index].to_numpy(float)
        target = target_count(_paper_count(paper_counts, c.number), len(results))
        mine = np.array([own.get(s) == c.number for s in sets])
        for bound in ("max", "min"):
            paper_value = c.max if bound == "max" else c.min
            if not math.isfinite(paper_value):
                continue
            t = threshold_for_count(v, target, c.min, c.max, bound)
            lo, hi = (c.min, t["threshold"]) if bound == "max" else (t["threshold"], c.max)
            rows.append({"condition": c.number, "name": c.name, "index": c.index, "bound": bound,
                         "paper_value": paper_value, "our_count": int(c.passes(v).sum()),
                         "paper_count": _paper_count(paper_counts, c.number), "target_count": target,
                         **t, "count_at_threshold": int(in_range(v, lo, hi).sum()),
                         "change": t["threshold"] - paper_value,
                         "passing_share_inside": float(in_range(v, lo, hi).mean()) if len(v) else math.nan,
                         "n_own_sets": int(mine.sum()),
                         "own_sets_ours": int((_sets_in(ours, thresholds, c.index, lo, hi) & mine).sum()),
                         "own_sets_published": int((in_range(published[c.index].to_numpy(float), lo, hi)
                                                    & mine).sum())})
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- 3. offsets
def _known(results: pd.DataFrame, thresholds: Thresholds, order) -> tuple[dict, dict, dict]:
    """Per index: computed, known pass, known fail (masks over all designs)."""
    comp = reached(results, order)
    ok = {i: thresholds[i].passes(results[i].to_numpy(float)) for i in INDEX_NAMES}
    return comp, {i: comp[i] & ok[i] for i in INDEX_NAMES}, {i: comp[i] & ~ok[i] for i in INDEX_NAMES}


def offset_counts(results: pd.DataFrame, index: str, delta, lo: float, hi: float,
                  thresholds: Thresholds | None = None, order: Sequence[str] | None = None,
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
    thresholds = thresholds if thresholds is not None else load_thresholds()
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
                     thresholds: Thresholds | None = None, order: Sequence[str] | None = None,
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
    thresholds : Thresholds | None, default None
        Table 1; ``None`` for ``data/thresholds.csv``.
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
    thresholds = thresholds if thresholds is not None else load_thresholds()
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
                  thresholds: Thresholds | None = None, conditions: Sequence[SingleIndexCondition] | None = None,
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
    thresholds : Thresholds | None, default None
        Table 1; ``None`` for ``data/thresholds.csv``.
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
    thresholds = thresholds if thresholds is not None else load_thresholds()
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


