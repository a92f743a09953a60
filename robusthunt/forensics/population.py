"""Count forensics, part 2: polylines, implied sample sizes, the typical sets, robustness.

See :mod:`robusthunt.forensics`.
"""
from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..analysis.designspace import DesignSpace
from ..analysis.thresholds import SingleIndexCondition, Thresholds, load_conditions
from ..names import INDEX_NAMES
from ..search import discrete, sequential
from .counts import _known, _paper_count, _sets_in, set_conditions


# --------------------------------------------------------------------------- 4. polylines
def condition_polylines(results: pd.DataFrame, conditions: Sequence[SingleIndexCondition] | None = None,
                        paper_counts: pd.DataFrame | None = None, space: DesignSpace | None = None) -> pd.DataFrame:
    """Distinct discrete polylines (Table 2 interval 6-tuples) among each condition's designs.

    Parameters
    ----------
    results : pd.DataFrame
        Search results.
    conditions : Sequence[SingleIndexCondition] | None, default None
        The Section 3.2 conditions; ``None`` for the data file's.
    paper_counts : pd.DataFrame | None, default None
        The published counts; ``None`` for the data file's.
    space : DesignSpace | None, default None
        The design space; ``None`` for Table 2.

    Returns
    -------
    DataFrame
        condition, name, count (designs), n_polylines, top_polyline (tuple), top_count,
        top_share, paper_count; one row per condition.
    """
    conditions = conditions if conditions is not None else load_conditions()
    paper_counts = paper_counts if paper_counts is not None else discrete.load_paper_counts()
    rows = []
    for c in conditions:
        g = discrete.condition_designs(results, c)
        poly = discrete.polylines(g, space)
        top = tuple(int(x) for x in poly.iloc[0, :6]) if len(poly) else None
        rows.append({"condition": c.number, "name": c.name, "count": len(g), "n_polylines": len(poly),
                     "top_polyline": top, "top_count": int(poly["count"].iloc[0]) if len(poly) else 0,
                     "top_share": float(poly["share"].iloc[0]) if len(poly) else math.nan,
                     "paper_count": _paper_count(paper_counts, c.number)})
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- 5. implied N
def implied_sample_sizes(our_counts: Sequence[int], paper_counts: Sequence[int], n_sets: int) -> pd.DataFrame:
    """The number of drawn designs at which our model would expect each published count.

    ``implied_n = n_sets * paper_count / our_count`` (our count among ``n_sets`` designs
    scales with the designs drawn); NaN for a zero count of ours.

    Parameters
    ----------
    our_counts : Sequence[int]
        Our count per condition.
    paper_counts : Sequence[int]
        The published count per condition.
    n_sets : int
        Designs drawn by our search.

    Returns
    -------
    pd.DataFrame
        Columns our_count, paper_count, implied_n.
    """
    rows = [{"our_count": int(o), "paper_count": int(p),
             "implied_n": n_sets * p / o if o else math.nan} for o, p in zip(our_counts, paper_counts)]
    return pd.DataFrame(rows)


def implied_spread(implied: pd.DataFrame) -> dict:
    """Spread of the implied sample sizes: min, max, ratio max / min, geometric mean.

    Parameters
    ----------
    implied : pd.DataFrame
        The frame of :func:`implied_sample_sizes`.

    Returns
    -------
    dict
        ``min``, ``max``, ``ratio`` (max / min) and ``geomean`` of ``implied_n``.
    """
    n = implied["implied_n"].to_numpy(float)
    n = n[np.isfinite(n) & (n > 0)]
    if not n.size:
        return {"min": math.nan, "max": math.nan, "ratio": math.nan, "geomean": math.nan}
    return {"min": float(n.min()), "max": float(n.max()), "ratio": float(n.max() / n.min()),
            "geomean": float(np.exp(np.mean(np.log(n))))}


