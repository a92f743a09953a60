"""Fig. 1 of the paper: the vehicle model's bodies and elements, drawn from the model data.

Compute apart from draw: :func:`model_layout` reads the :class:`robusthunt.model.car.Model`
built from a vehicle (its bodies and every suspension element, with the point where it
acts and the two bodies it connects) and places each element; :func:`model_figure` draws
that layout: (a) plan view of the whole car with every element, (b) plan view of the
leading bogie with the symbol of each element, (c) end view of the leading bogie.

Axes as in :mod:`robusthunt.model`: x forward from the car centre, y to the left, z up
from rail level [m].  The boxes of the bodies are schematic (the model has no body
outlines): their sizes come from the vehicle's spacings plus the drawing margins of
:data:`DRAWING`, which are drawing choices, not model values.
"""
from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Rectangle

from ..analysis import models
from ..analysis.models import Setup
from ..model.car import Body, Model, build_model
from .plots import style

#: drawing margins and symbol sizes [m]: schematic only, not model values
DRAWING = {
    "frame_margin_x": 0.35,      # frame box beyond the axles
    "frame_margin_y": 0.18,      # frame box beyond the primary suspension
    "car_margin_x": 1.6,         # carbody box beyond the outer axles
    "car_margin_y": 0.45,        # carbody box beyond the air springs
    "car_height": 2.6,           # carbody box height in the end view
    "wheel_width": 0.12,         # wheel tread width
    "symbol_plan": 0.42,         # length of an element symbol in the plan views
    "symbol_end": 0.34,          # length of an element symbol in the end view
    "offset": 0.07,              # side offset of identical elements at one point
}

#: LaTeX label of each element parameter key (the design parameters as the paper names them)
LABELS = {"kpx": r"$k_{px}$", "kpy": r"$k_{py}$", "k_pz": r"$k_{pz}$", "c_pz": r"$c_{pz}$",
          "k_sx": r"$k_{sx}$", "k_sy": r"$k_{sy}$", "k_sz": r"$k_{sz}$", "c_sz": r"$c_{sz}$",
          "k_phi": r"$k_{\phi}$", "csx": r"$c_{sx}$", "kncsx": r"$k_{ncsx}$", "csy": r"$c_{sy}$",
          "kncsy": r"$k_{ncsy}$"}
KIND_COLOURS = {"spring": "#0072B2", "dashpot": "#D55E00", "maxwell": "#009E73"}
DIRECTIONS = ("x", "y", "z")


@dataclasses.dataclass(frozen=True)
class BodyPlacement:
    """One rigid body: name, group and centre of gravity ``(x, z)`` [m] (all bodies at y = 0).

    Parameters
    ----------
    name : str
        The body's name.
    group : str
        ``"wheelset"``, ``"frame"`` or ``"carbody"``.
    x : float
        Longitudinal position of the centre of gravity, m.
    z : float
        Height of the centre of gravity above rail level, m.
    """

    name: str
    group: str
    x: float
    z: float


@dataclasses.dataclass(frozen=True)
class ElementPlacement:
    """One suspension element as drawn.

    Parameters
    ----------
    name : str
        The element's name in the model (e.g. ``"primary_x_w1_left"``).
    kind : str
        ``"spring"``, ``"dashpot"`` or ``"maxwell"``.
    direction : str
        ``"x"``, ``"y"``, ``"z"`` (the direction of its elongation) or ``"roll"`` (a relative roll, the
        anti-roll bar).
    bodies : tuple[str, str]
        The two bodies it connects.
    point : tuple[float, float, float]
        Where it acts, ``(x, y, z)`` [m]; for a roll element the frame's x, y = 0 and midway between the two
        bodies' centres of gravity.
    label : str
        Its LaTeX label (``$k_{px}$``; a Maxwell element ``$c_{sx}$, $k_{ncsx}$``).
    slot : int, default 0
        Index of this element among identical elements at the same point (drawn side by side).
    """

    name: str
    kind: str
    direction: str
    bodies: tuple[str, str]
    point: tuple[float, float, float]
    label: str
    slot: int = 0


