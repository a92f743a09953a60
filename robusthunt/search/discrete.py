"""Discrete statistics of the passing designs (Section 3.1, Figs. 3–5, 7–10).

Each parameter's range is split into the five intervals of Table 2, numbered 1–5 (Min,
Small, Medium, Large, Max; :mod:`robusthunt.analysis.designspace`, an edge value belongs to the
lower interval).  A design becomes a *discrete polyline*, the 6-tuple of its interval
numbers (Fig. 3b); the more often a polyline occurs among the passing designs, the more
marked the matching rule.  Figs. 4, 5 and 10 are counts over the (a-bin, b-bin) grid of
two parameters, one panel per bin of a third.

The Section 3.2 conditions counted from a search's results live here too
(:func:`condition_results`); the sequential filter of Fig. 2, its order and stage counts
are :mod:`robusthunt.search.sequential` (:func:`check_order` and :func:`stage_counts`
are importable from here as before).

Every function takes designs as an (n, 6) array in the paper's units (kN/mm, kN s/m) or
a DataFrame with the columns kpx, kpy, csx, csy, kncsx, kncsy (e.g. the results of
:func:`robusthunt.search.doe.run`, filtered to ``passed``), and returns a DataFrame.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..analysis.designspace import DesignSpace, load_design_space
from ..analysis.thresholds import load_conditions
from ..datafiles import number, read_csv
from ..names import PARAMETER_NAMES
from .sequential import check_order, stage_counts  # noqa: F401 (aliases: their home is .sequential)

PARAMETERS = PARAMETER_NAMES


def _designs(designs) -> np.ndarray:
    if isinstance(designs, pd.DataFrame):
        missing = [c for c in PARAMETERS if c not in designs.columns]
        if missing:
            raise ValueError(f"designs: column {missing[0]!r} missing (need {', '.join(PARAMETERS)})")
        return designs[list(PARAMETERS)].to_numpy(float)
    d = np.asarray(designs, float)
    if d.ndim == 1 and d.size == 0:
        return d.reshape(0, 6)
    d = np.atleast_2d(d)
    if d.ndim != 2 or d.shape[1] != 6:
        raise ValueError(f"designs: need shape (n, 6) with columns {', '.join(PARAMETERS)}, got {np.shape(designs)}")
    return d


def _param(name: str, what: str) -> int:
    if name not in PARAMETERS:
        raise ValueError(f"{what}: unknown parameter {name!r}; known: {', '.join(PARAMETERS)}")
    return PARAMETERS.index(name)


def bins(designs, space: DesignSpace | None = None) -> pd.DataFrame:
    """Interval number 1–5 of each parameter of each design (Table 2) → int DataFrame.

    Values outside the Table 2 range are refused (they would have no interval).

    Parameters
    ----------
    designs : array_like or pandas.DataFrame
        Designs, shape (n, 6), paper units (module docstring).
    space : DesignSpace | None, default None
        The design space; ``None`` for Table 2 (``robusthunt/data/paper/design_space.csv``).

    Returns
    -------
    pd.DataFrame
        Interval numbers 1–5, columns kpx … kncsy (the DataFrame's index kept).
    """
    space = space if space is not None else load_design_space()
    d = _designs(designs)
    if len(d):
        out = (d < space.lower) | (d > space.upper) | ~np.isfinite(d)
        if out.any():
            r, c = np.argwhere(out)[0]
            raise ValueError(f"designs: row {r} '{PARAMETERS[c]}' = {d[r, c]} is outside the Table 2 range "
                             f"[{space.lower[c]:g}, {space.upper[c]:g}]")
    b = space.bins(d) if len(d) else np.zeros((0, 6), dtype=np.int64)
    index = designs.index if isinstance(designs, pd.DataFrame) else None
    return pd.DataFrame(b, columns=list(PARAMETERS), index=index)


def polylines(designs, space: DesignSpace | None = None) -> pd.DataFrame:
    """Distinct discrete polylines (6-tuples of interval numbers) with their counts.

    Columns kpx … kncsy (1–5), ``count`` and ``share`` (count / number of designs); most
    frequent first, ties in ascending order of the tuple.

    Parameters
    ----------
    designs : array_like or pandas.DataFrame
        Designs, shape (n, 6), paper units.
    space : DesignSpace | None, default None
        The design space; ``None`` for Table 2.

    Returns
    -------
    pd.DataFrame
        One row per distinct polyline: kpx … kncsy (1–5), ``count``, ``share``.
    """
    b = bins(designs, space)
    cols = list(PARAMETERS)
    if b.empty:
        return pd.DataFrame({**{c: pd.Series(dtype=np.int64) for c in cols},
                             "count": pd.Series(dtype=np.int64), "share": pd.Series(dtype=float)})
    counts = b.groupby(cols, sort=True).size().reset_index(name="count")
    counts = counts.sort_values(["count", *cols], ascending=[False] + [True] * 6, kind="mergesort")
    counts["share"] = counts["count"] / len(b)
    return counts.reset_index(drop=True)


def count_table(designs, a: str, b: str, by: str | None = None, long: bool = False,
                space: DesignSpace | None = None) -> pd.DataFrame:
    """Counts of designs per (a-interval, b-interval), optionally per interval of ``by``.

    Figs. 4, 5, 10: e.g. ``count_table(passed, "kpx", "csx", by="kncsx")``.  Every interval
    appears, zeros included.  Wide form (default): rows = a-interval 1–5 (with a ``by``
    level first when given), columns = b-interval 1–5.  ``long=True``: one row per cell,
    columns [by,] a, b, count.

    Parameters
    ----------
    designs : array_like or pandas.DataFrame
        Designs, shape (n, 6), paper units.
    a : str
        Parameter of the rows, one of :data:`PARAMETERS`.
    b : str
        Parameter of the columns.
    by : str | None, default None
        Parameter of the panels (a first index level), or ``None``.
    long : bool, default False
        Return the long form instead of the wide one.
    space : DesignSpace | None, default None
        The design space; ``None`` for Table 2.

    Returns
    -------
    pd.DataFrame
        The counts, wide or long as described above.
    """
    names = [a, b] if by is None else [by, a, b]
    for n, what in zip(names, (["a", "b"] if by is None else ["by", "a", "b"])):
        _param(n, what)
    if len(set(names)) != len(names):
        raise ValueError(f"count_table: parameters must be different, got {names}")
    bb = bins(designs, space)
    full = pd.MultiIndex.from_product([range(1, 6)] * len(names), names=names)
    counts = bb.groupby(names).size().reindex(full, fill_value=0).astype(np.int64)
    if long:
        return counts.rename("count").reset_index()
    wide = counts.unstack(b)
    wide.columns.name = b
    return wide


def load_paper_counts(path: str | Path | None = None) -> pd.DataFrame:
    """The paper's counts of designs per single-index condition (``robusthunt/data/paper/counts.csv``).

    Parameters
    ----------
    path : str | Path | None, default None
        The CSV file; ``None`` for ``robusthunt/data/paper/counts.csv``.

    Returns
    -------
    pd.DataFrame
        Columns condition, paper_count, figure.
    """
    path = Path(path) if path is not None else paths.PAPER_COUNTS
    df = read_csv(path, ["condition", "count", "figure"])
    rows = [{"condition": int(number(path, f"condition (row {i + 1})", r["condition"])),
             "paper_count": int(number(path, f"count (row {i + 1})", r["count"])),
             "figure": str(r["figure"])} for i, r in df.iterrows()]
    return pd.DataFrame(rows)


def compare_counts(ours, paper: pd.DataFrame | None = None) -> pd.DataFrame:
    """Our condition counts next to the paper's (39, 49, 137), with ratio ours / paper.

    ``ours`` is the output of :func:`robusthunt.search.doe.condition_results` (columns condition,
    count, ...) or a mapping {condition number: count}.  Equality is not expected (the
    vehicle data the paper does not give are assumed); the ratio says how far off we are.

    Parameters
    ----------
    ours : pandas.DataFrame or Mapping
        Our counts: a frame with columns condition and count, or ``{condition: count}``.
    paper : pd.DataFrame | None, default None
        The paper's counts (:func:`load_paper_counts`); ``None`` to read them.

    Returns
    -------
    pd.DataFrame
        Columns condition, our_count, paper_count, figure, ratio.
    """
    if isinstance(ours, Mapping):
        ours = pd.DataFrame({"condition": list(ours), "count": list(ours.values())})
    paper = paper if paper is not None else load_paper_counts()
    df = ours.rename(columns={"count": "our_count"}).merge(paper, on="condition", how="left")
    df["ratio"] = [o / p if p and not (isinstance(p, float) and math.isnan(p)) else math.nan
                   for o, p in zip(df["our_count"], df["paper_count"])]
    return df


# --------------------------------------------------------------------------- conditions
def condition_designs(df: pd.DataFrame, condition) -> pd.DataFrame:
    """The passing designs that also meet one single-index condition of Section 3.2.

    Parameters
    ----------
    df : pd.DataFrame
        Search results with ``passed`` and the index columns.
    condition : SingleIndexCondition
        One condition (:func:`robusthunt.analysis.thresholds.load_conditions`).

    Returns
    -------
    pd.DataFrame
        The rows of ``df`` that passed and meet the condition.
    """
    passed = df[df["passed"].astype(bool)]
    return passed[condition.passes(passed[condition.index].to_numpy(float))]


def condition_results(df: pd.DataFrame, conditions=None) -> pd.DataFrame:
    """Counts of the Section 3.2 single-index conditions, from the results (no rerun).

    Each condition (``robusthunt/data/paper/single_index_conditions.csv``: First −0.40 ≤ ζ_low ≤ −0.25,
    Second std_par ≤ 0.035, Third std_lambda ≤ 0.055) narrows one index among the designs
    that passed all of Table 1.  The values involved are exact: a passing design never
    stops early at ``std_par``.  Columns: condition, name, index, min, max, count.

    Parameters
    ----------
    df : pd.DataFrame
        Search results with ``passed`` and the index columns.
    conditions : list of SingleIndexCondition, optional
        ``None`` for ``robusthunt/data/paper/single_index_conditions.csv``.

    Returns
    -------
    pd.DataFrame
        One row per condition: condition, name, index, min, max, count.
    """
    conditions = conditions if conditions is not None else load_conditions()
    rows = []
    for c in conditions:
        rows.append({"condition": c.number, "name": c.name, "index": c.index, "min": c.min, "max": c.max,
                     "count": len(condition_designs(df, c))})
    return pd.DataFrame(rows)
