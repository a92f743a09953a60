"""What notebook 04 used to compute inline (issue 14, point 6), now in robusthunt.paper: its
quick-mode run sizes (robusthunt/data/paper/search.toml), the grids of Figs. 11-13, the root loci, the
ζ maps, the critical speeds, the sets passing Table 1 and its macros.  References: the plain
numpy/scipy hunting ζ (robusthunt.model.stability.hunting_zeta_reference), the sign of ζ either
side of a critical speed, hand-made index tables."""
import math

import numpy as np
import pandas as pd
import pytest

from robusthunt.analysis import models, table3, verdicts
from robusthunt.analysis.designspace import load_paper_search
from robusthunt.analysis.thresholds import load_thresholds
from robusthunt.datafiles import DataFileError
from robusthunt.model import stability
from robusthunt.names import INDEX_NAMES
from robusthunt.paper import macros, params, typical_sets
from robusthunt.paper.rules.registry import RuleCheck

SETUP = models.load("identified")
#: notebook 04's defaults (its parameters cell)
DEFAULTS = {"quick": False, "locus_conicity": 0.17, "locus_speed_min_kmh": 20.0, "locus_speed_max_kmh": 800.0,
            "locus_n_speeds": 40, "locus_speed_kmh": 350.0, "locus_conicity_min": 0.02, "locus_conicity_max": 0.5,
            "locus_n_conicities": 25, "map_speed_min_kmh": 100.0, "map_speed_max_kmh": 600.0, "map_n_speeds": 26,
            "map_conicity_min": 0.02, "map_conicity_max": 0.5, "map_n_conicities": 25, "f_max_hz": 15.0}


def test_quick_stability_sizes_come_from_the_data_file(tmp_path):
    q = typical_sets.load_quick_stability()
    assert set(q) == {"map_n_speeds", "map_n_conicities", "sensitivity_n_par"}
    assert typical_sets.stability_sizes({**DEFAULTS, "quick": True}, 1000) == q
    assert typical_sets.stability_sizes(DEFAULTS, 1000) == {"map_n_speeds": 26, "map_n_conicities": 25,
                                                      "sensitivity_n_par": 1000}
    f = tmp_path / "search.toml"
    f.write_text("n_sets = 10\n[quick_stability]\nmap_n_speeds = 11\nmap_n_conicities = 1\nsensitivity_n_par = 5\n")
    with pytest.raises(DataFileError, match=r"search\.toml: field 'quick_stability\.map_n_conicities'"):
        typical_sets.load_quick_stability(f)
    f.write_text("n_sets = 10\n")
    with pytest.raises(DataFileError, match="quick_stability"):
        typical_sets.load_quick_stability(f)


def test_stored_search_size_is_the_run_of_make_paper():
    paper = load_paper_search()
    assert params.stored_search_size({"quick": True}) == (paper["quick_n_sets"], paper["seed"])
    assert params.stored_search_size({"quick": False}) == (paper["n_sets"], paper["seed"])


def test_grids_are_even_and_include_their_ends():
    g = typical_sets.grids(DEFAULTS, 11, 13)
    assert len(g.locus_speeds_kmh) == 40 and g.locus_speeds_kmh[[0, -1]].tolist() == [20.0, 800.0]
    assert np.allclose(np.diff(g.locus_speeds_kmh), 20.0)
    assert len(g.locus_conicities) == 25 and np.allclose(np.diff(g.locus_conicities), 0.02)
    assert g.map_speeds_kmh.tolist() == [100.0 + 50.0 * k for k in range(11)]
    assert len(g.map_conicities) == 13 and np.allclose(np.diff(g.map_conicities), 0.04)
    assert (g.locus_conicity, g.locus_speed_kmh) == (0.17, 350.0)


def _sets(k: int = 2):
    published = table3.load_published()
    return [str(s) for s in published["set"]][:k], table3.designs(published)[:k]


def test_zeta_maps_and_loci_match_the_reference_hunting_zeta():
    sets, designs = _sets()
    g = typical_sets.Grids(0.17, np.array([200.0, 400.0]), 350.0, np.array([0.1, 0.3]),
                           np.array([150.0, 450.0]), np.array([0.05, 0.25, 0.45]))
    maps = typical_sets.zeta_maps(sets, designs, g, SETUP)
    assert list(maps) == sets and maps[sets[0]].shape == (2, 3)
    for s, d in zip(sets, designs):
        for i, v in enumerate(g.map_speeds_kmh):
            for j, lam in enumerate(g.map_conicities):
                ref = stability.hunting_zeta_reference(d, v, lam, setup=SETUP)
                assert maps[s][i, j] == pytest.approx(float(np.ravel(ref)[0]), abs=1e-9)
    over_speed, over_conicity = typical_sets.root_loci(sets, designs, g, SETUP)
    for s, d in zip(sets, designs):
        h = over_speed[s][over_speed[s]["hunting"]]
        assert sorted(h["speed_kmh"]) == [200.0, 400.0] and set(h["conicity"]) == {0.17}
        for v, z in zip(h["speed_kmh"], h["zeta"]):
            ref = stability.hunting_zeta_reference(d, v, 0.17, setup=SETUP)
            assert z == pytest.approx(float(np.ravel(ref)[0]), abs=1e-9)
        c = over_conicity[s][over_conicity[s]["hunting"]]
        assert sorted(c["conicity"]) == [0.1, 0.3] and set(c["speed_kmh"]) == {350.0}


