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
# # 2 · Robust stability indices and the design search (Sections 2.2–2.3)
#
# Table 1 (the four indices, where they are computed, their thresholds), Table 2 (the
# ranges and five intervals of the six suspension parameters), and the design search of
# Fig. 2: N random designs, each index computed only for the designs that passed the
# previous ones.  The search is cached in `data/results/` under a key of its
# configuration, so it runs once per configuration (`robusthunt.paper.cache.cached_search`).

# %% tags=["remove-input"]
from robusthunt.analysis.designspace import load_design_space
from robusthunt.analysis.thresholds import load_thresholds
from robusthunt.paper import cache, latex, macros, outputs, plots, tables
from robusthunt.paper import display as show
from robusthunt.paper import params as parameters
from robusthunt.search import discrete

plots.use_style()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).  None = the value of data/ (thresholds.csv, Table 1).
quick = False            # True: a small search of quick_n_sets designs (unless n_sets is given)
output_dir = "paper"     # figures/, tables/, generated/ below this folder
model_name = "physical"        # "physical" (robusthunt/data/models/physical/, the default), "identified" (robusthunt/data/models/identified/vehicle.toml) or "handbook"
results_dir = None       # cache of design searches; None: data/results
n_sets = None            # designs drawn; None: the paper's (robusthunt/data/paper/search.toml), quick_n_sets when quick
quick_n_sets = None      # designs of a quick run; None: robusthunt/data/paper/search.toml
seed = None              # seed of the random designs; None: robusthunt/data/paper/search.toml
method = "random"        # "random" (the paper's), "lhs" or "sobol"
workers = None           # numba threads; None: all cores
progress = True          # progress bar of the search
allow_new_search = False  # True: run a new paper-size search when no stored one answers (half an hour or more)
zeta_low_min = None      # Table 1 thresholds [-]
zeta_low_max = None
zeta_norm_min = None
zeta_norm_max = None
std_par_max = None
std_lambda_max = None

# %% tags=["remove-input"]
params = parameters.check_parameters(globals(), "02_design_process", before=_before)
setup = parameters.model_setup(params)       # the model (vehicle, rule, settings) every call below is given
out = parameters.OutputFolders(params["output_dir"])
thresholds = parameters.search_thresholds(params, setup.thresholds)
n = parameters.effective_n_sets(params)
show.parameters_markdown(params, globals())

# %% [markdown]
# ## Table 1 — indices, conditions, thresholds
# The published thresholds (`robusthunt/data/paper/thresholds.csv`) beside the ones this run uses (they
# differ only where a parameter changed them).

# %%
paper_thresholds = load_thresholds()
latex.write_tex(out.tables, "table1", tables.table1_tex(thresholds, paper=paper_thresholds))
threshold_table = show.thresholds_frame(thresholds, paper_thresholds)
show.Table(threshold_table, "Table 1: the paper's thresholds and this run's.")

# %% [markdown]
# ## Table 2 — ranges and intervals of the design parameters

# %%
space = load_design_space()
latex.write_tex(out.tables, "table2", tables.table2_tex(space))
show.Table(space.table(), "Table 2: the five intervals of each design parameter.", index=True)

# %% [markdown]
# ## The design search (Fig. 2)
# Designs are drawn uniformly in the Table 2 box; ζ_low and ζ_norm (one eigen-solve each)
# go first, then std(ζ_λ) (one per conicity) and std(ζ_par) (one per perturbation).  The set of passing
# designs does not depend on that order.

# %%
search = cache.cached_search(n, params["seed"], thresholds, params["results_dir"], method=params["method"],
                              workers=params["workers"], progress=params["progress"], setup=setup)
df = search.results
stages = discrete.stage_counts(df)
print(f"{search.source}: {search.path.name}")
display(show.Table(show.search_size_frame(len(df), parameters.PAPER_N_SETS, int(df["passed"].sum())),
                   "Designs drawn and passing."))
show.Table(stages, "The search stage by stage (designs).")

# %%
latex.write_tex(out.tables, "stages", tables.stages_tex(stages, thresholds))
fig = plots.search_funnel(stages, n_sets=len(df))
_ = plots.finish(fig, out.figures, "fig02_stages")

# %% tags=["remove-input"]
numbers = macros.search_macros(search, stages, thresholds, setup.settings, parameters.PAPER_N_SETS)
latex.update_numbers(out.generated, "02", numbers)
out.check(outputs.files("02_design_process"))
show.macros_line(numbers, out.generated, "02")

# %% [markdown]
# ## Summary
# Which Table 1 thresholds and which sample size are the paper's.

# %%
show.search_summary(threshold_table, len(df), parameters.PAPER_N_SETS, int(df["passed"].sum()))
