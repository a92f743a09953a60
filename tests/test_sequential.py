"""The one sequential filter of Fig. 2 (robusthunt.search.sequential) on hand-built tables,
and its callers (the refilter, the forensics order check) on them.

The expected stages are written by hand from the paper's Table 1 ranges (typed in here,
independent of data/thresholds.csv): ζ_low in [-0.40, 0.05], ζ_norm in [-0.25, -0.15],
std(ζ_par) <= 0.045, std(ζ_λ) <= 0.15.
"""
import itertools
import math

import numpy as np
import pandas as pd
import pytest

from robusthunt import forensics
from robusthunt.analysis.thresholds import Condition, Thresholds
from robusthunt.errors import DoeError
from robusthunt.paper import cache
from robusthunt.search import discrete, doe, sequential

TABLE1 = Thresholds((Condition("zeta_low", 200, 0.05, -0.40, 0.05), Condition("zeta_norm", 350, 0.17, -0.25, -0.15),
                     Condition("std_par", 350, 0.17, -math.inf, 0.045),
                     Condition("std_lambda", 350, 0.17, -math.inf, 0.15)))
DEFAULT = ("zeta_low", "zeta_norm", "std_lambda", "std_par")
OTHER = ("std_par", "std_lambda", "zeta_norm", "zeta_low")
NAN = math.nan

# zeta_low, zeta_norm, std_par, std_lambda (robusthunt.names.INDEX_NAMES) -> failed_at in DEFAULT, in OTHER
HAND = [
    ((-0.10, -0.20, 0.030, 0.10), "", ""),                      # passes everything
    ((0.10, -0.20, 0.030, 0.10), "zeta_low", "zeta_low"),       # fails zeta_low alone
    ((0.10, -0.10, 0.030, 0.20), "zeta_low", "std_lambda"),     # fails zeta_low, zeta_norm, std_lambda
    ((-0.10, -0.20, 0.050, 0.20), "std_lambda", "std_par"),     # fails std_par and std_lambda
    ((NAN, -0.20, 0.030, 0.10), "zeta_low", "zeta_low"),        # no hunting mode at low conicity: NaN fails
    ((-0.40, -0.15, 0.045, 0.15), "", ""),                      # every value on an edge: closed ranges pass
    ((-0.10, -0.20, NAN, NAN), "std_lambda", "std_par"),        # the last two not computed
    ((-0.41, -0.26, 0.030, 0.10), "zeta_low", "zeta_norm"),     # just outside zeta_low and zeta_norm
]
VALUES = np.array([r[0] for r in HAND])


def test_the_first_failing_stage_of_a_hand_table_in_two_orders():
    for order, col, stages in ((DEFAULT, 1, [4, 0, 0, 2, 0, 4, 2, 0]), (OTHER, 2, [4, 3, 1, 0, 3, 4, 0, 2])):
        s = sequential.sequential_filter(VALUES, TABLE1, order)
        assert s.failed_at.tolist() == [r[col] for r in HAND], order
        assert s.stage.tolist() == stages, order
        assert s.passed.tolist() == [True, False, False, False, False, True, False, False]
    # the default order is robusthunt.names.INDEX_ORDER
    assert sequential.sequential_filter(VALUES, TABLE1).failed_at.tolist() == [r[1] for r in HAND]


def test_which_designs_reach_each_stage():
    s = sequential.sequential_filter(VALUES, TABLE1, DEFAULT)
    assert np.flatnonzero(s.reached("zeta_low")).tolist() == list(range(8))
    assert np.flatnonzero(s.reached("zeta_norm")).tolist() == [0, 3, 5, 6]
    assert np.flatnonzero(s.reached("std_lambda")).tolist() == [0, 3, 5, 6]
    assert np.flatnonzero(s.reached("std_par")).tolist() == [0, 5]


def test_the_pass_mask_is_passes_all_in_every_order():
    rng = np.random.default_rng(5)
    v = np.column_stack([rng.uniform(-0.5, 0.1, 400), rng.uniform(-0.3, -0.1, 400),
                         rng.uniform(0, 0.06, 400), rng.uniform(0, 0.2, 400)])
    v[rng.uniform(size=v.shape) < 0.05] = np.nan
    want = TABLE1.passes_all(v)
    assert 0 < want.sum() < len(v)
    for order in itertools.permutations(DEFAULT):
        s = sequential.sequential_filter(v, TABLE1, order)
        np.testing.assert_array_equal(s.passed, want)
        np.testing.assert_array_equal(s.failed_at == sequential.PASSED, want)


def test_an_empty_table_and_bad_input():
    s = sequential.sequential_filter(np.zeros((0, 4)), TABLE1)
    assert s.stage.shape == s.passed.shape == s.failed_at.shape == (0,)
    with pytest.raises(ValueError, match=r"values: need shape \(n, 4\)"):
        sequential.sequential_filter(np.zeros((3, 3)), TABLE1)
    with pytest.raises(DoeError, match="order: must name each"):
        sequential.sequential_filter(VALUES, TABLE1, ("zeta_low", "zeta_norm"))


def test_the_old_import_paths_are_the_same_functions():
    assert discrete.check_order is doe.check_order is sequential.check_order
    assert discrete.stage_counts is doe.stage_counts is sequential.stage_counts


def stored():
    """The hand table as a search at wide thresholds stored it (every value it has computed)."""
    df = pd.DataFrame(VALUES, columns=["zeta_low", "zeta_norm", "std_par", "std_lambda"])
    df["std_par_n"] = pd.array([24] * len(df), dtype="Int64")
    df["failed_at"] = ""
    df["passed"] = True
    return df


def test_refilter_of_a_hand_table():
    out = cache.refilter(stored(), TABLE1, DEFAULT)
    assert out["failed_at"].tolist() == [r[1] for r in HAND]
    assert out["passed"].tolist() == [True, False, False, False, False, True, False, False]
    # not reached -> NaN (and std_par_n <NA>): rows 1, 2, 4, 7 stop at zeta_low; 3, 6 at std_lambda
    assert out["zeta_norm"].isna().tolist() == [False, True, True, False, True, False, False, True]
    assert out["std_lambda"].isna().tolist() == [False, True, True, False, True, False, True, True]
    assert out["std_par"].isna().tolist() == [False, True, True, True, True, False, True, True]
    assert out["std_par_n"].isna().tolist() == out["std_par"].isna().tolist()
    assert out.loc[0, "zeta_norm"] == -0.20 and out.loc[3, "std_lambda"] == 0.20
    other = cache.refilter(stored(), TABLE1, OTHER)
    assert other["failed_at"].tolist() == [r[2] for r in HAND]
    assert other["std_par"].isna().tolist() == [False] * 6 + [True, False]  # row 6: not computed when stored


def test_order_check_of_a_hand_table():
    df = cache.refilter(stored(), TABLE1, DEFAULT)
    orders, summary = forensics.order_check(df, TABLE1, DEFAULT, n_par=24)
    assert len(orders) == 24 and summary["same"] and summary["n_distinct_passing_sets"] == 1
    assert orders["passed_all"].tolist() == [2] * 24
    assert summary["n_complete"] == 2  # rows 0 and 5 (passed); the others stopped before std_par
    tampered = df.assign(passed=[True] * 3 + [False] * 5)
    assert not forensics.order_check(tampered, TABLE1, DEFAULT, n_par=24)[1]["same"]
