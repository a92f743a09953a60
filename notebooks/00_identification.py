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
# the hunting mode is picked, how the two robustness indices are sampled.  Three models are
# selectable by name (`--model`, the notebooks' `model_name`):
#
# * **physical** (the default, `robusthunt/data/models/physical/`): the hunting-mode rule is fixed by the
#   physics *before any fit* — the wheelsets take part (kinetic-energy share ≥ 0.02) **and**
#   the bogie frames carry at most 0.8 of the mode's energy, so a frame roll mode is never
#   called hunting; the sampling conventions are read from the text (26 conicities, ddof 1);
#   the vehicle values the paper leaves out are identified under these constraints;
# * **identified** (`robusthunt/data/models/identified/vehicle.toml`, …): the first identification, whose rule looks at
#   the wheelset share alone (fitted to 0.02) and whose std(ζ_λ) grid was fitted;
# * **handbook** (`robusthunt/data/models/handbook/`): nothing fitted.
#
# Every identification follows one protocol:
#
# 1. the candidates and their physical ranges were written down first
#    (`robusthunt/data/models/physical/model_candidates.toml`, `robusthunt/data/models/identified/model_candidates.toml`);
# 2. every published fact is catalogued with its role (`data/evidence.toml`): the 24 Table 3
#    values and the statement that s1–s6 pass Table 1 and their own condition are **fit**
#    evidence; the three counts, the matching rules of Sections 3.1–3.5 and the statements
#    of Sections 4–5 are **hold-out** evidence, which never chooses a value;
# 3. every combination of the discrete candidates is searched on the grid of the continuous
#    ones, the best is refined with bounded `scipy.optimize` (`robusthunt.identification.identify`);
# 4. leave-one-set-out cross-validation repeats the whole choice on five sets and predicts
#    the sixth; a value is adopted only if, for every index, the left-out error is within
#    1.5× the in-sample error **and** no worse than the unfitted model's.
#
# The results are cached (`data/generated/physical/identification.json`, `data/generated/identified/identification.json`;
# recomputed when the candidates, the fit evidence or the unfitted model change:
# `robusthunt --model physical identify --force`).

# %%
import pandas as pd

from robusthunt import paths
from robusthunt.analysis.indices import load_index_settings
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.identification import checks, identify
from robusthunt.paper import display, latex, outputs, plots, plots_identify
from robusthunt.paper import identification as tables
from robusthunt.paper import identification_checks as check_tables
from robusthunt.paper import params as parameters
from robusthunt.search import population

plots.use_style()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).
quick = False                  # no effect: the identifications are cached
output_dir = "paper"           # figures/, tables/, generated/ below this folder
force = False                  # True: run the first identification again even if its cache is current

# %%
params = parameters.check_parameters(globals(), "00_identification", before=_before)
out = parameters.OutputFolders(params["output_dir"])
phys = identify.load_result(paths.generated("physical") / "identification.json")
result = identify.cached_identification(force=params["force"], progress=False)
cands = identify.load_candidates()
evidence = identify.load_evidence()
acc = identify.acceptance()
paper_counts = pd.read_csv(paths.PAPER_COUNTS, comment="#")["count"].tolist()
for name, r in (("physical", phys), ("identified", result)):
    print(f"{name}: identification key {r['key']}: {r['n_combinations']} discrete combinations x "
          f"{r['n_grid_points']} grid points, {r['seconds']:.0f} s")

# %% [markdown]
# ## The evidence and its roles

# %%
evidence.groupby(["role", "kind"]).size().rename("facts").to_frame()

# %% [markdown]
# ## The hunting-mode rule, checked on a population before any fit
# Each model's rule over 2,000 random designs of the Table 2 box at every condition the
# indices use (`data/population.toml`, `data/population_designs.csv`): frame modes
# (frame kinetic-energy share ≥ 0.9) reported as hunting, and the largest share of picks and
# of designs whose pick changes when a threshold of the rule moves by 10 % toward or away
# from the modes it separates (limit: 2 % of the designs).

# %%
pop = {m: population.model_report(m) for m in ("handbook", "identified", "physical")}
tables.population(pop)

# %% [markdown]
# ## The adopted model (physical): the candidates and their fit loss
# For each discrete alternative: the least fit loss with it fixed, everything else free.

