"""The matching rules of Sections 3.3-3.5 (Figs. 7-10), the parameters each single-index
condition needs, and :func:`rule_checks_search`, which checks every rule of Section 3.

Each rule is one registered function of
:class:`~robusthunt.paper.rules.search_evidence.SearchEvidence` (see
:mod:`robusthunt.paper.rules.registry`); the rules of Sections 3.1-3.2 live in
:mod:`robusthunt.paper.rules.search_effects`, imported first so that the registry keeps
the paper's order.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ...analysis.thresholds import SingleIndexCondition
from ...analysis.verdicts import rule_criteria
from ...names import PARAMETER_NAMES
from ..latex import fmt
from . import search_effects  # noqa: F401  (registers the rules of Sections 3.1-3.2 first)
from .registry import (
    NOT,
    PARTLY,
    REPRODUCED,
    Finding,
    counts_text,
    rule,
)
from .registry import SYMBOL as S
from .search_evidence import (
    GROUP,
    MIN,
    SearchEvidence,
    both_decrease,
    correlation_within,
    large,
    share,
    small,
)


# ------------------------------------------------------------------------ Section 3.3 (First Condition)
@rule("firstCsyKncsx", GROUP, "3.3, Fig. 7",
      rf"Low-conicity stability needs a larger {S['csy']} (p4) and a smaller {S['kncsx']} (p5).",
      "shares of the First Condition's designs with csy large and kncsx small both at least the criterion")
def first_csy_kncsx(ev: SearchEvidence) -> Finding:
    """Section 3.3, Fig. 7: low-conicity stability needs a large csy and a small kncsx.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    c = rule_criteria("firstCsyKncsx")
    designs, intervals = ev.group(1)
    csy_large = share(large(ev.interval_of("csy", intervals)))
    kncsx_small = share(small(ev.interval_of("kncsx", intervals)))
    met = sum(x >= c["reproduced_share"] for x in (csy_large, kncsx_small) if math.isfinite(x))
    verdict = (REPRODUCED if met == 2 else
               PARTLY if met == 1 or (min(csy_large, kncsx_small) > c["partly_share"]) else NOT)
    return Finding(rf"of {len(designs)} designs: {fmt(100 * csy_large, 0)}\,\% have {S['csy']} large, "
                   rf"{fmt(100 * kncsx_small, 0)}\,\% {S['kncsx']} small (reproduced: both $\geq$ "
                   rf"{fmt(100 * c['reproduced_share'], 0)}\,\%).", verdict)


@rule("firstKpxKpy", GROUP, "3.3, Fig. 7",
      rf"In the First Condition {S['kpx']} and {S['kpy']} are negatively correlated.",
      "rank correlation of kpx and kpy significantly negative (negative: partly)")
def first_kpx_kpy(ev: SearchEvidence) -> Finding:
    """Section 3.3, Fig. 7: in the First Condition kpx and kpy are negatively correlated.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    designs, _ = ev.group(1)
    return correlation_within(designs, np.ones(len(designs), bool), "kpx", "kpy", ".")


# ------------------------------------------------------------------------ Section 3.4 (Second Condition)
@rule("secondTwoTypes", GROUP, "3.4, Fig. 8",
      rf"Two matching types ensure parameter robustness: large {S['csx']} with small {S['csy']} and "
      rf"{S['kpx']}; or large {S['csy']} with small {S['csx']} and {S['kncsx']}.",
      "both types present and together at least the criterion's share of the Second Condition's designs")
def second_two_types(ev: SearchEvidence) -> Finding:
    """Section 3.4, Fig. 8: the two matching types of parameter robustness.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    c = rule_criteria("secondTwoTypes")
    designs, intervals = ev.group(2)
    kpx, csx, csy, kncsx = (ev.interval_of(n, intervals) for n in ("kpx", "csx", "csy", "kncsx"))
    first_type = large(csx) & small(csy) & small(kpx)
    second_type = large(csy) & small(csx) & small(kncsx)
    together = share(first_type | second_type)
    present = first_type.any() and second_type.any()
    verdict = (REPRODUCED if present and together >= c["reproduced_share"] else
               PARTLY if present and together >= c["partly_share"] else NOT)
    return Finding(rf"of {len(designs)} designs, {int(first_type.sum())} are of the first type and "
                   rf"{int(second_type.sum())} of the second ({fmt(100 * together, 0)}\,\% together; random "
                   rf"designs: {fmt(100 * c['random_share'], 0)}\,\%; reproduced: both present and $\geq$ "
                   rf"{fmt(100 * c['reproduced_share'], 0)}\,\%).", verdict)


@rule("secondKncsy", GROUP, "3.4, Fig. 8", rf"{S['kncsy']} has no obvious effect on parameter robustness "
      "(its distribution is roughly symmetric).",
      "a chi-square test does not reject a uniform spread over the intervals (mean interval near the middle: partly)")
