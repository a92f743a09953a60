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
# configuration, so it runs once per configuration (`robusthunt.report.cached_search`).

# %%
import pandas as pd

from robusthunt import doe, plots, report
from robusthunt.designspace import load_design_space
from robusthunt.thresholds import load_thresholds

plots.use_style()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).  None = the value of data/ (thresholds.csv, Table 1).
quick = False            # True: a small search of quick_n_sets designs (unless n_sets is given)
output_dir = "paper"     # figures/, tables/, generated/ below this folder
results_dir = None       # cache of design searches; None: data/results
n_sets = None            # designs drawn; None: 50,000 as in the paper (quick_n_sets when quick)
quick_n_sets = 600
seed = 2023              # seed of the random designs
method = "random"        # "random" (the paper's), "lhs" or "sobol"
workers = None           # numba threads; None: all cores
progress = True          # progress bar of the search
zeta_low_min = None      # Table 1 thresholds [-]
zeta_low_max = None
zeta_norm_min = None
zeta_norm_max = None
std_par_max = None
std_lambda_max = None

# %%
params = report.check_parameters(globals(), "02_design_process", before=_before)
out = report.OutputFolders(params["output_dir"])
thresholds = report.search_thresholds(params)
n = report.effective_n_sets(params)
report.parameter_table(params)

# %% [markdown]
# ## Table 1 — indices, conditions, thresholds

# %%
report.write_tex(out.tables, "table1", report.table1_tex(thresholds, paper=load_thresholds()))
thresholds.table()

# %% [markdown]
# ## Table 2 — ranges and intervals of the design parameters

# %%
space = load_design_space()
report.write_tex(out.tables, "table2", report.table2_tex(space))
space.table()

# %% [markdown]
# ## The design search (Fig. 2)
# Designs are drawn uniformly in the Table 2 box; ζ_low and ζ_norm (one eigen-solve each)
# go first, then std(ζ_λ) (26 solves) and std(ζ_par) (1000 solves).  The set of passing
# designs does not depend on that order.

# %%
search = report.cached_search(n, params["seed"], thresholds, params["results_dir"], method=params["method"],
                              workers=params["workers"], progress=params["progress"])
df = search.results
stages = doe.stage_counts(df)
print(f"{search.source}: {search.path}")
print(f"{len(df)} designs, {int(df['passed'].sum())} pass all four indices")
stages

# %%
report.write_tex(out.tables, "stages", report.stages_tex(stages, thresholds))
fig = plots.search_funnel(stages, n_sets=len(df))
plots.finish(fig, out.figures, "fig02_stages")

# %%
elapsed = search.elapsed_s
numbers = {
    "nSets": report.fmt(len(df)),
    "searchSeed": report.fmt(int(search.config["seed"]), thousands=False),
    "samplingMethod": report.tex_escape(search.config["method"]),
    "nPassed": report.fmt(int(df["passed"].sum())),
    "passPercent": report.fmt(100 * df["passed"].mean(), 1),
    "paperNSets": report.fmt(report.PAPER_N_SETS),
    "quickRun": "yes" if len(df) < report.PAPER_N_SETS else "no",
    "searchMinutes": report.fmt(elapsed / 60, 1),
    "searchSource": report.tex_escape(search.source),
    "searchKey": report.tex_escape(search.path.stem),
    "runNote": (rf"\textbf{{Quick build:}} this document was built from a reduced design search of {report.fmt(len(df))} "
                rf"designs instead of the paper's {report.fmt(report.PAPER_N_SETS)}; counts are compared per design drawn."
                if len(df) < report.PAPER_N_SETS else ""),
    **{report.macro_key("reached", s): report.fmt(int(r)) for s, r in zip(stages["stage"], stages["reached"])},
    **{report.macro_key("passedAt", s): report.fmt(int(p)) for s, p in zip(stages["stage"], stages["passed"])},
    **report.threshold_macros(thresholds),
    **report.index_settings_macros(),
}
report.update_numbers(out.generated, "02", numbers)
out.check(["tables/table1.tex", "tables/table2.tex", "tables/stages.tex", "figures/fig02_stages.pdf",
           "figures/fig02_stages.png", "generated/numbers.tex"])
numbers
