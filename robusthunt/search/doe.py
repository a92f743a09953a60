"""The design search of Section 2.3 (Fig. 2): N random designs, sequential filtering.

Every design is drawn in the Table 2 box (``robusthunt/data/paper/design_space.csv``); the four indices of
Table 1 are computed one after the other, and an index is computed **only for the designs
that passed all the previous ones** (Fig. 2).  The default order puts the cheap indices
first — ζ_low and ζ_norm (one eigen-solve each), std(ζ_λ) (26), std(ζ_par) (1000) —
since the set of passing designs does not depend on the order (each design passes when
it passes all four ranges, whatever order they are checked in).

Exact early rejection of std(ζ_par).  By default ``std_par`` is computed with
``reject_above = thresholds['std_par'].max`` (:meth:`robusthunt.analysis.indices.Evaluator.std_par`):
a design stops as soon as the sum of squared deviations of the perturbed ζ seen so far
*proves* that its std over all 1000 perturbations exceeds the threshold (the full sum
about the full mean can only be larger).  This cannot change any pass/fail verdict, nor
the std of any design that passes; only for designs that fail at ``std_par`` is the stored
value then a lower bound (and ``std_par_n < 1000`` says so).  ``early_reject=False``
computes the full std for every design that reaches the stage.

Results (one row per drawn design, in draw order): ``design_id, kpx, kpy, csx, csy,
kncsx, kncsy`` (paper units: kN/mm, kN s/m), the four indices (NaN where skipped, or where
no mode fits the hunting rule — NaN never passes), ``std_par_n`` (perturbed designs
evaluated; <NA> where skipped), ``failed_at`` (the index at which the design failed, ``""``
if it passed) and ``passed``.  The run's full configuration is stored as JSON in the
parquet schema metadata under the key ``robusthunt``.

The configuration of a search (the design sample, :class:`~robusthunt.search.searchsetup.SearchSetup`)
is :mod:`robusthunt.search.searchsetup`.  Long runs are written in chunks of designs under
``<out>.run/`` (each chunk atomically: temporary file, then :func:`os.replace`), and can be
resumed; see :func:`run`.
"""
from __future__ import annotations

import functools
import math
import os
import threading
import time
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..analysis.designspace import PAPER_N_SETS, PAPER_SEED
from ..analysis.indices import Evaluator, IndexSettings
from ..analysis.models import Setup
from ..errors import DoeError
from ..model import eigen
from ..names import INDEX_NAMES, PARAMETER_NAMES
from .discrete import condition_designs, condition_results  # noqa: F401 (aliases)
from .rundir import (  # noqa: F401 (aliases: robusthunt.doe is the search's interface)
    COLUMNS,
    METADATA_KEY,
    RUN_KEY,
    ConfigMismatchError,
    CorruptFileError,
    RunDirectory,
    config_differences,
    load_results,
    run_dir_for,
)
from .searchsetup import DEFAULT_CHUNK, INDEX_COLUMNS, SearchSetup, _positive_int, make_setup
from .sequential import check_order, sequential_filter, stage_counts  # noqa: F401 (aliases)

# --------------------------------------------------------------------------- one chunk

# One chunk at a time per process: the kernels already use every numba thread, and Dask
# workers with several threads would otherwise oversubscribe the cores.
_KERNEL_LOCK = threading.Lock()


@functools.lru_cache(maxsize=4)
def _evaluator_of(model: Setup, solver: str):
    """The evaluator of one model with its Table 1, cached by their values (never "the current model")."""
    return Evaluator(model, solver)


def _evaluator(setup: SearchSetup):
    return _evaluator_of(setup.model, setup.solver)


