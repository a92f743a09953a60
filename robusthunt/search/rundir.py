"""The files of a design search: the results parquet and the run directory of chunks.

A run writing ``out`` keeps its finished chunks under ``<out>.run/`` (each written
atomically: a temporary file, then :func:`os.replace`) with the run's configuration in
``config.json``.  :class:`RunDirectory` opens and validates such a directory (resume or
refuse), writes a chunk, and finalises the run into ``out``; :func:`load_results` reads
a results file back.
"""
from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from .. import paths
from ..errors import DoeError
from ..names import INDEX_ORDER, PARAMETER_NAMES
from ..store import METADATA_KEY, RUN_KEY, atomic_write, make_dir, write_text_atomic

INDEX_COLUMNS: tuple[str, ...] = INDEX_ORDER
#: the columns of a results table, in order
COLUMNS: tuple[str, ...] = ("design_id", *PARAMETER_NAMES, *INDEX_COLUMNS, "std_par_n", "failed_at", "passed")


class ConfigMismatchError(DoeError):
    """Resuming with a configuration different from the one the files were written with."""


class CorruptFileError(DoeError):
    """A results chunk or results file that cannot be read or does not fit the run.

    Parameters
    ----------
    path : str or Path
        The file.
    message : str
        What is wrong with it.
    """

    def __init__(self, path, message: str):
        self.path = str(path)
        super().__init__(f"{path}: {message}")


# Fields whose difference is not a reason to refuse a resume (description only: the vehicle
# file, its sha256 and the package version, robusthunt.search.searchsetup.SearchSetup.config).
_IGNORED_FIELDS = ("provenance",)


def config_differences(stored: Mapping, current: Mapping) -> list[str]:
    """Human-readable list of the fields in which two configurations differ.

    Parameters
    ----------
    stored : Mapping
        The configuration the files were written with.
    current : Mapping
        The configuration of this run.

    Returns
    -------
    list[str]
        One line per differing field (``provenance`` and ``run`` ignored), e.g.
        ``"thresholds.zeta_norm: stored ... vs now ..."``.
    """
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


