"""The manuscript cross-reads with the paper (paper/main.tex and its LaTeX build).

* source checks (always run): no hard-coded cross-reference to our own numbering, no heading
  without text, every figure caption names the function that drew it (and that function
  exists and is what the notebook calls), every citation is in paper/references.bib;
* build checks (on a built main.aux/main.log): no caption that starts with another table or
  figure number ("Table S3: Table 3: ..."), no undefined reference or citation, no BibTeX
  error, and the paper's Tables 1-3 and Figs. 1-13 carry the paper's numbers
  (robusthunt.paper.outputs.PAPER_NUMBERS, taken from the paper's captions) while every other
  table and figure is numbered S1, S2, ... or by appendix (A.1, ...).

The build checks run here on paper/main.aux when `make paper` has built it after the last
change of main.tex, and in tests/test_notebooks.py::test_pdf_builds on the quick end-to-end
build (:func:`check_build`)."""
import importlib
import re
from pathlib import Path

import pytest

from robusthunt import paths
from robusthunt.paper import outputs

MAIN = paths.PAPER / "main.tex"
BIB = paths.PAPER / "references.bib"
HEADING = re.compile(r"\\(section|subsection|subsubsection)\*?\{")
LEVEL = {"section": 1, "subsection": 2, "subsubsection": 3}


def _strip_comments(tex: str) -> str:
    return re.sub(r"(?<!\\)%.*", "", tex)


def _body(tex: str) -> str:
    """main.tex between \\begin{document} and \\end{document}, comments removed."""
    tex = _strip_comments(tex)
    return tex[tex.index(r"\begin{document}"):tex.index(r"\end{document}")]


def _environments(tex: str, name: str) -> list[str]:
    return re.findall(rf"\\begin\{{{name}\}}(.*?)\\end\{{{name}\}}", tex, flags=re.S)


def _braced(text: str, start: int) -> str:
    """The balanced {...} group that opens at ``text[start]``."""
    depth = 0
    for i in range(start, len(text)):
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        if depth == 0:
            return text[start + 1:i]
    raise ValueError("unbalanced braces")


# ---------------------------------------------------------------------------- source checks
def empty_headings(tex: str) -> list[str]:
    """Headings with no text of their own before the next heading of the same or a higher level.

    Text is what is left after removing labels, figure and table environments, \\input lines
    (the generated tables float) and the grouping environment ``extra``; a heading directly
    followed by its own subheading is a parent, not empty.
    """
    body = _body(tex)
    heads = [(m.start(), m.group(1)) for m in HEADING.finditer(body)]
    bad = []
    for k, (pos, kind) in enumerate(heads):
        title = _braced(body, body.index("{", pos))
        start = body.index("{", pos) + len(title) + 2
        end = heads[k + 1][0] if k + 1 < len(heads) else len(body)
        text = body[start:end]
        for env in ("figure", "table"):
            text = re.sub(rf"\\begin\{{{env}\}}.*?\\end\{{{env}\}}", " ", text, flags=re.S)
        text = re.sub(r"\\(label|input|begin|end|counterwithin)\{[^}]*\}(\{[^}]*\})?", " ", text)
        text = re.sub(r"\\(bibliographystyle|bibliography|appendix)\b(\{[^}]*\})?", " ", text)
        child = k + 1 < len(heads) and LEVEL[heads[k + 1][1]] > LEVEL[kind]
        if len(re.findall(r"[A-Za-z]", text)) < 20 and not child:
            bad.append(title)
    return bad


def hardcoded_references(tex: str) -> list[str]:
    """Numbers of our own tables, figures, sections written by hand instead of \\ref.

    A number is allowed only as the paper's (``the paper's Section~5``, ``the paper's Eq.~(3)``).
    """
    body = _body(tex)
    bad = []
    for m in re.finditer(r"(Tables?|Figs?\.|Figures?|Sections?|Appendix|Eqs?\.)~\(?\d", body):
        before = body[max(0, m.start() - 30):m.start()]
        if not re.search(r"paper's\s+(Appendix\s+)?$", before):
            bad.append(body[max(0, m.start() - 30):m.end() + 10].replace("\n", " "))
    return bad


def figure_captions(tex: str) -> dict[str, str]:
    """Figure name (\\includegraphics) -> its caption text, for every figure of main.tex."""
    out = {}
    for env in _environments(_body(tex), "figure"):
        names = re.findall(r"\\includegraphics(?:\[[^\]]*\])?\{([^}]+)\}", env)
        i = env.index(r"\caption{")
        caption = _braced(env, i + len(r"\caption"))
        for n in names:
            out[n] = caption
    return out


def test_no_hardcoded_cross_references():
    assert hardcoded_references(MAIN.read_text()) == []


def test_the_checks_catch_what_they_look_for():
    tex = (r"\begin{document}\section{A}\label{a}Text text text text text text text."
           r"\subsection{B}\input{tables/x.tex}\subsection{C}As in Section~2.3 and the paper's Section~5,"
           r" words words words.\end{document}")
    assert empty_headings(tex) == ["B"]
    assert len(hardcoded_references(tex)) == 1 and "Section~2" in hardcoded_references(tex)[0]
    aux = (r"\@writefile{lot}{\contentsline {table}{\numberline {S3}{\ignorespaces Table 3: published}}{7}{table.S3}}"
           "\n" r"\@writefile{lof}{\contentsline {figure}{\numberline {4}{\ignorespaces Passing "
                r"designs}}{9}{figure.4}}")
    assert caption_clashes(aux) == ["S3: Table 3: published"]


