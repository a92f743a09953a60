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
# # 1 · The vehicle model (Section 2.1)
#
# The paper's car is a linear lateral model: four wheelsets (lateral, yaw),
# two bogie frames and the carbody (lateral, yaw, roll), and the series nodes of the
# Maxwell yaw dampers and secondary lateral dampers.  This notebook lists the coordinates,
# writes Appendix Table 1 together with every value we had to assume, and shows the modes
# of one nominal design with their kinetic-energy shares — the basis of the hunting-mode
# rule used everywhere else.
#
# Everything is computed by the package (`robusthunt.model.car`, `robusthunt.model.statespace`,
# `robusthunt.model.modes`); this notebook only calls it and writes tables, figures and the
# numbers quoted in `paper/main.tex`.

# %% tags=["remove-input"]
import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from robusthunt.analysis.designspace import load_design_space
from robusthunt.forensics import rule_derivation
from robusthunt.model import car, modes, statespace, units, vehicle
from robusthunt.paper import display as show
from robusthunt.paper import (
    families_tables,
    latex,
    outputs,
    plots,
    plots_model,
    plots_stability,
    readings_tables,
    tables,
)
from robusthunt.paper import params as parameters

plots.use_style()
_before = set(globals())

# %% tags=["parameters"]
# Parameters (papermill).  Defaults reproduce the paper's set-up.
quick = False                 # no effect here (nothing expensive); kept for a uniform interface
output_dir = "paper"          # figures/, tables/, generated/ are written below this folder
model_name = "physical"        # "physical" (robusthunt/data/models/physical/, the default), "identified" (robusthunt/data/models/identified/vehicle.toml) or "handbook"
nominal_design = None         # 6 values (kpx, kpy [kN/mm], csx, csy [kN s/m], kncsx, kncsy [kN/mm]); None: centre of Table 2
nominal_speed_kmh = 350.0     # speed of the modal analysis [km/h]
nominal_conicity = 0.17       # equivalent conicity of the modal analysis [-]

# %% tags=["remove-input"]
params = parameters.check_parameters(globals(), "01_vehicle_model", before=_before)
setup = parameters.model_setup(params)       # the model (vehicle, rule, settings) every call below is given
out = parameters.OutputFolders(params["output_dir"])
show.parameters_markdown(params, globals())

# %% [markdown]
# ## Coordinates
# The body coordinates and one massless node per Maxwell damper; the paper's Eq. (3) is
# written for the coordinates as second-order ones.

# %%
veh = setup.vehicle
mdl = car.build_model(veh)
parts = statespace.system_parts(veh)
dofs = pd.DataFrame({"coordinate": list(mdl.dof_names) + list(mdl.node_names),
                     "kind": ["body"] * mdl.ndof + ["Maxwell damper node"] * len(mdl.node_names),
                     "group": list(mdl.group) + ["damper"] * len(mdl.node_names)})
display(show.coordinates_markdown(mdl, parts))
show.Table(dofs, "The coordinates of the model.")

# %% [markdown]
# ## The model drawn (the paper's Fig. 1)
# The seven bodies and every suspension element, placed from the model itself: each element
# records the point where it acts and the two bodies it connects, and its direction is the
# one whose elongation at that point gives the element's row of the matrices
# (`robusthunt.paper.plots_model`).

# %%
layout = plots_model.model_layout(setup, mdl)
fig = plots_model.model_figure(layout)
plots.finish(fig, out.figures, "fig01_model")
show.Table(pd.DataFrame([{"kind": e.kind, "direction": e.direction} for e in layout.elements])
           .groupby(["kind", "direction"]).size().rename("elements").reset_index(), "The suspension elements drawn.")

# %% [markdown]
# ## Appendix Table 1, our assumptions and the identified values
# The paper's values (the `[paper]` section of the model's `vehicle.toml`, in the paper's units) beside the values
# our model uses, then the values the paper does not give: handbook values (`[assumed]`,
# each with its reason and source) and values identified from the paper's evidence
# (`[identified]`, notebook 00).  Which printed values the model changes, and why, is said
# below the table, from the table.

