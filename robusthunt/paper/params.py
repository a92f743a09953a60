"""Notebook parameters: what each notebook accepts, their validation and conversion.

Every notebook in ``notebooks/`` has a papermill ``parameters`` cell; its first cells
call :func:`check_parameters`, which rejects unknown names, wrong types, values outside
an index's meaningful range and upside-down ranges with a :class:`ParameterError` that
names the parameter and says what to change.  :class:`OutputFolders` says where a
notebook writes.
"""
from __future__ import annotations

import dataclasses
import difflib
import math
import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .. import paths
from ..analysis import models
from ..analysis.designspace import PAPER_N_SETS, PAPER_SEED, QUICK_N_SETS
from ..analysis.models import Setup
from ..analysis.thresholds import SingleIndexCondition, Thresholds, load_conditions
from ..errors import RobusthuntError
from ..names import INDEX_NAMES, PARAMETER_NAMES, PARAMETER_UNITS

#: the range in which a bound of each index means something: ζ = ``Re(s)/|s|`` lies in
#: [-1, 1]; a standard deviation is >= 0 (and a std of values in [-1, 1] is <= 1)
MEANINGFUL_RANGE = {"zeta_low": (-1.0, 1.0), "zeta_norm": (-1.0, 1.0), "std_par": (0.0, 1.0),
                    "std_lambda": (0.0, 1.0)}


class ParameterError(RobusthuntError):
    """A bad notebook parameter; the message names it and says what is allowed."""


#: threshold parameter -> (index, bound) of Table 1
THRESHOLD_PARAMETERS = {"zeta_low_min": ("zeta_low", "min"), "zeta_low_max": ("zeta_low", "max"),
                        "zeta_norm_min": ("zeta_norm", "min"), "zeta_norm_max": ("zeta_norm", "max"),
                        "std_par_max": ("std_par", "max"), "std_lambda_max": ("std_lambda", "max")}
#: condition parameter -> (condition number, bound) of Section 3.2
CONDITION_PARAMETERS = {"cond1_zeta_low_min": (1, "min"), "cond1_zeta_low_max": (1, "max"),
                        "cond2_std_par_max": (2, "max"), "cond3_std_lambda_max": (3, "max")}

_SEARCH = {**{k: "optional_float" for k in THRESHOLD_PARAMETERS},
           "n_sets": "optional_positive_int", "quick_n_sets": "optional_positive_int",
           "seed": "optional_nonnegative_int",
           "method": "method", "results_dir": "path", "workers": "optional_positive_int", "progress": "bool",
           "allow_new_search": "bool"}
#: search parameters that a notebook leaves None to take the value of ``robusthunt/data/paper/search.toml``
#: (:func:`robusthunt.analysis.designspace.load_paper_search`); :func:`check_parameters` fills them in
SEARCH_DEFAULTS = {"quick_n_sets": QUICK_N_SETS, "seed": PAPER_SEED}
_COMMON = {"quick": "bool", "output_dir": "path"}
#: the model a notebook computes with (robusthunt.models; loaded by :func:`model_setup`)
_MODEL = {"model_name": "model"}
_LOCI = {"locus_conicity": "positive_float", "locus_speed_min_kmh": "positive_float",
         "locus_speed_max_kmh": "positive_float", "locus_n_speeds": "count",
         "locus_speed_kmh": "positive_float", "locus_conicity_min": "positive_float",
         "locus_conicity_max": "positive_float", "locus_n_conicities": "count",
         "map_speed_min_kmh": "positive_float", "map_speed_max_kmh": "positive_float", "map_n_speeds": "count",
         "map_conicity_min": "positive_float", "map_conicity_max": "positive_float", "map_n_conicities": "count",
         "critical_conicities": "positive_floats", "f_max_hz": "positive_float"}
#: notebook 05 (beyond the paper): Sobol' indices (SALib) and NSGA-II vs DOE (pymoo).
#: None = the full-mode default, or the quick one when ``quick`` (see the notebook).
_BEYOND = {"gsa_n": "optional_power_of_two", "gsa_seed": "nonnegative_int",
           "gsa_std_par_samples": "optional_positive_int", "gsa_resamples": "positive_int",
           "check_n_designs": "optional_count", "moo_seeds": "seeds", "doe_seeds": "seeds",
           "pop_size": "optional_count", "n_gen": "optional_positive_int",
           "moo_std_par_samples": "optional_positive_int", "ks": "optional_positive_ints"}

