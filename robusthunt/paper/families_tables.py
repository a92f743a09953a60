"""The mode families of the hunting-mode picks in the manuscript and notebook 01 (Section 2.1).

Reads the families report of the default model (``data/generated/<model>/families_report.json``,
written by :mod:`robusthunt.forensics.families_report`: 2,000 random designs at every condition
the indices use, each pick classified by its own eigenvector — energy shares, the frame's motion
relative to its wheelsets, the Klingel ratio — with thresholds derived from the population's own
distribution, never the rule's) and turns it into a table and macros: which family each index
follows, how many designs switch family across the conicities of std(ζ_λ), and what the
independent check finds for the default and the share-only rule.
"""
from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from .. import paths
from . import latex
from .tables import fmt_sci

#: the families report of the default model
REPORT = paths.generated(paths.DEFAULT_MODEL) / "families_report.json"


def load(path: str | Path | None = None) -> dict:
    """The families report (JSON).

    Parameters
    ----------
    path : str | Path | None, default None
        The report; ``None`` for :data:`REPORT`.

    Returns
    -------
    dict
        The report.
    """
    return json.loads(Path(path if path is not None else REPORT).read_text(encoding="utf-8"))


def condition(report: Mapping, speed_kmh: float, conicity: float) -> Mapping:
    """One condition of the families report: the shares of each family among the picks there.

    Parameters
    ----------
    report : Mapping
        The families report.
    speed_kmh, conicity : float
        The condition (km/h, -), e.g. Table 1's of ζ_low.

    Returns
    -------
    Mapping
        Its entry of ``report["conditions"]`` (``default``: family → share of the default rule's picks).
    """
    return next(c for c in report["conditions"]
                if abs(c["speed_kmh"] - speed_kmh) < 1e-9 and abs(c["conicity"] - conicity) < 1e-9)


def conditions_frame(report: Mapping) -> pd.DataFrame:
    """Per condition: the shares of the default rule's picks in each family and the agreement
    with the independent classification.

    Parameters
    ----------
    report : Mapping
        The families report.

    Returns
    -------
    pandas.DataFrame
        speed (km/h), conicity, carbody hunting and bogie hunting shares (-), other picks (-),
        designs whose pick equals the classification's.
    """
    rows = [{"speed (km/h)": c["speed_kmh"], "conicity": c["conicity"],
             "carbody hunting share": c["default"]["carbody_hunting"],
             "bogie hunting share": c["default"]["bogie_hunting"],
             "other share": 1.0 - c["default"]["carbody_hunting"] - c["default"]["bogie_hunting"],
             "same pick as the classification (designs)": int(c["default_equals_classification"])}
            for c in report["conditions"]]
    return pd.DataFrame(rows)


def macros(report: Mapping, low: tuple[float, float], norm: tuple[float, float]) -> dict[str, str]:
    """The manuscript's numbers of the families report (``fam…``).

    Parameters
    ----------
    report : Mapping
        The families report.
    low, norm : tuple of float
        (speed km/h, conicity) of the ζ_low and ζ_norm conditions (Table 1).

    Returns
    -------
    dict
        Macro name → LaTeX text.
    """
    lo, no = condition(report, *low), condition(report, *norm)
    chk, sw = report["checks"], report["switching"]["default"]
    share = report["ranges"]["min_wheelset_share"]

    def pct(x: float) -> str:
        return latex.fmt(100.0 * x, 0)

    return {"famDesigns": latex.fmt(report["n_designs"], 0),
            "famEvaluations": latex.fmt(chk["default"]["n_evaluations"], 0),
            "famLowCarbodyPct": pct(lo["default"]["carbody_hunting"]),
            "famNormCarbodyPct": pct(no["default"]["carbody_hunting"]),
            "famNormBogiePct": pct(no["default"]["bogie_hunting"]),
            "famSwitching": latex.fmt(sw["carbody_bogie"], 0),
            "famSwitchingPct": pct(sw["carbody_bogie"] / sw["n_designs"]),
            "famNonHuntingDefault": latex.fmt(chk["default"]["non_hunting"], 0),
            "famNonHuntingShareOnly": latex.fmt(chk["share_only"]["non_hunting"], 0),
            "famShareRangeMax": latex.fmt(share["range"][1], 2),
            "famShareChanged": latex.fmt(share["changed_anywhere"], 0),
            "famShareChangedPct": pct(share["changed_anywhere"] / share["n_evaluations"])}


