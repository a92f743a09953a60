"""The named models and which one is in use: vehicle, hunting-rule and index-settings files.

Two models exist (:data:`robusthunt.paths.MODELS`):

* ``"identified"`` (the default): the values the paper leaves out identified from its own
  evidence (:mod:`robusthunt.identify`, notebooks/00_identification);
* ``"handbook"``: the model before that, handbook values throughout (``data/handbook/``).

Every function that loads a default (``load_vehicle()``, ``load_hunting_rule()``,
``load_index_settings()`` and everything built on them: the indices, the search, the
notebooks) reads the files of the model in use.  Select one with :func:`select_model`,
the environment variable ``ROBUSTHUNT_MODEL``, the CLI option ``--model`` or the notebook
parameter ``model``.
"""
from __future__ import annotations

import contextlib
import dataclasses
import os
import tomllib
from typing import Iterator

from . import paths, stability
from .errors import RobusthuntError
from .indices import IndexSettings, load_index_settings
from .modes import HuntingRule, load_hunting_rule
from .vehicle import Vehicle, load_vehicle

DEFAULT = "identified"
ENVIRONMENT = "ROBUSTHUNT_MODEL"
_current = DEFAULT


class ModelError(RobusthuntError):
    """An unknown model name."""


@dataclasses.dataclass(frozen=True)
class Model:
    """A complete model: vehicle (SI), hunting rule and index settings."""

    vehicle: Vehicle
    rule: HuntingRule
    settings: IndexSettings


def names() -> tuple[str, ...]:
    """The names of the models."""
    return tuple(paths.MODELS)


def current() -> str:
    """The name of the model in use."""
    return _current


def select_model(name: str) -> None:
    """Use the model ``name`` for every default from now on (clears the cached defaults)."""
    global _current
    try:
        files = paths.model_files(name)
    except ValueError as exc:
        raise ModelError(str(exc)) from None
    paths.VEHICLE, paths.HUNTING_RULE, paths.INDEX_SETTINGS = files
    stability.clear_defaults()
    _current = name


@contextlib.contextmanager
def using(name: str) -> Iterator[None]:
    """Use the model ``name`` inside a ``with`` block, then the one in use before."""
    before = _current
    select_model(name)
    try:
        yield
    finally:
        select_model(before)


def other(name: str | None = None) -> str:
    """The model to set beside ``name`` (default: the one in use) in side-by-side reports."""
    name = name if name is not None else _current
    return "handbook" if name != "handbook" else DEFAULT


def handbook_record() -> dict:
    """The recorded paper-size search of the handbook model (``data/handbook/search_record.toml``)."""
    path = paths.HANDBOOK / "search_record.toml"
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise ModelError(f"{path}: cannot read the handbook search record: {exc}") from None


def load_model(name: str | None = None) -> Model:
    """The model ``name`` (default: the one in use), loaded and validated."""
    if name is not None and name not in paths.MODELS:
        raise ModelError(f"model: unknown model {name!r}; known: {', '.join(paths.MODELS)}")
    v, r, s = paths.model_files(name if name is not None else _current)
    return Model(load_vehicle(v), load_hunting_rule(r), load_index_settings(s))


if os.environ.get(ENVIRONMENT):
    select_model(os.environ[ENVIRONMENT])
