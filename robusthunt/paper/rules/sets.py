"""The statements of Section 4 on the root loci and ζ maps (Figs. 11-13), and
:func:`rule_checks_sets`, which checks every statement of Section 4 and the conclusions.

Each rule is one registered function of
:class:`~robusthunt.paper.rules.sets_evidence.SetsEvidence` (see
:mod:`robusthunt.paper.rules.registry`); the statements on Table 3 and the conclusions
live in :mod:`robusthunt.paper.rules.sets_table`, imported first so that the registry
keeps the paper's order.
"""
from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

from ...analysis.models import Setup
from ...analysis.thresholds import Thresholds
from ...analysis.verdicts import rule_criteria
from ..latex import fmt
from . import sets_table  # noqa: F401  (registers the Table 3 and Section 5 statements first)
from .registry import NOT, PARTLY, REPRODUCED, Finding, grade, rule, set_symbol
from .sets_evidence import (
    GROUP,
    SetsEvidence,
    group,
    hunting_curve,
    hunting_slope,
)


# ------------------------------------------------------------------------ Fig. 11: speed loci
@rule("speedLoci", GROUP, "4, Fig. 11",
      r"Type 1: the bogie hunting mode below 2\,Hz becomes more stable with speed; Type 2: the "
      r"hunting modes of 1--4\,Hz become less stable with speed.",
      "slope of the hunting zeta over speed in each type's frequency band: negative (Type 1), positive (Type 2)")
