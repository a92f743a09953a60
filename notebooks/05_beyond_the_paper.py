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

# %%
import dataclasses
import time

import numpy as np
import pandas as pd

from robusthunt import doe, gsa, moo, plots, plots_beyond, report, units
from robusthunt.designspace import load_design_space
from robusthunt.indices import evaluator, load_index_settings
from robusthunt.thresholds import load_conditions, load_thresholds

plots.use_style()
_t0 = time.time()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).  None = the full-mode default (quick-mode default in brackets).
quick = False                  # True: small samples and budgets, for a fast check
output_dir = "paper"           # figures/, tables/, generated/ below this folder
gsa_n = None                   # SALib base sample N (power of 2): 8 N designs; None: 512 (32)
gsa_seed = 2023                # seed of the Sobol' sequence and of the bootstrap
gsa_std_par_samples = None     # perturbations per std(zeta_par) in the GSA; None: 100 (20)
gsa_resamples = 200            # bootstrap resamples of the Sobol' intervals
check_n_designs = None         # designs of the reduced-vs-full std(zeta_par) check; None: 100 (8)
moo_seeds = [1, 2, 3]          # NSGA-II seeds (quick: the first two)
doe_seeds = [2023, 2024, 2025]  # DOE seeds (random sampling, robusthunt.doe.run) (quick: the first two)
pop_size = None                # NSGA-II population, also the offspring per generation; None: 60 (16)
n_gen = None                   # generations; None: 50 (6).  Budget: pop_size times n_gen designs per run
moo_std_par_samples = None     # perturbations per std(zeta_par) for NSGA-II and DOE; None: 200 (20)
ks = None                      # K of the three conditions; None: the paper's counts 39, 49, 137 (quick: 2, 2, 2)

# %%
_PARAMS = {"quick": bool, "output_dir": str, "gsa_n": int, "gsa_seed": int, "gsa_std_par_samples": int,
           "gsa_resamples": int, "check_n_designs": int, "moo_seeds": list, "doe_seeds": list, "pop_size": int,
           "n_gen": int, "moo_std_par_samples": int, "ks": list}
_unknown = sorted(n for n in globals() if n not in _before and n not in _PARAMS and not n.startswith("_"))
if _unknown:
    raise report.ParameterError(f"unknown parameter {', '.join(_unknown)} for notebook 05_beyond_the_paper; "
                                f"its parameters are: {', '.join(_PARAMS)}")
params = {n: globals()[n] for n in _PARAMS}
for _n, _t in _PARAMS.items():
    _v = params[_n]
    if _v is not None and not isinstance(_v, _t) or (_t is int and isinstance(_v, bool)):
        raise report.ParameterError(f"parameter {_n!r}: expected {_t.__name__}, got {_v!r}")
Q = params["quick"]
_default = lambda name, full, fast: params[name] if params[name] is not None else (fast if Q else full)
gsa_n_ = _default("gsa_n", 512, 32)
gsa_np = _default("gsa_std_par_samples", 100, 20)
check_n = _default("check_n_designs", 100, 8)
pop = _default("pop_size", 60, 16)
gens = _default("n_gen", 50, 6)
moo_np = _default("moo_std_par_samples", 200, 20)
moo_seed_list = [int(s) for s in (params["moo_seeds"][:2] if Q else params["moo_seeds"])]
doe_seed_list = [int(s) for s in (params["doe_seeds"][:2] if Q else params["doe_seeds"])]
conditions = load_conditions()
paper_counts = pd.read_csv(report.paths.PAPER_COUNTS, comment="#")["count"].tolist()
k_list = [int(k) for k in params["ks"]] if params["ks"] is not None else ([2, 2, 2] if Q else paper_counts)
if len(k_list) != len(conditions) or min(k_list) < 1:
    raise report.ParameterError(f"parameter 'ks': need {len(conditions)} positive integers, got {k_list}")
budget = pop * gens
out = report.OutputFolders(params["output_dir"])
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
ev_gsa = evaluator(settings=dataclasses.replace(base_settings, n_par=gsa_np))
t = time.time()
sobol = gsa.vehicle_sobol(gsa_n_, params["gsa_seed"], evaluator=ev_gsa, num_resamples=params["gsa_resamples"])
gsa_seconds = time.time() - t
fig = plots_beyond.sobol_bars(sobol)
plots.finish(fig, out.figures, "fig_beyond_sobol")
top = gsa.dominant_parameters(sobol)
print(f"{sobol.attrs['n_designs']} designs in {gsa_seconds:.0f} s; NaN replaced: "
      f"{sobol.groupby('output')['n_nan'].first().to_dict()}")
