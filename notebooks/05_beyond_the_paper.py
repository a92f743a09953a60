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
# # 5 · Beyond the paper: global sensitivity and NSGA-II against the DOE
#
# Two questions the paper raises but does not test.
#
# 1. **Which parameters drive each robust index?**  Sections 3.3–3.5 read matching rules off
#    the designs that pass (e.g. the Third Condition: conicity robustness needs $c_{sx}$ in
#    Min).  Variance-based Sobol' indices over the Table 2 box (SALib, `robusthunt.gsa`)
#    say how much of each index's variance is due to each parameter, with bootstrap
#    intervals.
# 2. **Does a DOE capture parameter matching better than a genetic algorithm?**  (The
#    Introduction's claim.)  NSGA-II (pymoo, `robusthunt.moo`) minimising $\zeta_{norm}$,
#    std($\zeta_{par}$), std($\zeta_\lambda$) under the Table 1 ranges, against a random DOE
#    (`robusthunt.doe.run`) **with the same number of evaluated designs**, several seeds
#    each, the same kernels and the same std($\zeta_{par}$) sample size: designs found per
#    Section 3.2 condition, evaluations needed for the first K, hypervolume, Pareto
#    front, and the Table 2 interval shares and rank correlations of the designs found.
#
# std($\zeta_{par}$) costs one eigen-solve per perturbed design; here it uses fewer than
# the paper's 1000 perturbations (parameters `gsa_std_par_samples`, `moo_std_par_samples`;
# the reduced samples are the first rows of the full 1000).  The effect is measured on a
# subset against the full 1000.

# %% tags=["remove-input"]
import dataclasses

import numpy as np
import pandas as pd
from IPython.display import display

from robusthunt import computed, discrete, doe, gsa, moo, units
from robusthunt.designspace import load_design_space
from robusthunt.indices import evaluator, load_index_settings
from robusthunt.names import PARAMETER_TEX
from robusthunt.paper import beyond, latex, outputs, plots, plots_beyond, tables
from robusthunt.paper import display as show
from robusthunt.paper import params as parameters
from robusthunt.thresholds import load_conditions, load_thresholds

plots.use_style()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).  None = the full-mode default (quick-mode default in brackets).
quick = False                  # True: small samples and budgets, for a fast check
output_dir = "paper"           # figures/, tables/, generated/ below this folder
gsa_n = None                   # SALib base sample N (power of 2): 8 N designs; None: 512 (32)
gsa_seed = 2023                # seed of the Sobol' sequence, the bootstrap and the check designs
gsa_std_par_samples = None     # perturbations per std(zeta_par) in the GSA; None: 100 (20)
gsa_resamples = 200            # bootstrap resamples of the Sobol' intervals
check_n_designs = None         # designs of the reduced-vs-full std(zeta_par) check; None: 100 (8)
moo_seeds = [1, 2, 3]          # NSGA-II seeds (quick: the first two)
doe_seeds = [2023, 2024, 2025]  # DOE seeds (random sampling, robusthunt.doe.run) (quick: the first two)
pop_size = None                # NSGA-II population, also the offspring per generation; None: 60 (16)
n_gen = None                   # generations; None: 50 (6).  Budget: pop_size times n_gen designs per run
moo_std_par_samples = None     # perturbations per std(zeta_par) for NSGA-II and DOE; None: 200 (20)
ks = None                      # K of the three conditions; None: the paper's counts 39, 49, 137 (quick: 2, 2, 2)

# %% tags=["remove-input"]
params = parameters.check_parameters(globals(), "05_beyond_the_paper", before=_before)
Q = params["quick"]
_default = lambda name, full, fast: params[name] if params[name] is not None else (fast if Q else full)
gsa_n_ = _default("gsa_n", 512, 32)
gsa_np = _default("gsa_std_par_samples", 100, 20)
check_n = _default("check_n_designs", 100, 8)
pop = _default("pop_size", 60, 16)
gens = _default("n_gen", 50, 6)
moo_np = _default("moo_std_par_samples", 200, 20)
moo_seed_list = params["moo_seeds"][:2] if Q else params["moo_seeds"]
doe_seed_list = params["doe_seeds"][:2] if Q else params["doe_seeds"]
conditions = load_conditions()
paper_counts = discrete.load_paper_counts()["paper_count"].tolist()
k_list = params["ks"] if params["ks"] is not None else ([2, 2, 2] if Q else paper_counts)
if len(k_list) != len(conditions):
    raise parameters.ParameterError(f"parameter 'ks': need {len(conditions)} integers >= 1 (one K per "
                                    f"Section 3.2 condition), got {k_list}")
