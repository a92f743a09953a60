"""robusthunt.identification.acceptance: where typical sets miss Table 1, and whether held values are justified."""
import math

import numpy as np

from robusthunt.analysis.thresholds import Condition, SingleIndexCondition, Thresholds
from robusthunt.identification import acceptance
from robusthunt.names import INDEX_NAMES

# hand-made Table 1 and one single-index condition (independent of data/)
TH = Thresholds((Condition("zeta_low", 200, 0.05, -0.40, 0.05), Condition("zeta_norm", 350, 0.17, -0.25, -0.15),
                 Condition("std_par", 350, 0.17, -math.inf, 0.045),
                 Condition("std_lambda", 350, 0.17, -math.inf, 0.15)),
                "hand-made")
COND = [SingleIndexCondition(1, "First Condition", "zeta_low", -0.40, -0.25)]
MAE = dict(zip(INDEX_NAMES, (0.02, 0.01, 0.003, 0.01)))


def test_misses_lists_each_crossed_bound_with_its_distance_and_the_error():
    pred = np.array([[-0.30, -0.20, 0.040, 0.10],     # passes everything, own condition too
                     [-0.24, -0.20, 0.040, 0.10],     # passes Table 1, misses condition 1 by 0.01
                     [-0.30, -0.10, 0.046, 0.20]])    # misses zeta_norm by 0.05, std_par by 0.001, std_lambda by 0.05
    rows = acceptance.misses(pred, ["a", "b", "c"], TH, COND, [1, 1, None], MAE, n_par=1001)
    got = {(r["set"], r["check"], r["index"]): r for r in rows}
    assert set(got) == {("b", "First Condition", "zeta_low"), ("c", "Table 1", "zeta_norm"),
                        ("c", "Table 1", "std_par"), ("c", "Table 1", "std_lambda")}
    b = got["b", "First Condition", "zeta_low"]
    assert b["bound"] == -0.25 and math.isclose(b["beyond"], 0.01) and b["within_mae"]
    z = got["c", "Table 1", "zeta_norm"]
    assert z["bound"] == -0.15 and math.isclose(z["beyond"], 0.05) and not z["within_mae"]
    s = got["c", "Table 1", "std_par"]
    assert math.isclose(s["beyond"], 0.001) and s["within_mae"]
    assert math.isclose(s["sampling_se"], 0.046 / math.sqrt(2000))    # sigma / sqrt(2 (n - 1))
    assert "sampling_se" not in z


def test_sampling_se_of_a_standard_deviation_matches_simulation():
    # the large-sample standard error used for std_par, checked against repeated draws
    rng = np.random.default_rng(1)
    n, sigma = 1000, 0.046
    sds = rng.normal(0.0, sigma, size=(4000, n)).std(axis=1, ddof=1)
    row = acceptance.misses(np.array([[-0.3, -0.2, sigma, 0.1]]), ["x"], TH.override({"std_par": (-math.inf, 0.04)}),
                            [], [None], MAE, n_par=n)[0]
    assert abs(row["sampling_se"] / sds.std() - 1) < 0.05


def test_held_values_are_justified_only_when_fitting_them_gains_less_than_the_threshold():
    held = {"flat": {"values": [1.0, 2.0, 3.0], "loss": [10.5, 10.0, 10.4], "kept": 2.0},
            "slope": {"values": [1.0, 2.0, 3.0], "loss": [20.0, 15.0, 9.0], "kept": 2.0},
            "between": {"values": [1.0, 2.0], "loss": [12.0, 10.0], "kept": 1.5}}
    v = acceptance.held_verdicts(held, delta=3.0)
    assert v["flat"] == {"kept": 2.0, "best": 2.0, "gain": 0.0, "spread": 0.5, "justified": True}
    assert v["slope"]["best"] == 3.0 and v["slope"]["gain"] == 6.0 and not v["slope"]["justified"]
    assert v["between"]["gain"] == 1.0 and v["between"]["justified"]      # loss at the kept value interpolated


def test_per_index_verdict_needs_both_the_ratio_and_beating_the_unfitted_model():
    ins = dict(zip(INDEX_NAMES, (0.010, 0.010, 0.010, 0.010)))
    out = dict(zip(INDEX_NAMES, (0.014, 0.016, 0.012, 0.014)))
    unf = dict(zip(INDEX_NAMES, (0.020, 0.020, 0.011, 0.013)))
    v = acceptance.per_index_verdicts(ins, out, unf, ratio_max=1.5)
    assert [v[k]["predictive"] for k in INDEX_NAMES] == [True, False, False, False]
    assert v["zeta_norm"]["beats_unfitted"] and not v["zeta_norm"]["ratio_ok"]
    assert v["std_par"]["ratio_ok"] and not v["std_par"]["beats_unfitted"]
