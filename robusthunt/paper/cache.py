"""The design-search cache: a search of Section 2.3 is stored once and reused.

The search is stored in ``data/results/doe-<key>.parquet``, ``<key>`` being the hash of
its configuration (:meth:`robusthunt.search.searchsetup.SearchSetup.key`).  A run whose thresholds are
all inside those of a stored run of the same designs is answered from it by
:func:`refilter`, which redoes the sequential filter of Fig. 2 on the stored values, so
that the answer equals a fresh run at the narrower thresholds.
"""
from __future__ import annotations

import dataclasses
import json
import math
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..analysis import models, table3
from ..analysis.designspace import PAPER_N_SETS
from ..analysis.models import Setup
from ..analysis.thresholds import Thresholds
from ..artefacts import computed, measurements, shipped
from ..names import INDEX_NAMES
from ..search import doe, searchsetup
from ..search.sequential import sequential_filter, stage_counts
from ..store import METADATA_KEY

#: configuration fields that may differ between a stored run and the one asked for
#: (thresholds: refiltered; the rest: bookkeeping that does not change any row).  The
#: evaluation order must be the same: it decides which indices were computed.
_REFILTERABLE = ("thresholds", "chunk_size", "std_par_early_reject", "provenance")


def _stored_config(path: Path) -> dict | None:
    import pyarrow.parquet as pq
    try:
        meta = pq.read_schema(path).metadata or {}
        return json.loads(meta[METADATA_KEY])
    except Exception:  # noqa: BLE001 - an unreadable file is simply not a candidate
        return None


def _contains(wide: Sequence, narrow: Sequence) -> bool:
    """Whether threshold [min, max] ``narrow`` lies inside ``wide`` (None = unbounded)."""
    wlo, whi = (-math.inf if wide[2] is None else wide[2]), (math.inf if wide[3] is None else wide[3])
    nlo, nhi = (-math.inf if narrow[2] is None else narrow[2]), (math.inf if narrow[3] is None else narrow[3])
    return tuple(wide[:2]) == tuple(narrow[:2]) and wlo <= nlo and nhi <= whi


def refilter(df: pd.DataFrame, thresholds: Thresholds, order: Sequence[str] | None = None) -> pd.DataFrame:
    """The sequential filter of Fig. 2 redone on stored results at narrower thresholds.

    Valid only when every range of ``thresholds`` lies inside the ranges the results were
    computed with: a design that failed a stage there fails here too (at that stage or an
    earlier one), and every index a fresh run would compute is stored.  In evaluation
    ``order`` (default :data:`robusthunt.names.INDEX_ORDER`) each design fails at the first
    index outside its range (``failed_at``); the indices after that stage, which a fresh
    run never computes, become NaN (``std_par_n``: <NA>); the decision is
    :func:`robusthunt.search.sequential.sequential_filter`'s.  ``passed``, ``failed_at`` and
    the stage counts then equal those of a fresh run.  One difference remains by design:
    a design that now fails at ``std_par`` keeps the value computed under the wider limit
    (a fresh run with early rejection may stop sooner, see :mod:`robusthunt.search.doe`); both
    exceed the narrower limit.

    Parameters
    ----------
    df : pd.DataFrame
        Stored search results.
    thresholds : Thresholds
        The narrower thresholds.
    order : Sequence[str] | None, default None
        The search's evaluation order.

    Returns
    -------
    pd.DataFrame
        The refiltered results.
    """
    stages = sequential_filter(df[list(INDEX_NAMES)].to_numpy(float), thresholds, order)
    out = df.copy()
    for name in stages.order:
        out.loc[~stages.reached(name), name] = np.nan
    out.loc[~stages.reached("std_par"), "std_par_n"] = pd.NA
    out["failed_at"] = stages.failed_at.astype(str)
    out["passed"] = stages.passed
    return out


