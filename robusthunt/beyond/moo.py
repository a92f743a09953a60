"""Multi-objective search with NSGA-II (pymoo) against the paper's DOE (beyond the paper).

The Introduction of the paper argues that a genetic algorithm "searches the optimal
solution" but may neglect the matching of secondary parameters, which a DOE captures.
This module makes that claim testable on the same model:

* :func:`run_nsga2` — NSGA-II (:class:`pymoo.algorithms.moo.nsga2.NSGA2`) minimising
  ζ_norm, std(ζ_par) and std(ζ_λ) (Table 1, Section 2.2) over the Table 2 box, with every
  Table 1 range as an inequality constraint ``g <= 0``; the indices come from the same
  batched kernels as the DOE (:class:`robusthunt.indices.Evaluator`).  Every design
  evaluated is recorded once, in evaluation order, with its indices, eigen-solves and
  feasibility.  The wrapper also takes a plain vectorised function (tests, other models).
* :func:`doe_history` — the same history format for a DOE run of :func:`robusthunt.doe.run`
  (the DOE evaluates its designs in ``design_id`` order).
* :func:`evaluations_to_k` / :func:`found_curve` — evaluations needed to find the first k
  distinct designs meeting a Section 3.2 condition (all Table 1 ranges + the narrower
  single-index range of ``data/single_index_conditions.csv``).
* :func:`hypervolume_curve` — hypervolume of the feasible designs found so far.
* :func:`matching_rules_compare` — do the GA's feasible designs show the DOE's matching
  tendencies (Table 2 interval shares, rank correlations)?

**Sequential evaluation (as the DOE, Fig. 2).**  By default ζ_low, ζ_norm and std(ζ_λ)
(1 + 1 + 26 eigen-solves) are computed for every design and std(ζ_par) (``n_par``
solves) only for the designs that pass the first three, with the DOE's exact early
rejection (``reject_above`` = the Table 1 maximum).  Feasibility is therefore exact.
An infeasible design's objectives do not enter NSGA-II's ranking (pymoo ranks infeasible
designs by their constraint violation only); a skipped std(ζ_par) is NaN in the history,
the placeholder :data:`SKIPPED_OBJECTIVE` in NSGA-II's objective vector, and it
contributes no violation (the violation of such a design is a lower bound).

Units: designs in the paper's units (kN/mm, kN s/m); indices dimensionless.
pymoo is an optional dependency (extra ``beyond``).
"""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ..analysis.designspace import DesignSpace, load_design_space
from ..analysis.indices import INDEX_NAMES, Evaluator
from ..analysis.indices import evaluator as make_evaluator
from ..analysis.thresholds import SingleIndexCondition, Thresholds, load_conditions, load_thresholds
from ..model import units

OBJECTIVES: tuple[str, ...] = ("zeta_norm", "std_par", "std_lambda")
"""The three minimised objectives (Table 1): stability at normal conicity, robustness to
the suspension parameters and to the conicity."""
PARAMETERS: tuple[str, ...] = units.DESIGN_COLUMNS
SKIPPED_OBJECTIVE = 1.0
"""std(ζ_par) placeholder in NSGA-II's objectives for a design whose std was not computed
(it failed an earlier index and is infeasible, so the value is never used for ranking)."""
NAN_VIOLATION = 1.0
"""Constraint value of an index that is NaN (no mode fits the hunting rule): violated."""
HISTORY_COLUMNS: tuple[str, ...] = ("evaluation", "generation", *PARAMETERS, *INDEX_NAMES, "std_par_n", "n_solves",
                                    "cv", "feasible")


def _pymoo():
    try:
        from pymoo.algorithms.moo.nsga2 import NSGA2
        from pymoo.core.problem import Problem
        from pymoo.optimize import minimize
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("robusthunt.beyond.moo needs pymoo (pip install pymoo; optional extra 'beyond')") from exc
    return NSGA2, Problem, minimize


