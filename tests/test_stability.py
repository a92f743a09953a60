"""Hunting ζ, the hunting-mode rule, critical speeds and loci."""
import math

import numpy as np
import pytest

import robusthunt
from robusthunt.model import modes, stability, statespace, units

# --- single wheelset: closed-form Routh–Hurwitz critical speed -------------------------
#
# m ÿ + (2 f/v) ẏ + k_y y − 2 f ψ = 0
# I ψ̈ + (2 f l0²/v) ψ̇ + k_ψ ψ + (2 f l0 λ / r0) y = 0
#
# With V = 1/v, c1 = 2f, c2 = 2f l0², e = 2 f l0 λ / r0 the characteristic polynomial is
# a4 s⁴ + a3 s³ + a2 s² + a1 s + a0 with
#   a4 = m I, a3 = V p, a2 = A + V² c1 c2, a1 = V q, a0 = k_y k_ψ + c1 e,
#   p = m c2 + I c1, q = c1 k_ψ + c2 k_y, A = m k_ψ + I k_y.
# Hurwitz (all a > 0): stable iff a3 a2 a1 > a1² a4 + a3² a0, i.e.
#   V² > (q² m I + p² a0 − p q A) / (p q c1 c2)  =: V*²
# so v_crit = 1 / V* when the numerator is positive, and no critical speed otherwise.


def routh_hurwitz_speed(m, I, ky, kpsi, f, l0, r0, lam):
    c1, c2, e = 2 * f, 2 * f * l0 ** 2, 2 * f * l0 * lam / r0
    p, q, A = m * c2 + I * c1, c1 * kpsi + c2 * ky, m * kpsi + I * ky
    a0 = ky * kpsi + c1 * e
    num = q ** 2 * m * I + p ** 2 * a0 - p * q * A
    return math.inf if num <= 0 else 1.0 / math.sqrt(num / (p * q * c1 * c2))


WHEELSET = dict(mass=1639.0, yaw_inertia=822.0, creep_coefficient=1e7, half_gauge=0.7465, rolling_radius=0.46)


@pytest.mark.parametrize("ky, kpsi, lam", [
    (1.0e6, 1.0e6, 0.15),
    (2.0e6, 5.0e6, 0.05),
    (0.5e6, 2.0e7, 0.30),
    (5.0e6, 1.0e5, 0.20),
])
def test_wheelset_critical_speed_matches_routh_hurwitz(ky, kpsi, lam):
    expected = routh_hurwitz_speed(WHEELSET["mass"], WHEELSET["yaw_inertia"], ky, kpsi, 1e7, 0.7465, 0.46, lam)
    assert math.isfinite(expected) and 1 < expected < 2000   # a soft case with a critical speed
    got = robusthunt.wheelset_critical_speed(lateral_stiffness=ky, yaw_stiffness=kpsi, conicity=lam, **WHEELSET)
    assert got == pytest.approx(expected, rel=1e-3)


def test_stiff_wheelset_stable_at_every_speed():
    ky, kpsi, lam = 1.0e5, 5.0e8, 0.2
    assert routh_hurwitz_speed(1639.0, 822.0, ky, kpsi, 1e7, 0.7465, 0.46, lam) == math.inf
    got = robusthunt.wheelset_critical_speed(lateral_stiffness=ky, yaw_stiffness=kpsi, conicity=lam, **WHEELSET)
    assert got == math.inf


# --- the hunting-mode rule -------------------------------------------------------------

def test_rule_picks_a_wheelset_bogie_mode_not_a_less_damped_non_hunting_one(vehicle, rule, table3_designs):
    parts = statespace.system_parts(vehicle)
    A = statespace.state_matrix_for(parts, units.design_to_si(table3_designs[0]), 350 / 3.6, 0.17)
    m = modes.modes(A, parts.model, rule)
    h = m.hunting   # modes are sorted least damped first
    assert h > 0, "the least damped mode is not the hunting mode"
    before = np.arange(h)
    fails = ((m.freq_hz[before] < rule.f_min_hz) | (m.freq_hz[before] > rule.f_max_hz)
             | (m.shares[before, 0] < rule.min_wheelset_share) | (m.shares[before, 1] > rule.max_frame_share)
             | (m.frame_relative[before] > rule.max_frame_relative))
    assert fails.all()                                             # every less damped mode fails the rule
    # among them the wheelsets' own modes far above the band and the frames' modes on their primary suspension
    assert (m.freq_hz[before] > rule.f_max_hz).any() and (m.frame_relative[before] > rule.max_frame_relative).any()
    assert rule.f_min_hz <= m.freq_hz[h] <= rule.f_max_hz
    assert m.shares[h, 0] + m.shares[h, 1] > 0.5                   # wheelsets + frames move
    assert m.shares[h, 1] <= rule.max_frame_share                  # and it is not a frame mode
    assert m.frame_relative[h] <= rule.max_frame_relative
    # lightly damped frame modes above the band are not hunting
    frame_modes = (m.freq_hz > 14) & (m.shares[:, 1] > 0.5)
    assert frame_modes.any() and not frame_modes[h]


