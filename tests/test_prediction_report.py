"""The per-set prediction report of an identification (robusthunt.identification.acceptance)."""
from __future__ import annotations

import numpy as np
import pytest

from edits import replaced
from robusthunt import paths
from robusthunt.identification import acceptance, evidence, identify


def _result(left_out_offsets, unfitted_offsets, in_sample_offset=0.01):
    pub = np.array([[-0.2, -0.3, 0.04, 0.10], [-0.3, -0.2, 0.05, 0.12], [-0.4, -0.25, 0.03, 0.11],
                    [-0.25, -0.35, 0.06, 0.09]])
    lo = np.asarray(left_out_offsets, float)[:, None] * np.ones(4)
    un = np.asarray(unfitted_offsets, float)[:, None] * np.ones(4)
    return {"sets": ["s1", "s2", "s3", "s4"], "published": pub.tolist(), "predicted": (pub + in_sample_offset).tolist(),
            "cv_predicted": (pub + lo).tolist(), "prior_predicted": (pub + un).tolist()}


def test_naive_predictor_is_the_mean_of_the_other_sets():
    pub = np.array([[1.0, np.nan], [2.0, 4.0], [6.0, 8.0]])
    got = acceptance.naive_predictions(pub)
    assert got[:, 0] == pytest.approx([4.0, 3.5, 1.5])
    assert got[0, 1] == pytest.approx(6.0) and got[1, 1] == pytest.approx(8.0) and got[2, 1] == pytest.approx(4.0)


def test_each_criterion_can_fail_the_verdict():
    crit = {"min_sets_beating_unfitted": 3}
    good = acceptance.prediction_report(_result([0.012, -0.012, 0.012, 0.02], [0.03, 0.03, 0.03, 0.01]), crit, 1.5)
    assert good["zeta_low"]["n_beating_unfitted"] == 3 and good["zeta_low"]["verdict"] == "predictive"
    # one set fewer beating the unfitted model: the mean still beats it, the verdict does not
    few = acceptance.prediction_report(_result([0.012, -0.012, 0.04, 0.02], [0.03, 0.03, 0.03, 0.01], 0.015),
                                       crit, 1.5)
    assert few["zeta_low"]["n_beating_unfitted"] == 2 and few["zeta_low"]["ratio_ok"]
    assert few["zeta_low"]["beats_unfitted"] and not few["zeta_low"]["enough_sets"]
    assert few["zeta_low"]["verdict"] == "not shown predictive"
    # left-out error over 1.5 x in sample
    far = acceptance.prediction_report(_result([0.02] * 4, [0.05] * 4), crit, 1.5)
    assert far["zeta_low"]["ratio"] == pytest.approx(2.0) and far["zeta_low"]["verdict"] == "not shown predictive"
    # worse than the naive predictor (a large constant offset on every set)
    naive = acceptance.prediction_report(_result([0.3] * 4, [0.5] * 4, 0.25), crit, 1.5)
    assert not naive["zeta_low"]["beats_naive"] and naive["zeta_low"]["verdict"] == "not shown predictive"


def test_the_stored_identification_is_reported_per_index_and_set():
    res = identify.load_result(identify.IDENTIFICATIONS["physical"][1])
    rep = acceptance.prediction_report(res)
    assert set(rep) == {"zeta_low", "zeta_norm", "std_par", "std_lambda"}
    for r in rep.values():
        assert r["n_sets"] == len(res["sets"]) == len(r["sets"])
        assert r["left_out"] == pytest.approx(float(np.mean([row["left_out"] for row in r["sets"]])))
        assert r["verdict"] in ("predictive", "not shown predictive")


def test_the_criteria_are_read_from_the_evidence_file(tmp_path):
    assert evidence.prediction_criteria()["min_sets_beating_unfitted"] >= 1
    text = paths.EVIDENCE.read_text(encoding="utf-8")
    bad = tmp_path / "evidence.toml"
    bad.write_text(replaced(text, "min_sets_beating_unfitted = 4", "min_sets_beating_unfitted = 0"), encoding="utf-8")
    with pytest.raises(evidence.IdentificationError, match=r"evidence.toml: field 'prediction_report"):
        evidence.prediction_criteria(bad)
