"""The population's modes by family: the rules' picks, their switching, and a check that can fail.

Over the designs of ``data/population.toml`` at every unperturbed index condition
(:func:`index_conditions`) every oscillatory mode is computed with its eigenvector
(:func:`robusthunt.analysis.mode_physics.condition_modes`) and sorted into a family by the tree
of :mod:`robusthunt.analysis.families`, whose thresholds are derived from this same population
(``data/families.toml`` says which quantities, on which scale, and why).  On that table:

* :func:`rule_picks` — the mode a :class:`~robusthunt.model.modes.HuntingRule` reports (the
  largest ζ among the modes in its band with its wheelset and frame shares), read from the
  same eigenvectors; :func:`classification_picks` — the least-damped mode of the hunting
  families (no band, no share threshold);
* :func:`family_check` — the rule's picks classified by the tree (not by the rule's own
  thresholds): a pick outside the hunting families fails;
* :func:`switching` — designs whose picked family changes across the std(ζ_λ) conicities;
* :func:`plausible_ranges` and :func:`range_changes` — each rule value over its whole
  physically plausible range: the picks that change.

The report and its files are :mod:`robusthunt.forensics.families_report`.
"""
from __future__ import annotations

import dataclasses
import math
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis import families as fam
from ..analysis.mode_physics import condition_modes, klingel_frequency
from ..analysis.models import Setup, resolve
from ..model import statespace, units
from ..model.modes import HuntingRule, HuntingRuleError
from ..search.population import conditions as population_conditions

NO_PICK = "none"


@dataclasses.dataclass(frozen=True)
class ReportSpec:
    """The report's inputs from ``data/families.toml`` (``[population]``, ``[ranges]``, ``[check]``).

    Parameters
    ----------
    population : Path
        The population file (``data/population.toml``).
    n_designs : int
        Designs used (the first ``n_designs`` of the population's).
    model : str
        The named model whose vehicle and rule are examined.
    n_points : int
        Points of each plausible-range sweep.
    f_min_range : tuple[float, float]
        Plausible range of ``f_min_hz``, Hz.
    max_non_hunting_picks : int
        Most picks outside the hunting families that :func:`family_check` lets pass.
    frame_relative_range : tuple[float, float]
        Plausible range of ``max_frame_relative``.
    """

    population: Path
    n_designs: int
    model: str
    n_points: int
    f_min_range: tuple[float, float]
    max_non_hunting_picks: int
    frame_relative_range: tuple[float, float] = (0.35, 1.0)


def load_report_spec(path: str | Path | None = None) -> ReportSpec:
    """Read the report's inputs of ``data/families.toml``.

    Parameters
    ----------
    path : str | Path | None, default None
        The file; ``None`` for :data:`robusthunt.analysis.families.SPEC`.

    Returns
    -------
    ReportSpec
        The inputs; :class:`robusthunt.analysis.families.FamiliesError` naming the file and field otherwise.
    """
    path = Path(path) if path is not None else fam.SPEC
    try:
        d = tomllib.loads(path.read_text(encoding="utf-8"))
        lo, hi = (float(x) for x in d["ranges"]["f_min_hz"])
        rlo, rhi = (float(x) for x in d["ranges"]["max_frame_relative"])
        out = ReportSpec(path.parent / d["population"]["population"], int(d["population"]["n_designs"]),
                         str(d["population"]["model"]), int(d["ranges"]["n_points"]), (lo, hi),
                         int(d["check"]["max_non_hunting_picks"]), (rlo, rhi))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise fam.FamiliesError(f"{path}: cannot read: {exc}") from None
    except KeyError as exc:
        raise fam.FamiliesError(f"{path}: field {exc.args[0]!r}: missing") from None
    except (TypeError, ValueError) as exc:
        raise fam.FamiliesError(f"{path}: field 'ranges.f_min_hz': {exc}") from None
    if out.n_points < 2 or not 0 <= lo < hi:
        raise fam.FamiliesError(f"{path}: field 'ranges': n_points >= 2 and 0 <= f_min_hz[0] < f_min_hz[1] needed")
    if not 0 < rlo < rhi:
        raise fam.FamiliesError(f"{path}: field 'ranges.max_frame_relative': 0 < low < high needed")
    return out


def index_conditions(setup: Setup | None = None) -> list[tuple[float, float]]:
    """The distinct unperturbed index conditions (speed [km/h], conicity), ζ_low's first.

    Parameters
    ----------
    setup : Setup | None, default None
        The model: its Table 1 and index settings (the conicities of std(ζ_λ)); ``None`` for the
        default model.

    Returns
    -------
    list[tuple[float, float]]
        ζ_low's, then std(ζ_λ)'s conicities (ζ_norm's 0.17 among them when on the grid, else added).
    """
    out: list[tuple[float, float]] = []
    for index, kmh, lam in population_conditions(setup):
        key = (float(kmh), round(float(lam), 12))
        if index != "std_par" and key not in out:
            out.append(key)
    return out


