"""A notebook's account of itself: the parameters it took from ``data/`` and the macros it wrote."""

from __future__ import annotations

import html as htmllib
import os
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

from .. import paths

if TYPE_CHECKING:
    from IPython.display import Markdown


def macros_line(numbers: Mapping[str, str], generated: str | Path, section: str):
    """One line (Markdown) saying how many macros were written to which file (path relative
    to the repository root when inside it, else to the current directory).

    Parameters
    ----------
    numbers : Mapping[str, str]
        The macros written.
    generated : str | Path
        The ``generated`` folder.
    section : str
        The fragment's name (e.g. ``"03"``).

    Returns
    -------
    IPython.display.Markdown
        The line.
    """
    from IPython.display import Markdown

    path = Path(generated).resolve() / f"numbers-{section}.json"
    try:
        rel = path.relative_to(paths.ROOT)
    except ValueError:
        rel = Path(os.path.relpath(path))
        if rel.parts and rel.parts[0] == "..":      # outside the repository and the current directory
            rel = path.relative_to(path.parent.parent.parent)
    return Markdown(f"{len(numbers)} macros written to `{rel.as_posix()}` (collected in "
                    f"`{(rel.parent / 'numbers.tex').as_posix()}`).")


def parameters_markdown(params: Mapping[str, object], namespace: Mapping[str, object]) -> Markdown:
    """What the parameter cells above do not show, said once: the parameters left None there whose
    value came from ``data/`` (e.g. the seed of ``robusthunt/data/paper/search.toml``), and the
    values the checks converted.  The two cells above (the defaults and papermill's injected
    values) show the rest; no parameter is listed a second time.

    Parameters
    ----------
    params : Mapping[str, object]
        The checked parameters (:func:`robusthunt.paper.params.check_parameters`).
    namespace : Mapping[str, object]
        The notebook's ``globals()``: the raw values of the cells.

    Returns
    -------
    IPython.display.Markdown
        One sentence.
    """
    from IPython.display import Markdown

    filled = [f"`{k}` = {htmllib.escape(str(v), quote=False)}" for k, v in params.items()
              if v is not None and namespace.get(k) is None]
    if not filled:
        return Markdown("Parameters: as in the cells above (this notebook's defaults, then papermill's injected "
                        "values); a parameter left None takes the value of `data/`.")
    return Markdown("Parameters: as in the cells above; those left None there take the value of `data/`: "
                    + ", ".join(filled) + ".")


__all__ = ["macros_line", "parameters_markdown"]
