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
#    Min).  Variance-based Sobol' indices over the Table 2 box (SALib, `robusthunt.beyond.gsa`)
#    say how much of each index's variance is due to each parameter, with bootstrap
#    intervals.
# 2. **Does a DOE capture parameter matching better than a genetic algorithm?**  (The
#    Introduction's claim.)  NSGA-II (pymoo, `robusthunt.beyond.moo`) minimising $\zeta_{norm}$,
#    std($\zeta_{par}$), std($\zeta_\lambda$) under the Table 1 ranges, against a random DOE
#    (`robusthunt.search.doe.run`) **with the same number of evaluated designs**, several seeds
#    each, the same kernels and the same std($\zeta_{par}$) sample size: designs found per
#    Section 3.2 condition, evaluations needed for the first K, hypervolume, Pareto
#    front, and the Table 2 interval shares and rank correlations of the designs found.
#
# std($\zeta_{par}$) costs one eigen-solve per perturbed design; here it uses fewer than
# the paper's perturbations (parameters `gsa_std_par_samples`, `moo_std_par_samples`;
# the reduced samples are the first rows of the full sample).  The effect is measured on a
# subset against the full sample.

# %% tags=["remove-input"]
import dataclasses
import functools

import pandas as pd
from IPython.display import display

from robusthunt.analysis.designspace import load_design_space
from robusthunt.analysis.indices import evaluator
from robusthunt.analysis.thresholds import load_conditions
from robusthunt.artefacts import computed
from robusthunt.beyond import gsa, moo, moo_compare
from robusthunt.paper import beyond, latex, outputs, plots, plots_beyond, tables
from robusthunt.paper import beyond_report as report
from robusthunt.paper import display as show
from robusthunt.paper import params as parameters
from robusthunt.search import discrete, searchsetup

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
doe_seeds = [2023, 2024, 2025]  # DOE seeds (random sampling, robusthunt.search.doe.run) (quick: the first two)
pop_size = None                # NSGA-II population, also the offspring per generation; None: 60 (16)
n_gen = None                   # generations; None: 50 (6).  Budget: pop_size times n_gen designs per run
moo_std_par_samples = None     # perturbations per std(zeta_par) for NSGA-II and DOE; None: 200 (20)
ks = None                      # K of the three conditions; None: the paper's counts 39, 49, 137 (quick: 2, 2, 2)

# %% tags=["remove-input"]
params = parameters.check_parameters(globals(), "05_beyond_the_paper", before=_before)
conditions = load_conditions()
sizes = report.run_sizes(params, discrete.load_paper_counts()["paper_count"].tolist(), len(conditions))
budget = sizes["budget"]
out = parameters.OutputFolders(params["output_dir"])
setup = parameters.model_setup(params)   # the default model (vehicle, rule, settings, Table 1), passed to every call
thresholds = setup.thresholds
base_settings = setup.settings
show.Table(report.sizes_frame(sizes), "The sizes of this run.", index=True)

# %% [markdown]
# ## 1 · Sobol' indices of the four robust indices over the Table 2 box
# Uniform inputs on the Table 2 ranges; $8N$ designs (first and total order, SALib's
# Saltelli scheme); bars are $S_1$ and $S_T$ with their bootstrap intervals.  A design with
# no mode fitting the hunting rule (index NaN) gets the median of that index (counted).

# %%
conf_level = float(beyond.criteria()["beyond"]["conf_level"])
ev_gsa = evaluator(setup, settings=dataclasses.replace(base_settings, n_par=sizes["gsa_std_par_samples"]))
# cached by its parameters and the model (robusthunt.artefacts.computed): shipped, or computed once
sobol, sobol_info = computed.cached_table(
    "beyond-sobol", {"n": sizes["gsa_n"], "seed": params["gsa_seed"], "std_par_samples": sizes["gsa_std_par_samples"],
                     "resamples": params["gsa_resamples"], "conf_level": conf_level},
    functools.partial(gsa.vehicle_sobol, sizes["gsa_n"], params["gsa_seed"], evaluator=ev_gsa,
                      num_resamples=params["gsa_resamples"], conf_level=conf_level), setup=setup)
gsa_seconds = sobol_info["seconds"]
print(f"Sobol' indices: {sobol_info['source']} ({gsa_seconds:.0f} s when computed)")
fig = plots_beyond.sobol_bars(sobol)
plots.finish(fig, out.figures, "fig_beyond_sobol")
latex.write_tex(out.tables, "beyond_sobol", beyond.sobol_tex(sobol, conf_level))
top = gsa.dominant_parameters(sobol)
n_nan = sobol.groupby("output")["n_nan"].first()
print(f"{sobol.attrs['n_designs']} designs in {gsa_seconds:.0f} s; NaN replaced: {n_nan.to_dict()}")
show.Table(top, "The dominant parameters of each index (total-order Sobol' index S_T).")

