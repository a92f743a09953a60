"""Identify the values the paper leaves out, from the paper's own evidence (issue #7).

The paper prints the vehicle (Appendix Table 1) but not everything a 25-DOF model needs.
The unstated choices and the values each may take are written down first, in
each model's ``model_candidates.toml`` (``robusthunt/data/models/<name>/``); the published facts and their roles in
``data/evidence.toml``.  This module

1. evaluates every combination of the discrete candidates on the grid of the continuous
   ones (:func:`.fit.search_grid`) and records, per Table 3 set, the loss on the **fit**
   evidence only (the 24 Table 3 values, each standing for ±0.005, and the statements
   that s1–s6 pass Table 1 and their own Section 3.2 condition);
2. picks the combination with the least loss and refines its continuous values with a
   bounded :func:`scipy.optimize.minimize` (:func:`.fit.refine`);
3. cross-validates by leaving one set out: the whole choice (discrete and continuous) is
   made again on five sets and the sixth is predicted (:func:`identify`);
4. gives a profile of each fitted value and says which alternatives the evidence cannot
   tell apart.

Hold-out evidence is never read here to choose anything: :func:`holdout_screen` only
reports, for the notebook's table, what a small search says of each candidate.

The loss of one set is ``Σ (max(|ours − published| − tol, 0) / s)²`` over its Table 3
values plus ``Σ (violation / s)²`` of the Table 1 ranges and of its own condition, with
``s = loss_scale`` (0.005).  During the search and the refinement std(ζ_par) uses the
first ``screen_n_par`` perturbation rows; every number reported for a chosen model is
recomputed with the full index settings (:func:`robusthunt.analysis.indices.robust_indices`).
"""
from __future__ import annotations

import dataclasses
import json
import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import scipy.optimize

from .. import __version__, paths
from ..analysis.indices import INDEX_NAMES, robust_indices
from ..analysis.models import Setup
from ..key import artefact_key, canonical
from ..model import units
from ..store import cached_json, jsonable
from .acceptance import per_index_verdicts
from .evidence import (  # noqa: F401 (re-exported)
    SETTINGS_FIELDS,
    Candidates,
    Continuous,
    Discrete,
    FitTargets,
    IdentificationError,
    acceptance,
    fit_targets,
    load_candidates,
    load_evidence,
    set_losses,
)
from .fit import Context, Grid, apply_choice, passing_tradeoff, search_grid
from .prior import prior_choice
from .restarts import refine_from_starts
from .vehicle_file import identified_section  # noqa: F401  (part of this module's interface)

# ----------------------------------------------------------------------------- the identification

def _mae(pred: np.ndarray, targets: FitTargets) -> dict[str, float]:
    d = np.abs(pred - targets.values)
    return {name: float(np.nanmean(d[:, j])) for j, name in enumerate(INDEX_NAMES)}


def full_indices(model: Setup, designs: np.ndarray, solver: str) -> np.ndarray:
    """The four indices with the model's full settings (the production path) → (n, 4).

    Parameters
    ----------
    model : Setup
        The model.
    designs : np.ndarray
        Designs, shape (n, 6), paper units.
    solver : str
        Eigenvalue solver (the identification's, :attr:`robusthunt.identification.fit.Context.solver`).

    Returns
    -------
    np.ndarray
        Shape (n, 4), dimensionless, columns in the order of INDEX_NAMES.
    """
    df = robust_indices(designs, model, solver=solver)
    return df[list(INDEX_NAMES)].to_numpy(float)


def _verdicts(pred: np.ndarray, ctx: Context) -> dict[str, list[bool]]:
    th = ctx.thresholds
    passes = [bool(all(th[n].passes(np.array([pred[i, j]]))[0] for j, n in enumerate(INDEX_NAMES)))
              for i in range(len(pred))]
    cond = []
    for i, number in enumerate(ctx.targets.condition):
        c = next((c for c in ctx.conditions if c.number == number), None)
        cond.append(bool(c is None or c.passes(np.array([pred[i, INDEX_NAMES.index(c.index)]]))[0]))
    return {"passes_table1": passes, "meets_condition": cond}


