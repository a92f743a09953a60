"""Table 1: where each robust index is computed and its accepted range (``robusthunt/data/paper/thresholds.csv``).

A threshold is a closed range ``[min, max]`` on one index; an empty bound is unbounded.
A value passes when ``min <= value <= max``; NaN never passes.

Table 1 lives in the model layer because it is part of the model object
(:class:`robusthunt.model.setup.Setup`, field ``thresholds``): the speed and conicity of each
index are what a model is evaluated at, and :mod:`robusthunt.model.setup` loads it with the
model.  The Section 3.2 single-index conditions stay in :mod:`robusthunt.analysis.thresholds`,
which re-exports these names.
"""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator, Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..datafiles import DataFileError, number, read_csv
from ..names import INDEX_NAMES


@dataclasses.dataclass(frozen=True)
class Condition:
    """One row of Table 1: an index, where it is computed, and its accepted range.

    Parameters
    ----------
    index : str
        Index name, one of :data:`robusthunt.names.INDEX_NAMES`.
    speed_kmh : float
        Running speed at which the index is computed, km/h.
    conicity : float
        Equivalent conicity at which it is computed (for ``std_lambda`` the nominal one).
    min : float, default -math.inf
        Lower bound of the accepted range (``-inf``: unbounded).
    max : float, default math.inf
        Upper bound of the accepted range (``inf``: unbounded).
    description : str, default ''
        The row's description in Table 1.
    """

    index: str
    speed_kmh: float
    conicity: float
    min: float = -math.inf
    max: float = math.inf
    description: str = ""

    def passes(self, values) -> np.ndarray:
        """Boolean mask: ``min <= value <= max`` (NaN fails).

        Parameters
        ----------
        values : array_like
            Values of the index, dimensionless.

        Returns
        -------
        np.ndarray
            Boolean mask, same shape: ``min <= value <= max`` (NaN fails).
        """
        return in_range(values, self.min, self.max)


def check_range(lo: float, hi: float, where: str) -> None:
    """Raise ValueError naming ``where`` if a range is upside down.

    Parameters
    ----------
    lo : float
        Lower bound.
    hi : float
        Upper bound.
    where : str
        What the range belongs to, for the error message.
    """
    if lo > hi:
        raise ValueError(f"{where}: threshold range upside down (min {lo} > max {hi})")


@dataclasses.dataclass(frozen=True)
class Thresholds(Mapping):
    """The Table 1 conditions by index name (a read-only mapping).

    Parameters
    ----------
    conditions : tuple[Condition, ...]
        One condition per index, in the file's order.
    source : str, default ''
        Where they were read from (a path, with `` (overridden)`` after :meth:`override`); not
        compared and not shown (a :class:`~robusthunt.model.setup.Setup` is compared by values).
    """

    conditions: tuple[Condition, ...]
    source: str = dataclasses.field(default="", compare=False, repr=False)

    def __getitem__(self, key: str) -> Condition:
        for c in self.conditions:
            if c.index == key:
                return c
        raise KeyError(f"unknown index {key!r}; known: {[c.index for c in self.conditions]}")

    def __iter__(self) -> Iterator[str]:
        return (c.index for c in self.conditions)

    def __len__(self) -> int:
        return len(self.conditions)

    def override(self, ranges: Mapping[str, tuple[float, float]]) -> Thresholds:
        """A copy with some ranges replaced: ``{"zeta_norm": (-0.25, -0.15)}``.

        Parameters
        ----------
        ranges : Mapping[str, tuple[float, float]]
            New ``(min, max)`` by index name.

        Returns
        -------
        Thresholds
            A copy with those ranges; ``KeyError`` for an unknown index, ``ValueError`` for an upside-down
            range.
        """
        for key, (lo, hi) in ranges.items():
            self[key]
            check_range(lo, hi, f"threshold override '{key}'")
        new = tuple(dataclasses.replace(c, min=ranges[c.index][0], max=ranges[c.index][1])
                    if c.index in ranges else c for c in self.conditions)
        return Thresholds(new, self.source + " (overridden)" if ranges else self.source)

    def passes_all(self, values) -> np.ndarray:
        """Boolean mask: every index within its Table 1 range (NaN fails).

        Parameters
        ----------
        values : array_like
            Indices, shape (..., 4), the last axis in the order of
            :data:`robusthunt.names.INDEX_NAMES`, dimensionless.

        Returns
        -------
        np.ndarray
            Shape (...), bool.
        """
        values = np.asarray(values, float)
        ok = np.ones(values.shape[:-1], bool)
        for j, name in enumerate(INDEX_NAMES):
            ok &= np.asarray(self[name].passes(values[..., j]), bool)
        return ok

    def as_dict(self) -> dict:
        """Plain data for metadata: {index: [speed_kmh, conicity, min, max]} (inf as None).

        Returns
        -------
        dict
            ``{index: [speed_kmh, conicity, min, max]}`` with infinite bounds as ``None``.
        """
        def f(x):
            return None if math.isinf(x) else x

        return {c.index: [c.speed_kmh, c.conicity, f(c.min), f(c.max)] for c in self.conditions}

    def table(self) -> pd.DataFrame:
        """Table 1 as a DataFrame.

        Returns
        -------
        pd.DataFrame
            One row per condition: index, speed_kmh, conicity, min, max, description.
        """
        return pd.DataFrame([dataclasses.asdict(c) for c in self.conditions])


