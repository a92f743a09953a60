"""Eigen-analysis of A: frequencies, ζ, kinetic-energy shares, the hunting-mode rule.

For an eigenvalue s = σ + iω of A (Section 2.2):

* damped frequency f = ω / 2π [Hz];
* stability index ζ = ``σ / |s|`` (the paper's "ratio of the real part to the modulus";
  negative = stable);
* kinetic-energy share of a body group g in the mode with displacement shape φ
  (the first ndof entries of the eigenvector): ``Σ_{i∈g} m_i |φ_i|² / Σ_i m_i |φ_i|²``
  (M is diagonal; the massless damper nodes carry no kinetic energy).

The hunting mode is **not** simply the least-damped mode: with the printed carbody
inertias there is a very slow, lightly damped carbody roll/sway mode, and the frames
have lightly damped modes near 15–20 Hz and frame roll modes near 9 Hz.  The rule
(:class:`HuntingRule`, values in each model's ``hunting_rule.toml``) classifies each mode by where
its kinetic energy is (:func:`energy_shares`: wheelsets, frames, carbody): among
oscillatory modes (ω > 0) whose frequency lies in ``[f_min_hz, f_max_hz]``, whose
kinetic-energy share in the wheelsets is at least ``min_wheelset_share`` (the wheelsets
take part: bogie hunting, or carbody hunting where the heavy carbody carries most of the
energy) and whose share in the bogie frames is at most ``max_frame_share`` (never a
frame mode: in rigid-bogie kinematic motion the frame carries about 0.4 of the bogie's
kinetic energy, a frame share near 1 means the frame moves on its primary suspension
alone), the hunting mode is the one with the largest ζ.  A design with no such mode gets
ζ = NaN.  ``max_frame_share = 1`` switches the frame criterion off (the rule of the
handbook model and of the first identification).

A rule may instead (or also) test the frames' motion *relative to rigid bogies*,
``frame_relative = Σ_frames m |R φ|² / Σ m |φ|²`` (:func:`rigid_bogie_map`, :func:`frame_relative`):
the kinetic energy of each frame's motion relative to the line through its two wheelsets,
over the mode's.  A bogie hunting in one piece carries its frame along (near 0) however
large the frame's share of the energy; a frame moving on its primary suspension gives
near 1.  ``max_frame_relative = inf`` (the default) switches this criterion off; a rule at
its default leaves the field out of its key (:func:`robusthunt.key.canonical`), so that
the keys of the rules without it are what they were.
"""
from __future__ import annotations

import dataclasses
import math
import tomllib
from pathlib import Path

import numpy as np
import scipy.linalg

from ..errors import RobusthuntError
from .car import GROUPS, Model

#: a root counts as oscillatory when ``Im s > OSCILLATORY_TOL·|s|`` (a real pair that LAPACK
#: returns with a round-off imaginary part is not a mode with a frequency)
OSCILLATORY_TOL = 1e-8


class HuntingRuleError(RobusthuntError):
    """A hunting-rule file has a missing or bad value."""


