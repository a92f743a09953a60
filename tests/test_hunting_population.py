"""The hunting-mode rule on a population (data/population.toml), not only on s1–s6.

`make test` checks the population's first 300 designs; the whole 2,000-design population (the
criterion as data/population.toml states it, 60,000 evaluations) is the ``slow`` tier."""
import dataclasses

import numpy as np
import pytest

from robusthunt.analysis import models
from robusthunt.model import modes, stability, statespace, units
from robusthunt.search import population


@pytest.fixture(scope="module")
def physical():
    return models.load("physical")


#: designs of the fast tier's check (the population's first ones)
SMALL = 300


@pytest.fixture(scope="module")
def small_population():
    pop = population.load_population()
    return dataclasses.replace(pop, designs=pop.designs[:SMALL])


@pytest.fixture(scope="module")
def small_report(physical, small_population):
    return population.check(small_population, setup=physical)


@pytest.fixture(scope="module")
def report(physical):
    return population.check(setup=physical)


def test_population_file_lists_designs_and_criteria():
    pop = population.load_population()
    assert pop.designs.shape == (2000, 6)
    # the designs file is the seeded uniform sample it says it is (independent redraw)
    lo = np.array([10, 3, 300, 10, 5, 5], float)
    hi = np.array([100, 15, 5000, 50, 25, 25], float)
    redraw = lo + np.random.default_rng(pop.seed).uniform(size=(2000, 6)) * (hi - lo)
    np.testing.assert_allclose(pop.designs, redraw, rtol=1e-9)


def _no_frame_mode(report, n_designs):
    assert report["n_designs"] == n_designs
    assert report["n_evaluations"] == n_designs * (3 + 26 + 1)
    assert report["frame_picks"] == 0
    assert report["max_frame_share"] < report["criteria"]["frame_mode_share"]


def _not_by_a_hair(report):
    # each finite criterion of the physical rule moved both ways: the wheelset share, the band's top and
    # the frames' relative energy (no lower end to move, no frame-share cap)
    assert sorted(report["changed"]) == sorted(f"{f} x{k:g}" for f in ("min_wheelset_share", "f_max_hz",
                                                                        "max_frame_relative") for k in (0.9, 1.1))
    for name, frac in report["changed"].items():
        assert frac <= report["criteria"]["max_changed"], name
    assert report["passes"]


def test_no_frame_mode_reported_as_hunting_on_300_designs(small_report):
    """The first 300 designs at every index condition: no frame mode (frame share >= 0.9)."""
    _no_frame_mode(small_report, SMALL)


def test_pick_not_decided_by_a_hair_on_300_designs(small_report):
    """Each threshold moved 10 % either way changes at most 2 % of the first 300 designs' picks."""
    _not_by_a_hair(small_report)


@pytest.mark.slow
def test_no_frame_mode_reported_as_hunting(report):
    """Over 2,000 random designs at every index condition: no frame mode (frame share >= 0.9)."""
    _no_frame_mode(report, 2000)


@pytest.mark.slow
def test_pick_not_decided_by_a_hair(report):
    """Each threshold moved 10 % either way changes at most 2 % of the picks."""
    _not_by_a_hair(report)


def test_share_rule_alone_fails_the_frame_criterion(physical, small_population):
    """The check can fail: without the frame criterion (the first identification's rule,
    share 0.02) frame modes are reported as hunting for the same designs."""
    old = dataclasses.replace(physical.rule, max_frame_share=1.0, max_frame_relative=float("inf"))
    rep = population.check(small_population, setup=physical.replace(rule=old))
    assert rep["frame_picks"] > 0 and not rep["passes"]


def test_kernel_pick_equals_reference_eigenvectors(physical):
    """ζ of the kernel pick = the scipy eigenvector path (modes.modes + select_hunting), and the
    shares of the picked mode are its eigenvector's kinetic-energy shares."""
    pop = population.load_population()
    d = pop.designs[:40]
    parts = statespace.system_parts(physical.vehicle)
    for kmh, lam in ((200, 0.05), (350, 0.12), (350, 0.30)):
        ref = stability.hunting_zeta_reference(d, kmh, lam, setup=physical)
        got = stability.hunting_zeta(d, kmh, lam, setup=physical)
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-10)
    df = population.picks(d[:5], 0, setup=physical)
    row = df[df["index"] == "zeta_norm"].iloc[0]
    A = statespace.state_matrix_for(parts, units.design_to_si(d[0]), units.kmh_to_ms(row.speed_kmh), row.conicity)
    m = modes.modes(A, parts.model, physical.rule)
    assert m.zeta[m.hunting] == pytest.approx(row.zeta, abs=1e-10)
    assert m.shares[m.hunting, 0] == pytest.approx(row.wheelset_share, abs=1e-7)
    assert m.shares[m.hunting, 1] == pytest.approx(row.frame_share, abs=1e-7)


def test_rule_file_without_frame_criterion_means_none(tmp_path):
    p = tmp_path / "rule.toml"
    p.write_text("[rule]\nf_min_hz = 0.5\nf_max_hz = 12.0\nmin_wheelset_share = 0.05\n")
    assert modes.load_hunting_rule(p).max_frame_share == 1.0
    p.write_text("[rule]\nf_min_hz = 0.5\nf_max_hz = 12.0\nmin_wheelset_share = 0.05\nmax_frame_share = 1.5\n")
    with pytest.raises(modes.HuntingRuleError, match="max_frame_share"):
        modes.load_hunting_rule(p)


def test_designs_command_rewrites_the_shipped_file_byte_for_byte(tmp_path):
    """``python -m robusthunt.cli.population designs`` takes its size and seed from the spec."""
    spec = tmp_path / "population.toml"
    spec.write_text(population.SPEC.read_text(encoding="utf-8"), encoding="utf-8")
    out = population.write_designs(spec=spec)
    assert out == tmp_path / "population_designs.csv"
    assert out.read_bytes() == (population.SPEC.parent / "population_designs.csv").read_bytes()
    bad = tmp_path / "bad.toml"
    bad.write_text("[population]\ndesigns = 'x.csv'\n", encoding="utf-8")
    with pytest.raises(population.PopulationError, match=r"bad.toml: field 'population.n_designs'"):
        population.write_designs(spec=bad)
