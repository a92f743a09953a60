"""The readings of the open conventions: the tracked-branch continuation on a case with a known
answer, the report's key, the readings file's errors, the manuscript table from a small fake
report, and the shipped report is current."""
import dataclasses
import json

import numpy as np
import pytest

from robusthunt.analysis import models, tracking
from robusthunt.analysis.indices import evaluator
from robusthunt.analysis.table3 import load_published
from robusthunt.datafiles import DataFileError
from robusthunt.forensics import readings as rd
from robusthunt.forensics import readings_report as rr
from robusthunt.paper import readings_tables as rt


@pytest.fixture(scope="module")
def setup():
    return models.load("physical")


@pytest.fixture(scope="module")
def spec(setup):
    return rd.load_readings(setup=setup)


# ------------------------------------------------------------------ the continuation, synthetic

def _crossing_case(seed=0):
    """Two modes of fixed, M-orthogonal shapes whose ζ cross between steps 2 and 3, with a conjugate
    (non-oscillatory in the sense of Im s <= 0) partner each, the eigenpairs shuffled and each
    eigenvector scaled by a random complex number at every step.  Mode A starts least damped."""
    rng = np.random.default_rng(seed)
    mass = np.array([2.0, 5.0])
    shape_a, shape_b = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    omega_a, omega_b = 20.0, 21.0
    zeta_a = np.array([-0.05, -0.08, -0.11, -0.14, -0.17])     # A: more damped step by step
    zeta_b = np.array([-0.16, -0.14, -0.12, -0.10, -0.08])     # B: less damped; the two cross
    # s = |s| (ζ + i sqrt(1 - ζ²)), with Im s = ω
    s_a = omega_a / np.sqrt(1 - zeta_a ** 2) * (zeta_a + 1j * np.sqrt(1 - zeta_a ** 2))
    s_b = omega_b / np.sqrt(1 - zeta_b ** 2) * (zeta_b + 1j * np.sqrt(1 - zeta_b ** 2))
    steps = []
    for k in range(len(zeta_a)):
        s = np.array([s_a[k], s_b[k], np.conj(s_a[k]), np.conj(s_b[k])])
        phi = np.stack([shape_a, shape_b, shape_a, shape_b], axis=1).astype(complex)
        phi = phi * (rng.uniform(0.5, 2, 4) * np.exp(2j * np.pi * rng.uniform(size=4)))[None, :]
        order = rng.permutation(4)
        steps.append((s[order][None, :], phi[:, order][None, :, :]))
    return mass, shape_a, s_a, zeta_a, zeta_b, steps


def test_the_envelope_switches_branch_and_the_tracked_one_does_not():
    mass, shape_a, s_a, zeta_a, zeta_b, steps = _crossing_case()
    envelope = np.maximum(zeta_a, zeta_b)
    assert np.argmax([zeta_a[0], zeta_b[0]]) != np.argmax([zeta_a[-1], zeta_b[-1]])   # the envelope switches
    s, index, mac = tracking.continue_branch(np.array([s_a[0]]), shape_a[None, :].astype(complex), steps[1:],
                                             mass, eigenvalue_weight=1.0)
    np.testing.assert_allclose(np.real(s[0]) / np.abs(s[0]), zeta_a[1:], atol=1e-12)
    np.testing.assert_allclose(mac[0], 1.0, atol=1e-12)
    assert np.all(index[0] >= 0)
    # the two spreads differ: std of A's ζ against std of the envelope (ddof 1)
    assert abs(np.std(zeta_a, ddof=1) - np.std(envelope, ddof=1)) > 0.01


