"""robusthunt.beyond.moo: NSGA-II on problems with an analytic front, then a tiny vehicle run and the
DOE side (evaluations-to-k, hypervolume, matching rules)."""
import dataclasses

import numpy as np
import pandas as pd
import pytest

pytest.importorskip("pymoo")

from robusthunt.analysis import models  # noqa: E402
from robusthunt.analysis.indices import evaluator  # noqa: E402
from robusthunt.beyond import moo, moo_compare
from robusthunt.model import units  # noqa: E402
from robusthunt.search import doe


def schaffer(x):
    """Schaffer N.1: f1 = x^2, f2 = (x - 2)^2; Pareto set x in [0, 2], front f2 = (sqrt f1 - 2)^2."""
    return np.column_stack([x[:, 0] ** 2, (x[:, 0] - 2) ** 2]), None


def test_nsga2_finds_the_schaffer_front_and_its_hypervolume():
    r = moo.run_nsga2(n_gen=30, pop_size=40, seed=1, fun=schaffer, bounds=[[-10, 10]], names=["x"],
                      objective_names=["f1", "f2"])
    assert r.n_evaluations == len(r.history) == 40 + 29 * 40
    assert list(r.history["evaluation"]) == list(range(1, r.n_evaluations + 1))
    front = r.pareto()
    x = front["x"].to_numpy()
    assert len(front) >= 20 and np.all((x >= -1e-3) & (x <= 2 + 1e-3))
    assert np.allclose(front["f2"], (np.sqrt(front["f1"]) - 2) ** 2, atol=1e-6)
    assert front["f1"].min() < 0.01 and front["f1"].max() > 3.9          # the whole front is covered
    # hypervolume w.r.t. (4, 4): 16 - integral_0^4 (sqrt f - 2)^2 df = 16 - 8/3
    hv = moo_compare.hypervolume_curve(r.history, ref_point=[4.0, 4.0], objectives=["f1", "f2"], ideal=[0, 0],
                               normalise=False)
    assert hv["hypervolume"].is_monotonic_increasing
    exact = 16 - 8 / 3
    assert abs(hv["hypervolume"].iloc[-1] - exact) / exact < 0.01


def test_nsga2_respects_constraints():
    # the same problem with x >= 1 (g = 1 - x <= 0): the front shrinks to x in [1, 2]
    def f(x):
        return {"F": schaffer(x)[0], "G": 1.0 - x[:, :1]}
    r = moo.run_nsga2(n_gen=20, pop_size=30, seed=2, fun=f, bounds=[[-10, 10]], n_ieq_constr=1)
    assert {"g0", "cv", "feasible"} <= set(r.history.columns)
    x = r.pareto()["x0"].to_numpy()
    assert len(x) > 5 and np.all((x >= 1 - 1e-9) & (x <= 2 + 1e-3))
    assert np.array_equal(r.history["feasible"], r.history["x0"] >= 1)


@pytest.fixture(scope="module")
def tiny_ev():
    return evaluator(settings=dataclasses.replace(models.load().settings, n_par=20))


def test_vehicle_nsga2_tiny_budget(tiny_ev):
    r = moo.run_nsga2(n_gen=2, pop_size=8, seed=3, evaluator=tiny_ev)
    h = r.history
    assert list(h.columns) == list(moo.HISTORY_COLUMNS)
    assert r.n_evaluations == 16 == r.config["n_evaluations"] and list(h["generation"].unique()) == [1, 2]
    assert r.config["n_par"] == 20 and r.objectives == moo.OBJECTIVES
    # eigen-solves: 1 + 1 + n_conicities per design, plus the std_par samples actually used (<= 20, sequential)
    n_lam = tiny_ev.settings.n_conicities
    assert (h["n_solves"] == 2 + n_lam + h["std_par_n"]).all() and (h["std_par_n"] <= 20).all()
    assert r.n_solves == int(h["n_solves"].sum())
    # the recorded indices are the kernels' (std_par only where the cheap three passed)
    d = h[list(units.DESIGN_COLUMNS)].to_numpy()
    assert np.allclose(h["zeta_norm"], tiny_ev.zeta_norm(d), equal_nan=True)
    ran = h["std_par_n"] > 0
    assert h.loc[~ran, "std_par"].isna().all()
    full = tiny_ev.std_par(d[ran.to_numpy()])[0]
    ok = h.loc[ran, "feasible"].to_numpy()
    assert np.allclose(h.loc[ran, "std_par"].to_numpy()[ok], full[ok])
    assert np.array_equal(h["feasible"], moo_compare.satisfies(h, None, tiny_ev.thresholds))
    # box bounds respected
    from robusthunt.analysis.designspace import load_design_space
    sp = load_design_space()
    assert np.all(d >= sp.lower - 1e-12) and np.all(d <= sp.upper + 1e-12)


def test_doe_history_and_evaluations_to_k(tiny_ev):
    settings = tiny_ev.settings
    res = doe.run(n_sets=40, seed=4, settings=settings, progress=False)
    h = moo_compare.doe_history(res, n_conicities=settings.n_conicities)
    assert list(h.columns) == list(moo.HISTORY_COLUMNS) and list(h["evaluation"]) == list(range(1, 41))
    # solves: 1 for everybody, +1 when zeta_norm reached, +n_conicities std_lambda reached, + std_par_n
    reached_norm = res["failed_at"] != "zeta_low"
    reached_lam = reached_norm & (res["failed_at"] != "zeta_norm")
    assert (h["n_solves"] == 1 + reached_norm + settings.n_conicities * reached_lam + res["std_par_n"].fillna(0)).all()
    assert np.array_equal(h["feasible"], res["passed"])
    for cond in (None, 1, 2, 3):
        ok = moo_compare.satisfies(h, cond, tiny_ev.thresholds)
        k = int(ok.sum())
        if k:
            assert moo_compare.evaluations_to_k(h, cond, k, tiny_ev.thresholds) == int(np.flatnonzero(ok)[-1]) + 1
            assert moo_compare.evaluations_to_k(h, cond, 1, tiny_ev.thresholds) == int(np.flatnonzero(ok)[0]) + 1
        assert moo_compare.evaluations_to_k(h, cond, k + 1, tiny_ev.thresholds) is None
    assert moo_compare.resolve_condition("Third").index == "std_lambda"
    assert moo_compare.resolve_condition(2).max == 0.035
    # duplicates count once
    dup = pd.concat([h, h.assign(evaluation=h["evaluation"] + 40)], ignore_index=True)
    assert moo_compare.found_curve(dup, None, tiny_ev.thresholds)["n_found"].iloc[-1] == int(h["feasible"].sum())
    hv = moo_compare.hypervolume_curve(h, n_points=5, thresholds=tiny_ev.thresholds)
    assert hv["hypervolume"].between(0, 1).all() and hv["evaluation"].iloc[-1] == 40
    ga = moo.run_nsga2(n_gen=2, pop_size=8, seed=5, evaluator=tiny_ev).history
    # a 16-design GA may find no feasible design: compare with all it evaluated then (the shape is tested here)
    cmp = moo_compare.matching_rules_compare(h[h.feasible], ga[ga.feasible] if ga.feasible.any() else ga)
    assert set(cmp) == {"bins", "distance", "correlations", "n"} and len(cmp["correlations"]) == 15
    assert np.allclose(cmp["bins"].groupby("parameter")["doe_share"].sum(), 1.0)
    assert cmp["distance"]["tv_distance"].between(0, 1).all()