def _write_parquet(df: pd.DataFrame, path: Path, metadata: Mapping[bytes, bytes], kept: str) -> None:
    """Write atomically (:func:`robusthunt.store.atomic_write`, flushed to disk)."""
    table = pa.Table.from_pandas(df, preserve_index=False)
    table = table.replace_schema_metadata({**(table.schema.metadata or {}), **metadata})
    atomic_write(path, lambda tmp: pq.write_table(table, tmp), fsync=True, kept=kept)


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

    Parameters
    ----------
    path : str | Path | None, default None
        The results parquet; ``None`` for the default results file.

    Returns
    -------
    results : pandas.DataFrame
        The results table, columns :data:`COLUMNS`.
    config : dict
        The search's configuration.
    """
    path = Path(path) if path is not None else paths.DOE_RESULTS
    df, info = _read_parquet(path, "results file")
    if not isinstance(info, dict) or "n_sets" not in info:
        raise CorruptFileError(path, "metadata 'robusthunt' has no search configuration")
    return df, info


def run_dir_for(out: str | Path) -> Path:
    """Where the chunks of a run writing ``out`` live: ``<out>.run/``.

    Parameters
    ----------
    out : str | Path
        The results file.

    Returns
    -------
    Path
        ``<out>.run/``.
    """
    out = Path(out)
    return out.with_name(out.name + ".run")


def _chunk_path(run_dir: Path, i: int) -> Path:
    return run_dir / f"chunk-{i:05d}.parquet"


def _read_chunk(path: Path, setup, start: int, stop: int) -> pd.DataFrame:
    df, info = _read_parquet(path, "results chunk")
    if not isinstance(info, dict) or info.get("key") != setup.key():
        raise CorruptFileError(path, "chunk was written by a different configuration (key "
                               f"{info.get('key') if isinstance(info, dict) else None!r}, expected {setup.key()!r})")
    ids = df["design_id"].to_numpy()
    if len(ids) != stop - start or not np.array_equal(ids, np.arange(start, stop)):
        raise CorruptFileError(path, f"chunk should hold design_id {start}..{stop - 1}")
    return df


def _check_config_file(run_dir: Path, setup) -> None:
    cfg_path = run_dir / "config.json"
    try:
        stored = json.loads(cfg_path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CorruptFileError(cfg_path,
                               "missing: this run directory has no configuration; delete the directory") from None
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise CorruptFileError(cfg_path, f"corrupt configuration ({exc}); delete the directory to start over") from None
    diffs = config_differences(stored, setup.config())
    if diffs:
        raise ConfigMismatchError(
            f"{cfg_path}: refusing to resume, the stored run has a different configuration: "
            + "; ".join(diffs) + f". Rerun with the same options, or delete {run_dir} to start afresh.")


class RunDirectory:
    """The chunks of one run writing ``out``, under ``<out>.run/``.

    :meth:`open` validates the directory (an unfinished run is resumed only with
    ``resume``, and only with the same configuration) and reads the finished chunks;
    :meth:`write_chunk` stores one chunk; :meth:`finalise` writes ``out`` and removes the
    chunks.  ``out`` None: a run kept in memory (nothing is written).

    Parameters
    ----------
    out : path or None
        The results parquet.
    setup : robusthunt.search.searchsetup.SearchSetup
        The configuration of the run (its ``key()``, ``config()``, ``chunks()``).
    """

    def __init__(self, out: str | Path | None, setup):
        self.out = Path(out) if out is not None else None
        self.path = run_dir_for(self.out) if self.out is not None else None
        self.setup = setup

    def completed(self, resume: bool) -> pd.DataFrame | None:
        """With ``resume``, the results file ``out`` if it is already complete (no chunks
        left), after checking its configuration; else None.

        Parameters
        ----------
        resume : bool
            Whether the run was asked to resume.

        Returns
        -------
        pd.DataFrame | None
            The complete results (``attrs["robusthunt"]`` the configuration), or ``None`` (no ``out``, no
            ``resume``, no results file, or chunks left); :class:`ConfigMismatchError` if the file has
            another configuration.
        """
        if self.out is None or not resume or not self.out.exists() or self._chunk_files():
            return None
        df, stored = load_results(self.out)
        diffs = config_differences(stored, self.setup.config())
        if diffs:
            raise ConfigMismatchError(f"{self.out}: refusing to resume, the results file has a different "
                                      "configuration: " + "; ".join(diffs)
                                      + ". Rerun with the same options, or choose another --out.")
        df.attrs["robusthunt"] = stored
        df.attrs["robusthunt_reused"] = True  # nothing computed: the file was already complete
        return df

    def _chunk_files(self) -> list[Path]:
        return sorted(self.path.glob("chunk-*.parquet")) if self.path is not None and self.path.is_dir() else []

    def open(self, resume: bool) -> dict[int, pd.DataFrame]:
        """Validate the directory and return the finished chunks {chunk number: rows}.

        Parameters
        ----------
        resume : bool
            Continue an unfinished run (only with the same configuration); without it an unfinished run is
            refused.

        Returns
        -------
        dict[int, pd.DataFrame]
            The finished chunks by chunk number (empty for a fresh run or one kept in memory).
        """
        done: dict[int, pd.DataFrame] = {}
        if self.path is None:
            return done
        run_dir, chunks = self.path, self.setup.chunks()
        if run_dir.exists() and not run_dir.is_dir():
            raise DoeError(f"{run_dir}: exists and is not a directory")
        existing = self._chunk_files()
        if run_dir.exists() and (existing or (run_dir / "config.json").exists()):
            if not resume:
                raise DoeError(f"{run_dir}: holds an earlier, unfinished run ({len(existing)} chunks); "
                               "pass --resume to continue it, or delete the directory to start afresh")
            _check_config_file(run_dir, self.setup)
            for p in existing:
                try:
                    i = int(p.stem.split("-")[1])
                except (IndexError, ValueError):
                    raise CorruptFileError(p, "unexpected file name in the run directory") from None
                if i >= len(chunks):
                    raise CorruptFileError(p, f"chunk number {i} is beyond the {len(chunks)} chunks of this run")
                done[i] = _read_chunk(p, self.setup, *chunks[i])
        make_dir(run_dir, kept=self._kept(len(done)))
        for tmp in run_dir.glob(".*.tmp-*"):  # half-written files of a killed run (never finished chunks)
            tmp.unlink()
        cfg_path = run_dir / "config.json"
        if not cfg_path.exists():
            write_text_atomic(cfg_path, json.dumps(self.setup.config(), indent=1, sort_keys=True),
                              kept=self._kept(len(done)))
        return done

    def _kept(self, n_done: int | None = None) -> str:
        """What a failed write leaves: the finished chunks (resumable) and any earlier results file."""
        n = len(self._chunk_files()) if n_done is None else n_done
        return (f"{n} finished chunk(s) of {len(self.setup.chunks())} in {self.path} (a resume starts from them)"
                + (f"; the earlier {self.out}" if self.out is not None and self.out.exists() else ""))

    def write_chunk(self, i: int, df: pd.DataFrame) -> None:
        """Store chunk ``i`` (atomically); nothing for a run kept in memory.

        Parameters
        ----------
        i : int
            Chunk number (:meth:`robusthunt.search.searchsetup.SearchSetup.chunks`).
        df : pd.DataFrame
            The chunk's result rows.
        """
        if self.path is not None:
            _write_parquet(df, _chunk_path(self.path, i),
                           {METADATA_KEY: json.dumps({"key": self.setup.key(), "chunk": i}).encode()}, self._kept())

    def finalise(self, df: pd.DataFrame, run_info: Mapping, keep_chunks: bool = False) -> None:
        """Write the results file ``out`` with the configuration and ``run_info``; remove
        the chunks and the directory unless ``keep_chunks``.

        Parameters
        ----------
        df : pd.DataFrame
            The whole results table.
        run_info : Mapping
            The run's bookkeeping (elapsed time, chunk and stage counts), stored under :data:`RUN_KEY`.
        keep_chunks : bool, default False
            Keep the chunk files and the directory.
        """
        if self.out is None:
            return
        make_dir(self.out.parent, kept=self._kept())
        _write_parquet(df, self.out, {METADATA_KEY: json.dumps(self.setup.config(), sort_keys=True).encode(),
                                      RUN_KEY: json.dumps(run_info).encode()}, self._kept())
        if keep_chunks:
            return
        for p in self._chunk_files():
            p.unlink()
        (self.path / "config.json").unlink(missing_ok=True)
        try:
            self.path.rmdir()
        except OSError:
            pass
