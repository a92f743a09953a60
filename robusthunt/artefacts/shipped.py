"""Shipped results: expensive search results committed with their configuration key.

The paper-size design search (50,000 designs, about an hour on 2 cores) is committed under
``data/shipped/`` as a parquet file, with a small manifest ``data/shipped/manifest.toml``
(one ``[[results]]`` table per file)::

    [[results]]
    file = "doe-0123456789abcdef.parquet"
    config_key = "0123456789abcdef"    # robusthunt.search.searchsetup.make_setup(n_sets=..., seed=..., setup=...).key()
    sha256 = "..."                     # of the parquet file's bytes
    n_sets = 50000
    seed = 2023
    date = "2026-12-14"
    wall_time_s = 4402.0
    machine = "x86_64 Linux, 2 cores, Python 3.11.7"

The configuration key is :func:`robusthunt.key.artefact_key` of every value that determines
the rows (the vehicle's field values, hunting rule, index settings, Table 1, design space,
sample, evaluation order, early rejection, eigenvalue solver; see
:meth:`robusthunt.search.searchsetup.SearchSetup.config`), never a file's bytes or path, the
chunk size or the package version.  :func:`lookup` hands out a shipped file only when its
key matches and its sha256 verifies, so a model changed in a file or in memory never
silently reuses old results; :func:`.bitwise.compare` checks two results tables column by
column, bit for bit.  A results file of the format before key schema 1 is brought up to
date by :func:`robusthunt.artefacts.rekey.rekey` (which recomputes a sample of its rows first).

Command line (:mod:`robusthunt.cli.shipped`)::

    python -m robusthunt.cli.shipped reproduce [--out PATH]   # rerun the paper-size search, compare
    python -m robusthunt.cli.shipped ship PATH                # copy a finished results file in
    python -m robusthunt.cli.shipped check                    # verify every file of the manifest
    python -m robusthunt.cli.shipped rekey PATH --model NAME  # re-key a results file (sample recomputed)
"""
from __future__ import annotations

import datetime
import json
import os
import platform
import shutil
import tomllib
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pyarrow.parquet as pq

from .. import paths
from ..analysis import models
from ..analysis.designspace import PAPER_N_SETS, PAPER_SEED
from ..errors import RobusthuntError
from ..key import SCHEMA
from ..store import (
    METADATA_KEY,
    RUN_KEY,
    atomic_write,
    make_dir,
    sha256_file,
    toml_value,
    write_text_atomic,
)
from .bitwise import compare

SHIPPED = paths.DATA / "shipped"
"""Folder of the shipped results and their manifest."""
MANIFEST_NAME = "manifest.toml"
REPRODUCE_OUT = paths.RESULTS / "reproduce.parquet"  # the default model's; another's: reproduce-<name>.parquet
#: the `make paper` variable that recomputes the paper-size search when its shipped file is corrupt
RECOMPUTE_VARIABLE = "RECOMPUTE"
_FIELDS = ("file", "config_key", "sha256", "n_sets", "seed", "date", "wall_time_s", "machine")


class ShippedError(RobusthuntError):
    """A shipped results file or its manifest is missing, corrupt or does not verify."""


class ShippedFileError(ShippedError):
    """A shipped file that does not verify (names the file).

    Parameters
    ----------
    path : str or Path
        The file.
    message : str
        What is wrong with it.
    """

    def __init__(self, path, message: str):
        self.path = Path(path)
        super().__init__(f"{self.path}: {message}")


# --------------------------------------------------------------------------- keys and hashes

def _rel(path: Path) -> str:
    try:
        return str(Path(path).resolve().relative_to(paths.ROOT))
    except ValueError:
        return str(path)


