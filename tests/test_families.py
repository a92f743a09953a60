"""Mode physics and families: the antimode derivation, Klingel's kinematic motion, the energy balance,
the tree on hand-built populations and on designs of the paper."""
import numpy as np
import pandas as pd
import pytest
import scipy.optimize
import scipy.stats

from robusthunt.analysis import families as fam
from robusthunt.analysis import mode_physics as mpx
from robusthunt.analysis import models
from robusthunt.model import creep, statespace, units

RNG = np.random.default_rng(12345)


# --------------------------------------------------------------------------- antimode
def test_antimode_of_two_equal_normals_lies_midway():
    x = np.concatenate([RNG.normal(0, 1, 20000), RNG.normal(6, 1, 20000)])
    a = fam.antimode(x)
    assert abs(a.value - 3.0) < 0.15
    assert abs(a.left_peak) < 0.3 and abs(a.right_peak - 6) < 0.3
    assert a.valley_ratio < 0.1


def test_antimode_of_unequal_normals_is_the_mixture_density_minimum():
    x = np.concatenate([RNG.normal(0, 1, 28000), RNG.normal(5, 1, 12000)])
    pdf = lambda t: 0.7 * scipy.stats.norm.pdf(t) + 0.3 * scipy.stats.norm.pdf(t, 5)  # noqa: E731
    truth = scipy.optimize.minimize_scalar(pdf, bounds=(1, 4), method="bounded").x
    assert abs(fam.antimode(x).value - truth) < 0.2


def test_antimode_lies_in_an_empty_gap():
    x = np.concatenate([RNG.uniform(0, 1, 5000), RNG.uniform(2, 3, 2000)])
    a = fam.antimode(x)
    assert 1.0 < a.value < 2.0
    assert a.valley_ratio < 0.05


def test_antimode_ignores_ripples_on_one_bump():
    # a big bump with a small shoulder and a well separated second bump: the gap is between the bumps
    x = np.concatenate([RNG.normal(0, 1, 20000), RNG.normal(1.5, 0.3, 1500), RNG.normal(8, 1, 5000)])
    assert 4.0 < fam.antimode(x).value < 6.5


def test_a_single_bump_has_no_clear_antimode():
    x = RNG.normal(0, 1, 20000)
    try:
        a = fam.antimode(x)
    except fam.FamiliesError:
        return
    assert a.valley_ratio > 0.5


def test_antimode_refuses_tiny_or_constant_samples():
    with pytest.raises(fam.FamiliesError, match="finite values"):
        fam.antimode([1.0, 2.0, np.nan])
    with pytest.raises(fam.FamiliesError, match="spread"):
        fam.antimode(np.ones(50))


# --------------------------------------------------------------------------- the tree on a planted population
def _planted(n=4000):
    """Modes with known families; every quantity bimodal with a known gap."""
    labels = RNG.choice(np.array(fam.FAMILIES, dtype=object), size=n, p=[0.25, 0.35, 0.2, 0.2])
    other_kind = RNG.integers(0, 2, n)  # other: still wheelsets (0) or non-kinematic (1)
    fr = np.where(labels == "frame", RNG.uniform(0.9, 1.2, n), RNG.uniform(0.0, 0.2, n))
    still = (labels == "other") & (other_kind == 0)
    e_w = np.where(still, 10 ** RNG.uniform(-5, -3.5, n), 10 ** RNG.uniform(-1.5, -0.1, n))
    fast = (labels == "other") & (other_kind == 1)
    kr = np.where(fast, 10 ** RNG.uniform(0.5, 1.2, n), 10 ** RNG.uniform(-1.2, 0.0, n))
    e_c = np.where(labels == "carbody_hunting", RNG.uniform(0.6, 1.0, n), RNG.uniform(0.0, 0.2, n))
    return pd.DataFrame({"frame_relative": fr, "e_w": e_w, "klingel_ratio": kr, "e_c": e_c}), labels


