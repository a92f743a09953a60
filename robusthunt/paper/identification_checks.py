"""The tables and macros of the identification's checks (notebook 00, Section 2.1): why the typical
sets pass Table 1 as they do.

* :func:`grid_passing` — the grid's least loss with at least k sets passing
  (:func:`robusthunt.identification.fit.passing_tradeoff`);
* :func:`screen` — the chosen values' std(ζ_par) screened and full
  (:func:`robusthunt.identification.checks.screen_against_full`);
* :func:`full_sample` — the chosen values refined again on the full sample
  (:func:`robusthunt.identification.checks.full_sample_refinement`);
* :func:`prediction_summary`, :func:`prediction_per_set` — the leave-one-set-out errors against the
  unfitted model and the naive predictor, per index and per set
  (:func:`robusthunt.identification.acceptance.prediction_report`), :func:`prediction_tex` in the manuscript;
* :func:`macros` — their numbers in the manuscript (``physGrid…``, ``physScreen…``, ``physFull…``).
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import pandas as pd

from .. import names
from ..identification import acceptance
from ..names import INDEX_NAMES
from . import latex


def failing_sets(sets: Sequence[str], ok: Sequence[bool]) -> str:
    """The sets whose ``ok`` is false, as LaTeX (``$s_1$, $s_5$``), or ``none``.

    Parameters
    ----------
    sets : sequence of str
        Set names (``s1`` … ``s6``).
    ok : sequence of bool
        One flag per set.

    Returns
    -------
    str
        LaTeX text.
    """
    return ", ".join(f"$s_{s[1:]}$" for s, good in zip(sets, ok) if not good) or "none"


def macros(phys: Mapping, phys_screen: Mapping, phys_full: Mapping) -> dict[str, str]:
    """The checks' numbers as LaTeX macro text.

    Parameters
    ----------
    phys : Mapping
        The physical model's identification result (with ``grid_passing``).
    phys_screen : Mapping
        :func:`robusthunt.identification.checks.screen_against_full` of ``phys``.
    phys_full : Mapping
        :func:`robusthunt.identification.checks.full_sample_refinement` of ``phys``.

    Returns
    -------
    dict of str to str
        :func:`passing_tradeoff_macros`, the screened and full passes (``physScreen…``,
        ``physFull…``; ``physScreenChanged``: the sets that pass with one sample and not the other) and the
        full-sample refinement (``physFullRefine…``, ``physFullStartLoss``).
    """
    return {
        **passing_tradeoff_macros(phys),
        "physScreenNPar": latex.fmt(phys_screen["screen_n_par"]),
        "physScreenPassing": latex.fmt(phys_screen["passing_screen"]),
        "physFullPassing": latex.fmt(phys_screen["passing_full"]),
        "physFullNPar": latex.fmt(phys_screen["full_n_par"]),
        "physFullRefinePassing": latex.fmt(phys_full["refined"]["passing"]),
        "physFullRefineLoss": latex.fmt(phys_full["refined"]["loss"], 2),
        "physFullStartLoss": latex.fmt(phys_full["start"]["loss"], 2),
        "physFullRefineEvaluations": latex.fmt(phys_full["evaluations"]),
        "physScreenChanged": failing_sets(phys["sets"], [a == b for a, b in
                                                      zip(phys_screen["passes_screen"], phys_screen["passes_full"])]),
    }


def passing_tradeoff_macros(result: Mapping) -> dict[str, str]:
    """Macros of an identification's ``grid_passing`` (:func:`robusthunt.identification.fit.passing_tradeoff`).

    Parameters
    ----------
    result : Mapping
        An identification result with ``grid_passing``.

    Returns
    -------
    dict of str to str
        ``physGridChoices`` (grid choices screened), ``physGridMaxPassing`` (the most sets passing
        Table 1 at any of them), ``physGridBestPassing`` (at the best one), ``physGridLeastLoss``
        (the least grid loss) and, for every k above the best's count that some choice reaches,
        ``physGridLeastLoss<k>`` and ``physGridChoicesPassing<k>`` (choices with at least k sets
        passing).
    """
    g = result["grid_passing"]
    out = {"physGridChoices": latex.fmt(g["n_choices"]), "physGridMaxPassing": latex.fmt(g["max_passing"]),
           "physGridBestPassing": latex.fmt(g["best_grid_passing"]),
           "physGridLeastLoss": latex.fmt(g["by_passing"]["0"]["least_loss"], 1)}
    for k, row in g["by_passing"].items():
        if int(k) > g["best_grid_passing"] and row["least_loss"] is not None:
            out[latex.macro_key("physGridLeastLoss", int(k))] = latex.fmt(row["least_loss"], 1)
            out[latex.macro_key("physGridChoicesPassing", int(k))] = latex.fmt(row["n_choices"])
    return out


def screen(phys_screen: Mapping, result: Mapping, std_par_max: float) -> pd.DataFrame:
    """The chosen model's std(ζ_par) per set, screened and full, beside the Table 1 bound.

    Parameters
    ----------
    phys_screen : Mapping
        :func:`robusthunt.identification.checks.screen_against_full`.
    result : Mapping
        The identification result (its ``sets``).
    std_par_max : float
        Table 1's bound on std(ζ_par) [-].

    Returns
    -------
    pd.DataFrame
        One row per set and a last row ``sets passing Table 1``; columns the screened and
        the full std(ζ_par) [-].
    """
    cols = [f"std(ζ_par), {phys_screen['screen_n_par']} perturbations (fit)",
            f"std(ζ_par), {phys_screen['full_n_par']} perturbations (reported)"]
    df = pd.DataFrame({cols[0]: phys_screen["std_par_screen"], cols[1]: phys_screen["std_par_full"]},
                      index=list(result["sets"]))
    df["passes the bound (screened / full)"] = [f"{a <= std_par_max} / {b <= std_par_max}"
                                                for a, b in zip(df[cols[0]], df[cols[1]])]
    df.loc["sets passing Table 1"] = [phys_screen["passing_screen"], phys_screen["passing_full"], ""]
    return df


def full_sample(phys_full: Mapping) -> pd.DataFrame:
    """The chosen values and their refinement on the full std(ζ_par) sample, side by side.

    Parameters
    ----------
    phys_full : Mapping
        :func:`robusthunt.identification.checks.full_sample_refinement`.

    Returns
    -------
    pd.DataFrame
        Rows ``start`` (the identification's values) and ``refined``: the continuous values (SI),
        the fit loss and the sets passing Table 1, all with every perturbation.
    """
    rows = {name: {**phys_full[name]["values"], "fit loss": phys_full[name]["loss"],
                   "sets passing Table 1": phys_full[name]["passing"]} for name in ("start", "refined")}
    return pd.DataFrame(rows).T


def grid_passing(result: Mapping) -> pd.DataFrame:
    """The grid's least loss with at least k sets passing Table 1 (``grid_passing`` of a result).

    Parameters
    ----------
    result : Mapping
        An identification result with ``grid_passing``.

    Returns
    -------
    pd.DataFrame
        One row per k: the grid choices reaching it and their least loss (NaN where none).
    """
    by = result["grid_passing"]["by_passing"]
    return pd.DataFrame({"grid choices": [by[k]["n_choices"] for k in by],
                         "least grid loss": [by[k]["least_loss"] if by[k]["least_loss"] is not None else math.nan
                                             for k in by]},
                        index=pd.Index([int(k) for k in by], name="at least k sets passing Table 1"))


def prediction_summary(result: Mapping) -> pd.DataFrame:
    """Per index: the four MAE, the sets beating the unfitted model and the verdict (Section 2 report).

    Built by :func:`robusthunt.identification.acceptance.prediction_report` with the criteria of
    data/evidence.toml.

    Parameters
    ----------
    result : Mapping
        An identification result.

    Returns
    -------
    pandas.DataFrame
        Index: the four indices; MAE [-] in sample, left out, unfitted and naive, "sets beating
        the unfitted model" ("k of n") and the verdict.
    """
    rep = acceptance.prediction_report(result)
    return pd.DataFrame({name: {"MAE in sample": r["in_sample"], "MAE left out": r["left_out"],
                                "MAE unfitted": r["unfitted"], "MAE naive": r["naive"],
                                "sets beating the unfitted model": f"{r['n_beating_unfitted']} of {r['n_sets']}",
                                "verdict": r["verdict"]} for name, r in rep.items()}).T


def prediction_per_set(result: Mapping) -> pd.DataFrame:
    """Each set's left-out, unfitted and naive error per index (Section 2 report).

    Parameters
    ----------
    result : Mapping
        An identification result.

    Returns
    -------
    pandas.DataFrame
        A row per index and prediction (left out, unfitted, naive), a column per set: the
        absolute errors [-].
    """
    rep = acceptance.prediction_report(result)
    label = {"left_out": "left out", "unfitted": "unfitted", "naive": "naive"}
    first = next(iter(rep.values()))
    return pd.DataFrame({f"{name} {label[what]}": [row[what] for row in r["sets"]] for name, r in rep.items()
                         for what in label}, index=[row["set"] for row in first["sets"]]).T


def prediction_tex(result: Mapping) -> str:
    """:func:`prediction_summary` as the manuscript's table ``tab:ident-prediction`` (LaTeX).

    Parameters
    ----------
    result : Mapping
        An identification result.

    Returns
    -------
    str
        The LaTeX table.
    """
    from .. import names
    rep = acceptance.prediction_report(result)
    rows = [[names.INDEX_TEX[n], *[latex.fmt(r[k], 4) for k in ("in_sample", "left_out", "unfitted", "naive")],
             f"{r['n_beating_unfitted']} of {r['n_sets']}", r["verdict"]] for n, r in rep.items()]
    return latex.latex_table(
        ["Index", "in sample", "left out", "unfitted", "naive", "sets beating unfitted", "verdict"], rows, "lrrrrrl",
        caption="Leave one set out against the unfitted model and the naive predictor (each set predicted by the "
                "mean of the other sets' published values): Table 3 mean absolute errors, the sets whose left-out "
                "error beats the unfitted model's, and the verdict (predictive only when all of these hold: left "
                "out within the cross-validation bound of in sample, no worse than unfitted, below naive, and "
                "enough sets).", label="tab:ident-prediction", size=r"\footnotesize")


def acceptance_text(result: Mapping, accepted: Mapping) -> str:
    """Which acceptance criteria (``[acceptance]`` of ``data/evidence.toml``) an identification misses, in words.

    Parameters
    ----------
    result : Mapping
        The identification result (``mae``, ``verdicts``, ``acceptance``).
    accepted : Mapping
        The ``[acceptance]`` table: ``table3_mae_max``, ``min_sets_passing_table1``.

    Returns
    -------
    str
        LaTeX: "all are met" or "missed: ..." with the numbers.
    """
    missed = []
    for n in INDEX_NAMES:
        if result["mae"][n] > accepted["table3_mae_max"][n]:
            missed.append(f"the Table~3 MAE of {names.INDEX_TEX[n]} ({latex.fmt(result['mae'][n], 4)} "
                          f"$>$ {latex.fmt(accepted['table3_mae_max'][n], 3)})")
    passing = sum(result["verdicts"]["passes_table1"])
    if passing < accepted["min_sets_passing_table1"]:
        missed.append(f"the sets passing Table~1 ({passing} $<$ {accepted['min_sets_passing_table1']})")
    for n in INDEX_NAMES:
        v = result["acceptance"][n]
        if not v["predictive"]:
            missed.append(f"{names.INDEX_TEX[n]} predicted no better than unfitted (left out "
                          f"{latex.fmt(v['left_out'], 4)}, unfitted {latex.fmt(v['unfitted'], 4)})"
                          if not v.get("beats_unfitted", True) else
                          f"{names.INDEX_TEX[n]} left out {latex.fmt(v['ratio'], 2)} times in sample")
    return "all are met" if not missed else "missed: " + "; ".join(missed)


def held(result: Mapping) -> pd.DataFrame:
    """The held values' one-at-a-time profiles (fit loss), one column per value.

    Parameters
    ----------
    result : Mapping
        An identification result.

    Returns
    -------
    pd.DataFrame
        Index: the values tried; one column per held value.
    """
    return pd.DataFrame({k: pd.Series(v["loss"], index=[f"{x:.3f}" for x in v["values"]])
                         for k, v in result["held"].items()})


def held_verdicts(result: Mapping) -> pd.DataFrame:
    """Per held value: kept, best over its range, the loss gained by fitting it, and the verdict.

    Parameters
    ----------
    result : Mapping
        An identification result.

    Returns
    -------
    pd.DataFrame
        Columns kept, best, gain, threshold, spread, justified.
    """
    v = acceptance.held_verdicts(result["held"], result["profiles"]["delta"])
    frame = pd.DataFrame(v).T
    frame["threshold"] = result["profiles"]["delta"]
    return frame[["kept", "best", "gain", "threshold", "spread", "justified"]]


def folds(result: Mapping) -> pd.DataFrame:
    """The choice of each leave-one-set-out fold.

    Parameters
    ----------
    result : Mapping
        An identification result.

    Returns
    -------
    pd.DataFrame
        One row per fold: the set left out and the choice.
    """
    return pd.DataFrame([{"left out": f["left_out"], **{k: f["choice"][k] for k in result["chosen"]}}
                         for f in result["folds"]])


def population(reports: Mapping[str, Mapping]) -> pd.DataFrame:
    """The population check of each model's hunting rule (:mod:`robusthunt.search.population`), side by side.

    Parameters
    ----------
    reports : Mapping[str, Mapping]
        Model name → population report.

    Returns
    -------
    pd.DataFrame
        One column per model.
    """
    return pd.DataFrame({m: {"evaluations": r["n_evaluations"], "frame modes reported as hunting": r["frame_picks"],
                             "largest frame share of a reported mode": round(r["max_frame_share"], 3),
                             f"picks changed by the worst {100 * r['criteria']['move']:g} % move [%]":
                                 round(100 * r["max_changed"], 3),
                             "designs with a changed pick, worst move [%]":
                                 round(100 * max(r["changed_designs"].values()), 2),
                             "passes": r["passes"]} for m, r in reports.items()})
