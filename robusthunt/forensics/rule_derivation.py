"""The hunting-mode rule of the default model, derived from the physics and from a population of modes.

Every value of the rule (:class:`robusthunt.model.modes.HuntingRule`) is computed here, none
is chosen (``data/rule_derivation.toml`` gives the inputs and the reasons):

* ``f_max_hz`` — physics: Klingel's kinematic frequency of the free wheelset,
  ``ω_k / 2π = v sqrt(λ / (r0 l0)) / 2π`` (:func:`robusthunt.analysis.mode_physics.klingel_frequency`),
  at the index condition where it is largest (:func:`band_top_hz`); ``f_min_hz = 0``;
* ``max_frame_relative`` — the antimode (:func:`robusthunt.analysis.families.antimode`) of the
  frames' energy relative to rigid bogies over the modes in the band;
* ``min_wheelset_share`` — the antimode of log10 of the wheelsets' kinetic-energy share over the
  modes in the band that are not frame modes;
* ``max_frame_share = 1`` (no frame-share criterion: the relative motion is the frame test).

The population is the model *before* its fit (:func:`robusthunt.identification.prior.prior_model`
of the candidates file named in the data file) over the designs of ``data/population.toml`` at
every unperturbed index condition (:func:`robusthunt.forensics.families.index_conditions`), so
that no fitted value enters the rule.  ``python -m robusthunt.cli.rule_derivation`` writes the values
with their record to ``data/generated/physical/rule_derivation.json``; the rule file holds them rounded
(:func:`rounded`), and ``tests/test_rule_derivation.py`` re-derives them.
"""
from __future__ import annotations

import dataclasses
import json
import math
import time
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..analysis import families as fam
from ..analysis.mode_physics import klingel_frequency
from ..errors import RobusthuntError
from ..key import artefact_key
from ..model import eigen, units
from ..model.modes import HuntingRule
from ..model.setup import resolve
from ..store import jsonable, write_text_atomic

SPEC = paths.DATA / "rule_derivation.toml"
DERIVED = paths.generated(paths.DEFAULT_MODEL) / "rule_derivation.json"


class RuleDerivationError(RobusthuntError):
    """A bad derivation file, or a quantity without a clear gap."""


@dataclasses.dataclass(frozen=True)
class DerivationSpec:
    """The inputs of ``data/rule_derivation.toml``.

    Parameters
    ----------
    candidates : Path
        The candidates file whose prior model is examined.
    population : Path
        The population file (``data/population.toml``).
    n_designs : int
        Designs used (the first ``n_designs``).
    significant : int
        Significant digits of the rule file's values.
    grid_size : int
        Grid of the kernel density.
    max_valley_ratio : float
        Largest valley ratio of an antimode.
    """

    candidates: Path
    population: Path
    n_designs: int
    significant: int
    grid_size: int
    max_valley_ratio: float


def load_spec(path: str | Path | None = None) -> DerivationSpec:
    """Read ``data/rule_derivation.toml``.

    Parameters
    ----------
    path : str | Path | None, default None
        The file; ``None`` for :data:`SPEC`.

    Returns
    -------
    DerivationSpec
        The inputs; :class:`RuleDerivationError` naming the file and field otherwise.
    """
    path = Path(path) if path is not None else SPEC
    try:
        d = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise RuleDerivationError(f"{path}: cannot read: {exc}") from None
    try:
        spec = DerivationSpec((path.parent / d["candidates"]).resolve(),
                              (path.parent / d["population"]["population"]).resolve(),
                              int(d["population"]["n_designs"]), int(d["rounding"]["significant"]),
                              int(d["density"]["grid_size"]), float(d["density"]["max_valley_ratio"]))
    except KeyError as exc:
        raise RuleDerivationError(f"{path}: field {exc.args[0]!r}: missing") from None
    except (TypeError, ValueError) as exc:
        raise RuleDerivationError(f"{path}: a value is not a number: {exc}") from None
    for field, ok in (("population.n_designs", spec.n_designs >= 10), ("rounding.significant", spec.significant >= 1),
                      ("density.grid_size", spec.grid_size >= 16),
                      ("density.max_valley_ratio", 0 < spec.max_valley_ratio < 1)):
        if not ok:
            raise RuleDerivationError(f"{path}: field {field!r}: out of range")
    return spec