def test_derived_thresholds_fall_in_the_planted_gaps_and_recover_the_families():
    table, labels = _planted()
    th, record = fam.derive_thresholds(table)
    assert 0.2 < th.frame < 0.9
    assert 10 ** -3.5 < th.wheelsets < 10 ** -1.5
    assert 1.0 < th.kinematic < 10 ** 0.5
    assert 0.2 < th.carbody < 0.6
    assert set(record) == set(fam.STEPS)
    assert (fam.classify(table, th) == labels).all()


def test_a_quantity_without_a_gap_stops_the_derivation():
    table, _ = _planted()
    table["e_c"] = RNG.uniform(0, 1, len(table))  # no gap between carbody and bogie hunting
    with pytest.raises(fam.FamiliesError, match="step carbody"):
        fam.derive_thresholds(table)


def test_bad_families_file_names_the_field(tmp_path):
    text = fam.SPEC.read_text(encoding="utf-8").replace('name = "kinematic"', 'name = "speedy"')
    p = tmp_path / "families.toml"
    p.write_text(text, encoding="utf-8")
    with pytest.raises(fam.FamiliesError, match=r"families\.toml: field 'step\.name'"):
        fam.load_spec(p)
    p.write_text(fam.SPEC.read_text(encoding="utf-8").replace('quantity = "e_c"', 'quantity = "e_x"'),
                 encoding="utf-8")
    with pytest.raises(fam.FamiliesError, match="step.quantity"):
        fam.load_spec(p)


# --------------------------------------------------------------------------- Klingel on a free wheelset
def _free_wheelset(speed, conicity, f=1e9, m=1639.0, iz=822.0, r0=0.46, l0=0.7465):
    K, C = creep.wheelset_creep(f, f, l0, r0, speed, conicity)
    minv = np.array([1 / m, 1 / iz])
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-minv[:, None] * K, -minv[:, None] * C]])
    s, X = np.linalg.eig(A)
    k = int(np.argmax(np.imag(s)))
    return s[k], X[:2, k]


@pytest.mark.parametrize("speed,conicity", [(10.0, 0.17), (30.0, 0.05), (20.0, 0.30)])
def test_free_wheelset_runs_klingels_motion(speed, conicity):
    s, phi = _free_wheelset(speed, conicity)
    wk = mpx.klingel_frequency(speed, conicity, 0.46, 0.7465)
    # Klingel's wavelength 2 pi sqrt(r0 l0 / lambda) travelled at speed v
    wavelength = 2 * np.pi * np.sqrt(0.46 * 0.7465 / conicity)
    assert abs(np.imag(s) - 2 * np.pi * speed / wavelength) < 1e-3 * np.imag(s)
    assert abs(wk - np.imag(s)) < 1e-3 * wk
    kappa = mpx.kinematic_ratio(phi[:, None], np.array([s]), speed, [(0, 1)])[0]
    assert abs(kappa - 1) < 1e-3


def test_a_heavy_wheelset_at_speed_leaves_the_kinematic_path():
    # with modest creep coefficients and high speed, inertia matters: kappa and omega move off Klingel's values
    s, phi = _free_wheelset(100.0, 0.17, f=2e5)
    kappa = mpx.kinematic_ratio(phi[:, None], np.array([s]), 100.0, [(0, 1)])[0]
    assert abs(kappa - 1) > 0.01 or abs(np.imag(s) / mpx.klingel_frequency(100.0, 0.17, 0.46, 0.7465) - 1) > 0.01


# --------------------------------------------------------------------------- the energy balance on the car
S3 = np.array([[13.6, 4.88, 4629, 15.4, 12.3, 22.5]])
S4 = np.array([[81.1, 4.27, 405.0, 40.8, 5.88, 19.7]])


@pytest.fixture(scope="module")
def physical():
    return models.load("physical")


