"""Rendered-notebook currency: is a committed executed notebook still the current one?

The executed notebooks ``docs/notebooks/NN_*.ipynb`` are committed (the documentation shows
them as they are, without re-executing).  Each carries a stamp in its metadata, written by
the Makefile right after papermill has run it::

    metadata.robusthunt = {"source_sha256": "<sha256 of notebooks/NN_*.py>",
                           "config_key": "<key of the design search it used>",
                           "quick": false}

:func:`check` compares the stamp with the current source and the current configuration key
of the paper-size search (``robusthunt.doe.make_setup(n_sets=50000, seed=2023).key()``, which
changes with the model file, hunting rule, index settings, thresholds, design space, sample
and package version), so a rendering older than its source or model is caught by the tests.

Command line::

    python -m robusthunt.rendered stamp NB.ipynb SOURCE.py KEY [--quick true|false]
    python -m robusthunt.rendered check NB.ipynb SOURCE.py KEY      # exit 1 on problems

``KEY`` ``paper`` stands for the paper-size key.  Notebooks are read and written as plain
JSON (no nbformat import), with nbformat's layout (indent 1, sorted keys).
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
from pathlib import Path

STAMP_KEY = "robusthunt"
"""Key of the stamp in the notebook's metadata."""
MAX_BYTES = 2_000_000
"""Largest size of a committed rendered notebook (2 MB)."""
NOT_PAPER = "none"
"""``config_key`` stamped on a rendering that is not the paper-size run (QUICK=1, NB_ARGS)."""


class RenderedError(ValueError):
    """A notebook that cannot be read or stamped (names the file)."""


def sha256_file(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def paper_key() -> str:
    """The configuration key of the paper-size search (50,000 designs, seed 2023)."""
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


def stamp(ipynb_path: str | Path, source_py_path: str | Path, config_key: str, quick: bool | None = None) -> dict:
    """Write ``metadata.robusthunt = {source_sha256, config_key, quick}`` into a notebook.

    ``quick`` defaults to the ``quick`` parameter papermill ran the notebook with
    (``metadata.papermill.parameters``; False when not given).  ``config_key`` ``"paper"``
    stands for the paper-size key.  Returns the stamp.
    """
    path = Path(ipynb_path)
    nb = _read(path)
    info = {"source_sha256": sha256_file(source_py_path), "config_key": _resolve_key(config_key),
            "quick": _papermill_quick(nb) if quick is None else bool(quick)}
    nb.setdefault("metadata", {})[STAMP_KEY] = info
    tmp = path.with_name(f".{path.name}.stamp-{os.getpid()}")
    tmp.write_text(json.dumps(nb, indent=1, sort_keys=True, ensure_ascii=False) + "\n", encoding="utf-8")
    os.replace(tmp, path)
    return info


def check(ipynb_path: str | Path, source_py_path: str | Path, config_key: str,
          max_bytes: int | None = MAX_BYTES) -> list[str]:
    """Problems that make a rendered notebook not current; ``[]`` when it is.

    Missing stamp, source hash differs from ``source_py_path``, configuration key differs
    from ``config_key`` (``"paper"``: the paper-size key), ``quick`` not false, an exception
    recorded by papermill, and (``max_bytes``) a file larger than 2 MB.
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m robusthunt.rendered", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, what in (("stamp", "write the stamp into an executed notebook"),
                       ("check", "check an executed notebook against its source and key (exit 1 on problems)")):
        p = sub.add_parser(name, help=what)
        p.add_argument("notebook", type=Path)
        p.add_argument("source", type=Path, help="the jupytext source notebooks/NN_*.py")
        p.add_argument("key", help="configuration key; 'paper' = the paper-size search's key")
        if name == "stamp":
            p.add_argument("--quick", choices=("true", "false"), default=None,
                           help="default: the quick parameter papermill used")
    args = parser.parse_args(argv)
    try:
        if args.command == "stamp":
            quick = None if args.quick is None else args.quick == "true"
            info = stamp(args.notebook, args.source, args.key, quick)
            print(f"stamped {args.notebook}: key {info['config_key']}, quick {str(info['quick']).lower()}")
            return 0
        problems = check(args.notebook, args.source, args.key)
    except (ValueError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    if not problems:
        print(f"{args.notebook}: current")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
