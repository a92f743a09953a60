"""The four robust-stability indices of Table 1 (Section 2.2).

* ``zeta_low``   — hunting ζ at 200 km/h, λ = 0.05 (low-conicity stability);
* ``zeta_norm``  — hunting ζ at 350 km/h, λ = 0.17 (normal-conicity stability);
* ``std_par``    — std of ζ at 350 km/h, λ = 0.17 over 1000 perturbed designs, each of the
  six parameters times an independent factor U(0.8, 1.2) (suspension robustness);
* ``std_lambda`` — std of ζ at 350 km/h over λ evenly spread on 0.05–0.30 (conicity
  robustness).

Speeds and conicities come from ``robusthunt/data/paper/thresholds.csv`` (Table 1); sample sizes, seed and
ddof from a model's ``index_settings.toml`` (the choices are written down there).
"""
from __future__ import annotations

import dataclasses
import math
import tomllib
from pathlib import Path
from typing import Protocol

import numpy as np
import pandas as pd

from .. import paths
from ..errors import RobusthuntError
from ..model import batch_kernels, eigen, modes, statespace, units
from ..model.stability import as_designs, kernel_inputs, resolve
from ..model.vehicle import Vehicle
from ..names import INDEX_NAMES
from .thresholds import Thresholds, load_thresholds


class IndexSettingsError(RobusthuntError):
    """A bad index-settings file."""


@dataclasses.dataclass(frozen=True)
class IndexSettings:
    """Sampling choices of the two robustness indices (a model's ``index_settings.toml``).

    Parameters
    ----------
    n_par : int, default 1000
        Number of perturbed designs of std(ζ_par) (Section 2.2: 1000).
    relative_range : float, default 0.2
        Half-width r of the uniform perturbation factor U(1 - r, 1 + r) (Section 2.2: ±20 %).
    seed : int, default 20230101
        Seed of the perturbation factors.
    ddof_par : int, default 1
        Delta degrees of freedom of std(ζ_par), 0 or 1.
    conicity_min : float, default 0.05
        Lowest conicity of std(ζ_λ) (Section 2.2: 0.05).
    conicity_max : float, default 0.3
        Highest conicity of std(ζ_λ) (Section 2.2: 0.30).
    n_conicities : int, default 26
        Number of evenly spaced conicities of std(ζ_λ).
    ddof_lambda : int, default 1
        Delta degrees of freedom of std(ζ_λ), 0 or 1.
    """

    n_par: int = 1000
    relative_range: float = 0.20
    seed: int = 20230101
    ddof_par: int = 1
    conicity_min: float = 0.05
    conicity_max: float = 0.30
    n_conicities: int = 26
    ddof_lambda: int = 1

    def __post_init__(self):
        if self.n_par < 2 or self.n_conicities < 2:
            raise IndexSettingsError("index settings: n_samples and n_conicities must be >= 2")
        if not 0 < self.relative_range < 1:
            raise IndexSettingsError(f"index settings: std_par.relative_range must be in (0, 1), got "
                                     f"{self.relative_range}")
        if not 0 < self.conicity_min < self.conicity_max:
            raise IndexSettingsError(
                f"index settings: need 0 < std_lambda.conicity_min < conicity_max, got {self.conicity_min}, "
                f"{self.conicity_max}")
        for name in ("ddof_par", "ddof_lambda"):
            if getattr(self, name) not in (0, 1):
                raise IndexSettingsError(f"index settings: {name} must be 0 or 1")

    def factors(self) -> np.ndarray:
        """The (n_par, 6) perturbation factors, U(1 - r, 1 + r), the same for every design.

        Returns
        -------
        np.ndarray
            Shape (n_par, 6), dimensionless, drawn from ``seed``.
        """
        rng = np.random.default_rng(self.seed)
        r = self.relative_range
        return rng.uniform(1.0 - r, 1.0 + r, size=(self.n_par, 6))

    def conicities(self) -> np.ndarray:
        """The conicity grid of ``std_lambda``.

        Returns
        -------
        np.ndarray
            Shape (n_conicities,), from ``conicity_min`` to ``conicity_max``.
        """
        return np.linspace(self.conicity_min, self.conicity_max, self.n_conicities)


