"""The four robust-stability indices of Table 1 (Section 2.2).

* ``zeta_low``   — hunting ζ at 200 km/h, λ = 0.05 (low-conicity stability);
* ``zeta_norm``  — hunting ζ at 350 km/h, λ = 0.17 (normal-conicity stability);
* ``std_par``    — std of ζ at 350 km/h, λ = 0.17 over 1000 perturbed designs, each of the
  six parameters times an independent factor U(0.8, 1.2) (suspension robustness);
* ``std_lambda`` — std of ζ at 350 km/h over λ evenly spread on 0.05–0.30 (conicity
  robustness).

Speeds and conicities come from Table 1 (``setup.thresholds``, ``robusthunt/data/paper/thresholds.csv``); sample
sizes, seed and ddof from the model's index settings (``setup.settings``,
:mod:`robusthunt.model.index_settings`, re-exported here).  Every function takes the model as
``setup`` (default the default model, :func:`robusthunt.model.setup.resolve`).
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd

from ..model import batch_kernels, eigen, modes, statespace, units
from ..model.index_settings import IndexSettings, IndexSettingsError, load_index_settings
from ..model.setup import Setup, resolve
from ..model.stability import as_designs, kernel_inputs
from ..model.table1 import Thresholds
from ..model.vehicle import Vehicle
from ..names import INDEX_NAMES

__all__ = ["IndexSettings", "IndexSettingsError", "load_index_settings", "Evaluator", "evaluator", "robust_indices"]


@dataclasses.dataclass
class Evaluator:
    """Computes each index for a batch of designs (the kernels, with all set-up done once).

    Build with :func:`evaluator`; each method takes (n, 6) designs in the paper's units.
    ``solver`` names the eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model: vehicle, hunting-mode rule, index settings and Table 1 (the speed and conicity of
        each index).
    solver : str, default eigen.DEFAULT_SOLVER
        Eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).
    """

    setup: Setup
    solver: str = eigen.DEFAULT_SOLVER

    @property
    def vehicle(self) -> Vehicle:
        """The model's vehicle, SI."""
        return self.setup.vehicle

    @property
    def rule(self) -> modes.HuntingRule:
        """The model's hunting-mode rule."""
        return self.setup.rule

    @property
    def settings(self) -> IndexSettings:
        """The model's sampling choices of std(ζ_par) and std(ζ_λ)."""
        return self.setup.settings

    @property
    def thresholds(self) -> Thresholds:
        """Table 1 of the model (the speed and conicity of each index)."""
        return self.setup.thresholds

    def __post_init__(self):
        self._solver = eigen.solver_code(self.solver)
        self.parts = statespace.system_parts(self.vehicle)
        self.kin = kernel_inputs(self.parts, self.rule)
        self._basis: dict[tuple[float, float], np.ndarray] = {}
        self._factors = self.settings.factors()

    def basis(self, speed_kmh: float, conicity: float) -> np.ndarray:
        """The affine basis of A at one condition, built once and kept.

        Parameters
        ----------
        speed_kmh : float
            Running speed, km/h.
        conicity : float
            Equivalent conicity λ.

        Returns
        -------
        np.ndarray
            Shape (7, nstate, nstate) (:func:`robusthunt.model.statespace.affine_basis`).
        """
        key = (float(speed_kmh), float(conicity))
        if key not in self._basis:
            self._basis[key] = statespace.affine_basis(self.parts, float(units.kmh_to_ms(speed_kmh)), float(conicity))
        return self._basis[key]

    def _theta(self, designs):
        return statespace.design_coefficients(units.design_to_si(designs))

    def zeta_at(self, designs, index: str) -> np.ndarray:
        """Hunting ζ of each design at the speed and conicity of one index of Table 1.

        Parameters
        ----------
        designs : array_like, shape (n, 6)
            Designs in the paper's units.
        index : str
            ``"zeta_low"`` or ``"zeta_norm"`` (any index of the thresholds).

        Returns
        -------
        np.ndarray
            ζ, shape (n,); NaN where no mode fits the rule.
        """
        cond = self.thresholds[index]
        return batch_kernels.hunting_zeta_batch(self.basis(cond.speed_kmh, cond.conicity), self._theta(designs),
                                                *self.kin, self._solver)[0]

    def zeta_low(self, designs) -> np.ndarray:
        """ζ_low for each design.

        Parameters
        ----------
        designs : array_like, shape (n, 6)
            Designs in the paper's units.

        Returns
        -------
        np.ndarray
            ζ_low (200 km/h, λ = 0.05, Table 1), shape (n,).
        """
        return self.zeta_at(designs, "zeta_low")

    def zeta_norm(self, designs) -> np.ndarray:
        """ζ_norm for each design.

        Parameters
        ----------
        designs : array_like, shape (n, 6)
            Designs in the paper's units.

        Returns
        -------
        np.ndarray
            ζ_norm (350 km/h, λ = 0.17, Table 1), shape (n,).
        """
        return self.zeta_at(designs, "zeta_norm")

    def std_lambda(self, designs) -> np.ndarray:
        """std(ζ_λ) for each design (NaN if ζ is NaN at any conicity).

        Parameters
        ----------
        designs : array_like, shape (n, 6)
            Designs in the paper's units.

        Returns
        -------
        np.ndarray
            std(ζ_λ) over :meth:`IndexSettings.conicities` at the speed of Table 1, shape (n,).
        """
        cond = self.thresholds["std_lambda"]
        bases = np.array([self.basis(cond.speed_kmh, c) for c in self.settings.conicities()])
        z = batch_kernels.hunting_zeta_multi(bases, self._theta(designs), *self.kin, self._solver)
        return np.std(z, axis=1, ddof=self.settings.ddof_lambda)

    def std_par(self, designs, reject_above: float = math.inf) -> tuple[np.ndarray, np.ndarray]:
        """std(ζ_par) and the number of perturbed designs evaluated, for each design.

        With a finite ``reject_above`` a design stops once a proven lower bound of its std
        exceeds it (see :func:`robusthunt.model.batch_kernels.std_par_batch`); its value is then that
        bound and its count is below ``n_par``.  The pass/fail verdict is unchanged.

        Parameters
        ----------
        designs : array_like, shape (n, 6)
            Designs in the paper's units.
        reject_above : float, default math.inf
            Early-stop bound on the std; ``inf`` to evaluate every perturbed design.

        Returns
        -------
        std : np.ndarray
            std(ζ_par), shape (n,) (a lower bound where stopped early).
        n_used : np.ndarray
            Perturbed designs evaluated, shape (n,).
        """
        cond = self.thresholds["std_par"]
        d = units.design_to_si(np.atleast_2d(designs))
        return batch_kernels.std_par_batch(self.basis(cond.speed_kmh, cond.conicity), d, self._factors, *self.kin,
                                     self.settings.ddof_par, float(reject_above), self._solver)

    def compute(self, index: str, designs, reject_above: float = math.inf) -> np.ndarray:
        """One index by name, for each design.

        Parameters
        ----------
        index : str
            One of :data:`robusthunt.names.INDEX_NAMES`.
        designs : array_like, shape (n, 6)
            Designs in the paper's units.
        reject_above : float, default math.inf
            For ``std_par``: the early-stop bound (:meth:`std_par`).

        Returns
        -------
        np.ndarray
            The index, shape (n,), dimensionless.
        """
        if index == "std_par":
            return self.std_par(designs, reject_above)[0]
        if index not in INDEX_NAMES:
            raise KeyError(f"unknown index {index!r}; known: {INDEX_NAMES}")
        return getattr(self, index)(designs)