@dataclasses.dataclass
class SearchResult:
    """A design search (all drawn designs) and where it came from.

    Parameters
    ----------
    results : pd.DataFrame
        One row per drawn design (:data:`robusthunt.search.doe.COLUMNS`).
    config : dict
        The configuration; for a refiltered run, its thresholds and stage counts are those asked for.
    path : Path
        The parquet file the results came from.
    source : str
        ``"cache"``, ``"cache (refiltered from a run with wider thresholds)"`` or ``"computed"``.
    elapsed_s : float
        Wall time of the search when it was computed, s.
    """

    results: pd.DataFrame
    config: dict
    path: Path
    source: str
    elapsed_s: float

    @property
    def passed(self) -> pd.DataFrame:
        """The designs that passed every threshold of Table 1."""
        return self.results[self.results["passed"].astype(bool)].reset_index(drop=True)


def _elapsed(info: dict) -> float:
    return float(info.get("run", {}).get("elapsed_s_this_session", math.nan))


def _same(a, b) -> bool:
    return json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)


def _wider_run(results_dir: Path, want: dict) -> Path | None:
    """A stored run of the same designs whose thresholds all contain those of ``want``.

    The runs in ``results_dir`` are looked at first, then the shipped results
    (``data/shipped/``, each verified against its sha256 before use).
    """
    local = sorted(results_dir.glob("*.parquet")) if results_dir.is_dir() else []
    for cand in [*local, *shipped.verified_files()]:
        cfg = _stored_config(cand)
        if not cfg or not isinstance(cfg.get("thresholds"), dict):
            continue
        if all(_same(cfg.get(k), want.get(k)) for k in want if k not in _REFILTERABLE) and all(
                _contains(cfg["thresholds"][i], want["thresholds"][i]) for i in INDEX_NAMES):
            return cand
    return None


#: what a plan does: answer from the stored search of this configuration, re-filter a stored one
#: with wider thresholds, or run a new search
STORED, REFILTER, NEW = "stored", "refilter", "new"


@dataclasses.dataclass(frozen=True)
class SearchPlan:
    """What :func:`cached_search` will do for a configuration, found before anything is solved.

    Parameters
    ----------
    action : str
        :data:`STORED`, :data:`REFILTER` or :data:`NEW`.
    n_sets : int
        Designs of the search.
    path : Path
        The stored file that answers it (:data:`STORED`, :data:`REFILTER`), or the file a new
        search writes (:data:`NEW`).
    source : str
        For a stored file, where it lies: ``"cache"`` (``data/results/``) or ``"shipped"``.
    estimate_s : float or None
        For a new search: the expected wall time, s (:func:`search_estimate`).
    basis : str
        What the estimate is scaled from (a measurement of ``data/measurements.toml``).
    """

    action: str
    n_sets: int
    path: Path
    source: str = ""
    estimate_s: float | None = None
    basis: str = ""

    @property
    def needs_permission(self) -> bool:
        """Whether the plan is a new search of the paper's size or more (:data:`PAPER_N_SETS`).

        Returns
        -------
        bool
            True when :func:`robusthunt.paper.params.search_guard` asks for ``allow_new_search``.
        """
        return self.action == NEW and self.n_sets >= PAPER_N_SETS

    def message(self) -> str:
        """The plan in one line, for the terminal and the notebook.

        Returns
        -------
        str
            What is read, re-filtered or run, and how long a new search should take.
        """
        if self.action == STORED:
            where = "shipped results" if self.source == "shipped" else "search cache"
            return (f"design search: reads the stored search of this configuration ({where}: {self.path.name}); "
                    "no eigenvalue is solved")
        if self.action == REFILTER:
            return (f"design search: re-filters the stored search {self.path.name} at this run's thresholds "
                    "(they lie inside its own); no eigenvalue is solved, a few seconds")
        when = "" if self.estimate_s is None else f", about {measurements.duration(self.estimate_s)} ({self.basis})"
        return f"design search: runs a NEW search of {self.n_sets:,} designs{when}, into {self.path}"