def config_key(config: Any) -> str:
    """The configuration key of a search.

    ``config`` is a :class:`robusthunt.search.searchsetup.SearchSetup` or its
    :meth:`~robusthunt.search.searchsetup.SearchSetup.config` dictionary (as stored in a results
    file; ``run``, ``chunk_size`` and ``provenance`` are not keyed).  The same hash as
    :meth:`robusthunt.search.searchsetup.SearchSetup.key` (:func:`robusthunt.search.searchsetup.search_key`).

    Parameters
    ----------
    config : SearchSetup or dict
        A search configuration.

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    if hasattr(config, "key") and callable(config.key):
        return config.key()
    if not isinstance(config, Mapping):
        raise TypeError(f"config: expected a SearchSetup or a configuration dict, got {type(config).__name__}")
    from ..search import searchsetup
    return searchsetup.search_key(config)


def paper_search(setup=None, solver: str | None = None):
    """The paper-size search of a model: ``searchsetup.make_setup(n_sets=50000, seed=2023, setup=setup)``.

    Parameters
    ----------
    setup : Setup or None
        The model; ``None`` for the default model.
    solver : str or None
        The eigenvalue solver (:data:`robusthunt.model.eigen.SOLVERS`); ``None`` for the default.

    Returns
    -------
    robusthunt.search.searchsetup.SearchSetup
        Its configuration (the default solver, thresholds, order and design space).
    """
    from ..search import searchsetup
    extra = {} if solver is None else {"solver": solver}
    return searchsetup.make_setup(n_sets=PAPER_N_SETS, seed=PAPER_SEED, setup=setup, **extra)


def paper_key(setup=None, solver: str | None = None) -> str:
    """The key of the paper-size search, ``paper_search(setup, solver).key()``.

    ``setup`` (:class:`robusthunt.models.Setup`) is the model, default the default model.

    Parameters
    ----------
    setup : Setup or None
        The model; ``None`` for the default model.
    solver : str or None
        The eigenvalue solver; ``None`` for the default (:data:`robusthunt.model.eigen.DEFAULT_SOLVER`).

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    return paper_search(setup, solver).key()


def _file_metadata(path: Path) -> tuple[dict, dict]:
    """(configuration, run information) stored in a results parquet's schema metadata."""
    try:
        meta = pq.read_schema(path).metadata or {}
        config = json.loads(meta[METADATA_KEY])
        run = json.loads(meta[RUN_KEY]) if RUN_KEY in meta else {}
    except KeyError:
        raise ShippedFileError(path, "not a robusthunt results file (no 'robusthunt' metadata)") from None
    except Exception as exc:  # pyarrow raises several types for a damaged file
        raise ShippedFileError(path, f"cannot read the parquet metadata ({exc})") from None
    if not isinstance(config, dict):
        raise ShippedFileError(path, "metadata 'robusthunt' holds no search configuration")
    return config, run


def _stored_key(path: Path, stored: dict) -> str:
    """The key of the configuration stored in a results file (an old-format one names the file)."""
    try:
        return config_key(stored)
    except RobusthuntError as exc:
        raise ShippedFileError(path, str(exc)) from None


# --------------------------------------------------------------------------- manifest

def read_manifest(directory: str | Path | None = None) -> list[dict]:
    """The entries of ``<directory>/manifest.toml`` (``[]`` when there is no manifest).

    Parameters
    ----------
    directory : str | Path | None, default None
        The shipped folder; ``None`` for ``data/shipped/``.

    Returns
    -------
    list[dict]
        One dict per ``[[results]]`` entry.
    """
    path = Path(directory if directory is not None else SHIPPED) / MANIFEST_NAME
    if not path.exists():
        return []
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ShippedFileError(path, f"corrupt manifest ({exc})") from None
    entries = data.get("results", [])
    if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
        raise ShippedFileError(path, "'results' must be an array of tables ([[results]])")
    for i, e in enumerate(entries):
        missing = [f for f in ("file", "config_key", "sha256") if f not in e]
        if missing:
            raise ShippedFileError(path, f"entry {i + 1} lacks {', '.join(missing)}")
    return entries


def _write_entries(path: Path, entries: list[dict]) -> None:
    lines = ["# Shipped results (robusthunt.artefacts.shipped): written by `python -m robusthunt.cli.shipped ship`",
             "# (a search), `python -m robusthunt.cli.computed ship` (a computed table) or `... shipped rekey`.",
             "# A file is used only when config_key is the key of the values it depends on (robusthunt.key,",
             f"# key schema {SCHEMA}) and sha256 verifies; comments in the data files never enter a key.",
             "# An entry with rekeyed_from was re-keyed, not recomputed: a search after its checked_rows were",
             "# recomputed bit for bit (robusthunt.artefacts.rekey), a table after its old key was recomputed",
             "# from its model's files by the file-based recipe of the time (see rekeyed_from).",
             ""]
    for e in entries:
        lines.append("[[results]]")
        for k in [*_FIELDS, *sorted(set(e) - set(_FIELDS))]:
            if k in e and e[k] is not None:
                lines.append(f"{k} = {toml_value(e[k])}")
        lines.append("")
    write_text_atomic(path, "\n".join(lines), kept=f"the earlier manifest {path}")


def machine_description() -> str:
    """A one-line description of this machine (architecture, OS, cores, Python).

    Returns
    -------
    str
        E.g. ``"x86_64 Linux, 16 cores, Python 3.11.9"``.
    """
    return (f"{platform.machine()} {platform.system()}, {os.cpu_count()} cores, "
            f"Python {platform.python_version()}")