# =============================================================================== the vehicle model
def constraint_rows(thresholds: Thresholds) -> list[tuple[str, str, float]]:
    """The inequality constraints of Table 1 as ``(index, "min"|"max", bound)`` (finite bounds only).

    Parameters
    ----------
    thresholds : Thresholds
        Table 1.

    Returns
    -------
    list[tuple[str, str, float]]
        ``(index, "min" or "max", bound)`` per finite bound, in Table 1 order.
    """
    out = []
    for idx in INDEX_NAMES:
        c = thresholds[idx]
        if math.isfinite(c.min):
            out.append((idx, "min", c.min))
        if math.isfinite(c.max):
            out.append((idx, "max", c.max))
    return out


def evaluate_vehicle(designs: np.ndarray, evaluator: Evaluator, thresholds: Thresholds | None = None,
                     sequential: bool = True, early_reject: bool = True) -> pd.DataFrame:
    """The four Table 1 indices of each design as NSGA-II sees them (module docstring).

    Parameters
    ----------
    designs : np.ndarray
        (n, 6) designs, paper units (kN/mm, kN s/m).
    evaluator : Evaluator
        Batched kernels (:func:`robusthunt.indices.evaluator`).
    thresholds : Thresholds | None, default None
        Table 1 ranges (default: the evaluator's).
    sequential : bool, default True
        Compute std(ζ_par) only for designs that pass the other three ranges.
    early_reject : bool, default True
        Stop std(ζ_par) once it provably exceeds the Table 1 maximum (exact verdict).

    Returns
    -------
    pandas.DataFrame
        ``kpx … kncsy, zeta_low, zeta_norm, std_par, std_lambda, std_par_n, n_solves,
        cv, feasible`` (``n_solves`` = eigen-solves spent on the design; ``cv`` = summed
        violation of the Table 1 ranges).
    """
    th = thresholds if thresholds is not None else evaluator.thresholds
    d = np.atleast_2d(np.asarray(designs, float))
    n = len(d)
    vals = {"zeta_low": evaluator.zeta_low(d), "zeta_norm": evaluator.zeta_norm(d),
            "std_lambda": evaluator.std_lambda(d)}
    n_lam = evaluator.settings.n_conicities
    todo = np.ones(n, bool)
    if sequential:
        for idx in ("zeta_low", "zeta_norm", "std_lambda"):
            todo &= th[idx].passes(vals[idx])
    std_par = np.full(n, np.nan)
    std_n = np.zeros(n, dtype=np.int64)
    if todo.any():
        s, k = evaluator.std_par(d[todo], th["std_par"].max if early_reject else math.inf)
        std_par[todo], std_n[todo] = s, k
    vals["std_par"] = std_par
    df = pd.DataFrame(d, columns=list(PARAMETERS))
    for idx in INDEX_NAMES:
        df[idx] = vals[idx]
    df["std_par_n"] = std_n
    df["n_solves"] = 2 + n_lam + std_n
    g = _constraints(df, th, skipped=~todo)
    df["cv"] = np.maximum(g, 0.0).sum(axis=1)
    df["feasible"] = np.all([th[idx].passes(df[idx]) for idx in INDEX_NAMES], axis=0)
    return df


def _constraints(df: pd.DataFrame, thresholds: Thresholds, skipped: np.ndarray | None = None) -> np.ndarray:
    rows = constraint_rows(thresholds)
    g = np.empty((len(df), len(rows)))
    for j, (idx, side, bound) in enumerate(rows):
        v = df[idx].to_numpy(float)
        gj = bound - v if side == "min" else v - bound
        gj = np.where(np.isnan(gj), NAN_VIOLATION, gj)
        if idx == "std_par" and skipped is not None:
            gj = np.where(skipped, 0.0, gj)
        g[:, j] = gj
    return g


