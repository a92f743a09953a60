"""The default model's hunting rule is derived (robusthunt.forensics.rule_derivation), and the rule file holds it."""
import dataclasses

import numpy as np
import pandas as pd
import pytest

import robusthunt as rh
from robusthunt import paths
from robusthunt.forensics import rule_derivation as rd
from robusthunt.model.modes import load_hunting_rule

RULE_FILE = paths.PHYSICAL / "hunting_rule.toml"


def _synthetic(seed=0):
    """Modes in three groups: bogie-like (frame_relative ~0.02, e_w ~0.3), frame modes (~0.95), carbody-only
    (e_w ~1e-4); plus, above the band, frame-like modes at 0.5 that must not enter the frame step."""
    rng = np.random.default_rng(seed)
    n = 4000
    frel = np.concatenate([rng.normal(0.02, 0.01, n), rng.normal(0.95, 0.03, n // 2), rng.normal(0.01, 0.005, n),
                           rng.normal(0.5, 0.02, 3 * n)])
    e_w = np.concatenate([10 ** rng.normal(-0.5, 0.15, n), 10 ** rng.normal(-0.7, 0.2, n // 2),
                          10 ** rng.normal(-4.0, 0.3, n), 10 ** rng.normal(-0.3, 0.1, 3 * n)])
    f = np.concatenate([rng.uniform(1, 9, n + n // 2 + n), rng.uniform(20, 40, 3 * n)])
    return pd.DataFrame({"freq_hz": f, "frame_relative": frel, "e_w": e_w})


def test_derive_finds_the_gaps_in_the_band_only():
    spec = rd.load_spec()
    rule, record = rd.derive(_synthetic(), 12.0, spec)
    assert 0.1 < rule.max_frame_relative < 0.85                 # between 0.02 and 0.95
    assert 10 ** -3.0 < rule.min_wheelset_share < 10 ** -1.3    # between 1e-4 and 10**-0.5
    assert rule.f_min_hz == 0.0 and rule.f_max_hz == 12.0 and rule.max_frame_share == 1.0
    assert record["max_frame_relative"]["n_modes"] == 4000 + 2000 + 4000   # the out-of-band modes left out
    # the out-of-band group at 0.5 would split the sample elsewhere if it were counted
    wide, _ = rd.derive(_synthetic(), 50.0, spec)
    assert abs(wide.max_frame_relative - rule.max_frame_relative) > 0.05


def test_derive_refuses_a_sample_without_a_gap():
    rng = np.random.default_rng(1)
    t = pd.DataFrame({"freq_hz": rng.uniform(1, 9, 3000), "frame_relative": rng.uniform(0, 1, 3000),
                      "e_w": rng.uniform(0.1, 0.5, 3000)})
    with pytest.raises(rd.RuleDerivationError, match="frame_relative: no clear gap"):
        rd.derive(t, 12.0, rd.load_spec())


def test_band_top_is_klingels_frequency_by_hand():
    m = rh.load("physical")
    v = m.vehicle
    by_hand = (350 / 3.6) * np.sqrt(0.30 / (v.r_0 * v.l0)) / (2 * np.pi)
    assert rd.band_top_hz([(200.0, 0.05), (350.0, 0.30), (350.0, 0.17)], setup=m) == pytest.approx(by_hand, rel=1e-12)


def test_the_rule_file_holds_the_generated_derivation_of_the_current_inputs():
    """The physical rule file = the generated derivation rounded; the derivation's key = its inputs' now."""
    derived = rd.load_derived()
    spec = rd.load_spec()
    model, designs, conds = rd.inputs(spec)
    assert derived["key"] == rd.derivation_key(model, designs, conds, spec)
    rule = load_hunting_rule(RULE_FILE)
    file_values = dataclasses.asdict(rule)
    for field, value in derived["rule_file"].items():
        assert file_values[field] == pytest.approx(value if value is not None else np.inf, rel=1e-12), field
    assert rh.load("physical").rule == rule


def test_the_rule_is_not_an_earlier_fit():
    """No value of the rule is the first identification's fitted wheelset share, unless derived (it is not)."""
    rule = load_hunting_rule(RULE_FILE)
    first = rh.load("identified").rule
    assert rule.min_wheelset_share != first.min_wheelset_share
    assert rd.load_derived()["rule_file"]["min_wheelset_share"] == rule.min_wheelset_share


def test_a_bad_spec_names_file_and_field(tmp_path):
    text = rd.SPEC.read_text(encoding="utf-8").replace("max_valley_ratio = 0.5", "max_valley_ratio = 1.5")
    bad = tmp_path / "rule_derivation.toml"
    bad.write_text(text, encoding="utf-8")
    with pytest.raises(rd.RuleDerivationError, match=r"rule_derivation.toml: field 'density.max_valley_ratio'"):
        rd.load_spec(bad)


@pytest.mark.slow
def test_rederived_from_the_population():
    """The whole derivation again from the prior model's modes (about a minute): the same rule file values."""
    out = rd.build()
    assert out["rule_file"] == rd.load_derived()["rule_file"]
