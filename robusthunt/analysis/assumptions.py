"""How much the Table 3 comparison depends on the assumed model values.

Each variant of ``data/sensitivity.toml`` changes one assumed value of the vehicle; for
each, the robust indices of s1–s6 are recomputed and their mean absolute difference from
the published Table 3 reported.  The model's own values stay those of its vehicle file:
this shows the spread the paper's missing data allow, it does not fit them.
"""
from __future__ import annotations

import tomllib
from pathlib import Path

import pandas as pd

from .. import paths
from ..datafiles import DataFileError
from ..model import units
from ..model.vehicle import FIELDS, Vehicle
from . import models, table3
from .models import Setup


def load_variants(path: str | Path | None = None) -> list[dict]:
    """The variants: name, {field: SI value}, reason.

    Parameters
    ----------
    path : str | Path | None, default None
        The TOML file; ``None`` for ``data/sensitivity.toml``.

    Returns
    -------
    list[dict]
        One dict per variant: ``name``, ``changes`` (``{vehicle field: SI value}``) and ``reason``.
    """
    path = Path(path) if path is not None else paths.DATA / "sensitivity.toml"
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    out = []
    for i, v in enumerate(data.get("variant", [])):
        fields = [f.strip() for f in str(v["field"]).split(",")]
        values = v["value"] if isinstance(v["value"], list) else [v["value"]]
        if len(values) != len(fields):
            raise DataFileError(path, f"variant {i + 1}.value", "needs one value per field")
        changes = {}
        for f, val in zip(fields, values):
            if f not in FIELDS:
                raise DataFileError(path, f"variant {i + 1}.field", f"unknown vehicle field {f!r}")
            si = float(val) * units.factor(v["unit"])
            changes[f] = int(si) if FIELDS[f][2] in ("count", "sign") else si
        out.append({"name": v["name"], "changes": changes, "reason": v.get("reason", "")})
    return out


def table3_mae(setup: Setup) -> pd.Series:
    """Mean ``|ours − published|`` [-] per index over s1–s6 for one model (:mod:`robusthunt.analysis.table3`).

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model.

    Returns
    -------
    pd.Series
        Mean absolute difference from the published Table 3 by index, dimensionless.
    """
    return table3.comparison(setup)[1]


def assumption_sensitivity(setup: Setup | None = None, variants: list[dict] | None = None) -> pd.DataFrame:
    """One row per variant (the unchanged model first): MAE of each index against Table 3.

    Parameters
    ----------
    setup : robusthunt.models.Setup, optional
        The model whose vehicle each variant changes (its rule and index settings are
        kept); default the default model read from its files at call time.
    variants : list of dict, optional
        :func:`load_variants` (the default: ``data/sensitivity.toml``).

    Returns
    -------
    pandas.DataFrame
        Columns variant, reason and the MAE [-] of each index.
    """
    setup = models.resolve(setup)
    variants = variants if variants is not None else load_variants()
    rows = [{"variant": f"none ({_source_name(setup.vehicle)} unchanged)", "reason": "", **table3_mae(setup)}]
    for v in variants:
        changed = setup.replace(vehicle=setup.vehicle.replace(**v["changes"]))
        rows.append({"variant": v["name"], "reason": v["reason"], **table3_mae(changed)})
    return pd.DataFrame(rows)


def _source_name(vehicle: Vehicle) -> str:
    """The vehicle's file relative to the repository (``robusthunt/data/models/<name>/vehicle.toml``).

    "the model" if unknown, its name if outside the repository.
    """
    if not vehicle.source:
        return "the model"
    path = Path(vehicle.source)
    try:
        return path.resolve().relative_to(paths.ROOT.resolve()).as_posix()
    except ValueError:
        return path.name