budget = pop * gens
out = parameters.OutputFolders(params["output_dir"])
thresholds = load_thresholds()
base_settings = load_index_settings()
pd.DataFrame({"setting": ["gsa N", "gsa designs", "gsa std_par samples", "check designs", "NSGA-II seeds", "DOE seeds",
                          "pop size", "generations", "budget per run", "moo std_par samples", "K"],
              "value": [gsa_n_, 8 * gsa_n_, gsa_np, check_n, moo_seed_list, doe_seed_list, pop, gens, budget, moo_np,
                        k_list]})

# %% [markdown]
# ## 1 · Sobol' indices of the four robust indices over the Table 2 box
# Uniform inputs on the Table 2 ranges; $8N$ designs (first and total order, SALib's
# Saltelli scheme); bars are $S_1$ and $S_T$ with their bootstrap intervals.  A design with
# no mode fitting the hunting rule (index NaN) gets the median of that index (counted).

# %%
conf_level = float(beyond.criteria()["beyond"]["conf_level"])
ev_gsa = evaluator(settings=dataclasses.replace(base_settings, n_par=gsa_np))
# cached by its parameters and the model (robusthunt.computed): shipped, or computed once
sobol, sobol_info = computed.cached_table(
    "beyond-sobol", {"n": gsa_n_, "seed": params["gsa_seed"], "std_par_samples": gsa_np,
                     "resamples": params["gsa_resamples"], "conf_level": conf_level},
    lambda: gsa.vehicle_sobol(gsa_n_, params["gsa_seed"], evaluator=ev_gsa, num_resamples=params["gsa_resamples"],
                              conf_level=conf_level))
gsa_seconds = sobol_info["seconds"]
print(f"Sobol' indices: {sobol_info['source']} ({gsa_seconds:.0f} s when computed)")
fig = plots_beyond.sobol_bars(sobol)
plots.finish(fig, out.figures, "fig_beyond_sobol")
latex.write_tex(out.tables, "beyond_sobol", beyond.sobol_tex(sobol, conf_level))
top = gsa.dominant_parameters(sobol)
n_nan = sobol.groupby("output")["n_nan"].first()
print(f"{sobol.attrs['n_designs']} designs in {gsa_seconds:.0f} s; NaN replaced: {n_nan.to_dict()}")
top

# %% [markdown]
# **Beside the paper's rules.**  Third Condition (Section 3.5): conicity robustness needs
# $c_{sx}$ in Min — then $c_{sx}$ should dominate std($\zeta_\lambda$).  First Condition
# (3.3): low-conicity stability needs a larger $c_{sy}$ and a smaller $k_{ncsx}$ — then
# these two should carry most of the variance of $\zeta_{low}$.  A verdict is
# *consistent* only when the $S_T$ intervals separate (`data/verdict_criteria.toml`,
# `[beyond]`); overlapping intervals are *inconclusive*.

# %%
gsa_rules = beyond.gsa_checks(sobol)
show.checks_frame(gsa_rules)

# %% [markdown]
# ## 2 · Reduced vs full std($\zeta_{par}$) on a subset
# The same designs (the first `check_n_designs` of a random DOE sample, seed `gsa_seed`)
# with the GSA's and the MOO's reduced samples against the paper's 1000; verdicts compared
# at the Table 1 maximum and at the Second Condition's.

# %%
check_designs = doe.sample(check_n, params["gsa_seed"])
cut = (thresholds["std_par"].max, [c for c in conditions if c.index == "std_par"][0].max)
checks = {n_red: gsa.compare_std_par_samples(check_designs, n_red, base_settings.n_par, thresholds=cut)
          for n_red in sorted({gsa_np, moo_np})}
fig = plots_beyond.std_par_check({n: f for n, (f, _) in checks.items()}, base_settings.n_par, cut)
plots.finish(fig, out.figures, "fig_beyond_std_par_check")
latex.write_tex(out.tables, "beyond_std_par_check",
                beyond.std_par_check_tex({n: s for n, (_, s) in checks.items()}, cut, check_n))
pd.DataFrame({n: s for n, (_, s) in checks.items()}).round(3)

# %% [markdown]
# ## 3 · NSGA-II vs DOE on the same evaluation budget
# Each run evaluates `pop_size × n_gen` designs.  Both use the same Evaluator settings
# (std($\zeta_{par}$) with `moo_std_par_samples` perturbations, exact early rejection) and
# the sequential evaluation of Fig. 2 (std($\zeta_{par}$) only for designs that pass the
# three cheaper ranges), so eigen-solves are comparable too.

