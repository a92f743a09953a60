"""The paper's values beside ours, as frames for the notebooks: Appendix Table 1 and the
identified values, Table 1's thresholds, the single-index conditions and their counts, the search's
size and Table 3.

Every frame is built from computed results and from the published values read by the package's
loaders (``robusthunt.analysis.table3``, ``robusthunt.analysis.thresholds``,
``robusthunt.model.vehicle.paper_table``), so that the notebooks type no numbers.  Nothing here is
written to the paper: the LaTeX side is :mod:`robusthunt.paper.tables`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from ..analysis import models
from ..analysis.models import Setup
from ..model import units
from ..model import vehicle as vehicle_mod
from ..names import INDEX_NAMES
from .display_text import plain

#: How a paper entry of a vehicle file maps to the value the model uses (a Vehicle attribute).
_MODEL_ATTRIBUTE = {"I_cx": "I_c_roll", "I_cz": "I_c_yaw", "f_11": "f11", "f_22": "f22"}

SAME, CHANGED = "as in the paper", "changed"


def _clean_definition(text: str) -> str:
    """A ``[paper]`` definition without the file's "(as printed ...)" remarks."""
    if "(" in text and "as printed" in text[text.index("("):]:
        text = text[:text.index("(")].rstrip()
    return text


def vehicle_frame(paper_rows: Sequence[Mapping], setup: Setup | None = None) -> pd.DataFrame:
    """Appendix Table 1 (``vehicle.paper_table()``) beside the values our model uses.

    Parameters
    ----------
    paper_rows : sequence of dict
        The ``[paper]`` entries of the vehicle file (name, value, unit, definition), in the
        printed units.
    setup : robusthunt.models.Setup | None, default None
        The model (its vehicle's SI values are converted back to the printed unit); ``None`` for the
        default model.

    Returns
    -------
    DataFrame
        One row per entry: symbol, definition, unit, paper, ours (the value the model uses,
        same unit), difference (ours - paper) and whether it is the paper's value.  The
        numbers are formatted text (thousands separators, no exponent notation).
    """
    vehicle = models.resolve(setup).vehicle
    # an identified value (notebook 00) that replaces a printed one: same unit, same value as ours
    identified = [i for i in (vehicle_mod.identified_table(vehicle.source) if getattr(vehicle, "source", None) else [])
                  if isinstance(i.get("value"), float)]
    rows = []
    for r in paper_rows:
        name, unit, paper = r["name"], r["unit"], float(r["value"])
        attr = _MODEL_ATTRIBUTE.get(name, name)
        ours = float(getattr(vehicle, attr)) / units.factor(unit) if hasattr(vehicle, attr) else float("nan")
        same = bool(np.isclose(ours, paper, rtol=1e-9, atol=0.0))
        note = SAME if same else CHANGED
        if name in ("I_cx", "I_cz") and not same and getattr(vehicle, "carbody_inertias_exchanged", 0):
            note = "exchanged (identified)"
        if name in ("f_11", "f_22") and not same:
            note = "× creep factor (identified)"
        by = [i["name"] for i in identified if i.get("unit") == unit and np.isclose(float(i["value"]), ours, rtol=1e-9)]
        if by and not same:
            note = f"identified ({by[0]})"
        rows.append({"symbol": name, "definition": _clean_definition(str(r.get("definition", ""))), "unit": unit,
                     "paper": plain(paper), "ours": plain(ours),
                     "difference": plain(ours - paper) if not same else "0", "status": note})
    return pd.DataFrame(rows)


def identified_frame(rows: Sequence[Mapping]) -> pd.DataFrame:
    """The ``[identified]`` entries (``vehicle.identified_table()``) with readable values:
    name, value (4 significant digits, integers as such), unit, prior, candidates, at bound, source.

    Parameters
    ----------
    rows : Sequence[Mapping]
        Rows of :func:`robusthunt.model.vehicle.identified_table`.

    Returns
    -------
    pd.DataFrame
        One row per entry, formatted text.
    """
    out = []
    for r in rows:
        cands = r.get("range", r.get("values"))
        out.append({"name": r["name"], "value": plain(r["value"]), "unit": r.get("unit", ""),
                    "prior": plain(r["prior"]) if "prior" in r else "",
                    "range or candidates": ", ".join(plain(c) for c in cands) if cands is not None else "",
                    "at a bound": _at_bound(r.get("at_bound"), r.get("physical_limit", "")),
                    "source": r.get("source", "")})
    return pd.DataFrame(out)


def _at_bound(at, limit: str) -> str:
    """'no', or the end the value sits at ('yes' for an old bool), with '(physical limit)' where declared."""
    if at is None:
        return ""
    if at in (False, ""):
        return "no"
    end = "yes" if at is True else str(at)
    return f"{end} (physical limit)" if limit and limit == at else end


