"""The identification of the unstated model values (robusthunt.identification.identify, issue #7)."""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from edits import replaced
from robusthunt import paths
from robusthunt.analysis import indices, models
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.identification import acceptance as acceptance_module
from robusthunt.identification import fit, identify
from robusthunt.model import batch_kernels, modes, stability, statespace, units, vehicle

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def result() -> dict:
    res = identify.load_result()
    assert res is not None, "data/generated/identified/identification.json is missing: run `robusthunt identify`"
    return res


@pytest.fixture(scope="module")
def published() -> pd.DataFrame:
    return pd.read_csv(paths.PAPER_TABLE3, comment="#")


# ------------------------------------------------------------------ kernel and predictions

def test_multi_rule_kernel_equals_single_rule_kernel():
    v = vehicle.load_vehicle(paths.HANDBOOK / "vehicle.toml")
    parts = statespace.system_parts(v)
    rules = [modes.HuntingRule(0.5, 12.0, 0.05), modes.HuntingRule(1.0, 12.0, 0.02), modes.HuntingRule(0.5, 8.0, 0.2),
             modes.HuntingRule(0.0, 14.0, 0.001, 1.0, 0.6)]
    rng = np.random.default_rng(3)
    d = np.column_stack([rng.uniform(10, 100, 20), rng.uniform(3, 15, 20), rng.uniform(300, 5000, 20),
                         rng.uniform(10, 50, 20), rng.uniform(5, 25, 20), rng.uniform(5, 25, 20)])
    theta = statespace.design_coefficients(units.design_to_si(d))
    bases = np.array([statespace.affine_basis(parts, 350 / 3.6, lam) for lam in (0.05, 0.3)])
    R = np.array([r.as_row() for r in rules])
    mass, groups, rel = stability.kernel_inputs(parts, rules[0])[:3]
    multi = batch_kernels.hunting_zeta_rules(bases, theta, mass, groups, rel, R)
    for j, r in enumerate(rules):
        for b in range(len(bases)):
            one = batch_kernels.hunting_zeta_batch(bases[b], theta, mass, groups, rel, *r.as_row())[0]
            np.testing.assert_array_equal(multi[:, b, j], one)


def test_predict_matches_robust_indices(published):
    m = models.load("handbook")
    d = published[list(units.DESIGN_COLUMNS)].to_numpy(float)
    pred = fit.predict(d, [m.rule], [m.settings], setup=m)[0, 0]
    ref = indices.robust_indices(d, m)
    np.testing.assert_allclose(pred, ref[list(indices.INDEX_NAMES)].to_numpy(), rtol=0, atol=1e-12)


def test_evaluate_counts_the_sets_passing_table1(published):
    """fit.Context.evaluate: the loss of :meth:`losses` and the sets passing all four thresholds,
    counted here from robust_indices with the same perturbations (the screening's first rows)."""
    ctx = fit.Context(identify.load_candidates(paths.PHYSICAL / "model_candidates.toml"), identify.load_evidence())
    loss, passing = ctx.evaluate(ctx.base, [{}], [{}], 50)
    np.testing.assert_array_equal(loss, ctx.losses(ctx.base, [{}], [{}], 50))
    setup = ctx.base.replace(settings=dataclasses.replace(ctx.base.settings, n_par=50))
    ref = indices.robust_indices(ctx.targets.designs, setup)
    th = load_thresholds()
    ok = np.ones(len(ref), bool)
    for name in indices.INDEX_NAMES:
        ok &= np.asarray(th[name].passes(ref[name].to_numpy(float)), bool)
    assert passing.shape == (1, 1) and int(passing[0, 0]) == int(ok.sum())


# ------------------------------------------------------------------ loss