@dataclasses.dataclass(frozen=True)
class ModelLayout:
    """Everything :func:`model_figure` draws: bodies, elements and the spacings used for the boxes [m].

    Parameters
    ----------
    bodies : tuple[BodyPlacement, ...]
        The seven bodies.
    elements : tuple[ElementPlacement, ...]
        Every suspension element as drawn.
    l0 : float
        Half distance of the contact spots, m.
    l1 : float
        Primary lateral semi-spacing, m.
    l2 : float
        Secondary lateral semi-spacing, m.
    r0 : float
        Wheel rolling radius, m.
    b : float
        Half wheelbase, m.
    h_s : float
        Height of the secondary suspension, m.
    """

    bodies: tuple[BodyPlacement, ...]
    elements: tuple[ElementPlacement, ...]
    l0: float          # half distance of the contact spots
    l1: float          # primary lateral semi-spacing
    l2: float          # secondary lateral semi-spacing
    r0: float          # wheel rolling radius
    b: float           # half wheelbase
    h_s: float         # height of the secondary suspension


def element_direction(g: np.ndarray, a: Body, b: Body, point: tuple[float, float, float], ndof: int) -> str:
    """The direction ``x``, ``y`` or ``z`` whose elongation from ``a`` to ``b`` at ``point`` is ``g``.

    Parameters
    ----------
    g : numpy.ndarray
        The element's elongation form, shape (ndof,) [m per coordinate unit].
    a, b : robusthunt.model.car.Body
        The bodies it connects (elongation from ``a`` to ``b``).
    point : tuple of float
        Where the element acts, ``(x, y, z)`` [m].
    ndof : int
        Number of body coordinates.

    Returns
    -------
    str
        The matching direction.

    Raises
    ------
    ValueError
        If no direction reproduces ``g``: the recorded point or bodies are not the ones the
        model's matrices use.
    """
    for d in DIRECTIONS:
        if np.allclose(g, b.displacement(point, d, ndof) - a.displacement(point, d, ndof), atol=1e-12):
            return d
    raise ValueError(f"the elongation form does not match a {'/'.join(DIRECTIONS)} element from {a.name} to "
                     f"{b.name} at {point}")


def model_layout(setup: Setup | None = None, model: Model | None = None) -> ModelLayout:
    """Place the seven bodies and every element of the model (Section 2.1, Fig. 1).

    Parameters
    ----------
    setup : Setup | None, default None
        The model (:class:`robusthunt.models.Setup`; its vehicle is assembled); ``None`` for the default model.
    model : robusthunt.model.car.Model, optional
        The assembled model; default ``build_model(setup.vehicle)``.

    Returns
    -------
    ModelLayout
        One :class:`BodyPlacement` per body and one :class:`ElementPlacement` per element of
        ``model.elements``, in the model's order.  Each element's direction is the one whose
        elongation at its recorded point reproduces its elongation form ``g``
        (:func:`element_direction`), so the drawing shows where the matrices act.
    """
    vehicle = models.resolve(setup).vehicle
    model = model if model is not None else build_model(vehicle)
    bodies = {bd.name: bd for bd in model.bodies}
    placed: list[ElementPlacement] = []
    seen: dict[tuple, int] = {}
    for e in model.elements:
        if e.bodies is None:
            raise ValueError(f"element {e.name} does not record the bodies it connects")
        a, b = bodies[e.bodies[0]], bodies[e.bodies[1]]
        if e.point is None:
            direction = "roll"
            point = (b.x if b.group == "frame" else a.x, 0.0, 0.5 * (a.z + b.z))
        else:
            direction = element_direction(e.g, a, b, e.point, model.ndof)
            point = tuple(float(p) for p in e.point)
        label = (f"{LABELS[e.c]}, {LABELS[e.k]}" if e.kind == "maxwell"
                 else LABELS[e.k if e.kind == "spring" else e.c])
        key = (e.kind, direction, round(point[0], 6), round(point[1], 6), round(point[2], 6))
        slot = seen.get(key, 0)
        seen[key] = slot + 1
        placed.append(ElementPlacement(e.name, e.kind, direction, (a.name, b.name), point, label, slot))
    return ModelLayout(tuple(BodyPlacement(bd.name, bd.group, bd.x, bd.z) for bd in model.bodies), tuple(placed),
                       vehicle.l0, vehicle.l1, vehicle.l2, vehicle.r_0, vehicle.b, vehicle.h_s)