def population_modes(designs: np.ndarray, conds: list[tuple[float, float]], *,
                     setup: Setup | None = None) -> pd.DataFrame:
    """Every oscillatory mode of every design at every condition (:func:`condition_modes`).

    Parameters
    ----------
    designs : np.ndarray
        Designs, shape (n, 6), paper units.
    conds : list[tuple[float, float]]
        (speed [km/h], conicity) of each condition.
    setup : Setup | None, default None
        The model (its vehicle, SI); ``None`` for the default model.

    Returns
    -------
    DataFrame
        The modes with ``cond`` (index into ``conds``), ``speed_kmh`` and ``conicity`` in front.
    """
    parts = statespace.system_parts(resolve(setup).vehicle)
    frames = []
    for k, (kmh, lam) in enumerate(conds):
        t = condition_modes(parts, designs, kmh, lam)
        t.insert(0, "conicity", lam)
        t.insert(0, "speed_kmh", kmh)
        t.insert(0, "cond", k)
        frames.append(t)
    return pd.concat(frames, ignore_index=True)


def _first(table: pd.DataFrame, mask: np.ndarray, n_designs: int, n_conds: int) -> np.ndarray:
    """Row of the first (least damped) masked mode of each (condition, design); -1 where none."""
    idx = np.flatnonzero(mask)
    keys = table["cond"].to_numpy()[idx] * n_designs + table["design"].to_numpy()[idx]
    uniq, first = np.unique(keys, return_index=True)
    out = np.full(n_conds * n_designs, -1, dtype=np.int64)
    out[uniq] = idx[first]
    return out.reshape(n_conds, n_designs)


def _sizes(table: pd.DataFrame) -> tuple[int, int]:
    return int(table["design"].max()) + 1, int(table["cond"].max()) + 1


def rule_picks(table: pd.DataFrame, rule: HuntingRule) -> np.ndarray:
    """The row of ``table`` that ``rule`` reports per (condition, design) (-1: no mode fits).

    The rows of a (condition, design) are sorted by ζ from the largest
    (:func:`robusthunt.analysis.mode_physics.condition_modes`), so the first mode that fits the
    rule is :func:`robusthunt.model.modes.select_hunting`'s.

    Parameters
    ----------
    table : DataFrame
        :func:`population_modes`.
    rule : HuntingRule
        The rule.

    Returns
    -------
    np.ndarray
        Shape (n_conditions, n_designs), row indices into ``table``.
    """
    f = table["freq_hz"].to_numpy()
    mask = ((f >= rule.f_min_hz) & (f <= rule.f_max_hz) & (table["e_w"].to_numpy() >= rule.min_wheelset_share)
            & (table["e_f"].to_numpy() <= rule.max_frame_share)
            & (table["frame_relative"].to_numpy() <= rule.max_frame_relative))
    n, c = _sizes(table)
    return _first(table, mask, n, c)


def share_only(rule: HuntingRule) -> HuntingRule:
    """``rule`` without its frame criteria (no frame-share cap, no frames-relative cap): a wheelset share alone.

    Parameters
    ----------
    rule : HuntingRule
        The rule.

    Returns
    -------
    HuntingRule
        The same band and wheelset share, ``max_frame_share = 1`` and ``max_frame_relative = inf``.
    """
    return dataclasses.replace(rule, max_frame_share=1.0, max_frame_relative=math.inf)


def classification_picks(table: pd.DataFrame, families: np.ndarray) -> np.ndarray:
    """The least-damped mode of the hunting families per (condition, design) (-1: none).

    Parameters
    ----------
    table : DataFrame
        :func:`population_modes`.
    families : np.ndarray
        The family of each row (:func:`robusthunt.analysis.families.classify`).

    Returns
    -------
    np.ndarray
        Shape (n_conditions, n_designs), row indices into ``table``.
    """
    n, c = _sizes(table)
    return _first(table, np.isin(families, fam.HUNTING), n, c)


def pick_families(picks: np.ndarray, families: np.ndarray) -> np.ndarray:
    """The family of each pick (:data:`NO_PICK` where there is none).

    Parameters
    ----------
    picks : np.ndarray
        Row indices, -1 for none.
    families : np.ndarray
        The family of each row.

    Returns
    -------
    np.ndarray
        Same shape as ``picks``, object.
    """
    out = np.full(picks.shape, NO_PICK, dtype=object)
    ok = picks >= 0
    out[ok] = families[picks[ok]]
    return out


def family_check(picks: np.ndarray, families: np.ndarray, max_non_hunting_picks: int) -> dict:
    """The population check of a rule's picks by the tree's own families (not the rule's thresholds).

    Parameters
    ----------
    picks : np.ndarray
        The rule's picks (:func:`rule_picks`), row indices, -1 for none.
    families : np.ndarray
        The family of each row (:func:`robusthunt.analysis.families.classify`).
    max_non_hunting_picks : int
        Most picks outside :data:`robusthunt.analysis.families.HUNTING` that pass.

    Returns
    -------
    dict
        ``n_evaluations``, ``counts`` (family → picks, ``none`` included), ``non_hunting``
        (picks in frame or other), ``max_non_hunting_picks`` and ``passes``.
    """
    pf = pick_families(picks, families)
    counts = {f: int(np.sum(pf == f)) for f in (*fam.FAMILIES, NO_PICK)}
    bad = counts["frame"] + counts["other"]
    return {"n_evaluations": int(pf.size), "counts": counts, "non_hunting": bad,
            "max_non_hunting_picks": int(max_non_hunting_picks), "passes": bool(bad <= max_non_hunting_picks)}