top

# %% [markdown]
# **Beside the paper's rules.**  Third Condition (Section 3.5): conicity robustness needs
# $c_{sx}$ in Min — then $c_{sx}$ should dominate std($\zeta_\lambda$).  First Condition
# (3.3): low-conicity stability needs a larger $c_{sy}$ and a smaller $k_{ncsx}$ — then
# these two should carry most of the variance of $\zeta_{low}$.

# %%
def st_rank(output, parameter):
    g = sobol[sobol["output"] == output].sort_values("ST", ascending=False)["parameter"].tolist()
    return g.index(parameter) + 1

csx_rank_lambda = st_rank("std_lambda", "csx")
first_top2 = set(sobol[sobol["output"] == "zeta_low"].nlargest(2, "ST")["parameter"])
first_rule = first_top2 == {"csy", "kncsx"}
pd.DataFrame({"statement": ["csx has the largest ST of std_lambda (Third Condition)",
                            "csy and kncsx have the two largest ST of zeta_low (First Condition)"],
              "holds": [csx_rank_lambda == 1, first_rule],
              "detail": [f"csx rank {csx_rank_lambda}", f"top two: {sorted(first_top2)}"]})

# %% [markdown]
# ## 2 · Reduced vs full std($\zeta_{par}$) on a subset
# The same designs (the first `check_n_designs` of a random DOE sample) with the GSA's and
# the MOO's reduced samples against the paper's 1000; verdicts compared at the Table 1
# maximum and at the Second Condition's.

# %%
check_designs = doe.sample(check_n, params["gsa_seed"])
cut = (thresholds["std_par"].max, [c for c in conditions if c.index == "std_par"][0].max)
checks = {}
for n_red in sorted({gsa_np, moo_np}):
    frame, summary = gsa.compare_std_par_samples(check_designs, n_red, base_settings.n_par, thresholds=cut)
    checks[n_red] = (frame, summary)
    fig = plots_beyond.std_par_check(frame, n_red, base_settings.n_par, cut)
    plots.finish(fig, out.figures, f"fig_beyond_std_par_check_{n_red}")
pd.DataFrame({n: s for n, (_, s) in checks.items()})

# %% [markdown]
# ## 3 · NSGA-II vs DOE on the same evaluation budget
# Each run evaluates `pop_size × n_gen` designs.  Both use the same Evaluator settings
# (std($\zeta_{par}$) with `moo_std_par_samples` perturbations, exact early rejection) and
# the sequential evaluation of Fig. 2 (std($\zeta_{par}$) only for designs that pass the
# three cheaper ranges), so eigen-solves are comparable too.

# %%
moo_settings = dataclasses.replace(base_settings, n_par=moo_np)
ev_moo = evaluator(settings=moo_settings)
runs = {}
seconds = {}
for s in moo_seed_list:
    t = time.time()
    r = moo.run_nsga2(gens, pop, s, evaluator=ev_moo)
    seconds[f"NSGA-II seed {s}"] = time.time() - t
    assert r.n_evaluations == budget, (r.n_evaluations, budget)
    runs[f"NSGA-II seed {s}"] = r.history
for s in doe_seed_list:
    t = time.time()
    runs[f"DOE seed {s}"] = moo.run_doe(budget, s, settings=moo_settings)
    seconds[f"DOE seed {s}"] = time.time() - t
summary_rows = []
for label, h in runs.items():
    summary_rows.append({"run": label, "evaluations": len(h), "eigen_solves": int(h["n_solves"].sum()),
                         "distinct_feasible": int(moo.found_curve(h, None)["n_found"].iloc[-1]),
                         **{c.name: int(moo.found_curve(h, c)["n_found"].iloc[-1]) for c in conditions},
                         "seconds": round(seconds[label], 1)})
run_table = pd.DataFrame(summary_rows)
run_table

# %% [markdown]
# ### Evaluations to the first K designs of each condition
# K = the paper's counts (39, 49, 137 of 50,000) unless `ks` is given; a run that never
# gets there within the budget is "not reached".

# %%
curves, etk = {}, {}
for c, k in zip(conditions, k_list):
    curves[f"{c.name} (K = {k})"] = {label: moo.found_curve(h, c) for label, h in runs.items()}
    for label, h in runs.items():
        etk[(c.name, label)] = moo.evaluations_to_k(h, c, k)
