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
from .evidence import acceptance, prediction_criteria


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


def naive_predictions(published) -> np.ndarray:
    """The naive predictor: each set's value is the mean of the other sets' published values.

    Parameters
    ----------
    published : array_like, shape (n_sets, n_indices)
        The published values, dimensionless (NaN where none is published).

    Returns
    -------
    np.ndarray, shape (n_sets, n_indices)
        Per set and index, the mean of the other sets' published values (NaN where none).
    """
    pub = np.asarray(published, float)
    ok = np.isfinite(pub)
    total = np.where(ok, pub, 0.0).sum(axis=0)
    count = ok.sum(axis=0)
    others = count[None, :] - ok
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(others > 0, (total[None, :] - np.where(ok, pub, 0.0)) / others, np.nan)


def prediction_report(result: Mapping, criteria: Mapping | None = None, ratio_max: float | None = None) -> dict:
    """Per index and per set: is a stored identification shown predictive?

    For each index (Section 2 report): the in-sample, left-out (leave one set out), unfitted and
    naive (:func:`naive_predictions`) MAE against the published Table 3 values, each set's
    left-out, unfitted and naive error, and how many sets the left-out prediction beats the
    unfitted model in.  The verdict is ``"predictive"`` when the left-out MAE is at most
    ``ratio_max`` × in sample, at most the unfitted MAE, below the naive MAE and beats the unfitted
    model in at least ``min_sets_beating_unfitted`` sets; else ``"not shown predictive"``.

    Parameters
    ----------
    result : Mapping
        An identification result (:func:`robusthunt.identification.identify.identify`): ``sets``,
        ``published``, ``predicted``, ``cv_predicted``, ``prior_predicted`` (n_sets × 4, in the order of
        :data:`robusthunt.names.INDEX_NAMES`).
    criteria : Mapping | None, default None
        ``min_sets_beating_unfitted``; default :func:`robusthunt.identification.evidence.prediction_criteria`.
    ratio_max : float | None, default None
        The cross-validation bound; default ``cv_ratio_max`` of data/evidence.toml.

    Returns
    -------
    dict
        index → ``in_sample``, ``left_out``, ``unfitted``, ``naive`` (MAE), ``ratio``, ``sets`` (rows
        ``set``, ``left_out``, ``unfitted``, ``naive``, ``beats_unfitted``), ``n_beating_unfitted``,
        ``n_sets``, the four checks (``ratio_ok``, ``beats_unfitted``, ``beats_naive``, ``enough_sets``)
        and ``verdict``.

    Examples
    --------
    >>> r = {"sets": ["a", "b", "c"], "published": [[1.0] * 4, [2.0] * 4, [3.0] * 4],
    ...      "predicted": [[1.0] * 4, [2.0] * 4, [3.0] * 4], "cv_predicted": [[1.1] * 4, [2.1] * 4, [2.9] * 4],
    ...      "prior_predicted": [[1.5] * 4, [2.5] * 4, [3.5] * 4]}
    >>> prediction_report(r, {"min_sets_beating_unfitted": 2}, 1.5)["zeta_low"]["verdict"]
    'not shown predictive'
    """
    crit = dict(prediction_criteria() if criteria is None else criteria)
    ratio_max = float(acceptance()["cv_ratio_max"]) if ratio_max is None else float(ratio_max)
    pub = np.asarray(result["published"], float)
    errors = {name: np.abs(np.asarray(result[key], float) - pub)
              for name, key in (("in_sample", "predicted"), ("left_out", "cv_predicted"),
                                ("unfitted", "prior_predicted"))}
    errors["naive"] = np.abs(naive_predictions(pub) - pub)
    out = {}
    for j, name in enumerate(INDEX_NAMES):
        mae = {k: float(np.nanmean(e[:, j])) for k, e in errors.items()}
        rows = [{"set": s, **{k: float(errors[k][i, j]) for k in ("left_out", "unfitted", "naive")},
                 "beats_unfitted": bool(errors["left_out"][i, j] <= errors["unfitted"][i, j])}
                for i, s in enumerate(result["sets"]) if np.isfinite(pub[i, j])]
        n_beat = sum(r["beats_unfitted"] for r in rows)
        ratio = mae["left_out"] / mae["in_sample"] if mae["in_sample"] > 0 else math.inf
        checks = {"ratio_ok": bool(ratio <= ratio_max), "beats_unfitted": bool(mae["left_out"] <= mae["unfitted"]),
                  "beats_naive": bool(mae["left_out"] < mae["naive"]),
                  "enough_sets": bool(n_beat >= int(crit["min_sets_beating_unfitted"]))}
        out[name] = {**mae, "ratio": ratio, "sets": rows, "n_beating_unfitted": n_beat, "n_sets": len(rows),
                     **checks, "verdict": "predictive" if all(checks.values()) else "not shown predictive"}
    return out