def test_rule_validation(tmp_path):
    with pytest.raises(modes.HuntingRuleError, match="below f_max_hz"):
        modes.HuntingRule(5.0, 1.0, 0.1)
    p = tmp_path / "rule.toml"
    p.write_text("[rule]\nf_min_hz = 0.5\nf_max_hz = 12.0\n")
    with pytest.raises(modes.HuntingRuleError, match=r"rule\.min_wheelset_share.*missing"):
        modes.load_hunting_rule(p)


def test_no_mode_in_band_gives_nan(vehicle, table3_designs):
    impossible = modes.HuntingRule(f_min_hz=100.0, f_max_hz=101.0, min_wheelset_share=0.5)
    z = robusthunt.hunting_zeta(table3_designs[0], 350, 0.17, setup=robusthunt.models.load().replace(rule=impossible))
    assert math.isnan(z)


# --- critical speed and loci -----------------------------------------------------------

def test_critical_speed_is_the_zero_of_zeta(table3_designs):
    d = table3_designs[3]
    v = robusthunt.critical_speed(d, 0.30)
    assert 100 < v < 800
    assert robusthunt.hunting_zeta(d, v - 1.0, 0.30) < 0 <= robusthunt.hunting_zeta(d, v + 1.0, 0.30)
    for below in np.arange(20, v - 1.0, 10):
        assert not robusthunt.hunting_zeta(d, below, 0.30) >= 0


def test_any_mode_critical_speed_not_above_hunting(table3_designs):
    hunt = robusthunt.critical_speed(table3_designs, 0.30)
    anym = robusthunt.critical_speed(table3_designs, 0.30, mode="any")
    assert np.all(anym <= hunt + 0.05)


def test_critical_speed_rejects_bad_range(table3_designs):
    with pytest.raises(ValueError, match="v_min_kmh < v_max_kmh"):
        robusthunt.critical_speed(table3_designs[0], 0.17, v_min_kmh=500, v_max_kmh=100)


def test_root_locus_tracks_modes_continuously(table3_designs):
    speeds = np.linspace(20, 800, 40)
    df = stability.root_locus_speed(table3_designs[4], 0.17, speeds)
    assert set(df.speed_kmh.unique()) == set(speeds)
    # each tracked mode moves by small steps compared with the spread of the roots
    jumps = []
    for _, g in df.groupby("mode"):
        if len(g) < 2:
            continue
        s = g.sort_values("speed_kmh")
        jumps.append(np.abs(np.diff(s.real + 1j * s.imag)).max())
    assert np.median(jumps) < 0.2 * np.abs(df.real + 1j * df.imag).max()
    hunt = df[df.hunting]
    z_direct = robusthunt.hunting_zeta(table3_designs[4], speeds[10], 0.17)
    assert hunt[hunt.speed_kmh == speeds[10]].zeta.iloc[0] == pytest.approx(z_direct, abs=1e-9)


def test_zeta_map_matches_pointwise(table3_designs):
    speeds, lams = np.array([200.0, 350.0]), np.array([0.05, 0.17, 0.3])
    zmap = stability.zeta_map(table3_designs[1], speeds, lams)
    for i, v in enumerate(speeds):
        for j, lam in enumerate(lams):
            assert zmap[i, j] == pytest.approx(robusthunt.hunting_zeta(table3_designs[1], v, lam), abs=1e-12)


def test_bad_designs_rejected():
    with pytest.raises(ValueError, match="kpy"):
        robusthunt.hunting_zeta([88.4, -1, 4009, 43.6, 6.67, 15.4], 350, 0.17)
    with pytest.raises(ValueError, match="6"):
        robusthunt.hunting_zeta([1, 2, 3], 350, 0.17)