# =============================================================================== NSGA-II
@dataclasses.dataclass
class MooResult:
    """An NSGA-II run: every evaluated design in evaluation order, and its setup.

    Parameters
    ----------
    history : pd.DataFrame
        One row per evaluated design: ``evaluation`` (1, 2, …: the count of evaluations so far),
        ``generation`` (1 = initial population), the parameters, the objectives, constraint columns or the
        vehicle's indices, ``cv`` and ``feasible``.
    parameters : tuple[str, ...]
        Column names of the decision variables.
    objectives : tuple[str, ...]
        Column names of the minimised objectives.
    config : dict
        Seed, population size, generations, offspring per generation, and more.
    """

    history: pd.DataFrame
    parameters: tuple[str, ...]
    objectives: tuple[str, ...]
    config: dict

    @property
    def n_evaluations(self) -> int:
        """Designs evaluated (every design counts once)."""
        return int(len(self.history))

    @property
    def n_solves(self) -> int | None:
        """Eigen-solves spent (vehicle problems only)."""
        return int(self.history["n_solves"].sum()) if "n_solves" in self.history else None

    def pareto(self) -> pd.DataFrame:
        """The feasible, non-dominated, distinct designs of the whole history.

        Returns
        -------
        pd.DataFrame
            Rows of :attr:`history` (:func:`pareto_front`).
        """
        return pareto_front(self.history, self.objectives, self.parameters)