fig = plots_beyond.found_curves(curves, {f"{c.name} (K = {k})": k for c, k in zip(conditions, k_list)})
plots.finish(fig, out.figures, "fig_beyond_evaluations_to_k")
method_of = lambda label: label.split(" seed")[0]
etk_summary = {}
for c in conditions:
    for m in ("NSGA-II", "DOE"):
        etk_summary[(c.name, m)] = moo.summarise_runs({l: etk[(c.name, l)] for l in runs if method_of(l) == m})
pd.DataFrame(etk_summary).T

# %% [markdown]
# ### Hypervolume of the feasible designs found so far
# Reference point: the Table 1 maxima of the three objectives ($\zeta_{norm} = -0.15$,
# std($\zeta_{par}$) = 0.045, std($\zeta_\lambda$) = 0.15); normalised by the volume of the
# Table 1 objective box (lower corner $-0.25$, 0, 0).

# %%
hv = {label: moo.hypervolume_curve(h, thresholds=thresholds) for label, h in runs.items()}
fig = plots_beyond.hypervolume_curves(hv)
plots.finish(fig, out.figures, "fig_beyond_hypervolume")
hv_final = {m: [float(hv[l]["hypervolume"].iloc[-1]) for l in runs if method_of(l) == m] for m in ("NSGA-II", "DOE")}
hv_final

# %% [markdown]
# ### Pareto front: NSGA-II's non-dominated designs and the DOE's feasible designs

# %%
ga_feasible = pd.concat([h[h["feasible"]] for l, h in runs.items() if method_of(l) == "NSGA-II"], ignore_index=True)
doe_feasible = pd.concat([h[h["feasible"]] for l, h in runs.items() if method_of(l) == "DOE"], ignore_index=True)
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
# ## Numbers for the manuscript

# %%
def etk_text(v):
    return "not reached" if not np.isfinite(v) else report.fmt(int(v))

W = {"First Condition": "First", "Second Condition": "Second", "Third Condition": "Third"}
M = {"NSGA-II": "Nsga", "DOE": "Doe"}
numbers = {
    "gsaN": report.fmt(gsa_n_), "gsaNDesigns": report.fmt(int(sobol.attrs["n_designs"])),
    "gsaSeed": report.fmt(params["gsa_seed"], thousands=False), "gsaStdParSamples": report.fmt(gsa_np),
    "gsaConfLevel": report.fmt(int(round(100 * sobol.attrs["conf_level"]))) + r"\,\%",
    "gsaResamples": report.fmt(params["gsa_resamples"]),
    "gsaCsxRankStdLambda": report.fmt(csx_rank_lambda),
    "gsaCsxTopStdLambda": report.fmt(bool(csx_rank_lambda == 1)),
    "gsaFirstRuleTopTwo": report.fmt(bool(first_rule)),
    **{report.macro_key("gsaTop", r["output"]): report.PARAM_TEX[r["parameter"]] for _, r in top.iterrows()},
    **{report.macro_key("gsaTopClear", r["output"]): report.fmt(bool(r["clear"])) for _, r in top.iterrows()},
}
for _, r in sobol.iterrows():
    for col, src in (("SOne", "S1"), ("SOneConf", "S1_conf"), ("ST", "ST"), ("STConf", "ST_conf")):
        numbers[report.macro_key("sobol", col, r["output"], r["parameter"])] = report.fmt(r[src], 3)
for n_red, (_, s) in checks.items():
    tags = (["Gsa"] if n_red == gsa_np else []) + (["Moo"] if n_red == moo_np else [])
    for tag in tags:
        numbers.update({
            report.macro_key("check", tag, "Samples"): report.fmt(s["reduced"]),
            report.macro_key("check", tag, "Spearman"): report.fmt(s["spearman"], 3),
            report.macro_key("check", tag, "MaxAbsDiff"): report.fmt(s["max_abs_diff"], 4),
            report.macro_key("check", tag, "RelRmse"): report.fmt(100 * s["rel_rmse"], 1) + r"\,\%",
            report.macro_key("check", tag, "AgreeMax"): report.fmt(100 * s[f"agreement_{cut[0]:g}"], 0) + r"\,\%",
            report.macro_key("check", tag, "AgreeSecond"): report.fmt(100 * s[f"agreement_{cut[1]:g}"], 0) + r"\,\%",
        })
