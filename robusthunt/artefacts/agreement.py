"""Agreement of two design searches run with different eigenvalue solvers (issue 23).

Two solvers (LAPACK ``dgeev`` and the numba HQR of :mod:`robusthunt.model.eigen`) give
eigenvalues that differ in the last bits, so their results tables are not equal bit for bit
(:mod:`robusthunt.artefacts.bitwise` is the test for a rerun with the *same* solver).  They
agree when every design has the same verdict (``passed``) and the same failure stage
(``failed_at``), the stage counts of Fig. 2 are the same, and every index both computed lies
within an absolute tolerance.

:func:`agreement` returns these facts as plain data (for ``data/measurements.toml`` and the
report); :func:`agrees` applies the tolerance.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..names import INDEX_ORDER, PARAMETER_NAMES

#: the tolerance of issue 23: every index of the two solvers' searches within 1e-11 (the HQR
#: eigenvalues agree with LAPACK to ~1e-10 relative; ζ and its standard deviations to ~2e-12)
AGREEMENT_ATOL = 1e-11
#: the robust indices compared (Table 1), in the search's column names
INDEX_COLUMNS = INDEX_ORDER


def agreement(a: pd.DataFrame, b: pd.DataFrame) -> dict:
    """How two results tables of the same designs agree, design by design.

    Parameters
    ----------
    a, b : pd.DataFrame
        Results tables of one search configuration (same ``design_id`` rows, columns of
        :func:`robusthunt.search.doe.run`), e.g. the LAPACK and the HQR paper-size searches.

    Returns
    -------
    dict
        ``n``: designs; ``same_design_params``: the six parameters equal bit for bit;
        ``verdict_differs``, ``stage_differs``: designs whose ``passed`` / ``failed_at``
        differ; ``passed_a``, ``passed_b``: how many pass; ``std_par_n_differs``: designs
        whose early-rejection sample count differs; for each index ``max_abs_diff_<index>``
        (over the designs where both computed it; NaN in exactly one of the two counts in
        ``nan_differs_<index>``).

    Raises
    ------
    ValueError
        When the tables do not hold the same designs.
    """
    if len(a) != len(b) or not np.array_equal(a["design_id"].to_numpy(), b["design_id"].to_numpy()):
        raise ValueError("agreement: the two results tables do not hold the same designs (design_id)")
    params = list(PARAMETER_NAMES)
    out: dict = {
        "n": int(len(a)),
        "same_design_params": bool(np.array_equal(a[params].to_numpy(), b[params].to_numpy())),
        "verdict_differs": int((a["passed"].to_numpy() != b["passed"].to_numpy()).sum()),
        "stage_differs": int((a["failed_at"].fillna("").to_numpy(dtype=object)
                              != b["failed_at"].fillna("").to_numpy(dtype=object)).sum()),
        "passed_a": int(a["passed"].sum()),
        "passed_b": int(b["passed"].sum()),
    }
    if "std_par_n" in a and "std_par_n" in b:
        na = a["std_par_n"].fillna(-1).to_numpy(dtype=np.int64)
        nb = b["std_par_n"].fillna(-1).to_numpy(dtype=np.int64)
        out["std_par_n_differs"] = int((na != nb).sum())
    for c in INDEX_COLUMNS:
        va, vb = a[c].to_numpy(float), b[c].to_numpy(float)
        fa, fb = np.isfinite(va), np.isfinite(vb)
        both = fa & fb
        out[f"nan_differs_{c}"] = int((fa != fb).sum())
        out[f"max_abs_diff_{c}"] = float(np.max(np.abs(va[both] - vb[both]))) if both.any() else 0.0
    return out


def agrees(report: dict, atol: float) -> list[str]:
    """What keeps an :func:`agreement` report from agreement at ``atol``; ``[]`` when it agrees.

    Parameters
    ----------
    report : dict
        From :func:`agreement`.
    atol : float
        Largest absolute difference allowed in any index (issue 23: 1e-11).

    Returns
    -------
    list[str]
        One message per failed condition.
    """
    msgs = []
    if not report["same_design_params"]:
        msgs.append("the designs' parameters differ")
    for k in ("verdict_differs", "stage_differs", "std_par_n_differs"):
        if report.get(k, 0):
            msgs.append(f"{k}: {report[k]} designs")
    if report["passed_a"] != report["passed_b"]:
        msgs.append(f"passing counts differ: {report['passed_a']} vs {report['passed_b']}")
    for c in INDEX_COLUMNS:
        if report[f"nan_differs_{c}"]:
            msgs.append(f"{c}: computed in one table only for {report[f'nan_differs_{c}']} designs")
        if report[f"max_abs_diff_{c}"] > atol:
            msgs.append(f"{c}: max |difference| {report[f'max_abs_diff_{c}']:.3g} > {atol:g}")
    return msgs