def run_nsga2(n_gen: int, pop_size: int, seed: int, evaluator: Evaluator | None = None, *,
              fun: Callable[[np.ndarray], Mapping[str, np.ndarray] | tuple] | None = None,
              bounds: Sequence[Sequence[float]] | None = None, names: Sequence[str] | None = None,
              objective_names: Sequence[str] | None = None, n_ieq_constr: int = 0,
              thresholds: Thresholds | None = None, space: DesignSpace | None = None,
              sequential: bool = True, early_reject: bool = True, n_offsprings: int | None = None,
              eliminate_duplicates: bool = True, verbose: bool = False) -> MooResult:
    """Run NSGA-II (pymoo) for ``n_gen`` generations and record every evaluation.

    Two kinds of problem:

    * **vehicle** (``fun`` None): minimise ζ_norm, std(ζ_par), std(ζ_λ) over the Table 2
      box subject to every Table 1 range (see :func:`evaluate_vehicle`); ``evaluator``
      default :func:`robusthunt.indices.evaluator` (a reduced std(ζ_par) sample is an
      ``evaluator(settings=IndexSettings(n_par=...))``).
    * **plain function**: ``fun(X)`` with X (m, d) → ``(F, G)`` or ``{"F": F, "G": G}``,
      F (m, n_obj) minimised, G (m, n_ieq_constr) ≤ 0 feasible (G may be None without
      constraints); ``bounds`` (d, 2) is required.

    Parameters
    ----------
    n_gen, pop_size, seed : int
        Generations (the initial population counts as generation 1), population size, and pymoo's seed
        (sampling, selection, SBX crossover, polynomial mutation).
    evaluator : Evaluator | None, default None
        Vehicle problem: the batched kernels; ``None`` for :func:`robusthunt.indices.evaluator`.
    fun : Callable[[np.ndarray], Mapping[str, np.ndarray] | tuple] | None, default None
        Plain-function problem: ``fun(X)`` → ``(F, G)`` or ``{"F": F, "G": G}``; ``None`` for the vehicle
        problem.
    bounds : Sequence[Sequence[float]] | None, default None
        Plain function: ``(d, 2)`` lower and upper bounds of the variables (required).
    names : Sequence[str] | None, default None
        Plain function: names of the d variables (default ``x0, x1, ...``).
    objective_names : Sequence[str] | None, default None
        Plain function: names of the objectives (default ``f0, f1, ...``).
    n_ieq_constr : int, default 0
        Plain function: number of inequality constraints ``G <= 0``.
    thresholds : Thresholds | None, default None
        Vehicle problem: Table 1 (default: the evaluator's).
    space : DesignSpace | None, default None
        Vehicle problem: the design space (default Table 2).
    sequential : bool, default True
        Vehicle problem: compute std(ζ_par) only for designs passing the other three ranges.
    early_reject : bool, default True
        Vehicle problem: stop std(ζ_par) once it provably exceeds the Table 1 maximum.
    n_offsprings : int | None, default None
        Offspring per generation (default ``pop_size``).  The number of evaluations is
        ``pop_size + (n_gen − 1) · n_offsprings`` (fewer only when pymoo cannot find
        enough non-duplicate offspring).
    eliminate_duplicates : bool, default True
        pymoo's duplicate elimination of offspring.
    verbose : bool, default False
        pymoo's progress output.

    Returns
    -------
    MooResult
        Every evaluated design in evaluation order (:attr:`MooResult.history`).
    """
    NSGA2, Problem, minimize = _pymoo()
    records: list[pd.DataFrame] = []
    calls = [0]

    if fun is None:
        ev = evaluator if evaluator is not None else make_evaluator()
        th = thresholds if thresholds is not None else ev.thresholds
        space = space if space is not None else load_design_space()
        xl, xu = space.lower.astype(float), space.upper.astype(float)
        pnames, onames = tuple(PARAMETERS), tuple(OBJECTIVES)
        n_constr = len(constraint_rows(th))

        def evaluate(x):
            df = evaluate_vehicle(x, ev, th, sequential, early_reject)
            f = df[list(onames)].to_numpy(float).copy()
            f[:, onames.index("std_par")] = np.where(np.isnan(f[:, onames.index("std_par")]), SKIPPED_OBJECTIVE,
                                                     f[:, onames.index("std_par")])
            f = np.where(np.isnan(f), SKIPPED_OBJECTIVE, f)
            g = _constraints(df, th, skipped=df["std_par"].isna().to_numpy() & (df["std_par_n"] == 0).to_numpy())
            return f, g, df
        config_extra = {"problem": "vehicle", "n_par": ev.settings.n_par, "sequential": sequential,
                        "early_reject": early_reject, "thresholds": th.as_dict()}
    else:
        if bounds is None:
            raise ValueError("run_nsga2: a plain function needs bounds (d, 2)")
        b = np.asarray(bounds, float)
        xl, xu = b[:, 0], b[:, 1]
        pnames = tuple(names) if names is not None else tuple(f"x{i}" for i in range(len(b)))
        n_constr = int(n_ieq_constr)
        probe_names = objective_names

        def evaluate(x):
            r = fun(x)
            f, g = (r["F"], r.get("G")) if isinstance(r, Mapping) else (r if isinstance(r, tuple) else (r, None))
            f = np.atleast_2d(np.asarray(f, float))
            if f.shape[0] != len(x):
                f = f.T if f.shape[1] == len(x) else f
            g = None if g is None else np.asarray(g, float).reshape(len(x), -1)
            on = tuple(probe_names) if probe_names is not None else tuple(f"f{j}" for j in range(f.shape[1]))
            df = pd.DataFrame(x, columns=list(pnames))
            for j, o in enumerate(on):
                df[o] = f[:, j]
            cv = np.zeros(len(x))
            if g is not None and n_constr:
                for j in range(g.shape[1]):
                    df[f"g{j}"] = g[:, j]
                cv = np.maximum(g, 0).sum(axis=1)
            df["cv"] = cv
            df["feasible"] = cv <= 0
            return f, g, df
        config_extra = {"problem": "function"}

    class _Problem(Problem):
        def __init__(self):
            super().__init__(n_var=len(xl), n_obj=n_obj, n_ieq_constr=n_constr, xl=xl, xu=xu)

        def _evaluate(self, x, out, *args, **kwargs):
            f, g, df = evaluate(np.asarray(x, float))
            calls[0] += 1
            df.insert(0, "generation", calls[0])
            records.append(df)
            out["F"] = f
            if n_constr:
                out["G"] = g

    if fun is None:
        n_obj = len(OBJECTIVES)
    else:  # probe the number of objectives once (not recorded, not counted)
        n_obj = np.atleast_2d(evaluate(((xl + xu) / 2)[None, :])[0]).shape[1]
        if objective_names is not None and len(objective_names) != n_obj:
            raise ValueError(f"objective_names: {len(objective_names)} names for {n_obj} objectives")
        onames = tuple(objective_names) if objective_names is not None else tuple(f"f{j}" for j in range(n_obj))

    algo = NSGA2(pop_size=int(pop_size), n_offsprings=int(n_offsprings) if n_offsprings else None,
                 eliminate_duplicates=eliminate_duplicates)
    res = minimize(_Problem(), algo, ("n_gen", int(n_gen)), seed=int(seed), verbose=verbose)
    hist = pd.concat(records, ignore_index=True)
    hist.insert(0, "evaluation", np.arange(1, len(hist) + 1))
    n_eval = int(res.algorithm.evaluator.n_eval)
    if n_eval != len(hist):  # pragma: no cover - a pymoo change would show here
        raise RuntimeError(f"pymoo counted {n_eval} evaluations, the history holds {len(hist)}")
    config = {"algorithm": "NSGA-II (pymoo)", "seed": int(seed), "pop_size": int(pop_size), "n_gen": int(n_gen),
              "n_offsprings": int(n_offsprings) if n_offsprings else int(pop_size),
              "eliminate_duplicates": bool(eliminate_duplicates), "n_evaluations": n_eval, **config_extra}
    return MooResult(hist, pnames, onames, config)


