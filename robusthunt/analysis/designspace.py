"""The design space of Table 2 (``robusthunt/data/paper/design_space.csv``): ranges and five intervals.

Six parameters (kpx, kpy [kN/mm], csx, csy [kN·s/m], kncsx, kncsy [kN/mm]); each range
is split into five intervals numbered 1–5 = Min, Small, Medium, Large, Max (Section 3.1).
"""
from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..datafiles import DataFileError, number, read_csv
from ..model import units


@dataclasses.dataclass(frozen=True)
class DesignSpace:
    """Interval edges of each design parameter, in the paper's units.

    Parameters
    ----------
    names : tuple[str, ...]
        The six parameter names (the order of :data:`robusthunt.model.units.DESIGN_COLUMNS`).
    units : tuple[str, ...]
        The unit of each (kN/mm or kN s/m, Table 2).
    edges : np.ndarray
        Shape (6, 6); row p holds e0 < e1 < ... < e5 of parameter p, paper units.
    source : str, default ''
        The file it was read from.
    """

    names: tuple[str, ...]
    units: tuple[str, ...]
    edges: np.ndarray
    source: str = ""

    @property
    def lower(self) -> np.ndarray:
        """Lower end e0 of each parameter's range, shape (6,), paper units."""
        return self.edges[:, 0]

    @property
    def upper(self) -> np.ndarray:
        """Upper end e5 of each parameter's range, shape (6,), paper units."""
        return self.edges[:, -1]

    def scale(self, unit_sample: np.ndarray) -> np.ndarray:
        """Map an (n, 6) sample in [0, 1) onto the ranges (as scipy.stats.qmc.scale).

        Parameters
        ----------
        unit_sample : np.ndarray
            Sample in the unit cube, shape (n, 6).

        Returns
        -------
        np.ndarray
            Designs in the paper's units, shape (n, 6).
        """
        u = np.asarray(unit_sample, float)
        return self.lower + u * (self.upper - self.lower)

    def normalise(self, designs: np.ndarray) -> np.ndarray:
        """Designs → [0, 1] per parameter (Fig. 3a).

        Parameters
        ----------
        designs : np.ndarray
            Designs in the paper's units, shape (n, 6).

        Returns
        -------
        np.ndarray
            Normalised designs (0 at e0, 1 at e5), same shape.
        """
        return (np.asarray(designs, float) - self.lower) / (self.upper - self.lower)

    def bins(self, designs: np.ndarray) -> np.ndarray:
        """Interval number 1–5 of each value (edges belong to the lower interval; ends clipped).

        Parameters
        ----------
        designs : np.ndarray
            Designs in the paper's units, shape (n, 6) or (6,).

        Returns
        -------
        np.ndarray
            Interval numbers 1–5 (Section 3.1), shape (n, 6), int64.
        """
        d = np.atleast_2d(np.asarray(designs, float))
        out = np.empty(d.shape, dtype=np.int64)
        for p in range(d.shape[1]):
            inner = self.edges[p, 1:-1]
            out[:, p] = np.searchsorted(inner, d[:, p], side="left") + 1
        return out

    def table(self) -> pd.DataFrame:
        """Table 2 as a DataFrame: one row per interval N, one column per parameter.

        Returns
        -------
        pd.DataFrame
            Table 2: index N = 1..5, columns ``"kpx (kN/mm)"`` ..., cells ``"lo~hi"``.
        """
        rows = {f"{n} ({u})": [f"{self.edges[p, k]:g}~{self.edges[p, k + 1]:g}" for k in range(5)]
                for p, (n, u) in enumerate(zip(self.names, self.units))}
        return pd.DataFrame(rows, index=pd.Index(range(1, 6), name="N"))


def load_design_space(path: str | Path | None = None) -> DesignSpace:
    """Read and validate Table 2.

    Parameters
    ----------
    path : str | Path | None, default None
        The CSV file; ``None`` for ``robusthunt/data/paper/design_space.csv``.

    Returns
    -------
    DesignSpace
        The design space; :class:`robusthunt.datafiles.DataFileError` naming the file and field otherwise.
    """
    path = Path(path) if path is not None else paths.DESIGN_SPACE
    cols = ["parameter", "unit"] + [f"e{k}" for k in range(6)]
    df = read_csv(path, cols)
    names = tuple(str(n).strip() for n in df["parameter"])
    if names != units.DESIGN_COLUMNS:
        raise DataFileError(path, "parameter", f"rows must be {units.DESIGN_COLUMNS} in this order, got {names}")
    edges = np.empty((6, 6))
    for p, row in df.iterrows():
        unit = str(row["unit"]).strip()
        if units.normalise_unit(unit) != units.DESIGN_UNITS[p]:
            raise DataFileError(path, f"{names[p]}.unit", f"expected {units.DESIGN_UNITS[p]!r}, got {unit!r}")
        for k in range(6):
            edges[p, k] = number(path, f"{names[p]}.e{k}", row[f"e{k}"])
        if edges[p, 0] <= 0:
            raise DataFileError(path, f"{names[p]}.e0", f"must be positive, got {edges[p, 0]}")
        if np.any(np.diff(edges[p]) <= 0):
            raise DataFileError(path, f"{names[p]}", "interval edges must increase (e0 < e1 < ... < e5)")
    return DesignSpace(names, tuple(units.DESIGN_UNITS), edges, str(path))


def load_paper_search(path: str | Path | None = None) -> dict[str, int]:
    """The paper's design search (Section 2.3): ``n_sets``, ``seed``, ``quick_n_sets``.

    Read from ``robusthunt/data/paper/search.toml`` (the one definition; each value's source is
    written there).  A missing or bad value raises :class:`DataFileError` naming it.

    Parameters
    ----------
    path : str | Path | None, default None
        The TOML file; ``None`` for ``robusthunt/data/paper/search.toml``.

    Returns
    -------
    dict[str, int]
        ``{"n_sets": ..., "seed": ..., "quick_n_sets": ...}``.
    """
    path = Path(path) if path is not None else paths.PAPER_SEARCH
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise DataFileError(path, None, f"cannot read ({exc})") from None
    out = {}
    for field, lo in (("n_sets", 1), ("seed", 0), ("quick_n_sets", 1)):
        v = data.get(field)
        if not isinstance(v, int) or isinstance(v, bool) or v < lo:
            raise DataFileError(path, field, f"must be an integer >= {lo}, got {v!r}")
        out[field] = v
    return out


_PAPER_SEARCH = load_paper_search()
#: designs of the paper's search (Section 2.3), from ``robusthunt/data/paper/search.toml``
PAPER_N_SETS: int = _PAPER_SEARCH["n_sets"]
#: seed of the paper-size search's random designs (assumed), from ``robusthunt/data/paper/search.toml``
PAPER_SEED: int = _PAPER_SEARCH["seed"]
#: designs of a quick run (``make paper QUICK=1``), from ``robusthunt/data/paper/search.toml``
QUICK_N_SETS: int = _PAPER_SEARCH["quick_n_sets"]
