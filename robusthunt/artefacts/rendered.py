"""Rendered-notebook currency: is a committed executed notebook still the current one?

The executed notebooks ``docs/notebooks/NN_*.ipynb`` are committed (the documentation shows
them as they are, without re-executing).  Each carries a stamp in its metadata, written by
the Makefile right after papermill has run it::

    metadata.robusthunt = {"source_sha256": "<sha256 of notebooks/NN_*.py>",
                           "config_key": "<key of the design search it used>",
                           "quick": false}

:func:`check` compares the stamp with the current source and the current configuration key
of the paper-size search (``robusthunt.search.searchsetup.make_setup(n_sets=50000, seed=2023).key()``, which
changes with the model's values, hunting rule, index settings, thresholds, design space,
sample and solver, :func:`robusthunt.key.artefact_key`), so a rendering older than its source or
model is caught by the tests.

Command line::

    python -m robusthunt.cli.rendered stamp NB.ipynb SOURCE.py KEY [--quick true|false] [--output FINAL.ipynb]
    python -m robusthunt.cli.rendered check NB.ipynb SOURCE.py KEY      # exit 1 on problems

``KEY`` ``paper`` stands for the paper-size key.  Notebooks are read and written as plain
JSON (no nbformat import), with nbformat's layout (indent 1, sorted keys).

Stamping also makes the rendering reproducible (:func:`normalise`): a rerun of the same
source on the same results gives the same bytes, wherever the checkout lies.  Papermill's
and Jupyter's timestamps and durations are removed, the cell ids (random in papermill's
output) are derived from the cell's position and source, and every absolute path of the
checkout (``paths.ROOT``), of Python's standard library and of the home folder is
written relative (``paper/figures/x.pdf``, ``<stdlib>/warnings.py``, ``~/...``).
``tests/test_rendered.py`` checks that the committed renderings hold no absolute path.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import sysconfig
from pathlib import Path

from ..errors import RobusthuntError
from ..store import sha256_file, write_text_atomic

STAMP_KEY = "robusthunt"
"""Key of the stamp in the notebook's metadata."""
MAX_BYTES = 2_000_000
"""Largest size of a committed rendered notebook (2 MB)."""


#: papermill's notebook metadata that changes on every run (removed by :func:`normalise`)
VOLATILE_NOTEBOOK_KEYS = ("start_time", "end_time", "duration")
#: papermill's per-cell metadata that changes on every run; Jupyter's ``execution``
#: (iopub timestamps) goes too
VOLATILE_CELL_KEYS = ("start_time", "end_time", "duration")


class RenderedError(RobusthuntError):
    """A notebook that cannot be read or stamped (names the file)."""


