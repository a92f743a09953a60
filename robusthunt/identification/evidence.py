"""The evidence and the candidates of the identification (issue #7), and the loss on the fit evidence.

* ``robusthunt/data/models/<name>/model_candidates.toml`` — the unstated choices, each with a physical range or a
  list of readings, a prior (the handbook value) and a source (:func:`load_candidates`);
* ``data/evidence.toml`` — every published fact the model can be tested on, with where it
  is in the paper, how it is computed, its tolerance and its role, ``fit`` or ``holdout``
  (:func:`load_evidence`); :func:`fit_targets` collects the fit facts only, reading the
  published values of those facts and of no other;
* :func:`set_losses` — the loss of each Table 3 set on the fit evidence: the squared
  excess of ``|ours − published|`` over the tolerance and the squared violations of the
  Table 1 ranges and of the set's own Section 3.2 condition, in units of ``loss_scale``.

Bad files raise :class:`IdentificationError` naming the file and the field.
"""
from __future__ import annotations

import dataclasses
import hashlib
import math
import tomllib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import paths
from ..analysis.indices import INDEX_NAMES
from ..analysis.thresholds import Thresholds
from ..datafiles import read_csv
from ..errors import RobusthuntError
from ..model import eigen, units
from ..model.vehicle import IDENTIFIABLE

#: index-setting keys of the candidates file → IndexSettings field
SETTINGS_FIELDS = {"std_par.ddof": "ddof_par", "std_lambda.n_conicities": "n_conicities",
                   "std_lambda.ddof": "ddof_lambda"}
RULE_FIELDS = ("f_min_hz", "f_max_hz", "min_wheelset_share", "max_frame_share")
TARGETS = ("vehicle", "rule", "settings")
FACT_KINDS = ("table3", "passes_table1", "condition", "count", "rule_search", "rule_sets")
ROLES = ("fit", "holdout")


class IdentificationError(RobusthuntError):
    """A bad candidates or evidence file, or a cached identification that does not match."""


# ----------------------------------------------------------------------------- data

@dataclasses.dataclass(frozen=True)
class Continuous:
    """A continuous candidate: a value in [min, max] (SI), searched on ``grid`` points.

    Parameters
    ----------
    field : str
        The field it sets (a vehicle field, a rule field or an index setting).
    target : str
        ``"vehicle"``, ``"rule"`` or ``"settings"``.
    unit : str
        The unit the file gives it in.
    min : float
        Lower end of the physical range, SI.
    max : float
        Upper end of the physical range, SI.
    grid : int
        Number of grid points of the screen (1: the prior alone).
    prior : float
        The handbook value, SI.
    reason : str, default ''
        Why it is a candidate.
    source : str, default ''
        Where the range comes from.
    physical_limit : str, default ''
        ``"min"`` or ``"max"``: that end of the range is a physical limit (a value may be adopted
        there); ``""``: neither end is (an adopted value within ``bound_flag_fraction`` of an end
        is at a bound).  Left out of the key when empty.
    physical_limit_source : str, default ''
        Why that end is a physical limit (required with ``physical_limit``; descriptive).
    """

    field: str
    target: str
    unit: str
    min: float
    max: float
    grid: int
    prior: float
    reason: str = ""
    source: str = ""
    physical_limit: str = dataclasses.field(default="", metadata={"key_omit_default": True})
    physical_limit_source: str = ""

    def values(self) -> np.ndarray:
        """The grid points; ``grid = 1``: the prior alone (the value is refined, not gridded).

        Returns
        -------
        np.ndarray
            The grid points, SI, shape (grid,).
        """
        if self.grid == 1:
            return np.array([self.prior])
        return np.linspace(self.min, self.max, self.grid)


@dataclasses.dataclass(frozen=True)
class Discrete:
    """A discrete candidate: one of ``values``; ``prior`` is the handbook reading.

    Parameters
    ----------
    field : str
        The field it sets.
    target : str
        ``"vehicle"``, ``"rule"`` or ``"settings"``.
    values : tuple
        The readings it may take.
    prior : Any
        The handbook reading, one of ``values``.
    reason : str, default ''
        Why it is a candidate.
    source : str, default ''
        Where the readings come from.
    """

    field: str
    target: str
    values: tuple
    prior: Any
    reason: str = ""
    source: str = ""