def thresholds_frame(ours, paper) -> pd.DataFrame:
    """Table 1 thresholds: the paper's (``thresholds.load_thresholds()``) beside those in use.

    Parameters
    ----------
    ours, paper : Thresholds
        The thresholds of this run and the published Table 1 (``robusthunt/data/paper/thresholds.csv``).

    Returns
    -------
    DataFrame
        One row per index and bound: speed (km/h), conicity (-), paper (-), ours (-),
        difference (-), rounded to 3 decimals (unbounded sides are left out).
    """
    rows = []
    for idx in INDEX_NAMES:
        for bound in ("min", "max"):
            p, o = float(getattr(paper[idx], bound)), float(getattr(ours[idx], bound))
            if math.isinf(p) and math.isinf(o):
                continue
            rows.append({"index": idx, "bound": bound, "speed (km/h)": round(paper[idx].speed_kmh),
                         "conicity (-)": round(paper[idx].conicity, 2), "paper (-)": round(p, 3),
                         "ours (-)": round(o, 3), "difference (-)": round(o - p, 3)})
    return pd.DataFrame(rows)


def conditions_frame(ours, paper) -> pd.DataFrame:
    """The single-index conditions of Section 3.2: the paper's bounds beside those in use.

    Parameters
    ----------
    ours, paper : list of SingleIndexCondition
        This run's conditions and ``thresholds.load_conditions()``
        (``robusthunt/data/paper/single_index_conditions.csv``).

    Returns
    -------
    DataFrame
        One row per condition and finite bound: paper (-), ours (-), difference (-), 3 decimals.
    """
    rows = []
    for o, p in zip(ours, paper):
        for bound in ("min", "max"):
            pv, ov = float(getattr(p, bound)), float(getattr(o, bound))
            if math.isinf(pv) and math.isinf(ov):
                continue
            rows.append({"condition": p.name, "index": p.index, "bound": bound, "paper (-)": round(pv, 3),
                         "ours (-)": round(ov, 3), "difference (-)": round(ov - pv, 3)})
    return pd.DataFrame(rows)


def search_size_frame(n_ours: int, n_paper: int, n_passed: int) -> pd.DataFrame:
    """Designs drawn by the paper and by us, and how many of ours pass Table 1 (integers).

    Parameters
    ----------
    n_ours : int
        Designs we drew.
    n_paper : int
        Designs the paper drew.
    n_passed : int
        Of ours, those passing Table 1.

    Returns
    -------
    pd.DataFrame
        Columns quantity, "paper (designs)", "ours (designs)", "difference (designs)".
    """
    return pd.DataFrame([{"quantity": "designs drawn", "paper (designs)": int(n_paper), "ours (designs)": int(n_ours),
                          "difference (designs)": int(n_ours) - int(n_paper)},
                         {"quantity": "designs passing Table 1", "paper (designs)": pd.NA,
                          "ours (designs)": int(n_passed), "difference (designs)": pd.NA}])


def counts_frame(count_rows: Sequence[Mapping], n_paper: int) -> pd.DataFrame:
    """Designs per single-index condition: the paper's count beside ours (scaled to its sample).

    Parameters
    ----------
    count_rows : sequence of dict
        Rows with name, published, ours, n_sets, scaled, ratio, verdict
        (``verdicts.count_verdict`` per condition, ``published`` from ``robusthunt/data/paper/counts.csv``).
    n_paper : int
        The paper's number of designs drawn (50,000).

    Returns
    -------
    DataFrame
        Integers for counts, ratio to 2 decimals.
    """
    return pd.DataFrame([{"condition": r["name"], f"paper (of {n_paper:,})": int(r["published"]),
                          "ours (designs)": int(r["ours"]), "ours drawn": int(r["n_sets"]),
                          f"ours scaled (of {n_paper:,})": int(round(r["scaled"])),
                          "difference (scaled - paper)": int(round(r["scaled"])) - int(r["published"]),
                          "ratio (scaled / paper)": round(float(r["ratio"]), 2), "verdict": r["verdict"]}
                         for r in count_rows])


def table3_frame(frame: pd.DataFrame) -> pd.DataFrame:
    """Table 3 (a ``table3.compare`` frame) as one row per set: paper / ours / difference per index.

    Parameters
    ----------
    frame : pd.DataFrame
        A :func:`robusthunt.analysis.table3.compare` frame.

    Returns
    -------
    DataFrame
        Columns (index, "paper (-)" | "ours (-)" | "difference (-)"), ζ and std rounded to 3 decimals.
    """
    w = frame.pivot(index="set", columns="index", values=["published", "ours", "difference"]).swaplevel(axis=1)
    w = w[[(i, k) for i in INDEX_NAMES for k in ("published", "ours", "difference")]].round(3)
    w.columns = pd.MultiIndex.from_tuples([(i, {"published": "paper (-)"}.get(k, f"{k} (-)")) for i, k in w.columns])
    return w


def table3_verdicts(frame: pd.DataFrame) -> pd.DataFrame:
    """Verdict of each Table 3 value: one row per set, one column per index.

    Parameters
    ----------
    frame : pd.DataFrame
        A :func:`robusthunt.analysis.table3.compare` frame.

    Returns
    -------
    pd.DataFrame
        One row per set, one column per index.
    """
    return frame.pivot(index="set", columns="index", values="verdict")[list(INDEX_NAMES)]


__all__ = ["SAME", "CHANGED", "vehicle_frame", "identified_frame", "thresholds_frame", "conditions_frame",
           "search_size_frame", "counts_frame", "table3_frame", "table3_verdicts"]
