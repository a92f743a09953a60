"""The named models: a :class:`Setup` (vehicle, hunting rule, index settings), loaded by name.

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

Naming decision: the class is called ``Setup``, not ``Model``, because
:class:`robusthunt.model.car.Model` is the car itself (its coordinates, bodies and elements); a
``Setup`` is what an analysis is run with: the vehicle data, the rule that picks the hunting
mode and the sampling of the robustness indices, under one name.
"""
from __future__ import annotations

import dataclasses
import tomllib

from .. import paths
from ..errors import RobusthuntError
from ..model.modes import HuntingRule, load_hunting_rule
from ..model.vehicle import Vehicle, load_vehicle
from .indices import IndexSettings, load_index_settings

#: the name of the default model (its files: :func:`robusthunt.paths.model_files`)
DEFAULT = paths.DEFAULT_MODEL
#: the environment variable the command line reads for its ``--model`` default
ENVIRONMENT = "ROBUSTHUNT_MODEL"


class ModelError(RobusthuntError):
    """An unknown model name."""


@dataclasses.dataclass(frozen=True)
class Setup:
    """One model of the analysis: a vehicle (SI), its hunting-mode rule and the index settings.

    Frozen and compared by value (the vehicle by its values, not its file), so a ``Setup``
    is a dictionary key: caches of results computed with it are keyed by it.

    Parameters
    ----------
    name : str
        The model's name (a key of :data:`robusthunt.paths.MODELS`; a derived setup, e.g. with fewer
        ``std_par`` samples, keeps its name but is a different key).
    vehicle : Vehicle
        The vehicle parameters, SI units (:mod:`robusthunt.model.vehicle`).
    rule : HuntingRule
        Which eigenvalue is the hunting mode (:mod:`robusthunt.model.modes`, Section 2.2).
    settings : IndexSettings
        Sampling of std(ζ_par) and std(ζ_λ) (:mod:`robusthunt.analysis.indices`, Table 1).
    """

    name: str
    vehicle: Vehicle
    rule: HuntingRule
    settings: IndexSettings

    def replace(self, **changes) -> Setup:
        """A copy with some of ``vehicle``, ``rule``, ``settings`` (or ``name``) replaced.

        Parameters
        ----------
        **changes
            New values of ``vehicle``, ``rule``, ``settings`` or ``name``.

        Returns
        -------
        Setup
            The new setup; this one is unchanged.
        """
        return dataclasses.replace(self, **changes)


def names() -> tuple[str, ...]:
    """The names of the models (:data:`robusthunt.paths.MODELS`).

    Returns
    -------
    tuple[str, ...]
        The model names, e.g. ``("identified", "handbook", "physical")``.
    """
    return tuple(paths.MODELS)


def load(name: str = DEFAULT) -> Setup:
    """The model ``name`` read from its files and validated.

    Parameters
    ----------
    name : str
        One of :func:`names` (default :data:`DEFAULT`, resolved at call time).

    Returns
    -------
    Setup
        A fresh object each call; equal setups (same values) are equal keys.

    Raises
    ------
    ModelError
        For an unknown name (the message lists the known ones).
    """
    try:
        v, r, s = paths.model_files(name)
    except ValueError as exc:
        raise ModelError(str(exc)) from None
    return Setup(name, load_vehicle(v), load_hunting_rule(r), load_index_settings(s))


def resolve(setup: Setup | None) -> Setup:
    """``setup``, or when it is None the default model read from its files now (:func:`load`).

    Parameters
    ----------
    setup : Setup | None
        A model, or ``None``.

    Returns
    -------
    Setup
        The model.
    """
    return setup if setup is not None else load()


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
