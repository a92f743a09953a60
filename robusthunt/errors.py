"""The package's own error classes share one base, :class:`RobusthuntError`.

The command line (:mod:`robusthunt.cli`) turns exactly these into a one-line message
and exit code 2; any other exception is a bug and shows its traceback.  Every subclass
is also a :class:`ValueError`, as it was before this base existed.
"""
from __future__ import annotations


class RobusthuntError(ValueError):
    """Base of every error the package raises on purpose (bad data, bad arguments)."""


class DoeError(RobusthuntError):
    """A bad argument or state of a design search (the message says what and where)."""
