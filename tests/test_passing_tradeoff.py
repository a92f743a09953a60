"""What passing more typical sets costs on the identification's candidate grid (issue 13)."""
import numpy as np
import pytest

from robusthunt.identification import evidence
from robusthunt.identification.fit import Grid, passing_tradeoff
from robusthunt.paper.identification_checks import passing_tradeoff_macros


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
    from robusthunt.identification import checks
    from robusthunt.paper import identification_checks as tables

    res = json.loads((paths.generated("physical") / "identification.json").read_text(encoding="utf-8"))
    out = checks.screen_against_full(res, paths.PHYSICAL / "model_candidates.toml")
    assert out["full_n_par"] == models.load("physical").settings.n_par and out["screen_n_par"] < out["full_n_par"]
    # the full sample gives the stored indices of the result
    np.testing.assert_allclose(out["std_par_full"], np.array(res["predicted"])[:, indices.INDEX_NAMES.index("std_par")],
                               rtol=0, atol=1e-12)
    assert out["passing_full"] == sum(res["verdicts"]["passes_table1"])
    assert 0 <= out["passing_screen"] <= 6 and out["passes_full"] == res["verdicts"]["passes_table1"]
    # the screened std(ζ_par): robust_indices with the first screen_n_par perturbation rows
    import dataclasses

    from robusthunt.identification import fit, identify
    c = identify.load_candidates(paths.PHYSICAL / "model_candidates.toml")
    chosen = fit.apply_choice(models.load("physical"), res["chosen"], c)
    small = chosen.replace(settings=dataclasses.replace(chosen.settings, n_par=out["screen_n_par"]))
    ref = indices.robust_indices(identify.fit_targets(identify.load_evidence()).designs, small)
    np.testing.assert_allclose(out["std_par_screen"], ref["std_par"].to_numpy(), rtol=0, atol=1e-12)
    th = load_thresholds()
    by_hand = [all(lo <= v <= hi for v, (lo, hi) in zip(row, [(th[n].min, th[n].max) for n in indices.INDEX_NAMES]))
               for row in ref[list(indices.INDEX_NAMES)].to_numpy()]
    assert out["passes_screen"] == by_hand
    assert out["solves_full"] - out["solves_screen"] == out["full_n_par"] - out["screen_n_par"]
    frame = tables.screen(out, res, load_thresholds()["std_par"].max)
    assert list(frame.index) == [*res["sets"], "sets passing Table 1"]
    assert list(frame.iloc[-1, :2]) == [out["passing_screen"], out["passing_full"]]
    gp = tables.grid_passing(res)
    assert list(gp.index) == list(range(7)) and gp["grid choices"].iloc[0] == res["grid_passing"]["n_choices"]


def _small_physical(tmp_path):
    """The physical candidates with 20 perturbations and at most 6 refinement evaluations."""
    from edits import replaced
    from robusthunt import paths
    settings = (paths.PHYSICAL / "index_settings.toml").read_text(encoding="utf-8")
    (tmp_path / "index_settings.toml").write_text(replaced(settings, "n_samples = 1000", "n_samples = 20"),
                                                  encoding="utf-8")
    cands = (paths.PHYSICAL / "model_candidates.toml").read_text(encoding="utf-8")
    cands = replaced(cands, 'base_vehicle = "../handbook/vehicle.toml"',
                     f'base_vehicle = "{paths.HANDBOOK}/vehicle.toml"')
    cands = replaced(cands, 'base_rule = "hunting_rule.toml"', f'base_rule = "{paths.PHYSICAL}/hunting_rule.toml"')
    cands = replaced(cands, "screen_n_par = 100", "screen_n_par = 10")
    cands = replaced(cands, "refine_maxfev = 300", "refine_maxfev = 6")
    path = tmp_path / "model_candidates.toml"
    path.write_text(cands, encoding="utf-8")
    return path