# %%
cand_table, tex = tables.candidates(phys, paper_counts)
latex.write_tex(out.tables, "ident_candidates", tex)
cand_table.round(1)

# %%
chosen, tex = tables.chosen(phys)
latex.write_tex(out.tables, "ident_chosen", tex)
chosen

# %%
fig = plots_identify.identification_profiles(phys)
plots.finish(fig, out.figures, "ident_profiles")

# %% [markdown]
# ## Table 3: unfitted, identified and cross-validated
# In sample: the identified model; leave-one-set-out: each set predicted by the model
# identified on the other five; unfitted: the handbook values with the same rule and
# conventions.  The verdict of each index is *predictive* when the left-out error is within
# 1.5× the in-sample error and no worse than the unfitted model's.

# %%
mae, tex = tables.table3(phys, acc["table3_mae_max"], prior_label="unfitted model")
latex.write_tex(out.tables, "ident_table3", tex)
mae

# %%
tables.predictive(phys)

# %%
tables.set_verdicts(phys)

# %% [markdown]
# ### Where the typical sets miss, against the model's own error
# Every miss of Table 1 or of a set's own condition, how far beyond the bound it lies, the
# model's Table 3 MAE for that index and, for std(ζ_par), the sampling standard error of a
# standard deviation estimated from its perturbations.  A miss smaller than both is within
# what the model and the sampling can resolve; the paper prints these values to two decimals.

# %%
phys_misses = tables.misses(phys, evidence, load_thresholds(), load_conditions(),
                            load_index_settings(paths.PHYSICAL / "index_settings.toml").n_par)
phys_misses.round(4)

# %% [markdown]
# The fit screens std(ζ_par) on its first perturbations (`screen_n_par` of the candidates file);
# the indices above use all of them.  With the chosen values, the screened and the full
# std(ζ_par) of each set, and how many sets pass Table 1 with each: where a set lies within the
# screen's sampling error of the bound, the two disagree.  The grid's own record
# (`grid_passing`) gives the least loss with at least k sets passing (screened).

# %%
phys_screen = checks.screen_against_full(phys, paths.PHYSICAL / "model_candidates.toml")
check_tables.screen(phys_screen, phys, load_thresholds()["std_par"].max).round(4)

# %%
check_tables.grid_passing(phys).round(1)

# %% [markdown]
# A check, not part of the fit: the chosen continuous values refined again on the full
# perturbation sample, the discrete values and the loss (fit evidence only) unchanged
# (`checks.cached_full_sample_refinement`, cached beside the result).  Whether the screen or
# the evidence decides how many sets pass Table 1.

# %%
phys_full = checks.cached_full_sample_refinement("physical")
check_tables.full_sample(phys_full).round(4)

# %% [markdown]
# ### The held heights, justified by their profiles
# Each height one at a time over its physical range, the other values as identified: the
# loss gained by fitting it (kept − least) against the indistinguishability threshold
# (profile_delta · s²).  *Justified* means the evidence cannot tell the handbook value from the
# best one in the range, so fitting it would fit noise.

# %%
tables.held_verdicts(phys)

# %%
tables.folds(phys)

# %% [markdown]
# ## The first identification (model `identified`), kept beside it
# Its rule picks by the wheelset share alone and reports frame roll modes as hunting (the
# population table above); its fit does not predict std(ζ_λ) and std(ζ_par).  It stays
# selectable and is reported here and in the manuscript's appendix, never adopted.  Its
# candidates carry a small hold-out screening (1,000 designs, counts scaled to 50,000),
# shown and never used to choose; the paper's counts are 39, 49 and 137.

# %%
tables.candidates(result, paper_counts)[0].round(1)

# %%
tables.predictive(result)

# %%
hold = tables.holdout(result, paper_counts)
hold

# %%
tables.three_models(result, phys, acc["table3_mae_max"]).round(4)

# %%
numbers = tables.macros(result, phys, pop, cands.settings, evidence, acc, hold, phys_misses, phys_screen,
                        phys_full)
latex.update_numbers(out.generated, "00", numbers)
out.check(outputs.files("00_identification"))
display.macros_line(numbers, out.generated, "00")