# --------------------------------------------------------------------------- 6. s1-s6
def typical_positions(results: pd.DataFrame, ours: pd.DataFrame, published: pd.DataFrame) -> pd.DataFrame:
    """Percentile [%] of each typical set's index among the passing designs (share ≤ value),
    for our value and for the published one: set, index, ours, published, pct_ours, pct_published.

    Parameters
    ----------
    results : pd.DataFrame
        Search results.
    ours : pd.DataFrame
        Our four indices of s1–s6.
    published : pd.DataFrame
        The published Table 3.

    Returns
    -------
    pd.DataFrame
        One row per (set, index) with the columns described above.
    """
    passed = results[results["passed"].astype(bool)]
    rows = []
    for j, s in enumerate(published["set"]):
        for i in INDEX_NAMES:
            v = np.sort(passed[i].to_numpy(float))
            o, p = float(ours[i].iloc[j]), float(published[i].iloc[j])

            def pct(x, v=v):
                return 100.0 * np.searchsorted(v, x, "right") / len(v) if len(v) else math.nan

            rows.append({"set": str(s), "index": i, "ours": o, "published": p, "pct_ours": pct(o),
                         "pct_published": pct(p)})
    return pd.DataFrame(rows)


def typical_membership(ours: pd.DataFrame, published: pd.DataFrame, thresholds: Thresholds,
                       conditions: Sequence[SingleIndexCondition] | None = None) -> pd.DataFrame:
    """Whether each typical set (our indices) passes Table 1 and would be in each condition.

    Columns: set, own_condition, table1, ``condition_<k>`` (Table 1 and condition k), own.

    Parameters
    ----------
    ours : pd.DataFrame
        Our four indices of s1–s6.
    published : pd.DataFrame
        The published Table 3 (the sets' names).
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).
    conditions : Sequence[SingleIndexCondition] | None, default None
        The Section 3.2 conditions; ``None`` for the data file's.

    Returns
    -------
    pd.DataFrame
        One row per set with the columns described above.
    """
    conditions = conditions if conditions is not None else load_conditions()
    own = set_conditions()
    df = pd.DataFrame({"set": [str(s) for s in published["set"]]})
    df["own_condition"] = [own.get(s, 0) for s in df["set"]]
    df["table1"] = _sets_in(ours, thresholds)
    for c in conditions:
        df[f"condition_{c.number}"] = _sets_in(ours, thresholds, c.index, c.min, c.max)
    df["own"] = [bool(r[f"condition_{r['own_condition']}"]) if f"condition_{r['own_condition']}" in df else False
                 for _, r in df.iterrows()]
    return df


# --------------------------------------------------------------------------- 7. robustness
def order_check(results: pd.DataFrame, thresholds: Thresholds, order: Sequence[str] | None = None,
                n_par: int | None = None) -> tuple[pd.DataFrame, dict]:
    """The passing set in all 24 orders of the four stages.

    On the designs with all four indices stored (``complete``), the sequential filter
    (:func:`robusthunt.search.sequential.sequential_filter`) is redone in each order; on all
    designs it is redone with a value not stored counting as a failure.  A design lacking
    an index always has another, stored index that fails (the one it stopped at; an
    early-rejection bound of ``std_par`` already exceeds the threshold), so it fails in
    every order: the passing set cannot depend on the order.

    Parameters
    ----------
    results : pd.DataFrame
        Search results.
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).
    order : Sequence[str] | None, default None
        The search's evaluation order (the stored one).
    n_par : int | None, default None
        Perturbations of ``std_par``.

    Returns
    -------
    (DataFrame, dict)
        Per order: order, passed_complete, passed_all, same_as_stored; and a summary:
        n_orders, n_designs, n_complete, n_incomplete, n_incomplete_with_known_failure,
        n_distinct_passing_sets, same (bool).
    """
    comp, _, kfail = _known(results, thresholds, order)
    complete = np.logical_and.reduce([comp[i] for i in INDEX_NAMES])
    values = results[list(INDEX_NAMES)].to_numpy(float)
    stored = results["passed"].astype(bool).to_numpy()
    rows, sets = [], set()
    for perm in itertools.permutations(INDEX_NAMES):
        alive = sequential.sequential_filter(values, thresholds, perm).failed_at == sequential.PASSED
        alive_c = alive & complete
        sets.add(tuple(np.flatnonzero(alive)))
        rows.append({"order": " > ".join(perm), "passed_complete": int(alive_c.sum()), "passed_all": int(alive.sum()),
                     "same_as_stored": bool(np.array_equal(alive, stored)
                                            and np.array_equal(alive_c, stored & complete))})
    incomplete = ~complete
    known = np.logical_or.reduce([kfail[i] for i in INDEX_NAMES])
    df = pd.DataFrame(rows)
    return df, {"n_orders": len(df), "n_designs": len(results), "n_complete": int(complete.sum()),
                "n_incomplete": int(incomplete.sum()),
                "n_incomplete_with_known_failure": int((incomplete & known).sum()),
                "n_distinct_passing_sets": len(sets), "same": bool(df["same_as_stored"].all())}


