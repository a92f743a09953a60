"""The evidence the statements of Section 4 are checked on, and the helpers they share.

:class:`SetsEvidence` holds our and the published Table 3 of the typical sets s1-s6,
their root loci over speed and conicity (Figs. 11-12) and their hunting-ζ maps (Fig. 13);
:func:`hunting_curve` and :func:`hunting_slope` read the hunting mode off a locus.  Speeds
and conicities come from ``robusthunt/data/paper/thresholds.csv`` (the low / normal conicity and their
speeds) and the model's ``index_settings.toml`` (the high end of the conicity range); the groups
of sets and the frequency bands from ``data/verdict_criteria.toml``.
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
from ...analysis.verdicts import criteria
from ..latex import fmt

GROUP = "sets"


def hunting_curve(locus: pd.DataFrame, by: str) -> pd.Series:
    """The hunting ζ [-] at each step of a root locus (index: speed [km/h] or conicity [-]).

    Parameters
    ----------
    locus : pd.DataFrame
        A root-locus table (:func:`robusthunt.model.stability.root_locus_speed` or ``root_locus_conicity``).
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