def read_range(path, where: str, row) -> tuple[float, float]:
    """The (min, max) cells of a CSV row; empty = unbounded; min > max is an error.

    Parameters
    ----------
    path : str or Path
        The CSV file, for error messages.
    where : str
        Row label for error messages.
    row : pandas.Series
        The CSV row, with cells ``min`` and ``max``.

    Returns
    -------
    lo : float
        Lower bound, ``-inf`` when empty.
    hi : float
        Upper bound, ``inf`` when empty.
    """
    lo = number(path, f"{where}.min", row["min"], allow_empty=True)
    hi = number(path, f"{where}.max", row["max"], allow_empty=True)
    lo = -math.inf if math.isnan(lo) else lo
    hi = math.inf if math.isnan(hi) else hi
    if lo > hi:
        raise DataFileError(path, f"{where}.min/max", f"threshold range upside down (min {lo} > max {hi})")
    return lo, hi


def in_range(values, lo: float, hi: float) -> np.ndarray:
    """Boolean mask ``lo <= value <= hi`` (NaN fails).

    Parameters
    ----------
    values : array_like
        Values of an index.
    lo : float
        Lower bound.
    hi : float
        Upper bound.

    Returns
    -------
    np.ndarray
        Boolean mask, same shape (NaN fails).
    """
    v = np.asarray(values, float)
    return (v >= lo) & (v <= hi)


def load_thresholds(path: str | Path | None = None) -> Thresholds:
    """Read and validate Table 1 (``robusthunt/data/paper/thresholds.csv``).

    Parameters
    ----------
    path : str | Path | None, default None
        The CSV file; ``None`` for ``robusthunt/data/paper/thresholds.csv``.

    Returns
    -------
    Thresholds
        Table 1; :class:`robusthunt.datafiles.DataFileError` naming the file and field otherwise.
    """
    path = Path(path) if path is not None else paths.THRESHOLDS
    df = read_csv(path, ["index", "speed_kmh", "conicity", "min", "max", "description"])
    conds = []
    for i, row in df.iterrows():
        name = str(row["index"]).strip()
        if name not in INDEX_NAMES:
            raise DataFileError(path, f"index (row {i + 1})", f"unknown index {name!r}; known: {INDEX_NAMES}")
        speed = number(path, f"{name}.speed_kmh", row["speed_kmh"])
        lam = number(path, f"{name}.conicity", row["conicity"])
        if speed <= 0:
            raise DataFileError(path, f"{name}.speed_kmh", f"must be positive, got {speed}")
        if lam <= 0:
            raise DataFileError(path, f"{name}.conicity", f"must be positive, got {lam}")
        lo, hi = read_range(path, name, row)
        conds.append(Condition(name, speed, lam, lo, hi, str(row["description"])))
    missing = [n for n in INDEX_NAMES if n not in {c.index for c in conds}]
    if missing:
        raise DataFileError(path, missing[0], "index row missing")
    if len(conds) != len({c.index for c in conds}):
        raise DataFileError(path, "index", "an index appears twice")
    return Thresholds(tuple(conds), str(path))
