"""The manuscript's model description is the default model's own (Tables A.1-A.2,
robusthunt.paper.tables): its rule with every clause, its files, its inertias as used.

Expected values are read here from the model's TOML files with tomllib, not from the code
under test.
"""
import re
import tomllib

import robusthunt as rh
from robusthunt import paths
from robusthunt.paper import tables

FOLDER = paths.MODELS_DIR / paths.DEFAULT_MODEL


def plain(tex: str) -> str:
    return re.sub(r"\\allowbreak\s*", "", tex).replace(r"\_", "_")


def test_table_a2_states_the_default_models_rule_and_files():
    rule = tomllib.loads((FOLDER / "hunting_rule.toml").read_text(encoding="utf-8"))["rule"]
    tex = plain(tables.model_assumptions_tex(rh.load()))
    row = next(line for line in tex.splitlines() if line.startswith("hunting-mode rule"))
    assert f"{rule['min_wheelset_share']:.3g}" in row and f"{rule['max_frame_relative']:.3g}" in row
    assert "relative to rigid bogies" in row                                # the frame clause
    assert f"robusthunt/data/models/{paths.DEFAULT_MODEL}/hunting_rule.toml" in row
    assert not re.search(r"(?<![\w/])data/(?:physical/)?hunting_rule\.toml", tex)   # no old path
    for name in ("vehicle.toml", "index_settings.toml"):
        assert f"robusthunt/data/models/{paths.DEFAULT_MODEL}/{name}" in tex


def test_table_a2_states_the_inertias_as_the_model_uses_them():
    """The default model identifies the carbody roll inertia: Table A.2 must not say "as printed" for it."""
    printed = tomllib.loads((FOLDER / "vehicle.toml").read_text(encoding="utf-8"))["paper"]
    identified = tomllib.loads((FOLDER / paths.IDENTIFIED_FILE).read_text(encoding="utf-8"))["identified"]
    tex = tables.model_assumptions_tex(rh.load())
    row = next(line for line in tex.splitlines() if line.startswith("carbody inertias"))
    assert "used as printed" not in tex
    assert tables.fmt_sci(printed["I_cx"]["value"]) in row and tables.fmt_sci(printed["I_cz"]["value"]) in row
    roll = identified["carbody_roll_inertia"]["value"]
    mant, exp = f"{roll:.2e}".split("e")
    assert rf"Used: roll ${mant}\times10^{{{int(exp)}}}$ (identified" in row


def test_a_printed_reading_says_so():
    setup = rh.load()
    as_printed = setup.vehicle.replace(carbody_roll_inertia=None, carbody_yaw_inertia=None,
                                       carbody_inertias_exchanged=0)
    text = tables.carbody_inertias_text(setup.replace(vehicle=as_printed))
    assert text.count("(as printed)") == 2 and "identified" not in text
    exchanged = tables.carbody_inertias_text(setup.replace(vehicle=as_printed.replace(carbody_inertias_exchanged=1)))
    assert exchanged.count("exchanged") == 2


def test_a_rule_without_a_frame_clause_has_none():
    rule = rh.load().rule
    assert "bogie-frame" not in tables.hunting_rule_text(rule.__class__(rule.f_min_hz, rule.f_max_hz,
                                                                          rule.min_wheelset_share, 1.0))
