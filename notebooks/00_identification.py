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
#    ones, the best is refined with bounded `scipy.optimize` (`robusthunt.identification.identify`);
# 4. leave-one-set-out cross-validation repeats the whole choice on five sets and predicts
#    the sixth.
#
# The result is cached in `data/identification.json` (recomputed when the candidates, the
# fit evidence or the handbook model change: `robusthunt identify --force`).

# %%
import pandas as pd

from robusthunt import paths
from robusthunt.analysis.indices import load_index_settings
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.identification import identify
from robusthunt.paper import display, latex, outputs, plots, plots_identify
from robusthunt.paper import identification as tables
from robusthunt.paper import params as parameters
from robusthunt.search import population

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
cand_table, tex = tables.candidates(result, paper_counts)
latex.write_tex(out.tables, "ident_candidates", tex)
cand_table.round(1)

# %% [markdown]
# ## The identified model

# %%
chosen, tex = tables.chosen(result)
latex.write_tex(out.tables, "ident_chosen", tex)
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
acc = identify.acceptance()
mae, tex = tables.table3(result, acc["table3_mae_max"])
latex.write_tex(out.tables, "ident_table3", tex)
mae

# %%
tables.set_verdicts(result)

# %% [markdown]
# ## Hold-out evidence before and after (screening)
# The small search for the handbook and the identified model; the paper-size search of
# the identified model (notebooks 02, 03 and the reproduction report) is the real judge.

# %%
hold = tables.holdout(result, paper_counts)
hold

# %% [markdown]
# ## The heights, held at their handbook values
# One at a time over their range, at the identified model (screening loss).  They are not
# fitted: 36 fit facts cannot carry more free values.

# %%
tables.held(result).round(1)

# %%
tables.folds(result)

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
tables.population(pop)

# %%
phys = identify.load_result(paths.PHYSICAL / "identification.json")
tables.predictive(phys)

# %%
tables.three_models(result, phys, acc["table3_mae_max"]).round(4)

# %% [markdown]
# ### Where the physical model's typical sets miss, against its own error
# Every miss of Table 1 or of a set's own condition, how far beyond the bound it lies, the
# model's Table 3 MAE for that index and, for std(ζ_par), the sampling standard error of a
# standard deviation estimated from its perturbations.  A miss smaller than both is within
# what the model and the sampling can resolve; the paper prints these values to two decimals.

# %%
tables.misses(phys, evidence, load_thresholds(), load_conditions(),
              load_index_settings(paths.PHYSICAL / "index_settings.toml").n_par).round(4)

# %% [markdown]
# ### The physical model's held heights, justified by their profiles
# Each height one at a time over its physical range, the other values as identified: the
# loss gained by fitting it (kept − least) against the indistinguishability threshold
# (profile_delta · s²).  *Justified* means the evidence cannot tell the handbook value from the
# best one in the range, so fitting it would fit noise.

# %%
tables.held_verdicts(phys)

# %%
numbers = tables.macros(result, phys, pop, cands.settings, evidence, acc, hold)
latex.update_numbers(out.generated, "00", numbers)
out.check(outputs.files("00_identification"))
display.macros_line(numbers, out.generated, "00")
