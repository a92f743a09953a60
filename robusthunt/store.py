"""The artefact store: how the package writes, names and verifies its files, defined once.

* :func:`atomic_write` / :func:`write_text_atomic`: a temporary file next to the target,
  then :func:`os.replace`; a reader never sees a half-written file, and a failed write
  leaves the old file.  An OS-level failure (no space, read-only folder, no permission)
  raises :class:`robusthunt.errors.OutputError` naming the path (:func:`make_dir` too).
* :func:`sha256_file`: the sha256 of a file's bytes (shipped results, rendered notebooks).
* :func:`short_hash`: 16 hex digits of a sha256, the length of every artefact key (the keys
  themselves are defined once, over values, in :mod:`robusthunt.key`).
* :data:`METADATA_KEY` / :data:`RUN_KEY`: the parquet schema-metadata keys of a results file.
* :func:`cached_json`: the one front end of the JSON caches (population reports, identifications):
  ``{"key": ..., ...}`` in one file, served when its key is the one asked for.
* :func:`jsonable`: plain JSON data from numpy scalars, tuples and non-finite floats.
* :func:`toml_value`: a Python value as a TOML value (manifest, generated vehicle files).

Imports nothing of the package but :mod:`robusthunt.errors`.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .errors import OutputError

#: parquet schema-metadata key of a search's configuration (JSON) in a results file or chunk
METADATA_KEY = b"robusthunt"
#: parquet schema-metadata key of a run's bookkeeping (elapsed time, stage counts)
RUN_KEY = b"robusthunt_run"
#: length of a configuration key in hex digits
KEY_LENGTH = 16


def _tmp_path(path: Path) -> Path:
    # the pattern ".<name>.tmp-<pid>" is what robusthunt.search.rundir removes after a killed run
    return path.with_name(f".{path.name}.tmp-{os.getpid()}")


def atomic_write(path: str | Path, write: Callable[[Path], Any], fsync: bool = False,
                 kept: str | None = None) -> Path:
    """Write ``path`` atomically: ``write(tmp)`` fills a temporary file, then :func:`os.replace`.

    Parameters
    ----------
    path : str or Path
        The target file.
    write : callable
        Called with the temporary file's path; writes the whole content there.
    fsync : bool
        Flush the temporary file to disk before the rename (the search's chunks).
    kept : str, optional
        What survives a failure, for the error message (default: the earlier ``path``).

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    OutputError
        An OS-level failure (no space, read-only folder, permission): the temporary file
        is removed and the old ``path``, if any, is left as it was.
    """
    path = Path(path)
    tmp = _tmp_path(path)
    try:
        write(tmp)
        if fsync:
            with open(tmp, "rb") as fh:
                os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        raise OutputError(path, exc, kept) from exc
    finally:
        try:
            if tmp.exists():
                tmp.unlink()
        except OSError:
            pass
    return path


def write_text_atomic(path: str | Path, text: str, kept: str | None = None) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically (:func:`atomic_write`) and return the path.

    Parameters
    ----------
    path : str | Path
        The target file.
    text : str
        The whole content.
    kept : str | None, default None
        What survives a failure, for the error message.

    Returns
    -------
    Path
        ``path``.
    """
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"), kept=kept)


def make_dir(path: str | Path, kept: str | None = None) -> Path:
    """``mkdir -p path``; an OS-level failure raises :class:`~robusthunt.errors.OutputError`.

    Parameters
    ----------
    path : str | Path
        The folder, created with its parents.
    kept : str | None, default None
        What survives a failure, for the error message (default ``"nothing was written"``).

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(path, exc, kept or "nothing was written") from exc
    return path


def sha256_file(path: str | Path) -> str:
    """sha256 hex digest (64 digits) of a file's bytes, read in 1 MiB blocks.

    Parameters
    ----------
    path : str | Path
        The file.

    Returns
    -------
    str
        The digest, 64 hexadecimal digits.
    """
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def short_hash(*parts: bytes | str) -> str:
    """The first 16 hex digits of the sha256 of ``parts`` (str as UTF-8), concatenated.

    Parameters
    ----------
    *parts : str or bytes
        The pieces hashed in order (str as UTF-8).

    Returns
    -------
    str
        16 hexadecimal digits (:data:`KEY_LENGTH`).
    """
    h = hashlib.sha256()
    for p in parts:
        h.update(p.encode() if isinstance(p, str) else p)
    return h.hexdigest()[:KEY_LENGTH]


def cached_json(path: str | Path, key: str, compute: Callable[[], dict], force: bool = False,
                error: type[Exception] = ValueError, what: str = "cache") -> dict:
    """The JSON artefact in ``path`` when it holds ``key``; else ``compute()`` stored there with ``key``.

    The one file convention of the JSON caches: one JSON object whose ``"key"`` is the key
    of the values it was computed from (:func:`robusthunt.key.artefact_key`), written
    atomically, indented, keys sorted.

    Parameters
    ----------
    path : str | Path
        The JSON file.
    key : str
        The key of the values asked for.
    compute : Callable[[], dict]
        Computes the artefact (a JSON-able dict) when the file is missing, stale or ``force``.
    force : bool, default False
        Recompute even when the stored key matches.
    error : type[Exception], default ValueError
        Raised, naming the file, for a corrupt file.
    what : str, default "cache"
        What the file is, for that message.

    Returns
    -------
    dict
        The stored or computed artefact, with ``"key"``.
    """
    path = Path(path)
    if not force and path.exists():
        try:
            stored = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise error(f"{path}: corrupt {what} ({exc}); delete it to recompute") from None
        if isinstance(stored, dict) and stored.get("key") == key:
            return stored
    result = {**compute(), "key": key}
    write_text_atomic(path, json.dumps(result, indent=1, sort_keys=True) + "\n")
    return result


def jsonable(x: Any, nonfinite_as_none: bool = False) -> Any:
    """Plain JSON data: dict keys as str, tuples as lists, numpy integers and floats as Python's.

    ``nonfinite_as_none``: infinite and NaN floats become ``None`` (JSON ``null``).

    Parameters
    ----------
    x : Any
        A value: dicts, lists and tuples are converted recursively.
    nonfinite_as_none : bool, default False
        Turn infinite and NaN floats into ``None``.

    Returns
    -------
    Any
        The plain JSON value.
    """
    if isinstance(x, dict):
        return {str(k): jsonable(v, nonfinite_as_none) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v, nonfinite_as_none) for v in x]
    if hasattr(x, "dtype") and getattr(x, "ndim", None) == 0 and x.dtype.kind in "iu":
        return int(x)
    if isinstance(x, float) or (hasattr(x, "dtype") and getattr(x, "ndim", None) == 0 and x.dtype.kind == "f"):
        x = float(x)
        return None if nonfinite_as_none and not math.isfinite(x) else x
    return x


def toml_value(v: Any) -> str:
    """A TOML value: booleans, integers, floats (shortest repr), strings, arrays of those.

    Parameters
    ----------
    v : Any
        A bool, int, float, string (anything else as its ``str``), or a list or tuple of those.

    Returns
    -------
    str
        The value in TOML syntax.
    """
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(int(v))
    if isinstance(v, float):
        return repr(float(v))
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return json.dumps(str(v), ensure_ascii=False)  # a JSON string is a valid TOML basic string
