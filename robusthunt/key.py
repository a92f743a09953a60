"""The key of every cached or shipped artefact, defined once: a hash of the values it depends on.

:func:`artefact_key` is the one function that names a cached or shipped result (a design
search, a shipped results file, a computed table, a population report, an
identification).  It hashes

* the **parsed values** the artefact depends on, as :func:`canonical` writes them: numbers
  by value (a float by its shortest round-trip ``repr``, so a value read back from JSON
  gives the same key), arrays and tuples as lists, dataclasses by their compared fields
  (a field declared ``compare=False``, such as :attr:`robusthunt.model.vehicle.Vehicle.source`
  and ``sha256``, is provenance and never enters a key; a field with the metadata
  ``key_omit_default`` is left out at its default: a criterion added later, off by default,
  such as :attr:`robusthunt.model.modes.HuntingRule.max_frame_relative`, keeps the keys of the
  values without it);
* the artefact's ``kind`` (``"search"``, ``"table"``, ...);
* :data:`SCHEMA`, bumped by hand when a file format or the meaning of a result changes.

Never file bytes, paths, comments, chunk sizes or the package version: editing a comment in
a data file keeps every key, and a value changed in memory changes it.

Layer: top (imports only :mod:`robusthunt.store`); every layer may import it.
"""
from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping
from typing import Any

from .store import short_hash

#: Bump by hand when the format or the meaning of a cached or shipped artefact changes
#: (every key changes with it, so no old file is served under the new meaning).
SCHEMA = 1


def canonical(value: Any) -> Any:
    """``value`` as plain JSON data, the form in which it enters a key.

    Parameters
    ----------
    value : Any
        ``None``, a bool, int, float, str, a numpy scalar or array, a mapping, list or
        tuple of those, or a dataclass instance (its fields with ``compare=True``).

    Returns
    -------
    Any
        Dicts with str keys, lists, Python ints, floats (non-finite ones kept: they are
        written as ``NaN``/``Infinity``), str, bool and None.

    Raises
    ------
    TypeError
        For any other type, naming it: a value of unknown form must be turned into data
        by the caller, never hashed by its ``str``.
    """
    if value is None or isinstance(value, (bool, str)):
        return value
    if hasattr(value, "dtype") and getattr(value, "ndim", None) == 0:
        value = value.item()                              # numpy scalar
    elif hasattr(value, "tolist") and hasattr(value, "ndim"):
        return canonical(value.tolist())                  # numpy array
    if isinstance(value, bool):
        return value
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        return float(value)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: canonical(getattr(value, f.name)) for f in dataclasses.fields(value)
                if f.compare and not (f.metadata.get("key_omit_default") and getattr(value, f.name) == f.default)}
    if isinstance(value, Mapping):
        return {str(k): canonical(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [canonical(v) for v in value]
    raise TypeError(f"key: cannot hash a value of type {type(value).__name__} ({value!r:.60}); "
                    "give its values as data")


def encode(kind: str, values: Any) -> str:
    """The text :func:`artefact_key` hashes: ``{"schema", "kind", "values"}`` as sorted, compact JSON.

    Parameters
    ----------
    kind : str
        What the artefact is (``"search"``, ``"table"``, ``"population"``, ``"identification"``).
    values : Any
        The values it depends on (:func:`canonical`).

    Returns
    -------
    str
        The JSON text.
    """
    return json.dumps({"schema": SCHEMA, "kind": str(kind), "values": canonical(values)},
                      sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=True)


def artefact_key(kind: str, values: Any) -> str:
    """The key of a cached or shipped artefact: 16 hex digits of the sha256 of :func:`encode`.

    Parameters
    ----------
    kind : str
        What the artefact is (``"search"``, ``"table"``, ``"population"``, ``"identification"``).
    values : Any
        Every parsed value the artefact depends on (:func:`canonical`).

    Returns
    -------
    str
        16 hexadecimal digits (:data:`robusthunt.store.KEY_LENGTH`).
    """
    return short_hash(encode(kind, values))


def same_values(a: Any, b: Any) -> bool:
    """Whether two values are the same for a key (:func:`canonical`, NaN equal to NaN).

    Parameters
    ----------
    a, b : Any
        Two values.

    Returns
    -------
    bool
        ``True`` when they would hash alike.
    """
    return json.dumps(canonical(a), sort_keys=True, allow_nan=True) == json.dumps(canonical(b), sort_keys=True,
                                                                                   allow_nan=True)


__all__ = ["SCHEMA", "artefact_key", "canonical", "encode", "same_values"]
