"""What a reader sees in the rendered notebooks: no raw LaTeX, no cut cell, no raw float dump.

Runs on whatever executed notebooks are committed (``docs/notebooks/NN_*.ipynb``: the docs
site shows their outputs as they are, and the ``.html`` copies are converted from them).  Every
displayed output (``text/plain``, ``text/html``, ``text/markdown`` of display data and
results; streams are printed logs and are left alone) must be free of

* raw math ``$...$`` or a LaTeX command (``\\zeta``, ``\\,``; tables and summaries render math as Unicode or HTML,
  :func:`robusthunt.paper.display.tex_text`);
* a cell or table cut short: pandas' ``...`` / ``…`` truncation or its ``[n rows x m columns]`` note;
* numbers printed with six or more decimals (pandas' raw float dump: numbers are formatted by what
  they are, :class:`robusthunt.paper.display.Table`).
"""
from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
RENDERED = sorted((ROOT / "docs" / "notebooks").glob("[0-9][0-9]_*.ipynb"))
KINDS = ("text/plain", "text/html", "text/markdown")

RAW_MATH = re.compile(r"(?<!\\)\$[^$\n]{1,200}?(?<!\\)\$|\\(?:[A-Za-z]{2,}|[,;%])")
TRUNCATED = re.compile(r"\.\.\.|…|\[\d+ rows x \d+ columns\]")
RAW_FLOAT = re.compile(r"(?<![\w.])-?\d+\.\d{6,}(?![\w.])")
HTML_TAG = re.compile(r"<[^>]+>")


def outputs(path: Path) -> list[tuple[int, str, str]]:
    """Every displayed output of an executed notebook: (cell number, MIME type, text).

    Parameters
    ----------
    path : Path
        The ``.ipynb``.

    Returns
    -------
    list[tuple[int, str, str]]
        One entry per output and MIME type of :data:`KINDS`.
    """
    nb = json.loads(path.read_text(encoding="utf-8"))
    found = []
    for i, cell in enumerate(nb["cells"]):
        for out in cell.get("outputs", []):
            for kind in KINDS:
                text = out.get("data", {}).get(kind)
                if text is not None:
                    found.append((i, kind, "".join(text) if isinstance(text, list) else str(text)))
    return found


def offences(kind: str, text: str) -> list[str]:
    """What a reader should not see in one output (each with a little context).

    Parameters
    ----------
    kind : str
        The MIME type.
    text : str
        The output.

    Returns
    -------
    list[str]
        One entry per offence.
    """
    shown = HTML_TAG.sub(" ", text) if kind == "text/html" else text
    found = []
    for what, pattern in (("raw math", RAW_MATH), ("cut", TRUNCATED), ("raw float", RAW_FLOAT)):
        found += [f"{what}: ...{shown[max(0, m.start() - 40):m.end() + 20]!r}..." for m in pattern.finditer(shown)]
    return found


def test_the_checks_find_each_offence():
    assert offences("text/plain", r"zeta $\zeta_{low}$ $-$0.288") != []
    assert offences("text/html", r"<td>below 2\,Hz</td>") != []
    assert offences("text/html", "<td>Most passing designs have k in Min; t...</td>") != []
    assert offences("text/plain", "a\n..  ...\n[20 rows x 9 columns]") != []
    assert offences("text/plain", "implied_n 2821.997106") != []
    assert offences("text/html", "<td>ζ<sub>low</sub> −0.288</td><td>2,822</td><td>0.0197</td>") == []
    assert offences("text/plain", "<IPython.core.display.Image object>") == []


def test_there_are_rendered_notebooks():
    assert len(RENDERED) == 6, RENDERED


@pytest.mark.parametrize("path", RENDERED, ids=lambda p: p.stem)
def test_rendered_outputs_show_no_raw_math_no_cut_and_no_raw_floats(path):
    bad = [f"cell {i} {kind}: {o}" for i, kind, text in outputs(path) for o in offences(kind, text)]
    assert bad == [], f"{path.name}:\n" + "\n".join(bad[:40])