def band_top_hz(conds, *, setup=None) -> float:
    """The free wheelset's kinematic frequency at the condition where it is largest, Hz.

    Parameters
    ----------
    conds : iterable of (float, float)
        (speed [km/h], conicity) of the index conditions.
    setup : robusthunt.models.Setup | None, default None
        The model (its vehicle's r0 and l0); ``None`` for the default model.

    Returns
    -------
    float
        ``max v sqrt(λ / (r0 l0)) / 2π`` over the conditions, Hz.

    Examples
    --------
    >>> import robusthunt as rh
    >>> round(band_top_hz([(350.0, 0.30), (200.0, 0.05)], setup=rh.load("physical")), 2)
    14.46
    """
    vehicle = resolve(setup).vehicle
    return max(klingel_frequency(float(units.kmh_to_ms(kmh)), lam, vehicle.r_0, vehicle.l0)
               for kmh, lam in conds) / (2 * math.pi)


def _antimode(x, spec: DerivationSpec, what: str) -> fam.Antimode:
    a = fam.antimode(x, spec.grid_size)
    if a.valley_ratio > spec.max_valley_ratio:
        raise RuleDerivationError(f"{what}: no clear gap (valley ratio {a.valley_ratio:.2f} > {spec.max_valley_ratio})")
    return a


def derive(table: pd.DataFrame, f_max_hz: float, spec: DerivationSpec) -> tuple[HuntingRule, dict]:
    """The rule's values from a table of modes (:func:`robusthunt.forensics.families.population_modes`).

    Parameters
    ----------
    table : DataFrame
        Oscillatory modes with ``freq_hz``, ``frame_relative`` and ``e_w``.
    f_max_hz : float
        The band's top (:func:`band_top_hz`), Hz.
    spec : DerivationSpec
        The density inputs.

    Returns
    -------
    HuntingRule
        The derived rule (unrounded).
    dict
        Per step: the sample size, the antimode, its side peaks and valley ratio.
    """
    band = table["freq_hz"].to_numpy() <= f_max_hz
    frel = table["frame_relative"].to_numpy()
    a = _antimode(frel[band], spec, "frame_relative")
    still = band & (frel <= a.value)
    with np.errstate(divide="ignore"):
        b = _antimode(np.log10(table["e_w"].to_numpy()[still]), spec, "e_w")
    rule = HuntingRule(f_min_hz=0.0, f_max_hz=float(f_max_hz), min_wheelset_share=float(10 ** b.value),
                       max_frame_share=1.0, max_frame_relative=float(a.value))
    record = {"f_max_hz": {"from": "Klingel frequency of the free wheelset at the fastest, most conical condition"},
              "max_frame_relative": {"n_modes": a.n, "scale": "linear", "antimode": a.value, "left_peak": a.left_peak,
                                     "right_peak": a.right_peak, "valley_ratio": a.valley_ratio},
              "min_wheelset_share": {"n_modes": b.n, "scale": "log10", "antimode": 10 ** b.value,
                                     "left_peak": 10 ** b.left_peak, "right_peak": 10 ** b.right_peak,
                                     "valley_ratio": b.valley_ratio}}
    return rule, record


def rounded(rule: HuntingRule, significant: int) -> HuntingRule:
    """The rule with each value rounded to ``significant`` digits (0 and 1 stay as they are).

    Parameters
    ----------
    rule : HuntingRule
        A derived rule.
    significant : int
        Significant digits.

    Returns
    -------
    HuntingRule
        The rounded rule (what the rule file holds).

    Examples
    --------
    >>> rounded(HuntingRule(0.0, 14.4628, 0.0032737, 1.0, 0.66347), 3).max_frame_relative
    0.663
    """
    def r(x: float) -> float:
        return float(f"{x:.{significant}g}") if x not in (0.0, 1.0) and math.isfinite(x) else float(x)
    return HuntingRule(**{f.name: r(getattr(rule, f.name)) for f in dataclasses.fields(HuntingRule)})


