"""Count forensics (robusthunt.forensics) on a small design search, against plain pandas/numpy
recounts and hand cases.

The search uses few index samples (24 perturbations, 6 conicities) so that the file runs in
seconds; the logic does not depend on them.
"""
import math

import numpy as np
import pandas as pd
import pytest

from robusthunt import forensics, paths
from robusthunt.analysis.indices import IndexSettings
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.names import INDEX_NAMES
from robusthunt.search import discrete, doe

SMALL = IndexSettings(n_par=24, n_conicities=6)
ORDER = ("zeta_low", "zeta_norm", "std_lambda", "std_par")  # the search's default order, typed in


@pytest.fixture(scope="module")
def search():
    return doe.run(n_sets=300, seed=31, settings=SMALL, progress=False, chunk_size=300)


@pytest.fixture(scope="module")
def table1():
    """Table 1 read with plain pandas (independent of robusthunt.analysis.thresholds)."""
    t = pd.read_csv(paths.THRESHOLDS, comment="#").set_index("index")
    return {i: (t.loc[i, "min"] if pd.notna(t.loc[i, "min"]) else -np.inf,
                t.loc[i, "max"] if pd.notna(t.loc[i, "max"]) else np.inf) for i in ORDER}


def inside(series: pd.Series, lo: float, hi: float) -> pd.Series:
    return series.between(lo, hi) & series.notna()


# ------------------------------------------------------------------ 1. funnel
def test_funnel_equals_stage_counts_and_a_plain_pandas_recount(search, table1):
    f = forensics.funnel(search, load_thresholds(), order=ORDER, n_par=SMALL.n_par)
    s = discrete.stage_counts(search, ORDER)
    assert f["stage"].tolist() == s["stage"].tolist() == list(ORDER)
    for col in ("reached", "passed", "pass_fraction"):
        np.testing.assert_array_equal(f[col].to_numpy(), s[col].to_numpy())
    alive = pd.Series(True, index=search.index)
    for k, name in enumerate(ORDER):  # the sequential filter redone from the stored values
        reached = alive.copy()
        alive = alive & inside(search[name], *table1[name])
        assert f.loc[k, "reached"] == reached.sum() and f.loc[k, "passed"] == alive.sum(), name
        vals = search.loc[reached, name].dropna()
        for q in forensics.QUANTILES:
            assert f.loc[k, f"q{round(100 * q):02d}"] == pytest.approx(vals.quantile(q), rel=0, abs=1e-15)
    assert (alive == search["passed"]).all()
    assert 0 < f["passed"].iloc[-1] < len(search)
    assert (f["passed"] < f["reached"]).all(), "every stage should reject some designs"


def test_funnel_quantiles_of_every_stored_index(search):
    fq = forensics.funnel_quantiles(search, ORDER, n_par=SMALL.n_par)
    assert fq.groupby("stage", sort=False).size().tolist() == [1, 2, 3, 4, 4]  # earlier indices stored, then all
    passed = search[search["passed"]]
    for _, r in fq[fq["stage"] == "passed"].iterrows():
        assert r["n"] == len(passed) and r["exact_up_to"] == 1.0
        assert r["q50"] == pytest.approx(passed[r["index"]].median(), rel=0, abs=1e-15)
    at_par = fq[(fq["stage"] == "std_par") & (fq["index"] == "zeta_low")].iloc[0]
    reached = search[search["failed_at"].isin(["", "std_par"])]
    assert at_par["n"] == len(reached) and at_par["q25"] == pytest.approx(reached["zeta_low"].quantile(0.25), abs=1e-15)


def test_quantiles_below_exact_up_to_equal_those_of_a_run_without_early_rejection(search):
    full = doe.run(n_sets=300, seed=31, settings=SMALL, progress=False, chunk_size=300, early_reject=False)
    a = forensics.funnel(search, load_thresholds(), order=ORDER, n_par=SMALL.n_par).set_index("stage").loc["std_par"]
    b = forensics.funnel(full, load_thresholds(), order=ORDER, n_par=SMALL.n_par).set_index("stage").loc["std_par"]
    assert a["n_lower_bound"] > 0 and b["n_lower_bound"] == 0 and b["exact_up_to"] == 1.0
    for q in forensics.QUANTILES:
        col = f"q{round(100 * q):02d}"
        if q <= a["exact_up_to"]:
            assert a[col] == b[col]
        else:
            assert a[col] <= b[col]


