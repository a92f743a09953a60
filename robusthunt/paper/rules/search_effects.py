"""The matching rules of Sections 3.1-3.2 (Figs. 4-6): the effect of single parameters
(kncsx, csy) on the passing designs, and the three single-index conditions compared.

Each rule is one registered function of
:class:`~robusthunt.paper.rules.search_evidence.SearchEvidence` (see
:mod:`robusthunt.paper.rules.registry`); they register in the paper's order, before those
of :mod:`robusthunt.paper.rules.search`.
"""
from __future__ import annotations

import math

from ...analysis.verdicts import rule_criteria
from ...names import INDEX_TEX
from ..latex import fmt
from .registry import (
    NOT,
    PARTLY,
    REPRODUCED,
    Finding,
    grade,
    negative_verdict,
    rho_text,
    rule,
    spearman,
)
from .registry import SYMBOL as S
from .search_evidence import (
    GROUP,
    MAX,
    MEDIUM,
    MIN,
    SMALL,
    SearchEvidence,
    both_decrease,
    correlation_within,
    interval_trend,
)


# ------------------------------------------------------------------------ Fig. 4: kncsx
@rule("kncsxFewer", GROUP, "3.1, Fig. 4",
      rf"Most passing designs have {S['kncsx']} in Min; the larger {S['kncsx']}, the fewer.",
      "the Min interval holds the most designs, and the count never increases with the interval")
def kncsx_fewer(ev: SearchEvidence) -> Finding:
    """Section 3.1, Fig. 4: the fewer designs the larger kncsx (most in Min).

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    return interval_trend(ev, "kncsx", MIN, rising=False)


@rule("kncsxMinEverywhere", GROUP, "3.1, Fig. 4",
      rf"With {S['kncsx']} in Min, passing designs appear whatever {S['kpx']} and {S['csx']}.",
      "the number of (kpx, csx) interval pairs holding a design with kncsx in Min")
def kncsx_min_everywhere(ev: SearchEvidence) -> Finding:
    """Section 3.1, Fig. 4: with kncsx in Min, passing designs in every (kpx, csx) interval pair.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    c = rule_criteria("kncsxMinEverywhere")
    in_min = ev.interval_of("kncsx") == MIN
    pairs = set(zip(ev.interval_of("kpx")[in_min], ev.interval_of("csx")[in_min]))
    verdict = REPRODUCED if len(pairs) == c["reproduced_pairs"] else PARTLY if len(pairs) >= c["partly_pairs"] else NOT
    return Finding(rf"{len(pairs)} of the 25 ({S['kpx']}, {S['csx']}) interval pairs hold a passing design "
                   rf"with {S['kncsx']} in Min (reproduced: {c['reproduced_pairs']}; partly: $\geq$ "
                   rf"{c['partly_pairs']}).", verdict)


@rule("kncsxLongitudinal", GROUP, "3.1, Fig. 4",
      rf"As {S['kncsx']} increases, {S['kpx']} and {S['csx']} must decrease.",
      "both rank correlations with kncsx significantly negative")
def kncsx_longitudinal(ev: SearchEvidence) -> Finding:
    """Section 3.1, Fig. 4: as kncsx increases, kpx and csx decrease.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    return both_decrease(ev.passed, "kncsx", ("kpx", "csx"), " (both negative: reproduced).")


@rule("kncsxMedium", GROUP, "3.1, Fig. 4",
      rf"With {S['kncsx']} in Medium, a larger {S['csx']} needs a smaller {S['kpx']}, and vice versa.",
      "rank correlation of kpx and csx significantly negative (negative: partly)")
def kncsx_medium(ev: SearchEvidence) -> Finding:
    """Section 3.1, Fig. 4: with kncsx in Medium, kpx and csx negatively correlated.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    return correlation_within(ev.passed, ev.interval_of("kncsx") == MEDIUM, "kpx", "csx",
                              rf" among designs with {S['kncsx']} in Medium.")


# ------------------------------------------------------------------------ Fig. 5: csy
@rule("csyMore", GROUP, "3.1, Fig. 5", rf"The larger {S['csy']}, the more passing designs.",
      "the Max interval holds the most designs, and the count never decreases with the interval")
def csy_more(ev: SearchEvidence) -> Finding:
    """Section 3.1, Fig. 5: the larger csy, the more passing designs.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    return interval_trend(ev, "csy", MAX, rising=True)


@rule("csySmall", GROUP, "3.1, Fig. 5",
      rf"With {S['csy']} in Small, {S['kpx']} and {S['kpy']} are negatively correlated.",
      "rank correlation of kpx and kpy significantly negative (negative: partly)")
def csy_small(ev: SearchEvidence) -> Finding:
    """Section 3.1, Fig. 5: with csy in Small, kpx and kpy negatively correlated.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    return correlation_within(ev.passed, ev.interval_of("csy") == SMALL, "kpx", "kpy",
                              rf" among designs with {S['csy']} in Small.")


@rule("lowVsLambda", GROUP, "3.2", r"$\zeta_{low}$ and $\mathrm{std}(\zeta_\lambda)$ conflict: designs "
      r"more stable at low conicity are more sensitive to conicity.",
      "rank correlation of zeta_low and std_lambda significantly negative (negative: partly)")
