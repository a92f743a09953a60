"""A check of the held heights, not part of the fit: refit together the ones their profiles do not justify.

The identification holds the heights of ``[[held]]`` in the candidates file at their handbook
values and profiles each one at a time (``result["held"]``).  A held value is *justified* when
fitting it would lower the loss by no more than the indistinguishability threshold
(:func:`robusthunt.identification.acceptance.held_verdicts`).  For the ones that are not,
:func:`held_refit` refines them together with the continuous candidates, from the identified
values, with the fit's own optimiser, loss (fit evidence only) and tolerances
(:func:`robusthunt.identification.fit.minimize_continuous`), and reports where they land:
the loss, and whether a value lies at an end of its range
(:func:`robusthunt.identification.identify.bound_status`; a held range declares no physical
limit).  It reports and never chooses: the model keeps its identified values.
"""
from __future__ import annotations

import dataclasses
import time
from pathlib import Path
from typing import Any

import numpy as np

from ..model import units
from ..store import jsonable
from .acceptance import held_verdicts
from .checks import cached_check
from .evidence import Continuous, load_candidates, load_evidence
from .fit import Context, apply_choice, minimize_continuous
from .identify import bound_status


def as_continuous(held: dict, kept: float) -> Continuous:
    """A ``[[held]]`` entry of the candidates file as a continuous candidate refined from ``kept``.

    Parameters
    ----------
    held : dict
        The entry (``field``, ``unit``, ``min``, ``max``, in its unit).
    kept : float
        The held value, SI.

    Returns
    -------
    Continuous
        On the entry's range (SI), not gridded, no physical limit declared.
    """
    f = units.factor(held["unit"])
    return Continuous(field=held["field"], target="vehicle", unit=held["unit"], min=float(held["min"]) * f,
                      max=float(held["max"]) * f, grid=1, prior=float(kept))


def held_refit(result: dict, candidates_path: str | Path | None = None,
               evidence_path: str | Path | None = None) -> dict:
    """Refit the held values that their profiles do not justify, with the continuous candidates.

    Parameters
    ----------
    result : dict
        An identification result (``key``, ``chosen``, ``held``, ``profiles["delta"]``, ``loss``).
    candidates_path : str | Path | None, default None
        Its candidates file; ``None`` for the identified model's.
    evidence_path : str | Path | None, default None
        The evidence file; ``None`` for ``data/evidence.toml``.

    Returns
    -------
    dict
        ``key`` (the result's), ``fields`` (the held values refitted; empty when every one is
        justified, then nothing is solved), ``start_loss`` (the identified loss), ``loss``,
        ``values`` (field → SI, continuous candidates and refitted heights), ``bounds`` (field →
        :func:`bound_status`), ``at_undeclared_bound`` (fields), ``evaluations``, ``converged``,
        ``seconds``.
    """
    t0 = time.perf_counter()
    cands = load_candidates(candidates_path)
    verdicts = held_verdicts(result["held"], float(result["profiles"]["delta"]))
    refit = [h for h in cands.held if not verdicts[h["field"]]["justified"]]
    out: dict[str, Any] = {"key": result["key"], "fields": [h["field"] for h in refit],
                           "start_loss": float(result["loss"])}
    if not refit:
        return jsonable({**out, "loss": out["start_loss"], "values": {}, "bounds": {}, "at_undeclared_bound": [],
                         "evaluations": 0, "converged": True, "seconds": time.perf_counter() - t0})
    extra = [as_continuous(h, verdicts[h["field"]]["kept"]) for h in refit]
    wider = dataclasses.replace(cands, continuous=(*cands.continuous, *extra))
    ctx = Context(wider, load_evidence(evidence_path))
    chosen = result["chosen"]
    fields = [x.field for x in wider.continuous]
    rules = [{d.field: chosen[d.field] for d in cands.discrete if d.target == "rule"}]
    settings = [{d.field: chosen[d.field] for d in cands.discrete if d.target == "settings"}]
    count = [0]

    def fun(x) -> float:
        count[0] += 1
        veh = apply_choice(ctx.base, {**chosen, **dict(zip(fields, (float(v) for v in x)))}, wider).vehicle
        return float(ctx.losses(ctx.base.replace(vehicle=veh), rules, settings, ctx.n_screen)[0, 0].sum())

    x0 = np.array([chosen[f] for f in fields[:len(cands.continuous)]] + [x.prior for x in extra], float)
    res = minimize_continuous(wider, fun, x0)
    frac = float(cands.settings["bound_flag_fraction"])
    values = dict(zip(fields, (float(v) for v in res.x)))
    bounds = {c.field: bound_status(c, values[c.field], frac) for c in wider.continuous}
    out.update({"loss": float(res.fun), "values": values, "bounds": bounds,
                "at_undeclared_bound": [f for f, b in bounds.items() if b["at_undeclared_bound"]],
                "evaluations": count[0], "converged": bool(res.success), "seconds": time.perf_counter() - t0})
    return jsonable(out)


def cached_held_refit(name: str = "physical", force: bool = False) -> dict:
    """:func:`held_refit` of a model's stored identification, cached beside it (``<result>_held_refit.json``).

    Parameters
    ----------
    name : str, default "physical"
        A model of :data:`robusthunt.identification.identify.IDENTIFICATIONS`.
    force : bool, default False
        Recompute even if the cache holds the result's key.

    Returns
    -------
    dict
        :func:`held_refit`.
    """
    return cached_check(name, "held_refit", held_refit, force)