def evaluate_chunk(setup: SearchSetup, start: int, stop: int, numba_threads: int | None = None) -> pd.DataFrame:
    """Sequential filtering (Fig. 2) of designs ``start ≤ design_id < stop`` → results rows.

    Each index is computed, in ``setup.order``, for the designs that passed all earlier
    ones.  The arithmetic of each design does not depend on the chunk, the thread count or
    the machine, so any split of the designs gives the same rows bit for bit.

    Parameters
    ----------
    setup : SearchSetup
        The search's configuration.
    start : int
        First design id of the chunk.
    stop : int
        One past the last design id.
    numba_threads : int | None, default None
        Numba threads to use; ``None`` leaves the setting alone.

    Returns
    -------
    pd.DataFrame
        The results rows of the chunk (module docstring).
    """
    designs = setup.designs()[start:stop]
    with _KERNEL_LOCK:
        if numba_threads is not None:
            import numba
            numba.set_num_threads(min(int(numba_threads), numba.config.NUMBA_NUM_THREADS))
        return filter_designs(designs, setup, design_ids=np.arange(start, stop))


def filter_designs(designs: np.ndarray, setup: SearchSetup, design_ids: Iterable[int] | None = None, *,
                   evaluator: Evaluator | None = None) -> pd.DataFrame:
    """Sequential filtering (Fig. 2) of given (n, 6) designs (paper units) → results table.

    Parameters
    ----------
    designs : np.ndarray
        Designs, shape (n, 6), paper units.
    setup : SearchSetup
        The search's configuration (thresholds, order, model).
    design_ids : Iterable[int] | None, default None
        Ids of the designs; ``None`` for ``0 .. n-1``.
    evaluator : Evaluator | None, default None
        Computes the indices instead of the evaluator of ``setup.model`` (e.g. a reading of a
        convention, :mod:`robusthunt.forensics.readings`); ``setup`` still gives the thresholds
        and the order.

    Returns
    -------
    pd.DataFrame
        The results table (module docstring), one row per design.
    """
    d = np.asarray(designs, float)
    n = len(d)
    ev = evaluator if evaluator is not None else _evaluator(setup)
    values = np.full((n, len(INDEX_NAMES)), np.nan)  # NaN: not computed (never passes)
    n_used = np.zeros(n, dtype=np.int64)
    reached_par = np.zeros(n, dtype=bool)
    import numba
    # dynamic scheduling of the prange loops (designs differ in cost); results unchanged
    with numba.parallel_chunksize(1):
        for name in setup.order:
            # the designs that passed every stage computed so far reach this one
            alive = np.flatnonzero(sequential_filter(values, setup.thresholds, setup.order).reached(name))
            if len(alive) == 0:
                break
            sub = d[alive]
            if name == "std_par":
                limit = setup.thresholds["std_par"].max if setup.early_reject else math.inf
                v, used = ev.std_par(sub, reject_above=limit)
                n_used[alive] = used
                reached_par[alive] = True
            else:
                v = ev.compute(name, sub)
            values[alive, INDEX_NAMES.index(name)] = v
    stages = sequential_filter(values, setup.thresholds, setup.order)
    ids = np.arange(n) if design_ids is None else np.asarray(list(design_ids), dtype=np.int64)
    df = pd.DataFrame({"design_id": ids.astype(np.int64)})
    for j, col in enumerate(PARAMETER_NAMES):
        df[col] = d[:, j]
    for name in INDEX_COLUMNS:
        df[name] = values[:, INDEX_NAMES.index(name)]
    df["std_par_n"] = pd.array(np.where(reached_par, n_used, 0), dtype="Int64")
    df.loc[~reached_par, "std_par_n"] = pd.NA
    df["failed_at"] = stages.failed_at.astype(str)
    df["passed"] = stages.passed
    return df


# --------------------------------------------------------------------------- running

