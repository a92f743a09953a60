"""Population checks of a hunting-mode rule: frame modes never reported, no pick decided by a hair.

A rule (:class:`robusthunt.model.modes.HuntingRule`) is judged on many random designs of the
Table 2 box at every condition the indices use, not on the six published sets alone
(``data/population.toml`` lists the designs, the conditions and the criteria):

* :func:`picks` — the hunting mode the rule reports for each (design, condition): ζ,
  frequency [Hz] and the wheelset and frame kinetic-energy shares of that mode;
* :func:`moved_rules` — the rule with each threshold moved by ±``move`` toward and away
  from the populations it separates (a minimum s → (1 ∓ move)·s, a maximum c →
  1 − (1 ∓ move)·(1 − c), the band's ends by the same factor);
* :func:`check` — the frame modes reported and the fraction of picks that change under
  each move, against the criteria.

The picks use the numba kernel (:func:`robusthunt.model.batch_kernels.hunting_pick_batch`), which
:func:`robusthunt.model.stability.hunting_zeta_reference` checks in the tests.
"""
from __future__ import annotations

import dataclasses
import math
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..analysis.models import Setup, load, resolve
from ..datafiles import read_csv
from ..errors import RobusthuntError
from ..key import artefact_key
from ..model import batch_kernels, eigen, statespace, units
from ..model.modes import HuntingRule
from ..model.stability import kernel_inputs
from ..names import PARAMETER_NAMES
from ..store import cached_json

SPEC = paths.DATA / "population.toml"


class PopulationError(RobusthuntError):
    """A bad population file."""


@dataclasses.dataclass(frozen=True)
class Population:
    """The designs, conditions and criteria of ``data/population.toml``.

    Parameters
    ----------
    designs : np.ndarray
        The population's designs, shape (n, 6), paper units.
    n_perturbations : int
        How many rows of the std(ζ_par) factors are applied to every design.
    frame_mode_share : float
        Frame kinetic-energy share from which a reported mode counts as a frame mode.
    max_frame_picks : int
        Most frame modes the rule may report.
    move : float
        Relative move of each rule threshold (e.g. 0.1 for ±10 %).
    max_changed : float
        Largest fraction of evaluations whose ζ may change under a move.
    seed : int
        Seed the designs were drawn with (:func:`write_designs`).
    """

    designs: np.ndarray          # (n, 6), paper units
    n_perturbations: int
    frame_mode_share: float
    max_frame_picks: int
    move: float
    max_changed: float
    seed: int


def load_population(path: str | Path | None = None) -> Population:
    """Read ``data/population.toml`` and its designs file (errors name file and field).

    Parameters
    ----------
    path : str | Path | None, default None
        The TOML file; ``None`` for ``data/population.toml``.

    Returns
    -------
    Population
        The population; :class:`PopulationError` naming the file and field otherwise.
    """
    path = Path(path) if path is not None else SPEC
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        pop, crit = data["population"], data["criteria"]
        designs = read_csv(path.parent / pop["designs"], list(PARAMETER_NAMES))[list(PARAMETER_NAMES)].to_numpy(float)
        out = Population(designs, int(pop["n_perturbations"]), float(crit["frame_mode_share"]),
                         int(crit["max_frame_picks"]), float(crit["move"]), float(crit["max_changed"]),
                         int(pop["seed"]))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise PopulationError(f"{path}: cannot read: {exc}") from None
    except KeyError as exc:
        raise PopulationError(f"{path}: field {exc.args[0]!r}: missing") from None
    if len(designs) != int(pop["n_designs"]):
        raise PopulationError(f"{path}: field 'population.n_designs': {pop['n_designs']} but the designs file has "
                              f"{len(designs)}")
    if not 0 < out.move < 1 or not 0 <= out.max_changed < 1:
        raise PopulationError(f"{path}: field 'criteria.move' / 'criteria.max_changed': must be in (0, 1)")
    return out


