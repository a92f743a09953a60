"""Notebook 04's computations on the typical sets s1-s6 (Section 4): the grids of Figs. 11-13,
the root loci, the hunting ζ maps, the critical speeds and how many sets pass Table 1.

Computes only; the figures are drawn by :mod:`robusthunt.paper.plots_stability`, the Section 4
statements checked by :mod:`robusthunt.paper.rules.sets_table` and
:mod:`robusthunt.paper.rules.sets`, the macros formatted by
:func:`robusthunt.paper.macros.stability_macros`.  Speeds are in km/h, conicities and ζ
are dimensionless.
"""
from __future__ import annotations

import dataclasses
import tomllib
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import pandas as pd

from .. import paths
from ..analysis import table3
from ..analysis.models import Setup
from ..analysis.thresholds import Thresholds
from ..datafiles import DataFileError
from ..model import stability
from ..names import INDEX_NAMES
from .rules import rule_checks_sets
from .rules.registry import set_symbol

T = TypeVar("T")


@dataclasses.dataclass(frozen=True)
class Grids:
    """The grids of Figs. 11-13.

    Parameters
    ----------
    locus_conicity : float
        Conicity [-] of the root loci over speed (Fig. 11).
    locus_speeds_kmh : ndarray
        Their speeds [km/h].
    locus_speed_kmh : float
        Speed [km/h] of the root loci over conicity (Fig. 12).
    locus_conicities : ndarray
        Their conicities [-].
    map_speeds_kmh : ndarray
        The speed axis of the hunting ζ maps (Fig. 13) [km/h].
    map_conicities : ndarray
        Their conicity axis [-].
    """

    locus_conicity: float
    locus_speeds_kmh: np.ndarray
    locus_speed_kmh: float
    locus_conicities: np.ndarray
    map_speeds_kmh: np.ndarray
    map_conicities: np.ndarray


def grids(params: Mapping[str, Any], map_n_speeds: int, map_n_conicities: int) -> Grids:
    """The grids of Figs. 11-13 from notebook 04's parameters, evenly spaced, ends included.

    Parameters
    ----------
    params : mapping
        The checked parameters of notebook 04 (``locus_*``, ``map_*_min``/``_max``).
    map_n_speeds, map_n_conicities : int
        Points per axis of Fig. 13 (:func:`stability_sizes`: the
        parameters, or the quick mode's).

    Returns
    -------
    Grids
    """
    return Grids(
        locus_conicity=float(params["locus_conicity"]),
        locus_speeds_kmh=np.linspace(params["locus_speed_min_kmh"], params["locus_speed_max_kmh"],
                                     params["locus_n_speeds"]),
        locus_speed_kmh=float(params["locus_speed_kmh"]),
        locus_conicities=np.linspace(params["locus_conicity_min"], params["locus_conicity_max"],
                                     params["locus_n_conicities"]),
        map_speeds_kmh=np.linspace(params["map_speed_min_kmh"], params["map_speed_max_kmh"], map_n_speeds),
        map_conicities=np.linspace(params["map_conicity_min"], params["map_conicity_max"], map_n_conicities))


def root_loci(sets: Sequence[str], designs: np.ndarray, grid: Grids,
              setup: Setup) -> tuple[dict[str, pd.DataFrame], dict[str, pd.DataFrame]]:
    """Root loci of each set over speed (Fig. 11) and over conicity (Fig. 12).

    Parameters
    ----------
    sets : sequence of str
        The sets' names (``s1`` ... ``s6``), one per row of ``designs``.
    designs : ndarray, shape (n, 6)
        Their parameters (the paper's units, kN/mm and kN s/m).
    grid : Grids
        The speeds [km/h] and conicities [-] of the loci.
    setup : robusthunt.models.Setup
        The model (its vehicle and hunting rule).

    Returns
    -------
    (dict, dict)
        Set -> :func:`robusthunt.model.stability.root_locus_speed` and set ->
        :func:`robusthunt.model.stability.root_locus_conicity`.
    """
    over_speed = {s: stability.root_locus_speed(d, grid.locus_conicity, grid.locus_speeds_kmh, setup=setup)
                  for s, d in zip(sets, designs)}
    over_conicity = {s: stability.root_locus_conicity(d, grid.locus_speed_kmh, grid.locus_conicities,
                                                      setup=setup) for s, d in zip(sets, designs)}
    return over_speed, over_conicity