def second_kncsy(ev: SearchEvidence) -> Finding:
    """Section 3.4, Fig. 8: kncsy has no obvious effect on parameter robustness.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    c = rule_criteria("secondKncsy")
    _, intervals = ev.group(2)
    column = ev.interval_of("kncsy", intervals)
    counts = np.array([(column == k).sum() for k in range(1, 6)])
    if counts.sum() < c["min_designs"]:
        return Finding(f"only {int(counts.sum())} designs.", NOT)
    from scipy import stats
    p_uniform = float(stats.chisquare(counts).pvalue)
    mean_interval = float(np.sum(counts * np.arange(1, 6)) / counts.sum())
    verdict = (REPRODUCED if p_uniform >= c["p_value"] else
               PARTLY if abs(mean_interval - c["middle_interval"]) <= c["mean_interval_tolerance"] else NOT)
    return Finding(rf"designs per {S['kncsy']} interval: {counts_text(counts)}; $\chi^2$ test of a uniform spread "
                   rf"$p$ = {fmt(p_uniform, 3)}; mean interval {fmt(mean_interval, 2)}.", verdict)


# ------------------------------------------------------------------------ Section 3.5 (Third Condition)
@rule("thirdCsxMin", GROUP, "3.5, Fig. 9", rf"Conicity robustness needs {S['csx']} in Min.",
      "share of the Third Condition's designs with csx in Min")
def third_csx_min(ev: SearchEvidence) -> Finding:
    """Section 3.5, Fig. 9: conicity robustness needs csx in Min.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    c = rule_criteria("thirdCsxMin")
    designs, intervals = ev.group(3)
    in_min = share(ev.interval_of("csx", intervals) == MIN)
    verdict = REPRODUCED if in_min >= c["reproduced_share"] else PARTLY if in_min >= c["partly_share"] else NOT
    return Finding(rf"{fmt(100 * in_min, 0)}\,\% of {len(designs)} designs have {S['csx']} in Min "
                   rf"(reproduced: $\geq$ {fmt(100 * c['reproduced_share'], 0)}\,\%; partly: $\geq$ "
                   rf"{fmt(100 * c['partly_share'], 0)}\,\%).", verdict)


@rule("thirdOthersFree", GROUP, "3.5, Fig. 9",
      rf"With {S['csx']} in Min the other five parameters may lie in any of the five intervals.",
      "how many of the other five parameters occupy all five intervals among those designs")
def third_others_free(ev: SearchEvidence) -> Finding:
    """Section 3.5, Fig. 9: with csx in Min the other five parameters may lie in any interval.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    c = rule_criteria("thirdOthersFree")
    _, intervals = ev.group(3)
    csx_min = intervals[ev.interval_of("csx", intervals) == MIN] if len(intervals) else intervals
    everywhere = [n for n in PARAMETER_NAMES
                  if n != "csx" and len(csx_min) and len(set(ev.interval_of(n, csx_min))) == 5]
    verdict = REPRODUCED if len(everywhere) == 5 else PARTLY if len(everywhere) >= c["partly_parameters"] else NOT
    return Finding(rf"{len(everywhere)} of the other 5 parameters occupy all five intervals among the "
                   rf"{len(csx_min)} designs with {S['csx']} in Min (partly: $\geq$ {c['partly_parameters']}).",
                   verdict)


@rule("thirdKncsx", GROUP, "3.5, Fig. 10",
      rf"For conicity robustness, as {S['kncsx']} increases {S['kpx']} and {S['csy']} must decrease.",
      "both rank correlations with kncsx significantly negative among the Third Condition's designs")
def third_kncsx(ev: SearchEvidence) -> Finding:
    """Section 3.5, Fig. 10: for conicity robustness, as kncsx increases kpx and csy decrease.

    Parameters
    ----------
    ev : SearchEvidence
        The passing designs, the conditions and Table 2.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    designs, _ = ev.group(3)
    return both_decrease(designs, "kncsx", ("kpx", "csy"), ".")


def rule_checks_search(passed: pd.DataFrame, conditions: Sequence[SingleIndexCondition], space) -> list:
    """The matching rules of Sections 3.1-3.5 checked on our passing designs.

    Parameters
    ----------
    passed : DataFrame
        The designs that passed Table 1 (kpx ... kncsy in the paper's units, the indices [-]).
    conditions : sequence of SingleIndexCondition
        The three single-index conditions of Section 3.2.
    space : DesignSpace
        Table 2, whose intervals define Min ... Max.

    Returns
    -------
    list of RuleCheck
        One per registered Section 3 rule that applies, in the paper's order.
    """
    from .registry import run_group
    return run_group(GROUP, SearchEvidence(passed, conditions, space))
