"""Discrete statistics of the passing designs (Section 3.1, Figs. 3–5, 7–10).

Each parameter's range is split into the five intervals of Table 2, numbered 1–5 (Min,
Small, Medium, Large, Max; :mod:`robusthunt.designspace`, an edge value belongs to the
lower interval).  A design becomes a *discrete polyline*, the 6-tuple of its interval
numbers (Fig. 3b); the more often a polyline occurs among the passing designs, the more
marked the matching rule.  Figs. 4, 5 and 10 are counts over the (a-bin, b-bin) grid of
two parameters, one panel per bin of a third.

Every function takes designs as an (n, 6) array in the paper's units (kN/mm, kN s/m) or
a DataFrame with the columns kpx, kpy, csx, csy, kncsx, kncsy (e.g. the results of
:func:`robusthunt.doe.run`, filtered to ``passed``), and returns a DataFrame.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd

from . import paths, units
from .designspace import LEVELS, DesignSpace, load_design_space
from .tables import number, read_csv

PARAMETERS = units.DESIGN_COLUMNS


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


def level_names(bin_numbers) -> list[str]:
    """Interval numbers 1–5 → Min, Small, Medium, Large, Max."""
    return [LEVELS[int(k) - 1] for k in bin_numbers]


def load_paper_counts(path: str | Path | None = None) -> pd.DataFrame:
    """The paper's counts of designs per single-index condition (``data/paper_counts.csv``)."""
    path = Path(path) if path is not None else paths.PAPER_COUNTS
    df = read_csv(path, ["condition", "count", "figure"])
    rows = [{"condition": int(number(path, f"condition (row {i + 1})", r["condition"])),
             "paper_count": int(number(path, f"count (row {i + 1})", r["count"])),
             "figure": str(r["figure"])} for i, r in df.iterrows()]
    return pd.DataFrame(rows)


def compare_counts(ours, paper: pd.DataFrame | None = None) -> pd.DataFrame:
    """Our condition counts next to the paper's (39, 49, 137), with ratio ours / paper.

    ``ours`` is the output of :func:`robusthunt.doe.condition_results` (columns condition,
    count, ...) or a mapping {condition number: count}.  Equality is not expected (the
    vehicle data the paper does not give are assumed); the ratio says how far off we are.
    """
    if isinstance(ours, Mapping):
        ours = pd.DataFrame({"condition": list(ours), "count": list(ours.values())})
    paper = paper if paper is not None else load_paper_counts()
    df = ours.rename(columns={"count": "our_count"}).merge(paper, on="condition", how="left")
    df["ratio"] = [o / p if p and not (isinstance(p, float) and math.isnan(p)) else math.nan
                   for o, p in zip(df["our_count"], df["paper_count"])]
    return df