def test_split_suspension_is_the_state_space_stiffness_without_creep_and_series_springs(physical):
    parts = statespace.system_parts(physical.vehicle)
    si = units.design_to_si(S3)[0]
    mp = mpx.ModeParts(parts, 97.2, 0.17)
    M, K, C, G, kn, rate = statespace.second_order(parts, si, 97.2, 0.17)
    Ks, kn2, c2 = mp.suspension(si[None])
    assert np.allclose(Ks[0], K - mp.Kc - (G * kn) @ G.T, rtol=1e-12, atol=1e-6)
    assert np.allclose(mp.Cs, C - mp.Cc) and np.allclose(kn2[0], kn) and np.allclose(c2[0], kn / rate)
    assert np.allclose(Ks[0], Ks[0].T)


@pytest.mark.parametrize("kmh,lam", [(200, 0.05), (350, 0.17), (350, 0.30)])
def test_creep_and_suspension_shares_add_up_to_zeta(physical, kmh, lam):
    t = mpx.condition_modes(statespace.system_parts(physical.vehicle), np.vstack([S3, S4]), kmh, lam)
    assert len(t) > 20
    assert np.abs(t["zeta"] - t["zeta_creep"] - t["zeta_susp"]).max() < 1e-9
    assert (t["zeta_susp"] <= 1e-12).all()  # springs store, dashpots only dissipate
    shares = t[["e_w", "e_f", "e_c"]].sum(axis=1)
    assert np.allclose(shares, 1.0)
    assert np.allclose(t[list(mpx.ENERGY_COLUMNS)].sum(axis=1), 1.0)


# --------------------------------------------------------------------------- the tree on designs of the paper
@pytest.fixture(scope="module")
def shipped():
    return fam.load_thresholds()


def test_s3_at_normal_conicity_has_carbody_and_bogie_hunting_and_frame_roll(physical, shipped):
    t = mpx.condition_modes(statespace.system_parts(physical.vehicle), S3, 350, 0.17)
    t["family"] = fam.classify(t, shipped)
    roll = t[t["e_f_phi"] > 0.8]
    assert len(roll) and (roll["family"] == "frame").all()
    assert ((roll["freq_hz"] > 8.5) & (roll["freq_hz"] < 10)).all()
    carbody = t[t["family"] == "carbody_hunting"]
    bogie = t[t["family"] == "bogie_hunting"]
    assert len(carbody) and len(bogie)
    assert carbody["freq_hz"].max() < bogie["freq_hz"].min()
    # the kinematic families' wheelsets follow Klingel's path more closely than the frame modes'
    assert abs(np.log(bogie["kinematic_ratio"])).median() < abs(np.log(roll["kinematic_ratio"])).median()
    # the least damped hunting mode of s3 at 350 km/h, lambda 0.17 is a carbody-type mode of 1-2 Hz
    top = t[t["family"].isin(fam.HUNTING)].iloc[0]
    assert top["family"] == "carbody_hunting" and 1.0 < top["freq_hz"] < 2.0


def test_the_slow_carbody_modes_with_still_wheelsets_are_other(physical, shipped):
    t = mpx.condition_modes(statespace.system_parts(physical.vehicle), S4, 200, 0.05)
    fams = fam.classify(t, shipped)
    still = t["e_w"] < 1e-3
    assert still.any() and (fams[still.to_numpy()] == "other").all()
    assert (fams == "carbody_hunting").any()


def test_otsu_split_cuts_an_empty_gap_in_its_middle():
    grid = np.arange(10.0)
    weights = np.array([5, 9, 4, 0, 0, 0, 0, 3, 8, 2], float)
    assert fam.otsu_split(grid, weights) == pytest.approx(4.5)


def test_planted_gaps_hold_under_other_smoothing():
    table, labels = _planted()
    for factor in (0.5, 2.0):
        th, _ = fam.derive_thresholds(table, bandwidth_factor=factor)
        assert (fam.classify(table, th) == labels).all()
