"""NSGA-II beside the paper's DOE (beyond the paper): histories, evaluations-to-k,
hypervolume, Pareto front and matching tendencies.

The search itself is :func:`robusthunt.beyond.moo.run_nsga2`; this module compares its
evaluation history with the DOE's:

* :func:`doe_history` — the same history format for a DOE run of :func:`robusthunt.search.doe.run`
  (the DOE evaluates its designs in ``design_id`` order); :func:`run_doe` runs one.
* :func:`evaluations_to_k` / :func:`found_curve` — evaluations needed to find the first k
  distinct designs meeting a Section 3.2 condition (all Table 1 ranges + the narrower
  single-index range of ``robusthunt/data/paper/single_index_conditions.csv``).
* :func:`hypervolume_curve` — hypervolume of the feasible designs found so far (the
  front itself: :func:`robusthunt.beyond.moo.pareto_front`).
* :func:`matching_rules_compare` — do the GA's feasible designs show the DOE's matching
  tendencies of Section 3 (Table 2 interval shares, rank correlations)?

Designs in the paper's units (kN/mm, kN s/m).
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ..analysis.designspace import DesignSpace, load_design_space
from ..analysis.indices import INDEX_NAMES
from ..analysis.thresholds import SingleIndexCondition, Thresholds, load_conditions
from ..model import units
from .moo import OBJECTIVES

PARAMETERS: tuple[str, ...] = units.DESIGN_COLUMNS

RULE_PAIRS: tuple[tuple[str, str], ...] = tuple((a, b) for i, a in enumerate(PARAMETERS) for b in PARAMETERS[i + 1:])
"""All 15 parameter pairs (the paper's rules are stated on kpx–csx, kpx–kpy, csy–kncsx …)."""


def matching_rules_compare(doe_passed: pd.DataFrame, ga_designs: pd.DataFrame, space: DesignSpace | None = None,
                           alpha: float = 0.05) -> dict[str, pd.DataFrame]:
    """Do the GA's feasible designs follow the DOE's matching tendencies (Section 3)?

    Both inputs: designs with the columns kpx … kncsy (paper units); duplicates of the
    GA are dropped.  Note that the two samples differ by construction: the DOE's passing
    designs are a uniform sample of the feasible region, the GA's concentrate near its
    Pareto front — the comparison shows *where* the GA looks, not an error.

    Parameters
    ----------
    doe_passed : pd.DataFrame
        The DOE's passing designs (columns kpx … kncsy, paper units).
    ga_designs : pd.DataFrame
        The GA's feasible designs (same columns).
    space : DesignSpace | None, default None
        The design space; ``None`` for Table 2.
    alpha : float, default 0.05
        Significance level of the DOE's Spearman ρ.

    Returns
    -------
    dict of DataFrames
        ``bins``: share of each set's designs in each Table 2 interval (1–5) per parameter;
        ``distance``: per parameter, the total-variation distance ``½ Σ |p − q|`` of the two
        interval distributions (0 same, 1 disjoint) and each set's modal interval;
        ``correlations``: Spearman ρ (and p) of every parameter pair in each set, whether
        the signs agree, and whether the DOE's ρ is significant at ``alpha``.
    """
    from scipy.stats import spearmanr

    from ..search import discrete

    space = space if space is not None else load_design_space()
    a = doe_passed[list(PARAMETERS)].reset_index(drop=True)
    b = ga_designs[list(PARAMETERS)].drop_duplicates().reset_index(drop=True)
    ba, bb = discrete.bins(a, space), discrete.bins(b, space)
    rows, dist = [], []
    for p in PARAMETERS:
        pa = np.array([(ba[p] == k).mean() if len(ba) else np.nan for k in range(1, 6)])
        pb = np.array([(bb[p] == k).mean() if len(bb) else np.nan for k in range(1, 6)])
        for k in range(5):
            rows.append({"parameter": p, "interval": k + 1, "doe_share": pa[k], "ga_share": pb[k]})
        dist.append({"parameter": p, "tv_distance": 0.5 * float(np.abs(pa - pb).sum()),
                     "doe_mode": int(np.argmax(pa)) + 1 if len(ba) else None,
                     "ga_mode": int(np.argmax(pb)) + 1 if len(bb) else None})
    corr = []
    for x, y in RULE_PAIRS:
        ra, pa_ = spearmanr(a[x], a[y]) if len(a) > 2 else (math.nan, math.nan)
        rb, pb_ = spearmanr(b[x], b[y]) if len(b) > 2 else (math.nan, math.nan)
        corr.append({"pair": f"{x}-{y}", "rho_doe": float(ra), "p_doe": float(pa_), "rho_ga": float(rb),
                     "p_ga": float(pb_), "doe_significant": bool(pa_ < alpha),
                     "same_sign": bool(np.sign(ra) == np.sign(rb))})
    return {"bins": pd.DataFrame(rows), "distance": pd.DataFrame(dist), "correlations": pd.DataFrame(corr),
            "n": pd.DataFrame({"set": ["doe", "ga"], "n_designs": [len(a), len(b)]})}


# =============================================================================== the DOE side
def doe_history(results: pd.DataFrame, n_conicities: int | None = None, order: Sequence[str] | None = None,
                budget: int | None = None) -> pd.DataFrame:
    """A :func:`robusthunt.search.doe.run` results frame as a history in evaluation order.

    The DOE evaluates its designs in ``design_id`` order, so design ``i`` is evaluation
    ``i + 1``.  ``n_solves`` counts the eigen-solves of the stages each design reached
    (order default :data:`robusthunt.names.INDEX_ORDER`: ζ_low 1, ζ_norm 1, std(ζ_λ)
    ``n_conicities`` (default from the model's index settings), std(ζ_par) ``std_par_n``).
    ``feasible`` = the DOE's ``passed``.  ``budget``: keep the first ``budget`` evaluations.

    Parameters
    ----------
    results : pd.DataFrame
        Results of :func:`robusthunt.search.doe.run`.
    n_conicities : int | None, default None
        Conicities of std(ζ_λ); ``None``: the default model's settings.
    order : Sequence[str] | None, default None
        The DOE's evaluation order (:func:`robusthunt.search.discrete.check_order`).
    budget : int | None, default None
        Keep the first ``budget`` evaluations; ``None`` for all.

    Returns
    -------
    pd.DataFrame
        Columns evaluation, generation (NA), the parameters, the indices, std_par_n, n_solves, cv (NaN),
        feasible.
    """
    from ..analysis import models
    from ..search import doe

    order = doe.check_order(order)
    n_lam = int(n_conicities) if n_conicities is not None else models.resolve(None).settings.n_conicities
    df = results.sort_values("design_id").reset_index(drop=True)
    if budget is not None:
        df = df.iloc[:int(budget)].copy()
    cost = {"zeta_low": np.ones(len(df)), "zeta_norm": np.ones(len(df)), "std_lambda": np.full(len(df), float(n_lam)),
            "std_par": df["std_par_n"].fillna(0).to_numpy(float)}
    stage = {name: i for i, name in enumerate(order)}
    failed = df["failed_at"].fillna("").to_numpy(object)
    last = np.array([stage[f] if f in stage else len(order) - 1 for f in failed])
    solves = np.zeros(len(df))
    for name, i in stage.items():
        solves += np.where(last >= i, cost[name], 0.0)
    out = pd.DataFrame({"evaluation": df["design_id"].to_numpy(np.int64) + 1, "generation": pd.NA})
    for c in (*PARAMETERS, *INDEX_NAMES):
        out[c] = df[c].to_numpy(float)
    out["std_par_n"] = df["std_par_n"].fillna(0).to_numpy(np.int64)
    out["n_solves"] = solves.astype(np.int64)
    out["cv"] = np.nan
    out["feasible"] = df["passed"].to_numpy(bool)
    return out


def run_doe(n_sets: int, seed: int, settings=None, method: str = "random", thresholds=None,
            setup=None) -> pd.DataFrame:
    """A DOE of ``n_sets`` designs (:func:`robusthunt.search.doe.run`, in memory, no progress bar)
    as a history (:func:`doe_history`).

    Parameters
    ----------
    n_sets : int
        Designs.
    seed : int
        Seed of the designs.
    settings : IndexSettings or None
        Index settings replacing the model's (e.g. fewer std(ζ_par) samples).
    method : str, default 'random'
        ``"random"``, ``"lhs"`` or ``"sobol"``.
    thresholds : Thresholds, Mapping or None
        Table 1 or overrides of its ranges.
    setup : robusthunt.analysis.models.Setup or None, default None
        The model (default the default model); ``settings`` replaces its index settings.

    Returns
    -------
    pd.DataFrame
        The history (:func:`doe_history`).
    """
    from ..search import doe

    res = doe.run(n_sets=int(n_sets), seed=int(seed), settings=settings, method=method, progress=False,
                  thresholds=thresholds, setup=setup)
    return doe_history(res, n_conicities=settings.n_conicities if settings is not None else None)


# =============================================================================== conditions, K
def resolve_condition(condition: SingleIndexCondition | int | str) -> SingleIndexCondition:
    """A Section 3.2 condition by object, number (1, 2, 3) or name ("First Condition" or "First").

    Parameters
    ----------
    condition : SingleIndexCondition | int | str
        A condition, its number or its name.

    Returns
    -------
    SingleIndexCondition
        The condition; ``KeyError`` if unknown.
    """
    if isinstance(condition, SingleIndexCondition):
        return condition
    for c in load_conditions():
        if condition == c.number or (isinstance(condition, str) and condition.strip().lower()
                                     in (c.name.lower(), c.name.lower().split()[0])):
            return c
    raise KeyError(f"unknown condition {condition!r} (robusthunt/data/paper/single_index_conditions.csv has 1, 2, 3)")


def satisfies(history: pd.DataFrame, condition: SingleIndexCondition | int | str | None,
              thresholds: Thresholds) -> np.ndarray:
    """Mask: all Table 1 ranges pass, and (unless ``condition`` is None) the narrower range
    of the single-index condition (Section 3.2).  NaN never passes.

    Parameters
    ----------
    history : pd.DataFrame
        A history with the index columns.
    condition : SingleIndexCondition | int | str | None
        A Section 3.2 condition (object, number or name), or ``None`` for Table 1 alone.
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).

    Returns
    -------
    np.ndarray
        Boolean mask, one entry per row.
    """
    th = thresholds
    ok = np.all([th[i].passes(history[i]) for i in INDEX_NAMES], axis=0)
    if condition is not None:
        c = resolve_condition(condition)
        ok = ok & c.passes(history[c.index])
    return ok


def found_curve(history: pd.DataFrame, condition: SingleIndexCondition | int | str | None,
                thresholds: Thresholds, parameters: Sequence[str] = PARAMETERS) -> pd.DataFrame:
    """Distinct designs meeting ``condition`` found after each evaluation.

    Returns ``evaluation, n_found`` (one row per evaluation; distinct = a different
    parameter vector, exact equality).

    Parameters
    ----------
    history : pd.DataFrame
        A history with ``evaluation``, the parameters and the indices.
    condition : SingleIndexCondition | int | str | None
        A Section 3.2 condition, or ``None`` for Table 1 alone.
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).
    parameters : Sequence[str], default PARAMETERS
        Columns that identify a design.

    Returns
    -------
    pd.DataFrame
        Columns evaluation, n_found.
    """
    h = history.sort_values("evaluation")
    ok = satisfies(h, condition, thresholds)
    first = ~h[list(parameters)].duplicated(keep="first").to_numpy()
    seen = ok & first
    # a design that satisfies the condition but was first met unsatisfied cannot happen (same design, same values)
    return pd.DataFrame({"evaluation": h["evaluation"].to_numpy(np.int64), "n_found": np.cumsum(seen)})


def evaluations_to_k(history: pd.DataFrame, condition: SingleIndexCondition | int | str | None, k: int,
                     thresholds: Thresholds) -> int | None:
    """Evaluations needed to find the first ``k`` distinct designs meeting ``condition``
    (Table 1 + the Section 3.2 range); ``None`` if the history never gets there.

    Parameters
    ----------
    history : pd.DataFrame
        A history.
    condition : SingleIndexCondition | int | str | None
        A Section 3.2 condition, or ``None`` for Table 1 alone.
    k : int
        Number of distinct designs wanted.
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).

    Returns
    -------
    int | None
        The evaluation count, or ``None``.
    """
    c = found_curve(history, condition, thresholds)
    hit = np.flatnonzero(c["n_found"].to_numpy() >= int(k))
    return int(c["evaluation"].iloc[hit[0]]) if len(hit) else None


def summarise_runs(values: Mapping[Any, int | None]) -> dict[str, float]:
    """Median / min / max of evaluations-to-k over seeds; ``n_reached`` counts the seeds
    that reached k (a seed that did not counts as +∞ in the median).

    Parameters
    ----------
    values : Mapping[Any, int | None]
        Evaluations-to-k by seed (``None``: k not reached).

    Returns
    -------
    dict[str, float]
        median, min, max (inf where not reached), n_reached, n_runs.
    """
    v = np.array([np.inf if x is None else float(x) for x in values.values()])
    return {"median": float(np.median(v)) if len(v) else math.nan, "min": float(v.min()) if len(v) else math.nan,
            "max": float(v.max()) if len(v) else math.nan, "n_reached": int(np.isfinite(v).sum()), "n_runs": len(v)}


# =============================================================================== hypervolume
def default_reference(thresholds: Thresholds, objectives: Sequence[str] = OBJECTIVES
                      ) -> tuple[np.ndarray, np.ndarray]:
    """(ideal, reference) corners of the hypervolume box: the Table 1 bounds of the objectives.

    Reference = the Table 1 maxima (ζ_norm −0.15, std(ζ_par) 0.045, std(ζ_λ) 0.15): every
    feasible design dominates it.  Ideal = the Table 1 minima, 0 where unbounded (a std
    cannot be negative): ζ_norm −0.25, 0, 0.

    Parameters
    ----------
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).
    objectives : Sequence[str], default OBJECTIVES
        The objective columns.

    Returns
    -------
    ideal : np.ndarray
        The ideal corner, one value per objective.
    reference : np.ndarray
        The reference corner, one value per objective.
    """
    th = thresholds
    ref = np.array([th[o].max for o in objectives], float)
    ideal = np.array([th[o].min if math.isfinite(th[o].min) else 0.0 for o in objectives], float)
    return ideal, ref


def hypervolume_curve(history: pd.DataFrame, ref_point: Sequence[float] | None = None,
                      objectives: Sequence[str] = OBJECTIVES, thresholds: Thresholds | None = None,
                      ideal: Sequence[float] | None = None, n_points: int = 40, normalise: bool = True
                      ) -> pd.DataFrame:
    """Hypervolume of the feasible designs found so far, at ``n_points`` evaluation counts.

    Parameters
    ----------
    history : pd.DataFrame
        A history with ``evaluation``, ``feasible`` and the objectives.
    ref_point : Sequence[float] | None, default None
        Reference point (default :func:`default_reference`: the Table 1 maxima).
    objectives : Sequence[str], default OBJECTIVES
        The minimised objective columns.
    thresholds : Thresholds | None, default None
        Table 1 for the default corners (e.g. ``setup.thresholds``); needed only when a corner is left
        ``None`` (a ``ValueError`` says so).
    ideal : Sequence[float] | None, default None
        Ideal corner of the normalising box (default :func:`default_reference`).
    n_points : int, default 40
        Number of evaluation counts at which the hypervolume is given.
    normalise : bool, default True
        Divide by the volume of the box ``[ideal, ref_point]`` (default: the Table 1
        objective box), so that 1 would be a design at the ideal corner.

    Returns
    -------
    pandas.DataFrame
        ``evaluation, hypervolume, n_feasible`` (pymoo :class:`~pymoo.indicators.hv.HV`
        on the objectives of the feasible designs among the first ``evaluation``).
    """
    from pymoo.indicators.hv import HV

    if ref_point is None or (normalise and ideal is None):
        if thresholds is None:
            raise ValueError("thresholds: Table 1 is needed for the default corners of the hypervolume box "
                             "(pass thresholds=setup.thresholds, or both ref_point and ideal)")
        d_ideal, d_ref = default_reference(thresholds, objectives)
    ref = np.asarray(ref_point, float) if ref_point is not None else d_ref
    ideal = np.asarray(ideal, float) if ideal is not None else (d_ideal if normalise else np.zeros(len(ref)))
    h = history.sort_values("evaluation")
    ok = (h["feasible"].to_numpy(bool) if "feasible" in h else np.ones(len(h), bool))
    f = h[list(objectives)].to_numpy(float)
    ok = ok & np.all(np.isfinite(f), axis=1) & np.all(f < ref, axis=1)
    ev = h["evaluation"].to_numpy(np.int64)
    marks = np.unique(np.linspace(1, len(h), min(int(n_points), len(h))).round().astype(int)) if len(h) else []
    ind = HV(ref_point=ref)
    scale = float(np.prod(ref - ideal)) if normalise else 1.0
    rows = []
    for m in marks:
        sel = ok[:m]
        hv = float(ind(f[:m][sel])) / scale if sel.any() else 0.0
        rows.append({"evaluation": int(ev[m - 1]), "hypervolume": hv, "n_feasible": int(sel.sum())})
    return pd.DataFrame(rows, columns=["evaluation", "hypervolume", "n_feasible"])
