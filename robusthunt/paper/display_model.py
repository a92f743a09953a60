"""Descriptions of the model for the notebooks, from its own files and values: the hunting rule in
words, the named models, the coordinates and states, and which Appendix Table 1 values it changes.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import pandas as pd

from .. import paths
from ..analysis.models import Setup
from .display_frames import SAME
from .display_text import plain

if TYPE_CHECKING:
    from IPython.display import Markdown


def rule_text(rule) -> str:
    """A hunting-mode rule (:class:`robusthunt.model.modes.HuntingRule`) in words, from its values:
    the frequency band, the wheelsets' least kinetic-energy share and, where the rule has one,
    the frames' largest share (its frame clause).

    Parameters
    ----------
    rule : HuntingRule
        The rule.

    Returns
    -------
    str
        One clause, e.g. "a mode of 0.5–12 Hz whose wheelsets carry a kinetic-energy share of at
        least 0.02 and whose bogie frames carry at most 0.8 of it".
    """
    text = (f"a mode of {plain(rule.f_min_hz)}–{plain(rule.f_max_hz)} Hz whose wheelsets carry a kinetic-energy "
            f"share of at least {plain(rule.min_wheelset_share)}")
    if rule.max_frame_share < 1.0:
        text += f" and whose bogie frames carry at most {plain(rule.max_frame_share)} of it"
    if math.isfinite(rule.max_frame_relative):
        text += (f" and whose frames' motion relative to rigid bogies carries at most {plain(rule.max_frame_relative)}"
                 " of it")
    return text


#: What distinguishes each named model (its role; the values come from its files)
MODEL_ROLES = {"physical": "the default: its rule was fixed by the physics before any fit, and the vehicle values "
                           "the paper leaves out were identified under it",
               "identified": "the first identification, kept beside it: its rule and its conicity grid were fitted",
               "handbook": "nothing fitted: handbook values for what the paper leaves out"}


def models_markdown(setups: Mapping[str, Setup]):  # returns IPython.display.Markdown (imported lazily)
    """The named models, one bullet each, from their own files: folder, hunting rule
    (:func:`rule_text`) and how the two robustness indices are sampled.

    Parameters
    ----------
    setups : Mapping[str, robusthunt.models.Setup]
        Model name → its set-up (:func:`robusthunt.analysis.models.load`).

    Returns
    -------
    IPython.display.Markdown
        The bullets.
    """
    from IPython.display import Markdown

    lines = []
    for name, s in setups.items():
        folder = Path(os.path.relpath(s.vehicle.source, paths.ROOT)).parent.as_posix() if getattr(
            s.vehicle, "source", None) else ""
        st = s.settings
        lines.append(f"* **{name}** (`{folder}/`), {MODEL_ROLES.get(name, 'a named model')}. Hunting: "
                     f"{rule_text(s.rule)}. std(ζ<sub>λ</sub>) over {st.n_conicities:,} conicities from "
                     f"{plain(st.conicity_min)} to {plain(st.conicity_max)} (ddof {st.ddof_lambda}); "
                     f"std(ζ<sub>par</sub>) over {st.n_par:,} perturbations of ±{plain(100 * st.relative_range)} % "
                     f"(ddof {st.ddof_par}).")
    return Markdown("\n".join(lines))


def coordinates_markdown(mdl, parts) -> Markdown:
    """Notebook 01's sentence on the coordinates and states, from the built model.

    Parameters
    ----------
    mdl : robusthunt.model.car.CarModel
        The model (``ndof``, ``node_names``).
    parts : robusthunt.model.statespace.SystemParts
        Its state-space parts (``nstate``).

    Returns
    -------
    IPython.display.Markdown
        The sentence.
    """
    from IPython.display import Markdown

    n_nodes = len(mdl.node_names)
    return Markdown(f"{mdl.ndof} body coordinates plus one massless node per Maxwell damper ({n_nodes}): "
                    f"{mdl.ndof + n_nodes} coordinates. The nodes are kept as first-order states (the dashpot "
                    f"elongations), so the state vector has 2·{mdl.ndof} + {n_nodes} = {parts.nstate} entries.")


def vehicle_markdown(vehicle_table: pd.DataFrame) -> Markdown:
    """Which values of Appendix Table 1 the model uses as printed and which it changes, from a
    :func:`~robusthunt.paper.display_frames.vehicle_frame` table (so that no sentence says more than the table).

    Parameters
    ----------
    vehicle_table : pd.DataFrame
        A :func:`~robusthunt.paper.display_frames.vehicle_frame` table.

    Returns
    -------
    IPython.display.Markdown
        The sentence.
    """
    from IPython.display import Markdown

    changed = vehicle_table[vehicle_table["status"] != SAME]
    text = f"The model uses {len(vehicle_table) - len(changed)} of the {len(vehicle_table)} values as printed"
    if len(changed):
        text += "; it changes " + "; ".join(
            f"{r['symbol']} ({r['definition'][:1].lower() + r['definition'][1:]}: {r['paper']} → {r['ours']} "
            f"{r['unit']}, {r['status']})" for _, r in changed.iterrows())
    return Markdown(text + ".")


__all__ = ["rule_text", "MODEL_ROLES", "models_markdown", "coordinates_markdown", "vehicle_markdown"]
