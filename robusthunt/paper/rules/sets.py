"""The statements of Section 4 and of the conclusions, checked on the typical sets s1-s6.

Each rule is one registered function of :class:`SetsEvidence` (see
:mod:`robusthunt.paper.rules.registry`).  Where a statement is about Table 3 it is also
checked on the published values.  Speeds and conicities come from ``data/thresholds.csv``
(the low / normal conicity and their speeds) and ``data/index_settings.toml`` (the high
end of the conicity range); the groups of sets and the frequency bands from
``data/verdict_criteria.toml``.
"""
from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Mapping

import numpy as np
import pandas as pd

from ...analysis import models
from ...analysis.models import Setup
from ...analysis.thresholds import Thresholds
from ...analysis.verdicts import criteria, rule_criteria
from ...names import INDEX_NAMES, INDEX_TEX
from ..latex import fmt
from .registry import NOT, PARTLY, REPRODUCED, Finding, grade, rule, set_symbol

GROUP = "sets"


def hunting_curve(locus: pd.DataFrame, by: str) -> pd.Series:
    """The hunting ζ [-] at each step of a root locus (index: speed [km/h] or conicity [-]).

    Parameters
    ----------
    locus : pd.DataFrame
        A root-locus table (:func:`robusthunt.stability.root_locus_speed` or ``root_locus_conicity``).
    by : str
        ``"speed_kmh"`` or ``"conicity"``.

    Returns
    -------
    pd.Series
        The rule's hunting ζ at each step, indexed by ``by``, sorted.
    """
    h = locus[locus["hunting"]]
    return pd.Series(h["zeta"].to_numpy(float), index=h[by].to_numpy(float)).sort_index()


def hunting_slope(locus: pd.DataFrame, by: str, band_hz, min_by: float, min_points: int) -> tuple[float, int]:
    """Least-squares slope of the hunting ζ against ``by`` over the steps where the rule's
    hunting mode lies in the frequency band [Hz] (and ``by`` >= ``min_by``) → (slope, points).

    Parameters
    ----------
    locus : pd.DataFrame
        A root-locus table.
    by : str
        ``"speed_kmh"`` or ``"conicity"``.
    band_hz : tuple of float
        ``(f_lo, f_hi)``, Hz.
    min_by : float
        Lowest value of ``by`` counted.
    min_points : int
        Fewest steps for a slope (NaN below).

    Returns
    -------
    slope : float
        dζ/d(by), per km/h or per unit conicity; NaN with too few steps.
    points : int
        Steps used.
    """
    f_lo, f_hi = band_hz
    h = locus[locus["hunting"] & (locus["freq_hz"] >= f_lo) & (locus["freq_hz"] <= f_hi) & (locus[by] >= min_by)]
    if len(h) < min_points:
        return math.nan, len(h)
    return float(np.polyfit(h[by].to_numpy(float), h["zeta"].to_numpy(float), 1)[0]), len(h)


@dataclasses.dataclass
class SetsEvidence:
    """What the Section 4 rules are checked on.

    Parameters
    ----------
    ours : pd.DataFrame
        Our indices, dimensionless, of s1-s6 (rows in the order of ``published["set"]``).
    published : pd.DataFrame
        The published Table 3.
    thresholds : Thresholds
        Table 1 (the sets were chosen among passing designs; its conicities and speeds).
    speed_loci : Mapping[str, pd.DataFrame]
        Set -> root-locus table over speed (Fig. 11).
    conicity_loci : Mapping[str, pd.DataFrame]
        Set -> root-locus table over conicity (Fig. 12).
    maps : Mapping[str, np.ndarray]
        Set -> hunting-ζ map (Fig. 13) over ``map_speeds`` × ``map_conicities``.
    map_speeds : np.ndarray
        Speeds of the maps, km/h.
    map_conicities : np.ndarray
        Conicities of the maps.
    setup : Setup | None, default None
        The model the evidence was computed with (its std(ζ_λ) range gives the high conicity); default the
        default model read from its files.
    """

    ours: pd.DataFrame
    published: pd.DataFrame
    thresholds: Thresholds
    speed_loci: Mapping[str, pd.DataFrame]
    conicity_loci: Mapping[str, pd.DataFrame]
    maps: Mapping[str, np.ndarray]
    map_speeds: np.ndarray
    map_conicities: np.ndarray
    setup: Setup | None = None

    @functools.cached_property
    def sets(self) -> list[str]:
        return [str(s) for s in self.published["set"]]

    @functools.cached_property
    def by_set(self) -> tuple[dict, dict]:
        """(ours, published) as set -> row."""
        return ({s: self.ours.iloc[i] for i, s in enumerate(self.sets)},
                {s: self.published.iloc[i] for i, s in enumerate(self.sets)})

    def both(self, claim: Callable) -> tuple:
        """``claim`` evaluated on our indices and on the published ones.

        Parameters
        ----------
        claim : callable
            Function of a set -> row mapping.

        Returns
        -------
        ours : object
            ``claim`` on our indices.
        published : object
            ``claim`` on the published ones.
        """
        ours, published = self.by_set
        return claim(ours), claim(published)

    @property
    def low_conicity(self) -> float:
        """The low conicity of Table 1 (of ζ_low)."""
        return self.thresholds["zeta_low"].conicity

    @property
    def normal_conicity(self) -> float:
        """The normal conicity of Table 1 (of ζ_norm)."""
        return self.thresholds["zeta_norm"].conicity

    @property
    def normal_speed_kmh(self) -> float:
        """The speed of ζ_norm in Table 1, km/h."""
        return self.thresholds["zeta_norm"].speed_kmh

    @property
    def high_conicity(self) -> float:
        """The highest conicity of std(ζ_λ) of the model's index settings."""
        return models.resolve(self.setup).settings.conicity_max

    @functools.cached_property
    def turning_points(self) -> dict[str, float]:
        """Set -> conicity [-] of the most stable hunting ζ along the conicity locus."""
        out = {}
        for s, locus in self.conicity_loci.items():
            curve = hunting_curve(locus, "conicity")
            out[s] = float(curve.idxmin()) if len(curve) else math.nan
        return out

    def zeta_at(self, name: str, conicity: float) -> float:
        """Hunting ζ [-] of one set at ``conicity`` on its conicity locus (interpolated).

        Parameters
        ----------
        name : str
            The set.
        conicity : float
            Equivalent conicity.

        Returns
        -------
        float
            ζ (outside the locus, its end value); NaN for a locus without a hunting mode.
        """
        curve = hunting_curve(self.conicity_loci[name], "conicity")
        return float(np.interp(conicity, curve.index.to_numpy(), curve.to_numpy())) if len(curve) else math.nan


