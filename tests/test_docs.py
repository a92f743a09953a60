"""The documentation site builds with Sphinx -W (warnings are errors), as `make docs` does."""
import json
import shutil
import subprocess
import sys

import pytest

from robusthunt import paths

pytest.importorskip("sphinx")
pytest.importorskip("myst_nb")

DOCS = paths.ROOT / "docs"


def build(src, out):
    r = subprocess.run([sys.executable, "-m", "sphinx", "-b", "html", "-W", "--keep-going", "-q", str(src), str(out)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    return out


@pytest.mark.slow
def test_docs_build_without_warnings(tmp_path):
    out = build(DOCS, tmp_path / "html")
    for page in ("index.html", "model.html", "api.html", "notebooks.html"):
        assert (out / page).is_file(), page
    api = (out / "api.html").read_text(encoding="utf-8")
    for name in ("load_vehicle", "hunting_zeta", "robust_indices", "critical_speed", "root_locus_speed",
                 "root_locus_conicity", "zeta_map", "robusthunt.doe.run", "lookup", "stamp"):
        assert name in api, name
    assert "math" in (out / "model.html").read_text(encoding="utf-8")


def tiny_notebook(title):
    return {"nbformat": 4, "nbformat_minor": 5,
            "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
            "cells": [{"cell_type": "markdown", "id": "m1", "metadata": {}, "source": f"# {title}\n\nText."},
                      {"cell_type": "code", "id": "c1", "metadata": {}, "execution_count": 1, "source": "1 + 1",
                       "outputs": [{"output_type": "execute_result", "execution_count": 1, "metadata": {},
                                    "data": {"text/plain": "2"}}]}]}


@pytest.mark.slow
def test_docs_show_committed_notebooks_not_hidden_or_html(tmp_path):
    """With rendered notebooks present they are listed (not executed); papermill's hidden
    unfinished runs and nbconvert's HTML copies are left out."""
    src = tmp_path / "docs"
    shutil.copytree(DOCS, src, ignore=shutil.ignore_patterns("_build", "*.ipynb", "*.html", ".*.running.ipynb"))
    nb_dir = src / "notebooks"
    (nb_dir / "01_tiny.ipynb").write_text(json.dumps(tiny_notebook("Tiny one")), encoding="utf-8")
    (nb_dir / ".02_tiny.running.ipynb").write_text(json.dumps(tiny_notebook("Running")), encoding="utf-8")
    (nb_dir / "01_tiny.html").write_text("<html>not a source</html>", encoding="utf-8")
    out = build(src, tmp_path / "html")
    assert (out / "notebooks" / "01_tiny.html").is_file()
    assert not list((out / "notebooks").glob(".*running*"))
    assert "Tiny one" in (out / "notebooks.html").read_text(encoding="utf-8")