#: the parameters of each notebook (name -> kind); the notebooks' ``parameters`` cells
#: hold exactly these names (tests/test_notebooks.py checks it).
PARAMETERS: dict[str, dict[str, str]] = {
    "00_identification": {**_COMMON, "force": "bool"},
    "01_vehicle_model": {**_COMMON, **_MODEL, "nominal_design": "optional_design",
                         "nominal_speed_kmh": "positive_float",
                         "nominal_conicity": "positive_float"},
    "02_design_process": {**_COMMON, **_MODEL, **_SEARCH},
    "03_matching_rules": {**_COMMON, **_MODEL, **_SEARCH, **{k: "optional_float" for k in CONDITION_PARAMETERS}},
    "04_stability_analysis": {**_COMMON, **_MODEL, **{k: "optional_float" for k in THRESHOLD_PARAMETERS}, **_LOCI},
    "05_beyond_the_paper": {**_COMMON, **_BEYOND},
}


def _is_number(x) -> bool:
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, bool)


def _as_bool(name: str, x) -> bool:
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, str) and x.strip().lower() in ("true", "false", "1", "0", "yes", "no"):
        return x.strip().lower() in ("true", "1", "yes")
    if _is_number(x) and x in (0, 1):
        return bool(x)
    raise ParameterError(f"parameter '{name}' must be True or False, got {x!r}")


def _as_int(name: str, x, lo: int) -> int:
    if _is_number(x) and float(x).is_integer():
        x = int(x)
    elif isinstance(x, str):
        try:
            x = int(x.replace("_", "").replace(",", ""))
        except ValueError:
            pass
    if not isinstance(x, int) or isinstance(x, bool) or x < lo:
        raise ParameterError(f"parameter '{name}' must be an integer >= {lo}, got {x!r}")
    return x


def _as_float(name: str, x, positive: bool = False) -> float:
    if isinstance(x, str):
        try:
            x = float(x)
        except ValueError:
            pass
    if not _is_number(x) or not math.isfinite(float(x)) or (positive and float(x) <= 0):
        raise ParameterError(f"parameter '{name}' must be a finite number{' > 0' if positive else ''}, got {x!r}")
    return float(x)


def _convert(name: str, kind: str, x):
    if kind == "bool":
        return _as_bool(name, x)
    if kind == "path":
        if x is None:
            return None
        if not isinstance(x, (str, Path)) or not str(x).strip():
            raise ParameterError(f"parameter '{name}' must be a folder path (a string) or None, got {x!r}")
        return Path(x)
    if kind == "model":
        if x not in paths.MODELS:
            raise ParameterError(f"parameter '{name}' must be one of {', '.join(map(repr, paths.MODELS))}, got {x!r}")
        return str(x)
    if kind == "method":
        if x not in ("random", "lhs", "sobol"):
            raise ParameterError(f"parameter '{name}' must be 'random', 'lhs' or 'sobol', got {x!r}")
        return x
    if kind.startswith("optional_") and x is None:
        return None
    base = kind.removeprefix("optional_")
    if base == "float":
        return _as_float(name, x)
    if base == "positive_float":
        return _as_float(name, x, positive=True)
    if base in ("positive_int", "count"):
        return _as_int(name, x, 2 if base == "count" else 1)
    if base == "nonnegative_int":
        return _as_int(name, x, 0)
    if base == "positive_floats":
        if isinstance(x, str):
            x = [s for s in re.split(r"[,\s]+", x.strip("[]() ")) if s]
        if not isinstance(x, (list, tuple)) or not x:
            raise ParameterError(f"parameter '{name}' must be a non-empty list of numbers > 0, got {x!r}")
        return [_as_float(f"{name}[{i}]", v, positive=True) for i, v in enumerate(x)]
    if base == "power_of_two":
        n = _as_int(name, x, 1)
        if n & (n - 1):
            raise ParameterError(f"parameter '{name}' must be a power of 2 (Saltelli's scheme), got {n}")
        return n
    if base in ("positive_ints", "seeds"):
        lo = 0 if base == "seeds" else 1
        if isinstance(x, str):
            x = [s for s in re.split(r"[,\s]+", x.strip("[]() ")) if s]
        if not isinstance(x, (list, tuple)) or not x:
            raise ParameterError(f"parameter '{name}' must be a non-empty list of integers >= {lo}, got {x!r}")
        out = [_as_int(f"{name}[{i}]", v, lo) for i, v in enumerate(x)]
        if base == "seeds" and len(set(out)) != len(out):
            raise ParameterError(f"parameter '{name}': the seeds must be distinct, got {out}")
        return out
    if base == "design":
        if isinstance(x, str):
            x = [s for s in re.split(r"[,\s]+", x.strip("[]() ")) if s]
        if not isinstance(x, (list, tuple)) or len(x) != 6:
            raise ParameterError(f"parameter '{name}' must be 6 numbers {PARAMETER_NAMES} "
                                 f"in {PARAMETER_UNITS}, or None, got {x!r}")
        return [_as_float(f"{name}[{c}]", v, positive=True) for c, v in zip(PARAMETER_NAMES, x)]
    raise AssertionError(f"unknown parameter kind {kind!r}")  # pragma: no cover


