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
# these results (`robusthunt.report.rule_checks_sets`).

# %%
import numpy as np
import pandas as pd

import robusthunt as rh
from robusthunt import paths, plots, report, stability, units
from robusthunt.tables import read_csv
from robusthunt.thresholds import load_thresholds

plots.use_style()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).  None = the value of data/thresholds.csv (Table 1).
quick = False                  # True: coarser grid for the contour maps
output_dir = "paper"           # figures/, tables/, generated/ below this folder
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

# %%
params = report.check_parameters(globals(), "04_stability_analysis", before=_before)
out = report.OutputFolders(params["output_dir"])
thresholds = report.search_thresholds(params)
report.parameter_table(params)

# %% [markdown]
# ## Table 3 — the typical sets and their indices

# %%
cols = list(units.DESIGN_COLUMNS)
published = read_csv(paths.PAPER_TABLE3, ["set", *cols, *report.INDEX_NAMES])
sets = [str(s) for s in published["set"]]
designs = published[cols].to_numpy(float)
ours = rh.robust_indices(designs, thresholds=thresholds, index=sets)
frame = report.table3_frame(ours, published)
report.write_tex(out.tables, "table3", report.table3_tex(published, ours))
report.write_tex(out.tables, "repro_table3", report.table3_report_tex(frame))
mae = frame.assign(abs_diff=frame["difference"].abs()).groupby("index", sort=False)["abs_diff"].mean()
display(ours.round(3))
mae

# %% [markdown]
# ## How much Table 3 depends on the assumed values
# Each variant of `data/sensitivity.toml` changes one value the paper does not give; the
# mean absolute difference from the published Table 3 is recomputed for each.  The adopted
# values stay those of `data/vehicle.toml` (choosing the variant that fits best would be
# fitting to the published numbers).  Quick runs use 100 perturbations for std(ζ_par).

# %%
from robusthunt import sensitivity
from robusthunt.indices import load_index_settings
import dataclasses
sens_settings = load_index_settings()
if params["quick"]:
    sens_settings = dataclasses.replace(sens_settings, n_par=100)
sens = sensitivity.assumption_sensitivity(settings=sens_settings)
report.write_tex(out.tables, "repro_sensitivity", report.latex_table(
    ["Variant (one assumed value changed)", *[report.INDEX_TEX[i] for i in report.INDEX_NAMES]],
    [[report.tex_escape(r["variant"]), *[report.fmt(r[i], 3) for i in report.INDEX_NAMES]] for _, r in sens.iterrows()],
    "l" + "r" * len(report.INDEX_NAMES),
    caption="Mean absolute difference from the published Table 3 when one assumed value is changed "
            "(data/sensitivity.toml); the first row is the adopted model.",
    label="tab:sensitivity"))
sens.round(4)

# %% [markdown]
# ## Critical speeds
# The lowest speed at which the hunting mode (and, separately, any mode) becomes unstable,
# scanned from 20 to 800 km/h.

# %%
crit = {}
lam_norm = thresholds["zeta_norm"].conicity          # the critical speeds quoted in the text are at this conicity
for lam in sorted(set(params["critical_conicities"]) | {lam_norm}):
    crit[(lam, "hunting")] = rh.critical_speed(designs, lam, mode="hunting")
    crit[(lam, "any")] = rh.critical_speed(designs, lam, mode="any")
crit = pd.DataFrame(crit, index=sets)
report.write_tex(out.tables, "critical_speeds", report.critical_speeds_tex(crit))
crit.round(1)

# %% [markdown]
# ## Fig. 11 — root loci over speed; Fig. 12 — over conicity

# %%
speeds = np.linspace(params["locus_speed_min_kmh"], params["locus_speed_max_kmh"], params["locus_n_speeds"])
lams = np.linspace(params["locus_conicity_min"], params["locus_conicity_max"], params["locus_n_conicities"])
speed_loci = {s: stability.root_locus_speed(d, params["locus_conicity"], speeds) for s, d in zip(sets, designs)}
conicity_loci = {s: stability.root_locus_conicity(d, params["locus_speed_kmh"], lams) for s, d in zip(sets, designs)}
label = {s: f"$s_{s[1:]}$" for s in sets}
fig = plots.root_loci({label[s]: v for s, v in speed_loci.items()}, "speed_kmh", marker="+", f_max_hz=params["f_max_hz"])
plots.finish(fig, out.figures, "fig11_root_loci_speed")
fig = plots.root_loci({label[s]: v for s, v in conicity_loci.items()}, "conicity", marker="o", f_max_hz=params["f_max_hz"])
plots.finish(fig, out.figures, "fig12_root_loci_conicity")

