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