# ---------------------------------------------------------------------------- symbols
def _local(p0, p1, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Points (u along p0 -> p1 as a fraction, v across [m]) in data coordinates."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    d = p1 - p0
    n = np.array([-d[1], d[0]]) / np.hypot(*d)
    return p0 + np.outer(u, d) + np.outer(v, n)


def _spring(ax, p0, p1, width, colour, lw=0.8):
    """A zigzag spring from p0 to p1."""
    u = np.concatenate([[0, 0.2], np.linspace(0.2, 0.8, 9)[1:-1], [0.8, 1]])
    v = np.concatenate([[0, 0], width / 2 * np.array([1, -1, 1, -1, 1, -1, 1]), [0, 0]])
    xy = _local(p0, p1, u, v)
    ax.plot(xy[:, 0], xy[:, 1], color=colour, lw=lw, solid_joinstyle="miter", zorder=4)


def _dashpot(ax, p0, p1, width, colour, lw=0.8):
    """A dashpot from p0 to p1: a cylinder open towards p1 and a piston rod."""
    w = width / 2
    parts = [([0, 0.35], [0, 0]), ([0.35, 0.35], [-w, w]), ([0.35, 0.7], [w, w]), ([0.35, 0.7], [-w, -w]),
             ([0.55, 0.55], [-0.75 * w, 0.75 * w]), ([0.55, 1.0], [0, 0])]
    for u, v in parts:
        xy = _local(p0, p1, np.array(u, float), np.array(v, float))
        ax.plot(xy[:, 0], xy[:, 1], color=colour, lw=lw, zorder=4)


def _symbol(ax, kind: str, p0, p1, width: float):
    """The symbol of an element kind from p0 to p1 (Maxwell: dashpot then series spring)."""
    colour = KIND_COLOURS[kind]
    if kind == "spring":
        _spring(ax, p0, p1, width, colour)
    elif kind == "dashpot":
        _dashpot(ax, p0, p1, width, colour)
    else:
        mid = 0.5 * (np.asarray(p0, float) + np.asarray(p1, float))
        _dashpot(ax, p0, mid, width, colour)
        _spring(ax, mid, p1, width * 0.8, colour)


def _box(ax, x0, y0, x1, y1, color="0.2", facecolor=None, **kw):
    """A body outline (filled when ``facecolor`` is given)."""
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=facecolor is not None, edgecolor=color,
                           facecolor=facecolor if facecolor is not None else "none", zorder=2, **kw))


# ---------------------------------------------------------------------------- the views
def _plan_bodies(ax, lay: ModelLayout, lw: float = 0.8):
    """Bodies in plan view: carbody (dashed, above), frames, wheelsets with wheels and arms."""
    D = DRAWING
    wheelsets = [bd for bd in lay.bodies if bd.group == "wheelset"]
    frames = [bd for bd in lay.bodies if bd.group == "frame"]
    xs = [w.x for w in wheelsets]
    _box(ax, min(xs) - D["car_margin_x"], -(lay.l2 + D["car_margin_y"]), max(xs) + D["car_margin_x"],
         lay.l2 + D["car_margin_y"], lw=lw, ls="--", color="0.35")
    for f in frames:
        _box(ax, f.x - lay.b - D["frame_margin_x"], -(lay.l1 + D["frame_margin_y"]), f.x + lay.b + D["frame_margin_x"],
             lay.l1 + D["frame_margin_y"], lw=lw, color="0.2")
    for w in wheelsets:
        ax.plot([w.x, w.x], [-lay.l0, lay.l0], color="0.2", lw=1.6 * lw, zorder=3)
        for s in (1, -1):
            _box(ax, w.x - lay.r0, s * lay.l0 - D["wheel_width"] / 2, w.x + lay.r0, s * lay.l0 + D["wheel_width"] / 2,
                 lw=lw, color="0.2", facecolor="0.85")
    for bd in lay.bodies:
        ax.plot(bd.x, 0.0, marker="+", color="0.2", ms=5, zorder=5)


#: where the label of an element goes, offset from the middle of its symbol [m] (plan, end view)
LABEL_OFFSETS = {
    "plan": {"kpx": (0.05, -0.3), "kpy": (0.2, 0.05), "k_sx": (-0.1, -0.38), "k_sy": (0.25, 0.12),
             "csx": (-0.3, 0.32), "csy": (0.45, -0.35)},
    "end": {"kpy": (0.05, -0.2), "k_pz": (0.2, 0.0), "c_pz": (-0.3, 0.05), "k_sy": (0.0, -0.2), "k_sz": (0.2, 0.05),
            "c_sz": (-0.35, 0.02), "csy": (-0.45, -0.5), "k_phi": (-0.35, 0.1)},
}


def _label_key(e: ElementPlacement) -> str:
    """The parameter key that names an element's label (a Maxwell element: its dashpot)."""
    for key, tex in LABELS.items():
        if e.label.startswith(tex):
            return key
    return ""


