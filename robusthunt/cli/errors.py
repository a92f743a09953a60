"""The command line's own error and its argparse parser with one-line errors."""
from __future__ import annotations

import argparse

from ..errors import RobusthuntError


class UsageError(RobusthuntError):
    """A bad command line; printed as one line, exit code 2."""


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage dump) raised as :class:`UsageError`."""

    def error(self, message):
        """Raise :class:`UsageError` with argparse's message (instead of printing usage and exiting).

        Parameters
        ----------
        message : str
            argparse's message.
        """
        raise UsageError(message)
