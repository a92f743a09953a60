"""The registry of the paper's matching rules and what every rule check shares.

A rule is one small function registered with :func:`rule`: its key, where the paper
states it (section, figure), the paper's statement and the criterion of its verdict
(plain text; the numbers come from ``data/verdict_criteria.toml``).  The function takes
the evidence of its group (:class:`SearchEvidence` for Section 3, :class:`SetsEvidence`
for Section 4) and returns a :class:`Finding` (our evidence as LaTeX text and the
verdict), or ``None`` when the rule does not apply to this data.
"""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence

import numpy as np

from ...analysis.verdicts import NOT, PARTLY, REPRODUCED, criteria, grade
from ...names import PARAMETER_TEX
from ..latex import fmt

#: parameter name -> LaTeX symbol, the short name the rule texts use
SYMBOL = PARAMETER_TEX


@dataclasses.dataclass(frozen=True)
class Finding:
    """What a rule check found: our evidence (LaTeX text) and the verdict.

    Parameters
    ----------
    evidence : str
        What our data show, LaTeX text.
    verdict : str
        ``REPRODUCED``, ``PARTLY`` or ``NOT``.
    """

    evidence: str
    verdict: str


@dataclasses.dataclass(frozen=True)
class RuleCheck:
    """One matching rule of the paper checked against our data (LaTeX text fields).

    Parameters
    ----------
    key : str
        The rule's key, e.g. ``"csyMore"``.
    where : str
        Where the paper states it, e.g. ``"3.1, Fig. 5"``.
    statement : str
        The paper's statement, LaTeX text.
    evidence : str
        What our data show, LaTeX text.
    verdict : str
        ``REPRODUCED``, ``PARTLY`` or ``NOT``.
    """

    key: str
    where: str
    statement: str
    evidence: str
    verdict: str


@dataclasses.dataclass(frozen=True)
class Rule:
    """A published rule: key, section, the paper's statement, the criterion, its check.

    ``statement`` is LaTeX text, or a function of the evidence giving it (when the
    statement quotes a value of ``data/``, e.g. the normal conicity).

    Parameters
    ----------
    key : str
        The rule's key.
    group : str
        ``"search"`` (Section 3) or ``"sets"`` (Section 4).
    where : str
        Section and figure or table of the paper.
    statement : str | Callable
        LaTeX text, or a function of the evidence giving it.
    criterion : str
        How the verdict is decided, in words.
    check : Callable
        Function of the evidence returning a :class:`Finding` (or ``None``).
    """

    key: str
    group: str
    where: str
    statement: str | Callable
    criterion: str
    check: Callable

    def statement_text(self, evidence) -> str:
        """The paper's statement as LaTeX text.

        Parameters
        ----------
        evidence : object
            The evidence of the rule's group.

        Returns
        -------
        str
            The LaTeX text.
        """
        return self.statement(evidence) if callable(self.statement) else self.statement

    def run(self, evidence) -> RuleCheck | None:
        """Check the rule on ``evidence`` → :class:`RuleCheck` (None: does not apply).

        Parameters
        ----------
        evidence : object
            The evidence of the rule's group.

        Returns
        -------
        RuleCheck | None
            The check, or ``None`` when the rule does not apply to this evidence.
        """
        found = self.check(evidence)
        if found is None:
            return None
        return RuleCheck(self.key, self.where, self.statement_text(evidence), found.evidence, found.verdict)


#: key -> Rule, in the order the paper states them (Section 3, then Section 4 and 5)
REGISTRY: dict[str, Rule] = {}


def rule(key: str, group: str, where: str, statement: str | Callable, criterion: str):
    """Register the decorated check function as the published rule ``key``.

    Parameters
    ----------
    key : str
        The rule's key (unique).
    group : str
        ``"search"`` or ``"sets"``.
    where : str
        Section and figure or table of the paper.
    statement : str | Callable
        The paper's statement, LaTeX text or a function of the evidence.
    criterion : str
        How the verdict is decided, in words.

    Returns
    -------
    callable
        The decorator; it registers the check and returns it unchanged.
    """
    def register(check: Callable) -> Callable:
        if key in REGISTRY:
            raise ValueError(f"rule {key!r} registered twice")
        REGISTRY[key] = Rule(key, group, where, statement, criterion, check)
        return check
    return register


