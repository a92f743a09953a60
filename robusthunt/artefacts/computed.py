"""Expensive computed tables (besides the design search) cached by a configuration key.

Notebook 05 (Sobol' indices, NSGA-II and DOE runs) computes tables that take minutes.  Each
is identified by a name, a specification (every parameter it depends on) and the model
(the values of its paper-size search: vehicle, rule, index settings, Table 1, design space,
solver), hashed by :func:`robusthunt.key.artefact_key` (:func:`table_key`);
:func:`cached_table` finds it, in this order,

1. in ``data/results/`` (an earlier run on this machine), or in ``data/shipped/`` (committed;
   used only when listed in the manifest with this key and its sha256 verifies), both by
   :func:`find`, the file convention the design search shares;
2. otherwise it computes it and stores it in ``data/results/`` (atomically).

``python -m robusthunt.cli.computed ship`` copies the tables of ``data/results/`` into
``data/shipped/`` and lists them in the manifest, so that a fresh clone reads them.
"""
from __future__ import annotations

import datetime
import json
import shutil
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from .. import paths
from ..analysis import models
from ..analysis.models import Setup
from ..key import artefact_key
from ..store import atomic_write, make_dir, sha256_file
from . import shipped

METADATA_KEY = b"robusthunt_table"


def table_key(name: str, spec: Mapping[str, Any], setup: Setup | None = None) -> str:
    """The key of a table: its name, its specification and the model (16 hex digits).

    Parameters
    ----------
    name : str
        The table's name.
    spec : Mapping[str, Any]
        Its specification (numbers, strings, lists: :func:`robusthunt.key.canonical`).
    setup : robusthunt.models.Setup or None, default None
        The model the table is computed with (default the default model); it enters by the
        values of its paper-size search (:func:`robusthunt.search.searchsetup.search_values`).

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    from ..search import searchsetup
    model = searchsetup.search_values(shipped.paper_search(setup).config())
    return artefact_key("table", {"name": name, "spec": spec, "model": model})


def find(name: str, key: str, results_dir: str | Path | None = None,
         directory: str | Path | None = None) -> tuple[Path, str] | None:
    """The stored parquet artefact ``<name>-<key>.parquet``: computed here before, or shipped.

    The one file convention of the parquet caches (design searches, ``name`` ``"doe"``;
    computed tables): first ``results_dir/<name>-<key>.parquet`` (an earlier run on this
    machine, e.g. one recomputed because its shipped file was corrupt), then the shipped
    file of ``key`` (:func:`robusthunt.artefacts.shipped.lookup`: listed in the manifest, sha256 verified).

    Parameters
    ----------
    name : str
        The artefact's name (the file's prefix).
    key : str
        Its key (:func:`robusthunt.key.artefact_key`).
    results_dir : str | Path | None, default None
        The local cache folder; ``None`` for ``data/results/``.
    directory : str | Path | None, default None
        The shipped folder; ``None`` for ``data/shipped/``.

    Returns
    -------
    tuple[Path, str] | None
        ``(path, "cache")``, ``(path, "shipped")`` or ``None``.
    """
    local = Path(results_dir if results_dir is not None else paths.RESULTS) / f"{name}-{key}.parquet"
    if local.exists():
        return local, "cache"
    found = shipped.lookup(key, directory)
    return (found, "shipped") if found is not None else None


def _read(path: Path) -> tuple[pd.DataFrame, dict]:
    try:
        table = pq.read_table(path)
    except (OSError, pa.ArrowInvalid) as exc:
        raise shipped.ShippedFileError(path, f"corrupt table file ({exc})") from None
    meta = json.loads((table.schema.metadata or {}).get(METADATA_KEY, b"{}"))
    return table.to_pandas(), meta


def cached_table(name: str, spec: Mapping[str, Any], compute: Callable[[], pd.DataFrame],
                 results_dir: str | Path | None = None, setup: Setup | None = None) -> tuple[pd.DataFrame, dict]:
    """The table ``name`` for ``spec``: shipped, cached or computed (module docstring).

    Returns ``(table, info)``; ``info`` has ``source`` ("shipped", "cache" or "computed"),
    ``seconds`` (the time it took when it was computed), ``key`` and ``path``.

    Parameters
    ----------
    name : str
        The table's name (the cache file is ``<name>-<key>.parquet``).
    spec : Mapping[str, Any]
        Its specification, part of the key.
    compute : Callable[[], pd.DataFrame]
        Computes the table when it is neither shipped nor cached.
    results_dir : str | Path | None, default None
        The cache folder; ``None`` for ``data/results/``.
    setup : robusthunt.models.Setup or None, default None
        The model ``compute`` computes with (default the default model): part of the key,
        and its name is stored with the table.

    Returns
    -------
    table : pandas.DataFrame
        The table.
    info : dict
        ``source``, ``seconds``, ``key``, ``path`` (and ``name``, ``spec``).
    """
    key = table_key(name, spec, setup)
    results_dir = Path(results_dir) if results_dir is not None else paths.RESULTS
    found = find(name, key, results_dir)
    if found is not None:
        df, meta = _read(found[0])
        return df, {**meta, "source": found[1], "path": str(found[0])}
    path = results_dir / f"{name}-{key}.parquet"
    t0 = time.perf_counter()
    df = compute()
    meta = {"name": name, "spec": spec, "key": key, "seconds": time.perf_counter() - t0,
            "model": setup.name if setup is not None else models.DEFAULT}
    table = pa.Table.from_pandas(df, preserve_index=False)
    table = table.replace_schema_metadata({**(table.schema.metadata or {}),
                                           METADATA_KEY: json.dumps(meta, default=str).encode()})
    kept = f"the tables already in {results_dir} (this one is computed again on the next run)"
    make_dir(results_dir, kept=kept)
    atomic_write(path, lambda tmp: pq.write_table(table, tmp), kept=kept)
    return df, {**meta, "source": "computed", "path": str(path)}


def ship(results_dir: str | Path | None = None, directory: str | Path | None = None) -> list[dict]:
    """Copy every cached table of ``results_dir`` whose key is current into ``data/shipped/``.

    Parameters
    ----------
    results_dir : str | Path | None, default None
        The cache folder; ``None`` for ``data/results/``.
    directory : str | Path | None, default None
        The shipped folder; ``None`` for ``data/shipped/``.

    Returns
    -------
    list[dict]
        The manifest entries added.
    """
    results_dir = Path(results_dir) if results_dir is not None else paths.RESULTS
    directory = Path(directory) if directory is not None else shipped.SHIPPED
    make_dir(directory, kept=f"the tables in {results_dir}")
    added = []
    for src in sorted(results_dir.glob("*.parquet")):
        try:
            meta = json.loads((pq.read_schema(src).metadata or {}).get(METADATA_KEY, b"null"))
        except (OSError, pa.ArrowInvalid):
            continue
        if not meta or meta.get("model", models.DEFAULT) not in models.names():
            continue
        if table_key(meta["name"], meta["spec"], models.load(meta.get("model", models.DEFAULT))) != meta["key"]:
            continue                                    # not a table, or computed with another model
        dst = directory / src.name
        atomic_write(dst, lambda tmp, src=src: shutil.copyfile(src, tmp),
                     kept=f"the tables in {results_dir}; the manifest is unchanged (run the same command again)")
        entry = {"file": dst.name, "config_key": meta["key"], "sha256": sha256_file(dst),
                 "date": datetime.date.today().isoformat(), "wall_time_s": round(float(meta["seconds"]), 1),
                 "machine": shipped.machine_description(), "note": f"computed table '{meta['name']}'"}
        added.append(entry)
    shipped.add_entries(directory, added)
    return added
