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
# # 4 · Stability analysis of the typical sets s1–s6 (Section 4)
#
# The six typical parameter sets of Table 3 (the published values): our four indices
# beside the published ones, their linear critical speeds, root loci over speed (Fig. 11)
# and over conicity (Fig. 12), and contours of the hunting ζ over speed × conicity
# (Fig. 13).  The statements of Section 4 and of the conclusions are then checked on
# these results (`robusthunt.paper.rules`: each with the paper's statement, our evidence and the verdict).

# %% tags=["remove-input"]
import pandas as pd
from IPython.display import display

from robusthunt.analysis import assumptions as sensitivity
from robusthunt.analysis import models, table3
from robusthunt.paper import cache, latex, macros, outputs, plots, plots_stability, scorecard, tables, typical_sets
from robusthunt.paper import display as show
from robusthunt.paper import params as parameters
from robusthunt.paper import rules as rulebook
from robusthunt.paper.claims_files import write as write_claims

plots.use_style()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).  None = the value of robusthunt/data/paper/thresholds.csv (Table 1).
quick = False                  # True: coarser grid for the contour maps
output_dir = "paper"           # figures/, tables/, generated/ below this folder
model_name = "physical"        # "physical" (robusthunt/data/models/physical/, the default), "identified" (robusthunt/data/models/identified/vehicle.toml) or "handbook"
zeta_low_min = None            # Table 1 thresholds [-] (to mark which sets pass)
zeta_low_max = None
zeta_norm_min = None
zeta_norm_max = None
std_par_max = None
std_lambda_max = None
locus_conicity = 0.17          # Fig. 11: conicity of the speed root loci [-] (not stated in the paper)
locus_speed_min_kmh = 20.0     # Fig. 11: 40 speeds from 20 to 800 km/h
locus_speed_max_kmh = 800.0
locus_n_speeds = 40
locus_speed_kmh = 350.0        # Fig. 12: speed of the conicity root loci [km/h]
locus_conicity_min = 0.02      # Fig. 12: 25 conicities from 0.02 to 0.5
locus_conicity_max = 0.5
locus_n_conicities = 25
map_speed_min_kmh = 100.0      # Fig. 13: speed axis [km/h] (not stated in the paper)
map_speed_max_kmh = 600.0
map_n_speeds = 26
map_conicity_min = 0.02        # Fig. 13: conicity axis [-]
map_conicity_max = 0.5
map_n_conicities = 25
critical_conicities = [0.05, 0.17, 0.30]   # conicities of the critical-speed table (Appendix Table 1)
f_max_hz = 15.0                # highest frequency drawn in the root loci [Hz]

# %% tags=["remove-input"]
params = parameters.check_parameters(globals(), "04_stability_analysis", before=_before)
setup = parameters.model_setup(params)       # the model (vehicle, rule, settings) every call below is given
out = parameters.OutputFolders(params["output_dir"])
thresholds = parameters.search_thresholds(params, setup.thresholds)
sizes = typical_sets.stability_sizes(params, setup.settings.n_par)   # quick mode: robusthunt/data/paper/search.toml
grid = typical_sets.grids(params, sizes["map_n_speeds"], sizes["map_n_conicities"])
show.parameters_markdown(params, globals())

# %% [markdown]
# ## Table 3 — the typical sets and their indices
# The published indices of s1–s6 (`robusthunt/data/paper/table3.csv`) beside ours, computed for the
# published parameters; then the verdict of each value (tolerances of
# `data/verdict_criteria.toml`) and the mean absolute difference per index.

# %%
published = table3.load_published()
sets = [str(s) for s in published["set"]]
designs = table3.designs(published)
ours = cache.cached_table3(published, setup)   # computed once, then read (robusthunt.paper.cache)
frame = table3.compare(ours, published)
latex.write_tex(out.tables, "table3", tables.table3_tex(published, ours))
latex.write_tex(out.tables, "repro_table3", tables.table3_report_tex(frame))
mae = table3.mae(frame)
display(show.Table(show.table3_frame(frame), "Table 3: the paper's indices of s1–s6 and ours.", digits=3, index=True))
display(show.Table(show.table3_verdicts(frame), "The verdict of each Table 3 value.", index=True))
show.Table(mae.rename("mean |ours − paper| (-)").reset_index(), "Mean absolute difference per index.", digits=3)

# %% [markdown]
# ## How much Table 3 depends on single unstated values
# Each variant of `data/sensitivity.toml` changes one value the paper does not give, starting
# from the model in use; the mean absolute difference from the published Table 3 is
# recomputed for each.  This is a one-at-a-time view only: the values are chosen by the
# identification (notebook 00), which searches every combination of its candidates on the
# fit evidence.  Quick runs use fewer perturbations for std(ζ_par) (`[quick_stability]` of
# `robusthunt/data/paper/search.toml`, which also gives their coarser grid of Fig. 13).

# %%
sens = sensitivity.assumption_sensitivity(typical_sets.sensitivity_setup(setup, sizes["sensitivity_n_par"]))
latex.write_tex(out.tables, "repro_sensitivity", tables.sensitivity_tex(sens))
show.Table(sens, "Table 3 MAE per index with one unstated value changed (-).", digits=3)