# %%
moo_settings = dataclasses.replace(base_settings, n_par=moo_np)
ev_moo = evaluator(settings=moo_settings)
runs, seconds = {}, {}
# each run cached by its parameters and the model (robusthunt.computed): shipped, or computed once
spec = {"n_gen": gens, "pop_size": pop, "std_par_samples": moo_np}
for s in moo_seed_list:
    runs[f"NSGA-II seed {s}"], info = computed.cached_table(
        "beyond-nsga2", {**spec, "seed": s}, lambda: moo.run_nsga2(gens, pop, s, evaluator=ev_moo).history)
    seconds[f"NSGA-II seed {s}"] = info["seconds"]
for s in doe_seed_list:
    runs[f"DOE seed {s}"], info = computed.cached_table(
        "beyond-doe", {"n_sets": budget, "std_par_samples": moo_np, "seed": s},
        lambda: moo.run_doe(budget, s, settings=moo_settings))
    seconds[f"DOE seed {s}"] = info["seconds"]
assert all(len(h) == budget for h in runs.values()), {k: len(h) for k, h in runs.items()}
run_table = pd.DataFrame([{"run": label, "evaluations": len(h), "eigen_solves": int(h["n_solves"].sum()),
                           "distinct_feasible": int(moo.found_curve(h, None)["n_found"].iloc[-1]),
                           **{c.name: int(moo.found_curve(h, c)["n_found"].iloc[-1]) for c in conditions},
                           "seconds": round(seconds[label], 1)} for label, h in runs.items()])
latex.write_tex(out.tables, "beyond_runs", beyond.runs_tex(run_table, [c.name for c in conditions]))
run_table

# %% [markdown]
# ### Evaluations to the first K designs of each condition
# K = the paper's counts (39, 49, 137 of 50,000) unless `ks` is given; a run that never
# gets there within the budget is "not reached" (it counts as $+\infty$ in the median).

# %%
method_of = lambda label: label.split(" seed")[0]
curves, etk = {}, {}
for c, k in zip(conditions, k_list):
    curves[f"{c.name} (K = {k})"] = {label: moo.found_curve(h, c) for label, h in runs.items()}
    for label, h in runs.items():
        etk[(c.name, label)] = moo.evaluations_to_k(h, c, k)
fig = plots_beyond.found_curves(curves, {f"{c.name} (K = {k})": k for c, k in zip(conditions, k_list)})
plots.finish(fig, out.figures, "fig_beyond_evaluations_to_k")
etk_summary = {c.name: {m: moo.summarise_runs({lab: etk[(c.name, lab)] for lab in runs if method_of(lab) == m})
                        for m in ("NSGA-II", "DOE")} for c in conditions}
pd.DataFrame({(c, m): s for c, d in etk_summary.items() for m, s in d.items()}).T

# %% [markdown]
# ### Hypervolume of the feasible designs found so far
# Reference point: the Table 1 maxima of the three objectives ($\zeta_{norm} = -0.15$,
# std($\zeta_{par}$) = 0.045, std($\zeta_\lambda$) = 0.15); normalised by the volume of the
# Table 1 objective box (lower corner $-0.25$, 0, 0).  "Per evaluation": the curve against
# the evaluations spent.

# %%
hv = {label: moo.hypervolume_curve(h, thresholds=thresholds) for label, h in runs.items()}
fig = plots_beyond.hypervolume_curves(hv)
plots.finish(fig, out.figures, "fig_beyond_hypervolume")
half = budget // 2


def hv_at(curve, n):
    """Hypervolume after the first ``n`` evaluations (0 before the first feasible design)."""
    c = curve[curve["evaluation"] <= n]
    return float(c["hypervolume"].iloc[-1]) if len(c) else 0.0


hv_final = {m: [hv_at(hv[lab], budget) for lab in runs if method_of(lab) == m] for m in ("NSGA-II", "DOE")}
hv_half = {m: [hv_at(hv[lab], half) for lab in runs if method_of(lab) == m] for m in ("NSGA-II", "DOE")}
pd.DataFrame({"after half the budget": hv_half, "after the budget": hv_final})

# %% [markdown]
# ### Pareto front: NSGA-II's non-dominated designs and the DOE's feasible designs

# %%
ga_feasible = pd.concat([h[h["feasible"]] for lab, h in runs.items() if method_of(lab) == "NSGA-II"], ignore_index=True)
doe_feasible = pd.concat([h[h["feasible"]] for lab, h in runs.items() if method_of(lab) == "DOE"], ignore_index=True)
ga_front = moo.pareto_front(ga_feasible)
doe_front = moo.pareto_front(doe_feasible)
fig = plots_beyond.pareto_front({"DOE feasible": doe_feasible, "NSGA-II front": ga_front})
plots.finish(fig, out.figures, "fig_beyond_pareto")
len(ga_front), len(doe_front)