def test_full_sample_refinement_minimises_the_same_loss(tmp_path):
    import json

    from robusthunt import paths
    from robusthunt.identification import checks, fit, identify

    cands_path = _small_physical(tmp_path)
    res = json.loads((paths.generated("physical") / "identification.json").read_text(encoding="utf-8"))
    out = checks.full_sample_refinement(res, cands_path)
    assert out["key"] == res["key"] and out["n_par"] == 20 and 1 <= out["evaluations"] <= 8
    fields = [c.field for c in evidence.load_candidates(cands_path).continuous]
    assert out["start"]["values"] == {f: res["chosen"][f] for f in fields}
    # the start's loss and passes, recomputed here from robust_indices (the reference path) with
    # every (20) perturbation
    from robusthunt.analysis import indices
    from robusthunt.analysis.thresholds import load_conditions, load_thresholds
    c = identify.load_candidates(cands_path)
    ctx = fit.Context(c, identify.load_evidence())
    ref = indices.robust_indices(ctx.targets.designs, fit.apply_choice(ctx.base, res["chosen"], c))
    pred = ref[list(indices.INDEX_NAMES)].to_numpy()
    th = load_thresholds()
    loss = identify.set_losses(pred, ctx.targets, th, load_conditions(), 0.005)
    assert out["start"]["loss"] == pytest.approx(float(loss.sum()), rel=1e-9)
    assert out["start"]["passing"] == int(sum(all(th[n].min <= v <= th[n].max for n, v in
                                                  zip(indices.INDEX_NAMES, row)) for row in pred))
    assert out["refined"]["loss"] <= out["start"]["loss"]


def test_full_sample_cache_follows_the_identification_key(tmp_path, monkeypatch):
    import json

    from robusthunt import paths
    from robusthunt.identification import checks, identify

    res_path = tmp_path / "identification.json"
    res = json.loads((paths.generated("physical") / "identification.json").read_text(encoding="utf-8"))
    res_path.write_text(json.dumps(res), encoding="utf-8")
    monkeypatch.setitem(identify.IDENTIFICATIONS, "small", (_small_physical(tmp_path), res_path, False))
    first = checks.cached_full_sample_refinement("small")
    cache = tmp_path / "identification_full_sample.json"
    assert json.loads(cache.read_text(encoding="utf-8")) == first
    cache.write_text(json.dumps({**first, "seconds": -1.0}), encoding="utf-8")
    assert checks.cached_full_sample_refinement("small")["seconds"] == -1.0       # current: read back
    res_path.write_text(json.dumps({**res, "key": "0" * 16}), encoding="utf-8")
    assert checks.cached_full_sample_refinement("small")["key"] == "0" * 16        # stale: recomputed
    cache.write_text("{not json", encoding="utf-8")
    with pytest.raises(identify.IdentificationError, match="identification_full_sample.json: corrupt"):
        checks.cached_full_sample_refinement("small")


def test_shipped_full_sample_check_is_current():
    import json

    from robusthunt import paths
    stored = json.loads((paths.generated("physical") / "identification_full_sample.json").read_text(encoding="utf-8"))
    res = json.loads((paths.generated("physical") / "identification.json").read_text(encoding="utf-8"))
    assert stored["key"] == res["key"] and stored["n_par"] == 1000 and stored["converged"]
    assert stored["start"]["passing"] == sum(res["verdicts"]["passes_table1"])
    assert stored["refined"]["loss"] <= stored["start"]["loss"]


def test_passes_all_is_every_index_within_its_range():
    from robusthunt.analysis.thresholds import load_thresholds
    from robusthunt.names import INDEX_NAMES
    th = load_thresholds()
    inside = [th[n].min if np.isfinite(th[n].min) else th[n].max for n in INDEX_NAMES]
    rows = np.array([inside, inside, inside])
    rows[1, INDEX_NAMES.index("std_par")] = th["std_par"].max + 1e-9
    rows[2, INDEX_NAMES.index("zeta_low")] = np.nan
    np.testing.assert_array_equal(th.passes_all(rows), [True, False, False])
    assert th.passes_all(rows[None]).shape == (1, 3)
