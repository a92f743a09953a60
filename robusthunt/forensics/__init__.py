"""Count forensics: why our counts of the Section 3.2 conditions differ from the paper's.

The paper draws 50,000 designs, filters them by the four Table 1 ranges (Fig. 2) and
counts the passing designs of three single-index conditions (39 / 49 / 137,
``robusthunt/data/paper/counts.csv``).  This module takes the results of a design search
(:func:`robusthunt.search.doe.run`, one row per drawn design) and computes, without rerunning
anything, what the counts say about the model and the procedure: the stage-by-stage
funnel, the thresholds and the index offsets that would give each published count (and
what an offset does to Table 3), the distinct discrete polylines, the sample sizes the
counts imply, where the typical sets s1–s6 sit, the order independence of the filter and
a shared tightening of the other thresholds.  :func:`conclusion` states what the numbers
support from computed booleans.  Every function returns DataFrames or dicts; the LaTeX
side is :mod:`robusthunt.paper.forensics_tex`.

Modules: :mod:`.counts` (funnel, thresholds), :mod:`.offsets` (offsets), :mod:`.population` (polylines,
implied sample sizes, typical sets, order and tightening checks); this package bundles
them (:func:`analyse`) and states the conclusion.

Stored values.  The filter stops computing the later indices of a design that fails a
stage: those are NaN.  With exact early rejection (:mod:`robusthunt.search.doe`) a design that
fails at ``std_par`` may store a *lower bound* of its std (``std_par_n < n_par``); the
bound already exceeds the threshold, so the verdict is known.  Functions that need exact
values (quantiles, offsets) say where a value is a bound.

Layer 5 (beside :mod:`robusthunt.artefacts`, which it does not import) of ``model ←
analysis ← search ← identification, beyond ← artefacts, forensics ← paper ← cli``: may
import every layer below it and itself, never :mod:`robusthunt.paper` or :mod:`robusthunt.cli`.
"""
from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import pandas as pd

from ..analysis.designspace import DesignSpace
from ..analysis.thresholds import SingleIndexCondition, Thresholds, load_conditions
from ..search import discrete
from .counts import (
    QUANTILES,
    count_thresholds,
    exact,
    funnel,
    funnel_quantiles,
    reached,
    set_conditions,
    target_count,
    threshold_for_count,
)
from .offsets import count_offsets, offset_counts, offset_for_count
from .population import (
    condition_polylines,
    implied_sample_sizes,
    implied_spread,
    order_check,
    tightening,
    typical_membership,
    typical_positions,
)

__all__ = ["QUANTILES", "Forensics", "analyse", "conclusion", "condition_polylines", "count_offsets",
           "count_thresholds", "exact", "funnel", "funnel_quantiles", "implied_sample_sizes", "implied_spread",
           "offset_counts",
           "offset_for_count", "order_check", "reached", "set_conditions", "target_count", "threshold_for_count",
           "tightening",
           "typical_membership", "typical_positions"]


# --------------------------------------------------------------------------- 8. all and conclusion
@dataclasses.dataclass
class Forensics:
    """Every table of the count forensics of one search (see :func:`analyse`).

    Parameters
    ----------
    n_sets : int
        Designs drawn by the search.
    funnel : pd.DataFrame
        Stage-by-stage funnel (:func:`funnel`).
    funnel_quantiles : pd.DataFrame
        Quantiles of each index among the designs reaching its stage (:func:`funnel_quantiles`).
    thresholds : pd.DataFrame
        Thresholds that would give each published count (:func:`count_thresholds`).
    offsets : pd.DataFrame
        Index offsets that would give each published count, and their effect on Table 3
        (:func:`count_offsets`).
    polylines : pd.DataFrame
        Distinct discrete polylines per condition (:func:`condition_polylines`).
    implied : pd.DataFrame
        Sample sizes the counts imply (:func:`implied_sample_sizes`).
    spread : dict
        Spread of the implied sample sizes (:func:`implied_spread`).
    positions : pd.DataFrame
        Where the typical sets sit among the passing designs (:func:`typical_positions`).
    membership : pd.DataFrame
        Which conditions the typical sets meet (:func:`typical_membership`).
    orders : pd.DataFrame
        Passing sets under every order of the stages (:func:`order_check`).
    orders_summary : dict
        Summary of :attr:`orders`.
    tightening : pd.DataFrame
        Counts under a shared tightening of the other thresholds (:func:`tightening`).
    tightening_scan : pd.DataFrame
        The scan behind :attr:`tightening`.
    conclusion : dict
        What the numbers support (:func:`conclusion`).
    """

    n_sets: int
    funnel: pd.DataFrame
    funnel_quantiles: pd.DataFrame
    thresholds: pd.DataFrame
    offsets: pd.DataFrame
    polylines: pd.DataFrame
    implied: pd.DataFrame
    spread: dict
    positions: pd.DataFrame
    membership: pd.DataFrame
    orders: pd.DataFrame
    orders_summary: dict
    tightening: pd.DataFrame
    tightening_scan: pd.DataFrame
    conclusion: dict


