"""The search's configuration (Section 2.3): the design sample of Table 2 and :class:`SearchSetup`.

:func:`sample` draws the N designs in the Table 2 box (``random``, the paper's; ``lhs``,
``sobol``); :func:`make_setup` validates the arguments of a search into a frozen
:class:`SearchSetup` (sample, thresholds of Table 1, evaluation order, model, solver,
chunks), whose :meth:`SearchSetup.config` / :meth:`SearchSetup.key` identify a run by the
values its rows depend on (:func:`search_key`, :func:`robusthunt.key.artefact_key`).
The search itself (sequential filtering, chunked runs, Dask) is :mod:`robusthunt.search.doe`.
"""
from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .. import __version__, paths
from ..analysis import models
from ..analysis.designspace import PAPER_N_SETS, PAPER_SEED, DesignSpace, load_design_space
from ..analysis.indices import IndexSettings
from ..analysis.models import Setup
from ..analysis.thresholds import Thresholds
from ..errors import DoeError
from ..key import artefact_key, canonical
from ..model import eigen, modes
from ..model.eigen import SOLVERS, solver_code
from ..model.vehicle import Vehicle
from ..names import INDEX_ORDER
from .sequential import check_order

INDEX_COLUMNS: tuple[str, ...] = INDEX_ORDER
METHODS = ("random", "lhs", "sobol")
DEFAULT_CHUNK = 250


# --------------------------------------------------------------------------- sampling

def sample(n: int, seed: int, method: str = "random", space: DesignSpace | None = None) -> np.ndarray:
    """N designs in the Table 2 box → (n, 6) in the paper's units (kN/mm, kN s/m).

    ``random`` (the paper's, Section 2.3): ``numpy.random.default_rng(seed).uniform`` on
    [0, 1)^6, row by row, scaled by :meth:`DesignSpace.scale`.  ``lhs`` and ``sobol``:
    :class:`scipy.stats.qmc.LatinHypercube` / scrambled :class:`scipy.stats.qmc.Sobol`
    with ``rng=seed`` (space-filling alternatives).  The first k rows do not depend on n
    for ``random`` and ``sobol``; for ``lhs`` they do.

    Parameters
    ----------
    n : int
        Number of designs.
    seed : int
        Seed of the sample (non-negative).
    method : str, default 'random'
        ``"random"``, ``"lhs"`` or ``"sobol"``.
    space : DesignSpace | None, default None
        The design space; ``None`` for Table 2.

    Returns
    -------
    np.ndarray
        Designs, shape (n, 6), paper units (kN/mm, kN s/m).
    """
    n = _positive_int(n, "n_sets")
    seed = _seed(seed)
    space = space if space is not None else load_design_space()
    if method == "random":
        u = np.random.default_rng(seed).uniform(size=(n, 6))
    elif method in ("lhs", "sobol"):
        from scipy.stats import qmc
        if method == "lhs":
            u = qmc.LatinHypercube(d=6, rng=seed).random(n)
        else:
            with warnings.catch_warnings():  # "balance properties ... n not a power of 2"
                warnings.simplefilter("ignore", UserWarning)
                u = qmc.Sobol(d=6, scramble=True, rng=seed).random(n)
    else:
        raise DoeError(f"method: must be one of {METHODS}, got {method!r}")
    return space.scale(u)


