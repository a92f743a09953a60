"""``python -m robusthunt.cli.rerun``: check one notebook's parameters and say what its run will do.

``make run-notebook NB=... OUT=... NB_ARGS='-p name value ...'`` runs this before papermill:

1. the notebook's defaults (its ``parameters`` cell in ``notebooks/NB.py``, run here) with
   the ``-p`` / ``-r`` values of ``NB_ARGS`` injected as papermill injects them, checked by
   :func:`robusthunt.paper.params.check_parameters`; a bad value is one line, exit 2, before
   any kernel starts (and no traceback);
2. for a notebook with a design search (02, 03): the plan
   (:func:`robusthunt.paper.params.search_plan`), printed before any eigenvalue is solved:
   read the stored search, re-filter it at narrower thresholds, or run a new one, with the
   time it should take (``data/measurements.toml``).  A new paper-size search needs
   ``-p allow_new_search True`` (:func:`robusthunt.paper.params.search_guard`); when it is
   allowed, or the search is small, it runs here, in the terminal, with its progress bar
   (resumable), into the search cache, where the notebook then finds it;
3. the output folder ``OUT`` is created and, when it is new or empty, gets a ``.gitignore``
   of ``*`` (:data:`MARKER`), so a run's outputs never show in ``git status``.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .. import paths
from ..paper import cache
from ..paper import params as parameters
from .errors import UsageError, side_main

#: the first line of the ``.gitignore`` written into a new output folder
MARKER = "# written by make run-notebook (robusthunt.cli.rerun): a run's outputs, not part of the repository"


def parameters_cell(source: str | Path) -> str:
    """The code of the ``parameters`` cell of a jupytext percent notebook.

    Parameters
    ----------
    source : str or Path
        ``notebooks/NN_*.py``.

    Returns
    -------
    str
        The cell's lines, from its ``# %% tags=["parameters"]`` line to the next ``# %%``.
    """
    lines = Path(source).read_text(encoding="utf-8").splitlines()
    start = next((i for i, line in enumerate(lines) if line.startswith("# %%") and '"parameters"' in line), None)
    if start is None:
        raise UsageError(f"{source}: no parameters cell (# %% tags=[\"parameters\"])")
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("# %%")), len(lines))
    return "\n".join(lines[start + 1:end])


def papermill_value(text: str):
    """A ``-p`` value as papermill reads it (``True``/``False``/``None``, int, float, else the string).

    Parameters
    ----------
    text : str
        The value on the command line.

    Returns
    -------
    object
        The value papermill injects.
    """
    from papermill.cli import _resolve_type
    return _resolve_type(text)


def namespace(notebook: str, injected: dict) -> dict:
    """The notebook's parameters as its kernel holds them: the defaults, then the injected values.

    Parameters
    ----------
    notebook : str
        The notebook's name (``03_matching_rules``).
    injected : dict
        Name -> value, as papermill injects them.

    Returns
    -------
    dict
        The namespace :func:`robusthunt.paper.params.check_parameters` checks.
    """
    ns: dict = {}
    exec(compile(parameters_cell(paths.ROOT / "notebooks" / f"{notebook}.py"), f"{notebook}.py", "exec"), ns)
    ns.pop("__builtins__", None)
    return {**ns, **injected}


def mark_output(out: Path) -> bool:
    """Create ``out``; give it a ``.gitignore`` of ``*`` when it is new, empty or already marked.

    Parameters
    ----------
    out : Path
        The output folder.

    Returns
    -------
    bool
        Whether the folder is marked (False: it held other files, which are left as they are).
    """
    out = out.resolve()
    if out == paths.ROOT or out in paths.ROOT.parents:
        raise UsageError(f"OUT={out}: the repository itself; name a folder of its own (e.g. OUT=myrun)")
    out.mkdir(parents=True, exist_ok=True)
    ignore = out / ".gitignore"
    if ignore.is_file() and ignore.read_text(encoding="utf-8").startswith(MARKER):
        return True
    if any(out.iterdir()):
        return False
    ignore.write_text(f"{MARKER}\n*\n", encoding="utf-8")
    return True


def _arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("notebook", choices=sorted(parameters.PARAMETERS), metavar="NB",
                        help="the notebook's name, e.g. 03_matching_rules")
    parser.add_argument("--out", type=Path, default=None, help="the output folder (created and git-ignored)")
    parser.add_argument("-p", "--parameters", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="a parameter, as papermill's -p")
    parser.add_argument("-r", "--parameters_raw", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="a parameter kept as a string, as papermill's -r")


def _body(args: argparse.Namespace) -> int:
    injected = {name: papermill_value(value) for name, value in args.parameters}
    injected.update({name: value for name, value in args.parameters_raw})
    params = parameters.check_parameters(namespace(args.notebook, injected), args.notebook, before=())
    if "n_sets" in parameters.PARAMETERS[args.notebook]:
        plan = parameters.search_plan(params)
        print(plan.message(), flush=True)
        if plan.action == cache.NEW:
            setup = parameters.model_setup(params)
            cache.cached_search(parameters.effective_n_sets(params), params["seed"],
                                parameters.search_thresholds(params, setup.thresholds), params["results_dir"],
                                params["method"], params["workers"], progress=True, setup=setup, announce=False)
    if args.out is not None and not mark_output(args.out):
        print(f"{args.out}: holds other files; no .gitignore written there", file=sys.stderr)
    return 0


main = side_main("robusthunt.cli.rerun", __doc__, _arguments, _body, "0; 2 for a bad parameter")

if __name__ == "__main__":
    sys.exit(main())