def zeta_maps(sets: Sequence[str], designs: np.ndarray, grid: Grids, setup: Setup) -> dict[str, np.ndarray]:
    """The hunting ζ [-] of each set over speed × conicity (Fig. 13).

    Parameters
    ----------
    sets : sequence of str
        The set names, as :func:`root_loci`.
    designs : ndarray, shape (n, 6)
        Their designs in the paper's units, as :func:`root_loci`.
    grid : Grids
        The map's axes (``map_speeds_kmh`` [km/h], ``map_conicities`` [-]).
    setup : robusthunt.models.Setup
        The model.

    Returns
    -------
    dict
        Set -> array (len(map_speeds_kmh), len(map_conicities)) (:func:`robusthunt.model.stability.zeta_map`).
    """
    return {s: stability.zeta_map(d, grid.map_speeds_kmh, grid.map_conicities, setup=setup)
            for s, d in zip(sets, designs)}


def critical_speeds(sets: Sequence[str], designs: np.ndarray, conicities: Iterable[float],
                    setup: Setup) -> pd.DataFrame:
    """Linear critical speeds [km/h] of each set, of the hunting mode and of any mode.

    Parameters
    ----------
    sets : sequence of str
        The set names, as :func:`root_loci`.
    designs : ndarray, shape (n, 6)
        Their designs in the paper's units, as :func:`root_loci`.
    conicities : iterable of float
        The conicities [-]; duplicates are dropped and the rest sorted.
    setup : robusthunt.models.Setup
        The model.

    Returns
    -------
    DataFrame
        Rows: ``sets``; columns: (conicity, "hunting" | "any"), conicity ascending
        (:func:`robusthunt.model.stability.critical_speed`: inf = stable to 800 km/h).
    """
    crit = {}
    for lam in sorted(set(conicities)):
        for mode in ("hunting", "any"):
            crit[(lam, mode)] = stability.critical_speed(designs, lam, setup=setup, mode=mode)
    return pd.DataFrame(crit, index=list(sets))


def n_passing(ours: pd.DataFrame, thresholds: Thresholds) -> int:
    """How many sets pass every threshold of Table 1.

    Parameters
    ----------
    ours : DataFrame
        Indices [-] of the sets (rows), one column per :data:`robusthunt.names.INDEX_NAMES`.
    thresholds : Thresholds
        Table 1.

    Returns
    -------
    int
    """
    return int(thresholds.passes_all(ours[list(INDEX_NAMES)].to_numpy(float)).sum())


@dataclasses.dataclass(frozen=True)
class ModelStatements:
    """One model's Table 3 and Section 4 statements on the typical sets (notebook 04).

    Parameters
    ----------
    name : str
        The model's name (:func:`robusthunt.analysis.models.names`).
    ours : DataFrame
        Its indices [-] of s1-s6 (rows: sets, columns: :data:`robusthunt.names.INDEX_NAMES`).
    rules : list
        Its :class:`~robusthunt.paper.rules.registry.RuleCheck` of every Section 4 statement.
    n_passing : int
        How many of the sets pass all of Table 1 with it.
    """

    name: str
    ours: pd.DataFrame
    rules: list
    n_passing: int


def model_statements(setup: Setup, published: pd.DataFrame, thresholds: Thresholds, grid: Grids) -> ModelStatements:
    """Table 3 and the Section 4 statements of one model, on the root-locus and ζ-map grids of ``grid``.

    The same computation as notebook 04's for the model in use (:func:`root_loci`,
    :func:`zeta_maps`, :func:`robusthunt.paper.rules.rule_checks_sets`), for a model beside it.

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model.
    published : DataFrame
        The paper's Table 3 (:func:`robusthunt.analysis.table3.load_published`).
    thresholds : Thresholds
        Table 1.
    grid : Grids
        The loci and map grids (:func:`grids`).

    Returns
    -------
    ModelStatements
        The model's indices, statements and number of sets passing Table 1.
    """
    sets = [str(x) for x in published["set"]]
    designs = table3.designs(published)
    ours = table3.compute(published, setup)
    speed_loci, conicity_loci = root_loci(sets, designs, grid, setup)
    maps = zeta_maps(sets, designs, grid, setup)
    checks = rule_checks_sets(ours, published, thresholds, speed_loci, conicity_loci, maps, grid.map_speeds_kmh,
                              grid.map_conicities, setup)
    return ModelStatements(setup.name, ours, checks, n_passing(ours, thresholds))