def test_the_shape_decides_where_the_eigenvalues_come_close():
    """One step where mode B's eigenvalue is nearer the branch's (0.1 %) than mode A's (5 %): the
    nearest eigenvalue alone would jump to B; the MAC keeps A (cost 0.05 against 1.001)."""
    mass = np.array([1.0, 1.0])
    s_prev = np.array([-2.0 + 20.0j])
    phi_prev = np.array([[1.0, 0.0]], complex)
    s_next = np.array([[s_prev[0] * 1.05, s_prev[0] * 1.001]])
    phi_next = np.array([[[1.0, 0.0], [0.0, 1.0]]], complex)        # columns: A's shape, B's shape
    s, index, _ = tracking.continue_branch(s_prev, phi_prev, [(s_next, phi_next)], mass, 1.0)
    assert index[0, 0] == 0 and s[0, 0] == s_next[0, 0]
    # without the shape (two equal shapes) the nearer eigenvalue wins
    same = np.array([[[1.0, 1.0], [0.0, 0.0]]], complex)
    _, index, _ = tracking.continue_branch(s_prev, phi_prev, [(s_next, same)], mass, 1.0)
    assert index[0, 0] == 1


def test_a_branch_without_a_start_or_an_oscillatory_mode_is_nan():
    mass = np.array([1.0])
    steps = [(np.array([[-3.0 + 0j, -1.0 + 0j]]), np.ones((1, 1, 2), complex))]      # real roots only
    s, index, mac = tracking.continue_branch(np.array([-1 + 5j]), np.ones((1, 1), complex), steps, mass, 1.0)
    assert np.isnan(s[0, 0]) and index[0, 0] == -1 and np.isnan(mac[0, 0])
    s, index, _ = tracking.continue_branch(np.array([np.nan + 0j]), np.ones((1, 1), complex),
                                           [(np.array([[-1 + 5j]]), np.ones((1, 1, 1), complex))], mass, 1.0)
    assert np.isnan(s[0, 0]) and index[0, 0] == -1


def test_mass_mac_is_scale_and_phase_free_and_mass_weighted():
    mass = np.array([1.0, 4.0])
    a = np.array([[1.0, 1.0]], complex)
    b = (3 - 2j) * np.array([[[1.0], [1.0]]], complex)
    assert tracking.mass_mac(a, b, mass)[0, 0] == pytest.approx(1.0)
    # [1, 1] against [1, 0] with M = diag(1, 4): |1|^2 / ((1 + 4) * 1) = 0.2
    c = np.array([[[1.0], [0.0]]], complex)
    assert tracking.mass_mac(a, c, mass)[0, 0] == pytest.approx(0.2)


# ------------------------------------------------------------------ the continuation on the model

def test_the_tracked_start_is_zeta_norms_pick_on_three_designs(setup):
    """The branch starts at ζ_norm's mode: its ζ at 0.17 is the kernels' ζ_norm (another solver), and
    every tracked ζ is a ζ of an eigenvalue of that conicity's A."""
    designs = rd.sample_designs(3)
    ev = evaluator(setup)
    grid = setup.settings.conicities()
    lam0 = setup.thresholds["zeta_norm"].conicity
    z, mac = tracking.tracked_zeta(ev.parts, setup.rule, designs, setup.thresholds["std_lambda"].speed_kmh, grid,
                                   lam0, 1.0, ev.basis)
    k0 = int(np.argmin(np.abs(grid - lam0)))
    np.testing.assert_allclose(z[:, k0], ev.zeta_norm(designs), atol=1e-9)
    assert z.shape == (3, len(grid)) and np.all(np.isfinite(z)) and np.all((mac > 0) & (mac <= 1 + 1e-12))
    # the last conicity's tracked ζ is one of that A's eigenvalue ζ
    from robusthunt.model import statespace, units
    theta = statespace.design_coefficients(units.design_to_si(designs))
    w = np.linalg.eigvals(np.einsum("dj,jab->dab", theta, ev.basis(350.0, grid[-1])))
    zw = np.real(w) / np.abs(w)
    assert all(np.min(np.abs(zw[j] - z[j, -1])) < 1e-12 for j in range(3))


# ------------------------------------------------------------------ the readings file and the key