# ------------------------------------------------------------------ 2. thresholds
def test_threshold_for_count_gives_exactly_that_count(search):
    passed = search[search["passed"]]
    v = passed["std_lambda"].to_numpy()
    for target in (0, 1, 5, len(v) // 2, len(v)):
        t = forensics.threshold_for_count(v, target, -math.inf, 0.15, "max")
        assert int((v <= t["threshold"]).sum()) == target
        assert t["from"] <= t["threshold"] <= t["to"]
    z = passed["zeta_low"].to_numpy()
    n_in = int(((z >= -0.40) & (z <= -0.05)).sum())
    for target in (1, n_in // 2, n_in):
        t = forensics.threshold_for_count(z, target, -0.40, -0.05, "min")
        assert int(((z >= t["threshold"]) & (z <= -0.05)).sum()) == target
    assert math.isnan(forensics.threshold_for_count(v, len(v) + 1, -math.inf, 0.15, "max")["threshold"])


def test_threshold_for_count_hand_case_with_ties():
    v = [1.0, 2.0, 2.0, 3.0]
    assert math.isnan(forensics.threshold_for_count(v, 2, -math.inf, 10, "max")["threshold"])  # tie at the cut
    t = forensics.threshold_for_count(v, 1, -math.inf, 10, "max")
    assert (t["from"], t["threshold"], t["to"]) == (1.0, 1.5, 2.0)
    t = forensics.threshold_for_count(v, 1, -math.inf, 10, "min")
    assert (t["from"], t["threshold"], t["to"]) == (2.0, 2.5, 3.0)


def test_count_thresholds_reproduce_the_counts_asked_for(search):
    conditions = load_conditions()
    ours = search[search["passed"]][list(INDEX_NAMES)].iloc[:6].reset_index(drop=True)
    published = ours.assign(set=[f"s{k}" for k in range(1, 7)])
    got = forensics.condition_polylines(search, conditions)["count"].to_numpy()
    want = np.maximum(got // 2, 1)  # counts among our 300 designs; the paper's are per 50,000 (the criteria's)
    paper = pd.DataFrame({"condition": [c.number for c in conditions],
                          "paper_count": np.round(want * 50_000 / len(search)).astype(int)})
    t = forensics.count_thresholds(search, ours, published, load_thresholds(), conditions=conditions,
                                   paper_counts=paper)
    passed = search[search["passed"]]
    for _, r in t.iterrows():
        c = conditions[int(r["condition"]) - 1]
        lo, hi = (c.min, r["threshold"]) if r["bound"] == "max" else (r["threshold"], c.max)
        assert inside(passed[c.index], lo, hi).sum() == want[int(r["condition"]) - 1] == r["target_count"]
        assert r["count_at_threshold"] == r["target_count"]


def test_target_count_scales_the_paper_count_to_the_designs_drawn():
    assert forensics.target_count(39, 50_000) == 39
    assert forensics.target_count(137, 600) == 2  # 137 * 600 / 50,000 = 1.644
    assert forensics.target_count(49, 100_000) == 98


# ------------------------------------------------------------------ 3. offsets
def test_offset_reproduces_the_count(search, table1):
    passed_others = inside(search["zeta_low"], *table1["zeta_low"]) & inside(search["zeta_norm"], *table1["zeta_norm"])
    for index, hi in (("std_lambda", 0.055), ("std_par", 0.035)):
        others = [i for i in ORDER if i != index]
        ok = np.logical_and.reduce([inside(search[i], *table1[i]) for i in others]) & passed_others
        base = int((ok & (search[index] <= hi)).sum())
        target = max(base // 3, 1)
        r = forensics.offset_for_count(search, index, target, -math.inf, hi, load_thresholds(), order=ORDER,
                                       n_par=SMALL.n_par)
        recount = int((ok & (search[index] + r["delta"] <= hi)).sum())
        assert recount == target == r["count"], index
        assert r["delta"] > 0 and r["from"] < r["delta"] < r["to"]


# ------------------------------------------------------------------ 4. polylines
def test_condition_polylines_equal_an_independent_groupby(search, table1):
    edges = pd.read_csv(paths.DESIGN_SPACE, comment="#").set_index("parameter")
    cols = ["kpx", "kpy", "csx", "csy", "kncsx", "kncsy"]
    conditions = load_conditions()
    got = forensics.condition_polylines(search, conditions).set_index("condition")
    passed = search[search["passed"]]
    for c in conditions:
        g = passed[inside(passed[c.index], c.min, c.max)]
        # interval N covers [e(N-1), eN]; an inner edge belongs to the lower interval
        b = pd.DataFrame({p: np.searchsorted(edges.loc[p, ["e1", "e2", "e3", "e4"]].to_numpy(float), g[p], "left") + 1
                          for p in cols})
        sizes = b.groupby(cols).size()
        assert got.loc[c.number, "count"] == len(g)
        assert got.loc[c.number, "n_polylines"] == len(sizes)
        if len(sizes):
            assert got.loc[c.number, "top_count"] == sizes.max()
            assert sizes[got.loc[c.number, "top_polyline"]] == sizes.max()


# ------------------------------------------------------------------ 5. implied sample sizes
def test_implied_sample_sizes_hand_case():
    imp = forensics.implied_sample_sizes([200, 40, 100], [50, 10, 50], 1000)
    np.testing.assert_allclose(imp["implied_n"], [250.0, 250.0, 500.0])
    s = forensics.implied_spread(imp)
    assert (s["min"], s["max"], s["ratio"]) == (250.0, 500.0, 2.0)
    assert s["geomean"] == pytest.approx((250.0 * 250.0 * 500.0) ** (1 / 3))
    assert math.isnan(forensics.implied_sample_sizes([0], [5], 1000)["implied_n"].iloc[0])


# ------------------------------------------------------------------ 7. robustness
def test_every_order_gives_the_stored_passing_set(search):
    orders, summary = forensics.order_check(search, load_thresholds(), order=ORDER, n_par=SMALL.n_par)
    assert len(orders) == summary["n_orders"] == 24
    assert summary["same"] and summary["n_distinct_passing_sets"] == 1
    complete = search[list(INDEX_NAMES)].notna().all(axis=1)
    assert summary["n_complete"] == complete.sum() == (search["failed_at"].isin(["", "std_par"])).sum()
    assert summary["n_incomplete_with_known_failure"] == summary["n_incomplete"] == (~complete).sum()


def test_shared_tightening_keeps_the_sets_at_its_smallest_factor(search):
    th = load_thresholds()
    conditions = load_conditions()
    passed = search[search["passed"]].reset_index(drop=True)
    ours = passed[list(INDEX_NAMES)].iloc[:6].reset_index(drop=True)
    published = ours.assign(set=[f"s{k}" for k in range(1, 7)])
    summary, scan = forensics.tightening(search, ours, published, th, conditions)

    def tightened(values, i, f):  # [lo, hi] shrunk about its middle, an upper bound alone scaled
        lo, hi = th[i].min, th[i].max
        if math.isfinite(lo):
            return (values - (lo + hi) / 2).abs() <= f * (hi - lo) / 2
        return values <= f * hi

    for _, r in summary.iterrows():
        c = conditions[int(r["condition"]) - 1]
        others = [i for i in INDEX_NAMES if i != c.index]
        f = r["factor_min"]
        sets_ok = np.logical_and.reduce([tightened(ours[i], i, f * (1 + 1e-12)) for i in others])
        assert sets_ok.all()
        assert not np.logical_and.reduce([tightened(ours[i], i, f * (1 - 1e-9)) for i in others]).all()
        keep = np.logical_and.reduce([tightened(passed[i], i, f * (1 + 1e-12)) for i in others])
        assert r["count_at_min"] == int((keep & inside(passed[c.index], c.min, c.max)).sum())
        assert r["count_at_one"] == int(inside(passed[c.index], c.min, c.max).sum())
        assert scan[f"count_{c.number}"].iloc[0] == r["count_at_one"]


# ------------------------------------------------------------------ 8. analyse, conclusion, LaTeX
def test_analyse_macros_and_tables_quote_the_computed_numbers(search):
    from robusthunt.paper import forensics_tex, latex
    ours = search[search["passed"]][list(INDEX_NAMES)].iloc[:6].reset_index(drop=True)
    published = ours.assign(set=[f"s{k}" for k in range(1, 7)])
    fx = forensics.analyse(search, ours, published, load_thresholds(), order=ORDER, n_par=SMALL.n_par)
    m = forensics_tex.macros(fx)
    s = discrete.stage_counts(search, ORDER).set_index("stage")
    assert m["fxPassedStdPar"] == latex.fmt(int(s.loc["std_par", "passed"]))
    assert m["fxReachedZetaNorm"] == latex.fmt(int(s.loc["zeta_norm", "reached"]))
    counts = discrete.condition_results(search).set_index("condition")["count"]
    assert m["fxSecondCount"] == latex.fmt(int(counts.loc[2]))
    assert m["fxOrdersSame"] == "yes" and m["fxNDrawn"] == latex.fmt(len(search))
    tex = forensics_tex.tables(fx, load_thresholds())
    assert set(tex) == {"forensics_funnel", "forensics_counts"}
    assert all(r"\label{tab:forensics" in t for t in tex.values())


def _hand_forensics(ratio_ok: bool, offset_ok: bool) -> forensics.Forensics:
    """Three conditions whose offsets keep Table 3 (or not) and whose implied sizes agree (or not)."""
    names = ["First Condition", "Second Condition", "Third Condition"]
    poly = pd.DataFrame({"condition": [1, 2, 3], "name": names, "count": [400, 500, 600],
                         "n_polylines": [300, 400, 500],
                         "paper_count": [39, 49, 137]})
    implied = pd.DataFrame({"condition": [1, 2, 3], "implied_n": [1000.0, 1000.0, 1000.0 if ratio_ok else 9000.0]})
    thr = pd.DataFrame({"condition": [1, 2, 3], "bound": ["max"] * 3, "threshold": [0.1] * 3,
                        "own_sets_published": [1] * 3, "own_sets_ours": [1] * 3, "n_own_sets": [2] * 3})
    off = pd.DataFrame({"condition": [1, 2, 3], "delta": [0.01] * 3, "mae_after": [0.001 if offset_ok else 1.0] * 3,
                        "tolerance": [0.01] * 3, "n_table1_before": [6] * 3, "n_table1_after": [6] * 3,
                        "n_own_before": [4] * 3, "n_own_after": [4] * 3, "count": [39, 49, 137],
                        "count_possible": [39, 49, 137]})
    tight = pd.DataFrame({"name": names, "count_at_one": [400, 500, 600], "count_at_min": [300] * 3,
                          "count_envelope": [200] * 3, "paper_count": [39, 49, 137]})
    spread = forensics.implied_spread(implied)
    f = forensics.Forensics(50_000, pd.DataFrame(), pd.DataFrame(), thr, off, poly, implied, spread, pd.DataFrame(),
                            pd.DataFrame(),
                            pd.DataFrame(), {"same": True}, tight, pd.DataFrame(), {})
    return f


@pytest.mark.parametrize("ratio_ok,offset_ok", [(False, False), (True, False), (False, True)])
def test_conclusion_follows_the_numbers(ratio_ok, offset_ok):
    c = forensics.conclusion(_hand_forensics(ratio_ok, offset_ok))
    assert c["common_sample_size"] is ratio_ok
    assert all(v is offset_ok for v in c["offset_keeps_table3"].values())
    assert not any(c["threshold_keeps_own_sets"].values()) and not any(c["tightening_reaches"].values())
    assert c["any_single_explanation"] is (ratio_ok or offset_ok)
    assert c["sentences"][-1].startswith("One of these" if (ratio_ok or offset_ok) else "No single")
