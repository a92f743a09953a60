"""The claims registry (robusthunt.paper.claims): every agreement statement of the abstract and the
Conclusions is a claim macro generated from a verdict, and nothing there is typed by hand.

Each claim is listed below (:data:`SENTENCES`) with the verdict it comes from and the words it
must write in each branch of that verdict; the branches are driven by small fake inputs, so a
claim that may flip when the model is refitted (an index no longer shown predictive, the
population check passing or failing) is tested both ways.  The checker
(robusthunt.paper.claims_check) is run on paper/main.tex, and on copies with a hand-typed
number, count or qualifier injected, which it must report.
"""
import dataclasses
import json
import re

import numpy as np
import pytest

from robusthunt import paths
from robusthunt.analysis import verdicts
from robusthunt.cli import claims as cli_claims
from robusthunt.identification import evidence, identify
from robusthunt.paper import claims, claims_check, claims_files, latex

MAIN = (paths.PAPER / "main.tex").read_text(encoding="utf-8")
INDEX = ("zeta_low", "zeta_norm", "std_par", "std_lambda")

#: claim -> (the verdict it comes from, in words; the phrase it writes in each branch below)
SENTENCES = {
    "claimTableThreeFit": ("Table 3 at the fit's own tolerance", "2 of the 12 published index values"),
    "claimTableThreeReport": ("Table 3 at the report's tolerance", "reproduced"),
    "claimPredictive": ("prediction report per index", "shown predictive"),
    "claimPredictiveCriterion": ("the prediction report's bounds", "within 1.5 times"),
    "claimMaeChange": ("in-sample against unfitted MAE", "cuts"),
    "claimSets": ("the typical sets' Table 1 and condition verdicts", "pass the paper's thresholds"),
    "claimShareOrigin": ("the rule against its derivation and the first fit's share", "are not derived"),
    "claimShareOriginShort": ("the same, for the Conclusions", "include a reading, not derived"),
    "claimFamilies": ("the family of the picks per index (families report)", "follows carbody hunting"),
    "claimMixing": ("the same, for the Conclusions", "mix carbody and bogie hunting"),
    "claimPopulation": ("the families check of the default rule", "fails the population check"),
    "claimPopulationShort": ("the same, for the Conclusions", "fails the population check"),
    "claimEarlier": ("the first identification's fit, frame picks and prediction", "more closely"),
    "claimRules": ("verdict counts of rules and statements", "are reproduced"),
    "claimRulesHold": ("the same, for the Conclusions", "are reproduced"),
    "claimCounts": ("verdicts of the three single-index counts", "times the paper's counts"),
    "claimCountsFar": ("the same, for the Conclusions", "remain far from the paper's"),
    "claimVerdictNot": ("the report's negative verdict", "not reproduced"),
}


def _result(offsets_cv, mae_in=0.1, prior=0.5):
    """A fake identification of three sets: published 1, 2, 3 (naive MAE 1.0), in sample off by
    ``mae_in``, left out by ``offsets_cv[j]`` per index, unfitted by ``prior``."""
    pub = np.array([[1.0] * 4, [2.0] * 4, [3.0] * 4])
    return {"sets": ["s1", "s2", "s3"], "published": pub.tolist(), "predicted": (pub + mae_in).tolist(),
            "cv_predicted": (pub + np.array(offsets_cv)).tolist(), "prior_predicted": (pub + prior).tolist(),
            "mae": dict.fromkeys(INDEX, mae_in), "prior_mae": dict.fromkeys(INDEX, prior),
            "verdicts": {"passes_table1": [True, True, False], "meets_condition": [True, True, True]},
            "chosen": {"min_wheelset_share": 0.02}}


