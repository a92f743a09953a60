"""The identification's tables, frames and macros (notebook 00, Section 2.1 of the manuscript).

Everything notebook 00 shows or writes about an identification result
(:func:`robusthunt.identification.identify.identify`) is built here, so the notebook holds only its
parameters, calls, displays and prose:

* :func:`candidates` — the discrete candidates with their fit loss and hold-out screening;
* :func:`chosen` — the identified values, their handbook values, profile intervals and the
  alternatives the fit evidence cannot tell apart;
* :func:`table3` — Table 3 published / handbook / identified / left out, with the MAE;
* :func:`macros` — the numbers the manuscript quotes (``numbers-00.json``).

Each table function returns ``(frame, latex)``: the frame to display, the booktabs table to
write (:func:`robusthunt.paper.latex.write_tex`).
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from .. import names, paths
from ..identification import acceptance, identify
from ..names import INDEX_NAMES
from . import held_text, identification_checks, latex
from .identification_checks import acceptance_text, failing_sets, folds, held, held_verdicts, population  # noqa: F401 (part of this module)

#: the hold-out screening rows: passed Table 1, then the three single-index conditions
HOLD_ROWS = ("passed Table 1", "First Condition", "Second Condition", "Third Condition")


def candidates(result: Mapping, paper_counts: Sequence[int]) -> tuple[pd.DataFrame, str]:
    """The discrete candidates: least fit loss with each value fixed, and the hold-out screening.

    Parameters
    ----------
    result : Mapping
        An identification result (``candidates_table``). Where its rows carry a hold-out
        screening (the first identification, ``data/generated/identified/identification.json``), it is shown;
        an identification without one (the physical model's) shows the fit loss only.
    paper_counts : sequence of int
        The paper's three single-index condition counts (``robusthunt/data/paper/counts.csv``).

    Returns
    -------
    frame : pandas.DataFrame
        One row per discrete candidate value: its fit loss [-] and, if screened, the designs
        per 50,000 passing Table 1 and each condition.
    tex : str
        The booktabs table ``tab:ident-candidates``.
    """
    screened = all("holdout" in r for r in result["candidates_table"])
    rows = []
    for r in result["candidates_table"]:
        row = {"candidate": r["field"], "value": r["value"], "prior": r["prior"], "chosen": r["chosen"],
               "fit loss": r["grid_loss"]}
        if screened:
            h = r["holdout"]
            row.update({"passed /50k": h["passed_per_50000"],
                        **{f"cond {k + 1} /50k (paper {paper_counts[k]})": h["counts_per_50000"][k] for k in range(3)}})
        rows.append(row)
    frame = pd.DataFrame(rows)
    head = [latex.tex_escape(r["candidate"]) + (" (prior)" if r["prior"] else "") for r in rows]
    value = [latex.tex_escape(str(r["value"])) + (r" $\checkmark$" if r["chosen"] else "") for r in rows]
    key = "Prior = the handbook reading; $\\checkmark$ = identified."
    if screened:
        tex = latex.latex_table(
            ["Candidate", "Value", "Fit loss", "Passed", "1st", "2nd", "3rd"],
            [[h, v, latex.fmt(r["fit loss"], 1), latex.fmt(r["passed /50k"], 0),
              *[latex.fmt(r[c], 0) for c in frame.columns[-3:]]] for h, v, r in zip(head, value, rows)],
            "llrrrrr",
            caption="Discrete candidates: least fit loss with each value fixed, and the hold-out screening of the "
                    "best model with it (designs passing Table 1 and each single-index condition per 50,000, from a "
                    "1,000-design search; never used to choose). " + key,
            label="tab:ident-candidates")
    else:
        tex = latex.latex_table(
            ["Candidate", "Value", "Fit loss"],
            [[h, v, latex.fmt(r["fit loss"], 1)] for h, v, r in zip(head, value, rows)], "llr",
            caption="Discrete candidates: least fit loss with each value fixed (everything else free). " + key,
            label="tab:ident-candidates")
    return frame, tex


def chosen(result: Mapping) -> tuple[pd.DataFrame, str]:
    """The identified values beside the handbook values, with profile intervals and look-alikes.

    Parameters
    ----------
    result : Mapping
        An identification result.

    Returns
    -------
    frame : pd.DataFrame
        One row per identified value.
    latex : str
        The booktabs table.
    """
    frame = pd.DataFrame([{"candidate": k, "identified": v, "prior": result["prior"][k]}
                          for k, v in result["chosen"].items()], dtype=object)
    cont = result["profiles"]["continuous"]
    frame["interval"] = [cont[k]["interval"] if k in cont else "" for k in frame["candidate"]]
    frame["at bound"] = [cont[k]["at_bound"] if k in cont else "" for k in frame["candidate"]]
    disc = result["profiles"]["discrete"]
    frame["cannot tell apart from"] = [", ".join(disc[k]["cannot_tell_apart"]) if k in disc else ""
                                       for k in frame["candidate"]]
    tex = latex.latex_table(
        ["Candidate", "Identified", "Handbook", "Interval", "Not told apart"],
        [[latex.tex_escape(r["candidate"]),
          (latex.fmt(r["identified"], 3) if isinstance(r["identified"], float)
           else latex.tex_escape(str(r["identified"]))),
          latex.tex_escape(str(r["prior"])),
          (f"{latex.fmt(r['interval'][0], 3)}--{latex.fmt(r['interval'][1], 3)}"
           + (" (at bound)" if r["at bound"] else "")) if r["interval"] != "" else "",
          latex.tex_escape(r["cannot tell apart from"])] for _, r in frame.iterrows()],
        "lrrll",
        caption="The identified values, the handbook values they replace, the profile interval of each continuous "
                "value and the discrete alternatives the fit evidence cannot tell apart.",
        label="tab:ident-chosen")
    return frame, tex


def table3(result: Mapping, accepted_mae: Mapping[str, float],
           prior_label: str = "handbook model") -> tuple[pd.DataFrame, str]:
    """Table 3 published / unfitted / identified / left out; the frame is the MAE per index.

    Parameters
    ----------
    result : Mapping
        An identification result.
    accepted_mae : Mapping
        Index → the accepted Table 3 MAE [-] (``[acceptance]`` of ``data/evidence.toml``).
    prior_label : str
        What the unfitted model is called in the caption.

    Returns
    -------
    mae : pandas.DataFrame
        Per index: MAE [-] of the unfitted, identified and left-out predictions, their ratio
        and the accepted MAE.
    tex : str
        The booktabs table ``tab:ident-table3``.
    """
    sets = result["sets"]
    pub = np.array(result["published"])
    cols = {"handbook": np.array(result["prior_predicted"]), "identified": np.array(result["predicted"]),
            "left out": np.array(result["cv_predicted"])}
    mae = pd.DataFrame({"handbook": result["prior_mae"], "identified": result["mae"], "left out": result["cv_mae"],
                        "ratio left out / in sample": result["cv_ratio"],
                        "accepted MAE": accepted_mae}).loc[list(INDEX_NAMES)]
    # one row per set and model (the four values of one index side by side would be wider than the page)
    labels = {"published": "published", "handbook": prior_label.replace(" model", ""), "identified": "identified",
              "left out": "left out"}
    rows, mids = [], []
    for i, s in enumerate(sets):
        for k, (name, c) in enumerate({"published": pub, **cols}.items()):
            rows.append([f"$s_{s[1:]}$" if k == 0 else "", labels[name],
                         *[latex.fmt(c[i, j], 3) for j in range(len(INDEX_NAMES))]])
        mids.append(len(rows) - 1)
    for k, name in enumerate(cols):
        rows.append(["MAE" if k == 0 else "", labels[name], *[latex.fmt(mae.loc[n, name], 3) for n in INDEX_NAMES]])
    tex = latex.latex_table(
        ["Set", "Values", *[names.INDEX_TEX[n] for n in INDEX_NAMES]], rows, "ll" + "r" * len(INDEX_NAMES),
        caption=f"Index values of the typical sets (Table 3): published, {prior_label}, identified model and left "
                "out (predicted by the model identified on the other five sets); last rows: mean absolute error.",
        label="tab:ident-table3", size=r"\footnotesize", midrules_after=mids)
    return mae, tex


def holdout(result: Mapping, paper_counts: Sequence[int]) -> pd.DataFrame:
    """The hold-out screening of the handbook and the identified model beside the paper's counts.

    Parameters
    ----------
    result : Mapping
        An identification result with its hold-out screening.
    paper_counts : Sequence[int]
        The paper's three condition counts.

    Returns
    -------
    pd.DataFrame
        Passing designs and condition counts per 50,000 designs: handbook, identified, paper.
    """
    return pd.DataFrame({"handbook": [result["holdout_prior"]["passed_per_50000"],
                                      *result["holdout_prior"]["counts_per_50000"]],
                         "identified": [result["holdout_chosen"]["passed_per_50000"],
                                        *result["holdout_chosen"]["counts_per_50000"]],
                         "paper": [np.nan, *paper_counts]}, index=list(HOLD_ROWS))


def model_macros(prefix: str, result: Mapping, evidence: pd.DataFrame) -> dict[str, str]:
    """The numbers the manuscript quotes about one identification, as LaTeX macro text.

    The same family for every identified model, so the text can name the default model's
    numbers and set another's beside them (Section 2.1, Appendix ``app:models``).

    Parameters
    ----------
    prefix : str
        Macro prefix: ``ident`` (the first identification, ``data/generated/identified/identification.json``) or
        ``phys`` (the physical model, ``data/generated/physical/identification.json``).
    result : Mapping
        The identification result (:func:`robusthunt.identification.identify.identify`).
    evidence : pandas.DataFrame
        The evidence catalogue (:func:`robusthunt.identification.identify.load_evidence`): the fit
        tolerance of each Table 3 value.

    Returns
    -------
    dict of str to str
        Macro name (without backslash) → text: sizes of the search, the chosen continuous
        values [m, -, kg m²], sets passing Table 1 and their own condition, Table 3 MAE [-] in
        sample, left out and unfitted per index, the cross-validation ratio and verdict.
    """
    sets = result["sets"]
    pub = np.array(result["published"])
    tol = np.array(identify.fit_targets(evidence).tol)
    # predictive: the four checks of the per-set report (acceptance.prediction_report: left out within
    # cv_ratio_max of in sample, no worse than the unfitted model, below the naive predictor, and
    # beating the unfitted model in enough sets), the same verdict as the abstract's claims
    report = acceptance.prediction_report(result)
    cv_not = [n for n in INDEX_NAMES if report[n]["verdict"] != "predictive"]
    chosen, prior = result["chosen"], result["prior"]
    out = {
        "Key": result["key"],
        "Combinations": latex.fmt(result["n_combinations"]),
        "GridPoints": latex.fmt(result["n_grid_points"]),
        "Seconds": latex.fmt(result["seconds"], 0),
        "FitFacts": latex.fmt(result["n_fit_facts"]),
        "FittedValues": latex.fmt(result["n_fitted_values"]),
        "NotPredictive": ", ".join(names.INDEX_TEX[n] for n in cv_not) if cv_not else "none",
        "NNotPredictive": latex.fmt(len(cv_not)),
        "CvVerdict": ("the fit is shown predictive for every index, and every identified value is adopted"
                      if not cv_not else
                      "the fit is not shown predictive for " + ", ".join(names.INDEX_TEX[n] for n in cv_not)),
        "BYd": latex.fmt(chosen["b_yd"], 3),
        "BYdPrior": latex.fmt(prior["b_yd"], 2),
        "Creep": latex.fmt(chosen["creep_factor"], 3),
        "Restarts": latex.fmt(len(result.get("refine_starts", [None]))),
        # the first identification's cache predates the convergence record
        "Converged": {True: "converged", False: "did not converge", None: "not recorded"}[
            result.get("refine_converged")],
        "RefineEvaluations": latex.fmt(result["refine_evaluations"]),
        "SetsPassing": latex.fmt(sum(result["verdicts"]["passes_table1"])),
        "SetsPassingPrior": latex.fmt(sum(result["prior_verdicts"]["passes_table1"])),
        "SetsCondition": latex.fmt(sum(result["verdicts"]["meets_condition"])),
        "SetsFailing": failing_sets(sets, result["verdicts"]["passes_table1"]),
        "SetsConditionFailing": failing_sets(sets, result["verdicts"]["meets_condition"]),
        "WithinFitTol": latex.fmt(int(np.sum(np.abs(np.array(result["predicted"]) - pub) <= tol + 1e-12))),
        "NFitValues": latex.fmt(int(np.isfinite(pub).sum())),
        "FitTol": latex.fmt(float(np.max(tol)), 3),
        **{latex.macro_key("Mae", n): latex.fmt(result["mae"][n], 3) for n in INDEX_NAMES},
        **{latex.macro_key("CvMae", n): latex.fmt(result["cv_mae"][n], 3) for n in INDEX_NAMES},
        **{latex.macro_key("PriorMae", n): latex.fmt(result["prior_mae"][n], 3) for n in INDEX_NAMES},
        **{latex.macro_key("CvRatio", n): latex.fmt(result["cv_ratio"][n], 2) for n in INDEX_NAMES},
    }
    cont = result.get("profiles", {}).get("continuous", {})
    undeclared = [f for f, r in cont.items() if r.get("at_undeclared_bound", False) is True]
    declared = [f for f, r in cont.items() if r.get("at_bound") and not r.get("at_undeclared_bound", True)]
    def word(f: str) -> str:
        return names.IDENTIFIED_TEX.get(f, f.replace("_", r"\_"))

    out["UndeclaredBounds"] = ", ".join(word(f) for f in undeclared) if undeclared else "none"
    out["DeclaredBounds"] = ", ".join(word(f) for f in declared) if declared else "none"
    out["BoundsVerdict"] = ("no adopted value lies at an undeclared end of its range" if not undeclared else
                            "adopted at an undeclared end of its range: " + out["UndeclaredBounds"])
    if "carbody_inertias_exchanged" in chosen:
        out["Inertias"] = "exchanged" if chosen["carbody_inertias_exchanged"] else "as printed"
    if "carbody_yaw_inertia" in chosen:
        out["YawInertia"] = latex.fmt(chosen["carbody_yaw_inertia"] / 1e6, 2)
        out["YawInertiaPrior"] = latex.fmt(prior["carbody_yaw_inertia"] / 1e6, 2)
    if "carbody_roll_inertia" in chosen:
        out["RollInertia"] = latex.fmt(chosen["carbody_roll_inertia"] / 1e5, 2)
        out["RollInertiaPrior"] = latex.fmt(prior["carbody_roll_inertia"] / 1e5, 2)
    if "min_wheelset_share" in chosen:
        out["Share"] = latex.fmt(chosen["min_wheelset_share"], 2)
        out["SharePrior"] = latex.fmt(prior["min_wheelset_share"], 2)
    if "std_lambda.n_conicities" in chosen:
        out["NConicities"] = latex.fmt(chosen["std_lambda.n_conicities"])
    return {prefix + k: v for k, v in out.items()}


def misses_sentence(misses: pd.DataFrame) -> str:
    """The clause on the typical sets' misses of a bound (empty when there are none).

    Parameters
    ----------
    misses : pandas.DataFrame
        :func:`misses`: one row per miss, with ``beyond`` (how far beyond the bound, -) and
        ``within_mae`` (closer than the model's Table 3 MAE of that index).

    Returns
    -------
    str
        LaTeX text starting with ``"; "``, or ``""``.

    Examples
    --------
    >>> misses_sentence(pd.DataFrame({"beyond": [0.0133], "within_mae": [False]}))
    "; its one miss lies 0.0133 beyond its bound, more than the model's error for that index"
    """
    n = len(misses)
    if n == 0:
        return ""
    if n == 1:
        within = bool(misses["within_mae"].iloc[0])
        return (f"; its one miss lies {latex.fmt(float(misses['beyond'].iloc[0]), 4)} beyond its bound, "
                f"{'less' if within else 'more'} than the model's error for that index")
    return (f"; each of the {latex.fmt(n)} misses lies at most {latex.fmt(float(misses['beyond'].max()), 4)} "
            f"beyond its bound, less than the model's error for that index in "
            f"{latex.fmt(int(misses['within_mae'].sum()))} of {latex.fmt(n)} cases")


def macros(result: Mapping, phys: Mapping, pop: Mapping[str, Mapping], candidates_settings: Mapping,
           evidence: pd.DataFrame, accepted: Mapping, hold: pd.DataFrame, phys_misses: pd.DataFrame,
           phys_screen: Mapping, phys_full: Mapping, phys_held: Mapping) -> dict[str, str]:
    """The numbers of Section 2.1 that the manuscript quotes, as LaTeX macro text.

    Parameters
    ----------
    result : Mapping
        The identification result of the identified model (``data/generated/identified/identification.json``).
    phys : Mapping
        The identification result of the physical model (``data/generated/physical/identification.json``).
    pop : Mapping
        Model name → its population report (:func:`robusthunt.search.population.model_report`).
    candidates_settings : Mapping
        The ``[settings]`` of the candidates file.
    evidence : pandas.DataFrame
        The evidence catalogue (:func:`robusthunt.identification.identify.load_evidence`).
    accepted : Mapping
        The ``[acceptance]`` table (:func:`robusthunt.identification.identify.acceptance`).
    hold : pandas.DataFrame
        :func:`holdout` of ``result``.
    phys_misses : pandas.DataFrame
        :func:`misses` of ``phys``: where its typical sets miss Table 1 or their condition.
    phys_screen : Mapping
        :func:`robusthunt.identification.checks.screen_against_full` of ``phys``.
    phys_full : Mapping
        :func:`robusthunt.identification.checks.full_sample_refinement` of ``phys``.
    phys_held : Mapping
        :func:`robusthunt.identification.held_refit.held_refit` of ``phys``.

    Returns
    -------
    dict of str to str
        :func:`model_macros` of both identifications (``ident…``, ``phys…``), the population
        check of the three rules (``physFramePicks…``), the physical model's misses
        (``physMisses…``: how many, how many within its Table 3 MAE, the largest distance
        beyond a bound [-]), the acceptance bounds, the hold-out screening, files (``…File``), what passing more
        sets costs on the physical model's candidate grid and its checks against the full std(ζ_par)
        sample (:func:`robusthunt.paper.identification_checks.macros`), the held heights and the values at
        an end of their range (:func:`robusthunt.paper.held_text.macros`).
    """
    return {
        **identification_checks.macros(phys, phys_screen, phys_full),
        **held_text.macros(phys, phys_held),
        "physMissesN": latex.fmt(len(phys_misses)),
        "physMissesWithinMae": latex.fmt(int(phys_misses["within_mae"].sum())),
        "physMissMax": latex.fmt(float(phys_misses["beyond"].max()) if len(phys_misses) else 0.0, 4),
        "physMissesSentence": misses_sentence(phys_misses),
        **model_macros("ident", result, evidence),
        **model_macros("phys", phys, evidence),
        "identScreenNPar": latex.fmt(candidates_settings["screen_n_par"]),
        "identHoldoutNSets": latex.fmt(candidates_settings["holdout_n_sets"]),
        "identCvRatioMax": latex.fmt(accepted["cv_ratio_max"], 1),
        **{latex.macro_key("physFramePicks", m) if m != "physical" else "physFramePicks":
           latex.fmt(pop[m]["frame_picks"]) for m in pop},
        **{latex.macro_key("physEvaluations", m) if m != "physical" else "physEvaluations":
           latex.fmt(pop[m]["n_evaluations"]) for m in pop},
        "physNDesigns": latex.fmt(pop["physical"]["n_designs"]),
        "physMaxChanged": latex.fmt(100 * pop["physical"]["max_changed"], 3),
        "physMaxChangedDesigns": latex.fmt(100 * max(pop["physical"]["changed_designs"].values()), 1),
        "physMaxFrameShare": latex.fmt(pop["physical"]["max_frame_share"], 2),
        "physFrameModeShare": latex.fmt(pop["physical"]["criteria"]["frame_mode_share"], 1),
        "physThresholdMove": latex.fmt(100 * pop["physical"]["criteria"]["move"], 0),
        **{k: latex.path_tex(p) for k, p in (("physRuleFile", paths.PHYSICAL / "hunting_rule.toml"),
           ("physCandidatesFile", paths.PHYSICAL / "model_candidates.toml"), ("evidenceFile", paths.EVIDENCE))},
        **{latex.macro_key("identAccMae", n): latex.fmt(accepted["table3_mae_max"][n], 3) for n in INDEX_NAMES},
        "physAcceptanceMet": acceptance_text(phys, accepted),
        "identAccSets": latex.fmt(int(accepted["min_sets_passing_table1"])),
        **{latex.macro_key("identHoldPrior", k): latex.fmt(v, 0) for k, v in
           zip(("passed", "one", "two", "three"), hold["handbook"])},
        **{latex.macro_key("identHold", k): latex.fmt(v, 0) for k, v in
           zip(("passed", "one", "two", "three"), hold["identified"])},
    }


def set_verdicts(result: Mapping) -> pd.DataFrame:
    """Per set: passes Table 1 and meets its own condition, handbook and identified.

    Parameters
    ----------
    result : Mapping
        An identification result.

    Returns
    -------
    pd.DataFrame
        One row per set.
    """
    return pd.DataFrame({"passes Table 1 (handbook)": result["prior_verdicts"]["passes_table1"],
                         "passes Table 1 (identified)": result["verdicts"]["passes_table1"],
                         "meets own condition (handbook)": result["prior_verdicts"]["meets_condition"],
                         "meets own condition (identified)": result["verdicts"]["meets_condition"]},
                        index=result["sets"])


def predictive(result: Mapping) -> pd.DataFrame:
    """The per-index predictive verdict of an identification, as a table.

    Built by :func:`robusthunt.identification.acceptance.per_index_verdicts`.

    Parameters
    ----------
    result : Mapping
        An identification result; its ``acceptance`` where recorded, else the verdicts are
        computed from its in-sample, left-out and unfitted MAE.

    Returns
    -------
    pandas.DataFrame
        Per index: the three MAE [-], their ratio and the verdict.
    """
    verdicts = result.get("acceptance") or acceptance.per_index_verdicts(result["mae"], result["cv_mae"],
                                                                         result["prior_mae"])
    return (pd.DataFrame(verdicts).T[["in_sample", "left_out", "unfitted", "ratio", "predictive"]]
            .rename(columns={"in_sample": "MAE in sample", "left_out": "MAE left out",
                             "unfitted": "MAE unfitted", "ratio": "left out / in sample"}))


def three_models(result: Mapping, phys: Mapping, accepted_mae: Mapping[str, float]) -> pd.DataFrame:
    """Table 3 MAE of the handbook, identified and physical models, in sample and left out.

    Parameters
    ----------
    result : Mapping
        The identified model's result.
    phys : Mapping
        The physical model's result.
    accepted_mae : Mapping[str, float]
        Index → the accepted Table 3 MAE.

    Returns
    -------
    pd.DataFrame
        One row per index.
    """
    return pd.DataFrame({"handbook": result["prior_mae"], "identified": result["mae"],
                         "identified, left out": result["cv_mae"], "physical": phys["mae"],
                         "physical, left out": phys["cv_mae"], "accepted MAE": accepted_mae}).loc[list(INDEX_NAMES)]


def misses(result: Mapping, evidence: pd.DataFrame, thresholds, conditions, n_par: int) -> pd.DataFrame:
    """Where the typical sets miss Table 1 or their own condition (:func:`robusthunt.identification.acceptance.misses`).

    Parameters
    ----------
    result : Mapping
        An identification result.
    evidence : pd.DataFrame
        The evidence catalogue.
    thresholds : Thresholds
        Table 1.
    conditions : sequence of SingleIndexCondition
        The Section 3.2 conditions.
    n_par : int
        Perturbations of std(ζ_par).

    Returns
    -------
    pd.DataFrame
        One row per miss (:func:`robusthunt.identification.acceptance.misses`).
    """
    rows = acceptance.misses(result["predicted"], result["sets"], thresholds, conditions,
                             list(identify.fit_targets(evidence).condition), result["mae"], n_par)
    cols = ["set", "check", "index", "value", "bound", "beyond", "mae", "within_mae", "sampling_se"]
    return pd.DataFrame(rows, columns=cols)