def _write(tmp_path, text):
    p = tmp_path / "readings.toml"
    p.write_text(text, encoding="utf-8")
    return p


@pytest.mark.parametrize(("old", "new", "field"), [
    ("min_wheelset_share = 0.10 }", "min_wheelset_share = 1.5 }", "reading[5].rule"),
    ("min_wheelset_share = 0.10 }", "min_wheel_share = 0.1 }", "reading[5].rule.min_wheel_share"),
    ('std_lambda = "tracked"', 'std_lambda = "followed"', "reading[1].std_lambda"),
    ("n_designs = 2000", "n_designs = -5", "sample.n_designs"),
    ("eigenvalue_weight = 1.0", "eigenvalue_weight = \"one\"", "tracking.eigenvalue_weight"),
    ('name = "share_0.05"', 'name = "share_0.02"', "reading[4].name"),
])
def test_a_bad_readings_file_names_the_file_and_field_in_one_line(tmp_path, setup, old, new, field):
    text = rd.SPEC.read_text(encoding="utf-8")
    assert old in text
    p = _write(tmp_path, text.replace(old, new))
    with pytest.raises(DataFileError) as err:
        rd.load_readings(p, setup)
    msg = str(err.value)
    assert "\n" not in msg and str(p) in msg and f"field '{field}'" in msg