def group(name: str) -> tuple[str, ...]:
    """A group of typical sets of ``[sets]`` in the criteria (type1, type2, ...).

    Parameters
    ----------
    name : str
        The group's key, e.g. ``"type1"``.

    Returns
    -------
    tuple[str, ...]
        The set names.
    """
    return tuple(criteria()["sets"][name])


def mean(table: Mapping, sets, index: str) -> float:
    """Mean of one index over some sets.

    Parameters
    ----------
    table : Mapping
        Set -> row of indices (:attr:`SetsEvidence.by_set`).
    sets : sequence of str
        The sets.
    index : str
        The index name.

    Returns
    -------
    float
        The mean, dimensionless.
    """
    return float(np.mean([table[s][index] for s in sets]))


def both_hold_text(flags) -> str:
    """Whether a claim holds with our indices and with the paper's, as text.

    Parameters
    ----------
    flags : tuple of bool
        ``(ours, published)``.

    Returns
    -------
    str
        E.g. ``"ours yes, paper's Table 3 no"``.
    """
    return f"ours {fmt(flags[0])}, paper's Table 3 {fmt(flags[1])}"


# ------------------------------------------------------------------------ Table 3
@rule("setsPass", GROUP, "4, Table 3", "The six typical sets satisfy all thresholds of Table 1 "
      "(they were picked among passing designs).", "how many sets pass every Table 1 range with our indices")
def sets_pass(ev: SetsEvidence) -> Finding:
    """Section 4, Table 3: the six typical sets satisfy every Table 1 threshold.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    failing = {s: [INDEX_TEX[i] for i in INDEX_NAMES if not ev.thresholds[i].passes([ours[s][i]])[0]] for s in ev.sets}
    n_pass = sum(not f for f in failing.values())
    detail = "" if n_pass == len(ev.sets) else "; failing: " + "; ".join(
        f"{set_symbol(s)} ({', '.join(f)})" for s, f in failing.items() if f)
    return Finding(f"{n_pass} of {len(ev.sets)} pass with our indices{detail}.", grade(n_pass, len(ev.sets)))


@rule("sTwoVsThree", GROUP, "4, Table 3", r"Compared with $s_3$, $s_2$ has the better low-conicity "
      r"stability but the worse conicity robustness.", "both comparisons hold with our indices")
def s_two_vs_three(ev: SetsEvidence) -> Finding:
    """Section 4, Table 3: s2 has better low-conicity stability but worse conicity robustness than s3.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    flags = ev.both(lambda T: (T["s2"]["zeta_low"] < T["s3"]["zeta_low"],
                               T["s2"]["std_lambda"] > T["s3"]["std_lambda"]))
    return Finding(rf"$\zeta_{{low}}$ {fmt(ours['s2']['zeta_low'], 3)} vs {fmt(ours['s3']['zeta_low'], 3)}; "
                   rf"$\mathrm{{std}}(\zeta_\lambda)$ {fmt(ours['s2']['std_lambda'], 3)} vs "
                   rf"{fmt(ours['s3']['std_lambda'], 3)} (both hold: "
                   rf"{both_hold_text((all(flags[0]), all(flags[1])))}).",
                   grade(sum(flags[0]), 2))


@rule("sSixVsFive", GROUP, "4, Table 3", r"$s_6$ (smaller $k_{px}$) has better low- and normal-conicity "
      r"stability than $s_5$.", "both comparisons hold with our indices")
