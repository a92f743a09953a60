"""The matching rules of Section 3 (Figs. 4-10), checked on our passing designs.

Each rule is one registered function of :class:`SearchEvidence` (see
:mod:`robusthunt.paper.rules.registry`).  "Small" means the intervals 1-2 of Table 2
(Min, Small), "large" 4-5 (Large, Max) (``[bins]`` of ``data/verdict_criteria.toml``);
a correlation counts when its Spearman p-value is below the criteria's significance.
"""
from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ...analysis.thresholds import SingleIndexCondition
from ...analysis.verdicts import criteria, rule_criteria
from ...names import INDEX_NAMES, INDEX_TEX, LEVELS, PARAMETER_NAMES
from ...search import discrete
from ..latex import fmt
from .registry import (
    NOT,
    PARTLY,
    REPRODUCED,
    Finding,
    counts_text,
    grade,
    negative_verdict,
    rho_text,
    rule,
    significantly_negative,
    spearman,
)
from .registry import SYMBOL as S

GROUP = "search"
COLUMN = {name: j for j, name in enumerate(PARAMETER_NAMES)}
#: interval numbers (1-5) of the named intervals of Table 2
MIN, SMALL, MEDIUM, LARGE, MAX = (LEVELS.index(level) + 1 for level in LEVELS)


def condition_groups(passed: pd.DataFrame, conditions: Sequence[SingleIndexCondition]) -> dict[int, pd.DataFrame]:
    """The designs that meet each single-index condition of Section 3.2.

    Parameters
    ----------
    passed : DataFrame
        The designs that passed Table 1 (a column per index [-]).
    conditions : sequence of SingleIndexCondition
        The conditions (each an index and its range [-]).

    Returns
    -------
    dict
        Condition number -> the rows of ``passed`` whose index lies in the condition's range
        (original index kept).
    """
    return {c.number: passed[c.passes(passed[c.index].to_numpy(float))] for c in conditions}


def interval_counts(designs: pd.DataFrame, a: str, b: str, by: str, space) -> np.ndarray:
    """Designs per interval of three parameters, as Figs. 4, 5 and 10 draw them.

    Parameters
    ----------
    designs : DataFrame
        Designs (kpx ... kncsy in the paper's units, kN/mm and kN s/m).
    a, b, by : str
        Three different design parameters (:data:`robusthunt.names.PARAMETER_NAMES`).
    space : DesignSpace
        Table 2, whose five intervals per parameter are counted in.

    Returns
    -------
    ndarray of int, shape (5, 5, 5)
        ``[k, i, j]``: designs in interval ``k + 1`` of ``by``, ``i + 1`` of ``a`` and
        ``j + 1`` of ``b`` (zeros included).
    """
    t = discrete.count_table(designs, a, b, by=by, long=True, space=space)
    return t["count"].to_numpy().reshape(5, 5, 5)


@dataclasses.dataclass
class SearchEvidence:
    """What the Section 3 rules are checked on.

    Parameters
    ----------
    passed : pd.DataFrame
        The designs that passed Table 1 (kpx ... kncsy in the paper's units, the indices).
    conditions : Sequence[SingleIndexCondition]
        The three single-index conditions of Section 3.2.
    space : DesignSpace
        Table 2, whose intervals define Min ... Max.
    """

    passed: pd.DataFrame
    conditions: Sequence[SingleIndexCondition]
    space: object

    def interval_numbers(self, designs: pd.DataFrame) -> np.ndarray:
        """(n, 6) interval numbers 1-5 of ``designs``.

        Parameters
        ----------
        designs : pd.DataFrame
            Designs with the columns kpx ... kncsy, paper units.

        Returns
        -------
        np.ndarray
            Shape (n, 6), interval numbers 1-5.
        """
        if not len(designs):
            return np.zeros((0, 6), int)
        return self.space.bins(designs[list(PARAMETER_NAMES)].to_numpy(float))

    @functools.cached_property
    def intervals(self) -> np.ndarray:
        """Interval numbers of the passing designs."""
        return self.interval_numbers(self.passed)

    def interval_of(self, name: str, intervals: np.ndarray | None = None) -> np.ndarray:
        """The interval numbers of one parameter (of the passing designs by default).

        Parameters
        ----------
        name : str
            The parameter.
        intervals : np.ndarray | None, default None
            Interval numbers, shape (n, 6); ``None`` for those of the passing designs.

        Returns
        -------
        np.ndarray
            Shape (n,).
        """
        return (self.intervals if intervals is None else intervals)[:, COLUMN[name]]

    def designs_per_interval(self, name: str) -> np.ndarray:
        """Number of passing designs in each interval 1-5 of ``name``.

        Parameters
        ----------
        name : str
            The parameter.

        Returns
        -------
        np.ndarray
            Shape (5,), counts of intervals 1-5.
        """
        col = self.interval_of(name)
        return np.array([(col == k).sum() for k in range(1, 6)])

    @functools.cached_property
    def groups(self) -> dict[int, pd.DataFrame]:
        """Condition number -> the passing designs that meet it (:func:`condition_groups`)."""
        return condition_groups(self.passed, self.conditions)

    def group(self, number: int) -> tuple[pd.DataFrame, np.ndarray]:
        """The designs of one condition and their interval numbers.

        Parameters
        ----------
        number : int
            The condition's number (1, 2, 3).

        Returns
        -------
        designs : pd.DataFrame
            The passing designs that meet it.
        intervals : np.ndarray
            Their interval numbers, shape (n, 6).
        """
        designs = self.groups.get(number, self.passed.iloc[:0])
        return designs, self.interval_numbers(designs)

    @functools.cached_property
    def medians(self) -> dict[int, dict[str, float]]:
        """Condition number -> index -> median among its designs (NaN if none)."""
        return {k: {i: float(np.median(g[i])) if len(g) else math.nan for i in INDEX_NAMES}
                for k, g in self.groups.items()}

    def medians_text(self, index: str) -> str:
        """The medians of one index, First, Second, Third.

        Parameters
        ----------
        index : str
            The index name.

        Returns
        -------
        str
            E.g. ``"-0.312, -0.281, -0.276"``.
        """
        return ", ".join(f"{fmt(self.medians[k][index], 3)}" for k in sorted(self.medians))

    @property
    def every_condition_has_designs(self) -> bool:
        """Whether each of the three conditions has at least one passing design."""
        return all(len(self.groups.get(k, ())) for k in (1, 2, 3))


