"""Re-key a results file of the design search: its configuration as values, checked by recomputing rows.

A results file of the format before key schema 1 named its vehicle by the file (path and
sha256) and its solver only when it was not LAPACK; its key cannot be recomputed from
values.  :func:`rekey` brings such a file (or any results file) up to date:

1. the configuration the file names is rebuilt with the model ``setup`` given (sizes, seed,
   method, order, Table 1 ranges, early rejection and the solver from the file's metadata;
   old format: ``eigen_solver`` present only when not ``"lapack"``), and every value the
   file records (rule, index settings, design space, thresholds, the vehicle's values in
   the new format) must equal the model's;
2. a sample of :data:`SAMPLE_SIZE` designs (passing ones and ones failing at each stage,
   :func:`sample_ids`) is recomputed with that model and solver, and every column must
   equal the file's **bit for bit** (:func:`robusthunt.artefacts.bitwise.compare`);
3. only then is the file written under its new key, ``doe-<key>.parquet`` in the shipped
   folder, with the new configuration in its metadata and the rows unchanged (checked); its
   manifest entry keeps the date, wall time and machine of the run and names the file it
   was re-keyed from, whose entry (and file, if it lay in the shipped folder) goes.

Command line: ``python -m robusthunt.cli.shipped rekey PATH --model NAME``.
"""
from __future__ import annotations

import datetime
import json
import math
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

from ..analysis import models
from ..analysis.designspace import load_design_space
from ..analysis.models import Setup
from ..key import SCHEMA, same_values
from ..names import INDEX_ORDER
from ..store import METADATA_KEY, RUN_KEY, atomic_write, make_dir, sha256_file
from . import shipped
from .bitwise import compare

#: designs recomputed before a file is re-keyed
SAMPLE_SIZE = 8


class RekeyError(shipped.ShippedError):
    """A results file that cannot be re-keyed: its values differ from the model's, or its rows do not recompute."""


#: the solver of a results file whose metadata names none: the format before key schema 1 recorded
#: the solver only when it was not LAPACK (not eigen.DEFAULT_SOLVER, whatever that is now)
OLD_FORMAT_SOLVER = "lapack"

def _stored_rule(config: dict) -> dict:
    # the old format left out max_frame_share at its neutral value 1
    return {"max_frame_share": 1.0, **config.get("hunting_rule", {})}


def search_of(config: dict, setup: Setup | None = None):
    """The search a stored configuration (old or new format) names, with the model ``setup``.

    Parameters
    ----------
    config : dict
        The configuration read from a results file (:func:`robusthunt.search.doe.load_results`).
    setup : Setup | None, default None
        The model; ``None`` for the default model.

    Returns
    -------
    robusthunt.search.searchsetup.SearchSetup
        The search; :class:`RekeyError` listing every value the file records that differs from it.
    """
    from ..search import searchsetup
    setup = models.resolve(setup)
    try:
        stored_th = config["thresholds"]
        ranges = {i: (-math.inf if v[2] is None else v[2], math.inf if v[3] is None else v[3])
                  for i, v in stored_th.items()}
        search = searchsetup.make_setup(
            n_sets=config["n_sets"], seed=config["seed"], thresholds=ranges, order=config["order"],
            method=config["method"], early_reject=config["std_par_early_reject"],
            chunk_size=config.get("chunk_size", searchsetup.DEFAULT_CHUNK), setup=setup,
            space=load_design_space(), solver=config.get("eigen_solver", OLD_FORMAT_SOLVER))
    except KeyError as exc:
        raise RekeyError(f"configuration: field {exc.args[0]!r}: missing") from None
    new = search.config()
    want = {"hunting_rule": _stored_rule(config), "index_settings": config.get("index_settings"),
            "design_space": config.get("design_space"), "thresholds": stored_th}
    if not searchsetup.is_old_config(config):
        want["vehicle"] = config.get("vehicle")
    diffs = [f"{k}: the file has {json.dumps(v)[:80]}, model {setup.name!r} has {json.dumps(new[k])[:80]}"
             for k, v in want.items() if not same_values(v, new[k])]
    if diffs:
        raise RekeyError(f"the file's configuration is not that of model {setup.name!r}: " + "; ".join(diffs))
    return search


