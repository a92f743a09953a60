"""The model object :class:`Setup` (vehicle, hunting rule, index settings, Table 1) and its default.

Every public compute function of the package takes the model as one keyword argument,
``setup`` (default ``None``: the default model), never as a vehicle and a rule apart; it
turns ``None`` into the default model with :func:`resolve`, the one place that loads the
default model (a test greps that no other place does).  The loaders below it
(:func:`robusthunt.model.vehicle.load_vehicle`, :func:`robusthunt.model.modes.load_hunting_rule`,
:func:`robusthunt.model.index_settings.load_index_settings`) take a file and have no default.

Home: this module is in the model layer, the lowest subpackage, because the functions that
take ``setup`` start there (:mod:`robusthunt.model.stability`: ζ, critical speeds, root loci)
and may import only their own layer; what a ``Setup`` holds lives in this layer too (the
vehicle, the rule, :mod:`robusthunt.model.index_settings`, Table 1 in
:mod:`robusthunt.model.table1`).  :mod:`robusthunt.analysis.models` re-exports these names and
adds what belongs to the analysis (the side-by-side model, the handbook record).

Naming decision: the class is called ``Setup``, not ``Model``, because
:class:`robusthunt.model.car.Model` is the car itself (its coordinates, bodies and elements); a
``Setup`` is what an analysis is run with.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

from .. import paths
from ..errors import RobusthuntError
from .index_settings import IndexSettings, load_index_settings
from .modes import HuntingRule, load_hunting_rule
from .table1 import Thresholds, load_thresholds
from .vehicle import Vehicle, load_vehicle

#: the name of the default model (its files: :func:`robusthunt.paths.model_files`)
DEFAULT = paths.DEFAULT_MODEL


class ModelError(RobusthuntError):
    """An unknown model name."""


@dataclasses.dataclass(frozen=True)
class Setup:
    """One model of the analysis: vehicle (SI), hunting-mode rule, index settings and Table 1.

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
        Sampling of std(ζ_par) and std(ζ_λ) (:mod:`robusthunt.model.index_settings`).
    thresholds : Thresholds
        Table 1: the speed, conicity and accepted range of each index (:mod:`robusthunt.model.table1`);
        every model is loaded with the paper's ``robusthunt/data/paper/thresholds.csv``.

    Examples
    --------
    >>> import robusthunt as rh
    >>> setup = rh.load()
    >>> setup.name, setup.thresholds["zeta_norm"].speed_kmh, setup.settings.n_par
    ('physical', 350.0, 1000)
    >>> setup.replace(settings=setup.settings.replace(n_par=50)).settings.n_par
    50
    """

    name: str
    vehicle: Vehicle
    rule: HuntingRule
    settings: IndexSettings
    thresholds: Thresholds

    def replace(self, **changes) -> Setup:
        """A copy with some of ``vehicle``, ``rule``, ``settings``, ``thresholds`` (or ``name``) replaced.

        Parameters
        ----------
        **changes
            New values of ``vehicle``, ``rule``, ``settings``, ``thresholds`` or ``name``.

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
    """The model ``name`` read from its files and validated, with Table 1.

    Parameters
    ----------
    name : str
        One of :func:`names` (default :data:`DEFAULT`).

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
        files = paths.model_files(name)
    except ValueError as exc:
        raise ModelError(str(exc)) from None
    return from_files(name, *files)


def from_files(name: str, vehicle_file: str | Path, rule_file: str | Path, settings_file: str | Path) -> Setup:
    """A model read from its three files, with the paper's Table 1 (``robusthunt/data/paper/thresholds.csv``).

    Parameters
    ----------
    name : str
        The name the model is given.
    vehicle_file : str | Path
        Its vehicle file (:func:`robusthunt.model.vehicle.load_vehicle`).
    rule_file : str | Path
        Its hunting-rule file (:func:`robusthunt.model.modes.load_hunting_rule`).
    settings_file : str | Path
        Its index-settings file (:func:`robusthunt.model.index_settings.load_index_settings`).

    Returns
    -------
    Setup
        The validated model.
    """
    return Setup(name, load_vehicle(vehicle_file), load_hunting_rule(rule_file), load_index_settings(settings_file),
                 load_thresholds(paths.THRESHOLDS))


def resolve(setup: Setup | None) -> Setup:
    """``setup``, or when it is None the default model read from its files now (:func:`load`).

    The one place where ``None`` becomes the default model.

    Parameters
    ----------
    setup : Setup | None
        A model, or ``None``.

    Returns
    -------
    Setup
        The model.
    """
    return setup if setup is not None else load(DEFAULT)