def _s2(loss_min: float, n: int, p: int) -> float:
    return max(loss_min / max(n - p, 1), 1.0)


def bound_status(x: Continuous, value: float, fraction: float) -> dict:
    """Whether an adopted continuous value sits at an end of its range, and whether that end is declared.

    Parameters
    ----------
    x : Continuous
        The candidate (its range and ``physical_limit``).
    value : float
        The adopted value, SI.
    fraction : float
        ``bound_flag_fraction``: within this fraction of the range's width of an end is "at" it.

    Returns
    -------
    dict
        ``at_bound`` (``"min"``, ``"max"`` or ``""``), ``physical_limit`` (the declared end or ``""``) and
        ``at_undeclared_bound`` (at an end that is not a declared physical limit).

    Examples
    --------
    >>> from robusthunt.identification.evidence import Continuous
    >>> c = Continuous("creep_factor", "vehicle", "-", 0.5, 1.0, 3, 1.0)
    >>> bound_status(c, 0.9998, 0.02)["at_undeclared_bound"]
    True
    >>> bound_status(Continuous("creep_factor", "vehicle", "-", 0.5, 1.0, 3, 1.0, physical_limit="max",
    ...              physical_limit_source="s"), 0.9998, 0.02)["at_undeclared_bound"]
    False
    """
    flag = fraction * (x.max - x.min)
    end = "min" if value - x.min <= flag else "max" if x.max - value <= flag else ""
    return {"at_bound": end, "physical_limit": x.physical_limit,
            "at_undeclared_bound": bool(end) and end != x.physical_limit}


def profiles(ctx: Context, grid: Grid, idx, chosen: dict, s2: float, n_points: int | None = None) -> dict:
    """Profiles of the fitted values and of the discrete alternatives.

    Continuous: for each value on ``n_points`` across its range (and the fitted value) the
    other continuous values are optimised again (bounded, discrete values as chosen);
    the interval is where this profile loss stays within ``profile_delta · s2`` of its
    minimum.  Discrete: the least grid loss with each alternative fixed (all else free).

    Parameters
    ----------
    ctx : Context
        The search's context.
    grid : Grid
        The grid of losses.
    idx : tuple of int
        The chosen grid index.
    chosen : dict
        The chosen values, SI.
    s2 : float
        Loss scale of the interval (:func:`_s2`).
    n_points : int | None, default None
        Profile points per value; ``None``: ``profile_points`` of the settings (21).

    Returns
    -------
    dict
        ``{"continuous": {field: {...}}, "discrete": {field: {...}}, "delta": ...}``.
    """
    c = ctx.candidates
    n_points = int(n_points if n_points is not None else c.settings.get("profile_points", 21))
    delta = float(c.settings["profile_delta"]) * s2
    s, _, r, k = idx
    out: dict[str, Any] = {"continuous": {}, "discrete": {}, "delta": delta}

    def loss_at(values: dict) -> float:
        veh = apply_choice(ctx.base, {**grid.structs[s], **values}, c).vehicle
        return float(ctx.losses(ctx.base.replace(vehicle=veh), [grid.rules[r]], [grid.settings[k]],
                                ctx.n_screen)[0, 0].sum())

    for x in c.continuous:
        others = [y for y in c.continuous if y.field != x.field]
        vals = np.union1d(np.linspace(x.min, x.max, n_points), [chosen[x.field]])
        prof = []
        reopt = bool(c.settings.get("profile_reoptimize", True))
        for v in vals:
            if not others or not reopt:
                prof.append(loss_at({**{y.field: chosen[y.field] for y in others}, x.field: v}))
                continue
            x0 = np.array([chosen[y.field] for y in others])
            res = scipy.optimize.minimize(lambda z, x=x, v=v, others=others:
                                          loss_at({x.field: v, **dict(zip([y.field for y in others], z))}), x0,
                                          method=str(c.settings["refine_method"]),
                                          bounds=[(y.min, y.max) for y in others],
                                          options={"maxfev": 20, "xtol": 1e-3, "ftol": 1e-4})
            prof.append(min(float(res.fun), loss_at({x.field: v, **dict(zip([y.field for y in others], x0))})))
        prof = np.array(prof)
        ok = vals[prof <= prof.min() + delta]
        value = chosen[x.field]
        out["continuous"][x.field] = {
            "grid": vals.tolist(), "profile": prof.tolist(), "value": value, "unit": x.unit,
            "interval": [float(ok.min()), float(ok.max())], "range": [x.min, x.max],
            **bound_status(x, value, float(c.settings["bound_flag_fraction"]))}
    grid_min = float(grid.loss.sum(axis=-1).min())
    for d in c.discrete:
        rows = {}
        for v in d.values:
            best = grid.best_with(d, v)[1]
            rows[str(v)] = {"loss": best, "told_apart": bool(best > grid_min + delta) or v == chosen[d.field]}
        out["discrete"][d.field] = {"value": chosen[d.field], "alternatives": rows,
                                    "cannot_tell_apart": [k for k, r in rows.items()
                                                          if not r["told_apart"] and k != str(chosen[d.field])]}
    return out


