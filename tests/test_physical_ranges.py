"""The computed inertia ranges of the physical model's candidates (robusthunt.identification.physical_ranges)."""
import math

import pytest

import robusthunt as rh
from robusthunt import paths
from robusthunt.identification import physical_ranges as pr
from robusthunt.identification.evidence import IdentificationError, load_candidates
from robusthunt.identification.fit import from_files

CANDIDATES = paths.PHYSICAL / "model_candidates.toml"


def test_radii_of_gyration_of_simple_bodies():
    # a square 2 x 2 section: homogeneous (4 + 4)/12; thin walls: each wall at distance 1 from the
    # axis with its own length 2 (2^2/12 about its centre): 1 + 1/3 averaged over the four walls
    lo, hi = pr.roll_gyration_squared(2.0, 2.0)
    assert lo == pytest.approx(8 / 12)
    assert hi == pytest.approx(1 + 1 / 3)
    # a slender body: the yaw radius tends to L^2/12 for the thin-walled box, span^2/12 for the low end
    lo, hi = pr.yaw_gyration_squared(100.0, 1e-3, 1e-3, 60.0)
    assert lo == pytest.approx(3600 / 12, rel=1e-6)
    assert hi == pytest.approx(10000 / 12, rel=1e-6)


def test_the_candidates_ranges_are_the_computed_ones():
    """The file's min/max of both inertias are m_c times the bounds of its [carbody_dimensions] (3 digits)."""
    cands = load_candidates(CANDIDATES)
    base = from_files("base", *cands.base_files())
    want = pr.inertia_ranges(base.vehicle.m_c, base.vehicle.L_2, pr.carbody_dimensions(CANDIDATES))
    got = {c.field: (c.min, c.max) for c in cands.continuous}
    for field, (lo, hi) in want.items():
        assert got[field][0] == pytest.approx(float(f"{lo:.3g}"), rel=1e-12), field
        assert got[field][1] == pytest.approx(float(f"{hi:.3g}"), rel=1e-12), field
    # and the printed yaw inertia lies below the range: the reason the value is a candidate
    assert base.vehicle.I_cz < got["carbody_yaw_inertia"][0]


def test_every_continuous_range_has_a_source_and_declared_limits_have_theirs():
    cands = load_candidates(CANDIDATES)
    for c in cands.continuous:
        assert c.source.strip(), c.field
        if c.physical_limit:
            assert c.physical_limit_source.strip(), c.field


def test_a_bad_dimension_names_the_field(tmp_path):
    text = CANDIDATES.read_text(encoding="utf-8").replace("width = 3.265", "width = -3.265")
    bad = tmp_path / "c.toml"
    bad.write_text(text, encoding="utf-8")
    with pytest.raises(IdentificationError, match="carbody_dimensions.width"):
        pr.carbody_dimensions(bad)


def test_a_physical_limit_needs_a_source(tmp_path):
    text = CANDIDATES.read_text(encoding="utf-8")
    i = text.index("\nphysical_limit_source = ") + 1
    j = text.index("\n", i)
    bad = tmp_path / "c.toml"
    bad.write_text(text[:i] + text[j + 1:], encoding="utf-8")
    with pytest.raises(IdentificationError, match="physical_limit_source"):
        load_candidates(bad)
    assert math.isfinite(rh.load("physical").vehicle.I_c_yaw)


def test_no_adopted_value_of_the_default_model_sits_at_an_undeclared_bound():
    """Every continuous value of the stored identification: not within bound_flag_fraction of an end of its
    range, unless that end is declared a physical limit in the candidates file (recomputed here)."""
    import json

    from robusthunt.identification.identify import bound_status
    cands = load_candidates(CANDIDATES)
    res = json.loads((paths.generated("physical") / "identification.json").read_text(encoding="utf-8"))
    frac = float(cands.settings["bound_flag_fraction"])
    for c in cands.continuous:
        status = bound_status(c, res["chosen"][c.field], frac)
        assert status == {k: res["profiles"]["continuous"][c.field][k] for k in status}, c.field
        assert not status["at_undeclared_bound"], (c.field, res["chosen"][c.field], (c.min, c.max))
