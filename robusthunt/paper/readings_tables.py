"""The readings of the open conventions in the manuscript and notebook 01 (table ``tab:readings``).

Reads the readings report of the default model (``data/generated/<model>/readings_report.json``,
written by :mod:`robusthunt.forensics.readings_report` from ``data/readings.toml``: each reading of
a convention the paper leaves open, its Table 3 error per index, the typical sets passing Table 1
and the single-index condition counts on one common design sample) and turns it into a table and
macros.  The table reports; no reading is chosen by it.
"""
from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from .. import paths
from ..names import INDEX_NAMES
from . import latex

#: the readings report of the default model
REPORT = paths.generated(paths.DEFAULT_MODEL) / "readings_report.json"
#: plain words of the readings file's labels → the manuscript's macros (after escaping)
LABEL_TEX = (("std(zeta\\_lambda)", r"$\slam$"), ("std(zeta\\_par)", r"$\spar$"),
             ("zeta\\_norm", r"$\znorm$"), ("zeta\\_low", r"$\zlow$"))
#: the index columns' heads
INDEX_TEX = {"zeta_low": r"$\zlow$", "zeta_norm": r"$\znorm$", "std_par": r"$\spar$", "std_lambda": r"$\slam$"}
#: the reading whose values the prose compares with the default's
TRACKED = "tracked"
#: the model as it is (the first reading of ``data/readings.toml``)
DEFAULT = "default"


def load(path: str | Path | None = None) -> dict:
    """The readings report (JSON).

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


def frame(report: Mapping) -> pd.DataFrame:
    """The report's table: one row per reading.

    Parameters
    ----------
    report : Mapping
        The readings report.

    Returns
    -------
    pandas.DataFrame
        Index: reading; label, MAE of each index [-], typical sets passing Table 1, designs of the
        sample passing Table 1, the First / Second / Third condition counts, verdicts changed.
    """
    cols = ["label", *(f"mae_{i}" for i in INDEX_NAMES), "sets_passing", "passed", "first", "second", "third",
            "verdicts_changed"]
    return pd.DataFrame([{c: r[c] for c in ["reading", *cols]} for r in report["rows"]]).set_index("reading")


def narrow_frame(report: Mapping) -> pd.DataFrame:
    """:func:`frame` narrow enough for the docs site's column: no label (``data/readings.toml`` has it), short names.

    Parameters
    ----------
    report : Mapping
        The readings report.

    Returns
    -------
    pandas.DataFrame
        Index: reading; the MAE of each index (named by the index), ``sets``, ``passed``, the three
        counts and ``changed`` (verdicts changed).
    """
    short = {**{f"mae_{i}": i for i in INDEX_NAMES}, "sets_passing": "sets", "verdicts_changed": "changed"}
    return frame(report).drop(columns=["label"]).rename(columns=short)


def label_tex(label: str) -> str:
    """A reading's label as LaTeX: escaped, the index names as the manuscript's macros.

    Parameters
    ----------
    label : str
        The plain label of ``data/readings.toml``.

    Returns
    -------
    str
        LaTeX text.
    """
    out = latex.tex_escape(label)
    for plain, tex in LABEL_TEX:
        out = out.replace(plain, tex)
    return out


def _row(report: Mapping, name: str) -> Mapping:
    for r in report["rows"]:
        if r["reading"] == name:
            return r
    known = ", ".join(r["reading"] for r in report["rows"])
    raise KeyError(f"readings report: no reading {name!r} (readings: {known})")


def macros(report: Mapping) -> dict[str, str]:
    """The manuscript's numbers of the readings report (``read…``).

    Parameters
    ----------
    report : Mapping
        The readings report (with the readings :data:`DEFAULT` and :data:`TRACKED`).

    Returns
    -------
    dict
        Macro name → LaTeX text.
    """
    rows = report["rows"]
    d, t = _row(report, DEFAULT), _row(report, TRACKED)
    out = {"readDesigns": latex.fmt(int(report["n_designs"])), "readN": latex.fmt(len(rows)),
           "readDefaultMaeStdLambda": latex.fmt(d["mae_std_lambda"], 3),
           "readTrackedMaeStdLambda": latex.fmt(t["mae_std_lambda"], 3),
           "readTrackedVerdictsChanged": latex.fmt(int(t["verdicts_changed"]))}
    for col in ("sets_passing", "passed", "third"):
        vals = [int(r[col]) for r in rows]
        key = latex.macro_key("read", col)
        out[key + "Min"], out[key + "Max"] = latex.fmt(min(vals)), latex.fmt(max(vals))
    return out


def table_tex(report: Mapping) -> str:
    """:func:`frame` for the manuscript (LaTeX, ``tab:readings``).

    Parameters
    ----------
    report : Mapping
        The readings report.

    Returns
    -------
    str
        The LaTeX table.
    """
    f = frame(report)
    n_sets = len(next(iter(report["sets"].values()))) if report.get("sets") else 6
    rows = [[label_tex(r["label"]), *(latex.fmt(r[f"mae_{i}"], 3) for i in INDEX_NAMES),
             latex.fmt(int(r["sets_passing"])), latex.fmt(int(r["passed"])), latex.fmt(int(r["first"])),
             latex.fmt(int(r["second"])), latex.fmt(int(r["third"]))] for _, r in f.iterrows()]
    header = [[r"\multicolumn{1}{l}{}", r"\multicolumn{4}{c}{MAE against Table~\ref{tab:sets}}",
               r"\multicolumn{1}{c}{sets}", r"\multicolumn{4}{c}{designs of the common sample}"],
              ["Reading", *(INDEX_TEX[i] for i in INDEX_NAMES), "pass", "pass", "First", "Second", "Third"]]
    return latex.latex_table(
        header, rows, "lrrrrrrrrr",
        caption=f"Each reading of a convention the paper leaves open (one row each, \\texttt{{data/readings.toml}}; "
                f"every other value the {latex.tex_escape(report['model'])} model's): the mean absolute difference "
                f"of each index from the published Table~\\ref{{tab:sets}} over the {n_sets} typical sets, how many "
                f"of them pass Table~\\ref{{tab:indices}}, and on one common sample (the first "
                f"{latex.fmt(int(report['n_designs']))} designs of the paper-size search) the designs passing "
                "Table~\\ref{tab:indices} and the First, Second and Third single-index condition counts. The table "
                "reports the readings; it does not choose one (the model's values and their reasons are in its "
                "files).", label="tab:readings", size=r"\footnotesize")