# %% [markdown]
# ### Matching tendencies: do the GA's feasible designs look like the DOE's?
# Table 2 interval shares per parameter (total-variation distance, modal interval) and the
# Spearman correlation of every parameter pair (sign agreement on the pairs where the
# DOE's correlation is significant).  The two samples differ by construction (the DOE's
# is uniform over the feasible region, the GA's gathers near its front).

# %%
match = moo.matching_rules_compare(doe_feasible, ga_feasible)
fig = plots_beyond.interval_shares(match["bins"])
plots.finish(fig, out.figures, "fig_beyond_interval_shares")
corr = match["correlations"]
sig = corr[corr["doe_significant"]]
third = [c for c in conditions if c.index == "std_lambda"][0]
space = load_design_space()
csx_col = list(units.DESIGN_COLUMNS).index("csx")


def csx_min_share(h):
    """Share of the distinct Third-Condition designs with csx in its Min interval, and their number."""
    sel = h[moo.satisfies(h, third)].drop_duplicates(subset=list(units.DESIGN_COLUMNS))
    if not len(sel):
        return float("nan"), 0
    return float(np.mean(space.bins(sel[list(units.DESIGN_COLUMNS)].to_numpy())[:, csx_col] == 1)), len(sel)


third_doe, n_third_doe = csx_min_share(doe_feasible)
third_ga, n_third_ga = csx_min_share(ga_feasible)
display(match["distance"])
display(sig)
pd.DataFrame({"set": ["DOE", "NSGA-II"], "Third-Condition designs": [n_third_doe, n_third_ga],
              "share with csx in Min": [third_doe, third_ga]})

# %% [markdown]
# ## The paper's statements beside these results
# The two Sobol' checks above and the Introduction's claim about genetic algorithms
# (same budget, seeds as stated): *consistent* = our evidence agrees with the statement.

# %%
ga_rules = beyond.ga_checks(etk_summary, corr, budget)
statements = gsa_rules + ga_rules
latex.write_tex(out.tables, "beyond_statements", tables.rules_report_tex(
    statements, "The paper's statements beside the Sobol' indices and NSGA-II (notebook 05).", "tab:beyond-statements"))
show.checks_frame(statements)

# %% [markdown]
# ## Numbers for the manuscript