def test_critical_speeds_bracket_the_sign_change_of_the_hunting_zeta():
    sets, designs = _sets(1)
    crit = typical_sets.critical_speeds(sets, designs, [0.30, 0.17, 0.30], SETUP)
    assert list(crit.index) == sets
    assert list(crit.columns) == [(0.17, "hunting"), (0.17, "any"), (0.30, "hunting"), (0.30, "any")]
    for lam in (0.17, 0.30):
        v = crit.loc[sets[0], (lam, "hunting")]
        if math.isfinite(v):
            below = stability.hunting_zeta_reference(designs[0], v - 1.0, lam, setup=SETUP)
            above = stability.hunting_zeta_reference(designs[0], v + 1.0, lam, setup=SETUP)
            assert float(np.ravel(below)[0]) < 0 <= float(np.ravel(above)[0])
        assert crit.loc[sets[0], (lam, "any")] <= v + 0.01     # any mode goes unstable no later


def test_n_passing_by_hand():
    thr = load_thresholds()
    inside = {i: (thr[i].min if math.isfinite(thr[i].min) else thr[i].max) for i in INDEX_NAMES}
    ours = pd.DataFrame([inside, {**inside, "std_par": thr["std_par"].max + 0.01},
                         {**inside, "zeta_low": math.nan}, inside], index=["s1", "s2", "s3", "s4"])
    assert typical_sets.n_passing(ours, thr) == 2


def test_sensitivity_setup_and_symbols():
    assert typical_sets.sensitivity_setup(SETUP, SETUP.settings.n_par) is SETUP
    small = typical_sets.sensitivity_setup(SETUP, 100)
    assert small.settings.n_par == 100 and small.vehicle == SETUP.vehicle and SETUP.settings.n_par != 100
    assert typical_sets.by_symbol({"s1": 1, "s6": 2}) == {"$s_1$": 1, "$s_6$": 2}


def test_stability_macros():
    sets = ["s1", "s2"]
    ours = pd.DataFrame({"zeta_low": [-0.3, -0.25], "zeta_norm": [0.2, 0.1], "std_par": [0.03, 0.04],
                         "std_lambda": [0.05, 0.06]}, index=sets)
    frame = pd.DataFrame({"verdict": [verdicts.REPRODUCED, verdicts.PARTLY, verdicts.NOT, verdicts.NOT]})
    crit = pd.DataFrame({(0.17, "hunting"): [412.345, math.inf], (0.17, "any"): [400.0, 500.0]}, index=sets)
    rules = [RuleCheck("a", "", "", "", verdicts.REPRODUCED), RuleCheck("b", "", "", "", verdicts.PARTLY)]
    mae = dict.fromkeys(INDEX_NAMES, 0.0124)
    m = macros.stability_macros(ours=ours, mae=mae, frame=frame, critical=crit, critical_conicity=0.17, rules=rules,
                                n_passing=1, model="identified", other="handbook", alt_mae=mae, alt_rules=rules[:1],
                                alt_n_passing=0, params=DEFAULTS, map_speeds_kmh=np.linspace(100, 600, 11),
                                map_conicities=np.linspace(0.02, 0.5, 13),
                                model_rules={"identified": rules, "handbook": rules[:1], "physical": rules[1:]})
    assert (m["rulesSetsIdentifiedReproduced"], m["rulesSetsIdentifiedPartly"], m["rulesSetsIdentifiedNot"]) == (
        "1", "1", "0")
    assert (m["rulesSetsHandbookReproduced"], m["rulesSetsPhysicalReproduced"], m["rulesSetsPhysicalPartly"]) == (
        "1", "0", "1")
    assert (m["oursZetaLowSOne"], m["oursStdLambdaSTwo"], m["maeZetaNorm"]) == ("$-$0.300", "0.060", "0.012")
    assert (m["critHuntingSOne"], m["critHuntingSTwo"], m["critConicity"]) == ("412", r"$\infty$", "0.17")
    assert (m["nValues"], m["nValuesReproduced"], m["nValuesPartly"], m["nValuesNot"]) == ("4", "1", "1", "2")
    assert (m["nRulesSets"], m["nRulesSetsReproduced"], m["nRulesSetsPartly"], m["nRulesSetsNot"]) == (
        "2", "1", "1", "0")
    assert (m["altRulesSetsReproduced"], m["altRulesSetsPartly"], m["nSetsPassing"], m["altNSetsPassing"]) == (
        "1", "0", "1", "0")
    assert (m["mapGrid"], m["mapSpeedRange"], m["mapConicityRange"]) == (r"11\,$\times$\,13", "100--600", "0.02--0.5")
    assert (m["locusSpeedRange"], m["locusConicityRange"], m["locusNSpeeds"], m["fMaxHz"]) == (
        "20--800", "0.02--0.5", "40", "15")
    assert (m["modelName"], m["otherModel"]) == ("identified", "handbook")


def test_sets_by_condition():
    assert typical_sets.sets_by_condition({"s2": 1, "s5": 3, "s1": 1}) == {1: ("s2", "s1"), 3: ("s5",)}
    # Table 3 of the paper: s1, s2 from the First Condition, s3, s4 from the Second, s5, s6 from the Third
    from robusthunt.forensics import set_conditions
    assert typical_sets.sets_by_condition(set_conditions()) == {1: ("s1", "s2"), 2: ("s3", "s4"), 3: ("s5", "s6")}
