"""The vehicle's parameters: load a model's vehicle file, validate, hold them in SI.

A vehicle file (``robusthunt/data/models/<name>/vehicle.toml``, hand-edited) has a ``[paper]``
section (Appendix Table 1 as printed), an ``[assumed]`` section (values the paper does not
give, each with a reason and a source) and ``[notes]``.  Values identified from the paper's
own evidence are generated, never typed: they sit in the ``[identified]`` section of a separate
file beside it, ``identified.toml`` (written by :mod:`robusthunt.identification.vehicle_file`),
which :func:`load_vehicle` merges over the vehicle file; a field is in one of the two, never in
both.  Every entry is ``{ value = ..., unit = "..." }``; :mod:`robusthunt.model.units` converts it.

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
    """A vehicle file is missing a field, has a bad value, an unknown key or unit.

    Parameters
    ----------
    path : str or Path
        The vehicle file.
    field : str | None
        The offending field (``"section.name"``), or ``None`` for the file as a whole.
    message : str
        What is wrong with it.
    """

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
    "creep_factor": ("assumed", "dimensionless", "positive"),
    "carbody_inertias_exchanged": ("assumed", "dimensionless", "flag"),
    "carbody_roll_inertia": ("assumed", "inertia", "positive"),
    "carbody_yaw_inertia": ("assumed", "inertia", "positive"),
}
OPTIONAL = frozenset({"carbody_roll_inertia", "carbody_yaw_inertia"})  # may be left out (None: printed values)
#: fields that the identification (robusthunt.identification.identify) may set: they may sit in
#: ``[assumed]`` (a handbook value) or in ``[identified]`` of the generated ``identified.toml``
#: (a value identified from the paper's own evidence), never in both.
IDENTIFIABLE = frozenset({"b_yd", "n_ld", "x_joint_inboard", "n_primary", "creep_factor",
                          "carbody_inertias_exchanged", "h_c", "h_f", "h_s", "h_ld", "n_yd",
                          "carbody_roll_inertia", "carbody_yaw_inertia"})
SECTIONS = ("paper", "assumed", "identified", "notes")
#: the sections of the hand-edited vehicle file, and of its generated companion
HAND_SECTIONS = ("paper", "assumed", "notes")
GENERATED_SECTIONS = ("identified",)


@dataclasses.dataclass(frozen=True)
class Vehicle:
    """All vehicle parameters in SI units (kg, kg m², m, N/m, N s/m, N m/rad, N).

    Field names follow Appendix Table 1; ``l_1_2`` is the printed 2·l1 and so on,
    with the half-values available as properties (:attr:`l1`, :attr:`b`, ...).

    Parameters
    ----------
    m_w : float
        Mass of the wheelset, kg (Appendix Table 1).
    I_wz : float
        Yaw inertia of the wheelset, kg m².
    m_f : float
        Mass of the bogie frame, kg.
    I_fx : float
        Roll inertia of the bogie frame, kg m².
    I_fz : float
        Yaw inertia of the bogie frame (printed I_fy), kg m².
    m_c : float
        Mass of the carbody, kg.
    I_cx : float
        Roll inertia of the carbody as printed, kg m² (see :attr:`I_c_roll`).
    I_cz : float
        Yaw inertia of the carbody as printed (I_cy), kg m² (see :attr:`I_c_yaw`).
    k_pz : float
        Primary vertical stiffness per axle box (the paper's "per axle", see ``n_primary``), N/m.
    k_sx : float
        Secondary longitudinal stiffness per air spring, N/m.
    k_sy : float
        Secondary lateral stiffness per air spring, N/m.
    k_sz : float
        Secondary vertical stiffness per air spring, N/m.
    c_sz : float
        Secondary vertical damping per damper, N s/m.
    c_pz : float
        Primary vertical damping per axle box, N s/m.
    k_phi : float
        Anti-roll bar stiffness per bogie, N m/rad.
    l_1_2 : float
        Lateral spacing of the primary suspension, 2·l1, m.
    l_b : float
        Length of the axle box arm, m.
    b_2 : float
        Wheel base, 2·b, m.
    L_2 : float
        Distance between the bogie centres, 2·L, m.
    l_0_2 : float
        Distance of the contact spots, 2·l0, m.
    l_2_2 : float
        Lateral spacing of the secondary suspension, 2·l2, m.
    r_0 : float
        Wheel rolling radius, m.
    f_11 : float
        Longitudinal creep coefficient f_ξ as printed, N.
    f_22 : float
        Lateral creep coefficient f_η as printed, N.
    k_r : float
        Wheel–rail contact stiffness, N/m (loaded and validated; enters no matrix).
    h_c : float
        Carbody centre of gravity above rail, m (assumed).
    h_f : float
        Bogie frame centre of gravity above rail, m (assumed).
    h_s : float
        Height of the secondary suspension forces above rail, m (assumed).
    h_ld : float
        Height of the secondary lateral dampers above rail, m (assumed).
    b_yd : float
        Lateral semi-spacing of the yaw dampers, m (assumed or identified).
    n_yd : int
        Yaw dampers per bogie side.
    n_ld : int
        Secondary lateral dampers per bogie.
    x_joint_inboard : int
        ``1`` if the rotating-arm joint lies towards the bogie centre, ``-1`` if outboard.
    n_primary : int
        Axle boxes per wheelset; ``kpx``, ``kpy``, ``k_pz``, ``c_pz`` are per axle box (the paper's "per
        axle" read as per axle box).
    n_secondary : int
        Air springs (and secondary vertical dampers) per bogie.
    creep_factor : float
        Factor on the printed creep coefficients, > 0 (may exceed 1: a larger contact patch).
    carbody_inertias_exchanged : int
        ``1`` if the printed carbody roll and yaw inertias are taken as exchanged, else ``0``.
    carbody_roll_inertia : float | None, default None
        Carbody roll inertia overriding the printed one, kg m²; ``None`` to use the printed value.
    carbody_yaw_inertia : float | None, default None
        Carbody yaw inertia overriding the printed one, kg m²; ``None``: printed (and out of the key).
    source : str, optional
        The vehicle file the values were read from (not compared).
    sha256 : str, optional
        SHA-256 of that file's bytes, followed by its ``identified.toml``'s where there is one,
        hex (not compared).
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
    carbody_yaw_inertia: float | None = dataclasses.field(default=None, metadata={"key_omit_default": True})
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
        """Carbody yaw inertia used [kg m²]: ``carbody_yaw_inertia``, else printed I_cz (I_cx if exchanged)."""
        if self.carbody_yaw_inertia is not None:
            return self.carbody_yaw_inertia
        return self.I_cx if self.carbody_inertias_exchanged else self.I_cz

    def replace(self, **changes) -> Vehicle:
        """A copy with some fields changed (SI values).

        Parameters
        ----------
        **changes
            Field names and their new values, SI.

        Returns
        -------
        Vehicle
            A new vehicle; this one is unchanged.
        """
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


def parse_vehicle(data: dict, path="<dict>", identified_path=None) -> Vehicle:
    """Validate a parsed vehicle TOML document and build a :class:`Vehicle` (SI).

    Parameters
    ----------
    data : dict
        The parsed TOML document: sections ``[paper]``, ``[assumed]``, ``[identified]``, ``[notes]``,
        entries ``{ value, unit }`` in any unit of :data:`robusthunt.model.units.UNITS`.
    path : str or Path, optional
        File name used in the error messages.
    identified_path : str or Path, optional
        File name used in the error messages of the ``[identified]`` section (its generated
        file); ``None`` for ``path``.

    Returns
    -------
    Vehicle
        The validated parameters, SI; :class:`VehicleFileError` naming the file and field otherwise.
    """
    for section in data:
        if section not in SECTIONS:
            raise VehicleFileError(path, section, f"unknown section (expected {', '.join(SECTIONS)})")
    values = {}
    for section in ("paper", "assumed", "identified"):
        where = identified_path if section == "identified" and identified_path is not None else path
        table = data.get(section, {})
        if not isinstance(table, dict):
            raise VehicleFileError(where, section, "must be a table")
        for name, entry in table.items():
            if name not in FIELDS:
                raise VehicleFileError(where, f"{section}.{name}", "unknown key")
            expected_section, dim, rule = FIELDS[name]
            allowed = (expected_section, "identified") if name in IDENTIFIABLE else (expected_section,)
            if section not in allowed:
                raise VehicleFileError(where, f"{section}.{name}", f"belongs in section [{expected_section}]")
            if name in values:
                raise VehicleFileError(where, f"{section}.{name}", "given twice ([assumed] and [identified])")
            values[name] = _check_value(where, f"{section}.{name}", entry, dim, rule)
    for name, (section, _, _) in FIELDS.items():
        if name not in values and name not in OPTIONAL:
            raise VehicleFileError(path, f"{section}.{name}", "missing")
    return Vehicle(**values)


def _read_toml(path: Path, sections: tuple[str, ...], other: str) -> tuple[bytes, dict]:
    try:
        raw = path.read_bytes()
        data = tomllib.loads(raw.decode("utf-8"))
    except OSError as exc:
        raise VehicleFileError(path, None, f"cannot be read ({exc.strerror})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise VehicleFileError(path, None, f"is not valid TOML: {exc}") from None
    for section in set(data) & set(SECTIONS) - set(sections):
        raise VehicleFileError(path, section, f"belongs in {other}")
    return raw, data


def _read(path: Path) -> tuple[list[bytes], dict, Path | None]:
    """The vehicle file and its generated ``identified.toml`` beside it (if any), read and merged."""
    raw, data = _read_toml(path, HAND_SECTIONS, f"the generated {paths.IDENTIFIED_FILE} beside it")
    extra = path.with_name(paths.IDENTIFIED_FILE)
    if not extra.is_file():
        return [raw], data, None
    raw_id, ident = _read_toml(extra, GENERATED_SECTIONS, f"the hand-edited vehicle file {path.name}")
    return [raw, raw_id], {**data, **ident}, extra


def load_vehicle(path: str | Path) -> Vehicle:
    """Load and validate a vehicle file, merged with its generated ``identified.toml``; SI values.

    A loader: it takes a file (a named model's vehicle is ``rh.load(name).vehicle``,
    :func:`robusthunt.model.setup.load`).

    Parameters
    ----------
    path : str | Path
        The vehicle TOML file.  Its identified values, where it has any, are read from
        ``identified.toml`` beside it.

    Returns
    -------
    Vehicle
        The validated parameters, SI, with the file's name and the SHA-256 of the bytes read.
    """
    path = Path(path)
    raws, data, extra = _read(path)
    vehicle = parse_vehicle(data, path, extra)
    return dataclasses.replace(vehicle, source=str(path), sha256=hashlib.sha256(b"".join(raws)).hexdigest())


def section_table(section: str, path: str | Path) -> list[dict]:
    """The entries of one section of a vehicle file (with its ``identified.toml``) as rows.

    Parameters
    ----------
    section : str
        ``"paper"``, ``"assumed"``, ``"identified"`` (from the generated file) or ``"notes"``.
    path : str | Path
        The vehicle TOML file (e.g. ``setup.vehicle.source``).

    Returns
    -------
    list[dict]
        One row per entry: ``{"name": ..., **entry}`` with the values as written (paper units).
    """
    path = Path(path)
    data = _read(path)[1]
    return [{"name": k, **v} for k, v in data.get(section, {}).items()]


def assumed_table(path: str | Path) -> list[dict]:
    """The ``[assumed]`` entries (name, value, unit, reason, source).

    Parameters
    ----------
    path : str | Path
        The vehicle TOML file (e.g. ``setup.vehicle.source``).

    Returns
    -------
    list[dict]
        One row per ``[assumed]`` entry, values as written.
    """
    return section_table("assumed", path)


def identified_table(path: str | Path) -> list[dict]:
    """The ``[identified]`` entries of the generated ``identified.toml`` (name, value, unit, prior, range, ...).

    Parameters
    ----------
    path : str | Path
        The vehicle TOML file (e.g. ``setup.vehicle.source``).

    Returns
    -------
    list[dict]
        One row per ``[identified]`` entry, values as written.
    """
    return section_table("identified", path)


def paper_table(path: str | Path) -> list[dict]:
    """The ``[paper]`` entries (name, value, unit, definition).

    Parameters
    ----------
    path : str | Path
        The vehicle TOML file (e.g. ``setup.vehicle.source``).

    Returns
    -------
    list[dict]
        One row per ``[paper]`` entry (Appendix Table 1), values as printed.
    """
    return section_table("paper", path)
