"""The fit of one identification (issue #7): a choice → a model → its loss, the grid and the refinement.

:func:`apply_choice` turns a choice of the candidates (a model's ``model_candidates.toml``) into
a model, :func:`predict` gives its Table 3 indices, :class:`Context` holds the fit evidence
and the loss of a set; :func:`search_grid` evaluates every combination of the discrete
candidates on the grid of the continuous ones (:class:`Grid`) and :func:`refine` refines
the continuous values of the best one with a bounded :func:`scipy.optimize.minimize`.
The whole identification (cross-validation, profiles, result) is
:mod:`robusthunt.identification.identify`.
"""
from __future__ import annotations

import dataclasses
import itertools
import sys
import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd
import scipy.optimize

from ..analysis.indices import INDEX_NAMES, IndexSettings
from ..analysis.models import Setup, resolve
from ..analysis.thresholds import load_conditions
from ..model import batch_kernels, eigen, modes, statespace, units
from ..model.setup import from_files
from ..model.stability import kernel_inputs
from ..model.vehicle import FIELDS
from .evidence import (
    SETTINGS_FIELDS,
    Candidates,
    Discrete,
    fit_targets,
    set_losses,
)

# ----------------------------------------------------------------------------- the model of a choice

def apply_choice(base: Setup, choice: Mapping[str, Any], candidates: Candidates) -> Setup:
    """``base`` with the candidate values of ``choice`` (field → SI value) applied.

    Parameters
    ----------
    base : Setup
        The base model.
    choice : Mapping[str, Any]
        Candidate field → value, SI (vehicle fields, rule fields or index-setting keys).
    candidates : Candidates
        The candidates (which target each field belongs to).

    Returns
    -------
    Setup
        A model named ``"identified"`` with the values applied.
    """
    target = {c.field: c.target for c in (*candidates.continuous, *candidates.discrete)}
    veh, rule, sett = {}, {}, {}
    for field, value in choice.items():
        t = target[field]
        if t == "vehicle":
            kind = FIELDS[field][2]
            veh[field] = int(value) if kind in ("count", "sign", "flag") else float(value)
        elif t == "rule":
            rule[field] = float(value)
        else:
            sett[SETTINGS_FIELDS[field]] = int(value)
    return base.replace(name="identified", vehicle=base.vehicle.replace(**veh),
                        rule=dataclasses.replace(base.rule, **rule),
                        settings=dataclasses.replace(base.settings, **sett))


# ----------------------------------------------------------------------------- predictions and loss

def predict(designs: np.ndarray, rules: Sequence[modes.HuntingRule], settings: Sequence[IndexSettings],
            n_par: int | None = None, *, setup: Setup | None = None, solver: str = eigen.DEFAULT_SOLVER) -> np.ndarray:
    """The four indices of each design under each rule and each settings variant.

    Returns (n_rules, n_settings, n_designs, 4), columns in the order of INDEX_NAMES.  One
    eigen-solve per matrix serves every rule (:func:`robusthunt.model.batch_kernels.hunting_zeta_rules`).
    ``n_par`` limits std(ζ_par) to the first perturbation rows (screening).  The settings
    variants must share the perturbation seed and range.

    Parameters
    ----------
    designs : np.ndarray
        Designs, shape (n_designs, 6), paper units.
    rules : Sequence[modes.HuntingRule]
        The hunting-mode rules to evaluate (in place of ``setup.rule``).
    settings : Sequence[IndexSettings]
        The index-settings variants (same seed and range; in place of ``setup.settings``).
    n_par : int | None, default None
        Perturbation rows of std(ζ_par); ``None`` for each variant's ``n_par``.
    setup : Setup | None, default None
        The model whose vehicle and Table 1 (speeds and conicities, ``setup.thresholds``) are used;
        ``None`` for the default model.
    solver : str, default eigen.DEFAULT_SOLVER
        Eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).

    Returns
    -------
    np.ndarray
        Shape (n_rules, n_settings, n_designs, 4), dimensionless.
    """
    setup = resolve(setup)
    thresholds = setup.thresholds
    parts = statespace.system_parts(setup.vehicle)
    mass, groups, rel = kernel_inputs(parts, rules[0])[:3]
    R = np.array([r.as_row() for r in rules])
    code = eigen.solver_code(solver)
    si = units.design_to_si(designs)
    theta = statespace.design_coefficients(si)

    def zetas(speed_kmh, conicities, th):
        bases = np.array([statespace.affine_basis(parts, float(units.kmh_to_ms(speed_kmh)),
                                                  float(c)) for c in conicities])
        return batch_kernels.hunting_zeta_rules(bases, th, mass, groups, rel, R, code)  # (n, nb, r)

    low, norm, lam, par = (thresholds[k] for k in INDEX_NAMES[:2] + ("std_lambda", "std_par"))
    z_low = zetas(low.speed_kmh, [low.conicity], theta)[:, 0]
    z_norm = zetas(norm.speed_kmh, [norm.conicity], theta)[:, 0]
    grids = [np.round(s.conicities(), 12) for s in settings]
    lam_all = np.unique(np.concatenate(grids))
    z_lam = zetas(lam.speed_kmh, lam_all, theta)
    keys = {(s.seed, s.relative_range) for s in settings}
    if len(keys) != 1:
        raise ValueError("predict: the settings variants must share std_par's seed and range")
    f = settings[0].factors()[: (n_par or settings[0].n_par)]
    pert = (si[:, None, :] * f[None]).reshape(-1, 6)
    z_par = zetas(par.speed_kmh, [par.conicity], statespace.design_coefficients(pert))[:, 0]
    z_par = z_par.reshape(len(si), len(f), len(rules))
    out = np.empty((len(rules), len(settings), len(si), 4))
    for k, s in enumerate(settings):
        sel = np.searchsorted(lam_all, grids[k])
        out[:, k, :, 0] = z_low.T
        out[:, k, :, 1] = z_norm.T
        out[:, k, :, 2] = np.std(z_par, axis=1, ddof=s.ddof_par).T
        out[:, k, :, 3] = np.std(z_lam[:, sel, :], axis=1, ddof=s.ddof_lambda).T
    return out


