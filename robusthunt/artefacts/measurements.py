"""Measured wall times (``data/measurements.toml``) and the README's table made from them.

The README quotes no time by hand: its block ``timings`` (:mod:`robusthunt.artefacts.readme`) is
:func:`markdown_table` of the newest measurement of each command.
"""
from __future__ import annotations

import tomllib
from pathlib import Path

from .. import paths
from ..errors import RobusthuntError

FILE = paths.DATA / "measurements.toml"


class MeasurementsError(RobusthuntError):
    """A bad measurements file or README markers."""


def load(path: str | Path | None = None) -> list[dict]:
    """The measurements (what, note, seconds, date), file order; errors name file and field.

    Parameters
    ----------
    path : str | Path | None, default None
        The TOML file; ``None`` for the measurements file.

    Returns
    -------
    list[dict]
        One dict per ``[[measurement]]``.
    """
    path = Path(path) if path is not None else FILE
    try:
        rows = tomllib.loads(path.read_text(encoding="utf-8")).get("measurement", [])
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise MeasurementsError(f"{path}: cannot read: {exc}") from None
    for i, r in enumerate(rows):
        for key in ("what", "seconds", "date"):
            if key not in r:
                raise MeasurementsError(f"{path}: field 'measurement[{i}].{key}': missing")
        if not isinstance(r["seconds"], (int, float)) or r["seconds"] <= 0:
            raise MeasurementsError(f"{path}: field 'measurement[{i}].seconds': must be a positive number")
    return rows


def newest(rows: list[dict]) -> list[dict]:
    """The newest measurement of each command (by date, then file order), in first-seen order.

    Parameters
    ----------
    rows : list[dict]
        Measurements (:func:`load`).

    Returns
    -------
    list[dict]
        The newest of each ``what``.
    """
    out: dict[str, dict] = {}
    for r in rows:
        if r["what"] not in out or str(r["date"]) >= str(out[r["what"]]["date"]):
            out[r["what"]] = r
    return list(out.values())


def duration(seconds: float) -> str:
    """``1794`` → ``"29 min 54 s"``; under a minute ``"42 s"``.

    Parameters
    ----------
    seconds : float
        Duration, s.

    Returns
    -------
    str
        The duration in words.
    """
    s = int(round(seconds))
    return f"{s // 60} min {s % 60} s" if s >= 60 else f"{s} s"


def markdown_table(rows: list[dict] | None = None) -> str:
    """The README's table of times (newest of each command).

    Parameters
    ----------
    rows : list[dict] | None, default None
        Measurements; ``None`` to read them.

    Returns
    -------
    str
        The Markdown table.
    """
    rows = newest(rows if rows is not None else load())
    lines = ["| command | what ran | wall time | measured |", "|---|---|---:|---|"]
    lines += [f"| `{r['what']}` | {r.get('note', '')} | {duration(r['seconds'])} | {r['date']} |" for r in rows]
    return "\n".join(lines)