def conditions(setup: Setup | None = None) -> list[tuple[str, float, float]]:
    """(index, speed [km/h], conicity) of every condition the indices use (Table 1 + settings).

    Parameters
    ----------
    setup : Setup | None, default None
        The model: its Table 1 (``setup.thresholds``) and index settings (the conicities of std(ζ_λ));
        ``None`` for the default model.

    Returns
    -------
    list[tuple[str, float, float]]
        ``(index, speed [km/h], conicity)`` of every condition, zeta_low, zeta_norm, std_lambda's, std_par.
    """
    setup = resolve(setup)
    th, settings = setup.thresholds, setup.settings
    out = [("zeta_low", th["zeta_low"].speed_kmh, th["zeta_low"].conicity),
           ("zeta_norm", th["zeta_norm"].speed_kmh, th["zeta_norm"].conicity)]
    out += [("std_lambda", th["std_lambda"].speed_kmh, float(c)) for c in settings.conicities()]
    out.append(("std_par", th["std_par"].speed_kmh, th["std_par"].conicity))
    return out


def _evaluations(setup: Setup, designs: np.ndarray, n_perturbations: int):
    """Yield (index, speed, conicity, basis (1, N, N), θ, design ids, perturbation ids) per condition."""
    parts = statespace.system_parts(setup.vehicle)
    settings = setup.settings
    si = units.design_to_si(designs)
    for index, kmh, lam in conditions(setup):
        basis = statespace.affine_basis(parts, float(units.kmh_to_ms(kmh)), float(lam))[None]
        if index == "std_par":
            f = settings.factors()[:n_perturbations]
            d = (si[:, None, :] * f[None]).reshape(-1, 6)
            pert = np.tile(np.arange(len(f)), len(si))
            ids = np.repeat(np.arange(len(si)), len(f))
        else:
            d, pert, ids = si, np.full(len(si), -1), np.arange(len(si))
        yield index, kmh, lam, basis, statespace.design_coefficients(d), ids, pert


def picks(designs: np.ndarray, n_perturbations: int, others: tuple[HuntingRule, ...] = (), *,
          setup: Setup | None = None) -> pd.DataFrame:
    """The reported hunting mode of each design at each condition.

    Parameters
    ----------
    designs : np.ndarray
        Designs, shape (n, 6), paper units.
    n_perturbations : int
        The first rows of ``settings.factors()`` applied to every design for the std(ζ_par) condition.
    others : tuple[HuntingRule, ...], default ()
        Further rules whose ζ is computed from the same eigen-solves
        (:func:`robusthunt.model.batch_kernels.hunting_zeta_rules`), as columns ``zeta_1``, ``zeta_2``, ...
    setup : Setup | None, default None
        The model (vehicle, hunting rule, index settings, Table 1); ``None`` for the default model.

    Returns
    -------
    DataFrame
        One row per evaluation: ``design``, ``index``, ``speed_kmh``, ``conicity``,
        ``perturbation`` (-1 unperturbed), ``zeta``, ``freq_hz``, ``wheelset_share``,
        ``frame_share`` (NaN where no mode fits the rule), then ``zeta_k`` of ``others``.
    """
    setup = resolve(setup)
    kin = kernel_inputs(statespace.system_parts(setup.vehicle), setup.rule)
    R = np.array([r.as_row() for r in others]) if others else None
    rows = []
    for index, kmh, lam, basis, theta, ids, pert in _evaluations(setup, designs, n_perturbations):
        out = batch_kernels.hunting_pick_batch(basis, theta, *kin)[:, 0, :]
        df = pd.DataFrame({"design": ids, "index": index, "speed_kmh": float(kmh), "conicity": float(lam),
                           "perturbation": pert, "zeta": out[:, 0], "freq_hz": out[:, 1],
                           "wheelset_share": out[:, 2], "frame_share": out[:, 3]})
        if R is not None:
            z = batch_kernels.hunting_zeta_rules(basis, theta, kin[0], kin[1], kin[2], R)[:, 0, :]
            for k in range(len(others)):
                df[f"zeta_{k + 1}"] = z[:, k]
        rows.append(df)
    return pd.concat(rows, ignore_index=True)