# %% [markdown]
# ## Critical speeds
# The lowest speed at which the hunting mode (and, separately, any mode) becomes unstable,
# scanned over the speed range of the root loci (`locus_speed_min_kmh` to `locus_speed_max_kmh`;
# the paper gives no critical speeds).

# %%
lam_norm = thresholds["zeta_norm"].conicity          # the critical speeds quoted in the text are at this conicity
crit = typical_sets.critical_speeds(sets, designs, [*params["critical_conicities"], lam_norm], setup)
latex.write_tex(out.tables, "critical_speeds", tables.critical_speeds_tex(crit))
show.Table(crit, "Critical speeds (km/h) at each conicity (-); ∞: stable over the whole scan.", digits=0,
           index=True)

# %% [markdown]
# ## Fig. 11 — root loci over speed; Fig. 12 — over conicity

# %%
speed_loci, conicity_loci = typical_sets.root_loci(sets, designs, grid, setup)
fig = plots_stability.root_loci(typical_sets.by_symbol(speed_loci), "speed_kmh", marker="+", f_max_hz=params["f_max_hz"])
plots.finish(fig, out.figures, "fig11_root_loci_speed")
fig = plots_stability.root_loci(typical_sets.by_symbol(conicity_loci), "conicity", marker="o",
                      f_max_hz=params["f_max_hz"])
_ = plots.finish(fig, out.figures, "fig12_root_loci_conicity")

# %% [markdown]
# ## Fig. 13 — the hunting ζ over speed and conicity

# %%
maps = typical_sets.zeta_maps(sets, designs, grid, setup)
fig = plots_stability.zeta_contours(typical_sets.by_symbol(maps), grid.map_speeds_kmh, grid.map_conicities)
_ = plots.finish(fig, out.figures, "fig13_zeta_contours")

# %% [markdown]
# ## Reproduction: the statements of Section 4 and the conclusions

# %%
rules = rulebook.rule_checks_sets(ours, published, thresholds, speed_loci, conicity_loci, maps, grid.map_speeds_kmh,
                                  grid.map_conicities, setup)
latex.write_tex(out.tables, "repro_rules_sets", tables.rules_report_tex(
    rules, "Statements of Section 4 and of the conclusions checked on the typical sets.", "tab:repro-rules-sets"))
show.checks_table(rules, "The statements of Section 4 and of the conclusions checked on the typical sets.")

# %% [markdown]
# ## The other models beside it
# The same indices and statements with every other named model (`robusthunt.analysis.models`: the
# handbook model of `robusthunt/data/models/handbook/` and the first identification of `data/`, beside the
# default, physical one), on the same grids; the reproduction report sets them side by side.

# %%
other = models.other(setup.name)
beside = {name: typical_sets.model_statements(models.load(name), published, thresholds, grid)
          for name in models.names() if name != setup.name}
alt_ours, alt_rules = beside[other].ours, beside[other].rules
alt_mae = table3.mae(table3.compare(alt_ours, published))
side = pd.DataFrame({"the paper states": [r.statement for r in rules], setup.name: [r.verdict for r in rules],
                     **{n: [r.verdict for r in b.rules] for n, b in beside.items()}})
show.Table(side, "The verdict of each statement with each model.")

# %% [markdown]
# ## The scorecard
# Every table, figure, count, rule and statement of the paper: our artefact, its verdict and the role of
# its evidence (`robusthunt.paper.scorecard`; Section 3 recomputed from the stored search, else "not recorded").

# %%
stored = scorecard.stored_search(*parameters.stored_search_size(params), thresholds, setup=setup)
card = scorecard.build(frame, ours, rules, *(scorecard.search_verdicts(stored) if stored is not None else (None, None)),
                       setup=setup)
scorecard.write(out.root, card)
show.scorecard_table(card, "The scorecard: every item of the paper, our result and its verdict.")

# %% tags=["remove-input"]
numbers = macros.stability_macros(ours=ours, mae=mae, frame=frame, critical=crit, critical_conicity=lam_norm,
                                  rules=rules, n_passing=typical_sets.n_passing(ours, thresholds), model=setup.name,
                                  other=other, alt_mae=alt_mae, alt_rules=alt_rules,
                                  alt_n_passing=beside[other].n_passing, params=params,
                                  map_speeds_kmh=grid.map_speeds_kmh, map_conicities=grid.map_conicities,
                                  model_rules={setup.name: rules, **{n: b.rules for n, b in beside.items()}})
latex.update_numbers(out.generated, "04", numbers)
write_claims(out.generated)   # the abstract's and Conclusions' claims, from the verdicts written so far
out.check(outputs.files("04_stability_analysis"))
show.macros_line(numbers, out.generated, "04")

# %% [markdown]
# ## Summary
# What agrees with the paper and what does not: the values of Table 3 and the statements
# of Section 4, with the model in use and with the other model.

# %%
show.summary_markdown({"Table 3 values": show.verdicts_of(frame),
                       f"Statements of Section 4 ({setup.name} model)": show.statement_verdicts(rules),
                       f"Statements of Section 4 ({other} model)": show.statement_verdicts(alt_rules)},
                      [show.difference_note(f"Mean |ours - paper| of Table 3 per index ({setup.name} model)", mae),
                       show.difference_note(f"Mean |ours - paper| of Table 3 per index ({other} model)", alt_mae)])