def inputs(spec: DerivationSpec | None = None):
    """The prior model, the designs and the conditions of the derivation.

    Parameters
    ----------
    spec : DerivationSpec | None, default None
        ``None`` for the file's.

    Returns
    -------
    tuple
        ``(model, designs [paper units], conds)``.
    """
    from ..identification.evidence import load_candidates
    from ..identification.prior import prior_model
    from ..search.population import load_population
    from .families import index_conditions
    spec = spec or load_spec()
    model = prior_model(load_candidates(spec.candidates))
    designs = load_population(spec.population).designs[:spec.n_designs]
    return model, designs, index_conditions(model)


def derivation_key(model, designs: np.ndarray, conds, spec: DerivationSpec) -> str:
    """Key of a derivation: the prior model's vehicle, the designs, the conditions and the density inputs.

    Parameters
    ----------
    model : robusthunt.models.Setup
        The prior model (its rule does not enter: the modes do not depend on it).
    designs : np.ndarray
        The designs, paper units.
    conds : list[tuple[float, float]]
        The conditions.
    spec : DerivationSpec
        The inputs (the file paths do not enter, their values do).

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    return artefact_key("rule_derivation", {"vehicle": model.vehicle, "designs": np.asarray(designs, float),
                                            "conditions": [list(c) for c in conds], "grid_size": spec.grid_size,
                                            "max_valley_ratio": spec.max_valley_ratio,
                                            "significant": spec.significant, "solver": eigen.DEFAULT_SOLVER})


def build(spec: DerivationSpec | None = None) -> dict:
    """Derive the rule from the population (module docstring).

    Parameters
    ----------
    spec : DerivationSpec | None, default None
        ``None`` for the file's.

    Returns
    -------
    dict
        ``key``, ``rule`` (unrounded), ``rule_file`` (rounded), ``record``, ``n_modes``, ``seconds``.
    """
    from .families import population_modes
    spec = spec or load_spec()
    model, designs, conds = inputs(spec)
    t0 = time.perf_counter()
    table = population_modes(designs, conds, setup=model)
    rule, record = derive(table, band_top_hz(conds, setup=model), spec)
    return jsonable({"key": derivation_key(model, designs, conds, spec), "rule": dataclasses.asdict(rule),
                     "rule_file": dataclasses.asdict(rounded(rule, spec.significant)), "record": record,
                     "n_designs": int(len(designs)), "n_conditions": len(conds), "n_modes": int(len(table)),
                     "seconds": round(time.perf_counter() - t0, 1)}, nonfinite_as_none=True)


def load_derived(path: str | Path | None = None) -> dict:
    """The generated derivation (``data/generated/physical/rule_derivation.json``).

    Parameters
    ----------
    path : str | Path | None, default None
        ``None`` for :data:`DERIVED`.

    Returns
    -------
    dict
        The file's content; :class:`RuleDerivationError` naming the file otherwise.
    """
    path = Path(path) if path is not None else DERIVED
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        data["rule_file"], data["key"]
    except (OSError, json.JSONDecodeError) as exc:
        raise RuleDerivationError(f"{path}: cannot read: {exc}") from None
    except KeyError as exc:
        raise RuleDerivationError(f"{path}: field {exc.args[0]!r}: missing") from None
    return data


def write(out: dict, path: str | Path | None = None) -> Path:
    """Write :func:`build`'s result as the generated derivation file.

    Parameters
    ----------
    out : dict
        :func:`build`'s result.
    path : str | Path | None, default None
        ``None`` for :data:`DERIVED`.

    Returns
    -------
    Path
        The file written.
    """
    path = Path(path) if path is not None else DERIVED
    write_text_atomic(path, json.dumps({"generated_by": "robusthunt.cli.rule_derivation (do not edit)", **out},
                                       indent=1, sort_keys=True) + "\n")
    return path