def test_no_empty_headings():
    assert empty_headings(MAIN.read_text()) == []


def test_every_figure_caption_names_the_function_that_drew_it():
    captions = figure_captions(MAIN.read_text())
    assert set(captions) == set(outputs.FIGURES) == set(outputs.DRAWN_BY)
    for name, caption in captions.items():
        function = outputs.DRAWN_BY[name]
        m = re.search(r"\\drawnby\{([^}]+)\}", caption)
        assert m and m.group(1).replace(r"\_", "_") == function, name
        module, func = function.rsplit(".", 1)
        assert callable(getattr(importlib.import_module(module), func)), function
        notebook = next(n for n, o in outputs.REGISTRY.items() if name in o.figures)
        source = (paths.NOTEBOOKS / f"{notebook}.py").read_text()
        assert f"{module.rsplit('.', 1)[1]}.{func}(" in source, (name, notebook)


def test_every_citation_is_in_the_bibliography_and_the_paper_is_cited():
    tex = _body(MAIN.read_text())
    bib = BIB.read_text()
    keys = set(re.findall(r"@\w+\{([^,]+),", bib))
    cited = {k.strip() for group in re.findall(r"\\cite[tp]?\*?(?:\[[^\]]*\])*\{([^}]+)\}", tex)
             for k in group.split(",")}
    assert cited and cited <= keys, sorted(cited - keys)
    assert "paper" in cited
    entry = bib[bib.index("@misc{paper,"):]
    entry = entry[:entry.index("\n}")]
    assert "Suspension Parameters Matching Design for Robust Hunting Stability of High-speed Train" in entry
    assert not re.search(r"^\s*(author|journal|year)\s*=", entry, flags=re.M)   # unknown: said in the note
    assert "not given in the copy" in entry
    for method in ("sobol2001", "saltelli2010", "deb2002", "kalker1967", "kalker1990", "wickens2003",
                   "iwnicki2019", "herman2017", "iwanaga2022", "blank2020", "lam2015", "virtanen2020"):
        assert method in cited, method


# ---------------------------------------------------------------------------- build checks
def caption_clashes(aux: str) -> list[str]:
    """Captions (as written to the list of tables/figures) that begin with a table or figure number."""
    out = []
    for number, text in re.findall(r"\\numberline \{([^}]*)\}\{\\ignorespaces\s*([^}]*)", aux):
        if re.match(r"(Table|Tab\.|Figure|Fig\.)(\s|~|\\nobreakspace\s*\{\s*\})*[A-Z]?\.?\d+\s*[:.]", text):
            out.append(f"{number}: {text}")
    return out


def label_numbers(aux: str) -> dict[str, str]:
    """``\\newlabel{key}{{number}...}`` of main.aux: label -> its printed number."""
    return dict(re.findall(r"\\newlabel\{([^}]+)\}\{\{([^}]*)\}", aux))


def output_labels(tex: str, folder: Path) -> dict[str, str]:
    """Output name -> its label: figures from main.tex, tables from their generated files."""
    out = {}
    for env in _environments(_body(tex), "figure"):
        labels = re.findall(r"\\label\{([^}]+)\}", env)
        for n in re.findall(r"\\includegraphics(?:\[[^\]]*\])?\{([^}]+)\}", env):
            out[n] = labels[0]
    for t in outputs.TABLES:
        labels = re.findall(r"\\label\{([^}]+)\}", (folder / "tables" / f"{t}.tex").read_text())
        out[t] = labels[0]
    return out


def check_build(folder: Path) -> None:
    """Every build check on a LaTeX build of main.tex in ``folder`` (main.aux, main.log, tables/)."""
    aux = (folder / "main.aux").read_text(errors="replace")
    log = (folder / "main.log").read_text(errors="replace")
    assert caption_clashes(aux) == []
    assert not re.search(r"(Reference|Citation) `[^']+' on page \d+ undefined", log)
    assert "There were undefined references" not in log and "multiply defined" not in log
    blg = folder / "main.blg"
    assert blg.is_file() and "error message" not in blg.read_text(errors="replace")
    numbers = label_numbers(aux)
    labels = output_labels((folder / "main.tex").read_text(), folder)
    for name, printed in outputs.PAPER_NUMBERS.items():
        assert numbers[labels[name]] == printed.split()[-1], (name, printed, numbers[labels[name]])
    paper_labels = {labels[n] for n in outputs.PAPER_NUMBERS}
    for label, number in numbers.items():
        if label.startswith(("fig:", "tab:")) and label not in paper_labels:
            assert re.fullmatch(r"S\d+|[A-Z]\.\d+", number), (label, number)
    assert sorted(int(numbers[labels[n]]) for n in outputs.PAPER_NUMBERS if n.startswith("fig")) == list(range(1, 14))


def test_paper_build_cross_reads_with_the_paper():
    aux = paths.PAPER / "main.aux"
    if not aux.is_file():
        pytest.skip("paper/main.aux not built (run `make paper`); the quick end-to-end build in "
                    "tests/test_notebooks.py::test_pdf_builds runs the same checks")
    if aux.stat().st_mtime < MAIN.stat().st_mtime:
        pytest.skip("paper/main.aux is older than paper/main.tex (run `make paper` to rebuild it)")
    check_build(paths.PAPER)