def low_vs_lambda(ev: SearchEvidence) -> Finding:
    """Section 3.2: ζ_low and std(ζ_λ) conflict (negative rank correlation).

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    p = ev.passed
    rho, pval = spearman(p["zeta_low"], p["std_lambda"]) if len(p) else (math.nan, math.nan)
    return Finding(rho_text(INDEX_TEX["zeta_low"], INDEX_TEX["std_lambda"], rho, pval, len(p))
                   + " among the passing designs (expected negative).", negative_verdict(rho, pval))


# ------------------------------------------------------------------------ Section 3.2, Fig. 6
@rule("firstMostStable", GROUP, "3.2, Fig. 6",
      r"The First Condition has the smallest $\zeta_{low}$ and $\zeta_{norm}$.",
      "the First Condition's medians of zeta_low and zeta_norm below the other two")
def first_most_stable(ev: SearchEvidence) -> Finding | None:
    """Section 3.2, Fig. 6: the First Condition has the smallest ζ_low and ζ_norm (medians).

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding | None
        What was found and the verdict; ``None`` where the rule does not apply to this run.
    """
    if not ev.every_condition_has_designs:
        return None
    m = ev.medians
    holds = [m[1][i] < min(m[2][i], m[3][i]) for i in ("zeta_low", "zeta_norm")]
    return Finding(rf"medians (First, Second, Third): {INDEX_TEX['zeta_low']} {ev.medians_text('zeta_low')}; "
                   rf"{INDEX_TEX['zeta_norm']} {ev.medians_text('zeta_norm')}.", grade(sum(holds), 2))


@rule("firstLeastRobust", GROUP, "3.2, Fig. 6",
      r"The First Condition has larger $\mathrm{std}(\zeta_{par})$ and (especially) $\mathrm{std}(\zeta_\lambda)$ "
      "than the other two.",
      "the First Condition's median std_par above one other, its median std_lambda above both")
def first_least_robust(ev: SearchEvidence) -> Finding | None:
    """Section 3.2, Fig. 6: the First Condition has the larger std(ζ_par) and std(ζ_λ) (medians).

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding | None
        What was found and the verdict; ``None`` where the rule does not apply to this run.
    """
    if not ev.every_condition_has_designs:
        return None
    m = ev.medians
    holds = [m[1]["std_par"] > min(m[2]["std_par"], m[3]["std_par"]),
             m[1]["std_lambda"] > max(m[2]["std_lambda"], m[3]["std_lambda"])]
    return Finding(rf"medians (First, Second, Third): {INDEX_TEX['std_par']} {ev.medians_text('std_par')}; "
                   rf"{INDEX_TEX['std_lambda']} {ev.medians_text('std_lambda')}.", grade(sum(holds), 2))


@rule("thirdMostRobust", GROUP, "3.2, Fig. 6", r"The Third Condition has the smallest $\mathrm{std}(\zeta_\lambda)$.",
      "the Third Condition's median std_lambda below the other two")
def third_most_robust(ev: SearchEvidence) -> Finding | None:
    """Section 3.2, Fig. 6: the Third Condition has the smallest std(ζ_λ) (medians).

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding | None
        What was found and the verdict; ``None`` where the rule does not apply to this run.
    """
    if not ev.every_condition_has_designs:
        return None
    m = ev.medians
    holds = m[3]["std_lambda"] < min(m[1]["std_lambda"], m[2]["std_lambda"])
    return Finding(rf"medians of {INDEX_TEX['std_lambda']} (First, Second, Third): {ev.medians_text('std_lambda')}.",
                   REPRODUCED if holds else NOT)


@rule("secondVsThird", GROUP, "3.2, Fig. 6",
      r"Second and Third Conditions have similar $\zeta_{low}$ and $\mathrm{std}(\zeta_\lambda)$; the "
      r"Second has the better $\zeta_{norm}$.",
      "medians of zeta_low and std_lambda within the criteria's 'similar' distance; Second's zeta_norm lower")
def second_vs_third(ev: SearchEvidence) -> Finding | None:
    """Section 3.2, Fig. 6: Second and Third similar in ζ_low and std(ζ_λ), Second better in ζ_norm.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding | None
        What was found and the verdict; ``None`` where the rule does not apply to this run.
    """
    if not ev.every_condition_has_designs:
        return None
    c = rule_criteria("secondVsThird")
    diff = {i: ev.medians[2][i] - ev.medians[3][i] for i in ("zeta_low", "std_lambda", "zeta_norm")}
    similar = [abs(diff["zeta_low"]) <= c["similar_zeta_low"], abs(diff["std_lambda"]) <= c["similar_std_lambda"]]
    better = diff["zeta_norm"] < 0
    return Finding(rf"median differences (Second $-$ Third): {INDEX_TEX['zeta_low']} "
                   f"{fmt(diff['zeta_low'], 3, signed=True)}, {INDEX_TEX['std_lambda']} "
                   f"{fmt(diff['std_lambda'], 3, signed=True)}, {INDEX_TEX['zeta_norm']} "
                   f"{fmt(diff['zeta_norm'], 3, signed=True)} (similar: within {fmt(c['similar_zeta_low'], 2)} "
                   f"and {fmt(c['similar_std_lambda'], 2)}).", grade(sum(similar) + better, 3))


@rule("conditionsCompared", GROUP, "3.2, Fig. 6", "Comparisons of the three conditions (Fig. 6).",
      "stands for the four rules above when a condition has no designs (not reproduced)")
def conditions_compared(ev: SearchEvidence) -> Finding | None:
    """Section 3.2, Fig. 6: stands for the four comparisons when a condition has no designs.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding | None
        What was found and the verdict; ``None`` where the rule does not apply to this run.
    """
    if ev.every_condition_has_designs:
        return None
    return Finding("a condition has no designs in this run: "
                   + ", ".join(f"{k}: {len(g)}" for k, g in ev.groups.items()), NOT)