class _Progress:
    """tqdm bar: designs done, designs/s, ETA, designs that passed each stage so far."""

    def __init__(self, total: int, done_df: list[pd.DataFrame], order, enabled: bool):
        self.order = order
        self.passed = {name: 0 for name in order}
        self.bar = None
        if enabled:
            from tqdm.auto import tqdm
            done = sum(len(d) for d in done_df)
            self.bar = tqdm(total=total, initial=done, unit="design", desc="design search", smoothing=0.1)
        for d in done_df:
            self._count(d)
        self._show()

    def _count(self, df):
        s = stage_counts(df, self.order)
        for name, p in zip(s["stage"], s["passed"]):
            self.passed[name] += int(p)

    def _show(self):
        if self.bar is not None:
            self.bar.set_postfix_str(" > ".join(f"{k} {v}" for k, v in self.passed.items()), refresh=False)

    def update(self, df):
        self._count(df)
        if self.bar is not None:
            self._show()
            self.bar.update(len(df))

    def close(self):
        if self.bar is not None:
            self.bar.close()


def run(n_sets: int = PAPER_N_SETS, seed: int = PAPER_SEED, out: str | Path | None = None, resume: bool = False,
        workers: int | None = None, thresholds=None, order: Sequence[str] | None = None,
        method: str = "random", scheduler: str | Any | None = None, dask_local: bool = False,
        chunk_size: int = DEFAULT_CHUNK, progress: bool = True, early_reject: bool = True,
        keep_chunks: bool = False, setup: Setup | None = None, solver: str = eigen.DEFAULT_SOLVER, *,
        settings: IndexSettings | None = None) -> pd.DataFrame:
    """Run the design search of Section 2.3 / Fig. 2 → the results table (see module docstring).

    Parameters
    ----------
    n_sets : int, default PAPER_N_SETS
        number of random designs (the paper: 50,000).
    seed : int, default PAPER_SEED
        seed of the design sample (:func:`sample`).
    out : str | Path | None, default None
        results parquet file; chunks go to ``<out>.run/`` and are deleted once the
        file is written (unless ``keep_chunks``).  ``None``: keep everything in memory.
    resume : bool, default False
        continue an interrupted run with the same configuration (finished chunks
        are checked and reused; a different configuration is refused with
        :class:`ConfigMismatchError`, a corrupt file with :class:`CorruptFileError`).
        Without ``resume``, an existing run directory is refused.
    workers : int | None, default None
        numba threads (``numba.set_num_threads``); with ``dask_local`` the number
        of worker processes.  Default: all cores.
    thresholds : Thresholds, Mapping or None
        :class:`~robusthunt.analysis.thresholds.Thresholds` of the search, or overrides of the ranges of
        ``setup.thresholds`` (Table 1) ``{"zeta_norm": (-0.25, -0.15)}``; ``None`` for ``setup.thresholds``.
    order : Sequence[str] | None, default None
        evaluation order of the four indices (default :data:`INDEX_ORDER`).
    method : str, default 'random'
        ``random`` (the paper's), ``lhs`` or ``sobol``.
    scheduler : str, distributed.Client or None
        Address of a running dask.distributed scheduler (or a ``Client``): chunks of designs are evaluated
        there.
    dask_local : bool, default False
        Start a dask ``LocalCluster`` of ``workers`` single-threaded processes.
    chunk_size : int, default DEFAULT_CHUNK
        designs per chunk (the unit of checkpointing and of Dask tasks).
    progress : bool, default True
        show a tqdm bar.
    early_reject : bool, default True
        the exact early rejection of ``std_par`` (module docstring).
    keep_chunks : bool, default False
        Keep the chunk files of ``<out>.run/`` after the results file is written.
    setup : Setup | None, default None
        the model (:class:`robusthunt.models.Setup`: vehicle, hunting rule, index
        settings, Table 1); ``None`` for the default model (:func:`robusthunt.model.setup.resolve`).
    solver : str, default eigen.DEFAULT_SOLVER
        eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).
    settings : IndexSettings | None, default None
        index sampling settings replacing ``setup.settings`` (e.g. fewer std_par samples).

    Returns
    -------
    results : pandas.DataFrame
        The results table, rows in ``design_id`` order; ``df.attrs["robusthunt"]`` holds the
        configuration.  The rows are the same bit for bit whatever ``workers`` and
        ``chunk_size``, with or without interruptions and resumes, locally or on Dask.
        An existing results file ``out`` is replaced (atomically) by a fresh run.

    Examples
    --------
    A small search of the default model (200 designs, 50 perturbations for std(ζ_par)):

    >>> import robusthunt as rh
    >>> from robusthunt.search import doe
    >>> setup = rh.load()
    >>> setup = setup.replace(settings=setup.settings.replace(n_par=50))
    >>> res = doe.run(n_sets=200, seed=1, setup=setup, progress=False)
    >>> int(res["passed"].sum()), res["failed_at"].value_counts().to_dict()
    (50, {'zeta_norm': 136, '': 50, 'std_par': 12, 'std_lambda': 2})
    """
    if scheduler is not None and dask_local:
        raise DoeError("scheduler and dask_local: give one or the other")
    if workers is not None:
        workers = _positive_int(workers, "workers")
    search = make_setup(n_sets, seed, thresholds, order, method, early_reject, chunk_size, setup=setup,
                        solver=solver, settings=settings)
    files = RunDirectory(out, search)
    complete = files.completed(resume)
    if complete is not None:
        return complete
    done = files.open(resume)
    chunks = search.chunks()
    todo = [i for i in range(len(chunks)) if i not in done]
    bar = _Progress(search.n_sets, [done[i] for i in sorted(done)], search.order, progress)
    t0 = time.perf_counter()

    def finish(i: int, df: pd.DataFrame) -> None:
        files.write_chunk(i, df)
        done[i] = df
        bar.update(df)

    try:
        if todo and (scheduler is not None or dask_local):
            _run_dask(search, chunks, todo, finish, scheduler, dask_local, workers)
        else:
            if workers is not None:
                import numba
                numba.set_num_threads(min(workers, numba.config.NUMBA_NUM_THREADS))
            for i in todo:
                finish(i, evaluate_chunk(search, *chunks[i]))
    finally:
        bar.close()
    elapsed = time.perf_counter() - t0

    df = pd.concat([done[i] for i in range(len(chunks))], ignore_index=True)
    df["std_par_n"] = df["std_par_n"].astype("Int64")
    run_info = {"elapsed_s_this_session": round(elapsed, 3), "chunks_computed_this_session": len(todo),
                "chunks_resumed": len(chunks) - len(todo),
                "stages": stage_counts(df, search.order).to_dict(orient="records")}
    files.finalise(df, run_info, keep_chunks)
    df.attrs["robusthunt"] = {**search.config(), "run": run_info}
    return df


def _run_dask(setup: SearchSetup, chunks, todo, finish, scheduler, dask_local: bool, workers: int | None) -> None:
    """Evaluate the chunks ``todo`` as Dask tasks (one task = one chunk of designs)."""
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if dask_local:
        n = workers if workers is not None else (os.cpu_count() or 1)
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
        client, own_client = Client(cluster), True
        threads = 1  # one process per core, each single-threaded
    elif isinstance(scheduler, Client):
        client, own_client = scheduler, False
        threads = workers
    else:
        try:
            client, own_client = Client(scheduler, timeout="20s"), True
        except (OSError, TimeoutError, ValueError) as exc:
            raise DoeError(f"scheduler: cannot connect to {scheduler!r} ({exc})") from None
        threads = workers
    try:
        remote_setup = client.scatter(setup, broadcast=True)
        futures = {client.submit(evaluate_chunk, remote_setup, *chunks[i], threads, pure=False,
                                 key=f"doe-chunk-{setup.key()}-{i}"): i
                   for i in todo}
        for fut in as_completed(futures):
            finish(futures[fut], fut.result())
    finally:
        if own_client:
            client.close()
        if cluster is not None:
            cluster.close()