def _inputs(**over) -> claims.ClaimInputs:
    ident = _result([0.12] * 4)
    ident["predicted"][0][0] = 1.004     # s1 zeta_low off by 0.004: within 0.005
    ident["predicted"][1][1] = 2.004     # s2 zeta_norm
    ident["predicted"][2][3] = 3.3       # s3 std_lambda off by 0.3: the largest deviation
    earlier = _result([0.06] * 4, mae_in=0.05)
    base = claims.ClaimInputs(
        ident=ident, fit_tol=np.full((3, 4), 0.005), report_tol=dict.fromkeys(INDEX, 0.2), misses=[0.001, 0.0025],
        prediction_criteria={"min_sets_beating_unfitted": 2, "cv_ratio_max": 1.5}, earlier=earlier,
        earlier_population={"frame_picks": 7, "n_evaluations": 100},
        families={"checks": {"default": {"n_evaluations": 90, "non_hunting": 3, "max_non_hunting_picks": 0,
                                         "passes": False},
                             "share_only": {"n_evaluations": 90, "non_hunting": 40, "max_non_hunting_picks": 0,
                                            "passes": False}},
                  "switching": {"default": {"carbody_bogie": 5, "n_designs": 20}}},
        low_picks={"carbody_hunting": 1.0, "bogie_hunting": 0.0}, norm_picks={"carbody_hunting": 0.75,
                                                                             "bogie_hunting": 0.25},
        rule_share=0.02,
        rule_counts={"search": {verdicts.REPRODUCED: 5, verdicts.PARTLY: 2, verdicts.NOT: 1},
                     "sets": {verdicts.REPRODUCED: 4, verdicts.PARTLY: 1, verdicts.NOT: 0}},
        counts=[{"word": w, "ratio": r, "verdict": verdicts.NOT} for w, r in (("First", "17.7"), ("Second", "63.4"),
                                                                              ("Third", "9.9"))])
    return dataclasses.replace(base, **over)


def _text(name, **over):
    return claims.REGISTRY[name].render(_inputs(**over))


# ------------------------------------------------------------------------- the registry
def test_each_claim_is_listed_with_its_verdict_and_says_it():
    assert set(SENTENCES) == set(claims.REGISTRY)
    out = claims.macros(_inputs())
    for name, (_, phrase) in SENTENCES.items():
        assert claims.REGISTRY[name].verdict, name
        assert phrase in out[name], (name, out[name])


def test_every_claim_is_used_in_the_manuscript_and_every_used_claim_is_registered():
    used = set(re.findall(r"\\(claim[A-Za-z]+)", MAIN))
    assert used == set(claims.REGISTRY)


def test_the_claims_are_a_numbers_fragment(tmp_path):
    latex.update_numbers(tmp_path, claims.SECTION, claims.macros(_inputs()))
    defined = latex.parse_numbers(tmp_path / "numbers.tex")
    assert set(claims.REGISTRY) <= set(defined)
    assert (tmp_path / "numbers-claims.json").is_file()


# ------------------------------------------------------------------------- each claim, both branches
def test_table3_counts_the_fit_tolerance_first_and_names_the_worst_value():
    text = _text("claimTableThreeFit")
    # two values within 0.005 (set by hand above), the others 0.1 off; worst: s3 std_lambda, 0.3
    assert text.startswith("2 of the 12 published index values")
    assert r"$\pm$0.005" in text and r"0.300 in $\mathrm{std}(\zeta_{\lambda})$ of $s_3$" in text
    ident = _result([0.12] * 4, mae_in=0.001)
    assert _text("claimTableThreeFit", ident=ident).startswith("all 12 published index values")


def test_table3_report_tolerance_gives_the_three_verdicts():
    # report tolerance 0.2: 11 values 0.1 or less off (reproduced), s3 std_lambda 0.3 (partly: <= 2 x 0.2)
    assert "11 reproduced, 1 partly and 0 not" in _text("claimTableThreeReport")
    tight = dict.fromkeys(INDEX, 0.01)
    assert "2 reproduced, 0 partly and 10 not" in _text("claimTableThreeReport", report_tol=tight)


def test_manuscript_puts_the_fit_tolerance_before_the_report_tolerance():
    for part, (_, body) in claims_check.sections(MAIN).items():
        assert 0 <= body.find(r"\claimTableThreeFit") < body.find(r"\claimTableThreeReport"), part


@pytest.mark.parametrize("cv, words", [
    ([0.12] * 4, "the fit is shown predictive for every index"),
    ([0.12, 0.12, 0.6, 0.6], r"the fit is shown predictive for $\zeta_{low}$ and $\zeta_{norm}$ and not shown "
                             r"predictive for $\mathrm{std}(\zeta_{par})$ and $\mathrm{std}(\zeta_{\lambda})$"),
    ([0.6] * 4, "the fit is not shown predictive for any index"),
    ([0.16] * 4, "the fit is not shown predictive for any index"),   # left out 1.6 x in sample > 1.5
])
def test_predictive_in_every_branch(cv, words):
    assert _text("claimPredictive", ident=_result(cv)) == words


def test_population_check_passes_or_fails():
    fails = _text("claimPopulation")
    assert fails.startswith("3 non-hunting picks of this rule in 90 evaluations") and "the rule fails" in fails
    ok = {"checks": {"default": {"n_evaluations": 90, "non_hunting": 0, "max_non_hunting_picks": 0, "passes": True},
                     "share_only": {"n_evaluations": 90, "non_hunting": 40, "max_non_hunting_picks": 0,
                                    "passes": False}}, "switching": _inputs().families["switching"]}
    passes = _text("claimPopulation", families=ok)
    assert passes.startswith("no non-hunting pick of this rule") and "the rule passes" in passes
    assert _text("claimPopulationShort", families=ok).endswith("the rule passes the population check")


