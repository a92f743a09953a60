"""Count forensics, part 1: the funnel, and the thresholds that give a count.

The offsets that give a count are :mod:`.offsets`.

See :mod:`robusthunt.forensics` (stored values: NaN after the stage a design failed at,
early-rejection lower bounds of ``std_par``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..analysis import models
from ..analysis.thresholds import SingleIndexCondition, Thresholds, in_range, load_conditions
from ..identification.evidence import load_evidence
from ..names import INDEX_NAMES
from ..search import discrete, sequential

QUANTILES: tuple[float, ...] = (0.05, 0.25, 0.50, 0.75, 0.95)


def _qname(q: float) -> str:
    return f"q{round(100 * q):02d}"


def _order(order) -> tuple[str, ...]:
    return sequential.check_order(order)


def reached(results: pd.DataFrame, order: Sequence[str] | None = None) -> dict[str, np.ndarray]:
    """Which designs reached (had computed) each stage, from ``failed_at`` (evaluation order).

    Parameters
    ----------
    results : pd.DataFrame
        Search results (:data:`robusthunt.search.doe.COLUMNS`).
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
    n_par = n_par if n_par is not None else models.resolve(None).settings.n_par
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
def funnel(results: pd.DataFrame, thresholds: Thresholds, order: Sequence[str] | None = None,
           quantiles: Sequence[float] = QUANTILES, n_par: int | None = None) -> pd.DataFrame:
    """The sequential filter stage by stage (Fig. 2) with quantiles of each stage's index.

    Parameters
    ----------
    results : DataFrame
        Search results (:data:`robusthunt.search.doe.COLUMNS`).
    thresholds : Thresholds
        Table 1 (for the ranges shown; e.g. ``setup.thresholds``).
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
    ok = thresholds.passes_all(values[list(INDEX_NAMES)].to_numpy(float))
    if cond_index is not None:
        ok &= in_range(values[cond_index].to_numpy(float), lo, hi)
    return ok


def count_thresholds(results: pd.DataFrame, ours: pd.DataFrame, published: pd.DataFrame,
                     thresholds: Thresholds, conditions: Sequence[SingleIndexCondition] | None = None,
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
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).
    conditions : Sequence[SingleIndexCondition] | None, default None
        The Section 3.2 conditions; ``None`` for ``robusthunt/data/paper/single_index_conditions.csv``.
    paper_counts : pd.DataFrame | None, default None
        The published counts; ``None`` for ``robusthunt/data/paper/counts.csv``.

    Returns
    -------
    pd.DataFrame
        One row per condition and bound: the threshold (:func:`threshold_for_count`), its interval,
        target_count, own_sets_ours, own_sets_published, n_own_sets.
    """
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


# --------------------------------------------------------------------------- known stages (.offsets, .population)
def _known(results: pd.DataFrame, thresholds: Thresholds, order) -> tuple[dict, dict, dict]:
    """Per index: computed, known pass, known fail (masks over all designs)."""
    comp = reached(results, order)
    ok = {i: thresholds[i].passes(results[i].to_numpy(float)) for i in INDEX_NAMES}
    return comp, {i: comp[i] & ok[i] for i in INDEX_NAMES}, {i: comp[i] & ~ok[i] for i in INDEX_NAMES}
