"""The package's own error classes share one base, :class:`RobusthuntError`, and every
command line reports errors through one path, :func:`run_command`.

The command lines (:mod:`robusthunt.cli`: ``robusthunt …`` and ``python -m robusthunt.cli.shipped``,
``.computed``, ``.rendered``, ``.outputs``, ``.readme``) turn exactly these, and OS-level
failures (no space, read-only folder, no permission, missing file), into a one-line
message and exit code 2; any other exception is a bug and shows its traceback.  Every
subclass is also a :class:`ValueError`, as it was before this base existed.
"""
from __future__ import annotations

import errno as _errno
import os
import sys
from collections.abc import Callable
from pathlib import Path


class RobusthuntError(ValueError):
    """Base of every error the package raises on purpose (bad data, bad arguments)."""


class DoeError(RobusthuntError):
    """A bad argument or state of a design search (the message says what and where)."""


def describe_os_error(exc: OSError) -> str:
    """``strerror [ERRNO-NAME]`` of an OS-level error, e.g. ``No space left on device [ENOSPC]``.

    Parameters
    ----------
    exc : OSError
        The error.

    Returns
    -------
    str
        ``strerror [ERRNO-NAME]``, or the error's text where it has no errno.
    """
    name = _errno.errorcode.get(exc.errno, "") if exc.errno is not None else ""
    reason = exc.strerror or str(exc) or type(exc).__name__
    return f"{reason} [{name}]" if name else reason


class OutputError(RobusthuntError):
    """An OS-level failure while writing a file or folder (no space, read-only, permission).

    Parameters
    ----------
    path : str or Path
        The file or folder that could not be written.
    cause : OSError
        The failure (its errno and message are in the text).
    kept : str, optional
        What is kept (default: the earlier file at ``path``, if any: writes are atomic).
    """

    def __init__(self, path, cause: OSError, kept: str | None = None):
        self.path = Path(path)
        self.cause = cause
        self.errno = cause.errno
        self.kept = kept or "every file written before, the earlier one at this path included (writes are atomic)"
        super().__init__(f"cannot write {self.path}: {describe_os_error(cause)}; kept: {self.kept}")


def _one_line(exc: BaseException, resume: str | None) -> str:
    if isinstance(exc, OutputError):
        text = str(exc)
    elif isinstance(exc, OSError):
        where = f"{exc.filename}: " if exc.filename else ""
        text = f"{where}{describe_os_error(exc)}; nothing already written was changed"
    else:
        text = str(exc)
    text = " ".join(text.split())  # one line
    if resume and isinstance(exc, OSError | OutputError):
        text += f"; once fixed, resume with: {resume}"
    return text


def run_command(prog: str, func: Callable[[], int], argv: list[str] | None = None,
                resume: str | None = None) -> int:
    """Run a command's body and report its errors, the one path of every command line.

    Parameters
    ----------
    prog : str
        The command as printed before ``error:`` (e.g. ``robusthunt``).
    func : callable
        The command's body; returns the exit code.
    argv : list of str, optional
        The arguments (``--debug`` among them re-raises, to show the traceback).
    resume : str, optional
        The command that resumes after an OS-level failure (default: ``prog`` with ``argv``).

    Returns
    -------
    int
        ``func``'s exit code; 2 for a :class:`RobusthuntError` or an :class:`OSError`
        (one line on stderr), 130 when interrupted.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    resume = resume or " ".join([_prog_command(prog), *argv])
    try:
        return func()
    except (RobusthuntError, OSError) as exc:
        if "--debug" in argv:
            raise
        print(f"{prog}: error: {_one_line(exc, resume)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{prog}: interrupted (finished files are kept); to go on, run: {resume}", file=sys.stderr)
        return 130


def _prog_command(prog: str) -> str:
    return prog if prog.startswith("python") or os.sep in prog else f"python -m {prog}"