def analyse(results: pd.DataFrame, ours: pd.DataFrame, published: pd.DataFrame,
            thresholds: Thresholds, conditions: Sequence[SingleIndexCondition] | None = None,
            paper_counts: pd.DataFrame | None = None, order: Sequence[str] | None = None,
            n_par: int | None = None, space: DesignSpace | None = None) -> Forensics:
    """All of the count forensics of one search.

    Parameters
    ----------
    results : pd.DataFrame
        Search results (all drawn designs).
    ours : pandas.DataFrame
        Our four indices of s1–s6 (:func:`robusthunt.analysis.table3.compute`), rows in the order of ``published``.
    published : pandas.DataFrame
        The published Table 3 (:func:`robusthunt.analysis.table3.load_published`).
    thresholds : Thresholds
        Table 1 (e.g. ``setup.thresholds``).
    conditions : Sequence[SingleIndexCondition] | None, default None
        The Section 3.2 conditions (default ``robusthunt/data/paper/single_index_conditions.csv``).
    paper_counts : pd.DataFrame | None, default None
        The published counts (default ``robusthunt/data/paper/counts.csv``).
    order : Sequence[str] | None, default None
        The search's evaluation order (its configuration).
    n_par : int | None, default None
        The search's ``std_par`` perturbations (its configuration).
    space : DesignSpace, optional
        Table 2 (for the polylines).

    Returns
    -------
    Forensics
        Every table of the forensics, with the conclusion.
    """
    conditions = list(conditions if conditions is not None else load_conditions())
    paper_counts = paper_counts if paper_counts is not None else discrete.load_paper_counts()
    ours = ours.reset_index(drop=True)
    poly = condition_polylines(results, conditions, paper_counts, space)
    implied = implied_sample_sizes(poly["count"], poly["paper_count"], len(results))
    implied.insert(0, "condition", poly["condition"].to_numpy())
    orders, summary = order_check(results, thresholds, order, n_par)
    tight, scan = tightening(results, ours, published, thresholds, conditions, paper_counts)
    f = Forensics(len(results), funnel(results, thresholds, order, n_par=n_par),
                  funnel_quantiles(results, order, n_par=n_par),
                  count_thresholds(results, ours, published, thresholds, conditions, paper_counts),
                  count_offsets(results, ours, published, thresholds, conditions, paper_counts, order, n_par),
                  poly, implied, implied_spread(implied), typical_positions(results, ours, published),
                  typical_membership(ours, published, thresholds, conditions), orders, summary, tight, scan, {})
    f.conclusion = conclusion(f)
    return f


def _names(conditions: Sequence[str]) -> str:
    c = list(conditions)
    return c[0] if len(c) == 1 else ", ".join(c[:-1]) + " and " + c[-1] if c else "none"


def _said(ok: dict[str, bool], yes: str, no: str) -> str:
    """``yes`` for the conditions where ``ok``, ``no`` for the others (full sentences, ``{which}``)."""
    good = [k for k, v in ok.items() if v]
    bad = [k for k, v in ok.items() if not v]
    if not bad:
        return yes.format(which="every condition")
    if not good:
        return no.format(which="every condition")
    return yes.format(which="the " + _names(good)) + " " + no.format(which="the " + _names(bad))


