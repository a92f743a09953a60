"""The car: named coordinates, bodies, and which elements connect them (Section 2.1).

Seven rigid bodies, 17 coordinates (Fig. 1 of the paper):

* wheelsets w1..w4: lateral ``y`` [m] and yaw ``psi`` [rad];
* bogie frames f1, f2: lateral, yaw and roll ``phi``;
* carbody c: lateral, yaw and roll;

plus one massless node per Maxwell damper (2 yaw dampers and 2 lateral dampers per
bogie with the assumed counts): 17 + 8 = the paper's 25 coordinates.

Axes: x forward (direction of travel), y lateral, z up; yaw ψ about z, roll φ about x.
A point P of a body with centre of gravity G moves by (small rotations)

    u_x = -ψ (y_P - y_G),  u_y = y + ψ (x_P - x_G) - φ (z_P - z_G),  u_z = φ (y_P - y_G).

Heights are above rail level.  Bogie 1 leads (x = +L); wheelsets w1, w2 are in bogie 1.

Suspension (one :class:`~robusthunt.model.elements.Element` per physical element):

* primary, per axle box (y = ±l1): longitudinal ``kpx`` and lateral ``kpy`` at the
  rotating-arm joint, l_b from the axle centre towards (assumed) the bogie centre and at
  axle height; vertical ``k_pz`` and ``c_pz`` at the axle box (they give the frame roll
  stiffness; the wheelset has no roll coordinate);
* secondary, per air spring (y = ±l2, height h_s): ``k_sx``, ``k_sy``, ``k_sz``; vertical
  dampers ``c_sz`` at the same place; the anti-roll bar ``k_phi`` on the frame–carbody
  relative roll;
* yaw dampers (longitudinal, y = ±b_yd): Maxwell ``csx`` in series with ``kncsx``;
* secondary lateral dampers (at the bogie centre, height h_ld): Maxwell ``csy`` with
  ``kncsy``.

Wheel–rail forces are in :mod:`robusthunt.model.creep`.  Masses and inertias are about each
body's centre of gravity, so the mass matrix is diagonal.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from .elements import Element, dashpot, maxwell, spring
from .vehicle import Vehicle

GROUPS = ("wheelset", "frame", "carbody")


@dataclasses.dataclass(frozen=True)
class Body:
    """A rigid body: its coordinates' indices and centre of gravity.

    Parameters
    ----------
    name : str
        Body name, e.g. ``"wheelset1"``, ``"frame2"``, ``"carbody"``.
    group : str
        Body group: ``"wheelset"``, ``"frame"`` or ``"carbody"``.
    x : float
        Longitudinal position of the centre of gravity in car axes, m (x forward from the car centre).
    z : float
        Height of the centre of gravity above rail level, m.
    y_index : int
        Index of the lateral coordinate ``y`` [m] in the coordinate vector.
    psi_index : int
        Index of the yaw coordinate ``psi`` [rad].
    phi_index : int | None
        Index of the roll coordinate ``phi`` [rad]; ``None`` for a wheelset (no roll).
    """

    name: str
    group: str
    x: float
    z: float
    y_index: int
    psi_index: int
    phi_index: int | None

    def displacement(self, point: tuple[float, float, float], direction: str, ndof: int) -> np.ndarray:
        """Row ``g`` with ``u_direction(P) = g · q`` for the body point ``P = (x, y, z)``.

        Parameters
        ----------
        point : tuple[float, float, float]
            Body point ``P = (x, y, z)`` in car axes, m.
        direction : str
            ``"x"``, ``"y"`` or ``"z"``: the component of the displacement of P.
        ndof : int
            Number of body coordinates.

        Returns
        -------
        np.ndarray
            Row ``g``, shape (ndof,), with ``u_direction(P) = g · q`` (small rotations, module docstring) [m
            per coordinate unit].
        """
        px, py, pz = point
        g = np.zeros(ndof)
        if direction == "x":
            g[self.psi_index] = -py
        elif direction == "y":
            g[self.y_index] = 1.0
            g[self.psi_index] = px - self.x
            if self.phi_index is not None:
                g[self.phi_index] = -(pz - self.z)
        elif direction == "z":
            if self.phi_index is not None:
                g[self.phi_index] = py
        else:
            raise ValueError(f"direction must be x, y or z, got {direction!r}")
        return g


@dataclasses.dataclass(frozen=True)
class Model:
    """The car as data: coordinate names, masses, bodies and elements.

    Parameters
    ----------
    dof_names : tuple[str, ...]
        Names of the 17 body coordinates, in matrix order.
    mass : np.ndarray
        Diagonal of the mass matrix [kg or kg m²], shape (ndof,).
    group : tuple[str, ...]
        Body group of each coordinate (``"wheelset"``, ``"frame"``, ``"carbody"``).
    bodies : tuple[Body, ...]
        The seven bodies.
    elements : tuple[Element, ...]
        Every suspension element (see module docstring).
    wheelsets : tuple[tuple[int, int], ...]
        ``(y_index, psi_index)`` of each wheelset, for the creep forces.
    """

    dof_names: tuple[str, ...]
    mass: np.ndarray
    group: tuple[str, ...]
    bodies: tuple[Body, ...]
    elements: tuple[Element, ...]
    wheelsets: tuple[tuple[int, int], ...]

    @property
    def ndof(self) -> int:
        """Number of body coordinates (17)."""
        return len(self.dof_names)

    @property
    def node_names(self) -> tuple[str, ...]:
        """Names of the massless Maxwell-damper nodes, in state order."""
        return tuple(e.name for e in self.elements if e.kind == "maxwell")


def dof_layout(order: list[str] | None = None) -> list[str]:
    """The 17 body coordinate names, in the default order or a permutation of it.

    Parameters
    ----------
    order : list[str] | None, default None
        A permutation of the default names; ``None`` for the default order (wheelsets, frames, carbody).

    Returns
    -------
    list[str]
        The 17 coordinate names, e.g. ``"y_w1"``, ``"psi_f2"``, ``"phi_c"``.
    """
    names = [f"{q}_w{i}" for i in range(1, 5) for q in ("y", "psi")]
    names += [f"{q}_f{j}" for j in (1, 2) for q in ("y", "psi", "phi")]
    names += ["y_c", "psi_c", "phi_c"]
    if order is None:
        return names
    if sorted(order) != sorted(names):
        raise ValueError(f"order must be a permutation of {names}")
    return list(order)


def build_model(v: Vehicle, order: list[str] | None = None) -> Model:
    """Assemble the 17-coordinate car of Section 2.1 from a :class:`Vehicle` (SI).

    ``order`` optionally permutes the coordinates (used to test that results do not
    depend on it).

    Parameters
    ----------
    v : Vehicle
        The vehicle's parameters, SI (Appendix Table 1 and the assumptions of the vehicle file).
    order : list[str] | None, default None
        Coordinate order, a permutation of :func:`dof_layout` (``None`` for the default).

    Returns
    -------
    Model
        The car: masses [kg, kg m²], bodies and suspension elements.
    """
    names = dof_layout(order)
    idx = {n: i for i, n in enumerate(names)}
    n = len(names)
    mass = np.zeros(n)
    group = [""] * n

    def body(name, grp, x, z, m, iz, ix, tag):
        phi = idx.get(f"phi_{tag}")
        mass[idx[f"y_{tag}"]] = m
        mass[idx[f"psi_{tag}"]] = iz
        group[idx[f"y_{tag}"]] = group[idx[f"psi_{tag}"]] = grp
        if phi is not None:
            mass[phi] = ix
            group[phi] = grp
        return Body(name, grp, x, z, idx[f"y_{tag}"], idx[f"psi_{tag}"], phi)

    bogie_x = (v.L, -v.L)
    frames = [body(f"frame{j + 1}", "frame", bogie_x[j], v.h_f, v.m_f, v.I_fz, v.I_fx, f"f{j + 1}")
              for j in range(2)]
    wheelsets = []
    for i in range(4):
        j = i // 2
        x = bogie_x[j] + (v.b if i % 2 == 0 else -v.b)
        wheelsets.append(body(f"wheelset{i + 1}", "wheelset", x, v.r_0, v.m_w, v.I_wz, None, f"w{i + 1}"))
    car = body("carbody", "carbody", 0.0, v.h_c, v.m_c, v.I_c_yaw, v.I_c_roll, "c")

    def rel(a: Body, b: Body, point, direction):
        """Elongation form of an element from body a to body b at one point."""
        return b.displacement(point, direction, n) - a.displacement(point, direction, n)

    def on(a: Body, b: Body, point, direction) -> dict:
        """An element's geometry: its elongation form from a to b, its point, its bodies."""
        return {"g": rel(a, b, point, direction), "point": tuple(float(p) for p in point),
                "bodies": (a.name, b.name)}

    elements: list[Element] = []
    sides = (("left", 1.0), ("right", -1.0))
    for i, w in enumerate(wheelsets):
        f = frames[i // 2]
        towards_centre = np.sign(f.x - w.x) * v.x_joint_inboard
        for side, s in sides:
            joint = (w.x + towards_centre * v.l_b, s * v.l1, v.r_0)
            box = (w.x, s * v.l1, v.r_0)
            tag = f"w{i + 1}_{side}"
            count = v.n_primary / 2
            elements.append(spring(f"primary_x_{tag}", k="kpx", count=count, **on(w, f, joint, "x")))
            elements.append(spring(f"primary_y_{tag}", k="kpy", count=count, **on(w, f, joint, "y")))
            elements.append(spring(f"primary_z_{tag}", k="k_pz", count=count, **on(w, f, box, "z")))
            elements.append(dashpot(f"primary_cz_{tag}", c="c_pz", count=count, **on(w, f, box, "z")))
    for j, f in enumerate(frames):
        tag = f"f{j + 1}"
        for side, s in sides:
            point = (f.x, s * v.l2, v.h_s)
            count = v.n_secondary / 2
            elements.append(spring(f"secondary_x_{tag}_{side}", k="k_sx", count=count, **on(f, car, point, "x")))
            elements.append(spring(f"secondary_y_{tag}_{side}", k="k_sy", count=count, **on(f, car, point, "y")))
            elements.append(spring(f"secondary_z_{tag}_{side}", k="k_sz", count=count, **on(f, car, point, "z")))
            elements.append(dashpot(f"secondary_cz_{tag}_{side}", c="c_sz", count=count, **on(f, car, point, "z")))
        g_roll = np.zeros(n)
        g_roll[car.phi_index] = 1.0
        g_roll[f.phi_index] = -1.0
        elements.append(spring(f"antiroll_{tag}", g_roll, "k_phi", bodies=(f.name, car.name)))
        for side, s in sides:
            for k in range(v.n_yd):
                point = (f.x, s * v.b_yd, v.h_s)
                elements.append(maxwell(f"yaw_damper_{tag}_{side}{k + 1}", c="csx", k="kncsx",
                                        **on(f, car, point, "x")))
        for k in range(v.n_ld):
            point = (f.x, 0.0, v.h_ld)
            elements.append(maxwell(f"lateral_damper_{tag}_{k + 1}", c="csy", k="kncsy", **on(f, car, point, "y")))
    return Model(
        dof_names=tuple(names),
        mass=mass,
        group=tuple(group),
        bodies=tuple(wheelsets + frames + [car]),
        elements=tuple(elements),
        wheelsets=tuple((w.y_index, w.psi_index) for w in wheelsets),
    )


def vehicle_values(v: Vehicle) -> dict[str, float]:
    """The element parameter values that come from the vehicle (SI).

    Parameters
    ----------
    v : Vehicle
        The vehicle's parameters, SI.

    Returns
    -------
    dict[str, float]
        Element parameter values by key (``k_pz``, ``c_pz``, ``k_sx``, ``k_sy``, ``k_sz``, ``c_sz``,
        ``k_phi``), SI; the six design parameters come from the design.
    """
    return {k: getattr(v, k) for k in ("k_pz", "c_pz", "k_sx", "k_sy", "k_sz", "c_sz", "k_phi")}
