"""Verdicts: a published number or statement beside ours, and whether it is reproduced.

Every criterion lives in ``data/verdict_criteria.toml`` (each with its reason), read by
:func:`criteria`.  A verdict is one of :data:`REPRODUCED`, :data:`PARTLY`, :data:`NOT`.
"""
from __future__ import annotations

import functools
import math
import tomllib
from collections.abc import Iterable, Mapping, Sequence, Sized
from pathlib import Path
from typing import Any

import pandas as pd

from .. import paths
from ..datafiles import DataFileError
from .thresholds import SingleIndexCondition

REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not reproduced"
VERDICT_CRITERIA = paths.DATA / "verdict_criteria.toml"


@functools.lru_cache(maxsize=4)
def criteria(path: str | Path | None = None) -> dict[str, Any]:
    """The verdict criteria (``data/verdict_criteria.toml``) as a nested dict.

    Raises :class:`robusthunt.datafiles.DataFileError` when the file is missing or a table
    has no ``reason``.

    Parameters
    ----------
    path : str | Path | None, default None
        The TOML file; ``None`` for ``data/verdict_criteria.toml``.

    Returns
    -------
    dict[str, Any]
        The criteria.
    """
    path = Path(path) if path is not None else VERDICT_CRITERIA
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DataFileError(path, None, "file not found") from None
    except tomllib.TOMLDecodeError as exc:
        raise DataFileError(path, None, f"cannot be parsed as TOML: {exc}") from None
    tables = ([(k, v) for k, v in data.items() if k != "rules"]
              + [(f"rules.{k}", v) for k, v in data.get("rules", {}).items()])
    for name, table in tables:
        if not isinstance(table, dict) or not str(table.get("reason", "")).strip():
            raise DataFileError(path, name, "every criterion needs a 'reason'")
    return data


def rule_criteria(key: str) -> dict[str, Any]:
    """The criteria of one matching rule (``[rules.<key>]``; empty if it has none).

    Parameters
    ----------
    key : str
        The rule's key.

    Returns
    -------
    dict[str, Any]
        The rule's criteria.
    """
    return criteria().get("rules", {}).get(key, {})


def table3_tolerance() -> dict[str, float]:
    """Tolerance of each Table 3 index (``[table3]`` of the criteria).

    Returns
    -------
    dict[str, float]
        Index → tolerance, dimensionless.
    """
    return dict(criteria()["table3"]["tolerance"])


def value_verdict(ours: float, published: float, tol: float) -> str:
    """Compare one value with its published counterpart.

    Parameters
    ----------
    ours, published : float
        The two values (same unit).
    tol : float
        The tolerance (same unit).

    Returns
    -------
    str
        ``|ours - published| <= tol``: reproduced; ``<= partly_factor * tol`` (criteria
        ``[table3]``): partly; else (NaN included) not reproduced.
    """
    d = abs(float(ours) - float(published))
    if not math.isfinite(d):
        return NOT
    return REPRODUCED if d <= tol else PARTLY if d <= criteria()["table3"]["partly_factor"] * tol else NOT


def count_verdict(ours: int, n_sets: int, published: int, published_n: int | None = None) -> tuple[float, float, str]:
    """Compare a count of passing designs with the paper's, per design drawn.

    Parameters
    ----------
    ours, n_sets : int
        Our count among ``n_sets`` drawn designs.
    published, published_n : int
        The paper's count among ``published_n`` designs (default: the criteria's 50,000).

    Returns
    -------
    (float, float, str)
        Our count scaled to ``published_n`` designs, the ratio scaled / published, and the
        verdict by the ratio bands of ``[counts]`` in the criteria.
    """
    c = criteria()["counts"]
    published_n = published_n if published_n is not None else c["published_n_sets"]
    scaled = ours * published_n / n_sets
    ratio = scaled / published if published else math.nan
    if not math.isfinite(ratio):
        return scaled, ratio, NOT
    (r_lo, r_hi), (p_lo, p_hi) = c["reproduced_ratio"], c["partly_ratio"]
    v = REPRODUCED if r_lo <= ratio <= r_hi else PARTLY if p_lo <= ratio <= p_hi else NOT
    return scaled, ratio, v


def count_rows(conditions: Sequence[SingleIndexCondition], groups: Mapping[int, Sized], n_sets: int,
               paper_counts: pd.DataFrame) -> list[dict[str, Any]]:
    """One count verdict per single-index condition (Sections 3.3-3.5): ours beside the paper's.

    Parameters
    ----------
    conditions : sequence of SingleIndexCondition
        The three conditions of Section 3.2.
    groups : mapping
        Condition number -> the passing designs that meet it
        (:func:`robusthunt.paper.rules.condition_groups`; only their number is used).
    n_sets : int
        The designs drawn in the search (the denominator of our count).
    paper_counts : DataFrame
        The paper's counts (:func:`robusthunt.search.discrete.load_paper_counts`: columns condition,
        paper_count).

    Returns
    -------
    list of dict
        In the order of ``conditions``: keys name, condition (its number), published, ours,
        n_sets, scaled (ours per the paper's number of designs), ratio (scaled / published) and
        verdict (:func:`count_verdict`).

    Raises
    ------
    ValueError
        ``paper_counts`` has no row for one of the conditions.
    """
    published = {int(k): int(v) for k, v in zip(paper_counts["condition"], paper_counts["paper_count"])}
    rows = []
    for c in conditions:
        if c.number not in published:
            raise ValueError(f"paper counts: no row for condition {c.number} ({c.name})")
        ours = len(groups[c.number])
        scaled, ratio, verdict = count_verdict(ours, n_sets, published[c.number])
        rows.append({"name": c.name, "condition": c.number, "published": published[c.number], "ours": ours,
                     "n_sets": int(n_sets), "scaled": scaled, "ratio": ratio, "verdict": verdict})
    return rows


def grade(k: int, n: int) -> str:
    """All of ``n`` criteria met: reproduced; some: partly; none: not reproduced.

    Parameters
    ----------
    k : int
        Criteria met.
    n : int
        Criteria checked.

    Returns
    -------
    str
        ``REPRODUCED``, ``PARTLY`` or ``NOT``.
    """
    return REPRODUCED if k == n else PARTLY if k > 0 else NOT


def verdict_tex(v: str) -> str:
    """A verdict as coloured LaTeX text.

    Parameters
    ----------
    v : str
        A verdict.

    Returns
    -------
    str
        The LaTeX text.
    """
    colour = {REPRODUCED: "ForestGreen", PARTLY: "Orange", NOT: "BrickRed"}.get(v, "black")
    return rf"\textcolor{{{colour}}}{{{v}}}"


def verdict_counts(verdicts: Iterable[str]) -> dict[str, int]:
    """Number of reproduced / partly / not reproduced verdicts.

    Parameters
    ----------
    verdicts : Iterable[str]
        Verdicts.

    Returns
    -------
    dict[str, int]
        Verdict → count (each of the three verdicts present, zero included).
    """
    v = list(verdicts)
    return {REPRODUCED: v.count(REPRODUCED), PARTLY: v.count(PARTLY), NOT: v.count(NOT)}
