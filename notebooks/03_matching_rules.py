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
# # 3 · The matching rules of the suspension parameters (Section 3)
#
# From the designs that pass all four thresholds of Table 1: their normalised values and
# discrete polylines (Fig. 3), counts per pair of parameter intervals (Figs. 4, 5), the
# three single-index conditions of Section 3.2 (Fig. 6) and the designs of each (Figs.
# 7–9, 10).  Each matching rule the paper states is then checked on our designs
# (`robusthunt.paper.rules`: each rule with its statement, our evidence and the verdict).
#
# The search itself is the cached one of notebook 02 (same parameters → same cache file).
# Narrower thresholds than a stored run are answered from it without recomputation.

# %% tags=["remove-input"]
import pandas as pd
from IPython.display import Markdown, display

from robusthunt import forensics, names
from robusthunt.analysis import models, table3, verdicts
from robusthunt.analysis.designspace import load_design_space
from robusthunt.analysis.thresholds import load_conditions
from robusthunt.paper import (
    cache,
    forensics_tex,
    latex,
    macros,
    outputs,
    plots,
    side_by_side,
    tables,
    typical_sets,
)
from robusthunt.paper import display as show
from robusthunt.paper import params as parameters
from robusthunt.paper import rules as rulebook
from robusthunt.search import discrete

plots.use_style()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).  None = the value of data/ (thresholds.csv, single_index_conditions.csv).
quick = False            # True: a small search of quick_n_sets designs (unless n_sets is given)
output_dir = "paper"     # figures/, tables/, generated/ below this folder
model_name = "physical"        # "physical" (robusthunt/data/models/physical/, the default), "identified" (robusthunt/data/models/identified/vehicle.toml) or "handbook"
results_dir = None       # cache of design searches; None: data/results
n_sets = None            # designs drawn; None: the paper's (robusthunt/data/paper/search.toml), quick_n_sets when quick
quick_n_sets = None      # designs of a quick run; None: robusthunt/data/paper/search.toml
seed = None              # seed of the random designs; None: robusthunt/data/paper/search.toml
method = "random"
workers = None
progress = True
allow_new_search = False  # True: run a new paper-size search when no stored one answers (half an hour or more)
zeta_low_min = None      # Table 1 thresholds [-]
zeta_low_max = None
zeta_norm_min = None
zeta_norm_max = None
std_par_max = None
std_lambda_max = None
cond1_zeta_low_min = None    # First Condition (Section 3.3); paper: zeta_low in [-0.40, -0.25]
cond1_zeta_low_max = None
cond2_std_par_max = None     # Second Condition (3.4); paper: std_par at most 0.035
cond3_std_lambda_max = None  # Third Condition (3.5); paper: std_lambda at most 0.055

# %% tags=["remove-input"]
params = parameters.check_parameters(globals(), "03_matching_rules", before=_before)
setup = parameters.model_setup(params)       # the model (vehicle, rule, settings) every call below is given
out = parameters.OutputFolders(params["output_dir"])
thresholds = parameters.search_thresholds(params, setup.thresholds)
conditions = parameters.condition_list(params)
n = parameters.effective_n_sets(params)
show.parameters_markdown(params, globals())

# %%
search = cache.cached_search(n, params["seed"], thresholds, params["results_dir"], method=params["method"],
                              workers=params["workers"], progress=params["progress"], setup=setup)
passed = search.passed
space = load_design_space()
cols = list(names.PARAMETER_NAMES)
published = table3.load_published()
pub_norm = {s: space.normalise(published.loc[i, cols].to_numpy(float)) for i, s in enumerate(published["set"])}
print(f"{search.source}: {search.path.name}; {len(passed):,} of {len(search.results):,} designs pass Table 1")

# %% [markdown]
# ## 3.1 Design results and discretisation — Figs. 3, 4, 5

# %%
poly = discrete.polylines(passed, space)
fig = plots.design_results(space.normalise(passed[cols].to_numpy(float)), poly, colour=passed["zeta_norm"].to_numpy(),
                           colour_label=f"{names.INDEX_TEX['zeta_norm']} (-)")
plots.finish(fig, out.figures, "fig03_design_results")
latex.write_tex(out.tables, "polylines", tables.polylines_tex(poly, top=10))
show.Table(poly.head(10), "The ten most frequent discrete polylines of the passing designs (interval 1–5 of "
           "each parameter, Table 2).", digits={"share": 4})

# %%
fig = plots.bar3d_counts(rulebook.interval_counts(passed, "kpx", "csx", "kncsx", space), "kpx", "csx", "kncsx")
plots.finish(fig, out.figures, "fig04_kpx_csx_kncsx")
fig = plots.bar3d_counts(rulebook.interval_counts(passed, "kpx", "kpy", "csy", space), "kpx", "kpy", "csy")
_ = plots.finish(fig, out.figures, "fig05_kpx_kpy_csy")

# %% [markdown]
# ## 3.2 Single-index analysis — Fig. 6

