"""The sampling choices of the two robustness indices (``index_settings.toml`` of each model).

:class:`IndexSettings` is part of the model object (:class:`robusthunt.model.setup.Setup`,
field ``settings``), so it lives in the model layer, beside the vehicle and the hunting rule;
:mod:`robusthunt.analysis.indices` computes the indices with it and re-exports these names.
"""
from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path

import numpy as np

from ..errors import RobusthuntError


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

    def replace(self, **changes) -> IndexSettings:
        """A copy with some fields replaced (validated again), e.g. ``replace(n_par=50)``.

        Parameters
        ----------
        **changes
            New values of fields of :class:`IndexSettings`.

        Returns
        -------
        IndexSettings
            The new settings; these are unchanged.
        """
        return dataclasses.replace(self, **changes)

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


def load_index_settings(path: str | Path) -> IndexSettings:
    """Read an index-settings file (a named model's: ``rh.load(name).settings``).

    Parameters
    ----------
    path : str | Path
        The settings file.

    Returns
    -------
    IndexSettings
        The settings; :class:`IndexSettingsError` naming the file and field otherwise.
    """
    path = Path(path)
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
