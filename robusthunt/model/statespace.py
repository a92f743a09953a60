"""The first-order system ẏ = A y with the massless damper nodes (Eqs. 1–3).

The paper writes Eq. (3) for a 25-coordinate second-order system.  Eight of its
coordinates are the massless series nodes of the Maxwell dampers, so here they are kept
exactly as first-order states: with q the 17 body coordinates and z the m node
coordinates (dashpot elongations), ::

    M q̈ + C q̇ + K q - G diag(kn) z = 0
    ż = diag(kn / c) (Gᵀ q - z)

and the state y = [q, q̇, z] (2·17 + 8 = 42 states) has ::

        ⎡   0         I            0        ⎤
    A = ⎢ -M⁻¹K    -M⁻¹C    M⁻¹ G diag(kn)  ⎥
        ⎣ R Gᵀ       0          -R          ⎦ ,   R = diag(kn / c).

K holds the suspension springs, the Maxwell series springs (kn g gᵀ) and the creep
stiffness; C the dashpots and the creep damping (see :mod:`robusthunt.model.creep`).

A is affine in the coefficient vector
θ = (1, kpx, kpy, kncsx, kncsy, kncsx/csx, kncsy/csy), so for a fixed speed and
conicity ``A(θ) = Σ_j θ_j B_j`` (:func:`affine_basis`), which is how the batched kernel
builds A for thousands of designs.
"""
from __future__ import annotations

import dataclasses
import functools

import numpy as np

from . import creep, elements
from .car import Model, build_model, vehicle_values
from .units import DESIGN_COLUMNS
from .vehicle import Vehicle

#: order of the affine coefficients θ (after the constant term)
COEFFICIENTS = ("kpx", "kpy", "kncsx", "kncsy", "rate_x", "rate_y")


@dataclasses.dataclass(frozen=True, eq=False)
class SystemParts:
    """Everything about a vehicle's matrices that does not depend on design, v or λ.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle, SI.
    model : Model
        The car built from it (:func:`robusthunt.model.car.build_model`).
    K_parts : dict
        Per stiffness key, the unit matrix ``Σ count · g gᵀ`` (:func:`robusthunt.model.elements.parts_by_key`).
    C_parts : dict
        Per damping key, the unit matrix.
    G : np.ndarray
        Elongation forms of the Maxwell elements as columns, shape (ndof, m).
    node_k : tuple
        Stiffness key of each node's element (``"kncsx"`` or ``"kncsy"``).
    node_c : tuple
        Damping key of each node's element (``"csx"`` or ``"csy"``).
    """

    vehicle: Vehicle
    model: Model
    K_parts: dict
    C_parts: dict
    G: np.ndarray          # (ndof, m) elongation forms of the Maxwell elements
    node_k: tuple          # stiffness key of each node's element
    node_c: tuple          # damping key of each node's element

    @property
    def ndof(self) -> int:
        """Number of body coordinates (17)."""
        return self.model.ndof

    @property
    def nstate(self) -> int:
        """Number of states, ``2 ndof + m`` (42 with 8 damper nodes)."""
        return 2 * self.model.ndof + self.G.shape[1]


@functools.lru_cache(maxsize=32)
def system_parts(vehicle: Vehicle, order: tuple[str, ...] | None = None) -> SystemParts:
    """Assemble the per-key parts of K and C and the node forms for ``vehicle``.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle, SI (hashable: the result is cached).
    order : tuple[str, ...] | None, default None
        Coordinate order, a permutation of :func:`robusthunt.model.car.dof_layout`; ``None`` for the default.

    Returns
    -------
    SystemParts
        The design-independent parts.
    """
    model = build_model(vehicle, list(order) if order is not None else None)
    mx = elements.maxwell_elements(model.elements)
    G = np.column_stack([e.g for e in mx]) if mx else np.zeros((model.ndof, 0))
    return SystemParts(vehicle, model,
                       elements.parts_by_key(model.elements, "k"),
                       elements.parts_by_key(model.elements, "c"),
                       G, tuple(e.k for e in mx), tuple(e.c for e in mx))


