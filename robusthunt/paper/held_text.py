"""The manuscript's sentences on the held heights and on the values at an end of their range
(Section 2.1), generated from the identification result and its held-refit check.

* :func:`held_verdict` — why each height is held: its profile (``justified``) or, where the
  profile does not justify it, where the refit of :mod:`robusthunt.identification.held_refit`
  puts it;
* :func:`bounds_note` — what a value at an end of its range says about the model;
* :func:`refit_table` — the held-refit check as a table (notebook 00);
* :func:`macros` — both as ``physHeldVerdict`` and ``physBoundsNote``.
"""
from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from .. import names
from ..identification import acceptance
from . import latex


def _series(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def held_verdict(result: Mapping, refit: Mapping) -> str:
    """Why the heights stay at their handbook values, in words and generated numbers.

    Parameters
    ----------
    result : Mapping
        An identification result (``held``, ``profiles["delta"]``).
    refit : Mapping
        :func:`robusthunt.identification.held_refit.held_refit` of it.

    Returns
    -------
    str
        LaTeX text, a clause that follows "the other readings stay as in the handbook;".

    Examples
    --------
    >>> res = {"held": {"h_c": {"values": [1.6, 1.9], "loss": [10.0, 10.5], "kept": 1.75}},
    ...        "profiles": {"delta": 1.0}}
    >>> held_verdict(res, {"fields": []}).startswith("the heights stay at their handbook values because")
    True
    """
    delta = float(result["profiles"]["delta"])
    v = acceptance.held_verdicts(result["held"], delta)
    ok = [f for f in v if v[f]["justified"]]
    bad = [f for f in v if not v[f]["justified"]]
    if not bad:
        return ("the heights stay at their handbook values because fitting any of them would lower the loss "
                "by less than the evidence can tell apart (notebook~00)")
    tex = names.IDENTIFIED_TEX
    head = ""
    if ok:
        head = (f"{_series([tex[f] for f in ok])} stay at {'its' if len(ok) == 1 else 'their'} handbook "
                f"value{'' if len(ok) == 1 else 's'} because fitting {'it' if len(ok) == 1 else 'any of them'} "
                "would lower the loss by less than the evidence can tell apart; ")
    gains = _series([latex.fmt(v[f]["gain"], 2) for f in bad])
    text = (f"{head}{_series([tex[f] for f in bad])}, one at a time, would lower it by {gains} against a "
            f"threshold of {latex.fmt(delta, 2)}")
    ends = [f for f in bad if f in refit.get("at_undeclared_bound", [])]
    if ends:
        where = _series([f"{tex[f]} to {latex.fmt(refit['values'][f], 2)}\\,m" for f in ends])
        text += (f", but refitted together with the continuous values they move to ends of their ranges that no "
                 f"source declares a physical limit ({where}; loss {latex.fmt(refit['loss'], 1)} against "
                 f"{latex.fmt(refit['start_loss'], 1)}), where no value is adopted, so they are held too "
                 "(notebook~00)")
    else:
        text += ", and they are held although their profiles do not justify it (notebook~00)"
    return text


def bounds_note(result: Mapping) -> str:
    """A sentence on the adopted values at an end of their range, or an empty string when there are none.

    Parameters
    ----------
    result : Mapping
        An identification result (``profiles["continuous"]``: ``at_bound``, ``physical_limit``,
        ``at_undeclared_bound`` per value).

    Returns
    -------
    str
        LaTeX text.

    Examples
    --------
    >>> bounds_note({"profiles": {"continuous": {"b_yd": {"at_bound": "", "physical_limit": ""}}}})
    ''
    """
    cont = result.get("profiles", {}).get("continuous", {})
    tex = names.IDENTIFIED_TEX
    side = {"min": "lower", "max": "upper"}
    declared = [f for f, r in cont.items() if r.get("at_bound") and not r.get("at_undeclared_bound", True)]
    undeclared = [f for f, r in cont.items() if r.get("at_undeclared_bound", False) is True]
    out = []
    if declared:
        what = _series([f"{tex[f]} at its declared {side[cont[f]['at_bound']]} limit" for f in declared])
        out.append(f"The fit stops with {what}, the loss still falling towards it: the evidence would put it "
                   "beyond the physical limit, a sign that our model and the paper's differ "
                   "where the text is silent.")
    if undeclared:
        out.append(f"The fit stops at an undeclared end of a range ({_series([tex[f] for f in undeclared])}): a "
                   "sign that our model and the paper's differ where the text is silent, not a value to adopt.")
    return " ".join(out)


def refit_table(result: Mapping, refit: Mapping) -> pd.DataFrame:
    """The held-refit check beside the identified values, one row per value refitted.

    Parameters
    ----------
    result : Mapping
        The identification result (``chosen``; the held values' ``kept``).
    refit : Mapping
        Its :func:`robusthunt.identification.held_refit.held_refit`.

    Returns
    -------
    pd.DataFrame
        Index: the fields (SI values); columns ``identified``, ``refitted``, ``at end`` (the end's
        side, ``min`` / ``max`` or empty), ``declared limit``; a last row ``fit loss``.
    """
    kept = {f: h["kept"] for f, h in result["held"].items()}
    rows = {f: {"identified": result["chosen"].get(f, kept.get(f)), "refitted": x,
                "at end": refit["bounds"][f]["at_bound"], "declared limit": refit["bounds"][f]["physical_limit"]}
            for f, x in refit["values"].items()}
    rows["fit loss"] = {"identified": refit["start_loss"], "refitted": refit["loss"], "at end": "",
                        "declared limit": ""}
    return pd.DataFrame(rows).T


def macros(result: Mapping, refit: Mapping) -> dict[str, str]:
    """``physHeldVerdict`` (:func:`held_verdict`) and ``physBoundsNote`` (:func:`bounds_note`).

    Parameters
    ----------
    result : Mapping
        The physical model's identification result.
    refit : Mapping
        Its held-refit check.

    Returns
    -------
    dict of str to str
        Macro name (no backslash) → LaTeX text.
    """
    return {"physHeldVerdict": held_verdict(result, refit), "physBoundsNote": bounds_note(result)}