def moved_rules(rule: HuntingRule, move: float) -> dict[str, HuntingRule]:
    """The rule with each threshold moved by ±``move`` (module docstring), by name.

    Parameters
    ----------
    rule : HuntingRule
        The hunting-mode rule.
    move : float
        Relative move, in (0, 1).

    Returns
    -------
    dict[str, HuntingRule]
        The moved rules, by a name such as ``"f_min_hz x0.9"``.
    """
    out = {}
    for sign, _tag in ((-1, "toward"), (1, "away")):
        k = 1 + sign * move
        out[f"min_wheelset_share x{k:g}"] = dataclasses.replace(rule, min_wheelset_share=rule.min_wheelset_share * k)
        if rule.max_frame_share < 1:
            out[f"max_frame_share 1-{k:g}(1-c)"] = dataclasses.replace(
                rule, max_frame_share=1 - k * (1 - rule.max_frame_share))
        if math.isfinite(rule.max_frame_relative):
            out[f"max_frame_relative x{k:g}"] = dataclasses.replace(
                rule, max_frame_relative=rule.max_frame_relative * k)
        if rule.f_min_hz > 0:       # a band without a lower end has nothing to move
            out[f"f_min_hz x{k:g}"] = dataclasses.replace(rule, f_min_hz=rule.f_min_hz * k)
        out[f"f_max_hz x{k:g}"] = dataclasses.replace(rule, f_max_hz=rule.f_max_hz * k)
    return out


def check(pop: Population | None = None, *, setup: Setup | None = None) -> dict:
    """Frame modes reported and picks changed under each threshold move (module docstring).

    Parameters
    ----------
    pop : Population | None, default None
        The population; ``None`` for ``data/population.toml``.
    setup : Setup | None, default None
        The model (vehicle, hunting rule, index settings, Table 1); ``None`` for the default model.

    Returns
    -------
    dict
        ``n_evaluations``, ``n_designs``, ``no_mode`` (fraction without a hunting mode),
        ``frame_picks`` (evaluations whose reported mode has frame share >= the criterion),
        ``max_frame_share`` (largest frame share of a reported mode), ``changed`` (move →
        fraction of evaluations whose ζ changes), ``changed_designs`` (move → fraction of
        designs with any change), ``max_changed``, and ``passes`` against the criteria.
    """
    pop = pop if pop is not None else load_population()
    setup = resolve(setup)
    moves = moved_rules(setup.rule, pop.move)
    base = picks(pop.designs, pop.n_perturbations, tuple(moves.values()), setup=setup)
    z0 = base["zeta"].to_numpy()
    changed, changed_designs = {}, {}
    for k, name in enumerate(moves):
        z = base[f"zeta_{k + 1}"].to_numpy()
        diff = ~((z == z0) | (np.isnan(z) & np.isnan(z0)))
        changed[name] = float(diff.mean())
        changed_designs[name] = float(pd.Series(diff).groupby(base["design"]).any().mean())
    fs = base["frame_share"].to_numpy()
    frame = int(np.sum(fs >= pop.frame_mode_share))
    worst = max(changed.values())
    return {"n_evaluations": len(base), "n_designs": len(pop.designs), "no_mode": float(np.isnan(z0).mean()),
            "frame_picks": frame, "max_frame_share": float(np.nanmax(fs)), "changed": changed,
            "changed_designs": changed_designs, "max_changed": worst,
            "criteria": {"frame_mode_share": pop.frame_mode_share, "max_frame_picks": pop.max_frame_picks,
                         "move": pop.move, "max_changed": pop.max_changed},
            "passes": bool(frame <= pop.max_frame_picks and worst <= pop.max_changed)}


