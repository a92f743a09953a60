"""Is an identification predictive?  Per-index verdicts of the cross-validation (Section 2 report).

For each of the four indices of Table 3 an identified model is *predictive* when its
leave-one-set-out MAE (each set predicted by a model identified on the other five) is at
most ``cv_ratio_max`` times its in-sample MAE **and** no worse than the unfitted model's
MAE (the candidates' priors: nothing fitted).

:func:`misses` says where the typical sets miss Table 1 or their own condition and how the
miss compares with the model's error; :func:`held_verdicts` whether the values held at their
handbook values are justified by their profiles (fitting them would gain less than the
indistinguishability threshold).  The bound ``cv_ratio_max`` is in the
``[acceptance]`` table of ``data/evidence.toml``; it is never moved to make a result pass.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from ..names import INDEX_NAMES
from .evidence import acceptance


def per_index_verdicts(in_sample: Mapping[str, float], left_out: Mapping[str, float],
                       unfitted: Mapping[str, float], ratio_max: float | None = None) -> dict[str, dict]:
    """The predictive verdict of each index.

    Parameters
    ----------
    in_sample : Mapping[str, float]
        Index → Table 3 MAE, dimensionless, of the identified model in sample.
    left_out : Mapping[str, float]
        Index → Table 3 MAE of the identified model with each set left out (leave one set out).
    unfitted : Mapping[str, float]
        Index → Table 3 MAE of the unfitted model.
    ratio_max : float | None, default None
        The cross-validation bound (default ``cv_ratio_max`` of data/evidence.toml).

    Returns
    -------
    dict
        index → ``in_sample``, ``left_out``, ``unfitted``, ``ratio`` (left out / in sample),
        ``beats_unfitted``, ``ratio_ok`` and ``predictive`` (both).
    """
    ratio_max = float(acceptance()["cv_ratio_max"]) if ratio_max is None else float(ratio_max)
    out = {}
    for k in INDEX_NAMES:
        a, b, u = float(in_sample[k]), float(left_out[k]), float(unfitted[k])
        ratio = b / a if a > 0 else math.inf
        out[k] = {"in_sample": a, "left_out": b, "unfitted": u, "ratio": ratio,
                  "ratio_ok": bool(ratio <= ratio_max), "beats_unfitted": bool(b <= u),
                  "predictive": bool(ratio <= ratio_max and b <= u)}
    return out


def misses(pred, sets: Sequence[str], thresholds, conditions: Sequence, set_conditions: Sequence[int | None],
           mae: Mapping[str, float], n_par: int) -> list[dict]:
    """Where the typical sets miss Table 1 or their own condition, against the model's error.

    Parameters
    ----------
    pred : array_like, shape (n_sets, 4)
        Predicted indices, dimensionless, columns in :data:`robusthunt.names.INDEX_NAMES`.
    sets : Sequence[str]
        The set names (``"s1"`` …).
    thresholds : Thresholds
        :class:`robusthunt.analysis.thresholds.Thresholds` (Table 1).
    conditions : Sequence
        The Section 3.2 single-index conditions (:func:`robusthunt.analysis.thresholds.load_conditions`).
    set_conditions : Sequence[int | None]
        Per set, the number of the condition it was chosen for (Table 3), or None.
    mae : Mapping[str, float]
        Index → the model's Table 3 MAE, dimensionless.
    n_par : int
        Perturbations of std(ζ_par), for its sampling standard error.

    Returns
    -------
    list of dict
        One row per miss: ``set``, ``check`` ("Table 1" or the condition's name), ``index``,
        ``value``, ``bound`` (the bound crossed), ``beyond`` (the distance of the value beyond the bound, ≥ 0), ``mae``,
        ``within_mae`` (beyond ≤ MAE) and, for std(ζ_par), ``sampling_se`` = value / √(2 (n_par − 1)),
        the large-sample standard error of a standard deviation estimated from ``n_par`` draws.
    """
    pred = np.asarray(pred, float)
    by_number = {c.number: c for c in conditions}

    def row(s: str, check: str, name: str, value: float, lo: float, hi: float) -> dict:
        bound = hi if value > hi else lo
        out = {"set": s, "check": check, "index": name, "value": value, "bound": bound,
               "beyond": abs(value - bound), "mae": float(mae[name])}
        out["within_mae"] = bool(out["beyond"] <= out["mae"])
        if name == "std_par":
            out["sampling_se"] = value / math.sqrt(2.0 * (n_par - 1))
        return out

    rows = []
    for i, s in enumerate(sets):
        for j, name in enumerate(INDEX_NAMES):
            th = thresholds[name]
            if not th.passes(np.array([pred[i, j]]))[0]:
                rows.append(row(s, "Table 1", name, float(pred[i, j]), th.min, th.max))
        c = by_number.get(set_conditions[i]) if set_conditions[i] is not None else None
        if c is not None:
            v = float(pred[i, INDEX_NAMES.index(c.index)])
            if not c.passes(np.array([v]))[0]:
                rows.append(row(s, c.name, c.index, v, c.min, c.max))
    return rows


def held_verdicts(held: Mapping[str, Mapping], delta: float) -> dict[str, dict]:
    """Are the held (not fitted) values justified by their profiles?

    Parameters
    ----------
    held : Mapping[str, Mapping]
        Field → ``values`` (SI), ``loss`` (the fit loss at each, the other values as identified) and
        ``kept`` (the held value), as in an identification result's ``held``.
    delta : float
        The indistinguishability threshold of the loss (``profile_delta · s²``).

    Returns
    -------
    dict
        field → ``kept``, ``best`` (the value of least loss over the range), ``gain`` (loss at
        the kept value − least loss, ≥ 0), ``spread`` (largest − least loss over the range) and
        ``justified``: the gain of fitting it is within ``delta``, so the evidence cannot tell
        the kept value from the best one.
    """
    out = {}
    for field, h in held.items():
        vals, loss = np.asarray(h["values"], float), np.asarray(h["loss"], float)
        kept = float(h["kept"])
        at_kept = float(np.interp(kept, vals, loss))
        k = int(np.argmin(loss))
        gain = max(at_kept - float(loss[k]), 0.0)
        out[field] = {"kept": kept, "best": float(vals[k]), "gain": gain, "spread": float(loss.max() - loss.min()),
                      "justified": bool(gain <= delta)}
    return out