def check_parameters(namespace: Mapping[str, Any], notebook: str, before: Iterable[str] = ()) -> dict[str, Any]:
    """Validate a notebook's parameters → dict of converted values.

    Raises :class:`ParameterError` for an unknown name, a missing parameter, a value of
    the wrong type, or a range with min > max (after the defaults of ``data/`` are
    filled in, see :func:`search_thresholds` and :func:`condition_list`).  ``seed`` and
    ``quick_n_sets`` left None become the values of ``robusthunt/data/paper/search.toml``
    (:data:`SEARCH_DEFAULTS`).

    Parameters
    ----------
    namespace : Mapping[str, Any]
        the notebook's ``globals()`` after the parameters (and papermill's
        injected parameters) ran.
    notebook : str
        notebook name (a key of :data:`PARAMETERS`).
    before : Iterable[str], default ()
        names defined before the parameters cell; any other new name that is not
        a parameter of this notebook was injected by mistake (a typo, or a parameter of
        another notebook) and is rejected.  Names starting with ``_`` are ignored
        (IPython's own).

    Returns
    -------
    dict[str, Any]
        Parameter name → converted value.
    """
    spec = PARAMETERS[notebook]
    before = set(before)
    unknown = sorted(n for n in namespace if n not in before and n not in spec and not n.startswith("_"))
    if unknown:
        hints = []
        for n in unknown:
            close = difflib.get_close_matches(n, list(spec), n=1)
            hints.append(f"'{n}'" + (f" (did you mean '{close[0]}'?)" if close else ""))
        raise ParameterError(f"unknown parameter {', '.join(hints)} for notebook {notebook}; "
                             f"its parameters are: {', '.join(spec)}")
    missing = [n for n in spec if n not in namespace]
    if missing:
        raise ParameterError(f"notebook {notebook}: parameter {missing[0]!r} is not defined in its parameters cell")
    out = {n: _convert(n, kind, namespace[n]) for n, kind in spec.items()}
    out.update({n: SEARCH_DEFAULTS[n] for n in spec if n in SEARCH_DEFAULTS and out[n] is None})
    if any(k in out for k in THRESHOLD_PARAMETERS):
        search_thresholds(out, model_setup(out).thresholds)
    if any(k in out for k in CONDITION_PARAMETERS):
        condition_list(out)
    if "allow_new_search" in out:
        search_guard(out)
    for lo, hi in (("locus_speed_min_kmh", "locus_speed_max_kmh"), ("locus_conicity_min", "locus_conicity_max"),
                   ("map_speed_min_kmh", "map_speed_max_kmh"), ("map_conicity_min", "map_conicity_max")):
        if lo in out and out[lo] >= out[hi]:
            raise ParameterError(f"parameters '{lo}' ({out[lo]}) must be below '{hi}' ({out[hi]})")
    return out