# =============================================================================== the DOE side
def doe_history(results: pd.DataFrame, n_conicities: int | None = None, order: Sequence[str] | None = None,
                budget: int | None = None) -> pd.DataFrame:
    """A :func:`robusthunt.doe.run` results frame as a history in evaluation order.

    The DOE evaluates its designs in ``design_id`` order, so design ``i`` is evaluation
    ``i + 1``.  ``n_solves`` counts the eigen-solves of the stages each design reached
    (order default :data:`robusthunt.doe.INDEX_ORDER`: ζ_low 1, ζ_norm 1, std(ζ_λ)
    ``n_conicities`` (default from ``data/index_settings.toml``), std(ζ_par) ``std_par_n``).
    ``feasible`` = the DOE's ``passed``.  ``budget``: keep the first ``budget`` evaluations.

    Parameters
    ----------
    results : pd.DataFrame
        Results of :func:`robusthunt.doe.run`.
    n_conicities : int | None, default None
        Conicities of std(ζ_λ); ``None``: the default model's settings.
    order : Sequence[str] | None, default None
        The DOE's evaluation order (:func:`robusthunt.discrete.check_order`).
    budget : int | None, default None
        Keep the first ``budget`` evaluations; ``None`` for all.

    Returns
    -------
    pd.DataFrame
        Columns evaluation, generation (NA), the parameters, the indices, std_par_n, n_solves, cv (NaN),
        feasible.
    """
    from ..analysis import models
    from ..search import doe

    order = doe.check_order(order)
    n_lam = int(n_conicities) if n_conicities is not None else models.load().settings.n_conicities
    df = results.sort_values("design_id").reset_index(drop=True)
    if budget is not None:
        df = df.iloc[:int(budget)].copy()
    cost = {"zeta_low": np.ones(len(df)), "zeta_norm": np.ones(len(df)), "std_lambda": np.full(len(df), float(n_lam)),
            "std_par": df["std_par_n"].fillna(0).to_numpy(float)}
    stage = {name: i for i, name in enumerate(order)}
    failed = df["failed_at"].fillna("").to_numpy(object)
    last = np.array([stage[f] if f in stage else len(order) - 1 for f in failed])
    solves = np.zeros(len(df))
    for name, i in stage.items():
        solves += np.where(last >= i, cost[name], 0.0)
    out = pd.DataFrame({"evaluation": df["design_id"].to_numpy(np.int64) + 1, "generation": pd.NA})
    for c in (*PARAMETERS, *INDEX_NAMES):
        out[c] = df[c].to_numpy(float)
    out["std_par_n"] = df["std_par_n"].fillna(0).to_numpy(np.int64)
    out["n_solves"] = solves.astype(np.int64)
    out["cv"] = np.nan
    out["feasible"] = df["passed"].to_numpy(bool)
    return out