def search_estimate(n_sets: int, model: str, rows: Sequence[dict] | None = None) -> tuple[float, str] | None:
    """Expected wall time of a new search: the newest measured paper-size search, scaled to ``n_sets``.

    The measurements are those of ``data/measurements.toml`` whose ``what`` starts with
    ``"paper-size search,"`` (a search that ran, not a projection); one that names ``model``
    (``"<model> model"``) is preferred.  The time is taken as proportional to the number of
    designs (each design costs about the same, :mod:`robusthunt.search.doe`).

    Parameters
    ----------
    n_sets : int
        Designs of the new search.
    model : str
        The model's name.
    rows : sequence of dict, optional
        The measurements (default :func:`robusthunt.artefacts.measurements.load`).

    Returns
    -------
    (float, str) or None
        Seconds and the measurement in words; ``None`` when nothing was measured.
    """
    rows = [r for r in (rows if rows is not None else measurements.load())
            if str(r["what"]).startswith("paper-size search,")]
    if not rows:
        return None
    named = [r for r in rows if f"{model} model" in str(r["what"])]
    pool = named or rows
    r = max(range(len(pool)), key=lambda i: (str(pool[i]["date"]), i))   # newest, the later one on a tie
    r = pool[r]
    seconds = float(r["seconds"]) * n_sets / PAPER_N_SETS
    what = str(r["what"]).split(" (")[0]
    return seconds, f"data/measurements.toml: {what}, {measurements.duration(r['seconds'])} on {r['date']}"


def plan_search(n_sets: int, seed: int, thresholds: Thresholds, results_dir: str | Path | None = None,
                method: str = "random", setup: Setup | None = None) -> SearchPlan:
    """What :func:`cached_search` will do for these arguments; reads file metadata only.

    Parameters
    ----------
    n_sets, seed : int
        Designs drawn and their seed.
    thresholds : Thresholds
        Table 1 ranges of the search.
    results_dir : path, optional
        The cache folder (default ``data/results``).
    method : str, default 'random'
        Sampling method.
    setup : robusthunt.models.Setup, optional
        The model; default the default model.

    Returns
    -------
    SearchPlan
        In :func:`cached_search`'s order: the stored search of this configuration (cache,
        then shipped), else a stored or shipped one with wider thresholds (re-filtered),
        else a new search (with its :func:`search_estimate`).
    """
    results_dir = Path(results_dir) if results_dir is not None else paths.RESULTS
    search = searchsetup.make_setup(n_sets=n_sets, seed=seed, thresholds=thresholds, method=method, setup=setup)
    found = computed.find("doe", search.key(), results_dir)
    if found is not None:
        return SearchPlan(STORED, n_sets, found[0], "cache" if found[1] == "cache" else "shipped")
    wide = _wider_run(results_dir, search.config())
    if wide is not None:
        return SearchPlan(REFILTER, n_sets, wide, "shipped" if wide.parent != results_dir else "cache")
    estimate = search_estimate(n_sets, models.resolve(setup).name)
    return SearchPlan(NEW, n_sets, results_dir / f"doe-{search.key()}.parquet", "",
                      *(estimate if estimate is not None else (None, "")))