def test_families_say_which_index_follows_which_family_and_which_mix():
    text = _text("claimFamilies")
    assert text.startswith(r"$\zeta_{low}$ follows carbody hunting (100\,\% of the picks), $\zeta_{norm}$ mixes "
                           r"carbody (75\,\% of the picks) and bogie hunting (25\,\%), and 5 designs (25\,\%) switch")
    assert _text("claimMixing") == r"$\zeta_{norm}$ and $\mathrm{std}(\zeta_{\lambda})$ mix carbody and bogie hunting"
    none = {**_inputs().families, "switching": {"default": {"carbody_bogie": 0, "n_designs": 20}}}
    bogie = {"carbody_hunting": 0.0, "bogie_hunting": 1.0}
    assert _text("claimMixing", families=none, norm_picks=bogie) == "no index mixes carbody and bogie hunting"
    assert r"$\zeta_{norm}$ follows bogie hunting" in _text("claimFamilies", families=none, norm_picks=bogie)
    assert _text("claimMixing", families=none) == r"$\zeta_{norm}$ mixes carbody and bogie hunting"


def test_sets_name_the_failing_and_say_all_when_none_fails():
    text = _text("claimSets")
    assert text.startswith("2 of the 3 typical sets pass the paper's thresholds (failing: $s_3$)")
    assert "all 3 lie in the range of their own single-index condition (2 if a set must pass" in text
    assert "each of the 2 misses lies at most 0.0025 beyond its bound" in text
    ident = {**_result([0.12] * 4), "verdicts": {"passes_table1": [True] * 3, "meets_condition": [True] * 3}}
    text = _text("claimSets", ident=ident, misses=[])
    assert text.startswith("all 3 typical sets pass") and "misses" not in text and "failing" not in text
    assert "; its one miss lies 0.0133 beyond its bound" in _text("claimSets", misses=[0.0133])


def test_mae_change_cuts_only_when_every_index_is_lower():
    assert _text("claimMaeChange").startswith("cuts the mean absolute error")
    worse = {**_inputs().ident, "mae": {**dict.fromkeys(INDEX, 0.1), "std_par": 0.9}}
    text = _text("claimMaeChange", ident=worse)
    assert text.startswith("changes the mean absolute error") and r"not lower for $\mathrm{std}(\zeta_{par})$" in text


def test_share_origin_and_the_earlier_fit_follow_their_inputs():
    assert _text("claimShareOrigin") == ("are not derived: its wheelset threshold is a reading equal to the first "
                                         "identification's fitted value")
    assert _text("claimShareOrigin", rule_share=0.05).startswith("are not derived from the current model")
    assert _text("claimShareOriginShort", rule_share=0.05) == "are not derived from the current model"
    derived = _text("claimShareOrigin", rule_share=0.00331, rule_derived=True)
    assert derived.startswith("are derived before the fit, none chosen")
    assert derived.endswith("its wheelset threshold (0.00331) is not the first identification's fitted value (0.02)")
    assert _text("claimShareOriginShort", rule_derived=True) == "are derived before the fit"
    text = _text("claimEarlier")    # earlier in-sample MAE 0.05 < 0.1: more closely; 7 frame picks
    assert "more closely" in text and "hunting in 7 of 100 evaluations" in text
    assert "its fit is shown predictive for every index" in text
    text = _text("claimEarlier", earlier=_result([0.6] * 4, mae_in=0.2),
                 earlier_population={"frame_picks": 0, "n_evaluations": 100})
    assert "less closely" in text and "its rule picks no frame mode in 100 evaluations" in text
    assert "its fit is not shown predictive for any index" in text


def test_rules_and_counts_write_the_verdict_words():
    assert _text("claimRules") == "5 + 4 are reproduced, 2 + 1 partly and 1 + 0 not (search-based + set-based)"
    assert _text("claimRulesHold").startswith("5 of 8 matching rules")
    assert _text("claimCounts").endswith("(0 reproduced, 0 partly and 3 not)")
    assert _text("claimCountsFar").startswith("remain far from the paper's")
    good = [{"word": "First", "ratio": "1.0", "verdict": verdicts.REPRODUCED}] * 3
    assert _text("claimCountsFar", counts=good).startswith("are reproduced")
    mixed = [good[0], {"word": "Second", "ratio": "9.0", "verdict": verdicts.NOT}]
    assert "in part like the paper's" in _text("claimCountsFar", counts=mixed)


