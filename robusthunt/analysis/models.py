"""The named models: a :class:`Setup` (vehicle, hunting rule, index settings, Table 1), loaded by name.

Three models exist (:data:`robusthunt.paths.MODELS`):

* ``"physical"`` (the default, :data:`DEFAULT`, ``robusthunt/data/models/physical/``): the hunting-mode rule
  fixed by the physics before any fit (wheelsets take part, frames carry at most 0.8 of the
  mode's kinetic energy), the sampling conventions read from the text, and the values the
  paper leaves out identified under these constraints (:mod:`robusthunt.identification.identify`,
  notebooks/00_identification); its fit is predictive for every index;
* ``"identified"``: the first identification (``robusthunt/data/models/identified/``), whose rule (wheelset
  share alone) and std(ζ_λ) grid were fitted too; its rule reports frame modes as hunting and
  its fit does not predict std(ζ_λ) and std(ζ_par): kept for comparison, never adopted;
* ``"handbook"``: nothing fitted, handbook values throughout (``robusthunt/data/models/handbook/``).

There is no "model in use": a model is an explicit object, a :class:`Setup`, loaded with
:func:`load` and passed to every function that computes with it (the indices, the Table 3
comparison, the search, the population check, the identification, the paper's helpers).
Two models live side by side in one process and never disturb each other: every cache is
keyed by the object itself (a frozen, hashable dataclass compared by value).  The name of a
model is chosen only at the edges: the command line (``--model``, or the environment
variable :data:`ENVIRONMENT`, read by :mod:`robusthunt.cli.main`) and the notebooks'
parameter ``model_name`` (read by :func:`robusthunt.paper.params.model_setup`).

The object itself, :func:`load` and :func:`resolve` (the one place where ``None`` becomes the
default model) live in :mod:`robusthunt.model.setup`, in the model layer, since the functions of
:mod:`robusthunt.model.stability` take a ``setup`` too; they are re-exported here.  A ``Setup``
holds Table 1 as ``setup.thresholds``.
"""
from __future__ import annotations

import tomllib

from .. import paths
from ..model.setup import DEFAULT, ModelError, Setup, load, names, resolve

__all__ = ["DEFAULT", "ENVIRONMENT", "ModelError", "Setup", "load", "names", "resolve", "other", "handbook_record"]

#: the environment variable the command line reads for its ``--model`` default
ENVIRONMENT = "ROBUSTHUNT_MODEL"


def other(name: str) -> str:
    """The model to set beside the model ``name`` in side-by-side reports.

    Parameters
    ----------
    name : str
        A model name.

    Returns
    -------
    str
        ``"handbook"``, or the default model beside the handbook one.
    """
    return "handbook" if name != "handbook" else DEFAULT


def handbook_record() -> dict:
    """The recorded paper-size search of the handbook model (``data/handbook_search_record.toml``).

    Returns
    -------
    dict
        The record as parsed TOML; :class:`ModelError` naming the file if it cannot be read.
    """
    path = paths.DATA / "handbook_search_record.toml"
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise ModelError(f"{path}: cannot read the handbook search record: {exc}") from None
