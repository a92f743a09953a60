# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 0 · Identifying what the paper leaves out (Section 2.1, Appendix Table 1)
#
# The paper prints the vehicle (Appendix Table 1) but not everything a 25-DOF model needs:
# heights, the yaw-damper lever arm, damper counts, the direction of the rotating arm, how
# the hunting mode is picked, how the two robustness indices are sampled.  Until now these
# came from handbooks (the *handbook model*, `data/handbook/`).  Here they are
# **identified** from the paper's own evidence, in the open:
#
# 1. the candidates and their physical ranges were written down first
#    (`data/model_candidates.toml`);
# 2. every published fact is catalogued with its role (`data/evidence.toml`): the 24 Table 3
#    values and the statement that s1–s6 pass Table 1 and their own condition are **fit**
#    evidence; the three counts, the matching rules of Sections 3.1–3.5 and the statements
#    of Sections 4–5 are **hold-out** evidence, which never chooses a value;
# 3. every combination of the discrete candidates is searched on the grid of the continuous
#    ones, the best is refined with bounded `scipy.optimize` (`robusthunt.identify`);
# 4. leave-one-set-out cross-validation repeats the whole choice on five sets and predicts
#    the sixth.
#
# The result is cached in `data/identification.json` (recomputed when the candidates, the
# fit evidence or the handbook model change: `robusthunt identify --force`).

# %%
import numpy as np
import pandas as pd

from robusthunt import acceptance, identify, names, paths, population
from robusthunt.names import INDEX_NAMES
from robusthunt.paper import display, latex, outputs, plots, plots_identify
from robusthunt.paper import params as parameters

plots.use_style()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).
quick = False                  # no effect: the identification is cached (data/identification.json)
output_dir = "paper"           # figures/, tables/, generated/ below this folder
force = False                  # True: run the identification again even if the cache is current

# %%
params = parameters.check_parameters(globals(), "00_identification", before=_before)
out = parameters.OutputFolders(params["output_dir"])
result = identify.cached_identification(force=params["force"], progress=False)
cands = identify.load_candidates()
evidence = identify.load_evidence()
print(f"identification key {result['key']}: {result['n_combinations']} discrete combinations x "
      f"{result['n_grid_points']} grid points, {result['seconds']:.0f} s")

# %% [markdown]
# ## The evidence and its roles

# %%
evidence.groupby(["role", "kind"]).size().rename("facts").to_frame()

# %% [markdown]
# ## The candidates, with their fit score and their hold-out screening side by side
# For each discrete alternative: the least fit loss with it fixed (everything else free),
# and what a small random search (1,000 designs, std(ζ_par) from 100 perturbations;
# counts scaled to 50,000 designs) says of the best model with it — hold-out evidence,
# shown and never used to choose.  The paper's counts are 39, 49 and 137.

# %%
paper_counts = pd.read_csv(paths.PAPER_COUNTS, comment="#")["count"].tolist()
rows = []
for r in result["candidates_table"]:
    h = r["holdout"]
    rows.append({"candidate": r["field"], "value": r["value"], "prior": r["prior"], "chosen": r["chosen"],
                 "fit loss": r["grid_loss"], "passed /50k": h["passed_per_50000"],
                 **{f"cond {k + 1} /50k (paper {paper_counts[k]})": h["counts_per_50000"][k] for k in range(3)}})
cand_table = pd.DataFrame(rows)
latex.write_tex(out.tables, "ident_candidates", latex.latex_table(
    ["Candidate", "Value", "Fit loss", "Passed", "1st", "2nd", "3rd"],
    [[latex.tex_escape(r["candidate"]) + (" (prior)" if r["prior"] else ""),
      latex.tex_escape(str(r["value"])) + (r" $\checkmark$" if r["chosen"] else ""),
      latex.fmt(r["fit loss"], 1), latex.fmt(r["passed /50k"], 0),
      *[latex.fmt(r[c], 0) for c in cand_table.columns[-3:]]] for r in rows],
    "llrrrrr",
    caption="Discrete candidates: least fit loss with each value fixed, and the hold-out screening of the best "
            "model with it (designs passing Table 1 and each single-index condition per 50,000, from a "
            "1,000-design search; never used to choose). Prior = the handbook reading; $\\checkmark$ = identified.",
    label="tab:ident-candidates"))