numbers.update({"checkNDesigns": report.fmt(check_n), "checkFullSamples": report.fmt(base_settings.n_par)})
numbers.update({
    "mooBudget": report.fmt(budget), "mooPopSize": report.fmt(pop), "mooNGen": report.fmt(gens),
    "mooStdParSamples": report.fmt(moo_np), "mooNSeeds": report.fmt(len(moo_seed_list)),
    "doeNSeeds": report.fmt(len(doe_seed_list)),
    "mooSeeds": ", ".join(str(s) for s in moo_seed_list), "doeSeeds": ", ".join(str(s) for s in doe_seed_list),
    "mooHvRefZetaNorm": report.fmt(thresholds["zeta_norm"].max, 2), "mooHvRefStdPar": report.fmt(thresholds["std_par"].max, 3),
    "mooHvRefStdLambda": report.fmt(thresholds["std_lambda"].max, 2),
    "mooGaFrontSize": report.fmt(len(ga_front)), "mooDoeFrontSize": report.fmt(len(doe_front)),
})
for c, k in zip(conditions, k_list):
    numbers[report.macro_key("mooK", W[c.name])] = report.fmt(k)
    for m in ("NSGA-II", "DOE"):
        s = etk_summary[(c.name, m)]
        labels = [l for l in runs if method_of(l) == m]
        numbers[report.macro_key("evalsToK", W[c.name], M[m])] = etk_text(s["median"])
        numbers[report.macro_key("reachedK", W[c.name], M[m])] = f"{s['n_reached']} of {s['n_runs']}"
        found = [int(moo.found_curve(runs[l], c)["n_found"].iloc[-1]) for l in labels]
        numbers[report.macro_key("found", W[c.name], M[m])] = report.fmt(int(np.median(found)))
for m in ("NSGA-II", "DOE"):
    labels = [l for l in runs if method_of(l) == m]
    numbers[report.macro_key("foundFeasible", M[m])] = report.fmt(int(np.median(
        [moo.found_curve(runs[l], None)["n_found"].iloc[-1] for l in labels])))
    numbers[report.macro_key("solves", M[m])] = report.fmt(int(np.median([runs[l]["n_solves"].sum() for l in labels])))
    numbers[report.macro_key("hv", M[m])] = report.fmt(float(np.median(hv_final[m])), 3)
dist = match["distance"].set_index("parameter")
numbers.update({
    "matchTvMax": report.fmt(float(dist["tv_distance"].max()), 2),
    "matchTvMaxParam": report.PARAM_TEX[dist["tv_distance"].idxmax()],
    "matchTvMean": report.fmt(float(dist["tv_distance"].mean()), 2),
    "matchSameMode": report.fmt(int((dist["doe_mode"] == dist["ga_mode"]).sum())),
    "matchNSignificant": report.fmt(len(sig)),
    "matchSameSign": report.fmt(int(sig["same_sign"].sum())),
    "matchNDoe": report.fmt(int(match["n"].set_index("set").loc["doe", "n_designs"])),
    "matchNGa": report.fmt(int(match["n"].set_index("set").loc["ga", "n_designs"])),
    "thirdCsxMinDoe": report.fmt(100 * third_doe, 0) + r"\,\%" if n_third_doe else "n/a",
    "thirdCsxMinNsga": report.fmt(100 * third_ga, 0) + r"\,\%" if n_third_ga else "n/a",
    "thirdNDoe": report.fmt(n_third_doe), "thirdNNsga": report.fmt(n_third_ga),
})
report.write_tex(out.tables, "beyond_evals_to_k", report.latex_table(
    ["Condition", "K", "NSGA-II: evaluations to K (median)", "reached", "DOE: evaluations to K (median)", "reached"],
    [[c.name, report.fmt(k), numbers[report.macro_key("evalsToK", W[c.name], "Nsga")],
      numbers[report.macro_key("reachedK", W[c.name], "Nsga")], numbers[report.macro_key("evalsToK", W[c.name], "Doe")],
      numbers[report.macro_key("reachedK", W[c.name], "Doe")]] for c, k in zip(conditions, k_list)],
    "lrrrrr", caption=f"Evaluations needed to find the first K distinct designs of each Section 3.2 condition, "
                      f"NSGA-II (seeds {numbers['mooSeeds']}) and random DOE (seeds {numbers['doeSeeds']}), "
                      f"budget {numbers['mooBudget']} designs per run.", label="tab:beyond-evals-to-k"))
report.update_numbers(out.generated, "05", numbers)
out.check([f"figures/{f}.{e}" for f in ("fig_beyond_sobol", "fig_beyond_evaluations_to_k", "fig_beyond_hypervolume",
                                        "fig_beyond_pareto", "fig_beyond_interval_shares") for e in ("pdf", "png")]
          + ["tables/beyond_evals_to_k.tex", "generated/numbers.tex"])
print(f"notebook 05: {time.time() - _t0:.0f} s, {len(numbers)} macros")
numbers
