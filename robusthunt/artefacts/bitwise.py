"""Bit-for-bit comparison of two results tables of the design search.

:func:`compare` lists, column by column, where two results tables (e.g. a rerun of the
paper-size search and its shipped file, :func:`robusthunt.artefacts.shipped.reproduce`)
differ: floats bit for bit (0.0 and -0.0 differ, NaN equals NaN), other values by equality.
"""
from __future__ import annotations

import numpy as np
import pandas as pd


def _bits(values: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(values).view(f"u{values.dtype.itemsize}")


def _show(v) -> str:
    return repr(v.item() if hasattr(v, "item") else v)


def compare(a: pd.DataFrame, b: pd.DataFrame, max_rows: int = 3) -> list[str]:
    """Differences between two results tables, column by column; ``[]`` when identical.

    Checks column names (and order), row count, dtypes, and values by position: floats bit
    for bit (NaN equals NaN; 0.0 and -0.0 differ), missing values (<NA>/NaN/None) equal
    only to missing values.  Each message names the column and the first differing rows.

    Parameters
    ----------
    a : pd.DataFrame
        A results table.
    b : pd.DataFrame
        Another results table.
    max_rows : int, default 3
        Differing rows named per column.

    Returns
    -------
    list[str]
        One message per difference.
    """
    out: list[str] = []
    ca, cb = list(a.columns), list(b.columns)
    if ca != cb:
        only_a, only_b = [c for c in ca if c not in cb], [c for c in cb if c not in ca]
        if only_a:
            out.append(f"columns only in the first table: {only_a}")
        if only_b:
            out.append(f"columns only in the second table: {only_b}")
        if not only_a and not only_b:
            out.append(f"column order differs: {ca} vs {cb}")
    if len(a) != len(b):
        out.append(f"row count differs: {len(a)} vs {len(b)}")
        return out
    for c in [c for c in ca if c in cb]:
        sa, sb = a[c], b[c]
        if sa.dtype != sb.dtype:
            out.append(f"column {c!r}: dtype {sa.dtype} vs {sb.dtype}")
            continue
        na_a, na_b = sa.isna().to_numpy(), sb.isna().to_numpy()
        if isinstance(sa.dtype, np.dtype) and sa.dtype.kind in "fc":
            va, vb = sa.to_numpy(), sb.to_numpy()
            differ = ~(na_a & na_b) & (_bits(va) != _bits(vb)) if va.dtype.kind == "f" else \
                ~(na_a & na_b) & ((_bits(va.real) != _bits(vb.real)) | (_bits(va.imag) != _bits(vb.imag)))
        else:
            both = ~na_a & ~na_b
            eq = np.zeros(len(sa), dtype=bool)
            if both.any():
                eq[both] = (sa[both].to_numpy(dtype=object) == sb[both].to_numpy(dtype=object)).astype(bool)
            differ = (na_a != na_b) | (both & ~eq)
        if differ.any():
            rows = np.flatnonzero(differ)
            shown = ", ".join(f"row {i}: {_show(sa.iloc[i])} vs {_show(sb.iloc[i])}" for i in rows[:max_rows])
            out.append(f"column {c!r}: {len(rows)} of {len(sa)} values differ ({shown}"
                       + (", ..." if len(rows) > max_rows else "") + ")")
    return out
