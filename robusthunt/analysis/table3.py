"""The published Table 3 (typical sets s1-s6): load it, compute ours, compare, MAE.

The one place the Table 3 comparison lives; the command line (``evaluate --table3``),
:mod:`robusthunt.analysis.assumptions`, notebook 04 and the tests all use it.  The published
values (``robusthunt/data/paper/table3.csv``) are reference data: compared against, never returned
as results.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..datafiles import read_csv
from ..names import INDEX_NAMES, PARAMETER_NAMES
from .indices import robust_indices
from .models import Setup

COLUMNS: tuple[str, ...] = ("set", *PARAMETER_NAMES, *INDEX_NAMES)


def load_published(path: str | Path | None = None) -> pd.DataFrame:
    """The published Table 3: columns set, kpx ... kncsy (kN/mm, kN s/m), the four indices [-].

    Parameters
    ----------
    path : str | Path | None, default None
        The CSV file; ``None`` for ``robusthunt/data/paper/table3.csv``.

    Returns
    -------
    pd.DataFrame
        One row per typical set, columns :data:`COLUMNS`.
    """
    return read_csv(Path(path) if path is not None else paths.PAPER_TABLE3, list(COLUMNS))


def designs(published: pd.DataFrame) -> np.ndarray:
    """The (6, 6) designs of the typical sets in the paper's units (kN/mm, kN s/m).

    Parameters
    ----------
    published : pd.DataFrame
        The published Table 3 (:func:`load_published`).

    Returns
    -------
    np.ndarray
        Shape (n_sets, 6), paper units, columns of :data:`robusthunt.names.PARAMETER_NAMES`.
    """
    return published[list(PARAMETER_NAMES)].to_numpy(float)


def design_of(name: str, published: pd.DataFrame | None = None) -> np.ndarray | None:
    """The design (6,) of one typical set (``"s1"`` ... ``"s6"``); None if unknown.

    Parameters
    ----------
    name : str
        The set's name, ``"s1"`` ... ``"s6"``.
    published : pd.DataFrame | None, default None
        The published Table 3; ``None`` to read it.

    Returns
    -------
    np.ndarray | None
        Shape (6,), paper units; ``None`` if there is no such set.
    """
    published = published if published is not None else load_published()
    row = published[published["set"] == name]
    return None if row.empty else designs(row)[0]


def compute(published: pd.DataFrame | None = None, setup: Setup | None = None) -> pd.DataFrame:
    """Our four indices [-] of the typical sets, computed for the published parameters (index: set).

    Parameters
    ----------
    published : DataFrame, optional
        The published Table 3 (:func:`load_published`, the default).
    setup : robusthunt.models.Setup, optional
        The model (its Table 1, ``setup.thresholds``, places the indices); ``None`` for the default model.

    Returns
    -------
    pd.DataFrame
        The four indices, one row per set (index: set name), dimensionless.
    """
    published = published if published is not None else load_published()
    return robust_indices(designs(published), setup, index=[str(s) for s in published["set"]])


def compare(ours: pd.DataFrame, published: pd.DataFrame, tolerance: dict[str, float] | None = None) -> pd.DataFrame:
    """Long comparison: set, index, published, ours, difference (ours - published), tolerance, verdict.

    Parameters
    ----------
    ours : DataFrame
        Our indices, rows in the order of ``published["set"]``.
    published : DataFrame
        The published Table 3 (:func:`load_published`).
    tolerance : dict, optional
        Tolerance per index [-]; default the verdict criteria's (``data/verdict_criteria.toml``).

    Returns
    -------
    pd.DataFrame
        One row per set and index: set, index, published, ours, difference, tolerance, verdict.
    """
    from .verdicts import table3_tolerance, value_verdict
    tolerance = tolerance if tolerance is not None else table3_tolerance()
    rows = []
    for i, s in enumerate(published["set"]):
        for idx in INDEX_NAMES:
            p, o = float(published[idx].iloc[i]), float(ours[idx].iloc[i])
            rows.append({"set": s, "index": idx, "published": p, "ours": o, "difference": o - p,
                         "tolerance": tolerance[idx], "verdict": value_verdict(o, p, tolerance[idx])})
    return pd.DataFrame(rows)


def mae(frame: pd.DataFrame) -> pd.Series:
    """Mean absolute difference per index [-] of a :func:`compare` frame (Table 1 order).

    Parameters
    ----------
    frame : pd.DataFrame
        A :func:`compare` frame.

    Returns
    -------
    pd.Series
        Mean absolute difference, by index name.
    """
    return frame.assign(abs_diff=frame["difference"].abs()).groupby("index", sort=False)["abs_diff"].mean()


def comparison(setup: Setup | None = None) -> tuple[pd.DataFrame, pd.Series]:
    """Our indices of s1-s6 (model ``setup``, default the default model) beside the published
    Table 3 → (:func:`compare` frame, :func:`mae`).

    Parameters
    ----------
    setup : Setup | None, default None
        The model; ``None`` for the default model read from its files.

    Returns
    -------
    frame : pandas.DataFrame
        The :func:`compare` frame.
    mae : pandas.Series
        Its :func:`mae` per index, dimensionless.
    """
    published = load_published()
    frame = compare(compute(published, setup), published)
    return frame, mae(frame)


def wide(frame: pd.DataFrame) -> pd.DataFrame:
    """A :func:`compare` frame as one row per set, columns (index, published/ours/difference).

    Parameters
    ----------
    frame : pd.DataFrame
        A :func:`compare` frame.

    Returns
    -------
    pd.DataFrame
        Index: set; columns (index, published/ours/difference) in Table 1 order.
    """
    w = frame.pivot(index="set", columns="index", values=["published", "ours", "difference"]).swaplevel(axis=1)
    return w[[(i, k) for i in INDEX_NAMES for k in ("published", "ours", "difference")]]