cand_table.round(1)

# %% [markdown]
# ## The identified model

# %%
chosen = pd.DataFrame([{"candidate": k, "identified": v, "prior": result["prior"][k]} for k, v in result["chosen"].items()],
                      dtype=object)
cont = result["profiles"]["continuous"]
chosen["interval"] = [cont[k]["interval"] if k in cont else "" for k in chosen["candidate"]]
chosen["at bound"] = [cont[k]["at_bound"] if k in cont else "" for k in chosen["candidate"]]
disc = result["profiles"]["discrete"]
chosen["cannot tell apart from"] = [", ".join(disc[k]["cannot_tell_apart"]) if k in disc else "" for k in chosen["candidate"]]
latex.write_tex(out.tables, "ident_chosen", latex.latex_table(
    ["Candidate", "Identified", "Handbook", "Interval", "Not told apart"],
    [[latex.tex_escape(r["candidate"]),
      latex.fmt(r["identified"], 3) if isinstance(r["identified"], float) else latex.tex_escape(str(r["identified"])),
      latex.tex_escape(str(r["prior"])),
      (f"{latex.fmt(r['interval'][0], 3)}--{latex.fmt(r['interval'][1], 3)}" + (" (at bound)" if r["at bound"] else ""))
      if r["interval"] != "" else "",
      latex.tex_escape(r["cannot tell apart from"])] for _, r in chosen.iterrows()],
    "lrrll",
    caption="The identified values, the handbook values they replace, the profile interval of each continuous "
            "value and the discrete alternatives the fit evidence cannot tell apart.",
    label="tab:ident-chosen"))
chosen

# %%
fig = plots_identify.identification_profiles(result)
plots.finish(fig, out.figures, "ident_profiles")

# %% [markdown]
# ## Table 3 before and after, in sample and cross-validated
# In sample: the identified model; leave-one-set-out: each set predicted by the model
# identified on the other five.  If the cross-validated error is more than 1.5 times the
# in-sample error for an index, the fit is not predictive for it.

# %%
sets = result["sets"]
pub = np.array(result["published"])
cols = {"handbook": np.array(result["prior_predicted"]), "identified": np.array(result["predicted"]),
        "left out": np.array(result["cv_predicted"])}
acc = identify.acceptance()
mae = pd.DataFrame({"handbook": result["prior_mae"], "identified": result["mae"], "left out": result["cv_mae"],
                    "ratio left out / in sample": result["cv_ratio"],
                    "accepted MAE": acc["table3_mae_max"]}).loc[list(INDEX_NAMES)]
t3_rows = []
for i, s in enumerate(sets):
    t3_rows.append([f"$s_{s[1:]}$", *[" / ".join(latex.fmt(c[i, j], 3) for c in (pub, *cols.values()))
                                      for j in range(len(INDEX_NAMES))]])
t3_rows.append(["MAE", *[" / ".join(["--"] + [latex.fmt(mae.loc[n, k], 3) for k in cols]) for n in INDEX_NAMES]])
latex.write_tex(out.tables, "ident_table3", latex.latex_table(
    ["Set", *[names.INDEX_TEX[n] for n in INDEX_NAMES]], t3_rows, "l" + "c" * len(INDEX_NAMES),
    caption="Index values of the typical sets (Table 3), published / handbook model / identified model / left "
            "out (predicted by the model identified on the other five sets).",
    label="tab:ident-table3"))
mae

# %%
verd = pd.DataFrame({"passes Table 1 (handbook)": result["prior_verdicts"]["passes_table1"],
                     "passes Table 1 (identified)": result["verdicts"]["passes_table1"],
                     "meets own condition (handbook)": result["prior_verdicts"]["meets_condition"],
                     "meets own condition (identified)": result["verdicts"]["meets_condition"]}, index=sets)
verd

# %% [markdown]
# ## Hold-out evidence before and after (screening)
# The small search for the handbook and the identified model; the paper-size search of
# the identified model (notebooks 02, 03 and the reproduction report) is the real judge.

