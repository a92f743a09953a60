"""Multi-objective search with NSGA-II (pymoo) against the paper's DOE (beyond the paper).

The Introduction of the paper argues that a genetic algorithm "searches the optimal
solution" but may neglect the matching of secondary parameters, which a DOE captures.
This module makes that claim testable on the same model:

* :func:`run_nsga2` — NSGA-II (:class:`pymoo.algorithms.moo.nsga2.NSGA2`) minimising
  ζ_norm, std(ζ_par) and std(ζ_λ) (Table 1, Section 2.2) over the Table 2 box, with every
  Table 1 range as an inequality constraint ``g <= 0``; the indices come from the same
  batched kernels as the DOE (:class:`robusthunt.analysis.indices.Evaluator`).  Every design
  evaluated is recorded once, in evaluation order, with its indices, eigen-solves and
  feasibility.  The wrapper also takes a plain vectorised function (tests, other models).

The comparison with the DOE (the DOE's history, evaluations-to-k, hypervolume, Pareto
front, matching tendencies) is :mod:`robusthunt.beyond.moo_compare`.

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

import numpy as np
import pandas as pd

from ..analysis.designspace import DesignSpace, load_design_space
from ..analysis.indices import INDEX_NAMES, Evaluator
from ..analysis.indices import evaluator as make_evaluator
from ..analysis.thresholds import Thresholds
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
        Batched kernels (:func:`robusthunt.analysis.indices.evaluator`).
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
      default :func:`robusthunt.analysis.indices.evaluator` (a reduced std(ζ_par) sample is an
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
        Vehicle problem: the batched kernels; ``None`` for :func:`robusthunt.analysis.indices.evaluator`.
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