# %%
paper_rows = vehicle.paper_table(veh.source)
assumed_rows = vehicle.assumed_table(veh.source)
identified_rows = vehicle.identified_table(veh.source)
latex.write_tex(out.tables, "appendix_vehicle", tables.appendix_table_tex(paper_rows, assumed_rows, identified_rows))
latex.write_tex(out.tables, "assumptions_model", tables.model_assumptions_tex(setup))
vehicle_table = show.vehicle_frame(paper_rows, setup)
display(show.Table(vehicle_table, "Appendix Table 1: the paper's values and those the model uses."))
display(show.vehicle_markdown(vehicle_table))
display(show.Table(pd.DataFrame(assumed_rows), "Values the paper does not give: handbook values."))
show.Table(show.identified_frame(identified_rows), "Values the paper does not give: identified (notebook 00).")

# %% [markdown]
# ## Modes of a nominal design
# Eigen-analysis of the state matrix A (Eq. 3) at the given speed and conicity:
# damped frequency, ζ = Re(s)/|s| and the share of kinetic energy in the wheelsets,
# frames and carbody of every oscillatory mode.  The hunting mode is picked by the rule of
# the model's `hunting_rule.toml`, stated below from that file.

# %%
space = load_design_space()
design = np.array(params["nominal_design"] if params["nominal_design"] is not None
                  else 0.5 * (space.lower + space.upper))
rule = setup.rule
A = statespace.state_matrix_for(parts, units.design_to_si(design), float(units.kmh_to_ms(params["nominal_speed_kmh"])),
                                params["nominal_conicity"])
m = modes.modes(A, mdl, rule)
table = tables.modes_frame(m)
table_shown = table[table["freq_hz"] <= 30].sort_values("freq_hz").reset_index(drop=True)
latex.write_tex(out.tables, "modes_nominal", tables.modes_tex(table_shown, design, params["nominal_speed_kmh"],
                                                              params["nominal_conicity"]))
fig = plots_stability.mode_shares(table_shown, title=f"nominal design at {params['nominal_speed_kmh']:g} km/h, "
                        f"conicity {params['nominal_conicity']:g}")
plots.finish(fig, out.figures, "fig_modes_nominal")
display(Markdown(f"The hunting mode: {show.rule_text(rule)} (`{setup.name}` model)."))
show.Table(table_shown, "The oscillatory modes of the nominal design (frequency in Hz, ζ and shares -).")

# %% [markdown]
# ## Which family the rule picks, over a population
# The families report of the default model (`robusthunt.forensics.families_report`, shipped in
# `data/generated/`): random designs of the Table 2 box at every condition the indices use, each
# picked mode classified by its own eigenvector (energy shares, the frame's motion relative to its
# wheelsets, the Klingel ratio), with thresholds derived from the fitted model's own population,
# not the rule's (which come from the model before its fit).  ζ_low follows carbody hunting; ζ_norm and std(ζ_λ) mix carbody and bogie hunting,
# and many designs switch family across the conicities of std(ζ_λ) (the numbers: the table below
# and the manuscript's Section 2.1).

# %% [markdown]
# ## How the rule was derived
# Every value of the default model's rule is computed, none chosen
# (`robusthunt.forensics.rule_derivation`, inputs and reasons in `data/rule_derivation.toml`):
# the band's top from the physics (Klingel's kinematic frequency), the two thresholds as the gaps
# (antimodes) of the frames' relative energy and of the wheelset share over the modes of the
# physical model *before its fit* (every identification candidate at its prior), so that no fitted
# value enters the rule.  The table gives the record of the generated derivation.

# %%
derived = rule_derivation.load_derived()
show.Table(families_tables.derivation_frame(derived), f"The rule's values and how each is derived "
           f"({derived['n_designs']:,} designs, {derived['n_conditions']} conditions, {derived['n_modes']:,} modes).")

