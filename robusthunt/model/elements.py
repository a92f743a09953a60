"""Force elements as linear elongation forms, and their assembly into K and C.

Every suspension element of the model is one :class:`Element`: its elongation (or
relative rotation) is a linear form of the coordinates, ``e = g · q``, and it
contributes

* a spring of stiffness k:         ``K += k g gᵀ``  (force ``-k e g`` on q)
* a dashpot of damping c:          ``C += c g gᵀ``
* a Maxwell element (dashpot c in series with spring kn, the oil damper with its
  rubber-joint series stiffness, paper ref. [22]): one massless node coordinate z
  (the dashpot's own elongation) with

  ``F = kn (g·q - z)``,  ``c ż = F``  →  ``K += kn g gᵀ``, ``K_qz = -kn g``,
  ``ż = (kn/c)(g·q - z)``.

  The node is first order and massless; :mod:`robusthunt.model.statespace` keeps it exactly
  as a first-order state (no invented small mass).

Element values are not stored: each element names the parameter keys (``k``, ``c``)
that scale it, and the assembly looks them up, so the same elements serve every
design and the state matrix is affine in the design parameters.
"""
from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from typing import Literal

import numpy as np

Kind = Literal["spring", "dashpot", "maxwell"]


@dataclasses.dataclass(frozen=True, eq=False)
class Element:
    """One linear force element.

    Parameters
    ----------
    name : str
        Label, e.g. ``"primary_x_w1_left"``.
    g : np.ndarray
        Elongation form, shape (ndof,): ``e = g · q`` [m or rad per coordinate unit].
    kind : Kind
        ``"spring"``, ``"dashpot"`` or ``"maxwell"``.
    k : str | None, default None
        Key of the stiffness parameter (spring, or Maxwell series spring); ``None`` for a dashpot.
    c : str | None, default None
        Key of the damping parameter (dashpot, or Maxwell dashpot); ``None`` for a spring.
    count : float, default 1.0
        How many identical elements act here (e.g. 2 dampers side by side).
    point : tuple[float, float, float] | None, default None
        Where the element acts, car axes ``(x, y, z)`` [m] (x forward from the car centre, y left, z up from
        rail level); ``None`` for an element with no point of action (the anti-roll bar acts on a relative
        roll). Only drawn (:mod:`robusthunt.paper.plots_model`); the matrices use ``g`` alone.
    bodies : tuple[str, str] | None, default None
        Names of the two bodies it connects, ``(from, to)`` with ``g`` the elongation from the first to the
        second; ``None`` if not recorded.
    """

    name: str
    g: np.ndarray
    kind: Kind
    k: str | None = None
    c: str | None = None
    count: float = 1.0
    point: tuple[float, float, float] | None = None
    bodies: tuple[str, str] | None = None

    def __post_init__(self):
        if self.kind == "spring" and (self.k is None or self.c is not None):
            raise ValueError(f"spring {self.name} needs k and no c")
        if self.kind == "dashpot" and (self.c is None or self.k is not None):
            raise ValueError(f"dashpot {self.name} needs c and no k")
        if self.kind == "maxwell" and (self.c is None or self.k is None):
            raise ValueError(f"Maxwell element {self.name} needs k and c")


def spring(name: str, g: np.ndarray, k: str, count: float = 1.0,
           point: tuple[float, float, float] | None = None, bodies: tuple[str, str] | None = None) -> Element:
    """A linear spring on elongation ``g·q`` with stiffness parameter ``k``.

    Parameters
    ----------
    name : str
        Label of the element.
    g : array_like, shape (ndof,)
        Elongation form, ``e = g · q`` [m or rad per coordinate unit].
    k : str
        Key of the stiffness parameter (looked up at assembly, N/m or N·m/rad).
    count : float, default 1.0
        Number of identical springs acting here.
    point : tuple[float, float, float] | None, default None
        Point of action, car axes ``(x, y, z)`` [m]; drawn only.
    bodies : tuple[str, str] | None, default None
        The two connected bodies ``(from, to)``.

    Returns
    -------
    Element
        The spring element.
    """
    return Element(name, np.asarray(g, float), "spring", k=k, count=count, point=point, bodies=bodies)


def dashpot(name: str, g: np.ndarray, c: str, count: float = 1.0,
            point: tuple[float, float, float] | None = None, bodies: tuple[str, str] | None = None) -> Element:
    """A linear viscous dashpot on elongation ``g·q`` with damping parameter ``c``.

    Parameters
    ----------
    name : str
        Label of the element.
    g : array_like, shape (ndof,)
        Elongation form, ``e = g · q`` [m or rad per coordinate unit].
    c : str
        Key of the damping parameter (looked up at assembly, N·s/m or N·m·s/rad).
    count : float, default 1.0
        Number of identical dashpots acting here.
    point : tuple[float, float, float] | None, default None
        Point of action, car axes ``(x, y, z)`` [m]; drawn only.
    bodies : tuple[str, str] | None, default None
        The two connected bodies ``(from, to)``.

    Returns
    -------
    Element
        The dashpot element.
    """
    return Element(name, np.asarray(g, float), "dashpot", c=c, count=count, point=point, bodies=bodies)


