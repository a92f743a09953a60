"""Notebooks are thin: parameters, calls, displays and prose.  No function definitions, no
lambdas, no LaTeX built in a code cell; the tables and macros come from robusthunt.paper."""
import ast
import re

import pytest

from robusthunt import paths

NOTEBOOKS = sorted(p.stem for p in paths.NOTEBOOKS.glob("[0-9][0-9]_*.py"))
#: LaTeX in a string of a code cell: a control word, a math-mode command or a table environment
LATEX = re.compile(r"\\(?:[a-zA-Z]+\{|[,;!]|begin|end|toprule|midrule|bottomrule|hline|checkmark|textbf|emph)|\$\\")


def code_of(name: str) -> str:
    """The code cells of a jupytext percent notebook (markdown cells are comments, so prose drops out)."""
    return (paths.NOTEBOOKS / f"{name}.py").read_text(encoding="utf-8")


def offences(source: str) -> list[str]:
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            found.append(f"line {node.lineno}: defines {node.name}")
        elif isinstance(node, ast.Lambda):
            found.append(f"line {node.lineno}: lambda")
        elif isinstance(node, ast.Constant) and isinstance(node.value, str) and LATEX.search(node.value):
            found.append(f"line {node.lineno}: LaTeX string {node.value[:40]!r}")
    return found


def test_the_checker_finds_each_kind_of_offence():
    src = 'def f(x):\n    return x\ng = lambda y: y\nt = r"\\toprule a & b"\nok = "plain text"\n'
    assert [o.split(":")[1].split()[0] for o in offences(src)] == ["defines", "lambda", "LaTeX"]
    assert offences('print("ζ = 0.1", 2 * 3)\n') == []


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_is_thin(name):
    assert offences(code_of(name)) == []


def parameters_cell(name: str) -> str:
    """The source of a jupytext percent notebook's papermill ``parameters`` cell."""
    cells = re.split(r"^# %%", code_of(name), flags=re.M)
    found = [c for c in cells if c.lstrip().startswith('tags=["parameters"]')]
    assert len(found) == 1, f"{name}: one parameters cell expected, found {len(found)}"
    return found[0].split("\n", 1)[1]  # the code below the cell marker


def literal_parameters(name: str) -> dict:
    return {t.id: ast.literal_eval(node.value) for node in ast.parse(parameters_cell(name)).body
            if isinstance(node, ast.Assign) for t in node.targets if isinstance(t, ast.Name)}


def test_the_parameters_reader_sees_each_assignment():
    assert literal_parameters("02_design_process")["method"] == "random"
    assert "quick" in literal_parameters("03_matching_rules")


@pytest.mark.parametrize("name", ["02_design_process", "03_matching_rules"])
def test_search_seed_and_sizes_are_not_repeated_in_the_notebooks(name):
    """seed, quick_n_sets and n_sets are None: robusthunt/data/paper/search.toml holds them (paper.params)."""
    p = literal_parameters(name)
    assert {k: p[k] for k in ("seed", "quick_n_sets", "n_sets")} == {"seed": None, "quick_n_sets": None,
                                                                      "n_sets": None}