def s_six_vs_five(ev: SetsEvidence) -> Finding:
    """Section 4, Table 3: s6 (smaller kpx) is more stable at low and normal conicity than s5.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    flags = ev.both(lambda T: (T["s6"]["zeta_low"] < T["s5"]["zeta_low"], T["s6"]["zeta_norm"] < T["s5"]["zeta_norm"]))
    return Finding(rf"$\zeta_{{low}}$ {fmt(ours['s6']['zeta_low'], 3)} vs {fmt(ours['s5']['zeta_low'], 3)}; "
                   rf"$\zeta_{{norm}}$ {fmt(ours['s6']['zeta_norm'], 3)} vs {fmt(ours['s5']['zeta_norm'], 3)} "
                   f"(both hold: {both_hold_text((all(flags[0]), all(flags[1])))}).", grade(sum(flags[0]), 2))


@rule("typesTradeOff", GROUP, "4, Table 3", r"Type 1 ($s_2$, $s_3$) buys a larger stability margin, "
      r"Type 2 ($s_5$, $s_6$) a better conicity robustness.",
      "Type 1's mean zeta_norm below Type 2's, Type 2's mean std_lambda below Type 1's")
def types_trade_off(ev: SetsEvidence) -> Finding:
    """Section 4, Table 3: Type 1 buys stability margin, Type 2 conicity robustness.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    t1, t2 = group("type1"), group("type2")
    flags = ev.both(lambda T: (mean(T, t1, "zeta_norm") < mean(T, t2, "zeta_norm"),
                               mean(T, t2, "std_lambda") < mean(T, t1, "std_lambda")))
    return Finding(rf"mean $\zeta_{{norm}}$ Type 1 {fmt(mean(ours, t1, 'zeta_norm'), 3)}, Type 2 "
                   rf"{fmt(mean(ours, t2, 'zeta_norm'), 3)}; mean $\mathrm{{std}}(\zeta_\lambda)$ Type 1 "
                   rf"{fmt(mean(ours, t1, 'std_lambda'), 3)}, Type 2 {fmt(mean(ours, t2, 'std_lambda'), 3)} "
                   f"(both hold: {both_hold_text((all(flags[0]), all(flags[1])))}).", grade(sum(flags[0]), 2))


@rule("typeOneLowConicity", GROUP, "5", r"Type 1 has the better low-conicity stability.",
      "Type 1's mean zeta_low below Type 2's")
def type_one_low_conicity(ev: SetsEvidence) -> Finding:
    """Section 5: Type 1 has the better low-conicity stability.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    t1, t2 = group("type1"), group("type2")
    flags = ev.both(lambda T: (mean(T, t1, "zeta_low") < mean(T, t2, "zeta_low"),))
    return Finding(rf"mean $\zeta_{{low}}$ Type 1 {fmt(mean(ours, t1, 'zeta_low'), 3)}, Type 2 "
                   rf"{fmt(mean(ours, t2, 'zeta_low'), 3)} ({both_hold_text((flags[0][0], flags[1][0]))}).",
                   REPRODUCED if flags[0][0] else NOT)


@rule("bothTypesRobust", GROUP, "5", r"Both types achieve a good suspension-parameter robustness.",
      "how many of the four sets of both types have std_par within Table 1")
def both_types_robust(ev: SetsEvidence) -> Finding:
    """Section 5: both types achieve a good suspension-parameter robustness.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, published = ev.by_set
    typed = group("type1") + group("type2")
    limit = ev.thresholds["std_par"].max
    n_ours = sum(ours[s]["std_par"] <= limit for s in typed)
    n_published = sum(published[s]["std_par"] <= limit for s in typed)
    names = ", ".join(f"s_{s[1:]}" for s in typed)
    return Finding(rf"{n_ours} of the {len(typed)} sets ${names}$ have $\mathrm{{std}}(\zeta_{{par}}) \leq$ "
                   rf"{fmt(limit, 3)} (paper's Table 3: {n_published} of {len(typed)}); ours: "
                   + ", ".join(fmt(ours[s]["std_par"], 3) for s in typed) + ".", grade(n_ours, len(typed)))


@rule("setsFourToSix", GROUP, "4, Fig. 12", r"$s_4$, $s_5$ and $s_6$ are the least affected by conicity.",
      "the largest std_lambda of s4-s6 below the smallest of s1-s3 (lower mean: partly)")
def sets_four_to_six(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 12: s4, s5 and s6 are the least affected by conicity.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    robust, others = group("conicity_robust"), group("others")
    flags = ev.both(lambda T: (max(T[s]["std_lambda"] for s in robust) < min(T[s]["std_lambda"] for s in others),))
    verdict = (REPRODUCED if flags[0][0] else
               PARTLY if mean(ours, robust, "std_lambda") < mean(ours, others, "std_lambda") else NOT)
    return Finding(r"$\mathrm{std}(\zeta_\lambda)$ $s_1$--$s_6$: "
                   + ", ".join(fmt(ours[s]["std_lambda"], 3) for s in ev.sets)
                   + rf" (max of $s_4$--$s_6$ below min of $s_1$--$s_3$: "
                     rf"{both_hold_text((flags[0][0], flags[1][0]))}).",
                   verdict)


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