# %% [markdown]
# **Beside the paper's rules.**  Third Condition (Section 3.5): conicity robustness needs
# $c_{sx}$ in Min — then $c_{sx}$ should dominate std($\zeta_\lambda$).  First Condition
# (Section 3.3): low-conicity stability needs a larger $c_{sy}$ and a smaller $k_{ncsx}$ — then
# these two should carry most of the variance of $\zeta_{low}$.  A verdict is
# *consistent* only when the $S_T$ intervals separate (`data/verdict_criteria.toml`,
# `[beyond]`); overlapping intervals are *inconclusive*.

# %%
gsa_rules = beyond.gsa_checks(sobol)
show.checks_table(gsa_rules, "The paper's rules beside the Sobol' indices.")

# %% [markdown]
# ## 2 · Reduced vs full std($\zeta_{par}$) on a subset
# The same designs (the first `check_n_designs` of a random DOE sample, seed `gsa_seed`)
# with the GSA's and the MOO's reduced samples against the paper's full sample; verdicts compared
# at the Table 1 maximum and at the Second Condition's.

# %%
check_designs = searchsetup.sample(sizes["check_n_designs"], params["gsa_seed"])
cut = (thresholds["std_par"].max, [c for c in conditions if c.index == "std_par"][0].max)
checks = {n_red: gsa.compare_std_par_samples(check_designs, n_red, base_settings.n_par, evaluator(setup),
                                             thresholds=cut)
          for n_red in sorted({sizes["gsa_std_par_samples"], sizes["moo_std_par_samples"]})}
fig = plots_beyond.std_par_check({n: f for n, (f, _) in checks.items()}, base_settings.n_par, cut)
plots.finish(fig, out.figures, "fig_beyond_std_par_check")
latex.write_tex(out.tables, "beyond_std_par_check",
                beyond.std_par_check_tex({n: s for n, (_, s) in checks.items()}, cut, sizes["check_n_designs"]))
show.Table(pd.DataFrame({n: s for n, (_, s) in checks.items()}), "Reduced against full std(ζ_par), per reduced "
           "sample size (perturbations).", index=True)

# %% [markdown]
# ## 3 · NSGA-II vs DOE on the same evaluation budget
# Each run evaluates `pop_size × n_gen` designs.  Both use the same Evaluator settings
# (std($\zeta_{par}$) with `moo_std_par_samples` perturbations, exact early rejection) and
# the sequential evaluation of Fig. 2 (std($\zeta_{par}$) only for designs that pass the
# three cheaper ranges), so eigen-solves are comparable too.

# %%
moo_settings = dataclasses.replace(base_settings, n_par=sizes["moo_std_par_samples"])
ev_moo = evaluator(setup, settings=moo_settings)
methods = report.run_labels(sizes["moo_seeds"], sizes["doe_seeds"])
runs, seconds = {}, {}
# each run cached by its parameters and the model (robusthunt.artefacts.computed): shipped, or computed once
spec = {"n_gen": sizes["n_gen"], "pop_size": sizes["pop_size"], "std_par_samples": sizes["moo_std_par_samples"]}
for s in sizes["moo_seeds"]:
    runs[f"NSGA-II seed {s}"], info = computed.cached_table(
        "beyond-nsga2", {**spec, "seed": s},
        functools.partial(report.nsga2_history, sizes["n_gen"], sizes["pop_size"], s, ev_moo), setup=setup)
    seconds[f"NSGA-II seed {s}"] = info["seconds"]
for s in sizes["doe_seeds"]:
    runs[f"DOE seed {s}"], info = computed.cached_table(
        "beyond-doe", {"n_sets": budget, "std_par_samples": sizes["moo_std_par_samples"], "seed": s},
        functools.partial(moo_compare.run_doe, budget, s, settings=moo_settings, setup=setup), setup=setup)
    seconds[f"DOE seed {s}"] = info["seconds"]
assert all(len(h) == budget for h in runs.values()), {k: len(h) for k, h in runs.items()}
run_table = report.run_table(runs, seconds, conditions, thresholds)
latex.write_tex(out.tables, "beyond_runs", beyond.runs_tex(run_table, [c.name for c in conditions]))
show.Table(run_table, "Each run: evaluations, eigen-solves, feasible designs and designs per condition.")

# %% [markdown]
# ### Evaluations to the first K designs of each condition
# K = the paper's counts (39, 49, 137 of 50,000) unless `ks` is given; a run that never
# gets there within the budget is "not reached" (it counts as $+\infty$ in the median).

# %%
curves, etk_summary = report.evaluations_to_k(runs, methods, conditions, sizes["ks"], thresholds)
fig = plots_beyond.found_curves(curves, {f"{c.name} (K = {k})": k for c, k in zip(conditions, sizes["ks"])})
plots.finish(fig, out.figures, "fig_beyond_evaluations_to_k")
show.Table(pd.DataFrame({(c, m): s for c, d in etk_summary.items() for m, s in d.items()}).T,
           "Evaluations to the first K designs of each condition (evaluations; ∞: not reached).", index=True)