def search_plan(params: Mapping[str, Any]):
    """What the notebook's design search will do (:func:`robusthunt.paper.cache.plan_search`), solving nothing.

    Parameters
    ----------
    params : Mapping[str, Any]
        The checked parameters of a notebook with search parameters (02, 03).

    Returns
    -------
    robusthunt.paper.cache.SearchPlan
        Read the stored search, re-filter a stored one, or run a new one (with its expected time).
    """
    from . import cache
    setup = model_setup(params)
    return cache.plan_search(effective_n_sets(params), params["seed"], search_thresholds(params, setup.thresholds),
                             params["results_dir"], params["method"], setup)


def search_guard(params: Mapping[str, Any]) -> None:
    """Refuse a new paper-size search that ``allow_new_search`` does not ask for.

    A threshold wider than the stored search's, another seed or method needs a new search
    of the paper's 50,000 designs (half an hour or more); it starts only with
    ``-p allow_new_search True``.  Smaller searches (``quick``, an explicit smaller
    ``n_sets``) are not guarded: :class:`robusthunt.paper.cache.SearchPlan` states their time.

    Parameters
    ----------
    params : Mapping[str, Any]
        The checked parameters (``allow_new_search`` among them).

    Raises
    ------
    ParameterError
        Naming the search, its expected time and the parameter that allows it.
    """
    if params.get("allow_new_search"):
        return
    plan = search_plan(params)
    if plan.needs_permission:
        when = "" if plan.estimate_s is None else f" (about {round(plan.estimate_s / 60):.0f} min, {plan.basis})"
        raise ParameterError(f"these parameters need a NEW search of {plan.n_sets:,} designs{when}: no stored "
                             "search has these designs and thresholds that contain them; add "
                             "-p allow_new_search True to run it, or keep the thresholds inside Table 1's")


def _bounds(params: Mapping[str, Any], index: str, lo: float, hi: float,
            bound_of: Mapping[str, str]) -> tuple[float, float]:
    """(min, max) of one index with the given parameters applied (``None`` keeps ``lo``/``hi``).

    ``bound_of`` maps each parameter that sets a bound of this index to "min" or "max".
    A bound outside the index's :data:`MEANINGFUL_RANGE` is refused, naming the parameter.
    """
    allowed_lo, allowed_hi = MEANINGFUL_RANGE[index]
    for pname, bound in bound_of.items():
        if params.get(pname) is None:
            continue
        value = float(params[pname])
        if not allowed_lo <= value <= allowed_hi:
            raise ParameterError(f"parameter '{pname}' ({value}) is outside the meaningful range of {index}: "
                                 f"[{allowed_lo:g}, {allowed_hi:g}]")
        if bound == "min":
            lo = value
        else:
            hi = value
    return lo, hi


def search_thresholds(params: Mapping[str, Any], base: Thresholds) -> Thresholds:
    """Table 1 of the model (``setup.thresholds``) with the notebook's threshold parameters applied.

    A parameter left ``None`` keeps the value of ``data/``.  Raises
    :class:`ParameterError` if a bound lies outside the index's meaningful range
    (:data:`MEANINGFUL_RANGE`) or a resulting range has min > max.

    Parameters
    ----------
    params : Mapping[str, Any]
        The checked parameters.
    base : Thresholds
        Table 1 to start from: the model's (``setup.thresholds``, :func:`model_setup`).

    Returns
    -------
    Thresholds
        The thresholds.
    """
    ranges = {}
    for idx in INDEX_NAMES:
        bound_of = {p: bound for p, (i, bound) in THRESHOLD_PARAMETERS.items() if i == idx}
        lo, hi = _bounds(params, idx, base[idx].min, base[idx].max, bound_of)
        if lo > hi:
            raise ParameterError(f"threshold range of {idx} is upside down: min {lo} > max {hi} "
                                 f"(parameters {', '.join(bound_of)}; robusthunt/data/paper/thresholds.csv gives "
                                 f"[{base[idx].min}, {base[idx].max}])")
        if (lo, hi) != (base[idx].min, base[idx].max):
            ranges[idx] = (lo, hi)
    return base.override(ranges) if ranges else base