def test_set_losses_dead_band_and_ranges():
    th, conds = load_thresholds(), load_conditions()
    targets = identify.FitTargets(("a",), np.ones((1, 6)), np.array([[-0.25, -0.20, 0.035, 0.10]]),
                                  np.full((1, 4), 0.005), np.array([True]), np.array([2]), 6)
    inside = np.array([[[-0.254, -0.196, 0.034, 0.104]]])        # all within ±0.005, condition 2 met
    assert identify.set_losses(inside, targets, th, conds, 0.005)[0, 0] == 0.0
    # zeta_norm off by 0.015: 0.010 beyond the dead band = 2 scale steps -> 4
    off = np.array([[[-0.25, -0.215, 0.034, 0.10]]])
    assert identify.set_losses(off, targets, th, conds, 0.005)[0, 0] == pytest.approx(4.0)
    # std_par 0.04 is within 0.005 of Table 3 but misses the Second Condition (<= 0.035) by 0.005 -> 1
    cond = np.array([[[-0.25, -0.20, 0.04, 0.10]]])
    assert identify.set_losses(cond, targets, th, conds, 0.005)[0, 0] == pytest.approx(1.0)
    # no hunting mode: large, finite
    nan = np.array([[[np.nan, -0.20, 0.034, 0.10]]])
    assert np.isfinite(identify.set_losses(nan, targets, th, conds, 0.005)[0, 0])
    assert identify.set_losses(nan, targets, th, conds, 0.005)[0, 0] > 1000


# ------------------------------------------------------------------ data files