def table_tex(report: Mapping) -> str:
    """:func:`conditions_frame` for the manuscript: ζ_low's condition, ζ_norm's and the range over the
    conicities of std(ζ_λ) (LaTeX, ``tab:families``).

    Parameters
    ----------
    report : Mapping
        The families report.

    Returns
    -------
    str
        The LaTeX table.
    """
    f = conditions_frame(report)
    rows = [[latex.fmt(r["speed (km/h)"], 0), latex.fmt(r["conicity"], 2), latex.fmt(r["carbody hunting share"], 2),
             latex.fmt(r["bogie hunting share"], 2), latex.fmt(r["same pick as the classification (designs)"], 0)]
            for _, r in f.iterrows()]
    return latex.latex_table(
        ["Speed (km/h)", r"$\lambda_e$", "carbody hunting", "bogie hunting", "same as classification"], rows, "rrrrr",
        caption=f"The family of the hunting-mode pick over {report['n_designs']:,} random designs at every condition "
                "the indices use: shares of the picks that are carbody hunting and bogie hunting, as an "
                "independent classification of each mode's eigenvector tells them, and the designs whose pick "
                "equals that classification's.", label="tab:families", size=r"\footnotesize")


#: how each value of the default rule is derived (robusthunt.forensics.rule_derivation), in words
DERIVATION_TEXT = {
    "f_min_hz": "no lower end (the wheelset step leaves out the carbody's own modes)",
    "f_max_hz": "physics: the free wheelset's Klingel frequency at the fastest, most conical condition",
    "max_frame_relative": "antimode of frame_relative over the modes in the band",
    "min_wheelset_share": "antimode of log10 e_w over the band's modes that are not frame modes",
    "max_frame_share": "none (the frames' relative motion is the frame test)",
}


def derivation_frame(derived: Mapping) -> pd.DataFrame:
    """The rule derivation's record (:func:`robusthunt.forensics.rule_derivation.load_derived`) as a table.

    Parameters
    ----------
    derived : Mapping
        The generated derivation.

    Returns
    -------
    DataFrame
        One row per rule value: the rule file's value, the derived one, how, and for the two
        population steps the modes counted, the two density peaks and the valley ratio.
    """
    rows = []
    for field, how in DERIVATION_TEXT.items():
        r = derived["record"].get(field, {})
        rows.append({"value": field, "rule file": derived["rule_file"][field], "derived": derived["rule"][field],
                     "from": how, "modes": r.get("n_modes", ""), "left peak": r.get("left_peak", ""),
                     "right peak": r.get("right_peak", ""), "valley ratio": r.get("valley_ratio", "")})
    return pd.DataFrame(rows)


def derivation_macros(derived: Mapping) -> dict[str, str]:
    """LaTeX macros of the rule derivation (Section 2.1).

    Parameters
    ----------
    derived : Mapping
        The generated derivation.

    Returns
    -------
    dict[str, str]
        ``rdDesigns``, ``rdConditions``, ``rdModes``, ``rdFrameModes``, ``rdShareModes``, the two steps'
        density peaks and valley ratios (``rdFrameLow``, ``rdFrameHigh``, ``rdFrameValley``, ``rdShareLow``,
        ``rdShareHigh``, ``rdShareValley``) and ``rdBandTop`` (the unrounded band top, Hz).
    """
    f, w = derived["record"]["max_frame_relative"], derived["record"]["min_wheelset_share"]
    return {"rdDesigns": latex.fmt(int(derived["n_designs"])), "rdConditions": latex.fmt(int(derived["n_conditions"])),
            "rdModes": latex.fmt(int(derived["n_modes"])), "rdFrameModes": latex.fmt(int(f["n_modes"])),
            "rdShareModes": latex.fmt(int(w["n_modes"])), "rdFrameLow": latex.fmt(f["left_peak"], 3),
            "rdFrameHigh": latex.fmt(f["right_peak"], 2), "rdFrameValley": f"{f['valley_ratio']:.1g}",
            "rdShareLow": fmt_sci(w["left_peak"]),
            "rdShareHigh": latex.fmt(w["right_peak"], 2), "rdShareValley": latex.fmt(w["valley_ratio"], 2),
            "rdBandTop": latex.fmt(derived["rule"]["f_max_hz"], 2)}
