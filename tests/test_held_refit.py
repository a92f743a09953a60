"""The held-refit check (robusthunt.identification.held_refit) and its manuscript sentences
(robusthunt.paper.held_text)."""
from __future__ import annotations

import copy
import json

import pytest

from robusthunt import paths
from robusthunt.identification import acceptance, held_refit
from robusthunt.paper import held_text

RESULT = paths.generated("physical") / "identification.json"
CACHE = paths.generated("physical") / "identification_held_refit.json"


@pytest.fixture(scope="module")
def result() -> dict:
    return json.loads(RESULT.read_text(encoding="utf-8"))


def test_a_held_entry_becomes_a_continuous_candidate_in_si():
    c = held_refit.as_continuous({"field": "h_c", "unit": "m", "min": 1.6, "max": 1.9}, 1.75)
    assert (c.field, c.min, c.max, c.prior, c.grid, c.physical_limit) == ("h_c", 1.6, 1.9, 1.75, 1, "")
    mm = held_refit.as_continuous({"field": "h_c", "unit": "mm", "min": 1600, "max": 1900}, 1.75)
    assert (mm.min, mm.max) == pytest.approx((1.6, 1.9), rel=1e-12)     # 1 mm = 1e-3 m


def test_nothing_is_refitted_when_every_profile_justifies_its_hold(result):
    res = copy.deepcopy(result)
    res["profiles"]["delta"] = 1e9          # every gain is within an enormous threshold
    out = held_refit.held_refit(res, paths.PHYSICAL / "model_candidates.toml")
    assert out["fields"] == [] and out["evaluations"] == 0 and out["loss"] == res["loss"]


def test_the_shipped_check_belongs_to_the_result_and_refits_the_unjustified_heights(result):
    out = json.loads(CACHE.read_text(encoding="utf-8"))
    assert out["key"] == result["key"]
    delta = result["s2"] * 1.0             # profile_delta = 1 (the candidates file) times s^2
    assert delta == pytest.approx(result["profiles"]["delta"])
    # the gain recomputed here from the profile points (the least loss over the range, the kept value's
    # loss being the identified loss), not through acceptance.held_verdicts
    unjustified = sorted(f for f, h in result["held"].items() if result["loss"] - min(h["loss"]) > delta)
    assert sorted(out["fields"]) == unjustified
    assert out["loss"] <= out["start_loss"]
    assert set(out["at_undeclared_bound"]) <= set(out["values"])


def test_the_sentence_says_why_each_height_is_held(result):
    out = json.loads(CACHE.read_text(encoding="utf-8"))
    text = held_text.held_verdict(result, out)
    v = acceptance.held_verdicts(result["held"], result["profiles"]["delta"])
    for f in v:
        assert held_text.names.IDENTIFIED_TEX[f] in text, f
    if out["at_undeclared_bound"]:
        assert "no source declares a physical limit" in text
    fake = {**out, "at_undeclared_bound": []}
    if out["fields"]:
        assert "do not justify it" in held_text.held_verdict(result, fake)


def test_the_bounds_note_names_declared_and_undeclared_ends():
    res = {"profiles": {"continuous": {
        "carbody_roll_inertia": {"at_bound": "max", "physical_limit": "max", "at_undeclared_bound": False},
        "b_yd": {"at_bound": "min", "physical_limit": "", "at_undeclared_bound": True},
        "creep_factor": {"at_bound": "", "physical_limit": "", "at_undeclared_bound": False}}}}
    text = held_text.bounds_note(res)
    assert "the carbody roll inertia at its declared upper limit" in text
    assert "undeclared end of a range ($b_{yd}$)" in text
    assert "Kalker" not in text
