"""What passing more typical sets costs on the identification's candidate grid (issue 13)."""
import numpy as np

from robusthunt.identification.fit import Grid
from robusthunt.identification.identify import passing_tradeoff
from robusthunt.paper.identification import passing_tradeoff_macros


def _grid():
    # 2 structures x 3 points, one rule and one setting, 6 sets
    loss = np.zeros((2, 3, 1, 1, 6))
    loss[..., 0] = np.array([[10.0, 20.0, 30.0], [40.0, 5.0, 60.0]])[..., None, None]
    passing = np.array([[4, 5, 6], [3, 4, 5]])[..., None, None]
    return Grid([{}, {}], [{}, {}, {}], [{}], [{}], loss, 0.0, passing)


def test_least_loss_for_each_number_of_sets_passing():
    out = passing_tradeoff(_grid(), (1, 1, 0, 0))
    assert (out["n_choices"], out["max_passing"], out["best_grid_passing"]) == (6, 6, 4)
    by = out["by_passing"]
    assert [by[str(k)]["least_loss"] for k in range(7)] == [5.0, 5.0, 5.0, 5.0, 5.0, 20.0, 30.0]
    assert [by[str(k)]["n_choices"] for k in range(7)] == [6, 6, 6, 6, 5, 3, 1]


def test_no_choice_reaching_k_has_no_loss():
    g = _grid()
    g.passing[:] = np.minimum(g.passing, 4)
    out = passing_tradeoff(g, (0, 0, 0, 0))
    assert out["by_passing"]["5"] == {"n_choices": 0, "least_loss": None}
    m = passing_tradeoff_macros({"grid_passing": out})
    assert m["physGridMaxPassing"] == "4" and "physGridLeastLossFive" not in m


def test_macros_name_the_cost_of_each_count_above_the_best():
    m = passing_tradeoff_macros({"grid_passing": passing_tradeoff(_grid(), (1, 1, 0, 0))})
    assert (m["physGridChoices"], m["physGridBestPassing"], m["physGridLeastLoss"]) == ("6", "4", "5.0")
    assert (m["physGridLeastLossFive"], m["physGridChoicesPassingFive"], m["physGridLeastLossSix"]) == (
        "20.0", "3", "30.0")
    assert "physGridLeastLossFour" not in m


def test_screen_against_full_counts_passes_with_both_samples():
    """The stored physical identification: its chosen values, std(ζ_par) screened and full."""
    import json

    from robusthunt import paths
    from robusthunt.analysis import indices, models
    from robusthunt.analysis.thresholds import load_thresholds
    from robusthunt.identification import identify
    from robusthunt.paper import identification as tables

    res = json.loads((paths.PHYSICAL / "identification.json").read_text(encoding="utf-8"))
    out = identify.screen_against_full(res, paths.PHYSICAL / "model_candidates.toml")
    assert out["full_n_par"] == models.load("physical").settings.n_par and out["screen_n_par"] < out["full_n_par"]
    # the full sample gives the stored indices of the result
    np.testing.assert_allclose(out["std_par_full"], np.array(res["predicted"])[:, indices.INDEX_NAMES.index("std_par")],
                               rtol=0, atol=1e-12)
    assert out["passing_full"] == sum(res["verdicts"]["passes_table1"])
    assert 0 <= out["passing_screen"] <= 6 and out["passes_full"] == res["verdicts"]["passes_table1"]
    assert out["solves_full"] - out["solves_screen"] == out["full_n_par"] - out["screen_n_par"]
    frame = tables.screen(out, res, load_thresholds()["std_par"].max)
    assert list(frame.index) == [*res["sets"], "sets passing Table 1"]
    assert list(frame.iloc[-1, :2]) == [out["passing_screen"], out["passing_full"]]
    gp = tables.grid_passing(res)
    assert list(gp.index) == list(range(7)) and gp["grid choices"].iloc[0] == res["grid_passing"]["n_choices"]