# %%
hold = pd.DataFrame({"handbook": [result["holdout_prior"]["passed_per_50000"], *result["holdout_prior"]["counts_per_50000"]],
                     "identified": [result["holdout_chosen"]["passed_per_50000"], *result["holdout_chosen"]["counts_per_50000"]],
                     "paper": [np.nan, *paper_counts]},
                    index=["passed Table 1", "First Condition", "Second Condition", "Third Condition"])
hold

# %% [markdown]
# ## The heights, held at their handbook values
# One at a time over their range, at the identified model (screening loss).  They are not
# fitted: 36 fit facts cannot carry more free values.

# %%
held = pd.DataFrame({k: pd.Series(v["loss"], index=[f"{x:.3f}" for x in v["values"]]) for k, v in result["held"].items()})
held.round(1)

# %%
folds = pd.DataFrame([{"left out": f["left_out"], **{k: f["choice"][k] for k in result["chosen"]}} for f in result["folds"]])
folds

# %% [markdown]
# ## The physical model: a hunting rule fixed before the fit
# The rules above pick the hunting mode by the wheelsets' kinetic-energy share alone.  The
# *physical* model (`data/physical/`) fixes its rule before any fit: the wheelsets take part
# (share at least 0.02) **and** the frames carry at most 0.8 of the mode's kinetic energy,
# so a frame roll mode is never called hunting; its sampling conventions are read from the
# text (26 conicities, ddof 1); its vehicle values are identified again under these
# constraints (`data/physical/model_candidates.toml`).  Each rule is judged on 2,000 random
# designs of the Table 2 box at every condition the indices use (`data/population.toml`):
# frame modes reported as hunting, and the share of picks that change when a threshold of
# the rule moves by 10 %.

# %%
pop = {m: population.model_report(m) for m in ("handbook", "identified", "physical")}
pop_table = pd.DataFrame({m: {"evaluations": r["n_evaluations"], "frame modes reported as hunting": r["frame_picks"],
                              "largest frame share of a reported mode": round(r["max_frame_share"], 3),
                              "picks changed by the worst 10 % move [%]": round(100 * r["max_changed"], 3),
                              "designs with a changed pick, worst move [%]": round(100 * max(r["changed_designs"].values()), 2),
                              "passes": r["passes"]} for m, r in pop.items()})
pop_table

# %%
phys = identify.load_result(paths.PHYSICAL / "identification.json")
phys_table = (pd.DataFrame(phys["acceptance"]).T[["in_sample", "left_out", "unfitted", "ratio", "predictive"]]
              .rename(columns={"in_sample": "MAE in sample", "left_out": "MAE left out",
                               "unfitted": "MAE unfitted", "ratio": "left out / in sample"}))
phys_table

# %%
three = pd.DataFrame({"handbook": result["prior_mae"], "identified": result["mae"],
                      "identified, left out": result["cv_mae"], "physical": phys["mae"],
                      "physical, left out": phys["cv_mae"], "accepted MAE": acc["table3_mae_max"]}).loc[list(INDEX_NAMES)]
three.round(4)

