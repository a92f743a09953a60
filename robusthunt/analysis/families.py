"""Mode families from the physics of each mode: carbody hunting, bogie hunting, frame modes, others.

Every oscillatory mode is described by quantities of its eigenvector
(:mod:`robusthunt.analysis.mode_physics`) and sorted by a fixed tree, one physical question
per step:

1. **frame** — does a bogie frame move relative to its wheelsets (on its primary
   suspension)?  ``frame_relative`` (the kinetic energy of the frames' motion relative to a
   rigid bogie, over the mode's kinetic energy) at or above its threshold;
2. **kinematic** — is it Klingel's kinematic motion?  ``klingel_ratio`` ω / ω_k at or
   above its threshold: *other* (wheelsets yawing on the primary suspension at many times
   the kinematic frequency);
3. **wheelsets** — do the wheelsets take part?  wheelset kinetic-energy share ``e_w`` below
   its threshold: *other* (carbody modes on the secondary suspension with the wheelsets
   nearly still);
4. **carbody** — who carries the hunting?  carbody kinetic-energy share ``e_c`` at or above
   its threshold: *carbody hunting*, else *bogie hunting*.

(The kinematic step comes before the wheelset step so that the wheelset share's gap is sought
among the kinematic modes only: among all the modes that are not frame modes, the wheelsets'
own fast modes on the primary suspension add a third bump to the wheelset share, and Otsu's
split can then fall between carbody and bogie modes instead of at the still wheelsets' gap, as
it did for the physical model identified on 2026-12-23.  Both steps sort into *other*, so the
order changes no family, only the samples the two thresholds are derived from.)

The kinematic ratio κ and the creep share of the damping ζ_creep are reported per family
(:mod:`robusthunt.forensics.families_report`) but are not steps: κ does not separate the
primary-suspension wheelset modes (κ of 1–5) from hunting, and in a purely kinematic motion
the creepages, and with them the contact's power, vanish, so a small ζ_creep does not mean
the contact takes no part (``data/families.toml`` gives the reasons).

No threshold is set by hand: each is the antimode (:func:`antimode`: the lowest Gaussian
kernel density between the modes of the sample's two Otsu classes) of its quantity over the
modes that reach its step, pooled over a population of random designs at every index
condition (:func:`derive_thresholds`).  Which population, which quantities, on which scale,
and why, is in ``data/families.toml``; the derived values with their record are generated
into ``data/generated/physical/family_thresholds.json`` by :mod:`robusthunt.forensics.families_report`.
"""
from __future__ import annotations

import dataclasses
import json
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..errors import RobusthuntError

SPEC = paths.DATA / "families.toml"
DERIVED = paths.generated(paths.DEFAULT_MODEL) / "family_thresholds.json"
#: the families, in report order
FAMILIES = ("carbody_hunting", "bogie_hunting", "frame", "other")
#: the families a hunting mode belongs to
HUNTING = ("carbody_hunting", "bogie_hunting")
#: the steps of the tree (module docstring), in order
STEPS = ("frame", "kinematic", "wheelsets", "carbody")


class FamiliesError(RobusthuntError):
    """A bad families file or a distribution without an antimode."""


@dataclasses.dataclass(frozen=True)
class Antimode:
    """The lowest density of a sample between the modes of its two classes (:func:`antimode`).

    Parameters
    ----------
    value : float
        The antimode, on the scale the sample was given on.
    left_peak : float
        Position of the highest density left of it.
    right_peak : float
        Position of the highest density right of it.
    valley_ratio : float
        Density at the antimode over the lower of the two peaks (0 = empty gap, 1 = no valley).
    bandwidth : float
        Kernel standard deviation used.
    n : int
        Finite values in the sample.
    """

    value: float
    left_peak: float
    right_peak: float
    valley_ratio: float
    bandwidth: float
    n: int


def silverman_bandwidth(x: np.ndarray) -> float:
    """Silverman's rule of thumb ``0.9 min(σ, IQR/1.34) n^(-1/5)``.

    Parameters
    ----------
    x : np.ndarray
        Finite sample.

    Returns
    -------
    float
        The kernel standard deviation, the sample's units.
    """
    q75, q25 = np.percentile(x, [75, 25])
    spread = min(np.std(x, ddof=1), (q75 - q25) / 1.34) if q75 > q25 else np.std(x, ddof=1)
    return float(0.9 * spread * len(x) ** -0.2)