# %% tags=["remove-input"]
fmt, key = latex.fmt, latex.macro_key
W = {"First Condition": "First", "Second Condition": "Second", "Third Condition": "Third"}
M = {"NSGA-II": "Nsga", "DOE": "Doe"}
pct = lambda x: fmt(100 * x, 0) + r"\,\%" if np.isfinite(x) else "n/a"
numbers = {
    "gsaN": fmt(gsa_n_), "gsaNDesigns": fmt(int(sobol.attrs["n_designs"])),
    "gsaSeed": fmt(params["gsa_seed"], thousands=False), "gsaStdParSamples": fmt(gsa_np),
    "gsaConfLevel": fmt(int(round(100 * conf_level))) + r"\,\%", "gsaResamples": fmt(params["gsa_resamples"]),
    "gsaSeconds": fmt(gsa_seconds, 0),
    "gsaCsxRankStdLambda": fmt(sobol[sobol["output"] == "std_lambda"].sort_values("ST", ascending=False)["parameter"]
                               .tolist().index("csx") + 1),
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
    for tag in (["Gsa"] if n_red == gsa_np else []) + (["Moo"] if n_red == moo_np else []):
        numbers.update({
            key("check", tag, "Samples"): fmt(s["reduced"]),
            key("check", tag, "Spearman"): fmt(s["spearman"], 3),
            key("check", tag, "MaxAbsDiff"): fmt(s["max_abs_diff"], 4),
            key("check", tag, "RelRmse"): fmt(100 * s["rel_rmse"], 1) + r"\,\%",
            key("check", tag, "AgreeMax"): pct(s[f"agreement_{cut[0]:g}"]),
            key("check", tag, "AgreeSecond"): pct(s[f"agreement_{cut[1]:g}"]),
        })
numbers.update({"checkNDesigns": fmt(check_n), "checkFullSamples": fmt(base_settings.n_par),
                "checkCutMax": latex.fmt_bound(cut[0]), "checkCutSecond": latex.fmt_bound(cut[1])})
numbers.update({
    "mooBudget": fmt(budget), "mooHalfBudget": fmt(half), "mooPopSize": fmt(pop), "mooNGen": fmt(gens),
    "mooStdParSamples": fmt(moo_np), "mooNSeeds": fmt(len(moo_seed_list)), "doeNSeeds": fmt(len(doe_seed_list)),
    "mooSeeds": ", ".join(str(s) for s in moo_seed_list), "doeSeeds": ", ".join(str(s) for s in doe_seed_list),
    "mooHvRefZetaNorm": latex.fmt_bound(thresholds["zeta_norm"].max),
    "mooHvRefStdPar": latex.fmt_bound(thresholds["std_par"].max),
    "mooHvRefStdLambda": latex.fmt_bound(thresholds["std_lambda"].max),
    "mooGaFrontSize": fmt(len(ga_front)), "mooDoeFrontSize": fmt(len(doe_front)),
})
for c, k in zip(conditions, k_list):
    numbers[key("mooK", W[c.name])] = fmt(k)
    for m in ("NSGA-II", "DOE"):
        s = etk_summary[c.name][m]
        labels = [lab for lab in runs if method_of(lab) == m]
        numbers[key("evalsToK", W[c.name], M[m])] = beyond.etk_text(s["median"])
        numbers[key("reachedK", W[c.name], M[m])] = f"{s['n_reached']} of {s['n_runs']}"
        found = [int(moo.found_curve(runs[lab], c)["n_found"].iloc[-1]) for lab in labels]
        numbers[key("found", W[c.name], M[m])] = fmt(int(np.median(found)))
for m in ("NSGA-II", "DOE"):
    labels = [lab for lab in runs if method_of(lab) == m]
    numbers[key("foundFeasible", M[m])] = fmt(int(np.median(
        [moo.found_curve(runs[lab], None)["n_found"].iloc[-1] for lab in labels])))
    numbers[key("solves", M[m])] = fmt(int(np.median([runs[lab]["n_solves"].sum() for lab in labels])))
    numbers[key("hv", M[m])] = fmt(float(np.median(hv_final[m])), 3)
    numbers[key("hvHalf", M[m])] = fmt(float(np.median(hv_half[m])), 3)
    numbers[key("hvPerThousand", M[m])] = fmt(1000 * float(np.median(hv_final[m])) / budget, 3)
dist = match["distance"].set_index("parameter")
numbers.update({
    "matchTvMax": fmt(float(dist["tv_distance"].max()), 2),
    "matchTvMaxParam": PARAMETER_TEX[dist["tv_distance"].idxmax()],
    "matchTvMean": fmt(float(dist["tv_distance"].mean()), 2),
    "matchSameMode": fmt(int((dist["doe_mode"] == dist["ga_mode"]).sum())),
    "matchNSignificant": fmt(len(sig)), "matchSameSign": fmt(int(sig["same_sign"].sum())),
    "matchNPairs": fmt(len(corr)),
    "matchNDoe": fmt(int(match["n"].set_index("set").loc["doe", "n_designs"])),
    "matchNGa": fmt(int(match["n"].set_index("set").loc["ga", "n_designs"])),
    "thirdCsxMinDoe": pct(third_doe), "thirdCsxMinNsga": pct(third_ga),
    "thirdNDoe": fmt(n_third_doe), "thirdNNsga": fmt(n_third_ga),
})
latex.write_tex(out.tables, "beyond_evals_to_k", latex.latex_table(
    ["Condition", "K", "NSGA-II: median", "reached", "DOE: median", "reached"],
    [[c.name, fmt(k), numbers[key("evalsToK", W[c.name], "Nsga")], numbers[key("reachedK", W[c.name], "Nsga")],
      numbers[key("evalsToK", W[c.name], "Doe")], numbers[key("reachedK", W[c.name], "Doe")]]
     for c, k in zip(conditions, k_list)],
    "lrrrrr", caption=f"Evaluations needed to find the first K distinct designs of each Section 3.2 condition "
                      f"(median over seeds; a seed that did not reach K counts as infinite): NSGA-II (seeds "
                      f"{numbers['mooSeeds']}) and random DOE (seeds {numbers['doeSeeds']}), budget "
                      f"{numbers['mooBudget']} designs per run.", label="tab:beyond-evals-to-k", size=r"\footnotesize"))
latex.update_numbers(out.generated, "05", numbers)
out.check(outputs.files("05_beyond_the_paper"))
show.macros_line(numbers, out.generated, "05")

# %% [markdown]
# ## Summary
# The paper's statements beside the Sobol' indices and NSGA-II, from the verdicts above.

# %%
show.summary_markdown({"The paper's statements beside the Sobol' indices and NSGA-II": show.verdicts_of(statements)})