def condition_list(params: Mapping[str, Any],
                   base: Sequence[SingleIndexCondition] | None = None) -> list[SingleIndexCondition]:
    """The Section 3.2 conditions (``robusthunt/data/paper/single_index_conditions.csv``) with the
    notebook's ``cond*`` parameters applied (``None`` keeps the value of ``data/``).

    Raises :class:`ParameterError` as :func:`search_thresholds` does.

    Parameters
    ----------
    params : Mapping[str, Any]
        The checked parameters.
    base : Sequence[SingleIndexCondition] | None, default None
        The conditions to start from; ``None`` for ``robusthunt/data/paper/single_index_conditions.csv``.

    Returns
    -------
    list[SingleIndexCondition]
        The conditions.
    """
    base = list(base) if base is not None else load_conditions()
    out = []
    for c in base:
        bound_of = {p: bound for p, (num, bound) in CONDITION_PARAMETERS.items() if num == c.number}
        lo, hi = _bounds(params, c.index, c.min, c.max, bound_of)
        if lo > hi:
            raise ParameterError(f"{c.name} ({c.index}) range is upside down: min {lo} > max {hi} "
                                 f"(parameters cond{c.number}_*)")
        out.append(dataclasses.replace(c, min=lo, max=hi))
    return out


def effective_n_sets(params: Mapping[str, Any]) -> int:
    """``n_sets``, or when it is None: :data:`PAPER_N_SETS` (or ``quick_n_sets`` if quick).

    Parameters
    ----------
    params : Mapping[str, Any]
        The checked parameters.

    Returns
    -------
    int
        The number of designs.
    """
    if params.get("n_sets") is not None:
        return int(params["n_sets"])
    return int(params["quick_n_sets"]) if params.get("quick") else PAPER_N_SETS


def stored_search_size(params: Mapping[str, Any]) -> tuple[int, int]:
    """The designs and seed of the search run by ``make paper`` in this notebook's mode.

    For a notebook without search parameters (04): the quick run's ``quick_n_sets`` designs
    when ``quick``, else the paper's (``robusthunt/data/paper/search.toml``), both with the paper-size
    seed.

    Parameters
    ----------
    params : mapping
        The checked parameters; only ``quick`` is read.

    Returns
    -------
    (int, int)
        Number of designs drawn and the seed of their sample (Section 2.3).
    """
    return (QUICK_N_SETS if params.get("quick") else PAPER_N_SETS), PAPER_SEED


def model_setup(params: Mapping[str, Any]) -> Setup:
    """The model a notebook computes with: its parameter ``model_name`` loaded.

    The one place the notebooks' ``model_name`` becomes a model; the notebook then passes
    the returned :class:`robusthunt.models.Setup` to every call (there is no model "in use").

    Parameters
    ----------
    params : mapping
        The checked parameters (:func:`check_parameters`); ``model_name`` absent: the default.

    Returns
    -------
    robusthunt.models.Setup
    """
    return models.load(params.get("model_name", models.DEFAULT))


@dataclasses.dataclass(frozen=True)
class OutputFolders:
    """Where a notebook writes: ``<root>/figures``, ``<root>/tables``, ``<root>/generated``.

    ``root`` None means ``paper/``; a relative path is taken from the current directory.

    Parameters
    ----------
    root : str | Path | None, default None
        The output folder (created with its three subfolders); ``None`` for ``paper/``.
    """

    root: Path

    def __init__(self, root: str | Path | None = None):
        object.__setattr__(self, "root", Path(root).resolve() if root is not None else paths.PAPER)
        for sub in (self.figures, self.tables, self.generated):
            sub.mkdir(parents=True, exist_ok=True)

    @property
    def figures(self) -> Path:
        """``<root>/figures``."""
        return self.root / "figures"

    @property
    def tables(self) -> Path:
        """``<root>/tables``."""
        return self.root / "tables"

    @property
    def generated(self) -> Path:
        """``<root>/generated`` (macro fragments and ``numbers.tex``)."""
        return self.root / "generated"

    def check(self, files: Iterable[str]) -> list[Path]:
        """Raise if any expected output file (relative to ``root``) is missing or empty.

        Parameters
        ----------
        files : Iterable[str]
            Expected files, relative to ``root``.

        Returns
        -------
        list[Path]
            Their paths; ``RuntimeError`` naming those missing or empty.
        """
        bad = [f for f in files if not (self.root / f).is_file() or (self.root / f).stat().st_size == 0]
        if bad:
            raise RuntimeError(f"outputs missing or empty under {self.root}: {', '.join(bad)}")
        return [self.root / f for f in files]

