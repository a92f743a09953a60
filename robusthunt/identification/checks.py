"""Checks of an identification's result that are not part of its fit (issue 13).

* :func:`screen_against_full`: the chosen values' std(ζ_par) and Table 1 passes with the
  fit's screening sample and with the full one;
* :func:`full_sample_refinement` / :func:`cached_full_sample_refinement`: the continuous values
  refined again on the full sample, the loss (fit evidence only) unchanged, cached beside the
  result and keyed by it.

They read the fit evidence only, like the fit; they report and never choose.
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from ..names import INDEX_NAMES
from ..store import cached_json, jsonable
from .evidence import IdentificationError, load_candidates, load_evidence
from .fit import Context, apply_choice, minimize_continuous, predict
from .identify import IDENTIFICATIONS, load_result


def screen_against_full(result: dict, candidates_path: str | Path | None = None,
                        evidence_path: str | Path | None = None) -> dict:
    """The chosen model's std(ζ_par) and Table 1 passes with the fit's screening sample and the full one.

    The fit evaluates std(ζ_par) on the first ``screen_n_par`` perturbation rows (the loss
    is screened); the reported indices use all of them.  Where a set's std(ζ_par) lies within
    the screening's sampling error of the Table 1 bound, the two can disagree on a pass.

    Parameters
    ----------
    result : dict
        An identification result (its ``chosen`` values).
    candidates_path : str | Path | None, default None
        Its candidates file; ``None`` for the identified model's.
    evidence_path : str | Path | None, default None
        The evidence file; ``None`` for ``data/evidence.toml``.

    Returns
    -------
    dict
        ``screen_n_par`` and ``full_n_par`` (perturbations), ``passing_screen`` and
        ``passing_full`` (sets passing all of Table 1), ``passes_screen`` and ``passes_full``
        (per set), ``std_par_screen`` and ``std_par_full`` (per set, dimensionless),
        ``loss_screen`` and ``loss_full`` (the fit loss, summed), ``solves_screen`` and
        ``solves_full`` (eigen-solves per set and evaluation: ζ_low, ζ_norm, every conicity of
        std(ζ_λ) and the perturbations).
    """
    cands = load_candidates(candidates_path)
    ctx = Context(cands, load_evidence(evidence_path))
    model = apply_choice(ctx.base, result["chosen"], cands)
    out: dict[str, Any] = {}
    for label, n_par in (("screen", ctx.n_screen), ("full", model.settings.n_par)):
        pred = predict(ctx.targets.designs, [model.rule], [model.settings], n_par, setup=model,
                       solver=ctx.solver)[0, 0]
        ok = ctx.thresholds.passes_all(pred)
        out.update({f"{label}_n_par": int(n_par), f"passing_{label}": int(ok.sum()),
                    f"passes_{label}": [bool(x) for x in ok],
                    f"std_par_{label}": pred[:, INDEX_NAMES.index("std_par")].tolist(),
                    f"loss_{label}": float(ctx.score(pred)[0].sum()),
                    f"solves_{label}": 2 + len(model.settings.conicities()) + int(n_par)})
    return out


def full_sample_refinement(result: dict, candidates_path: str | Path | None = None,
                           evidence_path: str | Path | None = None) -> dict:
    """A check of the fit, not part of it: refine the continuous values again on the full std(ζ_par) sample.

    The identification screens std(ζ_par) on its first ``screen_n_par`` perturbations
    (:func:`robusthunt.identification.fit.refine`).  This starts from its chosen values,
    discrete values fixed, and minimises the same loss (the fit evidence only) with every
    perturbation, with the same optimiser and tolerances
    (:func:`robusthunt.identification.fit.minimize_continuous`).  It shows whether the screen,
    rather than the evidence, decides how many typical sets pass Table 1.

    Parameters
    ----------
    result : dict
        An identification result (its ``key`` and ``chosen`` values).
    candidates_path : str | Path | None, default None
        Its candidates file; ``None`` for the identified model's.
    evidence_path : str | Path | None, default None
        The evidence file; ``None`` for ``data/evidence.toml``.

    Returns
    -------
    dict
        ``key`` (the result's), ``n_par``, ``start`` and ``refined`` (each ``{"values": {field: SI},
        "loss": ..., "passing": sets passing all of Table 1}``), ``evaluations``, ``converged``,
        ``seconds``.
    """
    t0 = time.perf_counter()
    cands = load_candidates(candidates_path)
    ctx = Context(cands, load_evidence(evidence_path))
    chosen = result["chosen"]
    fields = [x.field for x in cands.continuous]
    rules = [{d.field: chosen[d.field] for d in cands.discrete if d.target == "rule"}]
    settings = [{d.field: chosen[d.field] for d in cands.discrete if d.target == "settings"}]
    seen: dict[bytes, tuple[float, int]] = {}     # solved points: the start and the optimum are not solved again
    count = [0]

    def evaluate(x) -> tuple[float, int]:
        x = np.asarray(x, float)
        if x.tobytes() not in seen:
            veh = apply_choice(ctx.base, {**chosen, **dict(zip(fields, (float(v) for v in x)))}, cands).vehicle
            loss, passing = ctx.evaluate(ctx.base.replace(vehicle=veh), rules, settings, None)
            seen[x.tobytes()] = (float(loss[0, 0].sum()), int(passing[0, 0]))
        return seen[x.tobytes()]

    x0 = np.array([chosen[f] for f in fields], float)

    def fun(x) -> float:
        count[0] += 1
        return evaluate(x)[0]

    res = minimize_continuous(cands, fun, x0)
    out: dict[str, Any] = {"key": result["key"], "n_par": int(ctx.base.settings.n_par)}
    for name, x in (("start", x0), ("refined", np.asarray(res.x, float))):
        loss, passing = evaluate(x)
        out[name] = {"values": dict(zip(fields, (float(v) for v in x))), "loss": loss, "passing": passing}
    out.update({"evaluations": count[0], "converged": bool(res.success), "seconds": time.perf_counter() - t0})
    return jsonable(out)


def cached_full_sample_refinement(name: str = "physical", force: bool = False) -> dict:
    """:func:`full_sample_refinement` of a model's stored identification, cached beside it.

    The cache, ``<result>_full_sample.json``, holds the identification's key; a different key
    (the identification was run again) or ``force`` recomputes it (about two minutes).

    Parameters
    ----------
    name : str, default "physical"
        A model of :data:`IDENTIFICATIONS`.
    force : bool, default False
        Recompute even if the cache is current.

    Returns
    -------
    dict
        :func:`full_sample_refinement`.
    """
    return cached_check(name, "full_sample", full_sample_refinement, force)


def cached_check(name: str, suffix: str, check, force: bool = False) -> dict:
    """A check of a model's stored identification, cached beside it as ``<result>_<suffix>.json``.

    The cache holds the identification's key; a different key (the identification was run
    again) or ``force`` recomputes it.

    Parameters
    ----------
    name : str
        A model of :data:`IDENTIFICATIONS`.
    suffix : str
        The cache file's suffix (``full_sample``, ``held_refit``).
    check : callable
        ``check(result, candidates_path) -> dict``, JSON-able.
    force : bool, default False
        Recompute even if the cache is current.

    Returns
    -------
    dict
        The check's result.
    """
    if name not in IDENTIFICATIONS:
        raise IdentificationError(f"model {name!r}: not identified (identified models: {', '.join(IDENTIFICATIONS)})")
    candidates, result_path, _ = IDENTIFICATIONS[name]
    result = load_result(result_path)
    if result is None:
        raise IdentificationError(f"{result_path}: missing; run `robusthunt --model {name} identify`")
    path = Path(result_path).with_name(Path(result_path).stem + f"_{suffix}.json")
    return cached_json(path, result["key"], lambda: check(result, candidates), force, IdentificationError, "check")
