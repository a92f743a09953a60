"""The sequential filter of Section 2.3 / Fig. 2: which stage each design fails first.

The four indices of Table 1 are checked one after the other in an evaluation order; a
design that fails a stage's range is not evaluated further and is recorded as failing
there (``failed_at``), a design that passes all four stages passes (``failed_at == ""``).
:func:`sequential_filter` is the one place this decision is made: the search
(:func:`robusthunt.search.doe.filter_designs`, stage by stage while it computes), the
refilter of a stored search (:func:`robusthunt.paper.cache.refilter`) and the order check
of the forensics (:func:`robusthunt.forensics.order_check`) all call it.

Its pass mask is :meth:`robusthunt.analysis.thresholds.Thresholds.passes_all` (every
index within its range): whether a design passes does not depend on the order, only the
stage it fails at does.  The bookkeeping over a search's stored ``failed_at`` (the order,
the stage counts) is here too.
"""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..analysis.thresholds import Thresholds
from ..errors import DoeError
from ..names import INDEX_NAMES, INDEX_ORDER

#: ``failed_at`` of a design that passed every stage
PASSED = ""


def check_order(order: Sequence[str] | None) -> tuple[str, ...]:
    """The evaluation order: a permutation of the four Table 1 indices (default :data:`INDEX_ORDER`).

    Parameters
    ----------
    order : Sequence[str] | None
        Index names, or a comma-separated string of them; ``None`` for the default.

    Returns
    -------
    tuple[str, ...]
        The order; :class:`robusthunt.errors.DoeError` unless it is a permutation of the four indices.
    """
    if order is None:
        return INDEX_ORDER
    if isinstance(order, str):
        order = [s.strip() for s in order.split(",") if s.strip()]
    order = tuple(order)
    unknown = [o for o in order if o not in INDEX_ORDER]
    if unknown:
        raise DoeError(f"order: unknown index {unknown[0]!r}; known: {', '.join(INDEX_ORDER)}")
    if sorted(order) != sorted(INDEX_ORDER):
        raise DoeError(f"order: must name each of {', '.join(INDEX_ORDER)} exactly once, got {', '.join(order)}")
    return order


@dataclasses.dataclass(frozen=True)
class Stages:
    """The outcome of the sequential filter for n designs (:func:`sequential_filter`).

    Parameters
    ----------
    order : tuple[str, ...]
        The evaluation order of the four indices.
    stage : np.ndarray
        Shape (n,), int: position in ``order`` of the first stage each design fails;
        ``len(order)`` (4) for a design that passes every stage.
    passed : np.ndarray
        Shape (n,), bool: every index within its Table 1 range
        (:meth:`~robusthunt.analysis.thresholds.Thresholds.passes_all`).
    """

    order: tuple[str, ...]
    stage: np.ndarray
    passed: np.ndarray

    @property
    def failed_at(self) -> np.ndarray:
        """Shape (n,), str: the index each design failed at, :data:`PASSED` (``""``) if it passed."""
        return np.asarray([*self.order, PASSED])[self.stage]

    def reached(self, index: str) -> np.ndarray:
        """Shape (n,), bool: the designs that reach the stage of ``index`` (passed every earlier stage).

        Parameters
        ----------
        index : str
            One of the four index names.

        Returns
        -------
        np.ndarray
            Boolean mask over the designs.
        """
        return self.stage >= self.order.index(index)


def sequential_filter(values, thresholds: Thresholds, order: Sequence[str] | None = None) -> Stages:
    """The sequential filter of Section 2.3 / Fig. 2 on given index values.

    In evaluation ``order`` each design fails at the first index outside its Table 1 range
    (``min <= value <= max``; NaN, an index not computed or no hunting mode found, never
    passes); the stages after it are not looked at.  A design passes when it passes every
    stage, whatever the order.

    Parameters
    ----------
    values : array_like
        Index values, shape (n, 4), the columns in the order of
        :data:`robusthunt.names.INDEX_NAMES` (ζ_low, ζ_norm, std(ζ_par), std(ζ_λ)),
        dimensionless.
    thresholds : Thresholds
        Table 1 ranges.
    order : Sequence[str] | None, default None
        Evaluation order (:func:`check_order`); ``None`` for :data:`robusthunt.names.INDEX_ORDER`.

    Returns
    -------
    Stages
        ``stage`` (int, 4 = passed), ``passed`` (bool), ``failed_at`` (str), per design.

    Examples
    --------
    >>> from robusthunt.analysis.thresholds import load_thresholds
    >>> s = sequential_filter([[-0.1, -0.2, 0.01, 0.05], [0.2, -0.3, 0.01, 0.05]], load_thresholds())
    >>> s.failed_at.tolist(), s.passed.tolist()
    (['', 'zeta_low'], [True, False])
    """
    order = check_order(order)
    v = np.asarray(values, float)
    if v.ndim != 2 or v.shape[1] != len(INDEX_NAMES):
        raise ValueError(f"values: need shape (n, {len(INDEX_NAMES)}) with columns {', '.join(INDEX_NAMES)}, "
                         f"got {v.shape}")
    passed = np.asarray(thresholds.passes_all(v), bool)
    stage = np.full(len(v), len(order), dtype=np.int64)
    for k in range(len(order) - 1, -1, -1):  # the earliest failing stage is written last
        name = order[k]
        stage[~np.asarray(thresholds[name].passes(v[:, INDEX_NAMES.index(name)]), bool)] = k
    return Stages(order, stage, passed)


def stage_counts(df: pd.DataFrame, order: Sequence[str] | None = None) -> pd.DataFrame:
    """How many designs reached and passed each stage of the filter (in evaluation order).

    Parameters
    ----------
    df : pd.DataFrame
        Search results with a ``failed_at`` column (the index a design failed at, or empty).
    order : Sequence[str] | None, default None
        The evaluation order (:func:`check_order`).

    Returns
    -------
    pd.DataFrame
        One row per stage: stage, reached, passed, pass_fraction.
    """
    order = check_order(order)
    fails = df["failed_at"].astype(str)
    reached = len(df)
    rows = []
    for name in order:
        failed = int((fails == name).sum())
        rows.append({"stage": name, "reached": reached, "passed": reached - failed,
                     "pass_fraction": (reached - failed) / reached if reached else math.nan})
        reached -= failed
    return pd.DataFrame(rows)