def cached_search(n_sets: int, seed: int, thresholds: Thresholds, results_dir: str | Path | None = None,
                  method: str = "random", workers: int | None = None, progress: bool = True,
                  setup: Setup | None = None, announce: bool = True) -> SearchResult:
    """The design search of Section 2.3, from ``results_dir`` if it was run before.

    Parameters
    ----------
    n_sets : int
        Designs drawn (:func:`robusthunt.search.searchsetup.sample`).
    seed : int
        Seed of the designs.
    thresholds : Thresholds
        Table 1 ranges of the search.
    results_dir : path, optional
        The cache folder (default ``data/results``).
    method : str, default 'random'
        Sampling method.
    workers : int | None, default None
        Passed to :func:`robusthunt.search.doe.run` when the search has to be run.
    progress : bool, default True
        Passed to :func:`robusthunt.search.doe.run` when the search has to be run.
    setup : robusthunt.models.Setup, optional
        The model searched with; default the default model read from its files now.
    announce : bool, default True
        Print the plan (:meth:`SearchPlan.message`) before anything is read or solved (a
        notebook's output says it; ``robusthunt.cli.rerun`` has printed it already).

    Returns
    -------
    SearchResult
        As :func:`plan_search` finds it: from ``results_dir/doe-<key>.parquet`` if present;
        else from the shipped results of the same key (``data/shipped/``,
        :mod:`robusthunt.artefacts.shipped`, sha256-verified); else from a stored or shipped
        run of the same configuration but *wider* thresholds, refiltered (:func:`refilter`);
        else computed with :func:`robusthunt.search.doe.run` (progress shown, resumable) and stored.
    """
    plan = plan_search(n_sets, seed, thresholds, results_dir, method, setup)
    if announce:
        print(plan.message(), flush=True)
    search = searchsetup.make_setup(n_sets=n_sets, seed=seed, thresholds=thresholds, method=method, setup=setup)
    want = search.config()
    if plan.action == STORED:
        df, info = doe.load_results(plan.path)
        return SearchResult(df, info, plan.path, "cache" if plan.source == "cache" else "shipped (data/shipped/)",
                            _elapsed(info))
    if plan.action == REFILTER:
        df, info = doe.load_results(plan.path)
        identical = all(_same(info["thresholds"][i], want["thresholds"][i]) for i in INDEX_NAMES)
        df = refilter(df, thresholds, search.order)
        run = {**info.get("run", {}), "stages": stage_counts(df, search.order).to_dict(orient="records")}
        info = {**info, "thresholds": want["thresholds"], "order": want["order"], "run": run}
        source = "cache" if identical else "cache (refiltered from a run with wider thresholds)"
        return SearchResult(df, info, plan.path, source, _elapsed(info))
    path = plan.path
    t0 = time.perf_counter()
    doe.run(n_sets=n_sets, seed=seed, out=path, thresholds=thresholds, method=method, workers=workers,
            progress=progress, resume=doe.run_dir_for(path).exists(), setup=setup)
    wall = time.perf_counter() - t0
    df, info = doe.load_results(path)
    return SearchResult(df, info, path, "computed", wall)


def cached_table3(published: pd.DataFrame | None = None, setup: Setup | None = None,
                  results_dir: str | Path | None = None) -> pd.DataFrame:
    """Our four indices of the typical sets (:func:`robusthunt.analysis.table3.compute`), computed once.

    Stored as the computed table ``table3`` (:func:`robusthunt.artefacts.computed.cached_table`:
    ``data/results/`` or ``data/shipped/``, keyed by :func:`robusthunt.key.artefact_key` of the
    sets' names and designs and the model's search values), so that notebooks 03 and 04 and
    a re-run with other thresholds or conditions read it instead of solving it again (their
    inputs, the published designs and the model, are the same).

    Parameters
    ----------
    published : pandas.DataFrame, optional
        The published Table 3 (:func:`robusthunt.analysis.table3.load_published`, the default).
    setup : robusthunt.models.Setup, optional
        The model; ``None`` for the default model.
    results_dir : path, optional
        The cache folder (default ``data/results``).

    Returns
    -------
    pandas.DataFrame
        As :func:`robusthunt.analysis.table3.compute` returns it: one row per set (index: set name).
    """
    published = published if published is not None else table3.load_published()
    spec = {"sets": [str(s) for s in published["set"]], "designs": table3.designs(published).tolist()}

    def compute() -> pd.DataFrame:
        ours = table3.compute(published, setup)
        return ours.rename_axis(_SET).reset_index()

    df, _ = computed.cached_table("table3", spec, compute, results_dir, setup)
    return df.set_index(_SET).rename_axis(None)


_SET = "set"