def holdout_screen(model: Setup, n_sets: int, seed: int, n_par: int, solver: str) -> dict:
    """Hold-out screening of one model (never used to choose): a small random search.

    ``n_sets`` designs of the Table 2 box (seed ``seed``), the Fig. 2 filter with
    std(ζ_par) from ``n_par`` perturbations; the designs passing Table 1 and the counts of
    the three Section 3.2 conditions, scaled to 50,000 designs.

    Parameters
    ----------
    model : Setup
        The model.
    n_sets : int
        Designs drawn.
    seed : int
        Seed of the designs.
    n_par : int
        Perturbations per std(ζ_par).
    solver : str
        Eigenvalue solver (the identification's).

    Returns
    -------
    dict
        n_sets, seed, n_par, passed, passed_per_50000, counts_per_50000.
    """
    from ..search import doe, searchsetup  # the search pulls in pyarrow
    settings = dataclasses.replace(model.settings, n_par=n_par)
    setup = searchsetup.make_setup(n_sets=n_sets, seed=seed, setup=model, settings=settings, solver=solver)
    df = doe.filter_designs(setup.designs(), setup)
    counts = doe.condition_results(df)
    return {"n_sets": n_sets, "seed": seed, "n_par": n_par, "passed": int(df["passed"].sum()),
            "passed_per_50000": float(df["passed"].sum() * 50_000 / n_sets),
            "counts_per_50000": [float(x * 50_000 / n_sets) for x in counts["count"]]}


#: fields of the candidates file that describe a value, never change a result (not keyed)
_DESCRIPTIVE = ("reason", "source", "physical_limit_source")
#: ``[settings]`` of the candidates file naming the base model's files: keyed by the base model's values
_BASE_FILES = ("base_vehicle", "base_rule", "base_settings")


