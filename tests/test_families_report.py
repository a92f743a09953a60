"""The families population check and report: a check that fails for rules that pick non-hunting modes,
the picks read from the eigenvectors agree with the kernels', the plausible ranges from the physics, and
the shipped files are current."""
import dataclasses
import json

import numpy as np
import pytest

from robusthunt.analysis import families as fam
from robusthunt.analysis import models
from robusthunt.analysis.mode_physics import klingel_frequency
from robusthunt.forensics import families as ff
from robusthunt.forensics import families_report as fr
from robusthunt.model import units
from robusthunt.model.car import GROUPS
from robusthunt.model.modes import energy_shares, group_index
from robusthunt.model.stability import hunting_zeta
from robusthunt.model.statespace import system_parts
from robusthunt.search.population import load_population

N = 60
CONDS = [(200.0, 0.05), (350.0, 0.17), (350.0, 0.3)]


@pytest.fixture(scope="module")
def setup():
    return models.load("physical")


@pytest.fixture(scope="module")
def small(setup):
    designs = load_population().designs[:N]
    table = ff.population_modes(designs, CONDS, setup=setup)
    families = fam.classify(table, fam.load_thresholds())
    return designs, table, families


def test_the_check_fails_for_the_share_only_rule(setup, small):
    _, table, families = small
    share_only = ff.share_only(setup.rule)
    assert share_only.min_wheelset_share == setup.rule.min_wheelset_share
    c = ff.family_check(ff.rule_picks(table, share_only), families, 0)
    assert not c["passes"] and c["counts"]["frame"] > 0


def test_the_check_fails_for_a_rule_that_admits_frame_modes(setup, small):
    _, table, families = small
    loose = dataclasses.replace(ff.share_only(setup.rule), min_wheelset_share=0.0)
    c = ff.family_check(ff.rule_picks(table, loose), families, 0)
    assert not c["passes"] and c["non_hunting"] == c["counts"]["frame"] + c["counts"]["other"] > 0


def test_the_check_passes_the_classification_rule_and_counts_every_evaluation(small):
    _, table, families = small
    c = ff.family_check(ff.classification_picks(table, families), families, 0)
    assert c["passes"] and c["n_evaluations"] == N * len(CONDS)
    assert sum(c["counts"].values()) == c["n_evaluations"]


def test_rule_picks_from_the_eigenvectors_agree_with_the_kernel(setup, small):
    designs, table, _ = small
    picks = ff.rule_picks(table, setup.rule)
    for k, (kmh, lam) in enumerate(CONDS):
        z_kernel = hunting_zeta(designs, kmh, lam, setup=setup)
        z_table = table["zeta"].to_numpy()[picks[k]]
        assert np.sum(np.abs(z_kernel - z_table) < 1e-6) >= N - 1, (kmh, lam)


def test_switching_counts_a_hand_built_grid():
    conds = [(350.0, 0.05), (350.0, 0.1), (350.0, 0.15)]
    pf = np.array([["carbody_hunting", "bogie_hunting", "carbody_hunting", "frame"],
                   ["carbody_hunting", "bogie_hunting", "bogie_hunting", "bogie_hunting"],
                   ["carbody_hunting", "bogie_hunting", "bogie_hunting", "none"]], dtype=object)
    s = ff.switching(pf, conds, 350.0, np.array([0.05, 0.1, 0.15]))
    assert s == {"n_designs": 4, "carbody_bogie": 1, "any_change": 2, "non_hunting": 1}


def test_plausible_ranges_are_the_shares_of_rigid_motions(setup):
    v = setup.vehicle
    parts = system_parts(v)
    model = parts.model
    groups = group_index(model)
    rspec = ff.load_report_spec()
    r = ff.plausible_ranges(CONDS, rspec, setup=setup)
    # every body sideways by the same amount: the wheelset share is the upper end of min_wheelset_share
    lateral = np.array([1.0 if n.startswith("y_") else 0.0 for n in model.dof_names])
    w = energy_shares(lateral[:, None], model.mass, groups)[0, GROUPS.index("wheelset")]
    assert r["min_wheelset_share"][1] == pytest.approx(w, rel=1e-12)
    # one bogie moving as a rigid unit, sideways or in yaw: the frame's share; the cap's lower end is the larger
    frame = next(b for b in model.bodies if b.name == "frame1")
    wheelsets = [b for b in model.bodies if b.group == "wheelset"][:2]
    shares = []
    for motion in ("lateral", "yaw"):
        phi = np.zeros(model.ndof)
        for b in [frame, *wheelsets]:
            if motion == "lateral":
                phi[b.y_index] = 1.0
            else:
                phi[b.psi_index] = 1.0
                phi[b.y_index] = b.x - frame.x
        shares.append(energy_shares(phi[:, None], model.mass, groups)[0, GROUPS.index("frame")])
    assert r["max_frame_share"] == pytest.approx((max(shares), 1.0), rel=1e-12)
    wk = klingel_frequency(float(units.kmh_to_ms(350.0)), 0.3, v.r_0, v.l0) / (2 * np.pi)
    assert r["f_max_hz"][1] == pytest.approx(wk) and r["f_max_hz"][0] < wk
    assert r["f_min_hz"] == rspec.f_min_range


def test_range_changes_count_nothing_at_the_rules_own_value(setup, small):
    _, table, _ = small
    rule = setup.rule
    same = {"min_wheelset_share": (rule.min_wheelset_share, rule.min_wheelset_share)}
    out = ff.range_changes(table, rule, same, 3)
    assert out["min_wheelset_share"]["changed"] == [0, 0, 0]
    wide = ff.range_changes(table, rule, {"min_wheelset_share": (0.0, 0.13)}, 5)["min_wheelset_share"]
    assert wide["changed_anywhere"] >= max(x for x in wide["changed"] if x is not None) > 0


def test_shipped_thresholds_are_current_and_rederive_on_a_small_population(setup):
    derived = json.loads(fam.DERIVED.read_text(encoding="utf-8"))
    spec, rspec = fam.load_spec(), ff.load_report_spec()
    designs = load_population(rspec.population).designs[:rspec.n_designs]
    conds = ff.index_conditions(setup)
    assert derived["key"] == fr.report_key(setup, designs, conds, spec, rspec)
    assert json.loads(fr.REPORT.read_text(encoding="utf-8"))["key"] == derived["key"]
    assert derived["inputs"]["n_designs"] >= 2000
    # re-derived from 200 designs at every index condition, the tree sorts the modes as the shipped thresholds do
    table = ff.population_modes(designs[:200], conds, setup=setup)
    th, _ = fam.derive_thresholds(table, spec)
    assert np.mean(fam.classify(table, th, spec) == fam.classify(table, fam.load_thresholds(), spec)) > 0.99


def test_bad_report_inputs_name_the_field(tmp_path):
    text = fam.SPEC.read_text(encoding="utf-8").replace("n_points = 11", "n_points = 1")
    p = tmp_path / "families.toml"
    p.write_text(text, encoding="utf-8")
    with pytest.raises(fam.FamiliesError, match="field 'ranges'"):
        ff.load_report_spec(p)


def test_shipped_summary_is_rendered_from_the_shipped_report():
    derived = json.loads(fam.DERIVED.read_text(encoding="utf-8"))
    report = json.loads(fr.REPORT.read_text(encoding="utf-8"))
    assert fr.SUMMARY.read_text(encoding="utf-8") == fr.markdown(derived, report)
    assert report["n_designs"] >= 2000 and not report["checks"]["share_only"]["passes"]
