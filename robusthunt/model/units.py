"""The paper's units <-> SI: the only place conversion factors live.

Everything inside :mod:`robusthunt` is SI (kg, m, s, N, rad).  The paper quotes
stiffness in kN/mm, damping in kN·s/m, speed in km/h and lengths in mm; data files
may use any unit listed in :data:`UNITS` and are converted once, when loaded.

The design vector (the six optimised parameters of Section 2.2, Table 2) is always
given in the paper's units at the public interface, columns :data:`DESIGN_COLUMNS`.
"""
from __future__ import annotations

import numpy as np

from ..names import PARAMETER_NAMES, PARAMETER_UNITS

#: unit string -> (dimension, factor to SI)
UNITS: dict[str, tuple[str, float]] = {
    "-": ("dimensionless", 1.0),
    "kg": ("mass", 1.0),
    "t": ("mass", 1.0e3),
    "kg m2": ("inertia", 1.0),
    "t m2": ("inertia", 1.0e3),
    "m": ("length", 1.0),
    "cm": ("length", 1.0e-2),
    "mm": ("length", 1.0e-3),
    "N/m": ("stiffness", 1.0),
    "kN/m": ("stiffness", 1.0e3),
    "kN/mm": ("stiffness", 1.0e6),
    "MN/m": ("stiffness", 1.0e6),
    "N s/m": ("damping", 1.0),
    "kN s/m": ("damping", 1.0e3),
    "MN s/m": ("damping", 1.0e6),
    "N m/rad": ("rotational stiffness", 1.0),
    "kN m/rad": ("rotational stiffness", 1.0e3),
    "MN m/rad": ("rotational stiffness", 1.0e6),
    "N": ("force", 1.0),
    "kN": ("force", 1.0e3),
    "MN": ("force", 1.0e6),
    "m/s": ("speed", 1.0),
    "km/h": ("speed", 1.0 / 3.6),
    "Hz": ("frequency", 1.0),
}

#: the six design parameters (Table 2), in the order of every design array (see robusthunt.names)
DESIGN_COLUMNS: tuple[str, ...] = PARAMETER_NAMES
#: the paper's unit of each design column
DESIGN_UNITS: tuple[str, ...] = PARAMETER_UNITS


def normalise_unit(unit: str) -> str:
    """Canonical spelling of a unit string ('kN·s/m' -> 'kN s/m', 'kg·m²' -> 'kg m2').

    Parameters
    ----------
    unit : str
        A unit string as written in a data file, e.g. ``"kN·s/m"``.

    Returns
    -------
    str
        The spelling used as key of :data:`UNITS`, e.g. ``"kN s/m"``.
    """
    u = " ".join(unit.replace("·", " ").replace("²", "2").replace("*", " ").split())
    return u.replace("kg m^2", "kg m2").replace("t m^2", "t m2")


def factor(unit: str) -> float:
    """Factor that converts a value in ``unit`` to SI.  Raises KeyError for unknown units.

    Parameters
    ----------
    unit : str
        A unit of :data:`UNITS`, any spelling :func:`normalise_unit` accepts.

    Returns
    -------
    float
        The factor: value in ``unit`` times it is the value in SI.
    """
    return UNITS[normalise_unit(unit)][1]


def dimension(unit: str) -> str:
    """Physical dimension of ``unit`` (e.g. 'stiffness').  Raises KeyError if unknown.

    Parameters
    ----------
    unit : str
        A unit of :data:`UNITS`, any spelling :func:`normalise_unit` accepts.

    Returns
    -------
    str
        The dimension's name, e.g. ``"stiffness"`` or ``"damping"``.
    """
    return UNITS[normalise_unit(unit)][0]


def to_si(value, unit: str):
    """Convert ``value`` given in ``unit`` to SI.

    Parameters
    ----------
    value : float or array_like
        Value(s) in ``unit``.
    unit : str
        The unit of ``value``.

    Returns
    -------
    float or np.ndarray
        The value(s) in SI: a float for a scalar, an array otherwise.
    """
    return np.asarray(value, dtype=float) * factor(unit) if np.ndim(value) else float(value) * factor(unit)


DESIGN_FACTORS = np.array([factor(u) for u in DESIGN_UNITS])


def kmh_to_ms(speed_kmh):
    """km/h -> m/s.

    Parameters
    ----------
    speed_kmh : float or array_like
        Speed, km/h.

    Returns
    -------
    float or np.ndarray
        Speed, m/s.
    """
    return to_si(speed_kmh, "km/h")


def design_to_si(designs) -> np.ndarray:
    """Designs in the paper's units, shape (n, 6) or (6,), -> SI (N/m, N s/m).

    Columns are :data:`DESIGN_COLUMNS`: kpx, kpy [kN/mm], csx, csy [kN·s/m],
    kncsx, kncsy [kN/mm].

    Parameters
    ----------
    designs : array_like, shape (n, 6) or (6,)
        Designs in the paper's units (Table 2), columns :data:`DESIGN_COLUMNS`.

    Returns
    -------
    np.ndarray
        The designs in SI (N/m, N s/m), same shape.
    """
    d = np.asarray(designs, dtype=float)
    if d.shape[-1] != 6:
        raise ValueError(f"designs must have 6 columns {DESIGN_COLUMNS}, got shape {d.shape}")
    return d * DESIGN_FACTORS

