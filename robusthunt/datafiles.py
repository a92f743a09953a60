"""Reading the CSV data files of ``data/`` with errors that name the file and field."""
from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from .errors import RobusthuntError


class DataFileError(RobusthuntError):
    """A data file is missing, malformed, or has a bad value.

    Parameters
    ----------
    path : str or Path
        The data file.
    field : str | None
        The offending field or column, or ``None`` for the file as a whole.
    message : str
        What is wrong.
    """

    def __init__(self, path, field: str | None, message: str):
        self.path, self.field = str(path), field
        where = f"{path}: field '{field}'" if field else str(path)
        super().__init__(f"{where}: {message}")


def read_csv(path: str | Path, columns: list[str]) -> pd.DataFrame:
    """A comment-annotated CSV (``#`` lines) that must have exactly ``columns``.

    Parameters
    ----------
    path : str | Path
        The CSV file.
    columns : list[str]
        The exact column names it must have.

    Returns
    -------
    pd.DataFrame
        The table as read (``#`` comment lines skipped).
    """
    path = Path(path)
    try:
        df = pd.read_csv(path, comment="#", skipinitialspace=True)
    except FileNotFoundError:
        raise DataFileError(path, None, "file not found") from None
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise DataFileError(path, None, f"cannot be parsed as CSV: {exc}") from None
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise DataFileError(path, missing[0], "column missing")
    extra = [c for c in df.columns if c not in columns]
    if extra:
        raise DataFileError(path, extra[0], "unknown column")
    return df


def number(path, field: str, value, allow_empty: bool = False) -> float:
    """A finite float from a CSV cell; empty cells become NaN when allowed.

    Parameters
    ----------
    path : str or Path
        The file, for error messages.
    field : str
        The field, for error messages.
    value : object
        The cell's value.
    allow_empty : bool, default False
        Return NaN for an empty cell instead of raising.

    Returns
    -------
    float
        The finite value (NaN for an allowed empty cell).
    """
    if (value is None or (isinstance(value, float) and math.isnan(value))
            or (isinstance(value, str) and not value.strip())):
        if allow_empty:
            return math.nan
        raise DataFileError(path, field, "is empty")
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise DataFileError(path, field, f"{value!r} is not a number") from None
    if not math.isfinite(out):
        raise DataFileError(path, field, f"{value!r} is not finite")
    return out