def maxwell(name: str, g: np.ndarray, c: str, k: str, count: float = 1.0,
            point: tuple[float, float, float] | None = None, bodies: tuple[str, str] | None = None) -> Element:
    """A dashpot ``c`` in series with a spring ``k`` (one massless node).

    Parameters
    ----------
    name : str
        Label of the element.
    g : array_like, shape (ndof,)
        Elongation form, ``e = g · q`` [m or rad per coordinate unit].
    c : str
        Key of the dashpot's damping parameter (N·s/m).
    k : str
        Key of the series stiffness parameter (N/m), the rubber joint of paper ref. [22].
    count : float, default 1.0
        Number of identical elements; must be 1 for the assembly (:func:`maxwell_elements`).
    point : tuple[float, float, float] | None, default None
        Point of action, car axes ``(x, y, z)`` [m]; drawn only.
    bodies : tuple[str, str] | None, default None
        The two connected bodies ``(from, to)``.

    Returns
    -------
    Element
        The Maxwell element.
    """
    return Element(name, np.asarray(g, float), "maxwell", k=k, c=c, count=count, point=point, bodies=bodies)


def parts_by_key(elements: Sequence[Element], which: Literal["k", "c"]) -> dict[str, np.ndarray]:
    """Sum of ``count · g gᵀ`` per parameter key, for the stiffness or damping side.

    ``which="k"`` collects springs and the series springs of Maxwell elements,
    ``which="c"`` collects dashpots (a Maxwell dashpot acts through its node, not C).

    Parameters
    ----------
    elements : Sequence[Element]
        The force elements of the model.
    which : Literal['k', 'c']
        ``"k"`` for the stiffness side, ``"c"`` for the damping side.

    Returns
    -------
    dict[str, np.ndarray]
        Per parameter key, the matrix ``Σ count · g gᵀ``, shape (ndof, ndof) [coordinate units squared].
    """
    out: dict[str, np.ndarray] = {}
    for e in elements:
        if which == "k" and e.kind in ("spring", "maxwell"):
            key = e.k
        elif which == "c" and e.kind == "dashpot":
            key = e.c
        else:
            continue
        term = e.count * np.outer(e.g, e.g)
        out[key] = out[key] + term if key in out else term
    return out


def combine(parts: Mapping[str, np.ndarray], values: Mapping[str, float], ndof: int) -> np.ndarray:
    """``Σ values[key] · parts[key]``: the assembled (symmetric) K or C [SI].

    Parameters
    ----------
    parts : Mapping[str, np.ndarray]
        Per parameter key, the unit matrix of :func:`parts_by_key`, shape (ndof, ndof).
    values : Mapping[str, float]
        Parameter values by key, SI (N/m, N·s/m, N·m/rad, ...); every key of ``parts`` must be present
        (``KeyError`` otherwise).
    ndof : int
        Number of coordinates.

    Returns
    -------
    np.ndarray
        The assembled symmetric matrix, shape (ndof, ndof), SI.
    """
    total = np.zeros((ndof, ndof))
    for key, mat in parts.items():
        if key not in values:
            raise KeyError(f"no value for element parameter '{key}'")
        total += values[key] * mat
    return total


def assemble(elements: Sequence[Element], values: Mapping[str, float], ndof: int) -> tuple[np.ndarray, np.ndarray]:
    """Stiffness and damping matrices (K, C) of all elements for the given values.

    Parameters
    ----------
    elements : Sequence[Element]
        The force elements of the model.
    values : Mapping[str, float]
        Parameter values by key, SI.
    ndof : int
        Number of coordinates.

    Returns
    -------
    K : np.ndarray
        Stiffness matrix, shape (ndof, ndof), SI (springs and Maxwell series springs).
    C : np.ndarray
        Damping matrix, shape (ndof, ndof), SI (dashpots only).
    """
    return (combine(parts_by_key(elements, "k"), values, ndof),
            combine(parts_by_key(elements, "c"), values, ndof))


def maxwell_elements(elements: Sequence[Element]) -> list[Element]:
    """The Maxwell elements, in order: one massless node each (``count`` must be 1).

    Parameters
    ----------
    elements : Sequence[Element]
        The force elements of the model.

    Returns
    -------
    list[Element]
        The Maxwell elements in order; ``ValueError`` if one has ``count != 1``.
    """
    out = [e for e in elements if e.kind == "maxwell"]
    for e in out:
        if e.count != 1.0:
            raise ValueError(f"Maxwell element {e.name}: give each damper its own element (count=1)")
    return out