def _label(ax, view: str, e: ElementPlacement, at, labelled: set):
    """Label an element once per view, with a thin leader line from its symbol."""
    if e.label in labelled:
        return
    dx, dy = LABEL_OFFSETS[view].get(_label_key(e), (0.15, 0.15))
    ax.annotate(e.label, xy=at, xytext=(at[0] + dx, at[1] + dy), fontsize=6.5, ha="center", va="center", zorder=6,
                arrowprops={"arrowstyle": "-", "lw": 0.4, "color": "0.4", "shrinkA": 1, "shrinkB": 1})
    labelled.add(e.label)


def _plan_symbols(ax, lay: ModelLayout, elements: Sequence[ElementPlacement]):
    """Element symbols in plan view: x elements along x, y elements along y (outboard of their point)."""
    D = DRAWING
    length, width = D["symbol_plan"], 0.35 * D["symbol_plan"]
    labelled: set = set()
    for e in elements:
        px, py, _ = e.point
        if e.direction not in ("x", "y"):
            continue
        shift = (e.slot - (_slots(elements, e) - 1) / 2) * 2 * D["offset"]
        if e.direction == "x":
            # primary: from the arm's joint away from the axle; secondary: dampers behind the
            # point, springs ahead of it (so that the two do not overlap)
            y = py + shift
            if e.bodies[0].startswith("wheelset"):
                ahead = np.sign(px - _body(lay, e.bodies[0]).x)
            else:
                ahead = -1.0 if e.kind == "maxwell" else 1.0
            p0, p1 = (px, y), (px + ahead * length, y)
        else:
            side = np.sign(py) if py != 0 else 1.0
            x = px + shift
            y0 = py if py != 0 else -length / 2
            p0, p1 = (x, y0), (x, y0 + side * length)
        if e.bodies[0].startswith("wheelset"):
            box = _body(lay, e.bodies[0])
            ax.plot([box.x, px], [py, py], color="0.2", lw=1.0, zorder=3)       # the rotating arm
        _symbol(ax, e.kind, p0, p1, width)
        if py >= 0:
            _label(ax, "plan", e, (0.5 * (p0[0] + p1[0]), 0.5 * (p0[1] + p1[1])), labelled)


def _slots(elements: Sequence[ElementPlacement], e: ElementPlacement) -> int:
    """How many identical elements share ``e``'s point (drawn side by side)."""
    return sum(1 for o in elements if o.kind == e.kind and o.direction == e.direction and o.point == e.point)


def _body(lay: ModelLayout, name: str) -> BodyPlacement:
    return next(bd for bd in lay.bodies if bd.name == name)


def _end_view(ax, lay: ModelLayout, elements: Sequence[ElementPlacement], lw: float = 0.8):
    """End view (y, z) of one bogie: wheelset, frame, carbody and their y, z and roll elements.

    Vertical elements rise from their point; the frame box spans from the top of the primary
    symbols to the secondary suspension, the carbody box starts at the top of the secondary
    symbols (schematic: + marks each centre of gravity).
    """
    D = DRAWING
    length, width = D["symbol_end"], 0.35 * D["symbol_end"]
    frame = next(bd for bd in lay.bodies if bd.group == "frame" and bd.x > 0)
    car = next(bd for bd in lay.bodies if bd.group == "carbody")
    wheelset = next(bd for bd in lay.bodies if bd.group == "wheelset")
    ax.axhline(0.0, color="0.5", lw=lw)
    for s in (1, -1):
        _box(ax, s * lay.l0 - D["wheel_width"] / 2, 0.0, s * lay.l0 + D["wheel_width"] / 2, 2 * lay.r0, lw=lw,
             facecolor="0.85")
    ax.plot([-lay.l1, lay.l1], [wheelset.z, wheelset.z], color="0.2", lw=1.6 * lw, zorder=3)
    _box(ax, -(lay.l2 + D["frame_margin_y"]), lay.r0 + length, lay.l2 + D["frame_margin_y"], lay.h_s, lw=lw)
    floor = lay.h_s + length
    _box(ax, -(lay.l2 + D["car_margin_y"]), floor, lay.l2 + D["car_margin_y"], floor + D["car_height"], lw=lw)
    for bd in (wheelset, frame, car):
        ax.plot(0.0, bd.z, marker="+", color="0.2", ms=5, zorder=5)
    labelled: set = set()
    for e in elements:
        _, py, pz = e.point
        n = _slots(elements, e)
        shift = (e.slot - (n - 1) / 2) * 2 * D["offset"]
        if e.direction == "z":
            y = py - (2 * D["offset"] * np.sign(py) if e.kind == "dashpot" else 0.0)   # damper inboard of the spring
            p0, p1 = (y, pz), (y, pz + length)
        elif e.direction == "y":
            side = np.sign(py) if py != 0 else 1.0                                    # outboard of the point
            z = pz + shift
            y0 = py if py != 0 else -length / 2
            p0, p1 = (y0, z), (y0 + side * length, z)
        elif e.direction == "roll":
            ax.add_patch(Circle((0.0, pz), 0.08, fill=False, edgecolor=KIND_COLOURS[e.kind], lw=lw, zorder=4))
            ax.plot([-0.3, 0.3], [pz, pz], color=KIND_COLOURS[e.kind], lw=lw, zorder=4)
            _label(ax, "end", e, (-0.3, pz), labelled)
            continue
        else:
            continue
        _symbol(ax, e.kind, p0, p1, width)
        if py >= 0:
            _label(ax, "end", e, (0.5 * (p0[0] + p1[0]), 0.5 * (p0[1] + p1[1])), labelled)