def config_key(candidates: Candidates, evidence: pd.DataFrame) -> str:
    """Key of an identification: the values it depends on (:func:`robusthunt.key.artefact_key`).

    The candidates (ranges, grids, priors, readings, held values, settings; not their
    reasons and sources), the base model's values (vehicle, rule, index settings), the fit
    evidence as the fit reads it (:func:`.evidence.fit_targets`: the published Table 3
    values, tolerances and statements), Table 1, the Section 3.2 conditions and the
    acceptance criteria.  Never file bytes, paths or the package version.

    Parameters
    ----------
    candidates : Candidates
        The candidates.
    evidence : pd.DataFrame
        The evidence.

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    def described(rec) -> dict:
        rec = rec if isinstance(rec, dict) else canonical(rec)
        return {k: v for k, v in rec.items() if k not in _DESCRIPTIVE}

    ctx = Context(candidates, evidence)
    values = {
        "continuous": [described(c) for c in candidates.continuous],
        "discrete": [described(d) for d in candidates.discrete],
        "held": [described(dict(h)) for h in candidates.held],
        "settings": {k: v for k, v in candidates.settings.items() if k not in _BASE_FILES},
        "base": {"vehicle": ctx.base.vehicle, "rule": ctx.base.rule, "settings": ctx.base.settings},
        "fit": ctx.targets,
        "thresholds": ctx.thresholds.as_dict(),
        "conditions": list(ctx.conditions),
        "acceptance": acceptance(),
    }
    return artefact_key("identification", values)


def identify(candidates_path: str | Path | None = None, evidence_path: str | Path | None = None,
             progress: bool = True, holdout: bool = True) -> dict:
    """Run the whole identification (module docstring) → a JSON-able result.

    Parameters
    ----------
    candidates_path : str | Path | None, default None
        The candidates file; ``None`` for the identified model's.
    evidence_path : str | Path | None, default None
        The evidence file; ``None`` for ``data/evidence.toml``.
    progress : bool, default True
        Print progress to stderr.
    holdout : bool, default True
        Also run the hold-out screens.

    Returns
    -------
    dict
        The result (chosen values, losses, predictions, cross-validation, profiles, ...), JSON-able.
    """
    t0 = time.perf_counter()
    cands = load_candidates(candidates_path)
    evidence = load_evidence(evidence_path)
    ctx = Context(cands, evidence)
    n = len(ctx.targets.sets)
    everything = np.ones(n, bool)
    grid = search_grid(ctx, progress)
    idx, grid_loss = grid.best(everything)
    chosen, loss, nfev, converged, starts = refine_from_starts(ctx, grid, everything)
    idx = tuple(min(starts, key=lambda r: r["loss"])["start"])   # the winning start's discrete values
    model = apply_choice(ctx.base, chosen, cands)
    pred = full_indices(model, ctx.targets.designs, ctx.solver)
    priors = prior_choice(cands)
    prior_pred = full_indices(ctx.base, ctx.targets.designs, ctx.solver)
    # leave one set out: the whole choice is made again on five sets
    cv_pred = np.empty_like(pred)
    folds = []
    for k in range(n):
        train = everything.copy()
        train[k] = False
        fchoice, floss, _, _, _ = refine_from_starts(ctx, grid, train)
        cv_pred[k] = full_indices(apply_choice(ctx.base, fchoice, cands), ctx.targets.designs[k:k + 1], ctx.solver)[0]
        folds.append({"left_out": ctx.targets.sets[k], "choice": fchoice, "train_loss": floss})
        if progress:
            print(f"identify: fold {k + 1}/{n} done ({time.perf_counter() - t0:.0f} s)", file=sys.stderr, flush=True)
    p = len(cands.continuous) + len(cands.discrete)
    s2 = _s2(loss, ctx.targets.n_facts, p)
    mae_in, mae_cv = _mae(pred, ctx.targets), _mae(cv_pred, ctx.targets)
    ratio = {k: (mae_cv[k] / mae_in[k] if mae_in[k] > 0 else math.inf) for k in INDEX_NAMES}
    prof = profiles(ctx, grid, idx, chosen, s2)
    # held values: one at a time over their range at the chosen model (screening loss)
    held = {}
    for h in cands.held:
        vals = np.linspace(float(h["min"]), float(h["max"]), 5) * units.factor(h["unit"])
        losses = [float(ctx.losses(ctx.base.replace(vehicle=model.vehicle.replace(**{h["field"]: float(v)})),
                                   [grid.rules[idx[2]]],
                                   [grid.settings[idx[3]]], ctx.n_screen)[0, 0].sum()) for v in vals]
        held[h["field"]] = {"values": vals.tolist(), "loss": losses, "kept": getattr(model.vehicle, h["field"])}
    # per-candidate table: the best combination with each discrete value fixed
    table = []
    for d in cands.discrete:
        for v in d.values:
            j, best = grid.best_with(d, v)
            table.append({"field": d.field, "value": v, "prior": v == d.prior, "chosen": v == chosen[d.field],
                          "grid_loss": best, "choice": grid.choice(j)})
    result = {
        "key": config_key(cands, evidence), "version": __version__,
        "sets": list(ctx.targets.sets), "index_names": list(INDEX_NAMES),
        "n_fit_facts": ctx.targets.n_facts, "n_fitted_values": p, "s2": s2,
        "chosen": chosen, "prior": priors, "grid_loss": grid_loss, "loss": loss, "refine_evaluations": nfev,
        "refine_converged": converged, "refine_starts": starts,
        "acceptance": per_index_verdicts(mae_in, mae_cv, _mae(prior_pred, ctx.targets)),
        "n_combinations": int(np.prod(grid.loss.shape[:1] + grid.loss.shape[2:4])), "n_grid_points": len(grid.points),
        "predicted": pred.tolist(), "prior_predicted": prior_pred.tolist(), "cv_predicted": cv_pred.tolist(),
        "published": ctx.targets.values.tolist(),
        "mae": mae_in, "prior_mae": _mae(prior_pred, ctx.targets), "cv_mae": mae_cv, "cv_ratio": ratio,
        "predictive": bool(all(r <= float(acceptance()["cv_ratio_max"]) for r in ratio.values())),
        "verdicts": _verdicts(pred, ctx), "prior_verdicts": _verdicts(prior_pred, ctx),
        "folds": folds, "profiles": prof, "held": held, "candidates_table": table,
        "grid_seconds": grid.seconds, "grid_passing": passing_tradeoff(grid, idx),
    }
    if holdout:
        st = cands.settings
        args = (int(st["holdout_n_sets"]), int(st["holdout_seed"]), int(st["screen_n_par"]), ctx.solver)
        seen: dict[str, dict] = {}
        for row in table:
            k = json.dumps(jsonable(row["choice"]), sort_keys=True)
            if k not in seen:
                seen[k] = holdout_screen(apply_choice(ctx.base, row["choice"], cands), *args)
            row["holdout"] = seen[k]
        result["holdout_chosen"] = holdout_screen(model, *args)
        result["holdout_prior"] = holdout_screen(ctx.base, *args)
    result["seconds"] = time.perf_counter() - t0
    return jsonable(result)


def load_result(path: str | Path | None = None) -> dict | None:
    """A stored identification result, or None if there is none.

    Parameters
    ----------
    path : str | Path | None, default None
        The JSON file; ``None`` for ``data/generated/identified/identification.json``.

    Returns
    -------
    dict | None
        The result, or ``None`` if there is no file.
    """
    path = Path(path) if path is not None else paths.IDENTIFICATION
    if not path.exists():
        return None
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise IdentificationError(f"{path}: corrupt identification result: {exc}") from None


#: The identified models: name → (candidates file, result file, run the hold-out screens).  The
#: physical model's hold-out evidence is judged on its shipped paper-size search (notebooks 03
#: and 00), so its identification runs without the small hold-out screens; the first
#: identification (``identified``) keeps them, as it was run.
IDENTIFICATIONS = {
    "identified": (paths.MODEL_CANDIDATES, paths.IDENTIFICATION, True),
    "physical": (paths.PHYSICAL / "model_candidates.toml", paths.generated("physical") / "identification.json",
                 False),
}


def cached_identification(path: str | Path | None = None, force: bool = False, progress: bool = True,
                          candidates_path: str | Path | None = None, holdout: bool = True) -> dict:
    """The identification, from its result file when the stored key matches, else run and store.

    ``candidates_path`` selects another candidates file (e.g. ``robusthunt/data/models/physical/model_candidates.toml``,
    whose result is ``data/generated/physical/identification.json``).

    Parameters
    ----------
    path : str | Path | None, default None
        The JSON file; ``None`` for ``data/generated/identified/identification.json``.
    force : bool, default False
        Run even when the stored key matches.
    progress : bool, default True
        Print progress to stderr.
    candidates_path : str | Path | None, default None
        The candidates file; ``None`` for the default.
    holdout : bool, default True
        Also run the hold-out screens.

    Returns
    -------
    dict
        The result of :func:`identify`.
    """
    path = Path(path) if path is not None else paths.IDENTIFICATION
    return cached_json(path, config_key(load_candidates(candidates_path), load_evidence()),
                       lambda: identify(candidates_path, progress=progress, holdout=holdout), force,
                       IdentificationError, "identification result")