# %% [markdown]
# ### Hypervolume of the feasible designs found so far
# Reference point: the Table 1 maxima of the three objectives ($\zeta_{norm} = -0.15$,
# std($\zeta_{par}$) = 0.045, std($\zeta_\lambda$) = 0.15); normalised by the volume of the
# Table 1 objective box (lower corner $-0.25$, 0, 0).  "Per evaluation": the curve against
# the evaluations spent.

# %%
hv = {label: moo_compare.hypervolume_curve(h, thresholds=thresholds) for label, h in runs.items()}
fig = plots_beyond.hypervolume_curves(hv)
plots.finish(fig, out.figures, "fig_beyond_hypervolume")
hv_summary = report.hypervolumes(hv, methods, budget)
show.hypervolume_table(hv_summary, methods)

# %% [markdown]
# ### Pareto front: NSGA-II's non-dominated designs and the DOE's feasible designs

# %%
ga_feasible = report.feasible(runs, methods, "NSGA-II")
doe_feasible = report.feasible(runs, methods, "DOE")
ga_front = moo.pareto_front(ga_feasible)
doe_front = moo.pareto_front(doe_feasible)
fig = plots_beyond.pareto_front({"DOE feasible": doe_feasible, "NSGA-II front": ga_front})
plots.finish(fig, out.figures, "fig_beyond_pareto")
show.front_sizes(len(ga_front), len(doe_front))

# %% [markdown]
# ### Matching tendencies: do the GA's feasible designs look like the DOE's?
# Table 2 interval shares per parameter (total-variation distance, modal interval) and the
# Spearman correlation of every parameter pair (sign agreement on the pairs where the
# DOE's correlation is significant).  The two samples differ by construction (the DOE's
# is uniform over the feasible region, the GA's gathers near its front).

# %%
match = moo_compare.matching_rules_compare(doe_feasible, ga_feasible)
fig = plots_beyond.interval_shares(match["bins"])
plots.finish(fig, out.figures, "fig_beyond_interval_shares")
corr = match["correlations"]
sig = corr[corr["doe_significant"]]
third_condition = [c for c in conditions if c.index == "std_lambda"][0]
space = load_design_space()
third = {"DOE": report.csx_min_share(doe_feasible, third_condition, space, thresholds),
         "NSGA-II": report.csx_min_share(ga_feasible, third_condition, space, thresholds)}
display(show.Table(match["distance"], "Table 2 interval shares: total-variation distance and modal interval."))
display(show.Table(sig, "Rank correlations of the parameter pairs significant in the DOE."))
show.Table(pd.DataFrame({"set": list(third), "Third-Condition designs (designs)": [n for _, n in third.values()],
                         "share with csx in Min": [share for share, _ in third.values()]}),
           "Third-Condition designs found and their share with csx in Min.")

# %% [markdown]
# ## The paper's statements beside these results
# The two Sobol' checks above and the Introduction's claim about genetic algorithms
# (same budget, seeds as stated): *consistent* = our evidence agrees with the statement.

# %%
ga_rules = beyond.ga_checks(etk_summary, corr, budget)
statements = gsa_rules + ga_rules
latex.write_tex(out.tables, "beyond_statements", tables.rules_report_tex(
    statements, "The paper's statements beside the Sobol' indices and NSGA-II (notebook 05).", "tab:beyond-statements"))
show.checks_table(statements, "The paper's statements beside the Sobol' indices and NSGA-II.")

# %% [markdown]
# ## Numbers for the manuscript

# %% tags=["remove-input"]
numbers = report.macros(sizes=sizes, gsa_seed=params["gsa_seed"], gsa_resamples=params["gsa_resamples"],
                        conf_level=conf_level, sobol=sobol, gsa_seconds=gsa_seconds, top=top, statements=statements,
                        checks=checks, cut=cut, full_n_par=base_settings.n_par, thresholds=thresholds, runs=runs,
                        methods=methods, conditions=conditions, etk_summary=etk_summary, hv=hv_summary,
                        ga_front=ga_front, doe_front=doe_front, match=match, third=third)
latex.write_tex(out.tables, "beyond_evals_to_k", report.evals_to_k_tex(numbers, conditions, sizes["ks"]))
latex.update_numbers(out.generated, "05", numbers)
out.check(outputs.files("05_beyond_the_paper"))
show.macros_line(numbers, out.generated, "05")

# %% [markdown]
# ## Summary
# The paper's statements beside the Sobol' indices and NSGA-II, from the verdicts above.

# %%
show.summary_markdown({"The paper's statements beside the Sobol' indices and NSGA-II":
                       show.statement_verdicts(statements)})