def report_key(spec: str | Path | None = None, *, setup: Setup | None = None) -> str:
    """Key of a population check: the model's values, Table 1's conditions and the population's.

    Parameters
    ----------
    spec : str | Path | None, default None
        The population file; ``None`` for ``data/population.toml`` (its parsed values and
        designs enter the key, not its bytes).
    setup : Setup | None, default None
        The model (its vehicle's field values, rule, index settings and Table 1 enter the key, not
        its files); ``None`` for the default model.

    Returns
    -------
    str
        16 hexadecimal digits (:func:`robusthunt.key.artefact_key`).
    """
    setup = resolve(setup)
    return artefact_key("population", {"vehicle": setup.vehicle, "rule": setup.rule, "settings": setup.settings,
                                       "thresholds": setup.thresholds.as_dict(),
                                       "population": load_population(spec), "solver": eigen.DEFAULT_SOLVER})


def cached_check(path: str | Path, force: bool = False, *, setup: Setup | None = None) -> dict:
    """:func:`check`, from the JSON file ``path`` when its key matches, else computed and stored.

    Parameters
    ----------
    path : str | Path
        The JSON report file.
    force : bool, default False
        Recompute even when the stored key matches.
    setup : Setup | None, default None
        The model (vehicle, hunting rule, index settings, Table 1); ``None`` for the default model.

    Returns
    -------
    dict
        The report of :func:`check` with its ``key``.
    """
    setup = resolve(setup)
    return cached_json(path, report_key(setup=setup), lambda: check(setup=setup), force,
                       PopulationError, "population report")


def report_path(model: str) -> Path:
    """Where the population report of a named model is cached (``data/generated/<model>/``).

    Parameters
    ----------
    model : str
        A model name (:data:`robusthunt.paths.MODELS`).

    Returns
    -------
    Path
        The JSON report file.
    """
    return paths.generated(model) / "population_report.json"


def model_report(setup: Setup | str, force: bool = False) -> dict:
    """The cached population check of a model (:func:`cached_check`).

    Parameters
    ----------
    setup : robusthunt.models.Setup or str
        The model, or the name of one (loaded from its files); the report is cached at
        :func:`report_path` of its name.
    force : bool
        Recompute even when the cached report's key matches.

    Returns
    -------
    dict
        The report of :func:`check` with its ``key``.
    """
    setup = load(setup) if isinstance(setup, str) else setup
    return cached_check(report_path(setup.name), force=force, setup=setup)


def write_designs(path: str | Path | None = None, n: int | None = None, seed: int | None = None,
                  spec: str | Path | None = None) -> Path:
    """Draw the population's designs (uniform over Table 2, ``robusthunt.search.searchsetup.sample``) and write them.

    Parameters
    ----------
    path : str | Path | None, default None
        The CSV file; ``None`` for the ``population.designs`` file of ``spec``.
    n : int | None, default None
        Number of designs; ``None`` for ``population.n_designs`` of ``spec``.
    seed : int | None, default None
        Seed of the sample; ``None`` for ``population.seed`` of ``spec``.
    spec : str | Path | None, default None
        The population file; ``None`` for ``data/population.toml``.

    Returns
    -------
    Path
        ``path``.
    """
    spec = Path(spec) if spec is not None else SPEC
    try:
        pop = tomllib.loads(spec.read_text(encoding="utf-8"))["population"]
        n = int(pop["n_designs"]) if n is None else int(n)
        seed = int(pop["seed"]) if seed is None else int(seed)
        path = Path(path) if path is not None else spec.parent / pop["designs"]
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise PopulationError(f"{spec}: cannot read: {exc}") from None
    except KeyError as exc:
        raise PopulationError(f"{spec}: field 'population.{exc.args[0]}': missing") from None
    from ..analysis.designspace import load_design_space
    from .searchsetup import sample  # the search module pulls in pyarrow
    d = sample(n, seed, "random", load_design_space())
    header = ("# Designs of the hunting-rule population check (data/population.toml): "
              f"{n} designs uniform over Table 2, robusthunt.doe.sample(method='random', seed={seed}).\n")
    # the header's words (old module name included) are kept: the file's bytes enter the population key
    body = pd.DataFrame(d, columns=list(PARAMETER_NAMES)).to_csv(index=False, float_format="%.10g")
    path.write_text(header + body, encoding="utf-8")
    return path