@dataclasses.dataclass(frozen=True)
class Candidates:
    """The contents of a model's ``model_candidates.toml``.

    Parameters
    ----------
    continuous : tuple[Continuous, ...]
        The continuous candidates.
    discrete : tuple[Discrete, ...]
        The discrete candidates.
    held : tuple[dict, ...]
        Choices held at their handbook value, as written.
    not_identifiable : tuple[dict, ...]
        Choices the evidence cannot tell, as written.
    settings : dict
        The ``[settings]`` table (base files, screen and refine settings, ``loss_scale``, ...).
    path : str
        The file read.
    sha256 : str
        SHA-256 of its bytes, hex.
    """

    continuous: tuple[Continuous, ...]
    discrete: tuple[Discrete, ...]
    held: tuple[dict, ...]
    not_identifiable: tuple[dict, ...]
    settings: dict
    path: str
    sha256: str

    def base_files(self) -> tuple[Path, Path, Path]:
        """The base model's files named in ``[settings]``, relative to the candidates file.

        Returns
        -------
        vehicle : Path
            The base vehicle file.
        rule : Path
            The base hunting-rule file.
        settings : Path
            The base index-settings file.
        """
        root = Path(self.path).parent
        return tuple(root / self.settings[k] for k in ("base_vehicle", "base_rule", "base_settings"))


def _need(table: Mapping, key: str, path, where: str):
    if key not in table:
        raise IdentificationError(f"{path}: field '{where}.{key}': missing")
    return table[key]


def _number(x, path, where: str) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
        raise IdentificationError(f"{path}: field '{where}': {x!r} is not a finite number")
    return float(x)


def _check_target(target: str, field: str, path, where: str) -> None:
    if target not in TARGETS:
        raise IdentificationError(f"{path}: field '{where}.target': must be one of {TARGETS}, got {target!r}")
    ok = {"vehicle": field in IDENTIFIABLE, "rule": field in RULE_FIELDS, "settings": field in SETTINGS_FIELDS}[target]
    if not ok:
        raise IdentificationError(f"{path}: field '{where}.field': {field!r} cannot be a {target} candidate")