@dataclasses.dataclass(frozen=True)
class HuntingRule:
    """Which eigenvalue is the hunting mode (see module docstring).

    Parameters
    ----------
    f_min_hz : float, default 0.5
        Lower end of the frequency band, Hz.
    f_max_hz : float, default 12.0
        Upper end of the frequency band, Hz.
    min_wheelset_share : float, default 0.05
        Minimum kinetic-energy share of the four wheelsets (0–1).
    max_frame_share : float, default 1.0
        Maximum kinetic-energy share of the two bogie frames (0–1]; 1 = no frame criterion.
    max_frame_relative : float, default inf
        Maximum kinetic energy of the frames' motion relative to rigid bogies over the mode's
        (:func:`frame_relative`, > 0); ``inf`` = no such criterion.
    """

    f_min_hz: float = 0.5
    f_max_hz: float = 12.0
    min_wheelset_share: float = 0.05
    max_frame_share: float = 1.0
    max_frame_relative: float = dataclasses.field(default=math.inf, metadata={"key_omit_default": True})

    def __post_init__(self):
        for name in ("f_min_hz", "f_max_hz", "min_wheelset_share", "max_frame_share"):
            val = getattr(self, name)
            if not isinstance(val, (int, float)) or not math.isfinite(val) or val < 0:
                raise HuntingRuleError(f"hunting rule: '{name}' must be a finite number >= 0, got {val!r}")
        frel = self.max_frame_relative
        if not isinstance(frel, (int, float)) or math.isnan(frel) or not frel > 0:
            raise HuntingRuleError(f"hunting rule: 'max_frame_relative' must be a number > 0 (inf: none), got {frel!r}")
        if self.f_min_hz >= self.f_max_hz:
            raise HuntingRuleError(f"hunting rule: f_min_hz ({self.f_min_hz}) must be below f_max_hz ({self.f_max_hz})")
        if self.min_wheelset_share > 1:
            raise HuntingRuleError(f"hunting rule: 'min_wheelset_share' must be <= 1, got {self.min_wheelset_share}")
        if not 0 < self.max_frame_share <= 1:
            raise HuntingRuleError(f"hunting rule: 'max_frame_share' must be in (0, 1], got {self.max_frame_share}")

    def as_row(self) -> tuple[float, float, float, float, float]:
        """(f_min_hz, f_max_hz, min_wheelset_share, max_frame_share, max_frame_relative), the kernels' rule row.

        Returns
        -------
        tuple[float, float, float, float, float]
            The five values as floats [Hz, Hz, -, -, -].
        """
        return (float(self.f_min_hz), float(self.f_max_hz), float(self.min_wheelset_share),
                float(self.max_frame_share), float(self.max_frame_relative))


#: keys a rule file may leave out: the frame criteria came later; a file without one has none
OPTIONAL_KEYS = ("max_frame_share", "max_frame_relative")