def design_values(design_si) -> dict[str, float]:
    """Map a (6,) SI design vector onto the element parameter keys.

    Parameters
    ----------
    design_si : array_like, shape (6,)
        Design in SI (N/m, N s/m), columns :data:`robusthunt.model.units.DESIGN_COLUMNS`.

    Returns
    -------
    dict[str, float]
        Element parameter values by key (``kpx``, ``kpy``, ``csx``, ``csy``, ``kncsx``, ``kncsy``), SI.
    """
    d = np.asarray(design_si, float)
    return dict(zip(DESIGN_COLUMNS, d))


def second_order(parts: SystemParts, design_si, speed: float, conicity: float):
    """(M, K, C, G, kn, rate) for one design; speed in m/s, design in SI.

    ``M`` is returned as the (ndof,) diagonal; ``kn`` and ``rate = kn / c`` per node.

    Parameters
    ----------
    parts : SystemParts
        The design-independent parts of the vehicle.
    design_si : array_like, shape (6,)
        Design in SI (N/m, N s/m).
    speed : float
        Running speed v, m/s.
    conicity : float
        Equivalent conicity λ.

    Returns
    -------
    M : np.ndarray
        Mass matrix diagonal, shape (ndof,) [kg, kg m²].
    K : np.ndarray
        Stiffness with creep, shape (ndof, ndof), SI (Eq. 1).
    C : np.ndarray
        Damping with creep, shape (ndof, ndof), SI (Eq. 1).
    G : np.ndarray
        Node elongation forms, shape (ndof, m).
    kn : np.ndarray
        Series stiffness per node, shape (m,), N/m.
    rate : np.ndarray
        ``kn / c`` per node, shape (m,), 1/s.
    """
    v = parts.vehicle
    values = {**vehicle_values(v), **design_values(design_si)}
    n = parts.ndof
    K = elements.combine(parts.K_parts, values, n)
    C = elements.combine(parts.C_parts, values, n)
    Kc, Cc = creep.creep_matrices(n, parts.model.wheelsets, v.f11, v.f22, v.l0, v.r_0, speed, conicity)
    kn = np.array([values[k] for k in parts.node_k])
    rate = kn / np.array([values[c] for c in parts.node_c])
    return parts.model.mass.copy(), K + Kc, C + Cc, parts.G, kn, rate


def state_matrix(M, K, C, G, kn, rate, identity: bool = True) -> np.ndarray:
    """The first-order matrix A of the module docstring (M given as its diagonal).

    ``identity=False`` leaves out the kinematic identity block (used for the
    design-dependent terms of :func:`affine_basis`).

    Parameters
    ----------
    M : array_like, shape (ndof,)
        Mass matrix diagonal, kg or kg m².
    K : np.ndarray, shape (ndof, ndof)
        Stiffness, SI.
    C : np.ndarray, shape (ndof, ndof)
        Damping, SI.
    G : np.ndarray, shape (ndof, m)
        Node elongation forms.
    kn : np.ndarray, shape (m,)
        Series stiffness per node, N/m.
    rate : np.ndarray, shape (m,)
        ``kn / c`` per node, 1/s.
    identity : bool, default True
        Include the kinematic identity block ``q̇ = q̇``.

    Returns
    -------
    np.ndarray
        A, shape (2 ndof + m, 2 ndof + m), for the state ``[q, q̇, z]`` (Eq. 3 with the nodes first order,
        module docstring).
    """
    n = K.shape[0]
    m = G.shape[1]
    minv = 1.0 / np.asarray(M, float)
    A = np.zeros((2 * n + m, 2 * n + m))
    if identity:
        A[:n, n:2 * n] = np.eye(n)
    A[n:2 * n, :n] = -minv[:, None] * K
    A[n:2 * n, n:2 * n] = -minv[:, None] * C
    A[n:2 * n, 2 * n:] = minv[:, None] * G * kn[None, :]
    A[2 * n:, :n] = rate[:, None] * G.T
    A[2 * n:, 2 * n:] = -np.diag(rate)
    return A