def run_doe(n_sets: int, seed: int, settings=None, method: str = "random", thresholds=None,
            setup=None) -> pd.DataFrame:
    """A DOE of ``n_sets`` designs (:func:`robusthunt.doe.run`, in memory, no progress bar)
    as a history (:func:`doe_history`).

    Parameters
    ----------
    n_sets : int
        Designs.
    seed : int
        Seed of the designs.
    settings : IndexSettings or None
        Index settings replacing the model's (e.g. fewer std(ζ_par) samples).
    method : str, default 'random'
        ``"random"``, ``"lhs"`` or ``"sobol"``.
    thresholds : Thresholds, Mapping or None
        Table 1 or overrides of its ranges.
    setup : robusthunt.analysis.models.Setup or None, default None
        The model (default the default model); ``settings`` replaces its index settings.

    Returns
    -------
    pd.DataFrame
        The history (:func:`doe_history`).
    """
    from ..search import doe

    res = doe.run(n_sets=int(n_sets), seed=int(seed), settings=settings, method=method, progress=False,
                  thresholds=thresholds, setup=setup)
    return doe_history(res, n_conicities=settings.n_conicities if settings is not None else None)


# =============================================================================== conditions, K
def resolve_condition(condition: SingleIndexCondition | int | str) -> SingleIndexCondition:
    """A Section 3.2 condition by object, number (1, 2, 3) or name ("First Condition" or "First").

    Parameters
    ----------
    condition : SingleIndexCondition | int | str
        A condition, its number or its name.

    Returns
    -------
    SingleIndexCondition
        The condition; ``KeyError`` if unknown.
    """
    if isinstance(condition, SingleIndexCondition):
        return condition
    for c in load_conditions():
        if condition == c.number or (isinstance(condition, str) and condition.strip().lower()
                                     in (c.name.lower(), c.name.lower().split()[0])):
            return c
    raise KeyError(f"unknown condition {condition!r} (data/single_index_conditions.csv has 1, 2, 3)")


def satisfies(history: pd.DataFrame, condition: SingleIndexCondition | int | str | None,
              thresholds: Thresholds | None = None) -> np.ndarray:
    """Mask: all Table 1 ranges pass, and (unless ``condition`` is None) the narrower range
    of the single-index condition (Section 3.2).  NaN never passes.

    Parameters
    ----------
    history : pd.DataFrame
        A history with the index columns.
    condition : SingleIndexCondition | int | str | None
        A Section 3.2 condition (object, number or name), or ``None`` for Table 1 alone.
    thresholds : Thresholds | None, default None
        Table 1; ``None`` for ``data/thresholds.csv``.

    Returns
    -------
    np.ndarray
        Boolean mask, one entry per row.
    """
    th = thresholds if thresholds is not None else load_thresholds()
    ok = np.all([th[i].passes(history[i]) for i in INDEX_NAMES], axis=0)
    if condition is not None:
        c = resolve_condition(condition)
        ok = ok & c.passes(history[c.index])
    return ok


