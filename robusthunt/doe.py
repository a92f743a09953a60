"""The design search of Section 2.3 (Fig. 2): N random designs, sequential filtering.

Every design is drawn in the Table 2 box (``data/design_space.csv``); the four indices of
Table 1 are computed one after the other, and an index is computed **only for the designs
that passed all the previous ones** (Fig. 2).  The default order puts the cheap indices
first — ζ_low and ζ_norm (one eigen-solve each), std(ζ_λ) (26), std(ζ_par) (1000) —
since the set of passing designs does not depend on the order (each design passes when
it passes all four ranges, whatever order they are checked in).

Exact early rejection of std(ζ_par).  By default ``std_par`` is computed with
``reject_above = thresholds['std_par'].max`` (:meth:`robusthunt.indices.Evaluator.std_par`):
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

Long runs are written in chunks of designs under ``<out>.run/`` (each chunk atomically:
temporary file, then :func:`os.replace`), and can be resumed; see :func:`run`.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import threading
import time
import warnings
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from . import __version__, modes, paths, units
from .designspace import DesignSpace, load_design_space
from .indices import IndexSettings, evaluator, load_index_settings
from .thresholds import Thresholds, load_conditions, load_thresholds
from .vehicle import Vehicle, load_vehicle

INDEX_ORDER: tuple[str, ...] = ("zeta_low", "zeta_norm", "std_lambda", "std_par")
"""Default evaluation order: cheap first (eigen-solves per design: 1, 1, 26, 1000)."""
INDEX_COLUMNS: tuple[str, ...] = ("zeta_low", "zeta_norm", "std_lambda", "std_par")
COLUMNS: tuple[str, ...] = ("design_id", *units.DESIGN_COLUMNS, *INDEX_COLUMNS, "std_par_n", "failed_at", "passed")
METHODS = ("random", "lhs", "sobol")
METADATA_KEY = b"robusthunt"
RUN_KEY = b"robusthunt_run"
DEFAULT_CHUNK = 250


class DoeError(ValueError):
    """A bad argument or state of a design search (the message says what and where)."""


class ConfigMismatchError(DoeError):
    """Resuming with a configuration different from the one the files were written with."""


class CorruptFileError(DoeError):
    """A results chunk or results file that cannot be read or does not fit the run."""

    def __init__(self, path, message: str):
        self.path = str(path)
        super().__init__(f"{path}: {message}")


# --------------------------------------------------------------------------- sampling

def sample(n: int, seed: int, method: str = "random", space: DesignSpace | None = None) -> np.ndarray:
    """N designs in the Table 2 box → (n, 6) in the paper's units (kN/mm, kN s/m).

    ``random`` (the paper's, Section 2.3): ``numpy.random.default_rng(seed).uniform`` on
    [0, 1)^6, row by row, scaled by :meth:`DesignSpace.scale`.  ``lhs`` and ``sobol``:
    :class:`scipy.stats.qmc.LatinHypercube` / scrambled :class:`scipy.stats.qmc.Sobol`
    with ``rng=seed`` (space-filling alternatives).  The first k rows do not depend on n
    for ``random`` and ``sobol``; for ``lhs`` they do.
    """
    n = _positive_int(n, "n_sets")
    seed = _seed(seed)
    space = space if space is not None else load_design_space()
    if method == "random":
        u = np.random.default_rng(seed).uniform(size=(n, 6))
    elif method in ("lhs", "sobol"):
        from scipy.stats import qmc
        if method == "lhs":
            u = qmc.LatinHypercube(d=6, rng=seed).random(n)
        else:
            with warnings.catch_warnings():  # "balance properties ... n not a power of 2"
                warnings.simplefilter("ignore", UserWarning)
                u = qmc.Sobol(d=6, scramble=True, rng=seed).random(n)
    else:
        raise DoeError(f"method: must be one of {METHODS}, got {method!r}")
    return space.scale(u)


def _positive_int(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise DoeError(f"{name}: must be a positive integer, got {value!r}")
    return int(value)


def _seed(value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise DoeError(f"seed: must be a non-negative integer, got {value!r}")
    return int(value)


def check_order(order: Sequence[str] | None) -> tuple[str, ...]:
    """The evaluation order: a permutation of the four Table 1 indices (default :data:`INDEX_ORDER`)."""
    if order is None:
        return INDEX_ORDER
    if isinstance(order, str):
        order = [s.strip() for s in order.split(",") if s.strip()]
    order = tuple(order)
    unknown = [o for o in order if o not in INDEX_ORDER]
    if unknown:
        raise DoeError(f"order: unknown index {unknown[0]!r}; known: {', '.join(INDEX_ORDER)}")
    if sorted(order) != sorted(INDEX_ORDER):
        raise DoeError(f"order: must name each of {', '.join(INDEX_ORDER)} exactly once, got {', '.join(order)}")
    return order


def resolve_thresholds(thresholds: Thresholds | Mapping[str, tuple[float, float]] | None) -> Thresholds:
    """Table 1, or Table 1 with some ranges overridden (``{"zeta_norm": (-0.25, -0.15)}``)."""
    if isinstance(thresholds, Thresholds):
        return thresholds
    base = load_thresholds()
    if not thresholds:
        return base
    try:
        return base.override({k: (float(lo), float(hi)) for k, (lo, hi) in thresholds.items()})
    except (KeyError, ValueError) as exc:
        raise DoeError(str(exc.args[0]) if exc.args else str(exc)) from None


# --------------------------------------------------------------------------- configuration

@dataclasses.dataclass(frozen=True)
class SearchSetup:
    """Everything that determines the results of a search (and is shipped to workers)."""

    n_sets: int
    seed: int
    method: str
    order: tuple[str, ...]
    thresholds: Thresholds
    early_reject: bool
    chunk_size: int
    vehicle: Vehicle
    rule: modes.HuntingRule
    settings: IndexSettings
    space: DesignSpace

    def config(self) -> dict:
        """The configuration as plain JSON data (stored in the results' metadata)."""
        return {
            "n_sets": self.n_sets,
            "seed": self.seed,
            "method": self.method,
            "order": list(self.order),
            "thresholds": self.thresholds.as_dict(),
            "std_par_early_reject": self.early_reject,
            "chunk_size": self.chunk_size,
            "vehicle_sha256": self.vehicle.sha256,
            "vehicle_source": _relative(self.vehicle.source),
            "hunting_rule": dataclasses.asdict(self.rule),
            "index_settings": dataclasses.asdict(self.settings),
            "design_space": self.space.edges.tolist(),
            "package_version": __version__,
        }

    def key(self) -> str:
        """A short hash of :meth:`config` (written into every chunk)."""
        return hashlib.sha256(json.dumps(self.config(), sort_keys=True).encode()).hexdigest()[:16]

    def designs(self) -> np.ndarray:
        return sample(self.n_sets, self.seed, self.method, self.space)

    def chunks(self) -> list[tuple[int, int]]:
        """(start, stop) design-id ranges of the chunks."""
        return [(s, min(s + self.chunk_size, self.n_sets)) for s in range(0, self.n_sets, self.chunk_size)]


# Fields whose difference is not a reason to refuse a resume (description only).
_IGNORED_FIELDS = ("vehicle_source",)


def _relative(path: str) -> str:
    try:
        return str(Path(path).resolve().relative_to(paths.ROOT))
    except (ValueError, OSError):
        return str(path)


def config_differences(stored: Mapping, current: Mapping) -> list[str]:
    """Human-readable list of the fields in which two configurations differ."""
    out = []
    for k in sorted(set(stored) | set(current)):
        if k in _IGNORED_FIELDS or k == "run":
            continue
        a, b = stored.get(k, "<missing>"), current.get(k, "<missing>")
        if json.dumps(a, sort_keys=True) != json.dumps(b, sort_keys=True):
            if k == "thresholds" and isinstance(a, dict) and isinstance(b, dict):
                for idx in sorted(set(a) | set(b)):
                    if a.get(idx) != b.get(idx):
                        out.append(f"thresholds.{idx}: stored {a.get(idx)} vs now {b.get(idx)}")
            else:
                sa, sb = json.dumps(a), json.dumps(b)
                if len(sa) > 60 or len(sb) > 60:
                    sa, sb = "(differs)", "(differs)"
                out.append(f"{k}: stored {sa} vs now {sb}")
    return out


def make_setup(n_sets: int = 50_000, seed: int = 2023, thresholds=None, order=None, method: str = "random",
               early_reject: bool = True, chunk_size: int = DEFAULT_CHUNK, vehicle: Vehicle | None = None,
               rule: modes.HuntingRule | None = None, settings: IndexSettings | None = None,
               space: DesignSpace | None = None) -> SearchSetup:
    """Validate the arguments of a search and load the defaults from ``data/``."""
    n_sets = _positive_int(n_sets, "n_sets")
    seed = _seed(seed)
    if method not in METHODS:
        raise DoeError(f"method: must be one of {METHODS}, got {method!r}")
    chunk_size = _positive_int(chunk_size, "chunk_size")
    return SearchSetup(n_sets=n_sets, seed=seed, method=method, order=check_order(order),
                       thresholds=resolve_thresholds(thresholds), early_reject=bool(early_reject),
                       chunk_size=chunk_size, vehicle=vehicle if vehicle is not None else load_vehicle(),
                       rule=rule if rule is not None else modes.load_hunting_rule(),
                       settings=settings if settings is not None else load_index_settings(),
                       space=space if space is not None else load_design_space())


# --------------------------------------------------------------------------- one chunk

_EVALUATORS: dict[str, Any] = {}
# One chunk at a time per process: the kernels already use every numba thread, and Dask
# workers with several threads would otherwise oversubscribe the cores.
_KERNEL_LOCK = threading.Lock()


def _evaluator(setup: SearchSetup):
    key = setup.key()
    if key not in _EVALUATORS:
        _EVALUATORS.clear()
        _EVALUATORS[key] = evaluator(setup.vehicle, setup.rule, setup.settings, setup.thresholds)
    return _EVALUATORS[key]


def evaluate_chunk(setup: SearchSetup, start: int, stop: int, numba_threads: int | None = None) -> pd.DataFrame:
    """Sequential filtering (Fig. 2) of designs ``start ≤ design_id < stop`` → results rows.

    Each index is computed, in ``setup.order``, for the designs that passed all earlier
    ones.  The arithmetic of each design does not depend on the chunk, the thread count or
    the machine, so any split of the designs gives the same rows bit for bit.
    """
    designs = setup.designs()[start:stop]
    with _KERNEL_LOCK:
        if numba_threads is not None:
            import numba
            numba.set_num_threads(min(int(numba_threads), numba.config.NUMBA_NUM_THREADS))
        return filter_designs(designs, setup, design_ids=np.arange(start, stop))


def filter_designs(designs: np.ndarray, setup: SearchSetup, design_ids: Iterable[int] | None = None) -> pd.DataFrame:
    """Sequential filtering (Fig. 2) of given (n, 6) designs (paper units) → results table."""
    d = np.asarray(designs, float)
    n = len(d)
    ev = _evaluator(setup)
    values = {name: np.full(n, np.nan) for name in INDEX_COLUMNS}
    n_used = np.zeros(n, dtype=np.int64)
    reached_par = np.zeros(n, dtype=bool)
    failed = np.full(n, "", dtype=object)
    alive = np.arange(n)
    import numba
    # dynamic scheduling of the prange loops (designs differ in cost); results unchanged
    with numba.parallel_chunksize(1):
        for name in setup.order:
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
            values[name][alive] = v
            ok = setup.thresholds[name].passes(v)
            failed[alive[~ok]] = name
            alive = alive[ok]
    ids = np.arange(n) if design_ids is None else np.asarray(list(design_ids), dtype=np.int64)
    df = pd.DataFrame({"design_id": ids.astype(np.int64)})
    for j, col in enumerate(units.DESIGN_COLUMNS):
        df[col] = d[:, j]
    for name in INDEX_COLUMNS:
        df[name] = values[name]
    df["std_par_n"] = pd.array(np.where(reached_par, n_used, 0), dtype="Int64")
    df.loc[~reached_par, "std_par_n"] = pd.NA
    df["failed_at"] = failed.astype(str)
    passed = np.zeros(n, dtype=bool)
    passed[alive] = True
    df["passed"] = passed
    return df


# --------------------------------------------------------------------------- files

def _write_parquet(df: pd.DataFrame, path: Path, metadata: Mapping[bytes, bytes]) -> None:
    """Write atomically: a temporary file next to ``path``, then :func:`os.replace`."""
    table = pa.Table.from_pandas(df, preserve_index=False)
    table = table.replace_schema_metadata({**(table.schema.metadata or {}), **metadata})
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    try:
        pq.write_table(table, tmp)
        with open(tmp, "rb") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _read_parquet(path: Path, what: str) -> tuple[pd.DataFrame, dict]:
    try:
        table = pq.read_table(path)
    except FileNotFoundError:
        raise CorruptFileError(path, f"{what} not found") from None
    except (pa.ArrowException, OSError, ValueError) as exc:
        raise CorruptFileError(path, f"corrupt or unreadable {what} ({type(exc).__name__}: {exc})") from None
    meta = table.schema.metadata or {}
    if METADATA_KEY not in meta:
        raise CorruptFileError(path, f"not a robusthunt {what}: no '{METADATA_KEY.decode()}' metadata")
    try:
        info = json.loads(meta[METADATA_KEY])
        run_info = json.loads(meta[RUN_KEY]) if RUN_KEY in meta else {}
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise CorruptFileError(path, f"metadata '{METADATA_KEY.decode()}' is not valid JSON ({exc})") from None
    df = table.to_pandas()
    missing = [c for c in COLUMNS if c not in df.columns]
    if missing:
        raise CorruptFileError(path, f"{what} lacks column {missing[0]!r}")
    if isinstance(info, dict) and run_info:
        info["run"] = run_info
    return df[list(COLUMNS)], info


def load_results(path: str | Path | None = None) -> tuple[pd.DataFrame, dict]:
    """Read a results file → (results table, configuration dict).

    The configuration is the JSON stored under the ``robusthunt`` metadata key; its
    ``run`` entry (if present) has the elapsed time and per-stage counts of the run.
    A missing or corrupt file raises :class:`CorruptFileError` naming it.
    """
    path = Path(path) if path is not None else paths.DOE_RESULTS
    df, info = _read_parquet(path, "results file")
    if not isinstance(info, dict) or "n_sets" not in info:
        raise CorruptFileError(path, "metadata 'robusthunt' has no search configuration")
    return df, info


def run_dir_for(out: str | Path) -> Path:
    """Where the chunks of a run writing ``out`` live: ``<out>.run/``."""
    out = Path(out)
    return out.with_name(out.name + ".run")


def _chunk_path(run_dir: Path, i: int) -> Path:
    return run_dir / f"chunk-{i:05d}.parquet"


def _read_chunk(path: Path, setup: SearchSetup, start: int, stop: int) -> pd.DataFrame:
    df, info = _read_parquet(path, "results chunk")
    if not isinstance(info, dict) or info.get("key") != setup.key():
        raise CorruptFileError(path, "chunk was written by a different configuration (key "
                               f"{info.get('key') if isinstance(info, dict) else None!r}, expected {setup.key()!r})")
    ids = df["design_id"].to_numpy()
    if len(ids) != stop - start or not np.array_equal(ids, np.arange(start, stop)):
        raise CorruptFileError(path, f"chunk should hold design_id {start}..{stop - 1}")
    return df


def _check_config_file(run_dir: Path, setup: SearchSetup) -> None:
    cfg_path = run_dir / "config.json"
    try:
        stored = json.loads(cfg_path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CorruptFileError(cfg_path, "missing: this run directory has no configuration; delete the directory") from None
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise CorruptFileError(cfg_path, f"corrupt configuration ({exc}); delete the directory to start over") from None
    diffs = config_differences(stored, setup.config())
    if diffs:
        raise ConfigMismatchError(
            f"{cfg_path}: refusing to resume, the stored run has a different configuration: "
            + "; ".join(diffs) + f". Rerun with the same options, or delete {run_dir} to start afresh.")


# --------------------------------------------------------------------------- running

def stage_counts(df: pd.DataFrame, order: Sequence[str] | None = None) -> pd.DataFrame:
    """How many designs reached and passed each stage of the filter (in evaluation order)."""
    order = check_order(order)
    fails = df["failed_at"].astype(str)
    reached = len(df)
    rows = []
    for name in order:
        failed = int((fails == name).sum())
        rows.append({"stage": name, "reached": reached, "passed": reached - failed,
                     "pass_fraction": (reached - failed) / reached if reached else math.nan})
        reached -= failed
    return pd.DataFrame(rows)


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


def run(n_sets: int = 50_000, seed: int = 2023, out: str | Path | None = None, resume: bool = False,
        workers: int | None = None, thresholds=None, order: Sequence[str] | None = None,
        method: str = "random", scheduler: str | Any | None = None, dask_local: bool = False,
        chunk_size: int = DEFAULT_CHUNK, progress: bool = True, early_reject: bool = True,
        keep_chunks: bool = False, vehicle: Vehicle | None = None,
        settings: IndexSettings | None = None) -> pd.DataFrame:
    """Run the design search of Section 2.3 / Fig. 2 → the results table (see module docstring).

    Args:
        n_sets: number of random designs (the paper: 50,000).
        seed: seed of the design sample (:func:`sample`).
        out: results parquet file; chunks go to ``<out>.run/`` and are deleted once the
            file is written (unless ``keep_chunks``).  ``None``: keep everything in memory.
        resume: continue an interrupted run with the same configuration (finished chunks
            are checked and reused; a different configuration is refused with
            :class:`ConfigMismatchError`, a corrupt file with :class:`CorruptFileError`).
            Without ``resume``, an existing run directory is refused.
        workers: numba threads (``numba.set_num_threads``); with ``dask_local`` the number
            of worker processes.  Default: all cores.
        thresholds: :class:`~robusthunt.thresholds.Thresholds`, or overrides of Table 1
            ranges ``{"zeta_norm": (-0.25, -0.15)}``.
        order: evaluation order of the four indices (default :data:`INDEX_ORDER`).
        method: ``random`` (the paper's), ``lhs`` or ``sobol``.
        scheduler: address of a running dask.distributed scheduler (or a ``Client``): chunks
            of designs are evaluated there.  ``dask_local``: start a ``LocalCluster``.
        chunk_size: designs per chunk (the unit of checkpointing and of Dask tasks).
        progress: show a tqdm bar.
        early_reject: the exact early rejection of ``std_par`` (module docstring).
        vehicle: default ``data/vehicle.toml``.
        settings: index sampling settings, default ``data/index_settings.toml``.

    Returns:
        The results table, rows in ``design_id`` order; ``df.attrs["robusthunt"]`` holds the
        configuration.  The rows are the same bit for bit whatever ``workers`` and
        ``chunk_size``, with or without interruptions and resumes, locally or on Dask.
        An existing results file ``out`` is replaced (atomically) by a fresh run.
    """
    if scheduler is not None and dask_local:
        raise DoeError("scheduler and dask_local: give one or the other")
    if workers is not None:
        workers = _positive_int(workers, "workers")
    setup = make_setup(n_sets, seed, thresholds, order, method, early_reject, chunk_size, vehicle=vehicle,
                       settings=settings)
    config = setup.config()
    out = Path(out) if out is not None else None
    run_dir = run_dir_for(out) if out is not None else None

    if out is not None and resume and out.exists() and not (run_dir.exists() and any(run_dir.glob("chunk-*.parquet"))):
        df, stored = load_results(out)
        diffs = config_differences(stored, config)
        if diffs:
            raise ConfigMismatchError(f"{out}: refusing to resume, the results file has a different configuration: "
                                      + "; ".join(diffs) + ". Rerun with the same options, or choose another --out.")
        df.attrs["robusthunt"] = stored
        df.attrs["robusthunt_reused"] = True  # nothing computed: the file was already complete
        return df

    chunks = setup.chunks()
    done: dict[int, pd.DataFrame] = {}
    if run_dir is not None:
        if run_dir.exists() and not run_dir.is_dir():
            raise DoeError(f"{run_dir}: exists and is not a directory")
        existing = sorted(run_dir.glob("chunk-*.parquet")) if run_dir.exists() else []
        if run_dir.exists() and (existing or (run_dir / "config.json").exists()):
            if not resume:
                raise DoeError(f"{run_dir}: holds an earlier, unfinished run ({len(existing)} chunks); "
                               "pass --resume to continue it, or delete the directory to start afresh")
            _check_config_file(run_dir, setup)
            for p in existing:
                try:
                    i = int(p.stem.split("-")[1])
                except (IndexError, ValueError):
                    raise CorruptFileError(p, "unexpected file name in the run directory") from None
                if i >= len(chunks):
                    raise CorruptFileError(p, f"chunk number {i} is beyond the {len(chunks)} chunks of this run")
                done[i] = _read_chunk(p, setup, *chunks[i])
        run_dir.mkdir(parents=True, exist_ok=True)
        for tmp in run_dir.glob(".*.tmp-*"):  # half-written files of a killed run (never finished chunks)
            tmp.unlink()
        cfg_path = run_dir / "config.json"
        if not cfg_path.exists():
            tmp = run_dir / f".config.json.tmp-{os.getpid()}"
            tmp.write_text(json.dumps(config, indent=1, sort_keys=True), encoding="utf-8")
            os.replace(tmp, cfg_path)

    todo = [i for i in range(len(chunks)) if i not in done]
    bar = _Progress(setup.n_sets, [done[i] for i in sorted(done)], setup.order, progress)
    t0 = time.perf_counter()

    def finish(i: int, df: pd.DataFrame) -> None:
        if run_dir is not None:
            _write_parquet(df, _chunk_path(run_dir, i), {METADATA_KEY: json.dumps({"key": setup.key(), "chunk": i}).encode()})
        done[i] = df
        bar.update(df)

    try:
        if todo and (scheduler is not None or dask_local):
            _run_dask(setup, chunks, todo, finish, scheduler, dask_local, workers)
        else:
            if workers is not None:
                import numba
                numba.set_num_threads(min(workers, numba.config.NUMBA_NUM_THREADS))
            for i in todo:
                finish(i, evaluate_chunk(setup, *chunks[i]))
    finally:
        bar.close()
    elapsed = time.perf_counter() - t0

    df = pd.concat([done[i] for i in range(len(chunks))], ignore_index=True)
    df["std_par_n"] = df["std_par_n"].astype("Int64")
    run_info = {"elapsed_s_this_session": round(elapsed, 3), "chunks_computed_this_session": len(todo),
                "chunks_resumed": len(chunks) - len(todo),
                "stages": stage_counts(df, setup.order).to_dict(orient="records")}
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        _write_parquet(df, out, {METADATA_KEY: json.dumps(config, sort_keys=True).encode(),
                                 RUN_KEY: json.dumps(run_info).encode()})
        if not keep_chunks:
            for p in sorted(run_dir.glob("chunk-*.parquet")):
                p.unlink()
            (run_dir / "config.json").unlink(missing_ok=True)
            try:
                run_dir.rmdir()
            except OSError:
                pass
    df.attrs["robusthunt"] = {**config, "run": run_info}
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
        futures = {client.submit(evaluate_chunk, remote_setup, *chunks[i], threads, pure=False, key=f"doe-chunk-{setup.key()}-{i}"): i
                   for i in todo}
        for fut in as_completed(futures):
            finish(futures[fut], fut.result())
    finally:
        if own_client:
            client.close()
        if cluster is not None:
            cluster.close()


# --------------------------------------------------------------------------- Section 3.2

def condition_designs(df: pd.DataFrame, condition) -> pd.DataFrame:
    """The passing designs that also meet one single-index condition of Section 3.2."""
    passed = df[df["passed"].astype(bool)]
    return passed[condition.passes(passed[condition.index].to_numpy(float))]


def condition_results(df: pd.DataFrame, conditions=None) -> pd.DataFrame:
    """Counts of the Section 3.2 single-index conditions, from the results (no rerun).

    Each condition (``data/single_index_conditions.csv``: First −0.40 ≤ ζ_low ≤ −0.25,
    Second std_par ≤ 0.035, Third std_lambda ≤ 0.055) narrows one index among the designs
    that passed all of Table 1.  The values involved are exact: a passing design never
    stops early at ``std_par``.  Columns: condition, name, index, min, max, count.
    """
    conditions = conditions if conditions is not None else load_conditions()
    rows = []
    for c in conditions:
        rows.append({"condition": c.number, "name": c.name, "index": c.index, "min": c.min, "max": c.max,
                     "count": len(condition_designs(df, c))})
    return pd.DataFrame(rows)