def run_note(run: Mapping) -> dict:
    """``{"note": ...}`` for a resumed run (its wall time is its last session's), else ``{}``.

    Parameters
    ----------
    run : Mapping
        A results file's run information (:data:`robusthunt.store.RUN_KEY`).

    Returns
    -------
    dict
        The manifest fields to add.
    """
    if not run.get("chunks_resumed"):
        return {}
    return {"note": f"resumed run: {run['chunks_resumed']} chunks from earlier sessions; "
                    "wall_time_s is the last session's"}


def write_manifest(parquet_path: str | Path, config: Any = None, *, wall_time_s: float | None = None,
                   machine: str | None = None, date: str | None = None) -> dict:
    """Add (or replace) the manifest entry of a results file; returns the entry.

    The manifest is ``manifest.toml`` in the parquet file's folder (``data/shipped/`` for
    the shipped results); the entry records the file name, configuration key, sha256,
    ``n_sets``, ``seed``, date, wall time and machine.  An entry with the same key or
    file name is replaced.

    Parameters
    ----------
    parquet_path : str | Path
        A finished results file of :func:`robusthunt.search.doe.run`.
    config : Any, default None
        Its configuration: a :class:`~robusthunt.search.searchsetup.SearchSetup` or configuration dict.
        It must be the configuration stored in the file (checked).  ``None``: take it
        from the file.
    wall_time_s, machine, date : float, str, str, optional
        Default: the file's recorded run time (of its last session, s), this machine, today.

    Returns
    -------
    dict
        The entry (file, config_key, sha256, n_sets, seed, date, wall_time_s, machine).
    """
    path = Path(parquet_path)
    if not path.is_file():
        raise ShippedFileError(path, "no such results file")
    stored, run = _file_metadata(path)
    key = _stored_key(path, stored)
    if config is not None and config_key(config) != key:
        from ..search import doe
        given = config.config() if hasattr(config, "config") else dict(config)
        diffs = doe.config_differences(stored, given) or ["(key differs)"]
        raise ShippedFileError(path, f"the file was computed with another configuration (key {key}, "
                                     f"given {config_key(config)}): " + "; ".join(diffs))
    if wall_time_s is None and "elapsed_s_this_session" in run:
        wall_time_s = float(run["elapsed_s_this_session"])
    entry = {"file": path.name, "config_key": key, "sha256": sha256_file(path),
             "n_sets": int(stored.get("n_sets", -1)), "seed": int(stored.get("seed", -1)),
             "date": date or datetime.date.today().isoformat(),
             "wall_time_s": wall_time_s, "machine": machine or machine_description()}
    entry.update(run_note(run))
    add_entries(path.parent, [entry])
    return entry


def add_entries(directory: str | Path, new: list[dict], replacing: Sequence[str] = ()) -> None:
    """Add (or replace: same key or file name) entries of ``<directory>/manifest.toml``.

    Parameters
    ----------
    directory : str | Path
        The folder of ``manifest.toml``.
    new : list[dict]
        The entries to add.
    replacing : Sequence[str], default ()
        File names whose entries go too (a re-keyed file's old name).
    """
    directory = Path(directory)
    entries = [e for e in read_manifest(directory) if e["file"] not in replacing]
    for entry in new:
        entries = [e for e in entries if e["config_key"] != entry["config_key"] and e["file"] != entry["file"]]
        entries.append(entry)
    _write_entries(directory / MANIFEST_NAME, entries)


def lookup(key: str, directory: str | Path | None = None) -> Path | None:
    """The shipped results file of configuration ``key``, or ``None``.

    ``None`` when there is no manifest or no entry with this key.  A matching entry whose
    file is missing, or whose sha256 does not verify, raises :class:`ShippedFileError`
    naming the file (a shipped file is never used unverified).

    Parameters
    ----------
    key : str
        A search's configuration key.
    directory : str | Path | None, default None
        The shipped folder; ``None`` for ``data/shipped/``.

    Returns
    -------
    Path | None
        The verified file, or ``None``.
    """
    directory = Path(directory if directory is not None else SHIPPED)
    for e in read_manifest(directory):
        if e["config_key"] != key:
            continue
        path = directory / e["file"]
        if not path.is_file():
            raise ShippedFileError(path, f"listed in {directory / MANIFEST_NAME} (key {key}) but missing")
        digest = sha256_file(path)
        if digest != e["sha256"]:
            raise ShippedFileError(path, f"sha256 mismatch: the file has {digest}, the manifest says {e['sha256']} "
                                         f"(corrupt or changed); restore it with `git checkout -- {_rel(path)}`, "
                                         f"or recompute it instead: `make paper {RECOMPUTE_VARIABLE}=1`")
        return path
    return None