# ----------------------------------------------------------------------------- search

@dataclasses.dataclass
class Grid:
    """Set losses of every candidate combination on the continuous grid.

    ``loss`` has shape (n_struct, n_grid, n_rules, n_settings, n_sets); the choice
    behind each axis is in ``structs``, ``points``, ``rules``, ``settings`` (dicts of
    field → SI value).

    Parameters
    ----------
    structs : list[dict]
        The discrete vehicle choices (field → value).
    points : list[dict]
        The continuous grid points (field → SI value).
    rules : list[dict]
        The discrete rule choices.
    settings : list[dict]
        The discrete index-setting choices.
    loss : np.ndarray
        Set losses, shape (n_struct, n_grid, n_rules, n_settings, n_sets), dimensionless.
    seconds : float
        Wall time of the screen, s.
    passing : np.ndarray
        How many sets pass all four thresholds of Table 1 at each grid choice (screening
        std(ζ_par)), shape (n_struct, n_grid, n_rules, n_settings).
    """

    structs: list[dict]
    points: list[dict]
    rules: list[dict]
    settings: list[dict]
    loss: np.ndarray
    seconds: float
    passing: np.ndarray

    def choice(self, idx) -> dict:
        """The candidate values behind one grid index ``(struct, point, rule, settings)``.

        Parameters
        ----------
        idx : tuple of int
            ``(struct, point, rule, settings)`` indices.

        Returns
        -------
        dict
            Field → value, SI.
        """
        s, g, r, k = idx
        return {**self.structs[s], **self.points[g], **self.rules[r], **self.settings[k]}

    def best(self, sets: np.ndarray) -> tuple[tuple[int, int, int, int], float]:
        """The grid index of least total loss over the sets ``sets``, and that loss.

        Parameters
        ----------
        sets : np.ndarray
            Boolean mask (or indices) of the sets counted.

        Returns
        -------
        idx : tuple of int
            ``(struct, point, rule, settings)``.
        loss : float
            The total loss there.
        """
        total = self.loss[..., sets].sum(axis=-1)
        i = np.unravel_index(int(np.argmin(total)), total.shape)
        return tuple(int(x) for x in i), float(total[i])

    def best_with(self, d: Discrete, value) -> tuple[tuple[int, int, int, int], float]:
        """The least total loss (all sets) with the discrete candidate ``d`` fixed at ``value``.

        Parameters
        ----------
        d : Discrete
            The discrete candidate.
        value : object
            The value it is fixed at, one of ``d.values``.

        Returns
        -------
        idx : tuple of int
            ``(struct, point, rule, settings)``.
        loss : float
            The total loss there.
        """
        axis, choices = {"vehicle": (0, self.structs), "rule": (2, self.rules),
                         "settings": (3, self.settings)}[d.target]
        total = self.loss.sum(axis=-1)
        sl = [slice(None)] * 4
        sl[axis] = [i for i, ch in enumerate(choices) if ch[d.field] != value]
        total[tuple(sl)] = np.inf
        i = np.unravel_index(int(np.argmin(total)), total.shape)
        return tuple(int(x) for x in i), float(total[i])


def _product(cands: Sequence[Discrete]) -> list[dict]:
    return [dict(zip([c.field for c in cands], vals)) for vals in itertools.product(*[c.values for c in cands])]


