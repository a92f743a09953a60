"""Global sensitivity of the four robust indices over the Table 2 box (beyond the paper).

The paper (Sections 3.1-3.5) reads its matching rules off discrete statistics of the
designs that pass Table 1.  Variance-based (Sobol') sensitivity indices answer a related
question directly: how much of the variance of each index over the whole Table 2 box is
due to each design parameter alone (first order, ``S1``) and together with every
interaction (total order, ``ST``).  E.g. the Third Condition (Section 3.5, Fig. 9) says
conicity robustness needs ``csx`` in its Min interval; if so, ``csx`` should carry the
largest share of the variance of std(ζ_λ).

Estimator: Saltelli / Jansen as implemented by SALib (:func:`SALib.sample.sobol.sample`,
a scrambled Sobol' sequence with ``N (d + 2)`` model runs when ``calc_second_order`` is
False, and :func:`SALib.analyze.sobol.analyze`); confidence intervals by bootstrap
(``num_resamples``, ``conf_level``).  SALib is an optional dependency (extra ``beyond``).

Units: designs in the paper's units (kpx, kpy, kncsx, kncsy [kN/mm]; csx, csy [kN s/m]);
every index is dimensionless (ζ = ``Re s / |s|``, Section 2.2, Eq. (3)).

**Reduced std(ζ_par).**  std(ζ_par) costs ``n_par`` eigen-solves per design (1000 in the
paper, Table 1).  :func:`index_outputs` and :func:`vehicle_sobol` accept
``std_par_samples`` (an :class:`~robusthunt.analysis.indices.IndexSettings` with a smaller
``n_par``); the perturbation factors of a reduced run are the first ``n_par`` rows of the
full 1000 (same seed, same generator), so the reduced std is a sub-sample estimate of the
full one.  :func:`compare_std_par_samples` quantifies the difference on a subset.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import pandas as pd

from ..analysis.designspace import DesignSpace, load_design_space
from ..analysis.indices import INDEX_NAMES, Evaluator
from ..analysis.indices import evaluator as make_evaluator
from ..model import units

GSA_COLUMNS = ("output", "parameter", "S1", "S1_conf", "ST", "ST_conf")


def _salib():
    try:
        from SALib.analyze import sobol as analyze_sobol
        from SALib.sample import sobol as sample_sobol
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("robusthunt.beyond.gsa needs SALib (pip install SALib; optional extra 'beyond')") from exc
    return sample_sobol, analyze_sobol


def _problem(problem_bounds, names) -> dict:
    bounds = np.asarray(problem_bounds, float)
    names = list(names)
    if bounds.ndim != 2 or bounds.shape[1] != 2 or bounds.shape[0] != len(names):
        raise ValueError(f"problem_bounds: need shape ({len(names)}, 2) (one [low, high] per name), got {bounds.shape}")
    if np.any(bounds[:, 0] >= bounds[:, 1]):
        raise ValueError("problem_bounds: every low must be below its high")
    return {"num_vars": len(names), "names": names, "bounds": bounds.tolist()}


def sobol_indices(fun: Callable[[np.ndarray], np.ndarray], problem_bounds: Sequence[Sequence[float]],
                  names: Sequence[str], n: int, seed: int, calc_second_order: bool = False,
                  conf_level: float = 0.95, num_resamples: int = 200,
                  output_names: Sequence[str] | None = None, nan_policy: str = "raise") -> pd.DataFrame:
    """First- and total-order Sobol' indices of a vectorised model, with bootstrap intervals.

    Parameters
    ----------
    fun : Callable[[np.ndarray], np.ndarray]
        Vectorised model: (m, d) points → (m,) or (m, k) outputs.
    problem_bounds : Sequence[Sequence[float]]
        (d, 2) array-like, ``[low, high]`` of each input (uniform inputs), in the model's units.
    names : Sequence[str]
        The d input names.
    n : int
        SALib's base sample size N (a power of two); the model is run on ``N (d + 2)``
        points (``N (2 d + 2)`` with ``calc_second_order``).
    seed : int
        Seed of the scrambled Sobol' sequence and of the bootstrap.
    calc_second_order : bool, default False
        Also sample for second-order indices (not returned; costs more runs).
    conf_level : float, default 0.95
        Confidence level of the bootstrap intervals (``S1_conf`` and ``ST_conf`` are the
        half-widths: the interval is ``S ± conf``).
    num_resamples : int, default 200
        Bootstrap resamples.
    output_names : Sequence[str] | None, default None
        Names of the k outputs (default ``y0, y1, ...`` or the DataFrame columns).
    nan_policy : str, default 'raise'
        ``"raise"`` (default) if an output is NaN; ``"median"`` replaces NaN by the median
        of that output (the count is returned in column ``n_nan``).

    Returns
    -------
    pandas.DataFrame
        One row per (output, parameter): ``output, parameter, S1, S1_conf, ST, ST_conf,
        n_runs, n_nan`` (indices dimensionless).
    """
    sample_sobol, analyze_sobol = _salib()
    if nan_policy not in ("raise", "median"):
        raise ValueError(f"nan_policy: must be 'raise' or 'median', got {nan_policy!r}")
    problem = _problem(problem_bounds, names)
    x = sample_sobol.sample(problem, int(n), calc_second_order=calc_second_order, scramble=True, seed=int(seed))
    y = fun(x)
    if isinstance(y, pd.DataFrame):
        output_names = list(y.columns) if output_names is None else output_names
        y = y.to_numpy(float)
    y = np.asarray(y, float)
    if y.ndim == 1:
        y = y[:, None]
    if y.shape[0] != x.shape[0]:
        raise ValueError(f"fun returned {y.shape[0]} rows for {x.shape[0]} points")
    output_names = [f"y{j}" for j in range(y.shape[1])] if output_names is None else list(output_names)
    if len(output_names) != y.shape[1]:
        raise ValueError(f"output_names: {len(output_names)} names for {y.shape[1]} outputs")
    rows = []
    for j, out in enumerate(output_names):
        yj = y[:, j].copy()
        bad = ~np.isfinite(yj)
        if bad.any():
            if nan_policy == "raise":
                raise ValueError(f"output {out!r}: {int(bad.sum())} of {len(yj)} values are NaN/inf "
                                 "(pass nan_policy='median' to replace them)")
            yj[bad] = np.median(yj[~bad])
        res = analyze_sobol.analyze(problem, yj, calc_second_order=calc_second_order, num_resamples=int(num_resamples),
                                    conf_level=float(conf_level), print_to_console=False, seed=int(seed))
        for i, name in enumerate(problem["names"]):
            rows.append({"output": out, "parameter": name, "S1": float(res["S1"][i]),
                         "S1_conf": float(res["S1_conf"][i]), "ST": float(res["ST"][i]),
                         "ST_conf": float(res["ST_conf"][i]), "n_runs": int(len(yj)), "n_nan": int(bad.sum())})
    return pd.DataFrame(rows)


def _with_n_par(ev: Evaluator | None, std_par_samples: int | None) -> Evaluator:
    if ev is None:
        ev = make_evaluator()
    if std_par_samples is not None and int(std_par_samples) != ev.settings.n_par:
        ev = Evaluator(ev.setup.replace(settings=ev.settings.replace(n_par=int(std_par_samples))))
    return ev


def index_outputs(designs: np.ndarray, evaluator: Evaluator | None = None,
                  indices: Sequence[str] = INDEX_NAMES, std_par_samples: int | None = None) -> pd.DataFrame:
    """The robust indices of Table 1 for each design, every index for every design.

    Parameters
    ----------
    designs : np.ndarray
        (n, 6) designs in the paper's units (kN/mm, kN s/m; columns
        :data:`robusthunt.model.units.DESIGN_COLUMNS`).
    evaluator : Evaluator | None, default None
        The batched kernels (:func:`robusthunt.analysis.indices.evaluator`; default from ``data/``).
    indices : Sequence[str], default INDEX_NAMES
        Which of ``zeta_low, zeta_norm, std_par, std_lambda`` (Table 1) to compute.
    std_par_samples : int | None, default None
        Perturbed designs per std(ζ_par) (``n_par``); ``None`` keeps the evaluator's
        (1000 by default, the paper's).  A reduced value uses the first ``n_par`` of the
        1000 perturbation rows.

    Returns
    -------
    pandas.DataFrame
        (n, len(indices)), dimensionless; NaN where no mode fits the hunting rule.
    """
    ev = _with_n_par(evaluator, std_par_samples)
    d = np.atleast_2d(np.asarray(designs, float))
    unknown = [i for i in indices if i not in INDEX_NAMES]
    if unknown:
        raise KeyError(f"unknown index {unknown[0]!r}; known: {INDEX_NAMES}")
    return pd.DataFrame({i: ev.compute(i, d) for i in indices})


def vehicle_sobol(n: int, seed: int, evaluator: Evaluator | None = None, indices: Sequence[str] = INDEX_NAMES,
                  std_par_samples: int | None = None, space: DesignSpace | None = None,
                  conf_level: float = 0.95, num_resamples: int = 200, nan_policy: str = "median") -> pd.DataFrame:
    """Sobol' indices of the Table 1 indices over the Table 2 box (uniform on each range).

    Runs :func:`sobol_indices` with :func:`index_outputs` as the model: ``8 n`` designs
    (d = 6, first and total order).  See :func:`sobol_indices` for the columns; the
    frame's ``attrs`` hold ``std_par_samples`` (the ``n_par`` used) and ``n_designs``.

    Parameters
    ----------
    n : int
        SALib's base sample size N (a power of two); ``8 n`` designs are evaluated.
    seed : int
        Seed of the Sobol' sequence and of the bootstrap.
    evaluator : Evaluator | None, default None
        The batched kernels; ``None`` for the default model's.
    indices : Sequence[str], default INDEX_NAMES
        Which Table 1 indices are the outputs.
    std_par_samples : int | None, default None
        Perturbed designs per std(ζ_par); ``None`` keeps the evaluator's.
    space : DesignSpace | None, default None
        The design space; ``None`` for Table 2.
    conf_level : float, default 0.95
        Confidence level of the bootstrap intervals.
    num_resamples : int, default 200
        Bootstrap resamples.
    nan_policy : str, default 'median'
        ``"median"`` (default here) or ``"raise"`` for NaN outputs (:func:`sobol_indices`).

    Returns
    -------
    pd.DataFrame
        One row per (output, parameter): output, parameter, S1, S1_conf, ST, ST_conf, n_runs, n_nan
        (dimensionless).
    """
    space = space if space is not None else load_design_space()
    ev = _with_n_par(evaluator, std_par_samples)
    bounds = np.column_stack([space.lower, space.upper])
    df = sobol_indices(lambda x: index_outputs(x, ev, indices), bounds, units.DESIGN_COLUMNS, n, seed,
                       conf_level=conf_level, num_resamples=num_resamples, output_names=list(indices),
                       nan_policy=nan_policy)
    df.attrs.update({"std_par_samples": ev.settings.n_par, "n_designs": int(n) * (len(units.DESIGN_COLUMNS) + 2),
                     "seed": int(seed), "conf_level": float(conf_level)})
    return df


def dominant_parameters(sobol: pd.DataFrame, by: str = "ST") -> pd.DataFrame:
    """For each output: the parameter with the largest ``by`` index, and whether its interval
    ``by ± conf`` lies wholly above that of every other parameter ("clearly" dominant).

    Parameters
    ----------
    sobol : pd.DataFrame
        A frame of :func:`sobol_indices`.
    by : str, default 'ST'
        ``"ST"`` (total order) or ``"S1"`` (first order).

    Returns
    -------
    pd.DataFrame
        One row per output: output, parameter, the index, second, its index, clear.
    """
    rows = []
    for out, g in sobol.groupby("output", sort=False):
        g = g.sort_values(by, ascending=False)
        top, second = g.iloc[0], g.iloc[1]
        rows.append({"output": out, "parameter": top["parameter"], by: top[by],
                     "second": second["parameter"], f"{by}_second": second[by],
                     "clear": bool(top[by] - top[f"{by}_conf"] > second[by] + second[f"{by}_conf"])})
    return pd.DataFrame(rows)


def compare_std_par_samples(designs: np.ndarray, reduced: int, full: int | None = None,
                            evaluator: Evaluator | None = None, thresholds: Sequence[float] = (0.045, 0.035)
                            ) -> tuple[pd.DataFrame, dict]:
    """std(ζ_par) with ``reduced`` vs ``full`` perturbation samples on the same designs.

    Parameters
    ----------
    designs : np.ndarray
        (n, 6) designs, paper units (a subset: the full computation costs ``full`` eigen-
        solves per design).
    reduced : int
        Perturbed designs per std in the reduced computation.
    full : int | None, default None
        Perturbed designs per std in the full one; ``None``: the evaluator's (1000, Table 1).
    evaluator : Evaluator | None, default None
        The batched kernels; ``None`` for the default model's.
    thresholds : Sequence[float], default (0.045, 0.035)
        Cut-offs at which the pass/fail verdicts are compared (default: Table 1's 0.045
        and the Second Condition's 0.035, Section 3.2).

    Returns
    -------
    (frame, summary)
        frame: ``reduced, full, difference`` per design; summary: ``n``, ``reduced``,
        ``full``, ``spearman`` (rank correlation), ``max_abs_diff``, ``mean_abs_diff``,
        ``rel_rmse`` (RMS difference / RMS full) and ``agreement_<t>`` (share of designs
        with the same verdict ``std <= t``) for each threshold.
    """
    from scipy.stats import spearmanr

    base = evaluator if evaluator is not None else make_evaluator()
    full = base.settings.n_par if full is None else int(full)
    d = np.atleast_2d(np.asarray(designs, float))
    a = _with_n_par(base, reduced).std_par(d)[0]
    b = _with_n_par(base, full).std_par(d)[0]
    frame = pd.DataFrame({"reduced": a, "full": b, "difference": a - b})
    ok = np.isfinite(a) & np.isfinite(b)
    summary = {"n": int(ok.sum()), "reduced": int(reduced), "full": int(full),
               "spearman": float(spearmanr(a[ok], b[ok])[0]) if ok.sum() > 2 else math.nan,
               "max_abs_diff": float(np.max(np.abs(a[ok] - b[ok]))) if ok.any() else math.nan,
               "mean_abs_diff": float(np.mean(np.abs(a[ok] - b[ok]))) if ok.any() else math.nan,
               "rel_rmse": (float(np.sqrt(np.mean((a[ok] - b[ok]) ** 2)) / np.sqrt(np.mean(b[ok] ** 2)))
                            if ok.any() else math.nan)}
    for t in thresholds:
        summary[f"agreement_{t:g}"] = float(np.mean((a[ok] <= t) == (b[ok] <= t))) if ok.any() else math.nan
    return frame, summary