def conclusion(f: Forensics) -> dict:
    """What the forensics numbers support, from computed booleans (no typed verdict).

    Each mechanism that could explain the gap between our counts and the paper's is judged
    per condition: a *threshold reading* (the threshold giving the paper's count keeps the
    typical sets picked from that condition by their published Table 3 values); an *index
    offset* (reproduces the count while that index's Table 3 MAE stays within its
    tolerance of ``data/verdict_criteria.toml`` and no typical set stops passing Table 1;
    judged apart: no set leaves its own condition; whether the stored values decide the
    shifted count); *distinct polylines* and the *smallest count of a shared
    tightening* (within the reproduced band of ``[counts]`` of the criteria; for the
    tightening: the band reaches between the tightened and the untightened count); one *common
    sample size* (the implied sizes within the ratio of that band's limits); the *order*
    (every order gives the stored passing set).  The smallest count of any separate
    tightening that keeps the sets (``count_envelope``) is judged too.

    Parameters
    ----------
    f : Forensics
        The forensics tables.

    Returns
    -------
    dict
        Booleans per mechanism (dicts by condition name), ``any_single_explanation``
        (one mechanism explains all three counts and keeps Table 3) and ``sentences``.
    """
    from ..analysis.verdicts import REPRODUCED, count_verdict, criteria
    band = criteria()["counts"]["reproduced_ratio"]
    names = dict(zip(f.polylines["condition"], f.polylines["name"]))
    thr = {names[k]: bool(((g["own_sets_published"] == g["n_own_sets"]) & g["threshold"].notna()).any())
           for k, g in f.thresholds.groupby("condition", sort=False)}
    thr_ours = {names[k]: bool(((g["own_sets_ours"] == g["n_own_sets"]) & g["threshold"].notna()).any())
                for k, g in f.thresholds.groupby("condition", sort=False)}
    off = {names[r["condition"]]: bool(pd.notna(r["delta"]) and r["mae_after"] <= r["tolerance"]
                                       and r["n_table1_after"] >= r["n_table1_before"])
           for _, r in f.offsets.iterrows()}
    off_own = {names[r["condition"]]: bool(pd.notna(r["delta"]) and r["n_own_after"] >= r["n_own_before"])
               for _, r in f.offsets.iterrows()}
    off_exact = {names[r["condition"]]: bool(pd.notna(r["delta"]) and r["count"] == r["count_possible"])
                 for _, r in f.offsets.iterrows()}
    poly = {r["name"]: count_verdict(int(r["n_polylines"]), f.n_sets, int(r["paper_count"]))[2] == REPRODUCED
            for _, r in f.polylines.iterrows()}

    def ratio(n, r):
        return count_verdict(int(n), f.n_sets, int(r["paper_count"]))[1]

    def reaches(col):  # the paper's count lies between the tightened count and the untightened one
        return {r["name"]: bool(pd.notna(r[col]) and ratio(r[col], r) <= band[1]
                                and ratio(r["count_at_one"], r) >= band[0])
                for _, r in f.tightening.iterrows()}
    tight, envelope = reaches("count_at_min"), reaches("count_envelope")
    common_n = bool(f.implied["implied_n"].notna().all() and f.spread["ratio"] <= band[1] / band[0])
    orders_same = bool(f.orders_summary["same"])
    single = {"threshold": all(thr.values()), "offset": all(off[k] and off_own[k] for k in off),
              "polylines": all(poly.values()), "tightening": all(tight.values()), "common_n": common_n}
    sentences = [
        _said(thr, "For {which}, the threshold that gives the paper's count keeps both typical sets picked from "
              "that condition (published Table 3 values).",
              "For {which}, the threshold that gives the paper's count drops at least one of the typical sets picked "
              "from that condition (published Table 3 values)."),
        _said(off, "For {which}, the one offset of the condition's index that reproduces the count keeps that "
              "index's Table 3 error within its tolerance and every set that passed Table 1 still passing it.",
              "For {which}, the offset that reproduces the count breaks Table 3 (error beyond its tolerance or a "
              "set no longer passing Table 1)."),
        _said(off_own, "For {which}, no typical set leaves its own condition under that offset.",
              "For {which}, a typical set leaves its own condition under that offset."),
        _said(off_exact, "For {which}, the stored values decide the count at that offset.",
              "For {which}, the stored values do not decide it: designs whose other indices were never computed "
              "could enter the shifted range."),
        _said(poly, "For {which}, counting distinct discrete polylines reproduces the paper's count.",
              "For {which}, counting distinct discrete polylines does not reproduce the paper's count."),
        ("The implied sample sizes agree: one sample size would reproduce all three counts." if common_n
         else "The implied sample sizes disagree: no single sample size reproduces all three counts."),
        ("Every order of the four stages gives the same passing set." if orders_same
         else "The passing set depends on the order of the stages."),
        _said(tight, "For {which}, one shared extra tightening of the other thresholds that keeps all six typical "
              "sets passing brings the count down to the paper's.",
              "For {which}, no shared extra tightening of the other thresholds that keeps all six typical sets "
              "passing brings the count down to the paper's."),
        _said(envelope, "For {which}, cutting the other ranges to the span of the six sets reaches the paper's count.",
              "For {which}, not even cutting the other ranges to the span of the six sets reaches the paper's "
              "count."),
        ("One of these readings explains all three counts and keeps Table 3." if any(single.values())
         else "No single threshold reading, offset, polyline count, sample size or shared tightening reproduces "
              "all three counts and Table 3 at once."),
    ]
    return {"threshold_keeps_own_sets": thr, "threshold_keeps_own_sets_ours": thr_ours, "offset_keeps_table3": off,
            "offset_keeps_own_condition": off_own, "offset_count_exact": off_exact, "polylines_reproduce": poly,
            "tightening_reaches": tight, "envelope_reaches": envelope, "common_sample_size": common_n,
            "orders_same": orders_same, "single": single, "any_single_explanation": any(single.values()),
            "sentences": sentences}