# %%
# predictive: left out within cv_ratio_max of in sample AND no worse than the unfitted model
ident_verdicts = acceptance.per_index_verdicts(result["mae"], result["cv_mae"], result["prior_mae"])
cv_not = [n for n in INDEX_NAMES if not ident_verdicts[n]["predictive"]]
numbers = {
    "identKey": result["key"],
    "identCombinations": latex.fmt(result["n_combinations"]),
    "identGridPoints": latex.fmt(result["n_grid_points"]),
    "identSeconds": latex.fmt(result["seconds"], 0),
    "identFitFacts": latex.fmt(result["n_fit_facts"]),
    "identFittedValues": latex.fmt(result["n_fitted_values"]),
    "identScreenNPar": latex.fmt(cands.settings["screen_n_par"]),
    "identHoldoutNSets": latex.fmt(cands.settings["holdout_n_sets"]),
    "identNotPredictive": ", ".join(names.INDEX_TEX[n] for n in cv_not) if cv_not else "none",
    "identNNotPredictive": latex.fmt(len(cv_not)),
    "identCvRatioMax": latex.fmt(acc["cv_ratio_max"], 1),
    "identBYd": latex.fmt(result["chosen"]["b_yd"], 3),
    "identBYdPrior": latex.fmt(result["prior"]["b_yd"], 2),
    "identCreep": latex.fmt(result["chosen"]["creep_factor"], 3),
    "identShare": latex.fmt(result["chosen"]["min_wheelset_share"], 2),
    "identSharePrior": latex.fmt(result["prior"]["min_wheelset_share"], 2),
    "identNConicities": latex.fmt(result["chosen"]["std_lambda.n_conicities"]),
    "identInertias": "exchanged" if result["chosen"]["carbody_inertias_exchanged"] else "as printed",
    "identSetsPassing": latex.fmt(sum(result["verdicts"]["passes_table1"])),
    "identSetsPassingPrior": latex.fmt(sum(result["prior_verdicts"]["passes_table1"])),
    "identSetsCondition": latex.fmt(sum(result["verdicts"]["meets_condition"])),
    "identSetsFailing": ", ".join(f"$s_{s[1:]}$" for s, ok in zip(sets, result["verdicts"]["passes_table1"]) if not ok) or "none",
    "identSetsConditionFailing": ", ".join(f"$s_{s[1:]}$" for s, ok in zip(sets, result["verdicts"]["meets_condition"])
                                         if not ok) or "none",
    "identWithinFitTol": latex.fmt(int(np.sum(np.abs(np.array(result["predicted"]) - pub)
                                              <= np.array(identify.fit_targets(evidence).tol) + 1e-12))),
    "identNFitValues": latex.fmt(int(np.isfinite(pub).sum())),
    "identFitTol": latex.fmt(float(np.max(identify.fit_targets(evidence).tol)), 3),
    "physFramePicks": latex.fmt(pop["physical"]["frame_picks"]),
    "physFramePicksIdentified": latex.fmt(pop["identified"]["frame_picks"]),
    "physFramePicksHandbook": latex.fmt(pop["handbook"]["frame_picks"]),
    "physEvaluations": latex.fmt(pop["physical"]["n_evaluations"]),
    "physMaxChanged": latex.fmt(100 * pop["physical"]["max_changed"], 2),
    "physSetsPassing": latex.fmt(sum(phys["verdicts"]["passes_table1"])),
    "physSetsCondition": latex.fmt(sum(phys["verdicts"]["meets_condition"])),
    "physConverged": "converged" if phys["refine_converged"] else "did not converge",
    "physNotPredictive": ", ".join(names.INDEX_TEX[n] for n in INDEX_NAMES if not phys["acceptance"][n]["predictive"])
                         or "none",
    **{latex.macro_key("physMae", n): latex.fmt(phys["mae"][n], 3) for n in INDEX_NAMES},
    **{latex.macro_key("physCvMae", n): latex.fmt(phys["cv_mae"][n], 3) for n in INDEX_NAMES},
    **{latex.macro_key("identMae", n): latex.fmt(result["mae"][n], 3) for n in INDEX_NAMES},
    **{latex.macro_key("identCvMae", n): latex.fmt(result["cv_mae"][n], 3) for n in INDEX_NAMES},
    **{latex.macro_key("identPriorMae", n): latex.fmt(result["prior_mae"][n], 3) for n in INDEX_NAMES},
    **{latex.macro_key("identAccMae", n): latex.fmt(acc["table3_mae_max"][n], 3) for n in INDEX_NAMES},
    **{latex.macro_key("identCvRatio", n): latex.fmt(result["cv_ratio"][n], 2) for n in INDEX_NAMES},
    **{latex.macro_key("identHoldPrior", k): latex.fmt(v, 0) for k, v in
       zip(("passed", "one", "two", "three"), hold["handbook"])},
    **{latex.macro_key("identHold", k): latex.fmt(v, 0) for k, v in zip(("passed", "one", "two", "three"), hold["identified"])},
}
latex.update_numbers(out.generated, "00", numbers)
out.check(outputs.files("00_identification"))
display.macros_line(numbers, out.generated, "00")