def found_curve(history: pd.DataFrame, condition: SingleIndexCondition | int | str | None,
                thresholds: Thresholds | None = None, parameters: Sequence[str] = PARAMETERS) -> pd.DataFrame:
    """Distinct designs meeting ``condition`` found after each evaluation.

    Returns ``evaluation, n_found`` (one row per evaluation; distinct = a different
    parameter vector, exact equality).

    Parameters
    ----------
    history : pd.DataFrame
        A history with ``evaluation``, the parameters and the indices.
    condition : SingleIndexCondition | int | str | None
        A Section 3.2 condition, or ``None`` for Table 1 alone.
    thresholds : Thresholds | None, default None
        Table 1; ``None`` for ``data/thresholds.csv``.
    parameters : Sequence[str], default PARAMETERS
        Columns that identify a design.

    Returns
    -------
    pd.DataFrame
        Columns evaluation, n_found.
    """
    h = history.sort_values("evaluation")
    ok = satisfies(h, condition, thresholds)
    first = ~h[list(parameters)].duplicated(keep="first").to_numpy()
    seen = ok & first
    # a design that satisfies the condition but was first met unsatisfied cannot happen (same design, same values)
    return pd.DataFrame({"evaluation": h["evaluation"].to_numpy(np.int64), "n_found": np.cumsum(seen)})


def evaluations_to_k(history: pd.DataFrame, condition: SingleIndexCondition | int | str | None, k: int,
                     thresholds: Thresholds | None = None) -> int | None:
    """Evaluations needed to find the first ``k`` distinct designs meeting ``condition``
    (Table 1 + the Section 3.2 range); ``None`` if the history never gets there.

    Parameters
    ----------
    history : pd.DataFrame
        A history.
    condition : SingleIndexCondition | int | str | None
        A Section 3.2 condition, or ``None`` for Table 1 alone.
    k : int
        Number of distinct designs wanted.
    thresholds : Thresholds | None, default None
        Table 1; ``None`` for ``data/thresholds.csv``.

    Returns
    -------
    int | None
        The evaluation count, or ``None``.
    """
    c = found_curve(history, condition, thresholds)
    hit = np.flatnonzero(c["n_found"].to_numpy() >= int(k))
    return int(c["evaluation"].iloc[hit[0]]) if len(hit) else None


def summarise_runs(values: Mapping[Any, int | None]) -> dict[str, float]:
    """Median / min / max of evaluations-to-k over seeds; ``n_reached`` counts the seeds
    that reached k (a seed that did not counts as +∞ in the median).

    Parameters
    ----------
    values : Mapping[Any, int | None]
        Evaluations-to-k by seed (``None``: k not reached).

    Returns
    -------
    dict[str, float]
        median, min, max (inf where not reached), n_reached, n_runs.
    """
    v = np.array([np.inf if x is None else float(x) for x in values.values()])
    return {"median": float(np.median(v)) if len(v) else math.nan, "min": float(v.min()) if len(v) else math.nan,
            "max": float(v.max()) if len(v) else math.nan, "n_reached": int(np.isfinite(v).sum()), "n_runs": len(v)}


# =============================================================================== hypervolume
def default_reference(thresholds: Thresholds | None = None, objectives: Sequence[str] = OBJECTIVES
                      ) -> tuple[np.ndarray, np.ndarray]:
    """(ideal, reference) corners of the hypervolume box: the Table 1 bounds of the objectives.

    Reference = the Table 1 maxima (ζ_norm −0.15, std(ζ_par) 0.045, std(ζ_λ) 0.15): every
    feasible design dominates it.  Ideal = the Table 1 minima, 0 where unbounded (a std
    cannot be negative): ζ_norm −0.25, 0, 0.

    Parameters
    ----------
    thresholds : Thresholds | None, default None
        Table 1; ``None`` for ``data/thresholds.csv``.
    objectives : Sequence[str], default OBJECTIVES
        The objective columns.

    Returns
    -------
    ideal : np.ndarray
        The ideal corner, one value per objective.
    reference : np.ndarray
        The reference corner, one value per objective.
    """
    th = thresholds if thresholds is not None else load_thresholds()
    ref = np.array([th[o].max for o in objectives], float)
    ideal = np.array([th[o].min if math.isfinite(th[o].min) else 0.0 for o in objectives], float)
    return ideal, ref


