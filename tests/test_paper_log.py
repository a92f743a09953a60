"""The manuscript fits its pages: its LaTeX build has no overfull \\vbox and no overfull \\hbox
wider than 1 pt, no undefined reference or citation, and a bibliography BibTeX does not warn about.

How the test gets the log of the committed PDF's build: paper/main.log is git-ignored, so
the test builds the manuscript itself, with latexmk and the Makefile's settings (the same
``latexmk -pdf -interaction=nonstopmode -halt-on-error`` and fixed SOURCE_DATE_EPOCH), into a
temporary folder, from the committed sources (paper/main.tex, forensics_section.tex,
references.bib) and the generated inputs that `make paper` wrote (paper/figures, tables,
generated: the inputs of the committed main.pdf, which the lead's final `make paper` builds
from the same files byte for byte). The build takes about half a minute. Without latexmk, or
before `make paper` has written the generated inputs, the build test skips and says why; the
parser tests always run.
"""
import os
import shutil
import subprocess

import pytest

from robusthunt import paths
from robusthunt.paper import latex, outputs

SOURCES = ("main.tex", "forensics_section.tex", "references.bib")
GENERATED = ("figures", "tables", "generated")
#: the Makefile's SOURCE_DATE_EPOCH (the PDF's dates are fixed)
LATEX_ENV = {"SOURCE_DATE_EPOCH": "1700000000", "FORCE_SOURCE_DATE": "1"}
#: entries whose year is not known to us (paper/references.bib says why): BibTeX's
#: "empty year" warning is allowed for these, every other warning fails
NO_YEAR = ("paper", "papermill", "jupytext")


def test_the_parser_finds_what_a_reader_sees():
    log = "\n".join([
        r"Overfull \hbox (71.6pt too wide) in alignment at lines 20--80",
        r"Overfull \hbox (0.8pt too wide) in paragraph at lines 3--4",
        r"Overfull \vbox (194.0pt too high) has occurred while \output is active",
        r"Underfull \hbox (badness 10000) in paragraph at lines 5--6",
        r"Overfull \hbox (1.2pt too wide) detected at line 99",
    ])
    found = latex.overfull_boxes(log)
    assert [(k, a) for k, a, _ in found] == [("hbox", 71.6), ("vbox", 194.0), ("hbox", 1.2)]
    assert found[0][2] == "in alignment at lines 20--80"
    assert latex.overfull_boxes(log, hbox_tolerance_pt=100) == [found[1]]
    assert latex.overfull_boxes("no box here\n") == []


@pytest.fixture(scope="module")
def build(tmp_path_factory):
    """The manuscript built with latexmk in a temporary folder (see the module's docstring)."""
    if shutil.which("latexmk") is None:
        pytest.skip("latexmk not found (make tex installs TeX Live)")
    missing = outputs.missing(paths.PAPER)
    if missing:
        pytest.skip(f"the generated inputs are not there (run `make paper`): {missing[:3]} ...")
    folder = tmp_path_factory.mktemp("paper")
    for name in SOURCES:
        shutil.copy(paths.PAPER / name, folder / name)
    for name in GENERATED:
        (folder / name).symlink_to(paths.PAPER / name, target_is_directory=True)
    r = subprocess.run(["latexmk", "-pdf", "-interaction=nonstopmode", "-halt-on-error", "-file-line-error",
                        "main.tex"], cwd=folder, capture_output=True, text=True, timeout=600,
                       env={**os.environ, **LATEX_ENV})
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    return folder


def test_no_overfull_box(build):
    found = latex.overfull_boxes((build / "main.log").read_text(encoding="utf-8", errors="replace"))
    assert not found, "\n".join(f"overfull {k} {a} pt: {w}" for k, a, w in found)


def test_no_undefined_reference_or_citation(build):
    log = (build / "main.log").read_text(encoding="utf-8", errors="replace")
    bad = [line for line in log.splitlines()
           if "undefined" in line and ("Reference" in line or "Citation" in line)]
    assert not bad, bad


def test_bibliography_is_well_formed(build):
    """BibTeX gives no warning (a missing field, an empty author; only the years of
    :data:`NO_YEAR` are not known) and every entry opens with its author, not with its sort
    key (plainnat's stand-in: "Suspension. Suspension parameters ...")."""
    blg = (build / "main.blg").read_text(encoding="utf-8", errors="replace")
    warnings = [line for line in blg.splitlines() if line.startswith("Warning--")]
    assert not [w for w in warnings if w not in {f"Warning--empty year in {k}" for k in NO_YEAR}], warnings
    bbl = (build / "main.bbl").read_text(encoding="utf-8", errors="replace")
    items = bbl.split(r"\bibitem")[1:]
    assert items
    for item in items:
        body = item.split("\n", 1)[1].strip() if "\n" in item else ""
        key = item[item.index("{") + 1:item.index("}")]
        first = body.split(r"\newblock")[0].strip().rstrip(".")
        assert first and first.lower() not in ("suspension", key.lower()), item[:200]