def switching(pf: np.ndarray, conds: list[tuple[float, float]], speed_kmh: float,
              conicities: np.ndarray) -> dict:
    """Designs whose picked family changes across the std(ζ_λ) conicities.

    Parameters
    ----------
    pf : np.ndarray
        Families of the picks, shape (n_conditions, n_designs) (:func:`pick_families`).
    conds : list[tuple[float, float]]
        The conditions of the rows of ``pf``.
    speed_kmh : float
        The speed of std(ζ_λ), km/h.
    conicities : np.ndarray
        Its conicities.

    Returns
    -------
    dict
        ``n_designs``; ``carbody_bogie`` (designs with both carbody and bogie hunting picks);
        ``any_change`` (designs whose family, ``none`` included, changes between neighbouring
        conicities); ``non_hunting`` (designs with a frame or other pick somewhere).
    """
    rows = [conds.index((float(speed_kmh), round(float(c), 12))) for c in conicities]
    g = pf[rows]
    carb = (g == "carbody_hunting").any(axis=0)
    bog = (g == "bogie_hunting").any(axis=0)
    change = (g[1:] != g[:-1]).any(axis=0)
    bad = np.isin(g, ("frame", "other")).any(axis=0)
    return {"n_designs": int(g.shape[1]), "carbody_bogie": int((carb & bog).sum()), "any_change": int(change.sum()),
            "non_hunting": int(bad.sum())}


def plausible_ranges(conds: list[tuple[float, float]], spec: ReportSpec, *, setup: Setup | None = None) -> dict:
    """Each rule value's physically plausible range (reasons in ``data/families.toml``, ``[ranges]``).

    Parameters
    ----------
    conds : list[tuple[float, float]]
        The index conditions (speed [km/h], conicity).
    spec : ReportSpec
        The report's inputs (``f_min_hz``'s range).
    setup : Setup | None, default None
        The model (its vehicle, SI); ``None`` for the default model.

    Returns
    -------
    dict
        Rule field → ``(low, high)``: ``min_wheelset_share`` [0, 4 m_w / m_total],
        ``max_frame_share`` [rigid-bogie frame share, 1], ``f_max_hz`` [rigid-bogie, free
        wheelset kinematic frequency at the fastest, most conical condition], ``f_min_hz`` and
        ``max_frame_relative`` from the file.
    """
    v = resolve(setup).vehicle
    total = 4 * v.m_w + 2 * v.m_f + v.m_c
    lateral = v.m_f / (v.m_f + 2 * v.m_w)
    yaw = v.I_fz / (v.I_fz + 2 * (v.m_w * v.b ** 2 + v.I_wz))
    wk = max(klingel_frequency(float(units.kmh_to_ms(kmh)), lam, v.r_0, v.l0) for kmh, lam in conds)
    bogie = wk / math.sqrt(1 + (v.b / v.l0) ** 2)
    return {"min_wheelset_share": (0.0, 4 * v.m_w / total), "max_frame_share": (max(lateral, yaw), 1.0),
            "f_max_hz": (bogie / (2 * math.pi), wk / (2 * math.pi)), "f_min_hz": spec.f_min_range,
            "max_frame_relative": spec.frame_relative_range}


def range_changes(table: pd.DataFrame, rule: HuntingRule, ranges: dict, n_points: int) -> dict:
    """Picks that change when each rule value moves over its plausible range (the others held).

    Parameters
    ----------
    table : DataFrame
        :func:`population_modes`.
    rule : HuntingRule
        The rule at its values.
    ranges : dict
        Field → (low, high) (:func:`plausible_ranges`).
    n_points : int
        Even points over each range.

    Returns
    -------
    dict
        Field → ``range``, ``values``, ``changed`` (evaluations whose pick differs from the
        rule's at each value), ``changed_anywhere`` (evaluations changed at some value) and
        ``n_evaluations``.
    """
    base = rule_picks(table, rule)
    out = {}
    for field, (lo, hi) in ranges.items():
        values = np.linspace(lo, hi, n_points)
        anywhere = np.zeros(base.shape, bool)
        changed = []
        for x in values:
            try:
                r = dataclasses.replace(rule, **{field: float(x)})
            except HuntingRuleError:  # e.g. a frame cap of 0: not a rule
                changed.append(None)
                continue
            diff = rule_picks(table, r) != base
            anywhere |= diff
            changed.append(int(diff.sum()))
        out[field] = {"range": [float(lo), float(hi)], "values": [float(x) for x in values], "changed": changed,
                      "changed_anywhere": int(anywhere.sum()), "n_evaluations": int(base.size)}
    return out