# --------------------------------------------------------------------------- comparison

def verified_files(directory: str | Path | None = None) -> list[Path]:
    """Every shipped results file, each verified against its sha256 (see :func:`lookup`).

    Parameters
    ----------
    directory : str | Path | None, default None
        The shipped folder; ``None`` for ``data/shipped/``.

    Returns
    -------
    list[Path]
        The verified files, in manifest order.
    """
    return [p for e in read_manifest(directory) if (p := lookup(e["config_key"], directory)) is not None]


# --------------------------------------------------------------------------- reproduce / ship

def reproduce(out: str | Path | None = None, n_sets: int = PAPER_N_SETS, seed: int = PAPER_SEED,
              directory: str | Path | None = None, progress: bool = True, **run_kwargs) -> list[str]:
    """Rerun the shipped search and compare; returns :func:`.bitwise.compare`'s differences.

    Runs ``robusthunt.search.doe.run(n_sets, seed, out=out, resume=True, **run_kwargs)`` (resumable:
    an interrupted call continues on the next one; a finished ``out`` of the same
    configuration is reused) and compares the result with the shipped file of the same key.
    Raises :class:`ShippedError` when nothing is shipped for this configuration (before
    running anything).

    Parameters
    ----------
    out : str | Path | None, default None
        The results file of the rerun; ``None`` keeps it in memory.
    n_sets : int, default PAPER_N_SETS
        Designs (the paper's 50,000).
    seed : int, default PAPER_SEED
        Seed of the designs.
    directory : str | Path | None, default None
        The shipped folder; ``None`` for ``data/shipped/``.
    progress : bool, default True
        Show a progress bar.
    **run_kwargs
        Further arguments of :func:`robusthunt.search.doe.run` (e.g. ``setup``).

    Returns
    -------
    list[str]
        The differences (:func:`.bitwise.compare`); ``[]`` when identical.
    """
    from ..search import doe, searchsetup
    setup = searchsetup.make_setup(n_sets=n_sets, seed=seed, **{k: v for k, v in run_kwargs.items()
                                                         if k in ("thresholds", "order", "method", "early_reject",
                                                                  "chunk_size", "setup", "settings")})
    key = setup.key()
    directory = Path(directory if directory is not None else SHIPPED)
    shipped = lookup(key, directory)
    if shipped is None:
        raise ShippedError(f"nothing shipped for this configuration (key {key}) in {directory / MANIFEST_NAME}; "
                           "ship a finished run first: python -m robusthunt.cli.shipped ship PATH")
    if out is None:
        name = getattr(run_kwargs.get("setup"), "name", None)
        out = REPRODUCE_OUT if name in (None, models.DEFAULT) else paths.RESULTS / f"reproduce-{name}.parquet"
    out = Path(out)
    doe.run(n_sets=n_sets, seed=seed, out=out, resume=True, progress=progress, **run_kwargs)
    new, _ = doe.load_results(out)
    old, _ = doe.load_results(shipped)
    return compare(old, new)


def ship(results: str | Path, directory: str | Path | None = None, **manifest_kwargs) -> dict:
    """Copy a finished results file into ``data/shipped/`` (as ``doe-<key>.parquet``) and
    write its manifest entry (:func:`write_manifest`); returns the entry.

    Parameters
    ----------
    results : str | Path
        A finished results file.
    directory : str | Path | None, default None
        The shipped folder; ``None`` for ``data/shipped/``.
    **manifest_kwargs
        ``wall_time_s``, ``machine``, ``date`` of :func:`write_manifest`.

    Returns
    -------
    dict
        The manifest entry.
    """
    src = Path(results)
    config, _ = _file_metadata(src) if src.is_file() else (None, None)
    if config is None:
        raise ShippedFileError(src, "no such results file")
    key = _stored_key(src, config)
    directory = Path(directory if directory is not None else SHIPPED)
    make_dir(directory, kept=f"the results file {src}")
    dst = directory / f"doe-{key}.parquet"
    if src.resolve() != dst.resolve():
        atomic_write(dst, lambda tmp: shutil.copyfile(src, tmp), kept=f"the results file {src} and {directory}")
    return write_manifest(dst, config, **manifest_kwargs)


__all__ = ["SHIPPED", "ShippedError", "ShippedFileError", "config_key", "lookup", "paper_key", "paper_search",
           "read_manifest", "reproduce", "ship", "write_manifest", "machine_description"]
