"""robusthunt.artefacts.agreement: two searches with different solvers, compared up to a tolerance."""
import numpy as np
import pandas as pd
import pytest

from robusthunt.artefacts.agreement import agreement, agrees


def _table():
    # three hand-made designs: one passes, one fails at zeta_norm, one at std_par (early rejected)
    return pd.DataFrame({
        "design_id": [0, 1, 2],
        "kpx": [10.0, 20.0, 30.0], "kpy": [3.0, 4.0, 5.0], "csx": [300.0, 400.0, 500.0],
        "csy": [10.0, 11.0, 12.0], "kncsx": [5.0, 6.0, 7.0], "kncsy": [5.0, 6.0, 7.0],
        "zeta_low": [-0.2, -0.1, -0.3], "zeta_norm": [-0.2, -0.1, -0.2],
        "std_lambda": [0.05, np.nan, 0.06], "std_par": [0.03, np.nan, 0.05],
        "std_par_n": pd.array([1000, pd.NA, 120], dtype="Int64"),
        "failed_at": ["", "zeta_norm", "std_par"], "passed": [True, False, False],
    })


def test_identical_tables_agree_at_zero_tolerance():
    r = agreement(_table(), _table())
    assert r["verdict_differs"] == 0 and r["stage_differs"] == 0
    assert r["passed_a"] == r["passed_b"] == 1
    assert agrees(r, 0.0) == []


def test_a_difference_below_the_tolerance_agrees_and_above_does_not():
    b = _table()
    b.loc[0, "zeta_norm"] += 3e-12
    r = agreement(_table(), b)
    assert r["max_abs_diff_zeta_norm"] == pytest.approx(3e-12, rel=1e-3)
    assert agrees(r, 1e-11) == []
    assert any("zeta_norm" in m for m in agrees(r, 1e-12))


def test_a_changed_verdict_or_stage_is_reported():
    b = _table()
    b.loc[2, ["failed_at", "passed"]] = ["", True]
    r = agreement(_table(), b)
    assert r["verdict_differs"] == 1 and r["stage_differs"] == 1
    msgs = agrees(r, 1.0)
    assert any("verdict_differs" in m for m in msgs) and any("passing counts" in m for m in msgs)


def test_an_index_computed_in_one_table_only_is_reported():
    b = _table()
    b.loc[1, "std_lambda"] = 0.07
    r = agreement(_table(), b)
    assert r["nan_differs_std_lambda"] == 1
    assert any("std_lambda" in m for m in agrees(r, 1.0))


def test_other_designs_are_refused():
    b = _table()
    b.loc[2, "design_id"] = 5
    with pytest.raises(ValueError, match="design_id"):
        agreement(_table(), b)
