"""The LaTeX tables of the paper and of the reproduction report, from computed data.

Tables 1-3, Appendix Table 1 with the assumed values, the modes of the nominal design,
the stages of the search, the polylines, the critical speeds, and the reproduction
report (Table 3 values, condition counts, matching rules, sensitivity).  Each function
returns the LaTeX text; :func:`robusthunt.paper.latex.write_tex` writes it.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from .. import paths
from ..analysis.models import Setup
from ..analysis.thresholds import Thresholds
from ..analysis.verdicts import verdict_tex
from ..model import vehicle as vehicle_data
from ..names import INDEX_NAMES, INDEX_TEX, LEVELS, PARAMETER_NAMES, PARAMETER_TEX, UNIT_TEX
from .latex import breakable, fmt, latex_table, path_tex, tex_escape, threshold_text
from .tables_report import critical_speeds_tex, polylines_tex, sensitivity_tex  # noqa: F401 (part of this module)


def stages_tex(stages: pd.DataFrame, thresholds: Thresholds) -> str:
    """The sequential filter of Fig. 2: designs reaching and passing each stage.

    Parameters
    ----------
    stages : pd.DataFrame
        Stage counts (:func:`robusthunt.search.discrete.stage_counts`).
    thresholds : Thresholds
        Table 1 (the range of each stage).

    Returns
    -------
    str
        The LaTeX table.
    """
    rows = [[INDEX_TEX[r["stage"]], threshold_text(thresholds[r["stage"]].min, thresholds[r["stage"]].max),
             fmt(int(r["reached"])), fmt(int(r["passed"])), fmt(100 * r["pass_fraction"], 1)]
            for _, r in stages.iterrows()]
    return latex_table(["Stage (in order)", "Threshold", "Reached", "Passed", r"Passed (\%)"], rows, "llrrr",
                       caption="The sequential filter of the design search (Fig. 2): designs that reached and "
                       "passed each index, in the order they were computed.", label="tab:stages")


def table1_tex(thresholds: Thresholds, paper: Thresholds | None = None) -> str:
    """Table 1: the indices, their speed and conicity, and the thresholds used.

    If ``paper`` (the thresholds of ``data/``) is given and differs, it is shown beside.

    Parameters
    ----------
    thresholds : Thresholds
        The thresholds used.
    paper : Thresholds | None, default None
        The thresholds of ``data/``; ``None`` when they are the ones used.

    Returns
    -------
    str
        The LaTeX table.
    """
    rows = []
    differs = paper is not None and any((thresholds[i].min, thresholds[i].max) != (paper[i].min, paper[i].max)
                                        for i in INDEX_NAMES)
    for i in INDEX_NAMES:
        c = thresholds[i]
        row = [INDEX_TEX[i], fmt(c.speed_kmh, 0), fmt(c.conicity, 2), threshold_text(c.min, c.max)]
        if differs:
            row.append(threshold_text(paper[i].min, paper[i].max))
        row.append(tex_escape(c.description))
        rows.append(row)
    head = ["Index", r"$v$ (km/h)", r"$\lambda_e$", "Threshold"] + (["Paper"] if differs else []) + ["Description"]
    return latex_table(head, rows, "lrrl" + ("l" if differs else "") + "l",
                       caption="Robust stability indices, their calculation conditions and thresholds (Table 1).",
                       label="tab:indices")


def table2_tex(space) -> str:
    """Table 2: the five intervals of each design parameter.

    Parameters
    ----------
    space : DesignSpace
        Table 2.

    Returns
    -------
    str
        The LaTeX table.
    """
    head = ["$N$"] + [f"{PARAMETER_TEX[n]} ({UNIT_TEX.get(u, u)})" for n, u in zip(space.names, space.units)]
    rows = []
    for k in range(5):
        rows.append([f"{k + 1} ({LEVELS[k]})"]
                    + [f"{space.edges[p, k]:g}--{space.edges[p, k + 1]:g}" for p in range(6)])
    return latex_table(head, rows, "lrrrrrr", caption="Calculation range and discrete intervals of the six "
                       "suspension parameters (Table 2).", label="tab:space", size=r"\footnotesize")


def appendix_table_tex(paper_rows: Sequence[Mapping], assumed_rows: Sequence[Mapping],
                       identified_rows: Sequence[Mapping] = ()) -> str:
    """Appendix Table 1 (the printed vehicle values), every assumed value, every identified value.

    Parameters
    ----------
    paper_rows : Sequence[Mapping]
        Rows of :func:`robusthunt.model.vehicle.paper_table`.
    assumed_rows : Sequence[Mapping]
        Rows of :func:`robusthunt.model.vehicle.assumed_table`.
    identified_rows : Sequence[Mapping], default ()
        Rows of :func:`robusthunt.model.vehicle.identified_table`.

    Returns
    -------
    str
        The LaTeX (long)table.
    """
    rows = []
    for r in paper_rows:
        rows.append([tex_escape(r["name"]), f"{r['value']:g}", tex_escape(r["unit"]),
                     tex_escape(r.get("definition", "")),
                     "paper"])
    n_paper = len(rows)
    for r in assumed_rows:
        rows.append([tex_escape(r["name"]), f"{r['value']:g}", tex_escape(r["unit"]),
                     tex_escape(r.get("reason", "")) + r" \emph{Source:} " + breakable(r.get("source", "")),
                     r"\textbf{assumed}"])
    n_assumed = len(rows)
    for r in identified_rows:
        prior = r.get("prior", "")
        rows.append([tex_escape(r["name"]), f"{r['value']:g}", tex_escape(r["unit"]),
                     (f"handbook value {prior:g}" if isinstance(prior, (int, float)) else f"handbook value {prior}")
                     + _bound_note(r.get("at_bound"), r.get("physical_limit", ""))
                     + r"; \emph{Source:} " + breakable(r.get("source", "")), r"\textbf{identified}"])
    return latex_table(["Field", "Value", "Unit", "Definition / reason", "Origin"], rows,
                       r"l r l p{0.44\linewidth} l", caption="Vehicle model parameters: Appendix Table 1 of the "
                       "paper as printed, then every value taken from handbooks (assumed) and every value identified "
                       "from the paper's evidence (the model's identified.toml, Section~\\ref{sec:identification}).",
                       label="tab:vehicle", long=True, size=r"\footnotesize",
                       midrules_after=[n_paper - 1] + ([n_assumed - 1] if identified_rows else []))


def table3_tex(published: pd.DataFrame, ours: pd.DataFrame) -> str:
    """Table 3: the six typical sets, the published indices and ours (same parameters).

    Parameters
    ----------
    published : pd.DataFrame
        The published Table 3.
    ours : pd.DataFrame
        Our four indices of the same sets, same row order.

    Returns
    -------
    str
        The LaTeX table.
    """
    head1 = [r"\multicolumn{7}{c}{Parameters (kN/mm, kN\,s/m)}"] + [
        rf"\multicolumn{{2}}{{c}}{{{INDEX_TEX[i]}}}" for i in INDEX_NAMES]
    head2 = ["Set"] + [PARAMETER_TEX[c] for c in PARAMETER_NAMES] + ["paper", "ours"] * 4
    rows = []
    for i, s in enumerate(published["set"]):
        r = [rf"$s_{{{str(s).lstrip('s')}}}$"] + [f"{published[c].iloc[i]:g}" for c in PARAMETER_NAMES]
        for idx in INDEX_NAMES:
            r += [fmt(published[idx].iloc[i], 2), fmt(ours[idx].iloc[i], 3)]
        rows.append(r)
    return latex_table([head1, head2], rows, "l" + "r" * 6 + "rr" * 4,
                       caption="Typical parameter sets $s_1$--$s_6$ and their robust stability indices: the "
                       "published values (paper) and ours, computed for the same parameters (Table 3).",
                       label="tab:sets", size=r"\scriptsize")


def table3_report_tex(frame: pd.DataFrame) -> str:
    """Reproduction report, part 1: the 24 values of Table 3 with difference and verdict.

    Parameters
    ----------
    frame : pd.DataFrame
        A :func:`robusthunt.analysis.table3.compare` frame.

    Returns
    -------
    str
        The LaTeX table.
    """
    rows = []
    for _, r in frame.iterrows():
        rows.append([rf"$s_{{{str(r['set']).lstrip('s')}}}$", INDEX_TEX[r["index"]], fmt(r["published"], 2),
                     fmt(r["ours"], 3), fmt(r["difference"], 3, signed=True), fmt(r["tolerance"], 2),
                     verdict_tex(r["verdict"])])
    return latex_table(["Set", "Index", "Published", "Ours", "Difference", "Tolerance", "Verdict"], rows, "llrrrrl",
                       caption="Reproduction of the 24 index values of Table 3.", label="tab:repro-table3",
                       long=True, size=r"\footnotesize", midrules_after=range(3, len(rows), 4))


def counts_report_tex(rows: Sequence[Mapping]) -> str:
    """Reproduction report, part 2: condition counts (keys: name, published, ours, n_sets,
    scaled, ratio, verdict).

    Parameters
    ----------
    rows : Sequence[Mapping]
        One mapping per condition with the keys above.

    Returns
    -------
    str
        The LaTeX table.
    """
    body = []
    for r in rows:
        body.append([tex_escape(r["name"]), fmt(int(r["published"])),
                     f"{fmt(int(r['ours']))} of {fmt(int(r['n_sets']))}",
                     fmt(r["scaled"], 1), fmt(r["ratio"], 2), verdict_tex(r["verdict"])])
    return latex_table(["Condition", r"Published (of 50\,000)", "Ours", r"Ours per 50\,000", "Ratio", "Verdict"], body,
                       "lrrrrl", caption="Passing designs of the three single-index conditions (Sections 3.3--3.5).",
                       label="tab:repro-counts")


def rules_report_tex(rules: Sequence, caption: str, label: str) -> str:
    """Reproduction report, part 3: matching rules, paper's statement vs our evidence.

    Parameters
    ----------
    rules : sequence of RuleCheck
        The rule checks.
    caption : str
        The table's caption (LaTeX).
    label : str
        Its ``\\label``.

    Returns
    -------
    str
        The LaTeX longtable.
    """
    body = [[r.where, r.statement, r.evidence, verdict_tex(r.verdict)] for r in rules]
    return latex_table(["Where", "Paper states", "Our data", "Verdict"], body,
                       r"p{0.09\linewidth} p{0.33\linewidth} p{0.37\linewidth} l", caption=caption, label=label,
                       long=True, size=r"\footnotesize")

# =============================================================================== model tables
def modes_frame(m) -> pd.DataFrame:
    """A :class:`robusthunt.model.modes.Modes` as a table: freq_hz, zeta, real, imag, shares, hunting.

    Parameters
    ----------
    m : Modes
        The modes of one state matrix.

    Returns
    -------
    pd.DataFrame
        One row per mode.
    """
    from ..model.car import GROUPS
    df = pd.DataFrame({"freq_hz": m.freq_hz, "zeta": m.zeta, "real": m.s.real, "imag": m.s.imag})
    for j, g in enumerate(GROUPS):
        df[f"share_{g}"] = m.shares[:, j]
    df["hunting"] = np.arange(len(df)) == m.hunting
    return df


def modes_tex(table: pd.DataFrame, design, speed_kmh: float, conicity: float) -> str:
    """The modes of one design with their kinetic-energy shares (notebook 01).

    Parameters
    ----------
    table : pd.DataFrame
        A :func:`modes_frame` table.
    design : array_like, shape (6,)
        The design, paper units.
    speed_kmh : float
        Running speed, km/h.
    conicity : float
        Equivalent conicity.

    Returns
    -------
    str
        The LaTeX table.
    """
    rows = []
    for _, r in table.iterrows():
        rows.append([fmt(r["freq_hz"], 2), fmt(r["zeta"], 3), fmt(r["share_wheelset"], 2), fmt(r["share_frame"], 2),
                     fmt(r["share_carbody"], 2), r"\textbf{hunting}" if r["hunting"] else ""])
    d = ", ".join(f"{x:g}" for x in design)
    return latex_table(["$f$ (Hz)", r"$\zeta$", "wheelsets", "frames", "carbody", ""], rows, "rrrrrl",
                       caption=rf"Oscillatory modes below 30\,Hz of the nominal design ({d}) at "
                       rf"{fmt(speed_kmh, 0)}\,km/h and $\lambda_e$ = {fmt(conicity, 2)}: damped frequency, $\zeta$, "
                       "and the kinetic-energy share of each body group.", label="tab:modes", size=r"\footnotesize")


#: ``[notes]`` entries of a vehicle file that this module states from the model's values
#: instead (:func:`carbody_inertias_text`): a hand-written note on them can go stale when the
#: identification sets them (the physical model's note says "used as printed" while its
#: ``identified.toml`` sets the roll inertia), so the table never prints it.
GENERATED_NOTES = frozenset({"inertias"})


def carbody_inertias_text(setup: Setup) -> str:
    """How the model uses the carbody inertias of Appendix Table 1, stated from its values.

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model; its vehicle's printed ``I_cx``, ``I_cz``, ``carbody_inertias_exchanged``,
        ``carbody_roll_inertia`` and ``source`` (its vehicle file).

    Returns
    -------
    str
        LaTeX (no final full stop): the printed values, the values used and where each comes
        from (as printed, exchanged, or identified in the model's ``identified.toml``).
    """
    vehicle = setup.vehicle
    identified = {r["name"] for r in (vehicle_data.identified_table(vehicle.source) if vehicle.source else ())}
    exchanged = bool(vehicle.carbody_inertias_exchanged)
    if vehicle.carbody_roll_inertia is not None:
        where = "identified" if "carbody_roll_inertia" in identified else "assumed"
        roll = rf"{fmt_sci(vehicle.I_c_roll)} ({where}, field carbody\_roll\_inertia)"
    else:
        roll = rf"{fmt_sci(vehicle.I_c_roll)} ({'the printed $I_{cz}$: exchanged' if exchanged else 'as printed'})"
    if vehicle.carbody_yaw_inertia is not None:
        where = "identified" if "carbody_yaw_inertia" in identified else "assumed"
        yaw = rf"{fmt_sci(vehicle.I_c_yaw)} ({where}, field carbody\_yaw\_inertia)"
    else:
        yaw = rf"{fmt_sci(vehicle.I_c_yaw)} ({'the printed $I_{cx}$: exchanged' if exchanged else 'as printed'})"
    return (rf"Printed: $I_{{cx}}$ = {fmt_sci(vehicle.I_cx)} (roll), $I_{{cy}}$ = {fmt_sci(vehicle.I_cz)} "
            rf"(yaw)\,kg\,m$^2$. Used: roll {roll}, yaw {yaw}\,kg\,m$^2$")


def fmt_sci(x: float) -> str:
    """A value as LaTeX in scientific notation with three significant digits, e.g. ``1.46\\times10^{5}``.

    Parameters
    ----------
    x : float
        The value.

    Returns
    -------
    str
        LaTeX (math mode included).
    """
    mant, exp = f"{x:.2e}".split("e")
    return rf"${mant}\times10^{{{int(exp)}}}$"


def _bound_note(at, limit: str) -> str:
    """' (at the lower/upper end of its range[, a declared physical limit])', or '' (an old bool: 'the bound')."""
    if not at:
        return ""
    if at is True or at == "yes":
        return " (at the bound of its range)"
    end = {"min": "lower", "max": "upper"}.get(str(at), str(at))
    declared = ", a declared physical limit" if limit and limit == at else ", not a declared physical limit"
    return f" (at the {end} end of its range{declared})"


def hunting_rule_text(rule) -> str:
    """The hunting-mode rule in words, every clause from its fields (the frame clause included).

    Parameters
    ----------
    rule : robusthunt.model.modes.HuntingRule
        The model's rule.

    Returns
    -------
    str
        LaTeX (no final full stop).
    """
    frame = (rf" and whose bogie-frame share is $\leq$ {fmt(rule.max_frame_share, 2)}"
             if rule.max_frame_share < 1 else "")
    if math.isfinite(rule.max_frame_relative):
        frame += (rf" and whose frames' energy relative to rigid bogies is $\leq$ {rule.max_frame_relative:.3g}"
                  " of the mode's")
    band = (rf"below {fmt(rule.f_max_hz, 1)}\,Hz" if rule.f_min_hz == 0 else
            rf"with {fmt(rule.f_min_hz, 1)}\,Hz $\leq f \leq$ {fmt(rule.f_max_hz, 1)}\,Hz")
    return (rf"Among oscillatory modes {band} "
            rf"whose wheelset kinetic-energy share is $\geq$ {rule.min_wheelset_share:.3g}{frame}, "
            r"the hunting mode is the least damped one (largest $\zeta$); none: $\zeta$ undefined")


def model_assumptions_tex(setup: Setup) -> str:
    """Every modelling choice of the model ``setup`` that is not in the paper, besides the
    vehicle's [assumed] values: how printed values are used (the ``[notes]`` of its vehicle
    file, except :data:`GENERATED_NOTES`, stated from the values by
    :func:`carbody_inertias_text`), the hunting-mode rule (:func:`hunting_rule_text`), the
    index settings; each row names the model's own file it comes from.

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model.

    Returns
    -------
    str
        The LaTeX table.
    """
    import tomllib
    from pathlib import Path

    vehicle_file, rule_file, settings_file = paths.model_files(setup.name)
    source = Path(setup.vehicle.source) if setup.vehicle.source else vehicle_file
    notes = tomllib.loads(source.read_text(encoding="utf-8")).get("notes", {})
    rule, st = setup.rule, setup.settings
    identified = source.parent / paths.IDENTIFIED_FILE
    rows = [["carbody inertias", carbody_inertias_text(setup) + rf" ({path_tex(source)}"
             + (rf", {path_tex(identified)}" if identified.exists() else "") + ")."]]
    rows += [[tex_escape(f"vehicle note: {k}"), tex_escape(v)] for k, v in notes.items() if k not in GENERATED_NOTES]
    rows += [
        ["hunting-mode rule", hunting_rule_text(rule) + rf" ({path_tex(rule_file)})."],
        [r"$\mathrm{std}(\zeta_{par})$",
         rf"{st.n_par} perturbed designs, each of the six parameters times an independent factor "
         rf"U({fmt(1 - st.relative_range, 2)}, {fmt(1 + st.relative_range, 2)}); "
         rf"the same factors (seed {st.seed}) for every "
         rf"design; ddof = {st.ddof_par} ({path_tex(settings_file)})."],
        [r"$\mathrm{std}(\zeta_\lambda)$", rf"{st.n_conicities} evenly spaced conicities {fmt(st.conicity_min, 2)}--"
         rf"{fmt(st.conicity_max, 2)} at the speed of Table 1; ddof = {st.ddof_lambda}."],
        ["Fig. 11 conicity", r"The paper does not state the conicity of the speed root loci; we use the normal "
         r"conicity of Table 1 (notebook 04, parameter locus\_conicity)."],
        ["Fig. 13 ranges", r"The paper does not state the speed and conicity ranges of its contour maps; notebook 04's "
         r"parameters map\_* set them."],
        ["typical sets", r"$s_1$--$s_6$ are the published parameter values of Table 3, not designs of our own search."],
    ]
    return latex_table(["Item", "Assumption"], rows, r"p{0.2\linewidth} p{0.74\linewidth}",
                       caption=f"Modelling and analysis choices the paper leaves open (the {tex_escape(setup.name)} "
                       "model).", label="tab:assumptions", long=True, size=r"\footnotesize")