# %%
fam = families_tables.load()
latex.write_tex(out.tables, "families", families_tables.table_tex(fam))
show.Table(families_tables.conditions_frame(fam), f"The family of the pick per condition ({fam['model']} model, "
           f"{fam['n_designs']:,} designs; shares -).")

# %% [markdown]
# ## The conventions the paper leaves open, read several ways
# The readings report of the default model (`robusthunt.forensics.readings_report`, written by
# `python -m robusthunt.cli.readings`, shipped in `data/generated/`): each row changes one convention
# the paper does not fix (`data/readings.toml`, each reading with its reason): std(ζ_λ) over the
# tracked branch of ζ_norm's mode instead of the envelope of the rule's picks, the wheelset threshold
# over its plausible range, no frame criterion, a coarser conicity grid, normal instead of uniform
# factors for std(ζ_par).  Columns: the mean absolute difference from the published Table 3 per index,
# the typical sets passing Table 1, and on one common sample of the paper-size search's designs the
# designs passing Table 1 and the First / Second / Third condition counts.  The table reports; it
# chooses no reading.

# %%
readings = readings_tables.load()
latex.write_tex(out.tables, "readings", readings_tables.table_tex(readings))
show.Table(readings_tables.narrow_frame(readings), f"Each reading of an open convention ({readings['model']} model, "
           f"{readings['n_designs']:,} designs of the paper-size search; MAE of each index -).")

# %% tags=["remove-input"]
hunt = table[table["hunting"]].iloc[0] if table["hunting"].any() else None
th = setup.thresholds
numbers = {
    **families_tables.macros(fam, (th["zeta_low"].speed_kmh, th["zeta_low"].conicity),
                             (th["zeta_norm"].speed_kmh, th["zeta_norm"].conicity)),
    **families_tables.derivation_macros(derived),
    **readings_tables.macros(readings),
    "nCoordinates": latex.fmt(len(dofs)),
    "nBodyCoordinates": latex.fmt(mdl.ndof),
    "nDamperNodes": latex.fmt(len(mdl.node_names)),
    "nElements": latex.fmt(len(layout.elements)),
    "nStates": latex.fmt(parts.nstate),
    "nAssumed": latex.fmt(len(assumed_rows)),
    "nIdentified": latex.fmt(len(identified_rows)),
    "nominalSpeed": latex.fmt(params["nominal_speed_kmh"], 0),
    "nominalConicity": latex.fmt(params["nominal_conicity"], 2),
    "nominalDesign": ", ".join(f"{x:g}" for x in design),
    "nominalHuntingFreq": latex.fmt(hunt["freq_hz"], 2) if hunt is not None else "n/a",
    "nominalHuntingZeta": latex.fmt(hunt["zeta"], 3) if hunt is not None else "n/a",
    "nominalHuntingWheelsetShare": latex.fmt(hunt["share_wheelset"], 2) if hunt is not None else "n/a",
    "nominalHuntingFrameShare": latex.fmt(hunt["share_frame"], 2) if hunt is not None else "n/a",
    "nModesShown": latex.fmt(len(table_shown)),
    "ruleFmin": latex.fmt(rule.f_min_hz, 1),
    "ruleFmax": latex.fmt(rule.f_max_hz, 1),
    "ruleShare": f"{rule.min_wheelset_share:.3g}",
    "ruleMaxFrame": latex.fmt(rule.max_frame_share, 2),
    "ruleMaxFrameRel": f"{rule.max_frame_relative:.3g}",
}
latex.update_numbers(out.generated, "01", numbers)
out.check(outputs.files("01_vehicle_model"))
show.macros_line(numbers, out.generated, "01")

# %% [markdown]
# ## Summary
# What agrees with the paper and what does not, from the tables above.

# %%
show.vehicle_summary(vehicle_table, len(assumed_rows), len(identified_rows), hunt)
