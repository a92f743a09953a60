"""No number in the notebooks' prose that code did not generate.

The markdown cells of the jupytext sources ``notebooks/*.py`` are scanned for digits.  A
number is allowed only where it names something rather than states a result: section,
figure, table, equation and notebook numbers, the typical sets s1-s6, Type 1 / Type 2,
numbers inside code spans (file names, parameters), and headings.  Every count or value the
prose states comes from a code cell that displays Markdown built from the computed values
(:mod:`robusthunt.paper.display`), so it cannot go stale.  The paper's own published
constants may be cited as the paper's (:data:`PAPER_CITED`), each with the phrase that marks it.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.py"))

#: references: what a number names (a section, figure, table, equation, notebook, set, type)
REFERENCE = re.compile(
    r"(?:Sections?|Secs?\.|§|Figs?\.|Tables?|Eqs?\.|Appendix(?: Table)?|notebooks?|Type|Types|Conditions?)"
    r"\s*\(?\d+(?:\.\d+)*\)?(?:\s*(?:[–,-]|and|or)\s*\d+(?:\.\d+)*)*"
    r"|\bs\d(?:\s*[–,-]\s*s\d)*\b"
    r"|\b(?:First|Second|Third)\b")
#: the paper's published constants, cited as the paper's: the text as written (lines joined) -> why allowed
PAPER_CITED = {
    "the paper's counts are 39, 49 and 137": "Section 3.2's counts, quoted as the paper's",
    "K = the paper's counts (39, 49, 137 of 50,000)": "Section 3.2's counts and sample size, quoted as the paper's",
    "($\\zeta_{norm} = -0.15$, std($\\zeta_{par}$) = 0.045, std($\\zeta_\\lambda$) = 0.15)":
        "Table 1's maxima, quoted as the reference point",
    "(lower corner $-0.25$, 0, 0)": "Table 1's minimum of zeta_norm (and the standard deviations' natural 0), quoted",
}
CODE_SPAN = re.compile(r"`[^`]*`")
#: a math span that is a symbol or a formula (S_1, 8N), not a value: no decimal point, no comma
MATH_SYMBOL = re.compile(r"\$[^$.,]*\$")
#: a numbered list's marker at the start of a line
LIST_MARKER = re.compile(r"^\s*\d+\.\s", flags=re.M)
NUMBER = re.compile(r"[-+−]?\d[\d,.·×]*")


def markdown_cells(path: Path) -> list[str]:
    """The markdown cells of a jupytext percent notebook, without the ``# `` comment markers.

    Parameters
    ----------
    path : Path
        The ``.py`` source.

    Returns
    -------
    list[str]
        One string per markdown cell.
    """
    cells = re.split(r"^# %%", path.read_text(encoding="utf-8"), flags=re.M)
    return ["\n".join(line[2:] if line.startswith("# ") else line.lstrip("#") for line in c.split("\n")[1:])
            for c in cells if c.startswith(" [markdown]")]


def stray_numbers(text: str) -> list[str]:
    """The numbers of a markdown cell that no allow-list explains (each with its context).

    Headings are skipped (a notebook's and a section's number); the rest of the cell is
    read as one paragraph, so a reference broken over two lines is still one reference.

    Parameters
    ----------
    text : str
        The cell (comment markers removed).

    Returns
    -------
    list[str]
        One entry per stray number, with the words around it.
    """
    body = "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("#"))
    body = LIST_MARKER.sub(" ", body)
    body = re.sub(r"\s+", " ", body)
    for cited in PAPER_CITED:
        body = body.replace(cited, " ")
    body = MATH_SYMBOL.sub(" ", CODE_SPAN.sub(" ", body))
    body = REFERENCE.sub(" ", body)
    return [f"{m.group(0)!r} in: ...{body[max(0, m.start() - 50):m.end() + 30]}..." for m in NUMBER.finditer(body)]


def test_the_scanner_finds_a_stated_count_and_skips_references():
    assert stray_numbers("The search found 691 designs.") != []
    assert stray_numbers("The fit took 2.5 minutes") != []
    assert stray_numbers("bounds ($\\zeta = -0.15$)") != []
    assert stray_numbers("See Section 3.2, Figs. 7–9 and Table 1 (Eq. (3)); s1–s6 of notebook 00.") == []
    assert stray_numbers("the designs of each (Figs.\n7–9, 10)") == []
    assert stray_numbers("## 3.1 Design results — Figs. 3, 4, 5") == []
    assert stray_numbers("the file `fig07_first_condition.pdf`, $S_1$ and $8N$") == []
    assert stray_numbers("1. first\n2. second") == []


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_markdown_states_no_number_that_code_does_not_generate(path):
    stray = [s for cell in markdown_cells(path) for s in stray_numbers(cell)]
    assert stray == [], f"{path.name}: numbers in markdown (generate them in a code cell):\n" + "\n".join(stray)


def published_constants() -> set[float]:
    """The paper's published constants that prose may cite: the counts of Sections 3.3-3.5, the
    number of designs drawn and the Table 1 bounds (read from the package's data files here,
    not through the code under test), with 0 (the natural lower end of a standard deviation)."""
    import csv
    import tomllib

    data = ROOT / "robusthunt" / "data" / "paper"

    def rows(name):
        return list(csv.DictReader(line for line in (data / name).read_text().splitlines() if not line.startswith("#")))
    values = {float(r["count"]) for r in rows("counts.csv")}
    values |= {float(r[k]) for r in rows("thresholds.csv") for k in ("min", "max") if r[k]}
    values.add(float(tomllib.loads((data / "search.toml").read_text())["n_sets"]))
    return values | {0.0}


def test_every_cited_constant_is_the_papers():
    """An allow-listed citation cannot carry a number the paper does not print."""
    allowed = published_constants()
    for cited in PAPER_CITED:
        numbers = [float(n.replace(",", "")) for n in re.findall(r"-?\d[\d,]*(?:\.\d+)?", cited)]
        assert numbers and all(n in allowed for n in numbers), (cited, numbers)
        prose = [" ".join(cell.split()) for p in NOTEBOOKS for cell in markdown_cells(p)]
        assert any(" ".join(cited.split()) in cell for cell in prose), f"allow-list entry cited nowhere: {cited}"