def speed_loci(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 11: the speed loci of the hunting modes of Type 1 and Type 2.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    c = rule_criteria("speedLoci")

    def slopes(sets, band):
        return {s: hunting_slope(ev.speed_loci[s], "speed_kmh", band, c["min_speed_kmh"], c["min_points"])
                for s in sets if s in ev.speed_loci}

    type1, type2 = slopes(group("type1"), c["type1_band_hz"]), slopes(group("type2"), c["type2_band_hz"])
    met = (sum(math.isfinite(v[0]) and v[0] < 0 for v in type1.values())
           + sum(math.isfinite(v[0]) and v[0] > 0 for v in type2.values()))

    def slope_text(slope_of):
        return "; ".join(rf"{set_symbol(s)} {fmt(100 * v[0], 3, signed=True)} ({v[1]} speeds)"
                         for s, v in slope_of.items())

    lo2, hi2 = c["type2_band_hz"]
    return Finding(rf"slope of the hunting $\zeta$ per 100\,km/h where its frequency is below "
                   rf"{c['type1_band_hz'][1]:g}\,Hz: "
                   + slope_text(type1) + rf"; where it is within {lo2:g}--{hi2:g}\,Hz: " + slope_text(type2)
                   + r" (expected: negative, positive).", grade(met, len(type1) + len(type2)))


@rule("speedReducesDamping", GROUP, "4, Fig. 11", r"As speed increases, the damping of the hunting mode "
      r"decreases.", "hunting zeta at the highest speed above that at the low-conicity speed of Table 1, per set")
def speed_reduces_damping(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 11: the hunting mode's damping decreases as speed increases.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    start_kmh = ev.thresholds["zeta_low"].speed_kmh
    ends = {}
    for s, locus in ev.speed_loci.items():
        curve = hunting_curve(locus, "speed_kmh")
        ends[s] = ((float(np.interp(start_kmh, curve.index, curve.to_numpy())), float(curve.iloc[-1]))
                   if len(curve) else (math.nan, math.nan))
    less_damped = sum(end > start for start, end in ends.values())
    return Finding(rf"hunting $\zeta$ at {fmt(start_kmh, 0)}\,km/h $\to$ the highest speed: " + ", ".join(
        rf"{set_symbol(s)} {fmt(a, 2)} $\to$ {fmt(b, 2)}" for s, (a, b) in ends.items())
        + f" ({less_damped} of {len(ends)} less damped).", grade(less_damped, len(ends)))


@rule("criticalFrequency", GROUP, "4, Fig. 11", r"Mostly the low-frequency hunting mode (1--5\,Hz) "
      r"determines the critical speed.", "frequency of the hunting mode where it first becomes unstable, in the band")
def critical_frequency(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 11: mostly the low-frequency hunting mode (1-5 Hz) sets the critical speed.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    lo, hi = rule_criteria("criticalFrequency")["band_hz"]
    f_crit = {}
    for s, locus in ev.speed_loci.items():
        h = locus[locus["hunting"]].sort_values("speed_kmh")
        unstable = h[h["zeta"] >= 0]
        f_crit[s] = float(unstable["freq_hz"].iloc[0]) if len(unstable) else math.nan
    in_band = sum(lo <= f <= hi for f in f_crit.values())
    return Finding(r"frequency of the hunting mode at the first unstable speed of the loci: " + ", ".join(
        rf"{set_symbol(s)} {fmt(f, 1)}\,Hz" for s, f in f_crit.items()) + rf" ({in_band} of {len(f_crit)} in "
        rf"{lo:g}--{hi:g}\,Hz).", REPRODUCED if in_band > len(f_crit) / 2 else PARTLY if in_band else NOT)


# ------------------------------------------------------------------------ Fig. 12: conicity loci
@rule("conicityTurning", GROUP, "4, Fig. 12", r"As conicity grows, the hunting mode's damping first "
      r"increases, then decreases.", "the most stable hunting zeta lies at an interior conicity of the locus")
def conicity_turning(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 12: as conicity grows the hunting damping first increases, then decreases.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    turn = ev.turning_points
    steps = {s: list(hunting_curve(locus, "conicity").index) for s, locus in ev.conicity_loci.items()}
    interior = [s for s in turn if steps[s] and steps[s][0] < turn[s] < steps[s][-1]]
    return Finding(f"{len(interior)} of {len(turn)} sets have the most stable hunting $\\zeta$ at an interior "
                   r"conicity; turning points: " + ", ".join(rf"{set_symbol(s)} {fmt(t, 2)}" for s, t in turn.items())
                   + ".", grade(len(interior), len(turn)))


@rule("turningAtNormal", GROUP, "4, Fig. 12",
      lambda ev: r"A small $\mathrm{std}(\zeta_\lambda)$ goes with the turning point "
                 rf"of the hunting locus lying at the normal conicity ({fmt(ev.normal_conicity, 2)}).",
      "the turning points of s4-s6 lie nearer the normal conicity of Table 1, on average, than those of s1-s3")
def turning_at_normal(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 12: a small std(ζ_λ) goes with the locus' turning point at the normal conicity.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    turn, normal = ev.turning_points, ev.normal_conicity
    distance = {g: [abs(turn[s] - normal) for s in group(g) if s in turn] for g in ("conicity_robust", "others")}
    robust, others = distance["conicity_robust"], distance["others"]
    nearer = bool(robust and others and np.mean(robust) < np.mean(others))
    return Finding(rf"mean distance of the turning point from {fmt(normal, 2)}: $s_4$--$s_6$ "
                   f"{fmt(float(np.mean(robust)) if robust else math.nan, 3)}, $s_1$--$s_3$ "
                   f"{fmt(float(np.mean(others)) if others else math.nan, 3)}.", REPRODUCED if nearer else NOT)


# ------------------------------------------------------------------------ Fig. 13: ζ maps
def high_conicity_text(ev: SetsEvidence, sets) -> str:
    """Hunting ζ of some sets at the normal speed, normal and high conicity, as LaTeX text.

    Parameters
    ----------
    ev : SetsEvidence
        The evidence.
    sets : sequence of str
        The sets.

    Returns
    -------
    str
        The LaTeX text.
    """
    lo, hi = ev.normal_conicity, ev.high_conicity
    return (rf"hunting $\zeta$ at {fmt(ev.normal_speed_kmh, 0)}\,km/h, $\lambda_e$ {fmt(lo, 2)} $\to$ {fmt(hi, 2)}: "
            + ", ".join(rf"{set_symbol(s)} {fmt(ev.zeta_at(s, lo), 3)} $\to$ "
                        rf"{fmt(ev.zeta_at(s, hi), 3)}" for s in sets))


@rule("typeOneHighConicity", GROUP, "4, Fig. 13",
      lambda ev: rf"Type 1 ($s_1$--$s_3$): at {fmt(ev.normal_speed_kmh, 0)}\,km/h the stability "
                 r"decreases as conicity grows beyond normal; it needs a small conicity.",
      "hunting zeta larger (less stable) at the high than at the normal conicity, per set")
def type_one_high_conicity(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 13: Type 1 loses stability as conicity grows beyond normal.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    sets = [s for s in group("type1_maps") if s in ev.conicity_loci]
    worse = [s for s in sets if ev.zeta_at(s, ev.high_conicity) > ev.zeta_at(s, ev.normal_conicity)]
    return Finding(high_conicity_text(ev, sets) + ".", grade(len(worse), len(sets)))


@rule("typeTwoHighConicity", GROUP, "4, Fig. 13", r"Type 2 ($s_5$, $s_6$): stability increases with "
      r"conicity at larger conicity; it needs a larger conicity.",
      "hunting zeta smaller (more stable) at the high than at the normal conicity, per set")
def type_two_high_conicity(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 13: Type 2 gains stability with conicity at larger conicity.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    sets = [s for s in group("type2") if s in ev.conicity_loci]
    better = [s for s in sets if ev.zeta_at(s, ev.high_conicity) < ev.zeta_at(s, ev.normal_conicity)]
    turn = ev.turning_points
    return Finding(high_conicity_text(ev, sets) + r"; most stable conicity Type 1 "
                   + ", ".join(fmt(turn.get(s, math.nan), 2) for s in group("type1"))
                   + ", Type 2 " + ", ".join(fmt(turn.get(s, math.nan), 2) for s in group("type2")) + ".",
                   grade(len(better), len(sets)))


def _map_columns(ev: SetsEvidence) -> tuple[np.ndarray, np.ndarray, int, int]:
    """Map axes and the columns nearest the low conicity and the high conicity."""
    speeds, lams = np.asarray(ev.map_speeds, float), np.asarray(ev.map_conicities, float)
    return (speeds, lams, int(np.argmin(np.abs(lams - ev.low_conicity))),
            int(np.argmin(np.abs(lams - ev.high_conicity))))


@rule("tooSmallConicity", GROUP, "4, Fig. 13", r"Whatever the set, stability worsens when the conicity "
      r"is too small.",
      "zeta at the smallest mapped conicity above zeta at the low conicity of Table 1, per (set, speed)")
def too_small_conicity(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 13: whatever the set, stability worsens when the conicity is too small.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    speeds, lams, i_low, _ = _map_columns(ev)
    worse = sum(int(np.sum(np.asarray(z, float)[:, 0] > np.asarray(z, float)[:, i_low])) for z in ev.maps.values())
    total = len(speeds) * len(ev.maps)
    partly = rule_criteria("tooSmallConicity")["partly_share"]
    return Finding(rf"$\zeta(\lambda_e = {fmt(lams[0], 2)}) > \zeta(\lambda_e = {fmt(lams[i_low], 2)})$ in {worse} of "
                   f"{total} (set, speed) points of the maps (partly: $\\geq$ half).",
                   REPRODUCED if worse == total else PARTLY if worse >= total * partly else NOT)


@rule("speedEffectLowConicity", GROUP, "4, Fig. 13", r"Speed affects the stability less at low conicity "
      r"than at high conicity.",
      "range of zeta over the mapped speeds smaller at the low than at the high conicity, per set")
def speed_effect_low_conicity(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 13: speed affects the stability less at low than at high conicity.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    speeds, lams, i_low, i_high = _map_columns(ev)
    narrower = sum(int(np.ptp(np.asarray(z, float)[:, i_low]) < np.ptp(np.asarray(z, float)[:, i_high]))
                   for z in ev.maps.values())
    return Finding(rf"range of $\zeta$ over {fmt(speeds[0], 0)}--{fmt(speeds[-1], 0)}\,km/h smaller at $\lambda_e$ = "
                   rf"{fmt(lams[i_low], 2)} than at {fmt(lams[i_high], 2)} for {narrower} of {len(ev.maps)} sets.",
                   grade(narrower, len(ev.maps)))


def rule_checks_sets(ours: pd.DataFrame, published: pd.DataFrame, thresholds: Thresholds,
                     speed_loci: Mapping[str, pd.DataFrame], conicity_loci: Mapping[str, pd.DataFrame],
                     maps: Mapping[str, np.ndarray], map_speeds, map_conicities, setup: Setup | None = None) -> list:
    """The statements of Section 4 and the conclusions checked on the typical sets.

    Parameters are the attributes of :class:`SetsEvidence` (``setup``: the model of ``ours``
    and the loci, default the default model; its std(ζ_λ) range gives the high conicity); returns one
    :class:`~robusthunt.paper.rules.registry.RuleCheck` per registered Section 4 rule.

    Parameters
    ----------
    ours : pd.DataFrame
        Our indices of s1-s6.
    published : pd.DataFrame
        The published Table 3.
    thresholds : Thresholds
        Table 1.
    speed_loci : Mapping[str, pd.DataFrame]
        Set -> root-locus table over speed (Fig. 11).
    conicity_loci : Mapping[str, pd.DataFrame]
        Set -> root-locus table over conicity (Fig. 12).
    maps : Mapping[str, np.ndarray]
        Set -> hunting-ζ map (Fig. 13).
    map_speeds : array_like
        Speeds of the maps, km/h.
    map_conicities : array_like
        Conicities of the maps.
    setup : Setup | None, default None
        The model; ``None`` for the default model.

    Returns
    -------
    list of RuleCheck
        One per registered Section 4 rule, in the paper's order.
    """
    from .registry import run_group
    return run_group(GROUP, SetsEvidence(ours, published, thresholds, speed_loci, conicity_loci, maps,
                                         np.asarray(map_speeds), np.asarray(map_conicities), setup))