def load_hunting_rule(path: str | Path) -> HuntingRule:
    """Read the ``[rule]`` table of a hunting-rule file (a named model's: ``rh.load(name).rule``).

    Every key of :class:`HuntingRule` is required except those of :data:`OPTIONAL_KEYS`
    (``max_frame_share``: a file written before the frame criterion has none, i.e. 1).

    Parameters
    ----------
    path : str | Path
        The rule file.

    Returns
    -------
    HuntingRule
        The validated rule; :class:`HuntingRuleError` naming the file and field otherwise.
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise HuntingRuleError(f"{path}: cannot read hunting rule: {exc}") from None
    table = data.get("rule")
    if not isinstance(table, dict):
        raise HuntingRuleError(f"{path}: no [rule] table")
    known = {f.name for f in dataclasses.fields(HuntingRule)}
    for key in table:
        if key not in known:
            raise HuntingRuleError(f"{path}: field 'rule.{key}': unknown key")
    for key in known:
        if key not in table and key not in OPTIONAL_KEYS:
            raise HuntingRuleError(f"{path}: field 'rule.{key}': missing")
    try:
        return HuntingRule(**{k: table[k] for k in known if k in table})
    except HuntingRuleError as exc:
        raise HuntingRuleError(f"{path}: {exc}") from None


def frequency_hz(s) -> np.ndarray:
    """Damped frequency Im(s)/2π [Hz].

    Parameters
    ----------
    s : complex or array_like
        Eigenvalue(s) of A, 1/s.

    Returns
    -------
    np.ndarray
        Damped frequency ``Im(s) / 2π``, Hz, same shape.
    """
    return np.imag(s) / (2 * np.pi)


def zeta(s) -> np.ndarray:
    """Stability index ζ = ``Re(s)/|s|`` (negative = stable).

    Parameters
    ----------
    s : complex or array_like
        Eigenvalue(s) of A, 1/s.

    Returns
    -------
    np.ndarray
        Stability index ζ = ``Re(s)/|s|`` (Section 2.2), dimensionless, same shape.
    """
    s = np.asarray(s)
    return np.real(s) / np.abs(s)


def group_index(model: Model) -> np.ndarray:
    """Index into :data:`~robusthunt.model.car.GROUPS` of each body coordinate.

    Parameters
    ----------
    model : Model
        The car.

    Returns
    -------
    np.ndarray
        Shape (ndof,): for each body coordinate its group's index in :data:`~robusthunt.model.car.GROUPS`.
    """
    return np.array([GROUPS.index(g) for g in model.group])


def rigid_bogie_map(model: Model) -> np.ndarray:
    """Matrix R, shape (ndof, ndof): ``R φ`` keeps of each frame only its motion relative to a rigid bogie.

    A rigid bogie carries its frame along the line through its two wheelsets' lateral
    displacements: at the frame's centre ``y_r = y_a + (x_f − x_a)(y_a − y_b)/(x_a − x_b)``
    and ``ψ_r = (y_a − y_b)/(x_a − x_b)``; the frame does not roll (the wheelsets have no roll).
    ``R φ`` has ``y_f − y_r``, ``ψ_f − ψ_r`` and ``φ_f`` in the frame's rows and zeros elsewhere.

    Parameters
    ----------
    model : Model
        The car.

    Returns
    -------
    np.ndarray
        R, shape (ndof, ndof).

    Examples
    --------
    >>> from robusthunt.model.car import Model
    >>> import robusthunt as rh
    >>> R = rigid_bogie_map(Model(rh.load("handbook").vehicle))
    >>> R.shape, float(abs(R).sum() > 0)
    ((17, 17), 1.0)
    """
    n = model.ndof
    R = np.zeros((n, n))
    for f in (b for b in model.bodies if b.group == "frame"):
        ws = sorted((b for b in model.bodies if b.group == "wheelset"), key=lambda w: abs(w.x - f.x))[:2]
        a, b = ws
        dx = a.x - b.x
        R[f.y_index, f.y_index] = R[f.psi_index, f.psi_index] = R[f.phi_index, f.phi_index] = 1.0
        R[f.y_index, a.y_index] -= 1.0 + (f.x - a.x) / dx
        R[f.y_index, b.y_index] -= -(f.x - a.x) / dx
        R[f.psi_index, a.y_index] -= 1.0 / dx
        R[f.psi_index, b.y_index] -= -1.0 / dx
    return R


def frame_relative(phi: np.ndarray, mass: np.ndarray, rel: np.ndarray) -> np.ndarray:
    """Kinetic energy of the frames' motion relative to rigid bogies over the mode's; phi (ndof, k) → (k,).

    ``Σ_i m_i |(R φ)_i|² / Σ_i m_i |φ_i|²`` with R of :func:`rigid_bogie_map` (the same factor
    ½|s|² cancels); near 0 for a bogie moving in one piece, near 1 for a frame moving on its
    primary suspension (it may exceed 1).

    Parameters
    ----------
    phi : np.ndarray
        Displacement shapes, shape (ndof, k), complex.
    mass : np.ndarray
        Mass matrix diagonal, shape (ndof,) [kg, kg m²].
    rel : np.ndarray
        R, shape (ndof, ndof).

    Returns
    -------
    np.ndarray
        Shape (k,), dimensionless (0 for a zero shape).
    """
    total = (mass[:, None] * np.abs(phi) ** 2).sum(axis=0)
    num = (mass[:, None] * np.abs(rel @ phi) ** 2).sum(axis=0)
    return num / np.where(total > 0, total, 1.0)


def energy_shares(phi: np.ndarray, mass: np.ndarray, groups: np.ndarray) -> np.ndarray:
    """Kinetic-energy share of each body group; phi (ndof, k) → (k, len(GROUPS)).

    Parameters
    ----------
    phi : np.ndarray
        Displacement shapes (the first ndof entries of the eigenvectors), shape (ndof, k), complex.
    mass : np.ndarray
        Mass matrix diagonal, shape (ndof,) [kg, kg m²].
    groups : np.ndarray
        Group index of each coordinate, shape (ndof,) (:func:`group_index`).

    Returns
    -------
    np.ndarray
        Shares, shape (k, len(GROUPS)), each row summing to 1 (0 for a zero shape): wheelset, frame,
        carbody.
    """
    e = mass[:, None] * np.abs(phi) ** 2
    total = e.sum(axis=0)
    out = np.stack([e[groups == g].sum(axis=0) for g in range(len(GROUPS))], axis=1)
    return out / np.where(total > 0, total, 1.0)[:, None]


@dataclasses.dataclass(frozen=True)
class Modes:
    """The modes of one state matrix (by default the oscillatory ones, Im s > 0), least damped first.

    Parameters
    ----------
    s : np.ndarray
        Eigenvalues, 1/s, least damped first.
    freq_hz : np.ndarray
        Damped frequencies, Hz.
    zeta : np.ndarray
        Stability indices ζ = ``Re(s)/|s|``.
    shares : np.ndarray
        Kinetic-energy shares, shape (k, 3): wheelset, frame, carbody.
    frame_relative : np.ndarray
        The frames' energy relative to rigid bogies over the mode's (:func:`frame_relative`), shape (k,).
    vectors : np.ndarray
        Eigenvectors as columns, shape (nstate, k).
    hunting : int
        Index of the hunting mode (-1 if none).
    """

    s: np.ndarray            # eigenvalues [1/s]
    freq_hz: np.ndarray
    zeta: np.ndarray
    shares: np.ndarray       # (k, 3): wheelset, frame, carbody kinetic-energy shares
    frame_relative: np.ndarray
    vectors: np.ndarray      # (nstate, k) eigenvectors
    hunting: int             # index of the hunting mode (-1 if none)


def modes(A: np.ndarray, model: Model, rule: HuntingRule, oscillatory_only: bool = True) -> Modes:
    """Eigen-analysis of A with scipy (the reference path) and the hunting rule.

    With ``oscillatory_only=False`` every eigenvalue is kept (for mode tracking, where
    the number of oscillatory modes changes as pairs of real roots meet).

    Parameters
    ----------
    A : np.ndarray
        State matrix (Eq. 3), shape (nstate, nstate), 1/s.
    model : Model
        The car (masses and groups of the coordinates).
    rule : HuntingRule
        The hunting-mode rule.
    oscillatory_only : bool, default True
        Keep only the roots with ``Im s > 0``.

    Returns
    -------
    Modes
        The modes, sorted by ζ (largest first), with the hunting mode selected.
    """
    s, X = scipy.linalg.eig(A)
    if oscillatory_only:
        keep = np.imag(s) > OSCILLATORY_TOL * np.abs(s)
        s, X = s[keep], X[:, keep]
    order = np.argsort(-zeta(s))
    s, X = s[order], X[:, order]
    shares = energy_shares(X[:model.ndof], model.mass, group_index(model))
    frel = frame_relative(X[:model.ndof], model.mass, rigid_bogie_map(model))
    return Modes(s, frequency_hz(s), zeta(s), shares, frel, X, select_hunting(s, shares, rule, frel))


def select_hunting(s: np.ndarray, shares: np.ndarray, rule: HuntingRule, frame_rel: np.ndarray | None = None) -> int:
    """Index of the hunting mode among eigenvalues ``s`` (-1 if none), by the rule.

    Parameters
    ----------
    s : np.ndarray
        Eigenvalues, 1/s.
    shares : np.ndarray
        Kinetic-energy shares, shape (len(s), 3).
    rule : HuntingRule
        The hunting-mode rule.
    frame_rel : np.ndarray | None, default None
        :func:`frame_relative` of each mode, shape (len(s),); needed when the rule's
        ``max_frame_relative`` is finite.

    Returns
    -------
    int
        Index into ``s`` of the hunting mode: the largest ζ among the modes the rule admits; -1 if none.
    """
    f = frequency_hz(s)
    ok = ((f >= rule.f_min_hz) & (f <= rule.f_max_hz) & (shares[:, 0] >= rule.min_wheelset_share)
          & (shares[:, 1] <= rule.max_frame_share))
    if math.isfinite(rule.max_frame_relative):
        if frame_rel is None:
            raise HuntingRuleError("select_hunting: the rule tests max_frame_relative; give frame_rel")
        ok &= np.asarray(frame_rel) <= rule.max_frame_relative
    if not ok.any():
        return -1
    z = np.where(ok, zeta(s), -np.inf)
    return int(np.argmax(z))