def _positive_int(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise DoeError(f"{name}: must be a positive integer, got {value!r}")
    return int(value)


def _seed(value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise DoeError(f"seed: must be a non-negative integer, got {value!r}")
    return int(value)


def resolve_thresholds(thresholds: Thresholds | Mapping[str, tuple[float, float]] | None,
                       base: Thresholds) -> Thresholds:
    """``base`` (the model's Table 1), or ``base`` with some ranges overridden (``{"zeta_norm": (-0.25, -0.15)}``).

    Parameters
    ----------
    thresholds : Thresholds | Mapping[str, tuple[float, float]] | None
        Thresholds, overrides ``{index: (min, max)}`` of ``base``, or ``None`` for ``base``.
    base : Thresholds
        The model's Table 1 (``setup.thresholds``).

    Returns
    -------
    Thresholds
        The thresholds; :class:`robusthunt.errors.DoeError` for an unknown index or a bad range.
    """
    if isinstance(thresholds, Thresholds):
        return thresholds
    if not thresholds:
        return base
    try:
        return base.override({k: (float(lo), float(hi)) for k, (lo, hi) in thresholds.items()})
    except (KeyError, ValueError) as exc:
        raise DoeError(str(exc.args[0]) if exc.args else str(exc)) from None


# --------------------------------------------------------------------------- configuration

@dataclasses.dataclass(frozen=True)
class SearchSetup:
    """Everything that determines the results of a search (and is shipped to workers).

    Parameters
    ----------
    n_sets : int
        Number of designs drawn.
    seed : int
        Seed of the design sample.
    method : str
        Sampling method (:data:`METHODS`).
    order : tuple[str, ...]
        Evaluation order of the four indices.
    early_reject : bool
        The exact early rejection of ``std_par`` (module docstring).
    chunk_size : int
        Designs per chunk.
    model : Setup
        The model searched with: vehicle, hunting rule, index settings and Table 1 (its ranges
        possibly overridden for this search); :attr:`vehicle`, :attr:`rule`, :attr:`settings` and
        :attr:`thresholds` are its parts.
    space : DesignSpace
        The design space (Table 2).
    solver : str, default eigen.DEFAULT_SOLVER
        Eigenvalue solver of the kernels (:data:`robusthunt.model.eigen.SOLVERS`).
    """

    n_sets: int
    seed: int
    method: str
    order: tuple[str, ...]
    early_reject: bool
    chunk_size: int
    model: Setup
    space: DesignSpace
    solver: str = eigen.DEFAULT_SOLVER

    @property
    def vehicle(self) -> Vehicle:
        """The model's vehicle, SI."""
        return self.model.vehicle

    @property
    def rule(self) -> modes.HuntingRule:
        """The model's hunting-mode rule."""
        return self.model.rule

    @property
    def settings(self) -> IndexSettings:
        """The model's index sampling settings."""
        return self.model.settings

    @property
    def thresholds(self) -> Thresholds:
        """Table 1 of the search (the model's, possibly overridden)."""
        return self.model.thresholds

    def config(self) -> dict:
        """The configuration as plain JSON data (stored in the results' metadata).

        Every value the rows depend on, by value (:func:`search_values` of it is what the
        key hashes): sizes, seed, method, order, Table 1 (``thresholds``), the early
        rejection, the vehicle's field values, the hunting rule, the index settings, the
        design space and the eigenvalue solver (LAPACK and HQR give rows that differ near
        1e-12, so the solver is a value the rows depend on).  Besides them, not keyed:
        ``chunk_size`` (any split gives the same rows; a resume needs the same chunks) and
        ``provenance`` (the vehicle file and its sha256, the package version).

        Returns
        -------
        dict
            JSON-ready configuration (see above).
        """
        return {
            "n_sets": self.n_sets,
            "seed": self.seed,
            "method": self.method,
            "order": list(self.order),
            "thresholds": self.thresholds.as_dict(),
            "std_par_early_reject": self.early_reject,
            "vehicle": canonical(self.vehicle),
            "hunting_rule": canonical(self.rule),
            "index_settings": dataclasses.asdict(self.settings),
            "design_space": self.space.edges.tolist(),
            "eigen_solver": self.solver,
            "chunk_size": self.chunk_size,
            "provenance": {"vehicle_source": _relative(self.vehicle.source), "vehicle_sha256": self.vehicle.sha256,
                           "package_version": __version__},
        }

    def key(self) -> str:
        """The search's key, :func:`search_key` of :meth:`config` (written into every chunk).

        Returns
        -------
        str
            16 hexadecimal digits.
        """
        return search_key(self.config())

    def designs(self) -> np.ndarray:
        """The search's designs, shape (n_sets, 6), paper units (:func:`sample`).

        Returns
        -------
        np.ndarray
            Shape (n_sets, 6), paper units.
        """
        return sample(self.n_sets, self.seed, self.method, self.space)

    def chunks(self) -> list[tuple[int, int]]:
        """(start, stop) design-id ranges of the chunks.

        Returns
        -------
        list[tuple[int, int]]
            ``[(0, chunk_size), (chunk_size, 2 chunk_size), ...]``, the last one ending at ``n_sets``.
        """
        return [(s, min(s + self.chunk_size, self.n_sets)) for s in range(0, self.n_sets, self.chunk_size)]


#: configuration fields that are not values of the rows: they never enter the key
NOT_KEYED = ("chunk_size", "provenance", "run")
#: the command that brings a results file of the format before key schema 1 up to date
REKEY_COMMAND = "python -m robusthunt.cli.shipped rekey PATH --model NAME"


def is_old_config(config: Mapping) -> bool:
    """Whether a stored configuration is of the format before key schema 1 (no vehicle values).

    That format named the vehicle by its file (``vehicle_sha256``, ``vehicle_source``) and
    recorded the solver only when not LAPACK (``eigen_solver``).

    Parameters
    ----------
    config : Mapping
        A configuration read from a results file.

    Returns
    -------
    bool
        ``True`` for the old format.
    """
    return "vehicle" not in config and "vehicle_sha256" in config


def search_values(config: Mapping) -> dict:
    """The values of a configuration that the rows depend on (:data:`NOT_KEYED` left out).

    Parameters
    ----------
    config : Mapping
        :meth:`SearchSetup.config`, or that dictionary read back from a results file.

    Returns
    -------
    dict
        The keyed fields.

    Raises
    ------
    DoeError
        For a configuration of the old format (:func:`is_old_config`), which names no vehicle values.
    """
    if "vehicle" not in config:
        raise DoeError("configuration: of the format before key schema 1 (the vehicle named by its file, "
                       f"not by its values); re-key the results file: {REKEY_COMMAND}")
    return {k: v for k, v in config.items() if k not in NOT_KEYED}


def search_key(config: Mapping) -> str:
    """The key of a search: :func:`robusthunt.key.artefact_key` of :func:`search_values`.

    Parameters
    ----------
    config : Mapping
        :meth:`SearchSetup.config`, or that dictionary read back from a results file.

    Returns
    -------
    str
        16 hexadecimal digits; the same for the configuration in memory and read back.
    """
    return artefact_key("search", search_values(config))


def _relative(path: str) -> str:
    try:
        return str(Path(path).resolve().relative_to(paths.ROOT))
    except (ValueError, OSError):
        return str(path)


def make_setup(n_sets: int = PAPER_N_SETS, seed: int = PAPER_SEED, thresholds=None, order=None, method: str = "random",
               early_reject: bool = True, chunk_size: int = DEFAULT_CHUNK, setup: Setup | None = None,
               space: DesignSpace | None = None, solver: str = eigen.DEFAULT_SOLVER, *,
               settings: IndexSettings | None = None) -> SearchSetup:
    """Validate the arguments of a search → its :class:`SearchSetup`.

    ``setup`` is the model (:class:`robusthunt.models.Setup`: vehicle, hunting rule, index
    settings), default the default model read from its files at call time; ``settings``
    replaces ``setup.settings``.  Thresholds and the design space default to ``data/``.

    Parameters
    ----------
    n_sets : int, default PAPER_N_SETS
        Number of designs (the paper: :data:`robusthunt.analysis.designspace.PAPER_N_SETS`).
    seed : int, default PAPER_SEED
        Seed of the design sample.
    thresholds : Thresholds, Mapping or None
        Table 1 of the search, or overrides of the ranges of ``setup.thresholds`` (:func:`resolve_thresholds`);
        ``None`` for ``setup.thresholds``.
    order : sequence of str, str or None
        Evaluation order (:func:`robusthunt.search.sequential.check_order`).
    method : str, default 'random'
        ``"random"``, ``"lhs"`` or ``"sobol"``.
    early_reject : bool, default True
        The exact early rejection of ``std_par``.
    chunk_size : int, default DEFAULT_CHUNK
        Designs per chunk.
    setup : Setup | None, default None
        The model; ``None`` for the default model read from its files.
    space : DesignSpace | None, default None
        The design space; ``None`` for Table 2.
    solver : str, default eigen.DEFAULT_SOLVER
        Eigenvalue solver (:data:`robusthunt.model.eigen.SOLVERS`).
    settings : IndexSettings | None, default None
        Replaces ``setup.settings``.

    Returns
    -------
    SearchSetup
        The validated configuration; :class:`robusthunt.errors.DoeError` naming the bad argument otherwise.
    """
    n_sets = _positive_int(n_sets, "n_sets")
    seed = _seed(seed)
    if method not in METHODS:
        raise DoeError(f"method: must be one of {METHODS}, got {method!r}")
    chunk_size = _positive_int(chunk_size, "chunk_size")
    setup = models.resolve(setup)
    model = setup.replace(thresholds=resolve_thresholds(thresholds, setup.thresholds),
                          settings=settings if settings is not None else setup.settings)
    return SearchSetup(n_sets=n_sets, seed=seed, method=method, order=check_order(order),
                       early_reject=bool(early_reject), chunk_size=chunk_size, model=model,
                       space=space if space is not None else load_design_space(),
                       solver=SOLVERS[solver_code(solver)])