# %%
groups = rulebook.condition_groups(passed, conditions)
labels = {c.number: macros.condition_word(c) for c in conditions}
fig = plots.index_boxplots({"Table 1": passed, **{labels[k]: g for k, g in groups.items()}},
                           thresholds={i: (thresholds[i].min, thresholds[i].max) for i in names.INDEX_NAMES})
plots.finish(fig, out.figures, "fig06_index_boxplots")
show.Table(pd.DataFrame({labels[k]: g[list(names.INDEX_NAMES)].median() for k, g in groups.items()}),
           "Median of each index in each condition (-).", digits=3, index=True)

# %% [markdown]
# ## 3.3–3.5 Designs of each condition — Figs. 7, 8, 9 and 10
# The black lines are the paper's typical sets picked from each condition (Table 3:
# s1, s2 from the First, s3, s4 from the Second, s5, s6 from the Third).

# %%
picked = typical_sets.sets_by_condition(forensics.set_conditions())   # data/evidence.toml
for k, name in ((1, "fig07_first_condition"), (2, "fig08_second_condition"), (3, "fig09_third_condition")):
    g = groups[k]
    c = conditions[k - 1]
    fig = plots.condition_designs(space.normalise(g[cols].to_numpy(float)).reshape(-1, 6),
                                  discrete.bins(g, space).to_numpy(), {f"{s} (paper)": pub_norm[s] for s in picked[k]},
                                  title=f"{c.name}, {plots.INDEX_SYMBOLS[c.index]}")
    plots.finish(fig, out.figures, name)
fig = plots.bar3d_counts(rulebook.interval_counts(groups[3], "kpx", "csy", "kncsx", space), "kpx", "csy", "kncsx")
_ = plots.finish(fig, out.figures, "fig10_third_kpx_csy_kncsx")

# %% [markdown]
# ## Reproduction: counts and matching rules
# The paper's counts of designs per condition (`robusthunt/data/paper/counts.csv`) beside ours, ours
# scaled to the paper's number of designs drawn; the condition bounds of this run beside
# the paper's (`robusthunt/data/paper/single_index_conditions.csv`); then each matching rule the paper
# states, checked on our designs.

# %%
paper_counts = discrete.load_paper_counts()
count_rows = verdicts.count_rows(conditions, groups, len(search.results), paper_counts)
latex.write_tex(out.tables, "repro_counts", tables.counts_report_tex(count_rows))
rules = rulebook.rule_checks_search(passed, conditions, space)
latex.write_tex(out.tables, "repro_rules_search", tables.rules_report_tex(
    rules, "Matching rules of Section 3 checked on our passing designs.", "tab:repro-rules-search"))
display(show.Table(show.conditions_frame(conditions, load_conditions()), "The condition bounds: the paper's and "
                   "this run's."))
display(show.Table(show.counts_frame(count_rows, parameters.PAPER_N_SETS), "Designs per condition: the paper's count "
                   "and ours."))
show.checks_table(rules, "The matching rules of Section 3 checked on our passing designs.")

# %% [markdown]
# ## Count forensics
# Why our counts differ from the paper's, computed from the search results and the model in
# use (`robusthunt.forensics`).  Two tables: the filter stage by stage, and per condition what
# would give the paper's count (its bound, an offset of its index and what that offset does
# to Table 3, distinct discrete polylines, the sample size the count implies).  The plot: one
# shared extra tightening of the other thresholds, the count it leaves and the typical sets
# still passing.  Then the conclusions, each drawn from the analysis (which also holds the
# positions of s1–s6 among the passing designs and every order of the stages: the fields
# `positions` and `orders` of `robusthunt.forensics.Forensics`).  The counts
# stay hold-out evidence: judged here, never used to choose anything.  A design stops at the
# first stage it fails, so a `std_par` that stopped early is a lower bound (counted).

# %%
ours = cache.cached_table3(published, setup)   # computed once, then read (robusthunt.paper.cache)
fx = forensics.analyse(search.results, ours, published, thresholds, conditions, paper_counts,
                       order=search.config["order"], n_par=search.config["index_settings"]["n_par"], space=space)
for name, text in forensics_tex.tables(fx, thresholds).items():
    latex.write_tex(out.tables, name, text)
latex.update_numbers(out.generated, "forensics", forensics_tex.macros(fx))
display(*show.forensics_tables(fx))
show.show_tightening(fx)

# %%
display(Markdown("\n".join(f"- {s}" for s in fx.conclusion["sentences"])))

# %% tags=["remove-input"]
numbers = {**macros.matching_macros(passed, poly, conditions, count_rows, rules, models.handbook_record()),
           **side_by_side.compared_macros(thresholds, conditions, space)}
latex.update_numbers(out.generated, "03", numbers)
out.check(outputs.files("03_matching_rules"))
show.macros_line(numbers, out.generated, "03")

# %% [markdown]
# ## Summary
# What agrees with the paper and what does not: the counts per condition and the matching
# rules of Section 3, from the verdicts above.

# %%
show.summary_markdown({"Counts per single-index condition": show.verdicts_of(count_rows),
                       "Matching rules of Section 3": show.statement_verdicts(rules)})