def load_index_settings(path: str | Path | None = None) -> IndexSettings:
    """Read a model's ``index_settings.toml`` (``path``).

    Parameters
    ----------
    path : str | Path | None, default None
        The settings file; ``None`` for the default model's (:data:`robusthunt.paths.DEFAULT_MODEL`).

    Returns
    -------
    IndexSettings
        The settings; :class:`IndexSettingsError` naming the file and field otherwise.
    """
    path = Path(path) if path is not None else paths.model_files(paths.DEFAULT_MODEL)[2]
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        p, l = data["std_par"], data["std_lambda"]
        return IndexSettings(n_par=int(p["n_samples"]), relative_range=float(p["relative_range"]),
                             seed=int(p["seed"]), ddof_par=int(p["ddof"]),
                             conicity_min=float(l["conicity_min"]), conicity_max=float(l["conicity_max"]),
                             n_conicities=int(l["n_conicities"]), ddof_lambda=int(l["ddof"]))
    except KeyError as exc:
        raise IndexSettingsError(f"{path}: field {exc.args[0]!r} missing") from None
    except (OSError, tomllib.TOMLDecodeError, TypeError, ValueError) as exc:
        raise IndexSettingsError(f"{path}: {exc}") from None


class ModelParts(Protocol):
    """What the indices need of a model: a :class:`robusthunt.models.Setup` (defined there, since
    :mod:`robusthunt.models` builds on this module)."""

    @property
    def vehicle(self) -> Vehicle:
        """The vehicle, SI."""

    @property
    def rule(self) -> modes.HuntingRule:
        """The hunting-mode rule."""

    @property
    def settings(self) -> IndexSettings:
        """The sampling choices of the robustness indices."""


@dataclasses.dataclass
class Evaluator:
    """Computes each index for a batch of designs (the kernels, with all set-up done once).

    Build with :func:`evaluator`; each method takes (n, 6) designs in the paper's units.
    ``solver`` names the eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle, SI.
    rule : modes.HuntingRule
        The hunting-mode rule.
    settings : IndexSettings
        Sampling choices of std(ζ_par) and std(ζ_λ).
    thresholds : Thresholds
        Table 1: the speed and conicity of each index.
    solver : str, default eigen.DEFAULT_SOLVER
        Eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).
    """

    vehicle: Vehicle
    rule: modes.HuntingRule
    settings: IndexSettings
    thresholds: Thresholds
    solver: str = eigen.DEFAULT_SOLVER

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


def evaluator(setup: ModelParts | None = None, thresholds: Thresholds | None = None,
              solver: str = eigen.DEFAULT_SOLVER, *, settings: IndexSettings | None = None) -> Evaluator:
    """An :class:`Evaluator` of the model ``setup``.

    Parameters
    ----------
    setup : ModelParts | None, default None
        The model (vehicle, hunting rule, index settings); default the default model read from its files at
        call time (:func:`robusthunt.models.load`).
    thresholds : Thresholds | None, default None
        Table 1 (speeds and conicities of the indices); default ``robusthunt/data/paper/thresholds.csv``.
    solver : str, default eigen.DEFAULT_SOLVER
        Eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).
    settings : IndexSettings | None, default None
        Replaces ``setup.settings`` (e.g. fewer std(ζ_par) samples).

    Returns
    -------
    Evaluator
        The evaluator, with the set-up done once.
    """
    if setup is not None:
        vehicle, rule, base = setup.vehicle, setup.rule, setup.settings
    else:
        vehicle, rule = resolve(None, None)
        base = load_index_settings(paths.model_files(paths.DEFAULT_MODEL)[2]) if settings is None else settings
    return Evaluator(vehicle, rule, settings if settings is not None else base,
                     thresholds if thresholds is not None else load_thresholds(), solver)


def robust_indices(designs, setup: ModelParts | None = None, thresholds: Thresholds | None = None,
                   index: list[str] | None = None, *, settings: IndexSettings | None = None) -> pd.DataFrame:
    """The four indices of Table 1 for each design → DataFrame (zeta_low, zeta_norm, std_par, std_lambda).

    Parameters
    ----------
    designs : array_like
        (n, 6) or (6,) in the paper's units (kN/mm, kN s/m).
    setup : robusthunt.models.Setup, optional
        The model; default the default model read from its files at call time.
    thresholds : Thresholds, optional
        Table 1; default ``robusthunt/data/paper/thresholds.csv``.
    index : list of str, optional
        Row labels of the result.
    settings : IndexSettings, optional
        Replaces ``setup.settings``.

    Returns
    -------
    pandas.DataFrame
        The four indices [-] of every design (no filtering; see :mod:`robusthunt.search.doe` for
        the sequential search).
    """
    d, _ = as_designs(designs)
    ev = evaluator(setup, thresholds, settings=settings)
    return pd.DataFrame({name: ev.compute(name, d) for name in INDEX_NAMES}, index=index)
