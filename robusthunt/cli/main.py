"""The parser of ``python -m robusthunt …`` and how errors are reported.

Bad command lines (:class:`UsageError`), the package's own errors
(:class:`robusthunt.errors.RobusthuntError`: bad data files, bad arguments, a refused
resume) and OS-level failures (no space, read-only folder, permission, missing file) print
one line, ``robusthunt: error: …`` (for a failed write: the path, what was kept and the
command that resumes), and exit with code 2 (:func:`robusthunt.errors.run_command`, the
one path of every command line).  Any other exception is a bug and shows its traceback;
``--debug`` shows the traceback of every error.
"""
from __future__ import annotations

import os
import sys

from ..analysis import models
from ..errors import run_command
from . import evaluate, identification, search
from .errors import Parser, UsageError


def build_parser() -> Parser:
    """The parser of every command: evaluate, doe, stats.

    Returns
    -------
    Parser
        The parser.
    """
    parser = Parser(prog="python -m robusthunt", description="Robust hunting stability of high-speed trains.")
    parser.add_argument("--debug", action="store_true", help="show the traceback of an error")
    parser.add_argument("--model", choices=models.names(), default=None,
                        help=f"the model: one of {', '.join(models.names())} (default {models.DEFAULT}; "
                             "robusthunt.analysis.models describes each); "
                             f"also set by ${models.ENVIRONMENT}")
    sub = parser.add_subparsers(dest="command", parser_class=Parser)
    evaluate.add_commands(sub)
    search.add_commands(sub)
    identification.add_commands(sub)
    return parser


def model_name(option: str | None) -> str:
    """The model of a command: ``--model``, else ``$ROBUSTHUNT_MODEL``, else the default.

    The one place the environment variable is read; an unknown name in it is refused with
    :class:`robusthunt.models.ModelError` naming the variable.

    Parameters
    ----------
    option : str | None
        The ``--model`` option, or ``None``.

    Returns
    -------
    str
        The model's name.
    """
    if option is not None:
        return option
    name = os.environ.get(models.ENVIRONMENT) or models.DEFAULT
    if name not in models.names():
        raise models.ModelError(f"${models.ENVIRONMENT}: unknown model {name!r}; known: {', '.join(models.names())}")
    return name


def resume_command(argv: list[str]) -> str:
    """The command line that resumes ``argv`` after a failure (``doe``: with ``--resume``).

    Parameters
    ----------
    argv : list[str]
        The failed command's arguments.

    Returns
    -------
    str
        The command line to run again.
    """
    words = ["python -m robusthunt", *argv]
    if "doe" in argv and "--resume" not in argv:
        words.append("--resume")
    return " ".join(words)


def main(argv: list[str] | None = None) -> int:
    """Run one command → exit code (0 success, 2 error, 130 interrupted).

    Parameters
    ----------
    argv : list[str] | None, default None
        Command-line arguments; ``None`` for ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status.
    """
    argv = list(sys.argv[1:] if argv is None else argv)

    def body() -> int:
        args = build_parser().parse_args(argv)
        if not getattr(args, "func", None):
            raise UsageError("choose a command: evaluate, doe, stats, identify (see --help)")
        args.setup = models.load(model_name(args.model))
        return args.func(args)

    return run_command("robusthunt", body, argv, resume=resume_command(argv))