def state_matrix_for(parts: SystemParts, design_si, speed: float, conicity: float) -> np.ndarray:
    """A for one SI design at speed [m/s] and conicity, assembled directly (reference path).

    Parameters
    ----------
    parts : SystemParts
        The design-independent parts of the vehicle.
    design_si : array_like, shape (6,)
        Design in SI (N/m, N s/m).
    speed : float
        Running speed v, m/s.
    conicity : float
        Equivalent conicity λ.

    Returns
    -------
    np.ndarray
        A (Eq. 3, module docstring), shape (nstate, nstate), 1/s.
    """
    return state_matrix(*second_order(parts, design_si, speed, conicity))


def design_coefficients(designs_si) -> np.ndarray:
    """θ for each design: (n, 7) = (1, kpx, kpy, kncsx, kncsy, kncsx/csx, kncsy/csy).

    Parameters
    ----------
    designs_si : array_like, shape (n, 6) or (6,)
        Designs in SI (N/m, N s/m).

    Returns
    -------
    np.ndarray
        θ, shape (n, 7): ``(1, kpx, kpy, kncsx, kncsy, kncsx/csx, kncsy/csy)``, SI (N/m, 1/s).
    """
    d = np.atleast_2d(np.asarray(designs_si, float))
    kpx, kpy, csx, csy, kncsx, kncsy = d.T
    return np.column_stack([np.ones(len(d)), kpx, kpy, kncsx, kncsy, kncsx / csx, kncsy / csy])


def affine_basis(parts: SystemParts, speed: float, conicity: float) -> np.ndarray:
    """Basis B, shape (7, N, N), with ``A(θ) = Σ_j θ_j B_j`` at speed [m/s] and conicity.

    B_0 holds everything that no design parameter scales (vehicle springs and dashpots,
    creep, the identity block); each other B_j is the exact unit contribution of one
    coefficient of :data:`COEFFICIENTS`, built from the same element parts.

    Parameters
    ----------
    parts : SystemParts
        The design-independent parts of the vehicle.
    speed : float
        Running speed v, m/s.
    conicity : float
        Equivalent conicity λ.

    Returns
    -------
    np.ndarray
        B, shape (7, nstate, nstate): ``A(θ) = Σ_j θ_j B_j`` with θ of :func:`design_coefficients`.
    """
    v = parts.vehicle
    n, m = parts.ndof, parts.G.shape[1]
    fixed = vehicle_values(v)
    K0 = elements.combine({k: p for k, p in parts.K_parts.items() if k in fixed}, fixed, n)
    C0 = elements.combine({k: p for k, p in parts.C_parts.items() if k in fixed}, fixed, n)
    Kc, Cc = creep.creep_matrices(n, parts.model.wheelsets, v.f11, v.f22, v.l0, v.r_0, speed, conicity)
    M = parts.model.mass
    zn, zm = np.zeros((n, n)), np.zeros(m)
    basis = [state_matrix(M, K0 + Kc, C0 + Cc, parts.G, zm, zm)]
    for key in ("kpx", "kpy"):
        basis.append(state_matrix(M, parts.K_parts[key], zn, parts.G, zm, zm, identity=False))
    for key in ("kncsx", "kncsy"):
        kn = np.array([1.0 if k == key else 0.0 for k in parts.node_k])
        basis.append(state_matrix(M, parts.K_parts[key], zn, parts.G, kn, zm, identity=False))
    for c_key, k_key in (("csx", "kncsx"), ("csy", "kncsy")):
        rate = np.array([1.0 if c == c_key else 0.0 for c in parts.node_c])
        if any(k != k_key for k, c in zip(parts.node_k, parts.node_c) if c == c_key):
            raise ValueError(f"every {c_key} damper must have series stiffness {k_key}")
        basis.append(state_matrix(M, zn, zn, parts.G, zm, rate, identity=False))
    return np.array(basis)