def share(mask: np.ndarray) -> float:
    """The fraction of True in ``mask`` (NaN when empty).

    Parameters
    ----------
    mask : np.ndarray
        Boolean array.

    Returns
    -------
    float
        The fraction.
    """
    return float(np.mean(mask)) if len(mask) else math.nan


def small(intervals: np.ndarray) -> np.ndarray:
    """Mask of interval numbers up to the criteria's ``small_max`` (``data/verdict_criteria.toml``).

    Parameters
    ----------
    intervals : np.ndarray
        Interval numbers 1-5.

    Returns
    -------
    np.ndarray
        Boolean mask, same shape.
    """
    return intervals <= criteria()["bins"]["small_max"]


def large(intervals: np.ndarray) -> np.ndarray:
    """Mask of interval numbers from the criteria's ``large_min`` (``data/verdict_criteria.toml``).

    Parameters
    ----------
    intervals : np.ndarray
        Interval numbers 1-5.

    Returns
    -------
    np.ndarray
        Boolean mask, same shape.
    """
    return intervals >= criteria()["bins"]["large_min"]


def both_decrease(designs: pd.DataFrame, x: str, ys: Sequence[str], suffix: str) -> Finding:
    """"As x increases, both ys decrease": Spearman ρ of x with each y, graded on how many
    are significantly negative.

    Parameters
    ----------
    designs : pd.DataFrame
        The designs (parameter columns).
    x : str
        The parameter that increases.
    ys : Sequence[str]
        The parameters expected to decrease.
    suffix : str
        Text appended to the finding.

    Returns
    -------
    Finding
        The rank correlations (LaTeX text) and the verdict.
    """
    correlations = [spearman(designs[x], designs[y]) if len(designs) else (math.nan, math.nan) for y in ys]
    evidence = "; ".join(rho_text(S[x], S[y], rho, p, len(designs)) for y, (rho, p) in zip(ys, correlations))
    return Finding(evidence + suffix, grade(sum(significantly_negative(rho, p) for rho, p in correlations), len(ys)))


def interval_trend(ev: SearchEvidence, name: str, peak: int, rising: bool) -> Finding:
    """Designs per interval of ``name``: the most in interval ``peak``, and the count never
    decreasing (``rising``) or never increasing with the interval; graded on the two.

    Parameters
    ----------
    ev : SearchEvidence
        The evidence.
    name : str
        The parameter.
    peak : int
        The interval expected to hold the most designs (1-5).
    rising : bool
        Whether the count is expected never to decrease with the interval (else never to increase).

    Returns
    -------
    Finding
        The counts per interval (LaTeX text) and the verdict.
    """
    counts = ev.designs_per_interval(name)
    largest_at_peak = int(np.argmax(counts)) == peak - 1 if counts.sum() else False
    steps = np.diff(counts)
    monotone = bool(np.all(steps >= 0) if rising else np.all(steps <= 0))
    return Finding(rf"designs per {S[name]} interval 1--5: {counts_text(counts)}; largest in {LEVELS[peak - 1]}: "
                   f"{fmt(largest_at_peak)}; never {'decreasing' if rising else 'increasing'}: {fmt(monotone)}.",
                   grade(largest_at_peak + monotone, 2))


def correlation_within(designs: pd.DataFrame, mask: np.ndarray, a: str, b: str, where: str) -> Finding:
    """Spearman ρ of a and b among the ``mask`` designs, expected negative.

    Parameters
    ----------
    designs : pd.DataFrame
        The designs (parameter columns).
    mask : np.ndarray
        Which of them are counted.
    a : str
        First parameter.
    b : str
        Second parameter.
    where : str
        Text describing the subset, appended to the finding.

    Returns
    -------
    Finding
        Spearman ρ and its p-value (LaTeX text) and the verdict.
    """
    n = int(mask.sum())
    rho, p = spearman(designs[a][mask], designs[b][mask]) if n else (math.nan, math.nan)
    return Finding(rho_text(S[a], S[b], rho, p, n) + where, negative_verdict(rho, p))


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