class Context:
    """Everything the search needs, loaded once.

    Parameters
    ----------
    candidates : Candidates
        The candidates.
    evidence : pd.DataFrame
        The evidence (:func:`robusthunt.identification.evidence.load_evidence`).
    """

    def __init__(self, candidates: Candidates, evidence: pd.DataFrame):
        self.candidates = candidates
        self.targets = fit_targets(evidence)
        v, r, s = candidates.base_files()
        self.base = from_files("base", v, r, s)
        self.thresholds = self.base.thresholds
        self.conditions = load_conditions()
        st = candidates.settings
        self.scale = float(st["loss_scale"])
        self.n_screen = int(st["screen_n_par"])
        #: the eigenvalue solver of every evaluation of the identification (the candidates file's
        #: ``solver``; required: the fitted values are the model's inputs, so the solver they were
        #: computed with is part of their record and of the identification's key)
        self.solver = str(st["solver"])

    def losses(self, setup: Setup, rules: list[dict], settings: list[dict], n_par: int | None) -> np.ndarray:
        """Set losses of one model under each rule and settings choice.

        Parameters
        ----------
        setup : Setup
            The model (e.g. ``ctx.base.replace(vehicle=...)``): its vehicle and Table 1.
        rules : list[dict]
            Rule field changes of ``setup.rule``, one dict per rule.
        settings : list[dict]
            Index-setting changes of ``setup.settings``, one dict per variant.
        n_par : int | None
            Perturbation rows of std(ζ_par) (``None``: the settings').

        Returns
        -------
        np.ndarray
            Shape (n_rules, n_settings, n_sets), dimensionless.
        """
        return self.evaluate(setup, rules, settings, n_par)[0]

    def evaluate(self, setup: Setup, rules: list[dict], settings: list[dict],
                 n_par: int | None) -> tuple[np.ndarray, np.ndarray]:
        """Set losses of one model (:meth:`losses`) and how many sets pass all of Table 1.

        Parameters
        ----------
        setup : Setup
            The model (e.g. ``ctx.base.replace(vehicle=...)``): its vehicle and Table 1.
        rules : list[dict]
            Rule field changes of ``setup.rule``, one dict per rule.
        settings : list[dict]
            Index-setting changes of ``setup.settings``, one dict per variant.
        n_par : int | None
            Perturbation rows of std(ζ_par) (``None``: the settings').

        Returns
        -------
        loss : np.ndarray
            Shape (n_rules, n_settings, n_sets), dimensionless.
        passing : np.ndarray
            Sets passing the four thresholds of Table 1, shape (n_rules, n_settings), int.
        """
        rr = [dataclasses.replace(setup.rule, **{k: float(x) for k, x in r.items()}) for r in rules]
        ss = [dataclasses.replace(setup.settings,
                                  **{SETTINGS_FIELDS[k]: int(x) for k, x in s.items()}) for s in settings]
        return self.score(predict(self.targets.designs, rr, ss, n_par, setup=setup, solver=self.solver))

    def score(self, pred: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Set losses of predicted indices and how many sets pass all of Table 1.

        Parameters
        ----------
        pred : np.ndarray
            Our indices of the fit's sets, shape (..., n_sets, 4) in the order of INDEX_NAMES
            (:func:`predict`), dimensionless.

        Returns
        -------
        loss : np.ndarray
            Shape (..., n_sets), dimensionless (:func:`robusthunt.identification.evidence.set_losses`).
        passing : np.ndarray
            Sets passing the four thresholds of Table 1, shape (...), int.
        """
        loss = set_losses(pred, self.targets, self.thresholds, self.conditions, self.scale)
        return loss, self.thresholds.passes_all(pred).sum(axis=-1)


def search_grid(ctx: Context, progress: bool = True) -> Grid:
    """Loss of every discrete combination at every continuous grid point (screening std_par).

    Parameters
    ----------
    ctx : Context
        The search's context.
    progress : bool, default True
        Print progress to stderr.

    Returns
    -------
    Grid
        The grid of losses.
    """
    c = ctx.candidates
    t0 = time.perf_counter()
    structs = _product([d for d in c.discrete if d.target == "vehicle"])
    rules = _product([d for d in c.discrete if d.target == "rule"])
    settings = _product([d for d in c.discrete if d.target == "settings"])
    points = [dict(zip([x.field for x in c.continuous], vals))
              for vals in itertools.product(*[x.values() for x in c.continuous])]
    loss = np.empty((len(structs), len(points), len(rules), len(settings), len(ctx.targets.sets)))
    passing = np.empty(loss.shape[:-1], int)
    total = len(structs) * len(points)
    for a, st in enumerate(structs):
        for g, pt in enumerate(points):
            veh = apply_choice(ctx.base, {**st, **pt}, c).vehicle
            loss[a, g], passing[a, g] = ctx.evaluate(ctx.base.replace(vehicle=veh), rules, settings, ctx.n_screen)
            if progress:
                k = a * len(points) + g + 1
                print(f"\ridentify: grid {k}/{total} ({time.perf_counter() - t0:.0f} s)", end="", file=sys.stderr,
                      flush=True)
    if progress:
        print(file=sys.stderr)
    return Grid(structs, points, rules, settings, loss, time.perf_counter() - t0, passing)


def minimize_continuous(candidates: Candidates, fun, x0: np.ndarray) -> scipy.optimize.OptimizeResult:
    """The bounded refinement of the continuous values: ``refine_method`` (Powell) on values scaled
    to [0, 1] of their ranges, so that one tolerance (``refine_xtol``, ``refine_ftol``) fits all.

    Parameters
    ----------
    candidates : Candidates
        The candidates (their continuous ranges and the ``refine_*`` settings).
    fun : callable
        Loss of the continuous values (SI, in the order of ``candidates.continuous``).
    x0 : np.ndarray
        The start, SI.

    Returns
    -------
    scipy.optimize.OptimizeResult
        scipy's result with ``x`` back in SI.
    """
    lo = np.array([x.min for x in candidates.continuous])
    span = np.array([x.max - x.min for x in candidates.continuous])
    st = candidates.settings
    res = scipy.optimize.minimize(lambda u: fun(lo + u * span), (np.asarray(x0, float) - lo) / span,
                                  method=str(st["refine_method"]), bounds=[(0.0, 1.0)] * len(lo),
                                  options={"maxfev": int(st["refine_maxfev"]),
                                           "xtol": float(st.get("refine_xtol", 1e-3)),
                                           "ftol": float(st.get("refine_ftol", 1e-4))})
    res.x = lo + np.asarray(res.x, float) * span
    return res


def refine(ctx: Context, grid: Grid, idx, sets: np.ndarray) -> tuple[dict, float, int, bool]:
    """Bounded scipy.optimize over the continuous values, discrete values of ``idx`` fixed.

    Starts from the grid point of ``idx``; returns (choice, loss, evaluations, converged).  The grid
    point is kept if the optimiser finds nothing better.

    Parameters
    ----------
    ctx : Context
        The search's context.
    grid : Grid
        The grid of losses.
    idx : tuple of int
        Grid index whose discrete values are fixed and whose point starts the search.
    sets : np.ndarray
        Mask of the sets whose loss is minimised.

    Returns
    -------
    choice : dict
        All candidate values, SI.
    loss : float
        Its loss.
    evaluations : int
        Loss evaluations made.
    converged : bool
        The optimiser's success flag.
    """
    c = ctx.candidates
    s, g, r, k = idx
    fields = [x.field for x in c.continuous]
    x0 = np.array([grid.points[g][f] for f in fields])
    count = [0]

    def fun(x):
        count[0] += 1
        veh = apply_choice(ctx.base, {**grid.structs[s], **dict(zip(fields, x))}, c).vehicle
        return float(ctx.losses(ctx.base.replace(vehicle=veh), [grid.rules[r]], [grid.settings[k]],
                                ctx.n_screen)[0, 0, sets].sum())

    f0 = float(grid.loss[idx][sets].sum())
    res = minimize_continuous(c, fun, x0)
    x, fx = (res.x, float(res.fun)) if res.fun < f0 else (x0, f0)
    return ({**grid.structs[s], **dict(zip(fields, (float(v) for v in x))), **grid.rules[r], **grid.settings[k]},
            fx, count[0], bool(res.success))


def passing_tradeoff(grid: Grid, idx) -> dict:
    """What passing more typical sets costs on the candidate grid (screening std(ζ_par)).

    For each number k of the sets, the least grid loss (summed over the sets) among the grid's
    choices with at least k sets passing all four thresholds of Table 1, and how many choices
    reach it: it shows whether the candidates' physical ranges allow more sets to pass, and at
    what cost on the rest of the fit evidence.

    Parameters
    ----------
    grid : Grid
        The grid of losses (:func:`robusthunt.identification.fit.search_grid`).
    idx : tuple of int
        The best grid index (the start of the refinement).

    Returns
    -------
    dict
        ``n_choices``, ``max_passing``, ``best_grid_passing`` (at ``idx``) and ``by_passing``:
        ``{k: {"n_choices": ..., "least_loss": ...}}`` for k = 0 .. n_sets (``least_loss``
        ``None`` where no choice reaches k).
    """
    total = grid.loss.sum(axis=-1)
    n_sets = grid.loss.shape[-1]
    by = {}
    for k in range(n_sets + 1):
        sel = grid.passing >= k
        by[str(k)] = {"n_choices": int(sel.sum()), "least_loss": float(total[sel].min()) if sel.any() else None}
    return {"n_choices": int(grid.passing.size), "max_passing": int(grid.passing.max()),
            "best_grid_passing": int(grid.passing[tuple(idx)]), "by_passing": by}