def run_group(group: str, evidence) -> list[RuleCheck]:
    """Every registered rule of ``group`` checked on ``evidence``, in registry order.

    Parameters
    ----------
    group : str
        ``"search"`` or ``"sets"``.
    evidence : object
        The group's evidence.

    Returns
    -------
    list[RuleCheck]
        One per rule that applies.
    """
    found = (r.run(evidence) for r in REGISTRY.values() if r.group == group)
    return [f for f in found if f is not None]


# ------------------------------------------------------------------- shared statistics
def spearman(x, y) -> tuple[float, float]:
    """Spearman rank correlation and its two-sided p-value (NaN for too few points or constant data).

    Parameters
    ----------
    x : array_like
        First sample.
    y : array_like
        Second sample, same length.

    Returns
    -------
    rho : float
        Spearman's ρ.
    p : float
        Its two-sided p-value.
    """
    from scipy import stats
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < criteria()["significance"]["min_points"] or np.ptp(x) == 0 or np.ptp(y) == 0:
        return math.nan, math.nan
    r = stats.spearmanr(x, y)
    return float(r.statistic), float(r.pvalue)


def rho_text(name_a: str, name_b: str, rho: float, p: float, n: int) -> str:
    """A rank correlation as evidence text: ρ(a, b) = ... (p = ..., n = ...).

    Parameters
    ----------
    name_a : str
        LaTeX name of a.
    name_b : str
        LaTeX name of b.
    rho : float
        Spearman's ρ.
    p : float
        Its p-value.
    n : int
        Number of points.

    Returns
    -------
    str
        The LaTeX text.
    """
    if not math.isfinite(rho):
        return rf"$\rho$({name_a}, {name_b}) undefined ($n$ = {n})"
    return rf"$\rho$({name_a}, {name_b}) = {fmt(rho, 2)} ($p$ = {fmt(p, 3)}, $n$ = {n})"


def significantly_negative(rho: float, p: float) -> bool:
    """ρ < 0 with p below the criteria's significance level.

    Parameters
    ----------
    rho : float
        Spearman's ρ.
    p : float
        Its p-value.

    Returns
    -------
    bool
        Whether ρ < 0 with p below ``[significance] p_value`` of ``data/verdict_criteria.toml``.
    """
    return math.isfinite(rho) and rho < 0 and p < criteria()["significance"]["p_value"]


def negative_verdict(rho: float, p: float) -> str:
    """Significantly negative: reproduced; negative: partly; else not reproduced.

    Parameters
    ----------
    rho : float
        Spearman's ρ.
    p : float
        Its p-value.

    Returns
    -------
    str
        ``REPRODUCED``, ``PARTLY`` or ``NOT``.
    """
    return REPRODUCED if significantly_negative(rho, p) else PARTLY if math.isfinite(rho) and rho < 0 else NOT


def counts_text(counts: Sequence[int]) -> str:
    """Counts as evidence text: ``3, 1, 0, 0, 2``.

    Parameters
    ----------
    counts : Sequence[int]
        The counts.

    Returns
    -------
    str
        The text.
    """
    return ", ".join(str(int(c)) for c in counts)


def set_symbol(name: str) -> str:
    """A typical set as LaTeX: ``s2`` → ``$s_2$``.

    Parameters
    ----------
    name : str
        A set name, e.g. ``"s2"``.

    Returns
    -------
    str
        E.g. ``"$s_2$"``.
    """
    return f"$s_{name[1:]}$"


__all__ = ["Finding", "RuleCheck", "Rule", "REGISTRY", "rule", "run_group", "spearman", "rho_text",
           "significantly_negative", "negative_verdict", "counts_text", "set_symbol", "SYMBOL", "grade",
           "REPRODUCED", "PARTLY", "NOT"]


def _markdown_text(tex: str) -> str:
    """LaTeX text of a rule check made readable in Markdown (math stays in $...$)."""
    for a, b in ((r"\,\%", " %"), (r"\%", "%"), (r"\,", " "), ("--", "–"), ("|", r"\|")):
        tex = tex.replace(a, b)
    return tex