def model_figure(layout: ModelLayout) -> Figure:
    """Draw Fig. 1: the bodies and every suspension element of the model.

    Parameters
    ----------
    layout : ModelLayout
        From :func:`model_layout`.

    Returns
    -------
    matplotlib.figure.Figure
        Panel a: plan view of the car with every element at its point (marker by kind);
        panel b: plan view of the leading bogie (x > 0) with the element symbols; panel c: end
        view of the leading bogie.  Springs blue, dashpots orange, Maxwell elements (dashpot
        in series with a spring) green; a plus sign marks a centre of gravity.
    """
    lead = [e for e in layout.elements if e.point[0] > 0]
    with style():
        fig = plt.figure(figsize=(6.5, 4.8), constrained_layout=True)
        grid = fig.add_gridspec(2, 2, height_ratios=[0.85, 2.2], width_ratios=[1.45, 1.0])
        ax_all = fig.add_subplot(grid[0, :])
        ax_plan = fig.add_subplot(grid[1, 0])
        ax_end = fig.add_subplot(grid[1, 1])
        _plan_bodies(ax_all, layout, lw=0.6)
        markers = {"x": ">", "y": "^", "z": "o", "roll": "s"}
        for kind, colour in KIND_COLOURS.items():
            for d, m in markers.items():
                pts = np.array([e.point[:2] for e in layout.elements if e.kind == kind and e.direction == d])
                if len(pts):
                    ax_all.plot(pts[:, 0], pts[:, 1], ls="", marker=m, ms=3, color=colour, mfc="none", mew=0.6,
                                zorder=5, label=f"{kind}, {d}")
        ax_all.legend(ncol=1, fontsize=5.5, loc="center left", bbox_to_anchor=(1.0, 0.5), markerscale=1.2)
        ax_all.set_title(f"(a) plan view, all {len(layout.elements)} elements (x forward, y left)")
        _plan_bodies(ax_plan, layout)
        _plan_symbols(ax_plan, layout, lead)
        frame = next(bd for bd in layout.bodies if bd.group == "frame" and bd.x > 0)
        half = layout.b + DRAWING["frame_margin_x"] + 0.5
        ax_plan.set_xlim(frame.x - half, frame.x + half)
        ax_plan.set_ylim(-(layout.l2 + DRAWING["car_margin_y"] + 0.3), layout.l2 + DRAWING["car_margin_y"] + 0.3)
        ax_plan.set_title("(b) leading bogie, plan view")
        _end_view(ax_end, layout, lead)
        ax_end.set_xlim(-(layout.l2 + DRAWING["car_margin_y"] + 0.2), layout.l2 + DRAWING["car_margin_y"] + 0.2)
        car = next(bd for bd in layout.bodies if bd.group == "carbody")
        ax_end.set_ylim(-0.15, car.z + 0.35)
        ax_end.set_title("(c) leading bogie, end view")
        for ax in (ax_all, ax_plan, ax_end):
            ax.set_aspect("equal")
            ax.grid(False)
            ax.tick_params(labelsize=6)
        ax_all.set_xlabel("x (m)", fontsize=6.5)
        ax_plan.set_xlabel("x (m)", fontsize=6.5)
        ax_plan.set_ylabel("y (m)", fontsize=6.5)
        ax_end.set_xlabel("y (m)", fontsize=6.5)
        ax_end.set_ylabel("z (m)", fontsize=6.5)
    return fig
