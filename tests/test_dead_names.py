"""No dead public names (issue 14, point 4): every module-level function, class and
constant of ``robusthunt/`` without a leading underscore is used somewhere besides its own
definition and the tests: in the package, the notebook sources, the benchmarks, the docs
(``docs/*.md``, ``docs/conf.py``, README.md), the Makefile, pyproject.toml or a data file's
note of what generated it.  A function registered by a decorator (the paper's rules) and
the names of ``robusthunt.__all__`` (the public interface) count as used.

A use is an identifier read in code (a name, an attribute, an imported name of a
notebook or benchmark) or the word in the docs/Makefile text.  Listing a name in
``__all__`` or re-exporting it is not a use.
"""
import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "robusthunt"

#: names used from outside the checked files by design, each with its reason
ALLOWED = {
    "inertia_ranges": "computes the candidates file's carbody inertia ranges (the file holds the numbers; "
                      "tests/test_physical_ranges.py checks them; a user recomputing them for another body)",
    "main": "the entry point of each `python -m robusthunt.<module>` command line",
    "GSA_COLUMNS": "the documented column schema of robusthunt.beyond.gsa's result table (tests check it)",
    "HISTORY_COLUMNS": "the documented column schema of robusthunt.beyond.moo's histories (tests check it)",
    "PAPER_NUMBERS": "the manuscript's macro registry (robusthunt.paper.outputs), read by the manuscript test",
    "DRAWN_BY": "which notebook draws each figure (robusthunt.paper.outputs), read by the manuscript test",
    "parse_numbers": "reads generated/numbers.tex back (the tests; a user checking a macro)",
    "self_check": "robusthunt.search.eigen_cuda's check, run by hand on a machine with a GPU",
    "wheelset_share": "the single-matrix reference of the batched wheelset energy share (tested against it)",
    "overfull_boxes": "reads a LaTeX log for boxes off the page (tests/test_paper_log.py, a user checking a build)",
    "typed_numbers": "the prose-number scanner, for the manuscript's test and the notebooks' Markdown (reused there)",
    "COEFFICIENTS": "documents the order of robusthunt.model.statespace's affine coefficients (its docstrings cite it)",
}


def _definitions() -> dict[tuple[str, str], int]:
    """(module path, name) -> line of every public module-level function, class, constant."""
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in tree.body:
            names = []
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                names = [node.name]
            elif isinstance(node, ast.Assign):
                names = [t.id for t in node.targets if isinstance(t, ast.Name)]
            elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
                names = [node.target.id]
            for n in names:
                if not n.startswith("_"):
                    out[(str(path.relative_to(ROOT)), n)] = node.lineno
    return out


def _uses() -> tuple[set[str], str]:
    """Identifiers read by the code outside tests, and the text of the docs, Makefile, pyproject."""
    used: set[str] = set()
    code = [*PACKAGE.rglob("*.py"), *(ROOT / "notebooks").glob("*.py"), *(ROOT / "benchmarks").glob("*.py"),
            ROOT / "docs" / "conf.py"]
    for path in code:
        tree = ast.parse(path.read_text(encoding="utf-8"))
        in_package = PACKAGE in path.parents
        for node in ast.walk(tree):
            if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load):
                used.add(node.id)
            elif isinstance(node, ast.Attribute):
                used.add(node.attr)
            elif isinstance(node, ast.ImportFrom):   # a notebook's or benchmark's import, a renamed import
                used.update(a.name for a in node.names if not in_package or a.asname)
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and node.decorator_list and in_package:
                used.add(node.name)                  # registered by its decorator (the paper's rules)
    public = ast.literal_eval(next(n.value for n in ast.parse((PACKAGE / "__init__.py").read_text()).body
                                   if isinstance(n, ast.Assign) and n.targets[0].id == "__all__"))
    used.update(public)                              # the package's public interface (README)
    docs = [*(ROOT / "docs").glob("*.md"), ROOT / "Makefile", ROOT / "pyproject.toml", ROOT / "README.md",
            *(ROOT / "data").rglob("*.toml"),        # a data file names the function that generated it
            *(PACKAGE / "data").rglob("*.toml")]
    text = "\n".join(p.read_text(encoding="utf-8") for p in docs)
    return used, text


def dead_names() -> list[str]:
    used, text = _uses()
    dead = []
    for (module, name), line in _definitions().items():
        if name in used or name in ALLOWED or name == "__all__":
            continue
        if re.search(rf"(?<![\w.]){re.escape(name)}(?!\w)", text) or re.search(rf"\.{re.escape(name)}\b", text):
            continue
        dead.append(f"{module}:{line} {name}")
    return dead


def test_no_public_name_is_used_only_by_tests():
    dead = dead_names()
    assert not dead, ("public names used nowhere but in tests and their own definition (delete them, or allow-list "
                      "an entry point with its reason):\n  " + "\n  ".join(dead))


def test_the_check_finds_a_dead_name(tmp_path, monkeypatch):
    """The check is not vacuous: a new unused function in the package is reported."""
    module = PACKAGE / "_dead_probe_for_test.py"
    module.write_text("def surely_unused_helper_xyz():\n    return 1\n", encoding="utf-8")
    try:
        assert any(d.endswith(" surely_unused_helper_xyz") for d in dead_names())
    finally:
        module.unlink()
