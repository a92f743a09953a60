"""Physical ranges of the carbody inertias, as radii of gyration of the body's mass and dimensions.

A body of mass m and radius of gyration i about an axis has the inertia ``I = m i²``.  For the
carbody (length L, width w, height h of its cross-section, bogie centres 2a apart) two mass
distributions bound i about each axis through the centre of gravity:

* **roll** (longitudinal axis): from a homogeneous box, ``i² = (w² + h²) / 12``, to a thin-walled
  box whose mass lies in its skin (sides, roof and floor of equal mass per area),
  ``i² = (w h²/2 + w³/6 + h w²/2 + h³/6) / (2 (w + h))``: the mass of a carbody, equipment
  included, lies inside its skin, so the second is a physical upper limit;
* **yaw** (vertical axis): from a homogeneous body over the length between the bogie centres
  only, ``i² = ((2a)² + w²) / 12`` (all the mass between the bogies, as for a car whose heavy
  equipment hangs between them), to a thin-walled box over the whole length,
  ``i² = L²/12 + (h w²/2 + w³/6) / (2 (w + h))`` (the upper limit for the same reason).

The dimensions, with their sources, are in the candidates file (``[carbody_dimensions]``);
``tests/test_physical_ranges.py`` checks that its ranges are these.
"""
from __future__ import annotations

import tomllib
from pathlib import Path

from .evidence import IdentificationError


def roll_gyration_squared(width: float, height: float) -> tuple[float, float]:
    """Bounds of the squared roll radius of gyration, m² (module docstring).

    Parameters
    ----------
    width, height : float
        Width and height of the carbody's cross-section, m.

    Returns
    -------
    tuple[float, float]
        (homogeneous box, thin-walled box), m².

    Examples
    --------
    >>> lo, hi = roll_gyration_squared(3.0, 3.0)
    >>> round(lo, 3), round(hi, 3)
    (1.5, 3.0)
    """
    w, h = float(width), float(height)
    solid = (w ** 2 + h ** 2) / 12
    shell = (w * h ** 2 / 2 + w ** 3 / 6 + h * w ** 2 / 2 + h ** 3 / 6) / (2 * (w + h))
    return solid, shell


def yaw_gyration_squared(length: float, width: float, height: float, span: float) -> tuple[float, float]:
    """Bounds of the squared yaw radius of gyration, m² (module docstring).

    Parameters
    ----------
    length : float
        Carbody length L, m.
    width, height : float
        Width and height of its cross-section, m.
    span : float
        Distance between the bogie centres 2a, m.

    Returns
    -------
    tuple[float, float]
        (homogeneous between the bogie centres, thin-walled box over the length), m².

    Examples
    --------
    >>> lo, hi = yaw_gyration_squared(24.0, 3.0, 3.0, 18.0)
    >>> round(lo, 2), round(hi, 2)
    (27.75, 48.75)
    """
    L, w, h, a2 = (float(x) for x in (length, width, height, span))
    lo = (a2 ** 2 + w ** 2) / 12
    hi = L ** 2 / 12 + (h * w ** 2 / 2 + w ** 3 / 6) / (2 * (w + h))
    return lo, hi


def carbody_dimensions(path: str | Path) -> dict[str, float]:
    """The ``[carbody_dimensions]`` of a candidates file: ``length``, ``width``, ``height`` [m].

    Parameters
    ----------
    path : str | Path
        The candidates file.

    Returns
    -------
    dict[str, float]
        The three dimensions, m; :class:`IdentificationError` naming the file and field otherwise.
    """
    path = Path(path)
    try:
        table = tomllib.loads(path.read_text(encoding="utf-8"))["carbody_dimensions"]
        out = {k: float(table[k]) for k in ("length", "width", "height")}
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise IdentificationError(f"{path}: cannot read: {exc}") from None
    except KeyError as exc:
        raise IdentificationError(f"{path}: field 'carbody_dimensions.{exc.args[0]}': missing") from None
    except (TypeError, ValueError) as exc:
        raise IdentificationError(f"{path}: field 'carbody_dimensions': not a number ({exc})") from None
    for k, v in out.items():
        if not v > 0:
            raise IdentificationError(f"{path}: field 'carbody_dimensions.{k}': must be > 0, got {v}")
    return out


def inertia_ranges(mass: float, span: float, dims: dict[str, float]) -> dict[str, tuple[float, float]]:
    """The carbody roll and yaw inertia ranges, kg m², keyed by the candidates' field names.

    Parameters
    ----------
    mass : float
        Carbody mass, kg.
    span : float
        Distance between the bogie centres, m.
    dims : dict[str, float]
        :func:`carbody_dimensions`.

    Returns
    -------
    dict[str, tuple[float, float]]
        ``carbody_roll_inertia`` and ``carbody_yaw_inertia``: (low, high), kg m².
    """
    r = roll_gyration_squared(dims["width"], dims["height"])
    y = yaw_gyration_squared(dims["length"], dims["width"], dims["height"], span)
    return {"carbody_roll_inertia": (mass * r[0], mass * r[1]), "carbody_yaw_inertia": (mass * y[0], mass * y[1])}