# ------------------------------------------------------------------------- the inputs from the files
def _fragments():
    words = ("Reproduced", "Partly", "Not")
    return {"03": {**{f"nRulesSearch{w}": v for w, v in zip(words, ("1\\,011", "5", "2"))},
                   **{f"countRatio{w}": "2.0" for w in ("First", "Second", "Third")},
                   **{f"countVerdict{w}": verdicts.PARTLY for w in ("First", "Second", "Third")}},
            "04": {f"nRulesSets{w}": v for w, v in zip(words, ("10", "4", "2"))}}


def test_fragment_counts_are_read_back_and_a_missing_one_is_named():
    rule_counts, counts = claims_files.fragment_inputs(_fragments())
    assert rule_counts["search"] == {verdicts.REPRODUCED: 1011, verdicts.PARTLY: 5, verdicts.NOT: 2}
    assert [c["verdict"] for c in counts] == [verdicts.PARTLY] * 3
    with pytest.raises(ValueError, match="nRulesSetsNot"):
        claims_files.fragment_inputs({"03": _fragments()["03"], "04": {}})


def test_shipped_identification_gives_the_claims(tmp_path):
    for section, vals in _fragments().items():
        latex.update_numbers(tmp_path, section, vals)
    claims_files.write(tmp_path)
    out = latex.parse_numbers(tmp_path / "numbers.tex")
    r = json.loads((paths.generated(paths.DEFAULT_MODEL) / "identification.json").read_text(encoding="utf-8"))
    pub, pred = np.array(r["published"], float), np.array(r["predicted"], float)
    ok = np.isfinite(pub)
    tol = identify.fit_targets(evidence.load_evidence()).tol         # each table3 fact's tolerance (data/evidence.toml)
    within = int((np.abs(pred - pub)[ok] <= tol[ok] + 1e-12).sum())
    assert out["claimTableThreeFit"].startswith(f"{within} of the {int(ok.sum())} published" if within < ok.sum()
                                                else f"all {int(ok.sum())} published")
    assert "1\\,011 + 10 are reproduced" in out["claimRules"]


# ------------------------------------------------------------------------- the checker
def test_the_manuscript_types_no_agreement_word_or_number_in_the_abstract_and_conclusions():
    found = claims_check.check_text(MAIN)
    assert not found, "\n".join(f"line {f.line}: {f.what} {f.text!r} ({f.part})" for f in found)


def _inject(text: str, where: str, what: str) -> str:
    anchor = r"\end{abstract}" if where == "abstract" else r"\bibliographystyle"
    return text.replace(anchor, what + "\n" + anchor, 1)


@pytest.mark.parametrize("where", ["abstract", "conclusions"])
@pytest.mark.parametrize("typed, kind, word", [
    ("Of the 24 values, most match.", "number", "24"),
    ("Four of them match.", "number word", "Four"),
    ("The fit is predictive.", "qualifier", "predictive"),
    ("Most values are reproduced.", "qualifier", "reproduced"),
    ("Our values agree with the paper's.", "qualifier", "agree"),
    ("The rule was fixed before the fit.", "qualifier", "fixed"),
    ("It picks no frame mode.", "qualifier", "no frame"),
    ("All sets pass.", "qualifier", "All"),
    ("Every index is fitted.", "qualifier", "Every"),
    (r"\physWithinFitTol{} values are close.", "superseded macro", "physWithinFitTol"),
])
def test_the_checker_reports_what_is_typed_by_hand(where, typed, kind, word):
    found = claims_check.check_text(_inject(MAIN, where, typed))
    assert (where, kind, word) in {(f.part, f.what, f.text) for f in found}


def test_the_checker_reads_the_two_parts_only():
    typed = _inject(MAIN, "abstract", "")
    outside = typed.replace(r"\section{Introduction}", r"\section{Introduction}All 24 values agree.", 1)
    assert outside != typed and claims_check.check_text(outside) == []
    with pytest.raises(ValueError, match="Conclusions"):
        claims_check.sections(r"\begin{abstract}x\end{abstract}")


def test_the_command_line_exits_one_on_a_finding(tmp_path, capsys):
    bad = tmp_path / "main.tex"
    bad.write_text(_inject(MAIN, "abstract", "All 24 agree."), encoding="utf-8")
    assert cli_claims.main([str(bad)]) == 1
    assert "'24'" in capsys.readouterr().out
    (tmp_path / "good.tex").write_text(MAIN, encoding="utf-8")
    assert cli_claims.main([str(tmp_path / "good.tex")]) == 0