def _critical_factor(values: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Smallest common factor f at which a value still passes the tightened range.

    Two-sided ``[lo, hi]`` shrinks about its middle (``|v - mid| <= f (hi - lo) / 2``); an
    upper bound alone scales (``v <= f hi``, ``hi > 0``).  NaN → inf (never passes).
    """
    v = np.asarray(values, float)
    if math.isfinite(lo) and math.isfinite(hi):
        f = np.abs(v - (lo + hi) / 2) / ((hi - lo) / 2)
    elif math.isfinite(hi) and hi > 0 and not math.isfinite(lo):
        f = np.maximum(v, 0.0) / hi
    else:
        raise ValueError(f"tightening: range [{lo}, {hi}] is neither two-sided nor a positive upper bound")
    return np.where(np.isfinite(f), f, np.inf)


def tightening(results: pd.DataFrame, ours: pd.DataFrame, published: pd.DataFrame,
               thresholds: Thresholds, conditions: Sequence[SingleIndexCondition] | None = None,
               paper_counts: pd.DataFrame | None = None, factors: Sequence[float] | None = None
               ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """One shared extra tightening of the Table 1 ranges of the *other* three indices.

    For each condition, a factor f ≤ 1 tightens the other indices' ranges
    (:func:`_critical_factor`).  ``factor_min`` is the smallest f at which every typical
    set (our indices) still passes Table 1; ``count_at_min`` the condition's count there
    (the fewest reachable that way).  ``count_envelope``: the count when each other
    range is cut to the span of the six sets' values (upper bounds: their maximum), the
    fewest any separate tightening of those ranges that keeps every set can reach.
    Tightening only removes passing designs, so the stored passing designs decide every
    count exactly.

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
    factors : Sequence[float] | None, default None
        Tightening factors of the scan; ``None`` for the default grid.

    Returns
    -------
    (DataFrame, DataFrame)
        Summary per condition (condition, name, index, factor_min, binding_set,
        binding_index, count_at_one, count_at_min, count_envelope, paper_count) and the scan (factor and
        one count column per condition, ``sets_pass``: typical sets passing).
    """
    conditions = conditions if conditions is not None else load_conditions()
    paper_counts = paper_counts if paper_counts is not None else discrete.load_paper_counts()
    factors = np.asarray(factors if factors is not None else np.linspace(1.0, 0.0, 21), float)
    passed = results[results["passed"].astype(bool)]
    sets = [str(s) for s in published["set"]]
    set_ok = _sets_in(ours, thresholds)
    rows, scan = [], {"factor": factors}
    for c in conditions:
        others = [i for i in INDEX_NAMES if i != c.index]
        crit_d = np.max([_critical_factor(passed[i].to_numpy(float), thresholds[i].min, thresholds[i].max)
                         for i in others], axis=0) if len(passed) else np.zeros(0)
        crit_s = np.array([_critical_factor(ours[i].to_numpy(float), thresholds[i].min, thresholds[i].max)
                           for i in others])  # (3, n_sets)
        in_c = c.passes(passed[c.index].to_numpy(float))
        box = np.ones(len(passed), bool)  # the tightest ranges (any shape) that keep every set
        for i in others:
            v, s = passed[i].to_numpy(float), ours[i].to_numpy(float)
            box &= (v <= s.max()) & ((v >= s.min()) if math.isfinite(thresholds[i].min) else True)
        j, k = np.unravel_index(np.argmax(crit_s), crit_s.shape)
        fmin = float(crit_s.max()) if set_ok.all() else math.nan
        rows.append({"condition": c.number, "name": c.name, "index": c.index, "tightened": ", ".join(others),
                     "factor_min": fmin, "binding_set": sets[k], "binding_index": others[j],
                     "count_at_one": int(in_c.sum()),
                     "count_at_min": int((in_c & (crit_d <= fmin)).sum()) if math.isfinite(fmin) else math.nan,
                     "count_envelope": int((in_c & box).sum()) if set_ok.all() else math.nan,
                     "paper_count": _paper_count(paper_counts, c.number)})
        scan[f"count_{c.number}"] = [int((in_c & (crit_d <= f)).sum()) for f in factors]
        scan[f"sets_pass_{c.number}"] = [int((set_ok & (crit_s.max(axis=0) <= f)).sum()) for f in factors]
    return pd.DataFrame(rows), pd.DataFrame(scan)


