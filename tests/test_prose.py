"""No number typed by hand in the manuscript's prose (robusthunt.paper.prose).

Scanned: paper/main.tex and paper/forensics_section.tex, the whole prose (captions included);
left out: displayed equations and tabulars (their cells are generated or structural), the
arguments of references, citations, labels, inputs and \\texttt names, and every macro
(its number is written by code into generated/numbers.tex).  What may stay is explained
by the allow-list robusthunt.paper.prose.ALLOWED (cross-references by number, subscripts,
powers, 2-D) and by MANUSCRIPT_ALLOWED below, each entry with its reason.
"""
import re

import pytest

from robusthunt import paths
from robusthunt.paper import prose

#: numbers of the manuscript's prose that are neither computed nor counts, with the reason
MANUSCRIPT_ALLOWED = (
    prose.Allowed(r"Sections~?\s*3\.3--3\.5", "the paper's section numbers (a cross-reference)"),
    prose.Allowed(r"``[^`']*''", "a quotation of the paper's own words, numbers included"),
    prose.Allowed(r"\\ifnum\\[A-Za-z]+>0", "a TeX test whether a generated count is above zero (a clause shown "
                  "only then)"),
)
SOURCES = ("main.tex", "forensics_section.tex")


def scan(text: str) -> list[str]:
    return [t.number for t in prose.typed_numbers(text, MANUSCRIPT_ALLOWED)]


def doc(body: str) -> str:
    return "\\begin{document}\n" + body + "\n\\end{document}"


def test_a_typed_count_is_found_and_a_macro_is_not():
    assert scan(doc(r"Of the 24 values, \nValues{} are listed.")) == ["24"]
    assert scan(doc(r"Of the \nValues{} values, \nValuesReproduced{} agree.")) == []
    assert scan(doc(r"moving it by 10\,\% changes \physMaxChanged\,\%")) == ["10"]


def test_what_is_not_prose_is_left_out():
    text = doc("\n".join([
        r"See Table~\ref{tab:sets}, Section~5 and Figs.~7--9 of the paper, Eq.~(3), notebook~00.",
        r"$s_1$--$s_6$, $I_{cx}$, kg\,m$^2$, \physRollInertia${}\times10^5$, $f = \omega/2\pi$, $n-1$.",
        r"\begin{equation} A = 2 B + 3 \end{equation}",
        r"\begin{tabular}{lr} a & 12 \\ \end{tabular}",
        r"\texttt{robusthunt/data/models/physical/vehicle.toml} \citep[p.~12]{paper} 3-D histograms",
        r"\includegraphics[width=0.6\textwidth]{fig01_model} % a comment with 42",
    ]))
    assert scan(text) == []


def test_markdown_code_is_left_out():
    md = "Run `make paper QUICK=1` (about 2 min):\n```sh\nmake -j 4\n```\n"
    assert [t.number for t in prose.typed_numbers(md, markdown=True)] == ["2"]


def test_the_line_is_reported():
    found = prose.typed_numbers(doc("first line\nsecond, with 7 items"))
    assert [(t.line, t.number) for t in found] == [(3, "7")]
    assert "7 items" in prose.report(found, "x.tex")


@pytest.mark.parametrize("name", SOURCES)
def test_manuscript_prose_has_no_typed_number(name):
    text = (paths.PAPER / name).read_text(encoding="utf-8")
    if r"\begin{document}" not in text:       # an \input fragment: all of it is body
        text = doc(text)
    found = prose.typed_numbers(text, MANUSCRIPT_ALLOWED)
    assert not found, "numbers typed by hand (make them macros, or allow them with a reason):\n" + prose.report(
        found, name)


FILE = r"(?<![\w/])(?:robusthunt/)?(?:data|notebooks|docs)/[\w/.\-]*[\w/]"


def named_files(text: str) -> set[str]:
    """The repository files a LaTeX text names (``robusthunt/data/...``, ``data/...``), as paths."""
    plain = re.sub(r"\\allowbreak\s*", "", text).replace(r"\_", "_")
    return {m.rstrip(".") for m in re.findall(FILE, plain)}


def test_named_files_are_found():
    text = (r"(\texttt{robusthunt/\allowbreak data/\allowbreak models/\allowbreak physical/\allowbreak "
            r"hunting\_rule.toml}) and \texttt{data/\allowbreak physical/\allowbreak hunting\_rule.toml}.")
    found = named_files(text)
    assert found == {"robusthunt/data/models/physical/hunting_rule.toml", "data/physical/hunting_rule.toml"}
    assert [(paths.ROOT / f).exists() for f in sorted(found)] == [False, True]   # the old path is stale


def test_every_file_the_manuscript_names_exists():
    """main.tex, the forensics section and what the notebooks generated (macros, tables) name
    only files that exist (a stale path such as data/hunting_rule.toml fails)."""
    texts = {name: (paths.PAPER / name).read_text(encoding="utf-8") for name in SOURCES}
    generated = [paths.GENERATED / "numbers.tex", *sorted(paths.TABLES.glob("*.tex"))]
    texts.update({p.name: p.read_text(encoding="utf-8") for p in generated if p.exists()})
    missing = {(name, f) for name, text in texts.items() for f in named_files(text) if not (paths.ROOT / f).exists()}
    assert not missing, sorted(missing)
