"""The evidence the matching rules of Section 3 are checked on, and the tests they share.

:class:`SearchEvidence` holds our passing designs grouped by the single-index conditions
of Section 3.2 and counted by the intervals of Table 2; the helpers (:func:`share`,
:func:`small`, :func:`large`, :func:`both_decrease`, :func:`interval_trend`,
:func:`correlation_within`) turn such counts and correlations into a
:class:`~robusthunt.paper.rules.registry.Finding`.  "Small" means the intervals 1-2 of
Table 2 (Min, Small), "large" 4-5 (Large, Max) (``[bins]`` of
``data/verdict_criteria.toml``); a correlation counts when its Spearman p-value is below
the criteria's significance.
"""
from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ...analysis.thresholds import SingleIndexCondition
from ...analysis.verdicts import criteria
from ...names import INDEX_NAMES, LEVELS, PARAMETER_NAMES
from ...search import discrete
from ..latex import fmt
from .registry import SYMBOL as S
from .registry import (
    Finding,
    counts_text,
    grade,
    negative_verdict,
    rho_text,
    significantly_negative,
    spearman,
)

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
