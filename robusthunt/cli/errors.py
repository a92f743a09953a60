"""The command line's own error, its argparse parser with one-line errors, and the frame of the side commands."""
from __future__ import annotations

import argparse
import sys
from collections.abc import Callable

from ..errors import RobusthuntError, run_command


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


def side_main(module: str, doc: str | None, arguments: Callable[[argparse.ArgumentParser], None],
              body: Callable[[argparse.Namespace], int], exits: str) -> Callable[[list[str] | None], int]:
    """The ``main`` of one side command (``python -m robusthunt.cli.NAME``), on the one error path.

    Its parser takes the first paragraph of ``doc`` as its description and reports a bad argument
    in one line like every other error; ``body`` runs under :func:`robusthunt.errors.run_command`
    (one line for the package's errors and for OS-level failures, the resume command, exit 130
    when interrupted).

    Parameters
    ----------
    module : str
        The module run with ``python -m`` (e.g. ``robusthunt.cli.shipped``); the function is
        given this ``__module__``.
    doc : str | None
        The docstring whose first paragraph describes the command (also the function's summary).
    arguments : callable
        Adds the command's arguments to the parser.
    body : callable
        The command's work on the parsed arguments; returns the exit code.
    exits : str
        The exit codes, for the function's docstring (e.g. ``"0; 1 if a file is missing"``).

    Returns
    -------
    callable
        ``main(argv=None) -> int``, the exit status; ``argv`` ``None`` reads ``sys.argv[1:]``.
    """
    prog = f"python -m {module}"
    summary = " ".join((doc or module).split("\n\n")[0].split())

    def main(argv: list[str] | None = None) -> int:
        parser = Parser(prog=prog, description=summary)
        arguments(parser)
        argv = list(sys.argv[1:] if argv is None else argv)
        return run_command(prog, lambda: body(parser.parse_args(argv)), argv)

    main.__module__, main.__qualname__ = module, "main"
    main.__doc__ = (f"{summary}\n\n    Parameters\n    ----------\n    argv : list[str] | None, default None\n"
                    "        Command-line arguments; ``None`` for ``sys.argv[1:]``.\n\n    Returns\n    -------\n"
                    f"    int\n        Exit status: {exits}; 2 with a one-line error; 130 when interrupted.\n    ")
    return main