def density(x: np.ndarray, bandwidth: float, grid_size: int = 1024) -> tuple[np.ndarray, np.ndarray]:
    """Gaussian kernel density of ``x`` on an even grid (binned: a histogram convolved with the kernel).

    Parameters
    ----------
    x : np.ndarray
        Finite sample.
    bandwidth : float
        Kernel standard deviation, the sample's units.
    grid_size : int, default 1024
        Grid points over ``[min − 3h, max + 3h]``.

    Returns
    -------
    grid : np.ndarray
        Shape (grid_size,).
    f : np.ndarray
        Density on the grid (integrates to about 1).
    """
    lo, hi = x.min() - 3 * bandwidth, x.max() + 3 * bandwidth
    edges = np.linspace(lo, hi, grid_size + 1)
    counts, _ = np.histogram(x, edges)
    dx = edges[1] - edges[0]
    half = int(np.ceil(4 * bandwidth / dx))
    u = np.arange(-half, half + 1) * dx
    kernel = np.exp(-0.5 * (u / bandwidth) ** 2)
    kernel /= kernel.sum()
    f = np.convolve(counts, kernel, mode="same") / (len(x) * dx)
    return 0.5 * (edges[:-1] + edges[1:]), f


def otsu_split(grid: np.ndarray, weights: np.ndarray) -> float:
    """Otsu's split of a binned sample: the cut that maximises the between-class variance.

    ``w0 w1 (μ0 − μ1)²`` over the cuts between grid points (Otsu 1979); where it is flat (an
    empty gap) the middle of the maximal cuts.

    Parameters
    ----------
    grid : np.ndarray
        Bin centres, shape (k,), increasing.
    weights : np.ndarray
        Weight (count or density) of each bin, shape (k,).

    Returns
    -------
    float
        The cut, between two bin centres.
    """
    w = np.asarray(weights, float)
    w0 = np.cumsum(w)[:-1]
    m0 = np.cumsum(w * grid)[:-1]
    total, mtot = w.sum(), (w * grid).sum()
    w1 = total - w0
    with np.errstate(divide="ignore", invalid="ignore"):
        between = np.where((w0 > 0) & (w1 > 0), w0 * w1 * (m0 / w0 - (mtot - m0) / w1) ** 2, -np.inf)
    best = np.flatnonzero(between >= between.max() * (1 - 1e-12))
    k = best[len(best) // 2]
    return float(0.5 * (grid[k] + grid[k + 1]))


def antimode(x, grid_size: int = 1024, bandwidth: float | None = None) -> Antimode:
    """The antimode of a bimodal sample: the density minimum between the modes of its two classes.

    The sample is split in two by Otsu's method (:func:`otsu_split`, no parameter); each
    class's mode is the highest kernel density (:func:`density`) on its side; the antimode
    is the lowest density between the two modes (the middle of the lowest points where the
    density is flat at its minimum, e.g. an empty gap).  Ripples on one bump neither move
    the split nor the modes.

    Parameters
    ----------
    x : array_like
        The sample (non-finite values are dropped).
    grid_size : int, default 1024
        Grid points of :func:`density`.
    bandwidth : float | None, default None
        Kernel standard deviation; ``None`` for :func:`silverman_bandwidth`.

    Returns
    -------
    Antimode
        The antimode with its two modes, the valley ratio and the bandwidth.

    Raises
    ------
    FamiliesError
        When the sample has fewer than 10 finite values or no spread.
    """
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if len(x) < 10:
        raise FamiliesError(f"antimode: {len(x)} finite values, need at least 10")
    h = silverman_bandwidth(x) if bandwidth is None else float(bandwidth)
    if not h > 0:
        raise FamiliesError("antimode: the sample has no spread")
    grid, f = density(x, h, grid_size)
    counts, _ = np.histogram(x, np.linspace(grid[0] - 0.5 * (grid[1] - grid[0]),
                                            grid[-1] + 0.5 * (grid[1] - grid[0]), len(grid) + 1))
    cut = otsu_split(grid, counts)
    left = grid <= cut
    lp = int(np.argmax(np.where(left, f, -np.inf)))
    rp = int(np.argmax(np.where(left, -np.inf, f)))
    between = f[lp:rp + 1]
    low = np.flatnonzero(between <= between.min() * (1 + 1e-9) + 1e-300)
    k = lp + int(low[len(low) // 2])
    return Antimode(float(grid[k]), float(grid[lp]), float(grid[rp]), float(f[k] / min(f[lp], f[rp])), h, len(x))


@dataclasses.dataclass(frozen=True)
class Step:
    """One step of the tree as ``data/families.toml`` gives it: the quantity and its scale.

    Parameters
    ----------
    name : str
        One of :data:`STEPS`.
    quantity : str
        The column of :data:`robusthunt.analysis.mode_physics.COLUMNS` it tests.
    scale : str
        ``"linear"`` or ``"log10"``: the scale on which the antimode is sought.
    """

    name: str
    quantity: str
    scale: str

    def transform(self, x) -> np.ndarray:
        """The quantity on the step's scale.

        Parameters
        ----------
        x : array_like
            Values of the quantity.

        Returns
        -------
        np.ndarray
            ``x`` or ``log10(x)`` (non-positive values give ``-inf``/NaN, dropped by :func:`antimode`).
        """
        x = np.asarray(x, float)
        if self.scale == "linear":
            return x
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.log10(x)

    def inverse(self, t: float) -> float:
        """A value on the step's scale back in the quantity's units.

        Parameters
        ----------
        t : float
            Value on the scale.

        Returns
        -------
        float
            ``t`` or ``10**t``.
        """
        return float(t) if self.scale == "linear" else float(10.0 ** t)


@dataclasses.dataclass(frozen=True)
class FamilySpec:
    """The derivation inputs of ``data/families.toml``.

    Parameters
    ----------
    steps : tuple[Step, ...]
        The tree's steps in :data:`STEPS` order.
    grid_size : int
        Grid of :func:`density`.
    max_valley_ratio : float
        Largest valley ratio of a derived antimode (else the quantity does not separate two populations).
    """

    steps: tuple[Step, ...]
    grid_size: int
    max_valley_ratio: float


def load_spec(path: str | Path | None = None) -> FamilySpec:
    """Read the ``[[step]]`` tables and ``[density]`` of ``data/families.toml``.

    Parameters
    ----------
    path : str | Path | None, default None
        The file; ``None`` for :data:`SPEC`.

    Returns
    -------
    FamilySpec
        The validated inputs; :class:`FamiliesError` naming the file and field otherwise.
    """
    from .mode_physics import COLUMNS
    path = Path(path) if path is not None else SPEC
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        steps = tuple(Step(s["name"], s["quantity"], s["scale"]) for s in data["step"])
        dens = data["density"]
        spec = FamilySpec(steps, int(dens["grid_size"]), float(dens["max_valley_ratio"]))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise FamiliesError(f"{path}: cannot read: {exc}") from None
    except KeyError as exc:
        raise FamiliesError(f"{path}: field {exc.args[0]!r}: missing") from None
    if tuple(s.name for s in steps) != STEPS:
        raise FamiliesError(f"{path}: field 'step.name': the steps must be {', '.join(STEPS)} in this order")
    for s in steps:
        if s.quantity not in COLUMNS:
            raise FamiliesError(f"{path}: field 'step.quantity': unknown quantity {s.quantity!r} (step {s.name})")
        if s.scale not in ("linear", "log10"):
            raise FamiliesError(f"{path}: field 'step.scale': {s.scale!r} is not 'linear' or 'log10' (step {s.name})")
    if not 0 < spec.max_valley_ratio < 1:
        raise FamiliesError(f"{path}: field 'density.max_valley_ratio': must be in (0, 1)")
    return spec


@dataclasses.dataclass(frozen=True)
class FamilyThresholds:
    """The derived thresholds of the tree, each in its quantity's units (module docstring).

    Parameters
    ----------
    frame : float
        ``frame_relative`` from which a mode is a frame mode.
    wheelsets : float
        ``e_w`` below which the wheelsets are still (other).
    kinematic : float
        ``klingel_ratio`` from which the motion is not kinematic (other).
    carbody : float
        ``e_c`` from which a hunting mode is carbody hunting.
    """

    frame: float
    wheelsets: float
    kinematic: float
    carbody: float


def classify(table: pd.DataFrame, th: FamilyThresholds, spec: FamilySpec | None = None) -> np.ndarray:
    """The family of each mode (a row of :func:`robusthunt.analysis.mode_physics.condition_modes`).

    Parameters
    ----------
    table : DataFrame
        Modes with the quantities of the spec's steps.
    th : FamilyThresholds
        The thresholds.
    spec : FamilySpec | None, default None
        Which quantity each step tests; ``None`` for :data:`SPEC`.

    Returns
    -------
    np.ndarray
        One of :data:`FAMILIES` per row (object array).
    """
    q = {s.name: table[s.quantity].to_numpy() for s in (spec or load_spec()).steps}
    out = np.where(q["carbody"] >= th.carbody, "carbody_hunting", "bogie_hunting").astype(object)
    out[q["kinematic"] >= th.kinematic] = "other"
    out[q["wheelsets"] < th.wheelsets] = "other"
    out[q["frame"] >= th.frame] = "frame"
    return out


def reached(table: pd.DataFrame, spec: FamilySpec, done: dict[str, float]) -> np.ndarray:
    """Rows that reach the next step of the tree given the thresholds ``done`` so far.

    Parameters
    ----------
    table : DataFrame
        Modes.
    spec : FamilySpec
        The steps.
    done : dict[str, float]
        Thresholds of the steps already derived, by step name.

    Returns
    -------
    np.ndarray
        Boolean mask: the modes not yet sorted into a family.
    """
    keep = np.ones(len(table), bool)
    for s in spec.steps:
        if s.name not in done:
            break
        x = table[s.quantity].to_numpy()
        keep &= (x < done[s.name]) if s.name in ("frame", "kinematic") else (x >= done[s.name])
    return keep


def derive_thresholds(table: pd.DataFrame, spec: FamilySpec | None = None,
                      bandwidth_factor: float = 1.0) -> tuple[FamilyThresholds, dict]:
    """Each threshold as the antimode of its quantity over the modes that reach its step.

    Parameters
    ----------
    table : DataFrame
        The population's oscillatory modes (every design at every condition).
    spec : FamilySpec | None, default None
        The derivation inputs; ``None`` for :data:`SPEC`.
    bandwidth_factor : float, default 1.0
        Multiplies Silverman's bandwidth (1 for the derivation; other values only to report
        how far the thresholds move with the smoothing).

    Returns
    -------
    FamilyThresholds
        The thresholds.
    dict
        Record per step: quantity, scale, modes used, antimode (scale and units), peaks,
        valley ratio and bandwidth.

    Raises
    ------
    FamiliesError
        When a step's valley ratio exceeds ``max_valley_ratio`` (the quantity does not separate).
    """
    spec = spec or load_spec()
    done: dict[str, float] = {}
    record = {}
    for s in spec.steps:
        mask = reached(table, spec, done)
        x = s.transform(table.loc[mask, s.quantity])
        h = None if bandwidth_factor == 1.0 else bandwidth_factor * silverman_bandwidth(x[np.isfinite(x)])
        a = antimode(x, spec.grid_size, bandwidth=h)
        if a.valley_ratio > spec.max_valley_ratio:
            raise FamiliesError(f"step {s.name}: {s.quantity} has no clear gap (valley ratio {a.valley_ratio:.2f} > "
                                f"{spec.max_valley_ratio})")
        done[s.name] = s.inverse(a.value)
        record[s.name] = {"quantity": s.quantity, "scale": s.scale, "n_modes": a.n, "antimode_scale": a.value,
                          "threshold": done[s.name], "left_peak": s.inverse(a.left_peak),
                          "right_peak": s.inverse(a.right_peak), "valley_ratio": a.valley_ratio,
                          "bandwidth_scale": a.bandwidth}
    return FamilyThresholds(**done), record


def load_thresholds(path: str | Path | None = None) -> FamilyThresholds:
    """The generated thresholds of ``data/generated/physical/family_thresholds.json``.

    Parameters
    ----------
    path : str | Path | None, default None
        The file; ``None`` for :data:`DERIVED`.

    Returns
    -------
    FamilyThresholds
        The thresholds; :class:`FamiliesError` naming the file otherwise.
    """
    path = Path(path) if path is not None else DERIVED
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        return FamilyThresholds(**data["thresholds"])
    except (OSError, json.JSONDecodeError) as exc:
        raise FamiliesError(f"{path}: cannot read: {exc}") from None
    except (KeyError, TypeError) as exc:
        raise FamiliesError(f"{path}: field 'thresholds': {exc}") from None
