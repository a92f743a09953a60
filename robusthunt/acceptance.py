"""Is an identification predictive?  Per-index verdicts of the cross-validation (Section 2 report).

For each of the four indices of Table 3 an identified model is *predictive* when its
leave-one-set-out MAE (each set predicted by a model identified on the other five) is at
most ``cv_ratio_max`` times its in-sample MAE **and** no worse than the unfitted model's
MAE (the candidates' priors: nothing fitted).  The bound ``cv_ratio_max`` is in the
``[acceptance]`` table of ``data/evidence.toml``; it is never moved to make a result pass.
"""
from __future__ import annotations

import math
from collections.abc import Mapping

from .evidence import acceptance
from .names import INDEX_NAMES


def per_index_verdicts(in_sample: Mapping[str, float], left_out: Mapping[str, float],
                       unfitted: Mapping[str, float], ratio_max: float | None = None) -> dict[str, dict]:
    """The predictive verdict of each index.

    Parameters
    ----------
    in_sample, left_out, unfitted : index → Table 3 MAE [-] of the identified model in
        sample, left out (leave one set out) and of the unfitted model.
    ratio_max : the cross-validation bound (default ``cv_ratio_max`` of data/evidence.toml).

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