def hypervolume_curve(history: pd.DataFrame, ref_point: Sequence[float] | None = None,
                      objectives: Sequence[str] = OBJECTIVES, thresholds: Thresholds | None = None,
                      ideal: Sequence[float] | None = None, n_points: int = 40, normalise: bool = True
                      ) -> pd.DataFrame:
    """Hypervolume of the feasible designs found so far, at ``n_points`` evaluation counts.

    Parameters
    ----------
    history : pd.DataFrame
        A history with ``evaluation``, ``feasible`` and the objectives.
    ref_point : Sequence[float] | None, default None
        Reference point (default :func:`default_reference`: the Table 1 maxima).
    objectives : Sequence[str], default OBJECTIVES
        The minimised objective columns.
    thresholds : Thresholds | None, default None
        Table 1 for the default corners; ``None`` for ``data/thresholds.csv``.
    ideal : Sequence[float] | None, default None
        Ideal corner of the normalising box (default :func:`default_reference`).
    n_points : int, default 40
        Number of evaluation counts at which the hypervolume is given.
    normalise : bool, default True
        Divide by the volume of the box ``[ideal, ref_point]`` (default: the Table 1
        objective box), so that 1 would be a design at the ideal corner.

    Returns
    -------
    pandas.DataFrame
        ``evaluation, hypervolume, n_feasible`` (pymoo :class:`~pymoo.indicators.hv.HV`
        on the objectives of the feasible designs among the first ``evaluation``).
    """
    from pymoo.indicators.hv import HV

    if ref_point is None or (normalise and ideal is None):
        d_ideal, d_ref = default_reference(thresholds, objectives)
    ref = np.asarray(ref_point, float) if ref_point is not None else d_ref
    ideal = np.asarray(ideal, float) if ideal is not None else (d_ideal if normalise else np.zeros(len(ref)))
    h = history.sort_values("evaluation")
    ok = (h["feasible"].to_numpy(bool) if "feasible" in h else np.ones(len(h), bool))
    f = h[list(objectives)].to_numpy(float)
    ok = ok & np.all(np.isfinite(f), axis=1) & np.all(f < ref, axis=1)
    ev = h["evaluation"].to_numpy(np.int64)
    marks = np.unique(np.linspace(1, len(h), min(int(n_points), len(h))).round().astype(int)) if len(h) else []
    ind = HV(ref_point=ref)
    scale = float(np.prod(ref - ideal)) if normalise else 1.0
    rows = []
    for m in marks:
        sel = ok[:m]
        hv = float(ind(f[:m][sel])) / scale if sel.any() else 0.0
        rows.append({"evaluation": int(ev[m - 1]), "hypervolume": hv, "n_feasible": int(sel.sum())})
    return pd.DataFrame(rows, columns=["evaluation", "hypervolume", "n_feasible"])


def pareto_front(history: pd.DataFrame, objectives: Sequence[str] = OBJECTIVES,
                 parameters: Sequence[str] = PARAMETERS) -> pd.DataFrame:
    """Feasible, distinct, non-dominated rows of a history (minimising ``objectives``).

    Parameters
    ----------
    history : pd.DataFrame
        A history with the objectives (and ``feasible``).
    objectives : Sequence[str], default OBJECTIVES
        The minimised objective columns.
    parameters : Sequence[str], default PARAMETERS
        Columns that identify a design (duplicates dropped).

    Returns
    -------
    pd.DataFrame
        The front's rows, in history order.
    """
    from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting

    h = history[history["feasible"].to_numpy(bool)] if "feasible" in history else history
    h = h.drop_duplicates(subset=list(parameters))
    if h.empty:
        return h.copy()
    f = h[list(objectives)].to_numpy(float)
    front = NonDominatedSorting().do(f, only_non_dominated_front=True)
    return h.iloc[np.sort(front)].reset_index(drop=True)

