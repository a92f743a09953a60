"""The vehicle's parameters: load ``data/vehicle.toml``, validate, hold them in SI.

The file has a ``[paper]`` section (Appendix Table 1 as printed) and an ``[assumed]``
section (values the paper does not give, each with a reason and a source).  Every
entry is ``{ value = ..., unit = "..." }``; :mod:`robusthunt.units` converts it.

Bad input raises :class:`VehicleFileError`, whose message names the file and the field.
"""
from __future__ import annotations

import dataclasses
import hashlib
import math
import tomllib
from pathlib import Path

from .. import paths
from ..errors import RobusthuntError
from . import units


class VehicleFileError(RobusthuntError):
    """A vehicle file is missing a field, has a bad value, an unknown key or unit."""

    def __init__(self, path, field: str | None, message: str):
        self.path = str(path)
        self.field = field
        where = f"{self.path}: field '{field}'" if field else self.path
        super().__init__(f"{where}: {message}")


# field -> (section, dimension, rule).  rule: 'positive', 'count' or 'sign'.
FIELDS: dict[str, tuple[str, str, str]] = {
    "m_w": ("paper", "mass", "positive"),
    "I_wz": ("paper", "inertia", "positive"),
    "m_f": ("paper", "mass", "positive"),
    "I_fx": ("paper", "inertia", "positive"),
    "I_fz": ("paper", "inertia", "positive"),
    "m_c": ("paper", "mass", "positive"),
    "I_cx": ("paper", "inertia", "positive"),
    "I_cz": ("paper", "inertia", "positive"),
    "k_pz": ("paper", "stiffness", "positive"),
    "k_sx": ("paper", "stiffness", "positive"),
    "k_sy": ("paper", "stiffness", "positive"),
    "k_sz": ("paper", "stiffness", "positive"),
    "c_sz": ("paper", "damping", "positive"),
    "c_pz": ("paper", "damping", "positive"),
    "k_phi": ("paper", "rotational stiffness", "positive"),
    "l_1_2": ("paper", "length", "positive"),
    "l_b": ("paper", "length", "positive"),
    "b_2": ("paper", "length", "positive"),
    "L_2": ("paper", "length", "positive"),
    "l_0_2": ("paper", "length", "positive"),
    "l_2_2": ("paper", "length", "positive"),
    "r_0": ("paper", "length", "positive"),
    "f_11": ("paper", "force", "positive"),
    "f_22": ("paper", "force", "positive"),
    "k_r": ("paper", "stiffness", "positive"),
    "h_c": ("assumed", "length", "positive"),
    "h_f": ("assumed", "length", "positive"),
    "h_s": ("assumed", "length", "positive"),
    "h_ld": ("assumed", "length", "positive"),
    "b_yd": ("assumed", "length", "positive"),
    "n_yd": ("assumed", "dimensionless", "count"),
    "n_ld": ("assumed", "dimensionless", "count"),
    "x_joint_inboard": ("assumed", "dimensionless", "sign"),
    "n_primary": ("assumed", "dimensionless", "count"),
    "n_secondary": ("assumed", "dimensionless", "count"),
    "creep_factor": ("assumed", "dimensionless", "fraction"),
    "carbody_inertias_exchanged": ("assumed", "dimensionless", "flag"),
    "carbody_roll_inertia": ("assumed", "inertia", "positive"),
}
#: fields a vehicle file may leave out (then None: the model uses the printed values)
OPTIONAL = frozenset({"carbody_roll_inertia"})
#: fields that the identification (robusthunt.identify) may set: they may sit in
#: ``[assumed]`` (a handbook value) or in ``[identified]`` (a value identified from the
#: paper's own evidence), never in both.
IDENTIFIABLE = frozenset({"b_yd", "n_ld", "x_joint_inboard", "n_primary", "creep_factor",
                          "carbody_inertias_exchanged", "h_c", "h_f", "h_s", "h_ld", "n_yd",
                          "carbody_roll_inertia"})
SECTIONS = ("paper", "assumed", "identified", "notes")


@dataclasses.dataclass(frozen=True)
class Vehicle:
    """All vehicle parameters in SI units (kg, kg m², m, N/m, N s/m, N m/rad, N).

    Field names follow Appendix Table 1; ``l_1_2`` is the printed 2·l1 and so on,
    with the half-values available as properties (:attr:`l1`, :attr:`b`, ...).
    """

    m_w: float
    I_wz: float
    m_f: float
    I_fx: float
    I_fz: float
    m_c: float
    I_cx: float
    I_cz: float
    k_pz: float
    k_sx: float
    k_sy: float
    k_sz: float
    c_sz: float
    c_pz: float
    k_phi: float
    l_1_2: float
    l_b: float
    b_2: float
    L_2: float
    l_0_2: float
    l_2_2: float
    r_0: float
    f_11: float
    f_22: float
    k_r: float
    h_c: float
    h_f: float
    h_s: float
    h_ld: float
    b_yd: float
    n_yd: int
    n_ld: int
    x_joint_inboard: int
    n_primary: int
    n_secondary: int
    creep_factor: float
    carbody_inertias_exchanged: int
    carbody_roll_inertia: float | None = None
    source: str = dataclasses.field(default="", compare=False)
    sha256: str = dataclasses.field(default="", compare=False)

    @property
    def l1(self) -> float:
        """Lateral semi-spacing of the primary suspension [m]."""
        return self.l_1_2 / 2

    @property
    def b(self) -> float:
        """Half wheelbase [m]."""
        return self.b_2 / 2

    @property
    def L(self) -> float:
        """Half distance between bogie centres [m]."""
        return self.L_2 / 2

    @property
    def l0(self) -> float:
        """Half distance between the contact spots [m]."""
        return self.l_0_2 / 2

    @property
    def l2(self) -> float:
        """Lateral semi-spacing of the secondary suspension [m]."""
        return self.l_2_2 / 2

    @property
    def f11(self) -> float:
        """Longitudinal creep coefficient used by the model, ``creep_factor · f_11`` [N]."""
        return self.creep_factor * self.f_11

    @property
    def f22(self) -> float:
        """Lateral creep coefficient used by the model, ``creep_factor · f_22`` [N]."""
        return self.creep_factor * self.f_22

    @property
    def I_c_roll(self) -> float:
        """Carbody roll inertia used by the model [kg m²].

        ``carbody_roll_inertia`` where the file gives one (a value in the typical range,
        identified), else the printed I_cx, or I_cz if the inertias are exchanged.
        """
        if self.carbody_roll_inertia is not None:
            return self.carbody_roll_inertia
        return self.I_cz if self.carbody_inertias_exchanged else self.I_cx

    @property
    def I_c_yaw(self) -> float:
        """Carbody yaw inertia used by the model [kg m²]: printed I_cz, or I_cx if exchanged."""
        return self.I_cx if self.carbody_inertias_exchanged else self.I_cz

    def replace(self, **changes) -> Vehicle:
        """A copy with some fields changed (SI values)."""
        return dataclasses.replace(self, **changes)


