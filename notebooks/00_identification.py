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
# The paper prints the vehicle (Appendix Table 1) but not everything the model needs:
# heights, the yaw-damper lever arm, damper counts, the direction of the rotating arm, how
# the hunting mode is picked, how the two robustness indices are sampled.  Three models are
# selectable by name (`--model`, the notebooks' `model_name`); each is described below from
# its own files (its rule, its sampling of the indices), after the parameters.
#
# Every identification follows one protocol:
#
# 1. the candidates and their physical ranges were written down first
#    (`robusthunt/data/models/physical/model_candidates.toml`, `robusthunt/data/models/identified/model_candidates.toml`);
# 2. every published fact is catalogued with its role (`data/evidence.toml`): the Table 3
#    values and the statement that s1–s6 pass Table 1 and their own condition are **fit**
#    evidence; the three counts, the matching rules of Sections 3.1–3.5 and the statements
#    of Sections 4–5 are **hold-out** evidence, which never chooses a value;
# 3. every combination of the discrete candidates is searched on the grid of the continuous
#    ones; as the loss jumps where the picked mode switches family, the refinement is
#    derivative-free (bounded Powell), restarted from the best grid point of each of the
#    `refine_restarts` best discrete combinations (`robusthunt.identification.identify`);
# 4. leave-one-set-out cross-validation repeats the whole choice on five sets and predicts
#    the sixth; a value is adopted only if, for every index, the left-out error is within
#    `cv_ratio_max` (`data/evidence.toml`) times the in-sample error **and** no worse than
#    the unfitted model's.
#
# The results are cached (`data/generated/physical/identification.json`, `data/generated/identified/identification.json`;
# recomputed when the candidates, the fit evidence or the unfitted model change:
# `robusthunt --model physical identify --force`).

# %%
import pandas as pd

from robusthunt import paths
from robusthunt.analysis import models
from robusthunt.analysis.indices import load_index_settings
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.identification import checks, held_refit, identify
from robusthunt.paper import display, held_text, latex, outputs, plots, plots_identify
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
display.models_markdown({name: models.load(name) for name in ("physical", "identified", "handbook")})

# %% [markdown]
# ## The evidence and its roles

# %%
display.Table(evidence.groupby(["role", "kind"]).size().rename("facts").reset_index(),
              "The published facts of data/evidence.toml by role and kind.")

# %% [markdown]
# ## The hunting-mode rule, checked on a population before any fit
# (The default model's rule is derived before the fit, notebook 01; its independent check by the
# mode families is there too.  The check below counts frame shares only.)
# Each model's rule over random designs of the Table 2 box at every condition the
# indices use (`data/population.toml`, `data/population_designs.csv`): frame modes
# (frame kinetic-energy share at least `frame_mode_share`) reported as hunting, and the
# largest share of picks and of designs whose pick changes when a threshold of the rule
# moves by `move` toward or away from the modes it separates (limit: `max_changed` of the
# designs; all three in `[criteria]` of `data/population.toml`).

# %%
pop = {m: population.model_report(m) for m in ("handbook", "identified", "physical")}
display.Table(tables.population(pop), "Each model's hunting rule on the population.", index=True)

# %% [markdown]
# ## The adopted model (physical): the candidates and their fit loss
# For each discrete alternative: the least fit loss with it fixed, everything else free.

# %%
cand_table, tex = tables.candidates(phys, paper_counts)
latex.write_tex(out.tables, "ident_candidates", tex)
display.Table(cand_table, "Adopted model: each discrete alternative and the least fit loss with it fixed.")

# %%
chosen, tex = tables.chosen(phys)
latex.write_tex(out.tables, "ident_chosen", tex)
display.Table(chosen, "Adopted model: the identified values beside their priors.")

# %%
fig = plots_identify.identification_profiles(phys)
_ = plots.finish(fig, out.figures, "ident_profiles")

# %% [markdown]
# ## Table 3: unfitted, identified and cross-validated
# In sample: the identified model; leave-one-set-out: each set predicted by the model
# identified on the other sets; unfitted: the handbook values with the same rule and
# conventions.  The verdict of each index is *predictive* when the left-out error is within
# `cv_ratio_max` times the in-sample error and no worse than the unfitted model's.

# %%
mae, tex = tables.table3(phys, acc["table3_mae_max"], prior_label="unfitted model")
latex.write_tex(out.tables, "ident_table3", tex)
display.Table(mae, "Table 3 mean absolute error per index (-).", digits=3, index=True)

# %%
display.Table(tables.predictive(phys), "Cross-validation verdict per index (MAE, -).", digits=3, index=True)

# %% [markdown]
# Set by set: each set's left-out error against the unfitted model's and the naive predictor's (the
# mean of the other sets' published values).  An index is *predictive* only when it also beats the
# unfitted model in enough sets (`[prediction_report]` of `data/evidence.toml`); otherwise it is
# reported as *not shown predictive*, whatever its mean.

