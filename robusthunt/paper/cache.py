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
from ..analysis.models import Setup
from ..analysis.thresholds import Thresholds
from ..artefacts import computed, shipped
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


def cached_search(n_sets: int, seed: int, thresholds: Thresholds, results_dir: str | Path | None = None,
                  method: str = "random", workers: int | None = None, progress: bool = True,
                  setup: Setup | None = None) -> SearchResult:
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

    Returns
    -------
    SearchResult
        From ``results_dir/doe-<key>.parquet`` if present; else from the shipped results
        of the same key (``data/shipped/``, :mod:`robusthunt.artefacts.shipped`, sha256-verified);
        else from a stored or shipped run of the same configuration but *wider*
        thresholds, refiltered (:func:`refilter`); else computed with
        :func:`robusthunt.search.doe.run` (progress shown, resumable) and stored.
    """
    results_dir = Path(results_dir) if results_dir is not None else paths.RESULTS
    search = searchsetup.make_setup(n_sets=n_sets, seed=seed, thresholds=thresholds, method=method, setup=setup)
    want = search.config()
    path = results_dir / f"doe-{search.key()}.parquet"
    found = computed.find("doe", search.key(), results_dir)
    if found is not None:
        df, info = doe.load_results(found[0])
        return SearchResult(df, info, found[0], "cache" if found[1] == "cache" else "shipped (data/shipped/)",
                            _elapsed(info))
    wide = _wider_run(results_dir, want)
    if wide is not None:
        df, info = doe.load_results(wide)
        identical = all(_same(info["thresholds"][i], want["thresholds"][i]) for i in INDEX_NAMES)
        df = refilter(df, thresholds, search.order)
        run = {**info.get("run", {}), "stages": stage_counts(df, search.order).to_dict(orient="records")}
        info = {**info, "thresholds": want["thresholds"], "order": want["order"], "run": run}
        source = "cache" if identical else "cache (refiltered from a run with wider thresholds)"
        return SearchResult(df, info, wide, source, _elapsed(info))
    t0 = time.perf_counter()
    doe.run(n_sets=n_sets, seed=seed, out=path, thresholds=thresholds, method=method, workers=workers,
            progress=progress, resume=doe.run_dir_for(path).exists(), setup=setup)
    wall = time.perf_counter() - t0
    df, info = doe.load_results(path)
    return SearchResult(df, info, path, "computed", wall)