# %% [markdown]
# ## Fig. 13 — the hunting ζ over speed and conicity

# %%
n_v, n_l = (11, 13) if params["quick"] else (params["map_n_speeds"], params["map_n_conicities"])
map_speeds = np.linspace(params["map_speed_min_kmh"], params["map_speed_max_kmh"], n_v)
map_lams = np.linspace(params["map_conicity_min"], params["map_conicity_max"], n_l)
maps = {s: stability.zeta_map(d, map_speeds, map_lams) for s, d in zip(sets, designs)}
fig = plots.zeta_contours({label[s]: z for s, z in maps.items()}, map_speeds, map_lams)
plots.finish(fig, out.figures, "fig13_zeta_contours")

# %% [markdown]
# ## Reproduction: the statements of Section 4 and the conclusions

# %%
rules = report.rule_checks_sets(ours, published, thresholds, speed_loci, conicity_loci, maps, map_speeds, map_lams)
report.write_tex(out.tables, "repro_rules_sets", report.rules_report_tex(
    rules, "Statements of Section 4 and of the conclusions checked on the typical sets.", "tab:repro-rules-sets"))
pd.DataFrame([r.__dict__ for r in rules])[["key", "where", "verdict"]]

# %%
vc_rules = report.verdict_counts(r.verdict for r in rules)
vc_values = report.verdict_counts(frame["verdict"])
numbers = {
    **{report.macro_key("ours", i, s): report.fmt(ours.loc[s, i], 3) for s in sets for i in report.INDEX_NAMES},
    **{report.macro_key("mae", i): report.fmt(mae[i], 3) for i in report.INDEX_NAMES},
    **{report.macro_key("tol", i): report.fmt(report.TABLE3_TOLERANCE[i], 2) for i in report.INDEX_NAMES},
    **{report.macro_key("crit", "hunting", s): report.fmt(crit.loc[s, (lam_norm, "hunting")], 0) for s in sets},
    "critConicity": report.fmt(lam_norm, 2),
    "fMaxHz": report.fmt(params["f_max_hz"], 0),
    "nValues": report.fmt(len(frame)),
    "nValuesReproduced": report.fmt(vc_values[report.REPRODUCED]),
    "nValuesPartly": report.fmt(vc_values[report.PARTLY]),
    "nValuesNot": report.fmt(vc_values[report.NOT]),
    "nRulesSets": report.fmt(len(rules)),
    "nRulesSetsReproduced": report.fmt(vc_rules[report.REPRODUCED]),
    "nRulesSetsPartly": report.fmt(vc_rules[report.PARTLY]),
    "nRulesSetsNot": report.fmt(vc_rules[report.NOT]),
    "nSetsPassing": report.fmt(sum(all(thresholds[i].passes([ours.loc[s, i]])[0] for i in report.INDEX_NAMES)
                                   for s in sets)),
    "locusConicity": report.fmt(params["locus_conicity"], 2),
    "locusSpeed": report.fmt(params["locus_speed_kmh"], 0),
    "locusNSpeeds": report.fmt(params["locus_n_speeds"]),
    "locusNConicities": report.fmt(params["locus_n_conicities"]),
    "locusSpeedRange": f"{params['locus_speed_min_kmh']:g}--{params['locus_speed_max_kmh']:g}",
    "locusConicityRange": f"{params['locus_conicity_min']:g}--{params['locus_conicity_max']:g}",
    "mapSpeedRange": f"{map_speeds[0]:g}--{map_speeds[-1]:g}",
    "mapConicityRange": f"{map_lams[0]:g}--{map_lams[-1]:g}",
    "mapGrid": rf"{n_v}\,$\times$\,{n_l}",
}
report.update_numbers(out.generated, "04", numbers)
out.check([f"figures/{f}.{e}" for f in ("fig11_root_loci_speed", "fig12_root_loci_conicity", "fig13_zeta_contours")
           for e in ("pdf", "png")]
          + ["tables/table3.tex", "tables/repro_table3.tex", "tables/critical_speeds.tex", "tables/repro_rules_sets.tex",
             "generated/numbers.tex"])
numbers