def _write(tmp_path, text, name="c.toml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_candidates_file_is_valid_and_complete():
    c = identify.load_candidates()
    fields = {x.field for x in c.continuous} | {d.field for d in c.discrete}
    for required in ("b_yd", "creep_factor", "carbody_inertias_exchanged", "n_ld", "x_joint_inboard", "n_primary",
                     "min_wheelset_share", "f_min_hz", "std_lambda.n_conicities", "std_par.ddof"):
        assert required in fields
    for x in c.continuous:
        assert x.min < x.prior <= x.max or x.min <= x.prior < x.max
        assert x.reason and x.source
    assert any("Fig. 11" in n["name"] for n in c.not_identifiable)


@pytest.mark.parametrize("change, message", [
    (("min = 1.00", "min = 1.50"), "continuous[0].min': range upside down"),
    (('field = "b_yd"', 'field = "m_w"'), "continuous[0].field': 'm_w' cannot be a vehicle candidate"),
    (("prior = 1.35", "prior = 2.0"), "continuous[0].prior'"),
    (("values = [2, 1]\nprior = 2", "values = [2, 1]\nprior = 3"), "prior': 3 is not one of the values"),
])
def test_bad_candidates_name_file_and_field(tmp_path, change, message):
    text = paths.MODEL_CANDIDATES.read_text(encoding="utf-8")
    assert change[0] in text
    p = _write(tmp_path, replaced(text, change[0], change[1], 1))
    with pytest.raises(identify.IdentificationError) as err:
        identify.load_candidates(p)
    assert str(p) in str(err.value) and message in str(err.value)


def test_bad_evidence_role_is_refused(tmp_path):
    text = replaced(paths.EVIDENCE.read_text(encoding="utf-8"), 'role = "holdout"', 'role = "maybe"', 1)
    p = _write(tmp_path, text, "e.toml")
    with pytest.raises(identify.IdentificationError, match=r"e.toml: field 'fact\[\d+\].role'"):
        identify.load_evidence(p)


def test_evidence_roles_as_declared():
    ev = identify.load_evidence()
    fit, hold = ev[ev.role == "fit"], ev[ev.role == "holdout"]
    assert (fit.kind == "table3").sum() == 24
    assert set(fit.kind) == {"table3", "passes_table1", "condition"}
    assert set(hold.kind) == {"count", "rule_search", "rule_sets"}
    assert (hold.kind == "count").sum() == 3
    assert (fit[fit.kind == "table3"].tolerance == 0.005).all()


def test_holdout_facts_cannot_influence_the_fit(tmp_path):
    """The identification reads fit facts only: dropping every hold-out fact changes nothing it uses."""
    text = paths.EVIDENCE.read_text(encoding="utf-8")
    blocks = text.split("[[fact]]")
    kept = [b for b in blocks[1:] if 'role = "holdout"' not in b]
    p = _write(tmp_path, blocks[0] + "".join("[[fact]]" + b for b in kept), "fit_only.toml")
    full, fit_only = identify.load_evidence(), identify.load_evidence(p)
    assert len(fit_only) < len(full)
    a, b = identify.fit_targets(full), identify.fit_targets(fit_only)
    for f in dataclasses.fields(a):
        np.testing.assert_array_equal(np.asarray(getattr(a, f.name)), np.asarray(getattr(b, f.name)))
    c = identify.load_candidates()
    assert identify.config_key(c, full) == identify.config_key(c, fit_only)


def _model_dir(tmp_path, name: str, hand: str, identified: str | None = None):
    """A vehicle file ``hand`` and, if given, its generated identified.toml, in a folder of their own."""
    folder = tmp_path / name
    folder.mkdir()
    if identified is not None:
        (folder / "identified.toml").write_text(identified, encoding="utf-8")
    return _write(folder, hand, "vehicle.toml")


def test_vehicle_identified_section(tmp_path):
    """Identified values come from identified.toml beside the vehicle file: merged, never given twice."""
    text = (paths.HANDBOOK / "vehicle.toml").read_text(encoding="utf-8")
    line = next(l for l in text.splitlines() if l.startswith("b_yd"))
    moved = replaced(text, line + "\n", "")
    ident = "[identified]\n" + replaced(line, "b_yd  = { value = 1.35", "b_yd = { value = 1.2") + "\n"
    v = vehicle.load_vehicle(_model_dir(tmp_path, "moved", moved, ident))
    assert v.b_yd == pytest.approx(1.2)
    with pytest.raises(vehicle.VehicleFileError, match="b_yd'"):       # missing without its generated file
        vehicle.load_vehicle(_model_dir(tmp_path, "alone", moved))
    p = _model_dir(tmp_path, "twice", text, "[identified]\n" + line + "\n")
    with pytest.raises(vehicle.VehicleFileError, match="identified.b_yd': given twice") as exc:
        vehicle.load_vehicle(p)
    assert str(p.with_name("identified.toml")) in str(exc.value)       # the generated file is named
    wrong = "[identified]\nm_w = { value = 1, unit = \"kg\" }\n"
    with pytest.raises(vehicle.VehicleFileError, match="identified.m_w': belongs in section"):
        vehicle.load_vehicle(_model_dir(tmp_path, "wrong", text, wrong))
    with pytest.raises(vehicle.VehicleFileError, match="'identified': belongs in the generated identified.toml"):
        vehicle.load_vehicle(_model_dir(tmp_path, "inside", moved + "\n" + ident))
    with pytest.raises(vehicle.VehicleFileError, match="'paper': belongs in the hand-edited vehicle file"):
        vehicle.load_vehicle(_model_dir(tmp_path, "paper", moved, ident + "[paper]\n"))
    bad = replaced(text, 'creep_factor = { value = 1.0', 'creep_factor = { value = -0.5')
    with pytest.raises(vehicle.VehicleFileError, match=r"assumed.creep_factor': must be positive"):
        vehicle.load_vehicle(_write(tmp_path, bad, "v4.toml"))


# ------------------------------------------------------------------ the handbook model stays available

def test_handbook_model_gives_the_table3_numbers_of_before():
    """Regression: robusthunt/data/models/handbook/ reproduces the Table 3 indices of commit b7bdee2 to 1e-11.

    That table was computed with LAPACK on another CPU; the default solver (HQR) agrees with LAPACK
    to about 1e-12 in these indices, and LAPACK's own last bits depend on the CPU (OpenBLAS chooses
    its kernels by CPU), so the regression is to 1e-11, not bit for bit."""
    ref = pd.read_csv(DATA / "handbook_table3.csv", comment="#")
    pub = pd.read_csv(paths.PAPER_TABLE3, comment="#")
    m = models.load("handbook")
    ours = indices.robust_indices(pub[list(units.DESIGN_COLUMNS)].to_numpy(float), m)
    np.testing.assert_allclose(ours[list(indices.INDEX_NAMES)].to_numpy(), ref[list(indices.INDEX_NAMES)].to_numpy(),
                               rtol=0, atol=1e-11)


# ------------------------------------------------------------------ the adopted result

def test_stored_identification_is_current(result):
    assert result["key"] == identify.config_key(identify.load_candidates(), identify.load_evidence()), \
        "data/generated/identified/identification.json is stale: rerun `robusthunt identify --force`"


def test_adopted_values_are_the_identified_ones(result):
    m = models.load("identified")
    c = identify.load_candidates()
    chosen = result["chosen"]
    for x in (*c.continuous, *c.discrete):
        if x.target == "vehicle":
            assert getattr(m.vehicle, x.field) == pytest.approx(chosen[x.field], rel=1e-9), x.field
        elif x.target == "rule":
            assert getattr(m.rule, x.field) == pytest.approx(chosen[x.field]), x.field
        else:
            assert getattr(m.settings, identify.SETTINGS_FIELDS[x.field]) == chosen[x.field], x.field
    ident = {r["name"] for r in vehicle.identified_table(paths.VEHICLE)}
    assert {x.field for x in c.continuous if x.target == "vehicle"} <= ident


def test_identified_values_inside_their_ranges(result):
    c = identify.load_candidates()
    frac = float(c.settings["bound_flag_fraction"])
    ident = {r["name"]: r for r in vehicle.identified_table(paths.VEHICLE)}
    for x in c.continuous:
        p = result["profiles"]["continuous"][x.field]
        lo, hi = p["interval"]
        assert x.min <= lo <= p["value"] <= hi <= x.max
        near = min(p["value"] - x.min, x.max - p["value"]) <= frac * (x.max - x.min)
        assert bool(p["at_bound"]) == near                   # a bool (older results) or the end ("min", "max", "")
        if x.target == "vehicle":
            assert bool(ident[x.field]["at_bound"]) == near    # the flag reaches the vehicle file
    for d in c.discrete:
        assert result["chosen"][d.field] in d.values


@pytest.fixture(scope="module")
def default_result() -> dict:
    res = identify.load_result(paths.generated("physical") / "identification.json")
    assert res is not None, ("data/generated/physical/identification.json is missing: "
                             "run `robusthunt --model physical identify`")
    return res


def _default_indices(published):
    d = published[list(units.DESIGN_COLUMNS)].to_numpy(float)
    return indices.robust_indices(d, models.load())


def test_default_model_meets_table3_acceptance(published, default_result):
    """Issues #7, #13: Table 3 MAE of the default model within the accepted bounds (data/evidence.toml)."""
    assert models.DEFAULT == "physical"
    acc = identify.acceptance()
    ours = _default_indices(published)
    # the default model is the physical one: the same indices as its identification result
    np.testing.assert_allclose(ours[list(indices.INDEX_NAMES)].to_numpy(), np.array(default_result["predicted"]),
                               rtol=0, atol=1e-12)
    mae = (ours[list(indices.INDEX_NAMES)] - published[list(indices.INDEX_NAMES)]).abs().mean()
    for name in indices.INDEX_NAMES:
        assert mae[name] <= acc["table3_mae_max"][name], (name, mae[name])


def test_default_model_is_predictive_for_every_index(default_result):
    """Issue #13, point 3: left out within cv_ratio_max of in sample and no worse than unfitted."""
    verdicts = acceptance_module.per_index_verdicts(default_result["mae"], default_result["cv_mae"],
                                                    default_result["prior_mae"])
    assert all(v["predictive"] for v in verdicts.values()), verdicts


@pytest.mark.xfail(strict=True, reason="NOT MET by the identification of 2026-12-24: s1 misses its own First "
                   "Condition (zeta_low -0.2367 against -0.25) by 0.0133, more than zeta_low's MAE 0.0116; the "
                   "manuscript's misses table and physMissesWithinMae report it. Strict: passing means removing "
                   "this mark.")
def test_default_model_misses_lie_within_its_own_error(published, default_result):
    """Every Table 1 / own-condition miss of s1-s6 is smaller than the model's Table 3 MAE of that index."""
    ours = _default_indices(published)
    rows = acceptance_module.misses(ours[list(indices.INDEX_NAMES)].to_numpy(), list(published["set"]),
                                    load_thresholds(), load_conditions(),
                                    list(identify.fit_targets(identify.load_evidence()).condition),
                                    default_result["mae"], models.load().settings.n_par)
    assert all(r["within_mae"] for r in rows), rows


def _table1_misses(published) -> dict[str, dict[str, float]]:
    """set -> {index: how far the default model's value lies outside Table 1's range} (misses only)."""
    ours = _default_indices(published)
    th = load_thresholds()
    out = {}
    for i, name in enumerate(published["set"]):
        out[name] = {}
        for n in indices.INDEX_NAMES:
            x = float(ours.iloc[i][n])
            beyond = max(th[n].min - x, x - th[n].max)
            if not th[n].passes(np.array([x]))[0]:
                assert beyond > 0, (name, n, x)
                out[name][n] = beyond
    return out


def test_default_model_passes_table1_on_all_six_sets(published):
    """Pinned (notebook 00, the manuscript): since the identification of 2026-12-23 all six sets pass
    every threshold of Table 1 (before it, four).  A miss of any set fails here."""
    misses = _table1_misses(published)
    assert sorted(misses) == ["s1", "s2", "s3", "s4", "s5", "s6"]
    assert all(not m for m in misses.values()), misses


def test_default_model_passes_min_sets_of_table1(published):
    acc = identify.acceptance()
    passing = sum(not m for m in _table1_misses(published).values())
    assert passing >= acc["min_sets_passing_table1"]


def test_result_reports_cross_validation_beside_in_sample(result):
    acc = identify.acceptance()
    for name in indices.INDEX_NAMES:
        assert name in result["mae"] and name in result["cv_mae"]
        assert result["cv_ratio"][name] == pytest.approx(result["cv_mae"][name] / result["mae"][name])
    assert result["predictive"] == all(r <= acc["cv_ratio_max"] for r in result["cv_ratio"].values())
    assert len(result["folds"]) == 6
    # published values never leave the comparison: the result's predictions are computed, not copied
    assert not np.allclose(np.array(result["predicted"]), np.array(result["published"]))


# ------------------------------------------------------------------ a small end-to-end run

@pytest.mark.slow
@pytest.mark.e2e
def test_identify_end_to_end_small(tmp_path):
    """The whole identification (grid, screening, refinement, six folds) on a small grid: `make test-all`."""
    text = paths.MODEL_CANDIDATES.read_text(encoding="utf-8")
    text = replaced(replaced(text, "grid = 10", "grid = 2"), "grid = 6", "grid = 2")
    text = replaced(text, "screen_n_par = 100", "screen_n_par = 10")
    text = replaced(text, 'base_vehicle = "../handbook/vehicle.toml"',
                    f'base_vehicle = "{paths.HANDBOOK}/vehicle.toml"')
    text = replaced(text, 'base_rule = "../handbook/hunting_rule.toml"',
                    f'base_rule = "{paths.HANDBOOK}/hunting_rule.toml"')
    text = replaced(text, 'base_settings = "../handbook/index_settings.toml"',
                    f'base_settings = "{paths.HANDBOOK}/index_settings.toml"')
    # keep two discrete candidates; drop the others
    head, _, rest = text.partition("[[discrete]]")
    blocks = ["[[discrete]]" + b for b in ("[[discrete]]" + rest).split("[[discrete]]")[1:]]
    keep = [b for b in blocks if 'field = "n_ld"' in b or 'field = "std_par.ddof"' in b]
    tail = blocks[-1][blocks[-1].index("[[held]]"):]
    keep = [k.split("[[held]]")[0] for k in keep]
    p = _write(tmp_path, head + "".join(keep) + tail.split("[[held]]")[0] + "[[held]]" + tail.split("[[held]]", 1)[1])
    res = identify.identify(p, progress=False, holdout=False)
    assert set(res["chosen"]) == {"b_yd", "creep_factor", "n_ld", "std_par.ddof"}
    assert res["n_grid_points"] == 4 and res["n_combinations"] == 4
    g = res["grid_passing"]
    assert g["n_choices"] == 16 and 0 <= g["best_grid_passing"] <= g["max_passing"] <= 6
    assert g["by_passing"]["0"]["n_choices"] == 16 and g["by_passing"]["0"]["least_loss"] == pytest.approx(
        min(r["grid_loss"] for r in res["candidates_table"]))
    assert 1.0 <= res["chosen"]["b_yd"] <= 1.45 and 0.5 <= res["chosen"]["creep_factor"] <= 1.0
    assert res["loss"] <= res["grid_loss"]
    assert len(res["folds"]) == 6
    json.dumps(res)


# ------------------------------------------------------------------ the physical model

@pytest.fixture(scope="module")
def physical_result():
    from robusthunt.identification import evidence
    res = identify.load_result(paths.generated("physical") / "identification.json")
    cands = evidence.load_candidates(paths.PHYSICAL / "model_candidates.toml")
    assert res["key"] == identify.config_key(cands, identify.load_evidence()), "physical identification stale"
    return res


def test_physical_rule_and_settings_are_not_fitted():
    """The physical candidates hold no rule and no settings value: both are fixed before the fit."""
    from robusthunt.identification import evidence
    cands = evidence.load_candidates(paths.PHYSICAL / "model_candidates.toml")
    assert all(c.target == "vehicle" for c in (*cands.continuous, *cands.discrete))
    m = models.load("physical")
    assert m.rule == modes.load_hunting_rule(paths.PHYSICAL / "hunting_rule.toml")
    assert np.isfinite(m.rule.max_frame_relative)      # the frame test: the frames' motion relative to rigid bogies
    assert m.settings.n_conicities == 26 and m.settings.ddof_par == 1


def test_physical_model_is_its_identification(published, physical_result):
    """robusthunt/data/models/physical/ gives the indices the identification predicted, and its per-index verdicts
    follow from the reported MAEs (left out <= ratio x in sample and <= unfitted)."""
    m = models.load("physical")
    d = published[list(units.DESIGN_COLUMNS)].to_numpy(float)
    ours = indices.robust_indices(d, m)
    np.testing.assert_allclose(ours[list(indices.INDEX_NAMES)].to_numpy(), np.array(physical_result["predicted"]),
                               rtol=0, atol=1e-12)
    mae = (ours[list(indices.INDEX_NAMES)] - published[list(indices.INDEX_NAMES)]).abs().mean()
    ratio_max = identify.acceptance()["cv_ratio_max"]
    for name in indices.INDEX_NAMES:
        v = physical_result["acceptance"][name]
        assert v["in_sample"] == pytest.approx(mae[name], abs=1e-12)
        assert v["predictive"] == (v["left_out"] <= ratio_max * v["in_sample"] and v["left_out"] <= v["unfitted"])
    # the refinement's record: the winner among the restarts, with its own convergence flag
    starts = physical_result["refine_starts"]
    best = min(starts, key=lambda r: r["loss"])
    assert len(starts) == identify.load_candidates(paths.PHYSICAL / "model_candidates.toml").settings["refine_restarts"]
    assert physical_result["refine_converged"] == best["converged"]
    assert physical_result["loss"] == pytest.approx(best["loss"], rel=1e-12)
