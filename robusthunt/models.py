"""The named models, importable as ``robusthunt.models`` (the code: :mod:`robusthunt.analysis.models`).

``import robusthunt.models`` (or ``robusthunt.models.load``) is the name the docstrings and the
README use; the module itself lives in the analysis layer, beside the indices it sets up.
"""
from .analysis.models import (  # noqa: F401  (this module's interface)
    DEFAULT,
    ENVIRONMENT,
    ModelError,
    Setup,
    handbook_record,
    load,
    names,
    other,
    resolve,
)

__all__ = ["DEFAULT", "ENVIRONMENT", "ModelError", "Setup", "handbook_record", "load", "names", "other", "resolve"]
