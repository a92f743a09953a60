"""Notebook 05 (beyond the paper): its statements, verdicts and LaTeX tables.

The paper's statements that Sobol' indices (:mod:`robusthunt.beyond.gsa`) and NSGA-II against the
DOE (:mod:`robusthunt.beyond.moo`) can test are checked here as :class:`~.rules.RuleCheck` rows
(written with :func:`~.tables.rules_report_tex`).
Verdicts: :data:`CONSISTENT`, :data:`NOT_CONSISTENT`, :data:`INCONCLUSIVE`, with the
criteria of ``[beyond]`` in ``data/verdict_criteria.toml``.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from ..analysis.verdicts import criteria
from ..names import INDEX_TEX, PARAMETER_TEX
from .latex import fmt, latex_table
from .rules import RuleCheck

CONSISTENT, NOT_CONSISTENT, INCONCLUSIVE = "consistent", "not consistent", "inconclusive"


def _st(g: pd.DataFrame, p: str) -> str:
    r = g.loc[p]
    return f"{PARAMETER_TEX[p]} {fmt(r['ST'], 2)} $\\pm$ {fmt(r['ST_conf'], 2)}"


def _ranked(sobol: pd.DataFrame, output: str) -> pd.DataFrame:
    return sobol[sobol["output"] == output].set_index("parameter").sort_values("ST", ascending=False)


def _above(g: pd.DataFrame, a: Sequence[str], b: Sequence[str]) -> bool:
    """Every ST interval of ``a`` lies wholly above every one of ``b``."""
    lo = min(g.loc[p, "ST"] - g.loc[p, "ST_conf"] for p in a)
    hi = max(g.loc[p, "ST"] + g.loc[p, "ST_conf"] for p in b)
    return bool(lo > hi)


def gsa_checks(sobol: pd.DataFrame) -> list[RuleCheck]:
    """The Third Condition (c_sx drives std ζ_λ) and the First (c_sy, k_ncsx drive ζ_low).

    Parameters
    ----------
    sobol : pd.DataFrame
        Sobol' indices (:func:`robusthunt.beyond.gsa.vehicle_sobol`).

    Returns
    -------
    list[RuleCheck]
        The two checks.
    """
    out = []
    g = _ranked(sobol, "std_lambda")
    order = list(g.index)
    rank = order.index("csx") + 1
    others = [p for p in order if p != "csx"]
    if rank == 1:
        verdict = CONSISTENT if _above(g, ["csx"], others) else INCONCLUSIVE
    else:
        verdict = NOT_CONSISTENT if _above(g, [order[0]], ["csx"]) else INCONCLUSIVE
    out.append(RuleCheck(
        "gsa-third", "Sec. 3.5", rf"Conicity robustness needs {PARAMETER_TEX['csx']} in Min: then "
        rf"{PARAMETER_TEX['csx']} should carry most of the variance of {INDEX_TEX['std_lambda']}.",
        rf"$S_T$: {_st(g, 'csx')} (rank {rank} of {len(order)}); largest other: {_st(g, others[0])}.", verdict))
    g = _ranked(sobol, "zeta_low")
    order = list(g.index)
    pair, rest = ["csy", "kncsx"], [p for p in order if p not in ("csy", "kncsx")]
    top2 = set(order[:2]) == set(pair)
    if top2:
        verdict = CONSISTENT if _above(g, pair, rest) else INCONCLUSIVE
    else:
        verdict = NOT_CONSISTENT if _above(g, [order[0], order[1]], pair) else INCONCLUSIVE
    out.append(RuleCheck(
        "gsa-first", "Sec. 3.3", rf"Low-conicity stability needs a larger {PARAMETER_TEX['csy']} and a smaller "
        rf"{PARAMETER_TEX['kncsx']}: then these two should carry most of the variance of {INDEX_TEX['zeta_low']}.",
        rf"$S_T$: {_st(g, 'csy')}, {_st(g, 'kncsx')}; the two largest: "
        rf"{', '.join(PARAMETER_TEX[p] for p in order[:2])}; next: {_st(g, rest[0])}.", verdict))
    return out


def ga_checks(etk: Mapping[str, Mapping[str, Mapping[str, float]]], correlations: pd.DataFrame,
              budget: int) -> list[RuleCheck]:
    """The Introduction's claim that a GA misses the matching relationships a DOE captures.

    ``etk``: {condition name: {"NSGA-II"/"DOE": :func:`robusthunt.beyond.moo_compare.summarise_runs`}};
    ``correlations``: of :func:`robusthunt.beyond.moo_compare.matching_rules_compare`.

    Parameters
    ----------
    etk : Mapping[str, Mapping[str, Mapping[str, float]]]
        Condition name → ``"NSGA-II"``/``"DOE"`` → :func:`robusthunt.beyond.moo_compare.summarise_runs`.
    correlations : pd.DataFrame
        The ``correlations`` of :func:`robusthunt.beyond.moo_compare.matching_rules_compare`.
    budget : int
        Evaluations per run.

    Returns
    -------
    list[RuleCheck]
        The checks.
    """
    c = criteria()["beyond"]
    faster = [bool(s["NSGA-II"]["max"] < s["DOE"]["min"]) for s in etk.values()]
    slower = [bool(s["NSGA-II"]["min"] > s["DOE"]["max"]) for s in etk.values()]
    reached = sum(s["NSGA-II"]["n_reached"] for s in etk.values())
    runs = sum(s["NSGA-II"]["n_runs"] for s in etk.values())
    verdict = NOT_CONSISTENT if all(faster) else CONSISTENT if all(slower) else INCONCLUSIVE
    out = [RuleCheck(
        "ga-finds", "Sec. 1", "A DOE suits the matching analysis better than a GA, which searches the optimum.",
        rf"On the same budget ({fmt(budget)} designs a run), every NSGA-II seed reached K before every DOE seed "
        rf"for {sum(faster)} of {len(faster)} conditions, every DOE seed before every NSGA-II seed for "
        rf"{sum(slower)}; NSGA-II reached K in {reached} of {runs} (condition, seed) runs.", verdict)]
    sig = correlations[correlations["doe_significant"]]
    share = float(sig["same_sign"].mean()) if len(sig) else math.nan
    if not len(sig):
        verdict = INCONCLUSIVE
    else:
        verdict = (NOT_CONSISTENT if share >= c["same_sign_high"] else CONSISTENT if share <= c["same_sign_low"]
                   else INCONCLUSIVE)
    out.append(RuleCheck(
        "ga-matching", "Sec. 1", "A GA may neglect the matching relationships of the secondary parameters.",
        rf"Of the {len(sig)} parameter pairs with a significant rank correlation among the DOE's feasible designs, "
        rf"{int(sig['same_sign'].sum())} keep its sign among NSGA-II's ("
        + (fmt(100 * share, 0) + r"\,\%" if len(sig) else "n/a") + ").", verdict))
    return out


def sobol_tex(sobol: pd.DataFrame, conf_level: float) -> str:
    """S1 and ST with their bootstrap half-widths, one row per parameter, a column pair per index.

    Parameters
    ----------
    sobol : pd.DataFrame
        Sobol' indices.
    conf_level : float
        Confidence level of the half-widths.

    Returns
    -------
    str
        The LaTeX table.
    """
    outs = list(dict.fromkeys(sobol["output"]))
    g = sobol.set_index(["output", "parameter"])
    head = [["", *[rf"\multicolumn{{2}}{{c}}{{{INDEX_TEX[o]}}}" for o in outs]],
            ["Parameter", *[r"$S_1$", r"$S_T$"] * len(outs)]]

    def cell(o, p, k):
        return rf"{fmt(g.loc[(o, p), k], 2)}\,$\pm$\,{fmt(g.loc[(o, p), k + '_conf'], 2)}"

    rows = [[PARAMETER_TEX[p], *[cell(o, p, k) for o in outs for k in ("S1", "ST")]]
            for p in dict.fromkeys(sobol["parameter"])]
    return latex_table(head, rows, "l" + "rr" * len(outs), size=r"\scriptsize", label="tab:beyond-sobol",
                       caption=rf"Sobol' indices over the Table 2 box (first order $S_1$, total $S_T$) "
                               rf"$\pm$ the half-width of the {fmt(100 * conf_level, 0)}\,\% bootstrap interval.")


def std_par_check_tex(summaries: Mapping[int, Mapping[str, float]], cuts: Sequence[float], n_designs: int) -> str:
    """The reduced-vs-full std(ζ_par) check, one row per reduced sample size.

    Parameters
    ----------
    summaries : Mapping[int, Mapping[str, float]]
        Reduced sample size → summary of :func:`robusthunt.beyond.gsa.compare_std_par_samples`.
    cuts : Sequence[float]
        The std(ζ_par) cut-offs.
    n_designs : int
        Designs of the check.

    Returns
    -------
    str
        The LaTeX table.
    """
    rows = [[fmt(n), fmt(s["full"]), fmt(s["spearman"], 3), fmt(s["max_abs_diff"], 4), fmt(100 * s["rel_rmse"], 1),
             *[fmt(100 * s[f"agreement_{t:g}"], 0) for t in cuts]] for n, s in summaries.items()]
    return latex_table(["Reduced", "Full", "Spearman", "max $|\\Delta|$", r"rel.\ RMS (\%)",
                        *[rf"same verdict at {fmt(t, 3)} (\%)" for t in cuts]], rows, "rrrrr" + "r" * len(cuts),
                       caption=rf"std($\zeta_{{par}}$) with reduced perturbation samples against the full sample "
                               rf"on the same {fmt(n_designs)} designs.", label="tab:beyond-std-par-check",
                       size=r"\footnotesize")


def runs_tex(run_table: pd.DataFrame, conditions: Sequence[str]) -> str:
    """One row per run: evaluations, eigen-solves, distinct feasible designs and per condition.

    Parameters
    ----------
    run_table : pd.DataFrame
        The table of :func:`robusthunt.paper.beyond_report.run_table`.
    conditions : Sequence[str]
        The condition names.

    Returns
    -------
    str
        The LaTeX table.
    """
    rows = [[r["run"], fmt(int(r["evaluations"])), fmt(int(r["eigen_solves"])), fmt(int(r["distinct_feasible"])),
             *[fmt(int(r[c])) for c in conditions], fmt(float(r["seconds"]), 0)] for _, r in run_table.iterrows()]
    return latex_table(["Run", "Evaluations", "Eigen-solves", "Feasible", *[c.split()[0] for c in conditions],
                        "Time (s)"], rows, "lrrrrrrr", label="tab:beyond-runs", size=r"\footnotesize",
                       caption="Each NSGA-II and DOE run on the same budget: distinct feasible designs (all "
                               "Table 1 ranges) and distinct designs of each Section 3.2 condition found.")


def etk_text(v: float) -> str:
    """Evaluations to K as text: an integer, or "not reached" (a median over seeds that did not).

    Parameters
    ----------
    v : float
        A median of evaluations to K (inf: not reached).

    Returns
    -------
    str
        The text.
    """
    return "not reached" if not np.isfinite(v) else fmt(int(v))