def sample_ids(df, n: int = SAMPLE_SIZE) -> np.ndarray:
    """Row positions of the designs to recompute: passing ones, one failing at each stage, spread.

    Parameters
    ----------
    df : pandas.DataFrame
        The results table.
    n : int, default SAMPLE_SIZE
        How many (fewer if the table is smaller).

    Returns
    -------
    np.ndarray
        Sorted distinct row positions.
    """
    n = min(n, len(df))
    passed = np.flatnonzero(df["passed"].to_numpy(bool))
    chosen = list(passed[np.linspace(0, len(passed) - 1, min(3, len(passed))).astype(int)]) if len(passed) else []
    failed = df["failed_at"].to_numpy(str)
    for stage in INDEX_ORDER:
        at = np.flatnonzero(failed == stage)
        if len(at):
            chosen.append(int(at[len(at) // 2]))
    for i in np.linspace(0, len(df) - 1, n).astype(int):
        if len(set(chosen)) >= n:
            break
        chosen.append(int(i))
    return np.array(sorted({int(i) for i in chosen})[:n], dtype=np.int64)


def check_rows(df, search, ids: np.ndarray) -> list[str]:
    """Recompute the designs at row positions ``ids`` with ``search``; the differences from ``df``.

    Parameters
    ----------
    df : pandas.DataFrame
        The results table of the file.
    search : robusthunt.search.searchsetup.SearchSetup
        The search its rows are said to come from.
    ids : np.ndarray
        Row positions (design ids: the table is in draw order).

    Returns
    -------
    list[str]
        :func:`robusthunt.artefacts.bitwise.compare` of the stored and the recomputed rows; ``[]`` when equal.
    """
    from ..search import doe
    stored = df.iloc[ids].reset_index(drop=True)
    fresh = doe.filter_designs(search.designs()[ids], search, design_ids=stored["design_id"].to_numpy())
    return compare(stored, fresh[list(stored.columns)])


def rekey(path: str | Path, setup: Setup | None = None, directory: str | Path | None = None,
          n_sample: int = SAMPLE_SIZE) -> dict:
    """Re-key the results file ``path`` for the model ``setup`` (module docstring); returns the manifest entry.

    Parameters
    ----------
    path : str | Path
        A finished results file (of the old or the new configuration format).
    setup : Setup | None, default None
        The model it was computed with; ``None`` for the default model.
    directory : str | Path | None, default None
        The shipped folder; ``None`` for ``data/shipped/``.
    n_sample : int, default SAMPLE_SIZE
        Designs recomputed before re-keying.

    Returns
    -------
    dict
        The new manifest entry (with ``rekeyed_from`` and ``checked_rows``).

    Raises
    ------
    RekeyError
        The file's values are not the model's, or a recomputed row differs (nothing is written).
    """
    from ..search import doe
    src = Path(path)
    directory = Path(directory if directory is not None else shipped.SHIPPED)
    df, config = doe.load_results(src)
    run = config.pop("run", {})
    search = search_of(config, setup)
    ids = sample_ids(df, n_sample)
    diffs = check_rows(df, search, ids)
    if diffs:
        raise RekeyError(f"{src}: {len(diffs)} column(s) differ when rows {ids.tolist()} are recomputed with model "
                         f"{models.resolve(setup).name!r} and solver {search.solver!r}: " + "; ".join(diffs))
    key = search.key()
    old_sha = sha256_file(src)
    table = pq.read_table(src)
    run = {**run, "rekeyed": {"from_file": src.name, "from_sha256": old_sha, "key_schema": SCHEMA,
                              "checked_rows": ids.tolist(), "date": datetime.date.today().isoformat()}}
    new = table.replace_schema_metadata({**(table.schema.metadata or {}),
                                         METADATA_KEY: json.dumps(search.config(), sort_keys=True).encode(),
                                         RUN_KEY: json.dumps(run).encode()})
    make_dir(directory, kept=f"the results file {src}")
    dst = directory / f"doe-{key}.parquet"
    atomic_write(dst, lambda tmp: pq.write_table(new, tmp), kept=f"the results file {src}")
    if not pq.read_table(dst).equals(table, check_metadata=False):
        raise RekeyError(f"{dst}: the rows written differ from {src}")  # cannot happen: same table
    old = next((e for e in shipped.read_manifest(directory) if e["file"] == src.name
                and src.resolve().parent == directory.resolve()), None)
    entry = {"file": dst.name, "config_key": key, "sha256": sha256_file(dst), "n_sets": search.n_sets,
             "seed": search.seed}
    if old is not None:
        entry.update({k: v for k, v in old.items() if k not in entry and k not in ("rekeyed_from", "checked_rows")})
    else:
        entry.update({"date": datetime.date.today().isoformat(), "machine": shipped.machine_description()})
        if "elapsed_s_this_session" in run:
            entry["wall_time_s"] = float(run["elapsed_s_this_session"])
        entry.update(shipped.run_note(run))
    entry["rekeyed_from"] = f"{src.name} (sha256 {old_sha})"
    entry["checked_rows"] = ids.tolist()
    shipped.add_entries(directory, [entry], replacing=[src.name] if old is not None else [])
    if old is not None and src.resolve() != dst.resolve():
        src.unlink()
    return entry


__all__ = ["RekeyError", "SAMPLE_SIZE", "check_rows", "rekey", "sample_ids", "search_of"]