def evaluator(setup: Setup | None = None, solver: str = eigen.DEFAULT_SOLVER, *,
              settings: IndexSettings | None = None) -> Evaluator:
    """An :class:`Evaluator` of the model ``setup``.

    Parameters
    ----------
    setup : Setup | None, default None
        The model (vehicle, hunting rule, index settings, Table 1); ``None`` for the default model
        (:func:`robusthunt.model.setup.resolve`).
    solver : str, default eigen.DEFAULT_SOLVER
        Eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).
    settings : IndexSettings | None, default None
        Replaces ``setup.settings`` (e.g. fewer std(ζ_par) samples).

    Returns
    -------
    Evaluator
        The evaluator, with the set-up done once.
    """
    setup = resolve(setup)
    return Evaluator(setup if settings is None else setup.replace(settings=settings), solver)


def robust_indices(designs, setup: Setup | None = None, index: list[str] | None = None, *,
                   settings: IndexSettings | None = None, solver: str = eigen.DEFAULT_SOLVER) -> pd.DataFrame:
    """The four indices of Table 1 for each design → DataFrame (zeta_low, zeta_norm, std_par, std_lambda).

    Parameters
    ----------
    designs : array_like
        (n, 6) or (6,) in the paper's units (kN/mm, kN s/m).
    setup : Setup | None, default None
        The model (vehicle, hunting rule, index settings, Table 1 as ``setup.thresholds``);
        ``None`` for the default model (:func:`robusthunt.model.setup.resolve`).
    index : list of str, optional
        Row labels of the result.
    settings : IndexSettings, optional
        Replaces ``setup.settings``.
    solver : str, default eigen.DEFAULT_SOLVER
        Eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).

    Returns
    -------
    pandas.DataFrame
        The four indices [-] of every design (no filtering; see :mod:`robusthunt.search.doe` for
        the sequential search).

    Examples
    --------
    Set s1 of Table 3 under the default model, with 50 perturbed designs for std(ζ_par):

    >>> import robusthunt as rh
    >>> setup = rh.load()
    >>> setup = setup.replace(settings=setup.settings.replace(n_par=50))
    >>> s1 = [88.4, 5.92, 4009, 43.6, 6.67, 15.4]
    >>> rh.robust_indices(s1, setup, index=["s1"]).round(3)
        zeta_low  zeta_norm  std_par  std_lambda
    s1    -0.237     -0.232     0.04       0.094
    """
    d, _ = as_designs(designs)
    ev = evaluator(setup, solver, settings=settings)
    return pd.DataFrame({name: ev.compute(name, d) for name in INDEX_NAMES}, index=index)