def paper_key() -> str:
    """The configuration key of the paper-size search (50,000 designs, seed 2023).

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    from .shipped import paper_key as key
    return key()


def _resolve_key(key: str) -> str:
    return paper_key() if key == "paper" else key


def _read(path: Path) -> dict:
    try:
        nb = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RenderedError(f"{path}: no such notebook") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise RenderedError(f"{path}: not a notebook (invalid JSON: {exc})") from None
    if not isinstance(nb, dict) or not isinstance(nb.get("cells"), list):
        raise RenderedError(f"{path}: not a notebook (no cells)")
    return nb


def _papermill_quick(nb: dict) -> bool:
    """``quick`` as papermill injected it (the notebooks' default, False, when it did not)."""
    params = nb.get("metadata", {}).get("papermill", {}).get("parameters", {}) or {}
    return bool(params.get("quick", False))


def path_replacements(root: str | Path | None = None) -> list[tuple[str, str]]:
    """(absolute prefix, relative replacement) pairs that :func:`normalise` applies, longest first.

    Parameters
    ----------
    root : str or Path, optional
        The checkout (default ``paths.ROOT``): ``<root>/x`` becomes ``x``, ``<root>`` ``.``.

    Returns
    -------
    list of (str, str)
        Also Python's standard library (``<stdlib>``) and the home folder (``~``).
    """
    from .. import paths
    pairs = {str(Path(root if root is not None else paths.ROOT).resolve()): "."}
    for extra, label in ((sysconfig.get_paths().get("stdlib"), "<stdlib>"), (os.path.expanduser("~"), "~")):
        if extra and len(Path(extra).parts) > 2:     # never "/" or "/root"-like one-part prefixes
            pairs.setdefault(str(Path(extra).resolve()), label)
            pairs.setdefault(str(Path(extra)), label)
    return sorted(pairs.items(), key=lambda kv: -len(kv[0]))


def _relative(text: str, pairs: list[tuple[str, str]]) -> str:
    for prefix, label in pairs:
        if prefix in text:
            # "<root>/x" -> "x", a bare "<root>" -> "."; "<prefix>/x" -> "<label>/x" for the others
            pat = re.compile(re.escape(prefix) + r"(?:(/)|(?![\w.-]))")
            text = pat.sub(lambda m, lab=label: ("" if lab == "." else lab + "/") if m.group(1) else lab, text)
    return text


def _scrub(obj, pairs: list[tuple[str, str]]):
    """``obj`` (notebook JSON) with the absolute paths made relative; image data untouched."""
    if isinstance(obj, str):
        return _relative(obj, pairs)
    if isinstance(obj, list):
        return [_scrub(v, pairs) for v in obj]
    if isinstance(obj, dict):
        return {k: v if k.startswith("image/") else _scrub(v, pairs) for k, v in obj.items()}
    return obj


def cell_id(index: int, cell: dict) -> str:
    """A stable cell id: sha256 of the cell's position, type and source, 12 hex digits.

    Parameters
    ----------
    index : int
        Position of the cell in the notebook (0-based).
    cell : dict
        The cell (its ``cell_type`` and ``source``).

    Returns
    -------
    str
        Unique within a notebook (the position is part of it), valid for nbformat >= 4.5.
    """
    source = cell.get("source", "")
    source = "".join(source) if isinstance(source, list) else str(source)
    return hashlib.sha256(f"{index}\n{cell.get('cell_type', '')}\n{source}".encode()).hexdigest()[:12]


def normalise(nb: dict, output_path: str | Path | None = None, root: str | Path | None = None) -> dict:
    """Make an executed notebook reproducible (in place; returns it).

    Parameters
    ----------
    nb : dict
        The notebook as JSON data.
    output_path : str or Path, optional
        Recorded as papermill's ``output_path`` (the rendering's final name; papermill
        records the temporary file it wrote).
    root : str or Path, optional
        The checkout (default ``paths.ROOT``) whose absolute path is made relative.

    Returns
    -------
    dict
        ``nb`` without papermill's timestamps and durations (notebook and cells) and
        Jupyter's ``execution`` cell metadata, with stable cell ids (:func:`cell_id`), papermill's
        injected-parameters cell tagged ``remove-input`` (the parameters cell above it already shows
        them) and no absolute path (:func:`path_replacements`).
    """
    meta = nb.setdefault("metadata", {})
    pm = meta.get("papermill")
    if isinstance(pm, dict):
        for key in VOLATILE_NOTEBOOK_KEYS:
            pm.pop(key, None)
        if output_path is not None:
            pm["output_path"] = str(output_path)
    for i, cell in enumerate(nb.get("cells", [])):
        cmeta = cell.setdefault("metadata", {})
        cmeta.pop("execution", None)
        if isinstance(cmeta.get("papermill"), dict):
            for key in VOLATILE_CELL_KEYS:
                cmeta["papermill"].pop(key, None)
        tags = cmeta.get("tags", [])
        if "injected-parameters" in tags and "remove-input" not in tags:
            cmeta["tags"] = [*tags, "remove-input"]     # papermill's copy of the parameters: shown once, not twice
        cell["id"] = cell_id(i, cell)
    if nb.get("nbformat", 4) == 4 and nb.get("nbformat_minor", 5) < 5:
        nb["nbformat_minor"] = 5                     # cell ids need nbformat 4.5
    scrubbed = _scrub(nb, path_replacements(root))
    nb.clear()
    nb.update(scrubbed)
    return nb


def stamp(ipynb_path: str | Path, source_py_path: str | Path, config_key: str, quick: bool | None = None,
          output_path: str | Path | None = None) -> dict:
    """Normalise a notebook (:func:`normalise`) and write ``metadata.robusthunt`` into it.

    Parameters
    ----------
    ipynb_path : str or Path
        The executed notebook, rewritten in place.
    source_py_path : str or Path
        Its jupytext source ``notebooks/NN_*.py`` (hashed).
    config_key : str
        Configuration key of the design search it used; ``"paper"`` stands for the
        paper-size key.
    quick : bool, optional
        Default: the ``quick`` parameter papermill ran the notebook with
        (``metadata.papermill.parameters``; False when not given).
    output_path : str or Path, optional
        The rendering's final name, recorded as papermill's ``output_path``.

    Returns
    -------
    dict
        The stamp ``{source_sha256, config_key, quick}``.
    """
    path = Path(ipynb_path)
    nb = _read(path)
    info = {"source_sha256": sha256_file(source_py_path), "config_key": _resolve_key(config_key),
            "quick": _papermill_quick(nb) if quick is None else bool(quick)}
    normalise(nb, output_path)
    nb.setdefault("metadata", {})[STAMP_KEY] = info
    write_text_atomic(path, json.dumps(nb, indent=1, sort_keys=True, ensure_ascii=False) + "\n",
                      kept=f"the unstamped {path} (stamp it again with the same command)")
    return info


def check(ipynb_path: str | Path, source_py_path: str | Path, config_key: str,
          max_bytes: int | None = MAX_BYTES) -> list[str]:
    """Problems that make a rendered notebook not current; ``[]`` when it is.

    Missing stamp, source hash differs from ``source_py_path``, configuration key differs
    from ``config_key`` (``"paper"``: the paper-size key), ``quick`` not false, an exception
    recorded by papermill, and (``max_bytes``) a file larger than 2 MB.

    Parameters
    ----------
    ipynb_path : str | Path
        The rendered notebook.
    source_py_path : str | Path
        Its jupytext source.
    config_key : str
        The configuration key it must carry, or ``"paper"``.
    max_bytes : int | None, default MAX_BYTES
        Largest file size allowed, bytes; ``None`` for no limit.

    Returns
    -------
    list[str]
        The problems, one line each.
    """
    path, source = Path(ipynb_path), Path(source_py_path)
    try:
        nb = _read(path)
    except RenderedError as exc:
        return [str(exc)]
    problems = []
    if max_bytes is not None and path.stat().st_size > max_bytes:
        problems.append(f"{path}: {path.stat().st_size / 1e6:.2f} MB, larger than {max_bytes / 1e6:g} MB")
    meta = nb.get("metadata", {})
    if meta.get("papermill", {}).get("exception"):
        problems.append(f"{path}: papermill recorded an exception (the run failed)")
    info = meta.get(STAMP_KEY)
    if not isinstance(info, dict):
        return problems + [f"{path}: missing stamp (metadata.{STAMP_KEY}); render it with `make paper`"]
    if not source.exists():
        problems.append(f"{path}: source {source} does not exist")
    elif info.get("source_sha256") != sha256_file(source):
        problems.append(f"{path}: source hash differs: {source} changed since it was rendered; rerun `make paper`")
    key = _resolve_key(config_key)
    if info.get("config_key") != key:
        problems.append(f"{path}: configuration key differs: rendered with {info.get('config_key')!r}, "
                        f"current {key!r} (model, data or search settings changed, or not a paper-size run)")
    if info.get("quick") is not False:
        problems.append(f"{path}: quick is {info.get('quick')!r}, not false (a QUICK=1 rendering)")
    return problems