def test_the_command_reports_a_bad_readings_file_in_one_line(tmp_path, capsys):
    from robusthunt.cli import readings as cli
    text = rd.SPEC.read_text(encoding="utf-8").replace('perturbation = "normal"', 'perturbation = "gaussian"')
    p = _write(tmp_path, text)
    assert cli.main(["--readings", str(p), "--designs", "2", "--out", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(p) in err[0] and "field 'reading[9].perturbation'" in err[0]
    assert not (tmp_path / "r.json").exists()


def test_a_missing_table_names_its_field(tmp_path, setup):
    text = rd.SPEC.read_text(encoding="utf-8").replace("[tracking]", "[trackin]")
    with pytest.raises(DataFileError, match=r"field 'tracking\.eigenvalue_weight': missing"):
        rd.load_readings(_write(tmp_path, text), setup)


def test_the_key_changes_with_a_reading_value_and_not_with_a_comment(tmp_path, setup, spec):
    designs = rd.sample_designs(4)
    published = load_published()
    key = rr.report_key(setup, spec, designs, published)
    moved = list(spec.readings)
    k = next(i for i, r in enumerate(moved) if dict(r.rule).get("min_wheelset_share") == 0.05)
    moved[k] = dataclasses.replace(moved[k], rule=(("min_wheelset_share", 0.06),))
    assert rr.report_key(setup, dataclasses.replace(spec, readings=tuple(moved)), designs, published) != key
    assert rr.report_key(setup, dataclasses.replace(spec, eigenvalue_weight=2.0), designs, published) != key
    assert rr.report_key(setup, spec, rd.sample_designs(5), published) != key
    assert rr.report_key(setup.replace(rule=dataclasses.replace(setup.rule, f_max_hz=11.0)), spec, designs,
                         published) != key
    assert rr.report_key(setup, spec, designs, published, solver="lapack") != key
    # a comment edited in the file keeps the key (values, not bytes)
    text = rd.SPEC.read_text(encoding="utf-8").replace("# The common design sample", "# The common sample")
    again = rd.load_readings(_write(tmp_path, text), setup)
    assert rr.report_key(setup, again, designs, published) == key


def test_the_readings_keep_one_convention_each(spec, setup):
    names = [r.name for r in spec.readings]
    assert names[0] == rt.DEFAULT and rt.TRACKED in names
    d = spec.readings[0].apply(setup)
    assert d == setup                                        # the default reading changes nothing
    # the readings of the wheelset threshold alone (the retired rule of 2026-12-20 moves several values at once)
    alone = [dict(r.rule) for r in spec.readings if set(dict(r.rule)) == {"min_wheelset_share"}]
    assert sorted(r["min_wheelset_share"] for r in alone) == [0.0, 0.02, 0.05, 0.10]


def test_normal_factors_have_the_uniforms_mean_and_variance(setup):
    f = rd.normal_factors(setup.settings.replace(n_par=200_000))
    r = setup.settings.relative_range
    assert abs(f.mean() - 1.0) < 1e-3 and abs(f.var() - r ** 2 / 3) < 1e-4
    u = setup.settings.replace(n_par=200_000).factors()
    assert abs(u.var() - f.var()) < 2e-4


# ------------------------------------------------------------------ the manuscript table

def _fake_report():
    row = {"label": "tracked branch for std(zeta_lambda)", "mae_zeta_low": 0.0123, "mae_zeta_norm": 0.0456,
           "mae_std_par": 0.0071, "mae_std_lambda": 0.0219, "sets_passing": 3, "passed": 1234, "first": 17,
           "second": 29, "third": 8, "verdicts_changed": 55}
    default = {**row, "label": "the model as it is", "mae_std_lambda": 0.0105, "sets_passing": 4, "passed": 1300,
               "third": 11, "verdicts_changed": 0}
    return {"model": "physical", "n_designs": 2000, "key": "0" * 16,
            "rows": [{"reading": "default", **default}, {"reading": "tracked", **row}],
            "sets": {"default": {f"s{i}": {} for i in range(1, 7)}}}


def test_the_table_from_a_small_fake_report():
    tex = rt.table_tex(_fake_report())
    assert r"\label{tab:readings}" in tex and "does not choose" in tex
    assert r"tracked branch for $\slam$ & 0.012 & 0.046 & 0.007 & 0.022 & 3 & 1\,234 & 17 & 29 & 8 \\" in tex
    assert r"the model as it is & 0.012 & 0.046 & 0.007 & 0.011 & 4 & 1\,300 & 17 & 29 & 11 \\" in tex
    assert r"2\,000 designs" in tex and "6 typical sets" in tex
    m = rt.macros(_fake_report())
    assert m["readDesigns"] == r"2\,000" and m["readTrackedMaeStdLambda"] == "0.022"
    assert m["readDefaultMaeStdLambda"] == "0.011" and m["readThirdMin"] == "8" and m["readThirdMax"] == "11"
    assert m["readSetsPassingMin"] == "3" and m["readPassedMax"] == r"1\,300"
    assert m["readTrackedVerdictsChanged"] == "55"


# ------------------------------------------------------------------ end to end and the shipped report

def test_the_default_reading_is_the_models_search_and_table3(setup, spec):
    """The default row equals the plain search's counts and the plain Table 3 comparison."""
    from robusthunt.analysis import table3
    from robusthunt.search import discrete, doe
    from robusthunt.search.searchsetup import make_setup
    designs = rd.sample_designs(30)
    small = dataclasses.replace(spec, readings=spec.readings[:2])
    table, _ = rd.readings_table(setup, small, designs)
    search = make_setup(n_sets=30, setup=setup)
    counts = discrete.condition_results(doe.filter_designs(search.designs(), search))["count"].tolist()
    assert table.loc["default", ["first", "second", "third"]].tolist() == counts
    _, mae = table3.comparison(setup)
    np.testing.assert_allclose(table.loc["default", [f"mae_{i}" for i in mae.index]].to_numpy(float),
                               mae.to_numpy(float), atol=1e-12)


def test_the_shipped_report_is_current(setup, spec):
    report = json.loads(rr.REPORT.read_text(encoding="utf-8"))
    designs = rd.sample_designs(spec.n_designs)
    assert report["key"] == rr.report_key(setup, spec, designs, load_published()), (
        "the readings report is stale: python -m robusthunt.cli.readings")
    assert report["n_designs"] == spec.n_designs
    assert [r["reading"] for r in report["rows"]] == [r.name for r in spec.readings]