# %%
latex.write_tex(out.tables, "ident_prediction", check_tables.prediction_tex(phys))
display.Table(check_tables.prediction_summary(phys), "Leave one set out against the unfitted model and the "
              "naive predictor, per index (MAE, -).", digits=3, index=True)

# %%
display.Table(check_tables.prediction_per_set(phys), "Each set's absolute error (-): left out, unfitted, naive.",
              digits=3, index=True)

# %%
display.Table(tables.set_verdicts(phys), "The typical sets: Table 1 and their own condition.", index=True)

# %% [markdown]
# ### Where the typical sets miss, against the model's own error
# Every miss of Table 1 or of a set's own condition, how far beyond the bound it lies, the
# model's Table 3 MAE for that index and, for std(ζ_par), the sampling standard error of a
# standard deviation estimated from its perturbations.  A miss smaller than both is within
# what the model and the sampling can resolve; the paper prints these values to two decimals.

# %%
phys_misses = tables.misses(phys, evidence, load_thresholds(), load_conditions(),
                            load_index_settings(paths.PHYSICAL / "index_settings.toml").n_par)
display.Table(phys_misses, "Every miss of a bound by a typical set, against the model's error (-).", digits=4)

# %% [markdown]
# The fit screens std(ζ_par) on its first perturbations (`screen_n_par` of the candidates file);
# the indices above use all of them.  With the chosen values, the screened and the full
# std(ζ_par) of each set, and how many sets pass Table 1 with each: where a set lies within the
# screen's sampling error of the bound, the two disagree.  The grid's own record
# (`grid_passing`) gives the least loss with at least k sets passing (screened).

# %%
phys_screen = checks.screen_against_full(phys, paths.PHYSICAL / "model_candidates.toml")
display.Table(check_tables.screen(phys_screen, phys, load_thresholds()["std_par"].max),
              "std(ζ_par) of each set, screened and full (-), and the sets passing Table 1.", index=True)

# %%
display.Table(check_tables.grid_passing(phys), "The grid's least loss with at least k sets passing.", index=True)

# %% [markdown]
# A check, not part of the fit: the chosen continuous values refined again on the full
# perturbation sample, the discrete values and the loss (fit evidence only) unchanged
# (`checks.cached_full_sample_refinement`, cached beside the result).  Whether the screen or
# the evidence decides how many sets pass Table 1.

# %%
phys_full = checks.cached_full_sample_refinement("physical")
display.Table(check_tables.full_sample(phys_full), "The chosen values refined on the full sample.", index=True)

# %% [markdown]
# ### The held heights, justified by their profiles
# Each height one at a time over its physical range, the other values as identified: the
# loss gained by fitting it (kept − least) against the indistinguishability threshold
# (profile_delta · s²).  *Justified* means the evidence cannot tell the handbook value from the
# best one in the range, so fitting it would fit noise.

# %%
display.Table(tables.held_verdicts(phys), "The held heights (m) and their profile gains.", index=True)

# %% [markdown]
# A height whose profile does not justify holding it is refitted here together with the
# continuous values, from the identified ones, with the fit's own loss and optimiser
# (`held_refit.cached_held_refit`, a check cached beside the result; it never chooses).  Where
# it lands at an end of its range that no source declares a physical limit, it stays held.

# %%
phys_held = held_refit.cached_held_refit("physical")
display.Table(held_text.refit_table(phys, phys_held), "The unjustified heights refitted with the continuous values.",
              index=True)

# %%
display.Table(tables.folds(phys), "The values identified with each set left out.")

# %% [markdown]
# ## The first identification (model `identified`), kept beside it
# Its rule picks by the wheelset share alone and reports frame roll modes as hunting (the
# population table above); its fit does not predict std(ζ_λ) and std(ζ_par).  It stays
# selectable and is reported here and in the manuscript's appendix, never adopted.  Its
# candidates carry a small hold-out screening (counts scaled to the paper's sample),
# shown and never used to choose; the paper's counts are 39, 49 and 137.

# %%
display.Table(tables.candidates(result, paper_counts)[0],
              "First identification: each discrete alternative, its fit loss and its hold-out screening (designs).")

# %%
display.Table(tables.predictive(result), "First identification: cross-validation verdict per index (MAE, -).",
              digits=3, index=True)

# %%
hold = tables.holdout(result, paper_counts)
display.Table(hold, "First identification: designs passing, scaled to the paper's sample (designs).", index=True)

# %%
display.Table(tables.three_models(result, phys, acc["table3_mae_max"]),
              "Table 3 MAE of the three models (-).", digits=3, index=True)

# %%
numbers = tables.macros(result, phys, pop, cands.settings, evidence, acc, hold, phys_misses, phys_screen,
                        phys_full, phys_held)
latex.update_numbers(out.generated, "00", numbers)
out.check(outputs.files("00_identification"))
display.macros_line(numbers, out.generated, "00")

# %% [markdown]
# ## Summary
# What the identification adopted and how well it predicts, from the tables above.

# %%
display.identification_summary(phys, cand_table)
