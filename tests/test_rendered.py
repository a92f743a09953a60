"""Rendered-notebook currency (robusthunt.rendered): stamp/check, and the committed renderings."""
import json
import subprocess
import sys

import pytest

from robusthunt import doe, paths, rendered


def tiny_notebook(path, quick=None):
    meta = {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}}
    if quick is not None:
        meta["papermill"] = {"parameters": {"quick": quick}, "exception": None}
    nb = {"nbformat": 4, "nbformat_minor": 5, "metadata": meta,
          "cells": [{"cell_type": "code", "id": "a1", "metadata": {}, "source": "x = 1", "outputs": [],
                     "execution_count": 1}]}
    path.write_text(json.dumps(nb, indent=1), encoding="utf-8")
    return path


@pytest.fixture
def pair(tmp_path):
    src = tmp_path / "01_x.py"
    src.write_text("# %%\nx = 1\n", encoding="utf-8")
    return tiny_notebook(tmp_path / "01_x.ipynb"), src


def test_stamp_then_check_is_current(pair):
    nb, src = pair
    info = rendered.stamp(nb, src, "abc")
    assert info == {"source_sha256": rendered.sha256_file(src), "config_key": "abc", "quick": False}
    assert json.loads(nb.read_text())["metadata"]["robusthunt"] == info
    assert json.loads(nb.read_text())["cells"][0]["source"] == "x = 1"  # content kept
    assert rendered.check(nb, src, "abc") == []


def test_check_missing_stamp(pair):
    nb, src = pair
    [p] = rendered.check(nb, src, "abc")
    assert "missing stamp" in p and str(nb) in p


def test_check_source_changed(pair):
    nb, src = pair
    rendered.stamp(nb, src, "abc")
    src.write_text("# %%\nx = 2\n", encoding="utf-8")
    [p] = rendered.check(nb, src, "abc")
    assert "source hash differs" in p


def test_check_key_differs(pair):
    nb, src = pair
    rendered.stamp(nb, src, "abc")
    [p] = rendered.check(nb, src, "def")
    assert "configuration key differs" in p and "'abc'" in p and "'def'" in p


def test_quick_from_papermill_parameters(tmp_path, pair):
    _, src = pair
    nb = tiny_notebook(tmp_path / "q.ipynb", quick=True)
    assert rendered.stamp(nb, src, "abc")["quick"] is True
    [p] = rendered.check(nb, src, "abc")
    assert "quick is True" in p
    assert rendered.stamp(nb, src, "abc", quick=False)["quick"] is False
    assert rendered.check(nb, src, "abc") == []


def test_check_size_and_unreadable(tmp_path, pair):
    nb, src = pair
    rendered.stamp(nb, src, "abc")
    assert any("larger than" in p for p in rendered.check(nb, src, "abc", max_bytes=10))
    bad = tmp_path / "bad.ipynb"
    bad.write_text("{", encoding="utf-8")
    [p] = rendered.check(bad, src, "abc")
    assert "not a notebook" in p and str(bad) in p


def test_cli_stamp_and_check(pair):
    nb, src = pair

    def run(*args):
        return subprocess.run([sys.executable, "-m", "robusthunt.rendered", *map(str, args)],
                              capture_output=True, text=True, timeout=300)

    assert run("check", nb, src, "abc").returncode == 1
    r = run("stamp", nb, src, "paper")
    assert r.returncode == 0, r.stderr
    assert json.loads(nb.read_text())["metadata"]["robusthunt"]["config_key"] == rendered.paper_key()
    r = run("check", nb, src, "paper")
    assert r.returncode == 0 and "current" in r.stdout


# ------------------------------------------------------------------ the committed renderings

def committed_renderings():
    r = subprocess.run(["git", "ls-files", "docs/notebooks/0*.ipynb"], cwd=paths.ROOT, capture_output=True,
                       text=True)
    return sorted(paths.ROOT / line for line in r.stdout.split()) if r.returncode == 0 else []


def test_every_notebook_has_a_committed_rendering():
    """The executed paper-size notebooks are committed (docs/notebooks/), one per registered notebook."""
    from robusthunt.paper import outputs
    committed = {nb.stem for nb in committed_renderings()}
    missing = [n for n in outputs.NOTEBOOKS if n not in committed]
    assert missing == [], f"not rendered and committed: {missing} (make paper, then git add docs/notebooks/)"


def test_committed_renderings_are_current():
    notebooks = committed_renderings()
    assert notebooks, "no rendered notebook is committed under docs/notebooks/"
    key = doe.make_setup(n_sets=50_000, seed=2023).key()
    problems = [p for nb in notebooks for p in rendered.check(nb, paths.NOTEBOOKS / f"{nb.stem}.py", key)]
    assert problems == []


def test_committed_renderings_are_small():
    notebooks = committed_renderings()
    assert notebooks, "no rendered notebook is committed under docs/notebooks/"
    big = [f"{nb.name}: {nb.stat().st_size / 1e6:.2f} MB" for nb in notebooks if nb.stat().st_size > rendered.MAX_BYTES]
    assert big == []
