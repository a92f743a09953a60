"""The README's generated blocks: text between ``<!-- NAME:start -->`` and ``<!-- NAME:end -->``.

* ``timings`` — the newest measured wall times (:func:`robusthunt.artefacts.measurements.markdown_table`);
* ``scorecard`` — the scorecard of the paper-size run (``paper/generated/scorecard.md``,
  written by notebook 04 through :func:`robusthunt.paper.scorecard.write`), its references
  to our tables and figures resolved to their numbers in the built manuscript
  (``paper/main.aux``, :func:`resolve`; the references are written as tokens by
  :func:`robusthunt.paper.scorecard.write`).

``python -m robusthunt.cli.readme`` rewrites both (``make paper`` runs it after the notebooks).
"""
from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path

from .. import paths
from ..errors import RobusthuntError
from ..store import write_text_atomic
from . import measurements

README = paths.ROOT / "README.md"
SCORECARD_MD = paths.GENERATED / "scorecard.md"


#: the word before a reference, by the label's prefix (main.tex's labels: tab:, fig:, sec:, app:)
REF_WORDS = {"tab": ("Table", "Table~"), "fig": ("Fig.", "Fig.~"), "sec": ("§", r"\S"), "app": ("§", r"\S")}


def aux_numbers(aux: str | Path | None = None) -> dict[str, str]:
    """What each label prints, from a LaTeX ``.aux`` file: label → number (``"3"``, ``"B.4"``).

    Parameters
    ----------
    aux : str | Path, optional
        The ``.aux`` of the manuscript's build (default ``paper/main.aux``).

    Returns
    -------
    dict of str to str
        Empty when the file is not there (no build yet).
    """
    path = Path(aux) if aux is not None else paths.PAPER / "main.aux"
    if not path.exists():
        return {}
    return dict(re.findall(r"^\\newlabel\{([^}]+)\}\{\{([^}]*)\}", path.read_text(encoding="utf-8", errors="replace"),
                           re.M))


def ref_text(label: str, numbers: Mapping[str, str]) -> str:
    """A reference as plain text, e.g. ``Table 3``, from the numbers of a build (:func:`aux_numbers`).

    Parameters
    ----------
    label : str
        A label of main.tex.
    numbers : Mapping[str, str]
        Label → its number.

    Returns
    -------
    str
        ``"<word> <number>"``; ``"<word> [label]"`` where the build does not know it.
    """
    word = REF_WORDS[label.split(":", 1)[0]][0]
    number = numbers.get(label)
    return f"{word}{'' if word == '§' else ' '}{number}" if number else f"{word} [{label}]"


#: a reference in the Markdown that is resolved later (:func:`resolve`): ``[[ref:tab:sets]]``
_REF_TOKEN = re.compile(r"\[\[ref:([^\]]+)\]\]")


def resolve(md: str, numbers: Mapping[str, str] | None = None) -> str:
    """The Markdown with its reference tokens replaced by text (:func:`ref_text`).

    Parameters
    ----------
    md : str
        Markdown of :func:`robusthunt.paper.scorecard.markdown` (``tokens=True``), e.g.
        ``generated/scorecard.md``.
    numbers : Mapping[str, str], optional
        Label → number (default :func:`aux_numbers` of ``paper/main.aux``).

    Returns
    -------
    str
        The Markdown.
    """
    numbers = aux_numbers() if numbers is None else numbers
    return _REF_TOKEN.sub(lambda m: ref_text(m.group(1), numbers), md)


class ReadmeError(RobusthuntError):
    """A README without the markers of a block."""


def _pattern(name: str) -> re.Pattern:
    return re.compile(rf"(<!-- {name}:start -->\n)(.*?)(<!-- {name}:end -->)", re.S)


def block(text: str, name: str) -> str:
    """The generated block ``name`` of a README text (stripped).

    Parameters
    ----------
    text : str
        The README's text.
    name : str
        The block's marker name (``"timings"``, ``"scorecard"``).

    Returns
    -------
    str
        The block's content; :class:`ReadmeError` if its markers are missing.
    """
    m = _pattern(name).search(text)
    if m is None:
        raise ReadmeError(f"README: the markers <!-- {name}:start --> / <!-- {name}:end --> are missing")
    return m.group(2).strip()


def splice(text: str, name: str, content: str) -> str:
    """``text`` with the block ``name`` replaced by ``content``.

    Parameters
    ----------
    text : str
        The README's text.
    name : str
        The block's marker name.
    content : str
        The new content.

    Returns
    -------
    str
        The new text.
    """
    block(text, name)
    return _pattern(name).sub(lambda m: m.group(1) + content.strip() + "\n" + m.group(3), text)


def update(path: str | Path | None = None, scorecard_md: str | Path | None = None,
           aux: str | Path | None = None) -> Path:
    """Rewrite the generated blocks of the README (the scorecard only if its Markdown exists).

    Parameters
    ----------
    path : str | Path | None, default None
        The README; ``None`` for the repository's.
    scorecard_md : str | Path | None, default None
        The scorecard's Markdown; ``None`` for the default file.
    aux : str | Path | None, default None
        The ``.aux`` of the built manuscript that numbers the scorecard's references;
        ``None`` for ``paper/main.aux``.

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path) if path is not None else README
    text = splice(path.read_text(encoding="utf-8"), "timings", measurements.markdown_table())
    md = Path(scorecard_md) if scorecard_md is not None else SCORECARD_MD
    if md.exists():
        text = splice(text, "scorecard", resolve(md.read_text(encoding="utf-8"), aux_numbers(aux)))
    return write_text_atomic(path, text)
