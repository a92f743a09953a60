"""The Section 3.2 single-index conditions (``robusthunt/data/paper/single_index_conditions.csv``), and Table 1.

Table 1 (:class:`Thresholds`, :func:`load_thresholds`) is part of the model object and lives in
:mod:`robusthunt.model.table1`; its names are re-exported here.  A condition is a closed range
``[min, max]`` on one index; an empty bound is unbounded; NaN never passes.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from .. import paths
from ..datafiles import DataFileError, read_csv
from ..model.table1 import Condition, Thresholds, check_range, in_range, load_thresholds, read_range
from ..names import INDEX_NAMES

__all__ = ["Condition", "Thresholds", "check_range", "in_range", "load_thresholds", "read_range",
           "SingleIndexCondition", "load_conditions"]


@dataclasses.dataclass(frozen=True)
class SingleIndexCondition:
    """A Section 3.2 condition: a narrower range on one index, applied to passing designs.

    Parameters
    ----------
    number : int
        Condition number of Section 3.2 (1, 2, 3).
    name : str
        Its name.
    index : str
        The index it narrows, one of :data:`robusthunt.names.INDEX_NAMES`.
    min : float
        Lower bound (``-inf``: unbounded).
    max : float
        Upper bound (``inf``: unbounded).
    """

    number: int
    name: str
    index: str
    min: float
    max: float

    def passes(self, values) -> np.ndarray:
        """Boolean mask: ``min <= value <= max`` (NaN fails).

        Parameters
        ----------
        values : array_like
            Values of the index.

        Returns
        -------
        np.ndarray
            Boolean mask, same shape: ``min <= value <= max`` (NaN fails).
        """
        return in_range(values, self.min, self.max)


def load_conditions(path: str | Path | None = None) -> list[SingleIndexCondition]:
    """Read ``robusthunt/data/paper/single_index_conditions.csv``.

    Parameters
    ----------
    path : str | Path | None, default None
        The CSV file; ``None`` for ``robusthunt/data/paper/single_index_conditions.csv``.

    Returns
    -------
    list[SingleIndexCondition]
        The conditions in file order; :class:`robusthunt.datafiles.DataFileError` naming the file and field
        otherwise.
    """
    path = Path(path) if path is not None else paths.CONDITIONS
    df = read_csv(path, ["condition", "name", "index", "min", "max"])
    out = []
    for i, row in df.iterrows():
        idx = str(row["index"]).strip()
        if idx not in INDEX_NAMES:
            raise DataFileError(path, f"index (row {i + 1})", f"unknown index {idx!r}")
        lo, hi = read_range(path, f"condition {row['condition']}", row)
        out.append(SingleIndexCondition(int(row["condition"]), str(row["name"]), idx, lo, hi))
    return out
