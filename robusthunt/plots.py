"""Alias of :mod:`robusthunt.paper.plots` (the figures and their style live there)."""
from .paper.plots import *  # noqa: F401,F403
from .paper.plots import __all__  # noqa: F401