def _check_value(path, name: str, entry, expected_dim: str, rule: str):
    if not isinstance(entry, dict):
        raise VehicleFileError(path, name, "must be a table like { value = 1.0, unit = \"kg\" }")
    if "value" not in entry:
        raise VehicleFileError(path, name, "has no 'value'")
    if "unit" not in entry:
        raise VehicleFileError(path, name, "has no 'unit'")
    value, unit = entry["value"], entry["unit"]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise VehicleFileError(path, name, f"value {value!r} is not a number")
    if not math.isfinite(value):
        raise VehicleFileError(path, name, f"value {value!r} is not finite")
    try:
        dim = units.dimension(str(unit))
    except KeyError:
        raise VehicleFileError(path, name, f"unknown unit {unit!r} (known: {', '.join(units.UNITS)})") from None
    if dim != expected_dim:
        raise VehicleFileError(path, name, f"unit {unit!r} is a {dim}, expected a {expected_dim}")
    si = float(value) * units.factor(str(unit))
    if rule == "positive" and not si > 0:
        raise VehicleFileError(path, name, f"must be positive, got {value} {unit}")
    if rule == "count":
        if si != int(si) or si < 1:
            raise VehicleFileError(path, name, f"must be a whole number >= 1, got {value}")
        return int(si)
    if rule == "fraction" and not 0 < si <= 1:
        raise VehicleFileError(path, name, f"must be in (0, 1], got {value}")
    if rule == "flag":
        if si not in (0.0, 1.0):
            raise VehicleFileError(path, name, f"must be 0 or 1, got {value}")
        return int(si)
    if rule == "sign":
        if si not in (1.0, -1.0):
            raise VehicleFileError(path, name, f"must be 1 or -1, got {value}")
        return int(si)
    return si


def parse_vehicle(data: dict, path="<dict>") -> Vehicle:
    """Validate a parsed vehicle TOML document and build a :class:`Vehicle` (SI)."""
    for section in data:
        if section not in SECTIONS:
            raise VehicleFileError(path, section, f"unknown section (expected {', '.join(SECTIONS)})")
    values = {}
    for section in ("paper", "assumed", "identified"):
        table = data.get(section, {})
        if not isinstance(table, dict):
            raise VehicleFileError(path, section, "must be a table")
        for name, entry in table.items():
            if name not in FIELDS:
                raise VehicleFileError(path, f"{section}.{name}", "unknown key")
            expected_section, dim, rule = FIELDS[name]
            allowed = (expected_section, "identified") if name in IDENTIFIABLE else (expected_section,)
            if section not in allowed:
                raise VehicleFileError(path, f"{section}.{name}", f"belongs in section [{expected_section}]")
            if name in values:
                raise VehicleFileError(path, f"{section}.{name}", "given twice ([assumed] and [identified])")
            values[name] = _check_value(path, f"{section}.{name}", entry, dim, rule)
    for name, (section, _, _) in FIELDS.items():
        if name not in values and name not in OPTIONAL:
            raise VehicleFileError(path, f"{section}.{name}", "missing")
    return Vehicle(**values)


def load_vehicle(path: str | Path | None = None) -> Vehicle:
    """Load and validate a vehicle file (default ``data/vehicle.toml``); values in SI."""
    path = Path(path) if path is not None else paths.VEHICLE
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise VehicleFileError(path, None, f"cannot be read ({exc.strerror})") from None
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise VehicleFileError(path, None, f"is not valid TOML: {exc}") from None
    vehicle = parse_vehicle(data, path)
    return dataclasses.replace(vehicle, source=str(path), sha256=hashlib.sha256(raw).hexdigest())


def section_table(section: str, path: str | Path | None = None) -> list[dict]:
    """The entries of one section of a vehicle file as rows (name, then the entry's keys)."""
    path = Path(path) if path is not None else paths.VEHICLE
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    return [{"name": k, **v} for k, v in data.get(section, {}).items()]


def assumed_table(path: str | Path | None = None) -> list[dict]:
    """The ``[assumed]`` entries (name, value, unit, reason, source)."""
    return section_table("assumed", path)


def identified_table(path: str | Path | None = None) -> list[dict]:
    """The ``[identified]`` entries (name, value, unit, prior, range, source, ...)."""
    return section_table("identified", path)


def paper_table(path: str | Path | None = None) -> list[dict]:
    """The ``[paper]`` entries (name, value, unit, definition)."""
    return section_table("paper", path)