def load_candidates(path: str | Path | None = None) -> Candidates:
    """Read and validate the candidates file (values converted to SI).

    Parameters
    ----------
    path : str | Path | None, default None
        The TOML file; ``None`` for the identified model's (:data:`robusthunt.paths.MODEL_CANDIDATES`).

    Returns
    -------
    Candidates
        The candidates, SI; :class:`IdentificationError` naming the file and field otherwise.
    """
    path = Path(path) if path is not None else paths.MODEL_CANDIDATES
    try:
        raw = path.read_bytes()
        data = tomllib.loads(raw.decode("utf-8"))
    except (OSError, tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise IdentificationError(f"{path}: cannot read candidates: {exc}") from None
    settings = dict(_need(data, "settings", path, "file"))
    for key in ("base_vehicle", "base_rule", "base_settings", "screen_n_par", "refine_method", "refine_maxfev",
                "profile_delta", "bound_flag_fraction", "holdout_n_sets", "holdout_seed", "loss_scale", "solver"):
        _need(settings, key, path, "settings")
    if int(settings.get("refine_restarts", 1)) < 1:
        raise IdentificationError(f"{path}: field 'settings.refine_restarts': must be >= 1")
    if settings["solver"] not in eigen.SOLVERS:
        raise IdentificationError(f"{path}: field 'settings.solver': must be one of {', '.join(eigen.SOLVERS)}, "
                                  f"got {settings['solver']!r}")
    cont = []
    for i, c in enumerate(data.get("continuous", [])):
        where = f"continuous[{i}]"
        field = str(_need(c, "field", path, where))
        _check_target(str(_need(c, "target", path, where)), field, path, where)
        f = units.factor(str(_need(c, "unit", path, where)))
        lo, hi = (_number(_need(c, k, path, where), path, f"{where}.{k}") * f for k in ("min", "max"))
        if not lo < hi:
            raise IdentificationError(f"{path}: field '{where}.min': range upside down or empty ({lo} >= {hi})")
        prior = _number(_need(c, "prior", path, where), path, f"{where}.prior") * f
        if not lo <= prior <= hi:
            raise IdentificationError(f"{path}: field '{where}.prior': {prior} outside [{lo}, {hi}]")
        grid = int(_need(c, "grid", path, where))
        if grid < 1:
            raise IdentificationError(f"{path}: field '{where}.grid': must be >= 1 (1: refined from the prior only)")
        limit = str(c.get("physical_limit", ""))
        if limit not in ("", "min", "max"):
            raise IdentificationError(f"{path}: field '{where}.physical_limit': must be 'min' or 'max', got {limit!r}")
        if limit and not str(c.get("physical_limit_source", "")).strip():
            raise IdentificationError(f"{path}: field '{where}.physical_limit_source': missing (a declared "
                                      "physical limit needs its source)")
        cont.append(Continuous(field, c["target"], c["unit"], lo, hi, grid, prior, c.get("reason", ""),
                               c.get("source", ""), limit, str(c.get("physical_limit_source", ""))))
    disc = []
    for i, d in enumerate(data.get("discrete", [])):
        where = f"discrete[{i}]"
        field = str(_need(d, "field", path, where))
        _check_target(str(_need(d, "target", path, where)), field, path, where)
        values = tuple(_need(d, "values", path, where))
        if not values or len(set(values)) != len(values):
            raise IdentificationError(f"{path}: field '{where}.values': must be a non-empty list of distinct values")
        prior = _need(d, "prior", path, where)
        if prior not in values:
            raise IdentificationError(f"{path}: field '{where}.prior': {prior!r} is not one of the values")
        disc.append(Discrete(field, d["target"], values, prior, d.get("reason", ""), d.get("source", "")))
    fields = [c.field for c in cont] + [d.field for d in disc]
    if len(set(fields)) != len(fields):
        raise IdentificationError(f"{path}: a candidate field appears twice")
    return Candidates(tuple(cont), tuple(disc), tuple(data.get("held", [])), tuple(data.get("not_identifiable", [])),
                      settings, str(path), hashlib.sha256(raw).hexdigest())


def load_evidence(path: str | Path | None = None) -> pd.DataFrame:
    """The evidence catalogue as a table (one row per fact), validated.

    Parameters
    ----------
    path : str | Path | None, default None
        The TOML file; ``None`` for ``data/evidence.toml``.

    Returns
    -------
    pd.DataFrame
        One row per fact: key, kind, where, computed, reference, role and the fact's own fields.
    """
    path = Path(path) if path is not None else paths.EVIDENCE
    try:
        facts = tomllib.loads(path.read_text(encoding="utf-8")).get("fact", [])
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise IdentificationError(f"{path}: cannot read evidence: {exc}") from None
    rows = []
    for i, f in enumerate(facts):
        where = f"fact[{i}]"
        for key in ("key", "kind", "where", "computed", "reference", "role"):
            _need(f, key, path, where)
        if f["role"] not in ROLES:
            raise IdentificationError(f"{path}: field '{where}.role': must be one of {ROLES}, got {f['role']!r}")
        if f["kind"] not in FACT_KINDS:
            raise IdentificationError(f"{path}: field '{where}.kind': unknown kind {f['kind']!r}")
        if f["kind"] == "table3" and f.get("index") not in INDEX_NAMES:
            raise IdentificationError(f"{path}: field '{where}.index': unknown index {f.get('index')!r}")
        rows.append(f)
    df = pd.DataFrame(rows)
    if df["key"].duplicated().any():
        raise IdentificationError(f"{path}: fact key {df['key'][df['key'].duplicated()].iloc[0]!r} appears twice")
    return df


@dataclasses.dataclass(frozen=True)
class FitTargets:
    """The fit evidence in arrays: one row per Table 3 set.

    ``values``/``tol`` are (n_sets, 4) in the order of INDEX_NAMES, NaN where a value is
    not a fit fact; ``passes`` marks sets said to pass Table 1; ``condition`` is the
    number of the Section 3.2 condition a set is said to meet (0: none).

    Parameters
    ----------
    sets : tuple[str, ...]
        Names of the Table 3 sets.
    designs : np.ndarray
        Their designs, shape (n_sets, 6), paper units.
    values : np.ndarray
        Published index values of the fit facts, shape (n_sets, 4), NaN elsewhere.
    tol : np.ndarray
        Tolerances of those facts, shape (n_sets, 4), dimensionless.
    passes : np.ndarray
        Shape (n_sets,): the set is said to pass Table 1.
    condition : np.ndarray
        Shape (n_sets,): number of the Section 3.2 condition the set is said to meet, 0 for none.
    n_facts : int
        Number of fit facts.
    """

    sets: tuple[str, ...]
    designs: np.ndarray
    values: np.ndarray
    tol: np.ndarray
    passes: np.ndarray
    condition: np.ndarray
    n_facts: int


def fit_targets(evidence: pd.DataFrame, table3_path: str | Path | None = None) -> FitTargets:
    """Collect the ``fit`` facts; published values are read for those facts only.

    Parameters
    ----------
    evidence : pd.DataFrame
        The evidence (:func:`load_evidence`).
    table3_path : str | Path | None, default None
        The published Table 3; ``None`` for ``robusthunt/data/paper/table3.csv``.

    Returns
    -------
    FitTargets
        The fit evidence.
    """
    table3_path = Path(table3_path) if table3_path is not None else paths.PAPER_TABLE3
    paper = read_csv(table3_path, ["set", *units.DESIGN_COLUMNS, *INDEX_NAMES])
    fit = evidence[evidence["role"] == "fit"]
    sets = tuple(str(s) for s in paper["set"])
    values = np.full((len(sets), len(INDEX_NAMES)), np.nan)
    tol = np.zeros_like(values)
    passes = np.zeros(len(sets), bool)
    cond = np.zeros(len(sets), int)
    for f in fit.to_dict("records"):
        if f.get("set") not in sets:
            raise IdentificationError(f"evidence: fact {f['key']!r}: unknown set {f.get('set')!r}")
        i = sets.index(f["set"])
        if f["kind"] == "table3":
            j = INDEX_NAMES.index(f["index"])
            values[i, j] = float(paper.iloc[i][f["index"]])
            tol[i, j] = float(f["tolerance"])
        elif f["kind"] == "passes_table1":
            passes[i] = True
        elif f["kind"] == "condition":
            cond[i] = int(f["condition"])
        else:
            raise IdentificationError(f"evidence: fact {f['key']!r}: kind {f['kind']!r} cannot be a fit fact")
    return FitTargets(sets, paper[list(units.DESIGN_COLUMNS)].to_numpy(float), values, tol, passes, cond, len(fit))



def _violation(x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    v = np.maximum(lo - x, 0.0) + np.maximum(x - hi, 0.0)
    return np.where(np.isfinite(x), v, 1.0)


def set_losses(pred: np.ndarray, targets: FitTargets, thresholds: Thresholds, conditions, scale: float) -> np.ndarray:
    """Loss of each set on the fit evidence (module docstring); pred (..., n_sets, 4) → (..., n_sets).

    Parameters
    ----------
    pred : np.ndarray
        Our indices, shape (..., n_sets, 4) in the order of INDEX_NAMES.
    targets : FitTargets
        The fit evidence.
    thresholds : Thresholds
        Table 1.
    conditions : list of SingleIndexCondition
        The Section 3.2 conditions.
    scale : float
        The loss unit ``loss_scale``, dimensionless.

    Returns
    -------
    np.ndarray
        Loss of each set, shape (..., n_sets), dimensionless.
    """
    dev = np.where(np.isfinite(pred), pred - np.nan_to_num(targets.values), 1.0)
    excess = np.maximum(np.abs(dev) - targets.tol, 0.0) / scale
    loss = np.where(np.isnan(targets.values), 0.0, excess ** 2).sum(axis=-1)
    for j, name in enumerate(INDEX_NAMES):
        c = thresholds[name]
        v = _violation(pred[..., j], c.min, c.max) / scale
        loss = loss + np.where(targets.passes, v ** 2, 0.0)
    for c in conditions:
        j = INDEX_NAMES.index(c.index)
        v = _violation(pred[..., j], c.min, c.max) / scale
        loss = loss + np.where(targets.condition == c.number, v ** 2, 0.0)
    return loss


def acceptance(path: str | Path | None = None) -> dict:
    """The acceptance criteria of the identified model (``[acceptance]`` of data/evidence.toml).

    Parameters
    ----------
    path : str | Path | None, default None
        The TOML file; ``None`` for ``data/evidence.toml``.

    Returns
    -------
    dict
        The ``[acceptance]`` table.
    """
    path = Path(path) if path is not None else paths.EVIDENCE
    try:
        return dict(tomllib.loads(path.read_text(encoding="utf-8"))["acceptance"])
    except KeyError:
        raise IdentificationError(f"{path}: no [acceptance] table") from None


def prediction_criteria(path: str | Path | None = None) -> dict:
    """The per-set prediction criteria (``[prediction_report]`` of data/evidence.toml).

    Parameters
    ----------
    path : str | Path | None, default None
        The TOML file; ``None`` for ``data/evidence.toml``.

    Returns
    -------
    dict
        ``min_sets_beating_unfitted`` (int ≥ 1); :class:`IdentificationError` naming the file and field otherwise.
    """
    path = Path(path) if path is not None else paths.EVIDENCE
    table = tomllib.loads(path.read_text(encoding="utf-8")).get("prediction_report")
    if table is None:
        raise IdentificationError(f"{path}: no [prediction_report] table")
    n = table.get("min_sets_beating_unfitted")
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise IdentificationError(f"{path}: field 'prediction_report.min_sets_beating_unfitted': "
                                  f"must be an integer >= 1, got {n!r}")
    return {"min_sets_beating_unfitted": n}

