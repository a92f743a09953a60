"""Notebook 05's run sizes, run bookkeeping, summaries, macros and its evaluations-to-K table.

Notebook 05 (beyond the paper) holds only parameters, calls, displays and prose; what it
computes from its runs is here.  The statements and the other tables are in
:mod:`robusthunt.paper.beyond`.

Runs are kept as ``{label: history}`` with ``label = "<method> seed <s>"`` and, beside it,
``{label: method}`` (:func:`run_labels`), so no code recovers a method from its label.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ..analysis.designspace import DesignSpace
from ..analysis.thresholds import SingleIndexCondition, Thresholds
from ..beyond import moo, moo_compare
from ..model import units
from ..names import PARAMETER_TEX
from . import latex
from .beyond import etk_text
from .macros import condition_word
from .params import ParameterError

#: the two methods compared, and their macro tags
METHODS = {"NSGA-II": "Nsga", "DOE": "Doe"}
#: the run sizes of the full and the quick mode: parameter → (full, quick); a parameter that
#: is None in the notebook takes the value of its mode.  Run sizes, not physics: chosen so the
#: full mode runs in minutes and the quick mode in about a minute on two cores.
SIZES = {"gsa_n": (512, 32), "gsa_std_par_samples": (100, 20), "check_n_designs": (100, 8),
         "pop_size": (60, 16), "n_gen": (50, 6), "moo_std_par_samples": (200, 20)}


def run_sizes(params: Mapping[str, Any], paper_counts: Sequence[int], n_conditions: int) -> dict[str, Any]:
    """The notebook's run sizes: each ``None`` parameter resolved by the mode (:data:`SIZES`).

    Parameters
    ----------
    params : Mapping[str, Any]
        The checked notebook parameters (``quick``, the keys of :data:`SIZES`, ``moo_seeds``, ``doe_seeds``,
        ``ks``).
    paper_counts : Sequence[int]
        The paper's counts of the three conditions (the default K).
    n_conditions : int
        How many Section 3.2 conditions there are (one K each).

    Returns
    -------
    dict
        the keys of :data:`SIZES` resolved, ``moo_seeds`` and ``doe_seeds`` (the first two in
        quick mode), ``ks`` and ``budget`` (= pop_size · n_gen designs per run).
    """
    quick = bool(params["quick"])
    out: dict[str, Any] = {k: params[k] if params[k] is not None else (fast if quick else full)
                           for k, (full, fast) in SIZES.items()}
    out["moo_seeds"] = list(params["moo_seeds"][:2] if quick else params["moo_seeds"])
    out["doe_seeds"] = list(params["doe_seeds"][:2] if quick else params["doe_seeds"])
    ks = params["ks"] if params["ks"] is not None else ([2, 2, 2] if quick else list(paper_counts))
    if len(ks) != n_conditions:
        raise ParameterError(f"parameter 'ks': need {n_conditions} integers >= 1 (one K per "
                             f"Section 3.2 condition), got {ks}")
    out["ks"] = list(ks)
    out["budget"] = out["pop_size"] * out["n_gen"]
    return out


def sizes_frame(sizes: Mapping[str, Any]) -> pd.DataFrame:
    """The run sizes as a two-column table for display.

    Parameters
    ----------
    sizes : Mapping[str, Any]
        The run sizes (:func:`run_sizes`).

    Returns
    -------
    pd.DataFrame
        Columns setting, value.
    """
    return pd.DataFrame({"setting": ["gsa N", "gsa designs", "gsa std_par samples", "check designs", "NSGA-II seeds",
                                     "DOE seeds", "pop size", "generations", "budget per run", "moo std_par samples",
                                     "K"],
                         "value": [sizes["gsa_n"], 8 * sizes["gsa_n"], sizes["gsa_std_par_samples"],
                                   sizes["check_n_designs"], sizes["moo_seeds"], sizes["doe_seeds"], sizes["pop_size"],
                                   sizes["n_gen"], sizes["budget"], sizes["moo_std_par_samples"], sizes["ks"]]})


def run_labels(moo_seeds: Sequence[int], doe_seeds: Sequence[int]) -> dict[str, str]:
    """``{label: method}`` of every run, NSGA-II first, in seed order.

    Parameters
    ----------
    moo_seeds : Sequence[int]
        Seeds of the NSGA-II runs.
    doe_seeds : Sequence[int]
        Seeds of the DOE runs.

    Returns
    -------
    dict[str, str]
        Label → ``"NSGA-II"`` or ``"DOE"``.
    """
    return {**{f"NSGA-II seed {s}": "NSGA-II" for s in moo_seeds}, **{f"DOE seed {s}": "DOE" for s in doe_seeds}}


def of_method(methods: Mapping[str, str], method: str) -> list[str]:
    """The labels of the runs of one method.

    Parameters
    ----------
    methods : Mapping[str, str]
        Label → method (:func:`run_labels`).
    method : str
        ``"NSGA-II"`` or ``"DOE"``.

    Returns
    -------
    list[str]
        The labels, in order.
    """
    return [lab for lab, m in methods.items() if m == method]


def run_table(runs: Mapping[str, pd.DataFrame], seconds: Mapping[str, float],
              conditions: Sequence[SingleIndexCondition], thresholds: Thresholds) -> pd.DataFrame:
    """One row per run: evaluations, eigen-solves, distinct feasible designs, per condition, seconds.

    Parameters
    ----------
    runs : Mapping[str, pd.DataFrame]
        Label → evaluation history.
    seconds : Mapping[str, float]
        Label → wall time, s.
    conditions : Sequence[SingleIndexCondition]
        The Section 3.2 conditions.
    thresholds : Thresholds
        Table 1 (``setup.thresholds``).

    Returns
    -------
    pd.DataFrame
        One row per run.
    """
    def n_found(h, c):
        return int(moo_compare.found_curve(h, c, thresholds)["n_found"].iloc[-1])

    return pd.DataFrame([{"run": label, "evaluations": len(h), "eigen_solves": int(h["n_solves"].sum()),
                          "distinct_feasible": n_found(h, None),
                          **{c.name: n_found(h, c) for c in conditions},
                          "seconds": round(seconds[label], 1)} for label, h in runs.items()])


def evaluations_to_k(runs: Mapping[str, pd.DataFrame], methods: Mapping[str, str],
                     conditions: Sequence[SingleIndexCondition], ks: Sequence[int],
                     thresholds: Thresholds) -> tuple[dict, dict]:
    """Found-designs curves and the per-method summary of evaluations to the first K designs.

    Parameters
    ----------
    runs : Mapping[str, pd.DataFrame]
        Label → evaluation history.
    methods : Mapping[str, str]
        Label → method.
    conditions : Sequence[SingleIndexCondition]
        The Section 3.2 conditions.
    ks : Sequence[int]
        K per condition.
    thresholds : Thresholds
        Table 1 (``setup.thresholds``).

    Returns
    -------
    curves : ``{"<condition> (K = k)": {label: found curve}}`` (for the figure).
    summary : ``{condition name: {method: moo_compare.summarise_runs(...)}}``.
    """
    curves, etk = {}, {}
    for c, k in zip(conditions, ks):
        curves[f"{c.name} (K = {k})"] = {label: moo_compare.found_curve(h, c, thresholds) for label, h in runs.items()}
        for label, h in runs.items():
            etk[(c.name, label)] = moo_compare.evaluations_to_k(h, c, k, thresholds)
    summary = {c.name: {m: moo_compare.summarise_runs({lab: etk[(c.name, lab)] for lab in of_method(methods, m)})
                        for m in METHODS} for c in conditions}
    return curves, summary


def hv_at(curve: pd.DataFrame, n: int) -> float:
    """Hypervolume [-] after the first ``n`` evaluations (0 before the first feasible design).

    Parameters
    ----------
    curve : pd.DataFrame
        A hypervolume curve (:func:`robusthunt.beyond.moo_compare.hypervolume_curve`).
    n : int
        Evaluations.

    Returns
    -------
    float
        The normalised hypervolume, dimensionless.
    """
    c = curve[curve["evaluation"] <= n]
    return float(c["hypervolume"].iloc[-1]) if len(c) else 0.0


def hypervolumes(hv: Mapping[str, pd.DataFrame], methods: Mapping[str, str], budget: int) -> dict[str, dict]:
    """Per method the hypervolumes of its runs after half the budget and after the budget.

    Parameters
    ----------
    hv : Mapping[str, pd.DataFrame]
        Label → hypervolume curve.
    methods : Mapping[str, str]
        Label → method.
    budget : int
        Evaluations per run.

    Returns
    -------
    dict[str, dict]
        ``{"after half the budget": {method: [hv, ...]}, "after the budget": {...}}``.
    """
    def at(n: int) -> dict[str, list[float]]:
        return {m: [hv_at(hv[lab], n) for lab in of_method(methods, m)] for m in METHODS}
    return {"after half the budget": at(budget // 2), "after the budget": at(budget)}


def feasible(runs: Mapping[str, pd.DataFrame], methods: Mapping[str, str], method: str) -> pd.DataFrame:
    """The feasible designs of every run of one method, concatenated.

    Parameters
    ----------
    runs : Mapping[str, pd.DataFrame]
        Label → evaluation history.
    methods : Mapping[str, str]
        Label → method.
    method : str
        ``"NSGA-II"`` or ``"DOE"``.

    Returns
    -------
    pd.DataFrame
        The feasible rows of its histories.
    """
    return pd.concat([runs[lab][runs[lab]["feasible"]] for lab in of_method(methods, method)], ignore_index=True)


def csx_min_share(history: pd.DataFrame, third: SingleIndexCondition, space: DesignSpace,
                  thresholds: Thresholds) -> tuple[float, int]:
    """Share of the distinct Third-Condition designs with c_sx in its Min interval (Section 3.5), and their number.

    Parameters
    ----------
    history : pd.DataFrame
        An evaluation history.
    third : SingleIndexCondition
        The Third Condition.
    space : DesignSpace
        Table 2.
    thresholds : Thresholds
        Table 1 (``setup.thresholds``).

    Returns
    -------
    share : float
        Share with csx in Min (NaN without designs).
    n : int
        Distinct Third-Condition designs.
    """
    cols = list(units.DESIGN_COLUMNS)
    sel = history[moo_compare.satisfies(history, third, thresholds)].drop_duplicates(subset=cols)
    if not len(sel):
        return float("nan"), 0
    return float(np.mean(space.bins(sel[cols].to_numpy())[:, cols.index("csx")] == 1)), len(sel)


def _pct(x: float) -> str:
    return latex.fmt(100 * x, 0) + r"\,\%" if np.isfinite(x) else "n/a"


def macros(*, sizes: Mapping[str, Any], gsa_seed: int, gsa_resamples: int, conf_level: float, sobol: pd.DataFrame,
           gsa_seconds: float, top: pd.DataFrame, statements: Sequence, checks: Mapping[int, tuple],
           cut: Sequence[float],
           full_n_par: int, thresholds, runs: Mapping[str, pd.DataFrame], methods: Mapping[str, str],
           conditions: Sequence[SingleIndexCondition], etk_summary: Mapping, hv: Mapping[str, dict],
           ga_front: pd.DataFrame, doe_front: pd.DataFrame, match: Mapping,
           third: Mapping[str, tuple]) -> dict[str, str]:
    """The numbers of Section 6 (beyond the paper) that the manuscript quotes, as LaTeX macro text.

    ``third`` maps ``"DOE"`` / ``"NSGA-II"`` to :func:`csx_min_share`; ``hv`` is :func:`hypervolumes`;
    ``checks`` maps a reduced sample size to (frame, summary) of the reduced-vs-full std(ζ_par) check.

    Parameters
    ----------
    sizes : Mapping[str, Any]
        The run sizes (:func:`run_sizes`).
    gsa_seed : int
        Seed of the Sobol' analysis.
    gsa_resamples : int
        Its bootstrap resamples.
    conf_level : float
        Its confidence level.
    sobol : pd.DataFrame
        Its indices (:func:`robusthunt.beyond.gsa.vehicle_sobol`).
    gsa_seconds : float
        Its wall time, s.
    top : pd.DataFrame
        Dominant parameters (:func:`robusthunt.beyond.gsa.dominant_parameters`).
    statements : Sequence
        Rule checks of the Sobol' and GA statements (:func:`robusthunt.paper.beyond.gsa_checks`,
        ``ga_checks``).
    checks : Mapping[int, tuple]
        Reduced sample size → (frame, summary) of :func:`robusthunt.beyond.gsa.compare_std_par_samples`.
    cut : Sequence[float]
        The two std(ζ_par) cut-offs of the check (Table 1 maximum, Second Condition).
    full_n_par : int
        The full std(ζ_par) sample size.
    thresholds : Thresholds
        Table 1 (the hypervolume reference point).
    runs : Mapping[str, pd.DataFrame]
        Label → evaluation history.
    methods : Mapping[str, str]
        Label → method.
    conditions : Sequence[SingleIndexCondition]
        The Section 3.2 conditions.
    etk_summary : Mapping
        Condition → method → evaluations-to-K summary (:func:`evaluations_to_k`).
    hv : Mapping[str, dict]
        The hypervolumes (:func:`hypervolumes`).
    ga_front : pd.DataFrame
        The GA's Pareto front.
    doe_front : pd.DataFrame
        The DOE's Pareto front.
    match : Mapping
        The matching-rules comparison (:func:`robusthunt.beyond.moo_compare.matching_rules_compare`, with ``n``).
    third : Mapping[str, tuple]
        ``"DOE"`` / ``"NSGA-II"`` → :func:`csx_min_share`.

    Returns
    -------
    dict[str, str]
        Macro name → LaTeX text.
    """
    fmt, key = latex.fmt, latex.macro_key
    n_nan = sobol.groupby("output")["n_nan"].first()
    budget = sizes["budget"]
    ranked = sobol[sobol["output"] == "std_lambda"].sort_values("ST", ascending=False)["parameter"].tolist()
    numbers = {
        "gsaN": fmt(sizes["gsa_n"]), "gsaNDesigns": fmt(int(sobol.attrs["n_designs"])),
        "gsaSeed": fmt(gsa_seed, thousands=False), "gsaStdParSamples": fmt(sizes["gsa_std_par_samples"]),
        "gsaConfLevel": fmt(int(round(100 * conf_level))) + r"\,\%", "gsaResamples": fmt(gsa_resamples),
        "gsaSeconds": fmt(gsa_seconds, 0),
        "gsaCsxRankStdLambda": fmt(ranked.index("csx") + 1),
        **{key("gsaNan", o): fmt(int(v)) for o, v in n_nan.items()},
        **{key("gsaTop", r["output"]): PARAMETER_TEX[r["parameter"]] for _, r in top.iterrows()},
        **{key("gsaSecond", r["output"]): PARAMETER_TEX[r["second"]] for _, r in top.iterrows()},
        **{key("gsaTopClear", r["output"]): fmt(bool(r["clear"])) for _, r in top.iterrows()},
        **{key("verdict", r.key): r.verdict for r in statements},
    }
    for _, r in sobol.iterrows():
        for col, src in (("SOne", "S1"), ("SOneConf", "S1_conf"), ("ST", "ST"), ("STConf", "ST_conf")):
            numbers[key("sobol", col, r["output"], r["parameter"])] = fmt(r[src], 3)
    for n_red, (_, s) in checks.items():
        tags = (["Gsa"] if n_red == sizes["gsa_std_par_samples"] else []) + \
               (["Moo"] if n_red == sizes["moo_std_par_samples"] else [])
        for tag in tags:
            numbers.update({
                key("check", tag, "Samples"): fmt(s["reduced"]),
                key("check", tag, "Spearman"): fmt(s["spearman"], 3),
                key("check", tag, "MaxAbsDiff"): fmt(s["max_abs_diff"], 4),
                key("check", tag, "RelRmse"): fmt(100 * s["rel_rmse"], 1) + r"\,\%",
                key("check", tag, "AgreeMax"): _pct(s[f"agreement_{cut[0]:g}"]),
                key("check", tag, "AgreeSecond"): _pct(s[f"agreement_{cut[1]:g}"]),
            })
    numbers.update({"checkNDesigns": fmt(sizes["check_n_designs"]), "checkFullSamples": fmt(full_n_par),
                    "checkCutMax": latex.fmt_bound(cut[0]), "checkCutSecond": latex.fmt_bound(cut[1])})
    numbers.update({
        "mooBudget": fmt(budget), "mooHalfBudget": fmt(budget // 2), "mooPopSize": fmt(sizes["pop_size"]),
        "mooNGen": fmt(sizes["n_gen"]), "mooStdParSamples": fmt(sizes["moo_std_par_samples"]),
        "mooNSeeds": fmt(len(sizes["moo_seeds"])), "doeNSeeds": fmt(len(sizes["doe_seeds"])),
        "mooSeeds": ", ".join(str(s) for s in sizes["moo_seeds"]),
        "doeSeeds": ", ".join(str(s) for s in sizes["doe_seeds"]),
        "mooHvRefZetaNorm": latex.fmt_bound(thresholds["zeta_norm"].max),
        "mooHvRefStdPar": latex.fmt_bound(thresholds["std_par"].max),
        "mooHvRefStdLambda": latex.fmt_bound(thresholds["std_lambda"].max),
        "mooGaFrontSize": fmt(len(ga_front)), "mooDoeFrontSize": fmt(len(doe_front)),
    })
    for c, k in zip(conditions, sizes["ks"]):
        numbers[key("mooK", condition_word(c))] = fmt(k)
        for m, tag in METHODS.items():
            s = etk_summary[c.name][m]
            numbers[key("evalsToK", condition_word(c), tag)] = etk_text(s["median"])
            numbers[key("reachedK", condition_word(c), tag)] = f"{s['n_reached']} of {s['n_runs']}"
            found = [int(moo_compare.found_curve(runs[lab], c, thresholds)["n_found"].iloc[-1])
                     for lab in of_method(methods, m)]
            numbers[key("found", condition_word(c), tag)] = fmt(int(np.median(found)))
    for m, tag in METHODS.items():
        labels = of_method(methods, m)
        final, half = hv["after the budget"][m], hv["after half the budget"][m]
        numbers[key("foundFeasible", tag)] = fmt(int(np.median(
            [moo_compare.found_curve(runs[lab], None, thresholds)["n_found"].iloc[-1] for lab in labels])))
        numbers[key("solves", tag)] = fmt(int(np.median([runs[lab]["n_solves"].sum() for lab in labels])))
        numbers[key("hv", tag)] = fmt(float(np.median(final)), 3)
        numbers[key("hvHalf", tag)] = fmt(float(np.median(half)), 3)
        numbers[key("hvPerThousand", tag)] = fmt(1000 * float(np.median(final)) / budget, 3)
    dist = match["distance"].set_index("parameter")
    corr = match["correlations"]
    sig = corr[corr["doe_significant"]]
    numbers.update({
        "matchTvMax": fmt(float(dist["tv_distance"].max()), 2),
        "matchTvMaxParam": PARAMETER_TEX[dist["tv_distance"].idxmax()],
        "matchTvMean": fmt(float(dist["tv_distance"].mean()), 2),
        "matchSameMode": fmt(int((dist["doe_mode"] == dist["ga_mode"]).sum())),
        "matchNSignificant": fmt(len(sig)), "matchSameSign": fmt(int(sig["same_sign"].sum())),
        "matchNPairs": fmt(len(corr)),
        "matchNDoe": fmt(int(match["n"].set_index("set").loc["doe", "n_designs"])),
        "matchNGa": fmt(int(match["n"].set_index("set").loc["ga", "n_designs"])),
        "thirdCsxMinDoe": _pct(third["DOE"][0]), "thirdCsxMinNsga": _pct(third["NSGA-II"][0]),
        "thirdNDoe": fmt(third["DOE"][1]), "thirdNNsga": fmt(third["NSGA-II"][1]),
    })
    return numbers


def evals_to_k_tex(numbers: Mapping[str, str], conditions: Sequence[SingleIndexCondition], ks: Sequence[int]) -> str:
    """The evaluations-to-K table (median over seeds, how many seeds reached K), from :func:`macros`.

    Parameters
    ----------
    numbers : Mapping[str, str]
        The macros (:func:`macros`).
    conditions : Sequence[SingleIndexCondition]
        The Section 3.2 conditions.
    ks : Sequence[int]
        K per condition.

    Returns
    -------
    str
        The LaTeX table.
    """
    key = latex.macro_key
    rows = [[c.name, latex.fmt(k), numbers[key("evalsToK", condition_word(c), "Nsga")],
             numbers[key("reachedK", condition_word(c), "Nsga")], numbers[key("evalsToK", condition_word(c), "Doe")],
             numbers[key("reachedK", condition_word(c), "Doe")]] for c, k in zip(conditions, ks)]
    return latex.latex_table(
        ["Condition", "K", "NSGA-II: median", "reached", "DOE: median", "reached"], rows, "lrrrrr",
        caption=f"Evaluations needed to find the first K distinct designs of each Section 3.2 condition "
                f"(median over seeds; a seed that did not reach K counts as infinite): NSGA-II (seeds "
                f"{numbers['mooSeeds']}) and random DOE (seeds {numbers['doeSeeds']}), budget "
                f"{numbers['mooBudget']} designs per run.", label="tab:beyond-evals-to-k", size=r"\footnotesize")


def nsga2_history(n_gen: int, pop_size: int, seed: int, evaluator) -> pd.DataFrame:
    """The evaluation history of one NSGA-II run (:func:`robusthunt.beyond.moo.run_nsga2`), for the run cache.

    Parameters
    ----------
    n_gen : int
        Generations.
    pop_size : int
        Population size.
    seed : int
        pymoo's seed.
    evaluator : Evaluator
        The batched kernels.

    Returns
    -------
    pd.DataFrame
        The run's history (:attr:`robusthunt.beyond.moo.MooResult.history`).
    """
    return moo.run_nsga2(n_gen, pop_size, seed, evaluator=evaluator).history