def sensitivity_setup(setup: Setup, n_par: int) -> Setup:
    """The model of the sensitivity table: ``setup`` with ``n_par`` perturbations of std(ζ_par).

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model in use.
    n_par : int
        Perturbations per design (:func:`stability_sizes`).

    Returns
    -------
    robusthunt.models.Setup
        ``setup`` itself when its settings already use ``n_par``, else a copy.
    """
    if setup.settings.n_par == n_par:
        return setup
    return setup.replace(settings=dataclasses.replace(setup.settings, n_par=int(n_par)))


def by_symbol(values: Mapping[str, T]) -> dict[str, T]:
    """Re-key values of the typical sets by the sets' symbols, for the figures' legends.

    Parameters
    ----------
    values : mapping
        Set name (``s1`` ... ``s6``) -> anything (a root locus, a ζ map).

    Returns
    -------
    dict
        The same values keyed by the sets' mathtext symbols (``s2`` → ``$s_2$``,
        :func:`robusthunt.paper.rules.registry.set_symbol`).
    """
    return {set_symbol(s): v for s, v in values.items()}


def sets_by_condition(set_conditions: Mapping[str, int]) -> dict[int, tuple[str, ...]]:
    """The typical sets picked from each Section 3.2 condition (Figs. 7-9 draw them).

    Parameters
    ----------
    set_conditions : mapping
        Set name -> the number of the condition it was picked from
        (:func:`robusthunt.forensics.set_conditions`, ``data/evidence.toml``).

    Returns
    -------
    dict
        Condition number (ascending) -> its sets, in the order of ``set_conditions``.
    """
    out: dict[int, list[str]] = {}
    for s, k in set_conditions.items():
        out.setdefault(int(k), []).append(str(s))
    return {k: tuple(out[k]) for k in sorted(out)}


#: the run sizes of notebook 04's quick mode, in ``[quick_stability]`` of this file
QUICK_STABILITY_FILE = paths.PAPER_SEARCH
_QUICK_STABILITY = {"map_n_speeds": 2, "map_n_conicities": 2, "sensitivity_n_par": 2}


def load_quick_stability(path: str | Path | None = None) -> dict[str, int]:
    """Notebook 04's quick-mode run sizes (``[quick_stability]`` of ``robusthunt/data/paper/search.toml``).

    Parameters
    ----------
    path : path, optional
        The TOML file (default :data:`QUICK_STABILITY_FILE`).

    Returns
    -------
    dict
        ``map_n_speeds``, ``map_n_conicities`` (the Fig. 13 grid, points per axis) and
        ``sensitivity_n_par`` (perturbations of std(ζ_par) in the sensitivity table).

    Raises
    ------
    robusthunt.datafiles.DataFileError
        The file cannot be read, or a field is missing or not an integer >= 2 (named).
    """
    path = Path(path) if path is not None else QUICK_STABILITY_FILE
    try:
        table = tomllib.loads(path.read_text(encoding="utf-8")).get("quick_stability")
    except (OSError, tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise DataFileError(path, None, f"cannot read ({exc})") from None
    if not isinstance(table, dict):
        raise DataFileError(path, "quick_stability", "table missing (notebook 04's quick-mode run sizes)")
    out = {}
    for field, lo in _QUICK_STABILITY.items():
        v = table.get(field)
        if not isinstance(v, int) or isinstance(v, bool) or v < lo:
            raise DataFileError(path, f"quick_stability.{field}", f"must be an integer >= {lo}, got {v!r}")
        out[field] = v
    return out


def stability_sizes(params: Mapping[str, Any], n_par: int) -> dict[str, int]:
    """Notebook 04's grid of Fig. 13 and the perturbations of its sensitivity table.

    Parameters
    ----------
    params : mapping
        The checked parameters of notebook 04 (``quick``, ``map_n_speeds``, ``map_n_conicities``).
    n_par : int
        The perturbations of std(ζ_par) of the model's index settings (full mode).

    Returns
    -------
    dict
        ``map_n_speeds``, ``map_n_conicities``, ``sensitivity_n_par``: the parameters and
        ``n_par`` in the full mode; in quick mode the values of :func:`load_quick_stability`,
        whatever the parameters say.
    """
    if params.get("quick"):
        return load_quick_stability()
    return {"map_n_speeds": int(params["map_n_speeds"]), "map_n_conicities": int(params["map_n_conicities"]),
            "sensitivity_n_par": int(n_par)}
