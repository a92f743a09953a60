"""Rendered-notebook currency (robusthunt.artefacts.rendered): stamp/check, and the committed renderings."""
import hashlib
import json
import re
import shutil
import subprocess
import sys
import uuid

import pytest

from robusthunt import paths
from robusthunt.artefacts import rendered
from robusthunt.search import searchsetup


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
    assert info == {"source_sha256": hashlib.sha256(src.read_bytes()).hexdigest(), "config_key": "abc", "quick": False}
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
        return subprocess.run([sys.executable, "-m", "robusthunt.cli.rendered", *map(str, args)],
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
    key = searchsetup.make_setup(n_sets=50_000, seed=2023).key()
    problems = [p for nb in notebooks for p in rendered.check(nb, paths.NOTEBOOKS / f"{nb.stem}.py", key)]
    assert problems == []


def test_committed_renderings_are_small():
    notebooks = committed_renderings()
    assert notebooks, "no rendered notebook is committed under docs/notebooks/"
    big = [f"{nb.name}: {nb.stat().st_size / 1e6:.2f} MB" for nb in notebooks if nb.stat().st_size > rendered.MAX_BYTES]
    assert big == []


# ------------------------------------------------------------------ reproducible renderings

#: an absolute POSIX path of two or more parts (``/work/x``, ``/usr/lib/...``), not a URL
#: (``https://...``), not an HTML closing tag (``</td>``) and not a unit (``kN/m``)
ABSOLUTE = re.compile(r"(?<![\w:/.<>~-])/[A-Za-z_.][\w.+-]*/[\w.+-]+")


def papermill_like(path, root):
    """A notebook as papermill leaves it: timestamps, random ids, absolute paths of ``root``."""
    stamp_t = "2026-12-16T15:00:00.000000"
    nb = {"nbformat": 4, "nbformat_minor": 5,
          "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"},
                       "papermill": {"start_time": stamp_t, "end_time": stamp_t, "duration": 1.5, "exception": None,
                                     "input_path": "notebooks/01_x.ipynb",
                                     "output_path": "docs/notebooks/.01_x.running.ipynb",
                                     "parameters": {"output_dir": f"{root}/paper"}, "environment_variables": {},
                                     "version": "2.7.0"}},
          "cells": [
              {"cell_type": "code", "id": uuid.uuid4().hex[:8], "execution_count": 1, "source": "x = 1",
               "metadata": {"execution": {"iopub.execute_input": stamp_t, "shell.execute_reply": stamp_t},
                            "papermill": {"start_time": stamp_t, "end_time": stamp_t, "duration": 0.1,
                                          "status": "completed", "exception": False}},
               "outputs": [
                   {"output_type": "stream", "name": "stderr",
                    "text": [f"{root}/robusthunt/paper/plots.py:52: UserWarning: layout\n",
                             f"{root}-old/x.py is another checkout\n"]},
                   {"output_type": "execute_result", "execution_count": 1, "metadata": {},
                    "data": {"text/plain": [f"[PosixPath('{root}/paper/figures/a.pdf'), PosixPath('{root}')]"],
                             "image/png": f"{root}/not/a/path/but/image/data"}}]},
              {"cell_type": "markdown", "id": uuid.uuid4().hex[:8], "metadata": {}, "source": "# Title"}]}
    path.write_text(json.dumps(nb, indent=1), encoding="utf-8")
    return path


def test_stamp_removes_timestamps_absolute_paths_and_random_ids(tmp_path):
    root = "/srv/checkouts/robusthunt"
    nb = json.loads(json.dumps(json.loads(papermill_like(tmp_path / "a.ipynb", root).read_text())))
    rendered.normalise(nb, "docs/notebooks/01_x.ipynb", root=root)
    pm = nb["metadata"]["papermill"]
    assert not {"start_time", "end_time", "duration"} & set(pm)
    assert pm["output_path"] == "docs/notebooks/01_x.ipynb" and pm["input_path"] == "notebooks/01_x.ipynb"
    assert pm["parameters"] == {"output_dir": "paper"}
    code = nb["cells"][0]
    assert code["metadata"] == {"papermill": {"status": "completed", "exception": False}}
    assert code["outputs"][0]["text"] == ["robusthunt/paper/plots.py:52: UserWarning: layout\n",
                                          f"{root}-old/x.py is another checkout\n"]   # another folder: kept
    assert code["outputs"][1]["data"]["text/plain"] == ["[PosixPath('paper/figures/a.pdf'), PosixPath('.')]"]
    assert code["outputs"][1]["data"]["image/png"] == f"{root}/not/a/path/but/image/data"  # image data untouched
    nbformat = pytest.importorskip("nbformat")
    nbformat.validate(nbformat.from_dict(nb))          # still a valid notebook (ids included)


def test_stamp_gives_the_same_bytes_for_two_runs(tmp_path, pair):
    """Two papermill runs (different random ids, other timestamps) stamp to identical files."""
    _, src = pair
    a = papermill_like(tmp_path / "a.ipynb", "/srv/a")
    b = papermill_like(tmp_path / "b.ipynb", "/srv/a")
    b.write_text(b.read_text().replace("15:00:00", "16:30:07"), encoding="utf-8")
    assert a.read_bytes() != b.read_bytes()
    for p in (a, b):
        rendered.stamp(p, src, "abc", output_path="docs/notebooks/01_x.ipynb")
    assert a.read_bytes() == b.read_bytes()
    ids = [c["id"] for c in json.loads(a.read_text())["cells"]]
    assert len(set(ids)) == len(ids) and all(re.fullmatch(r"[A-Za-z0-9_-]{1,64}", i) for i in ids)


def _texts(nb: dict):
    """Every text of a notebook but the image data: metadata, sources, outputs."""
    yield json.dumps(nb.get("metadata", {}))
    for cell in nb["cells"]:
        yield "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        yield json.dumps(cell.get("metadata", {}))
        for out in cell.get("outputs", []):
            data = {k: v for k, v in out.get("data", {}).items() if not k.startswith("image/")}
            yield json.dumps({**{k: v for k, v in out.items() if k != "data"}, "data": data}, ensure_ascii=False)


def test_absolute_path_pattern_finds_paths():
    found = [ABSOLUTE.search(t) for t in ("/work/main/paper", "'/usr/lib/python3.11/x.py:3'", " /tmp/abc/d")]
    assert all(found)
    assert not any(ABSOLUTE.search(t) for t in ("https://doi.org/10.1/x", "</td></tr>", "kN/m and N s/m",
                                                 "paper/figures/a.pdf", "<stdlib>/warnings.py"))


def test_committed_renderings_hold_no_absolute_path():
    """The committed notebooks name no folder of the machine that rendered them."""
    notebooks = committed_renderings()
    assert notebooks, "no rendered notebook is committed under docs/notebooks/"
    bad = []
    for nb_path in notebooks:
        nb = json.loads(nb_path.read_text(encoding="utf-8"))
        for text in _texts(nb):
            if str(paths.ROOT) in text:
                bad.append(f"{nb_path.name}: the checkout's path {paths.ROOT}")
            bad += [f"{nb_path.name}: {m.group(0)!r}" for m in ABSOLUTE.finditer(text)]
    assert bad == []


def test_committed_renderings_hold_no_timestamps_and_stable_ids():
    for nb_path in committed_renderings():
        nb = json.loads(nb_path.read_text(encoding="utf-8"))
        pm = nb["metadata"].get("papermill", {})
        assert not {"start_time", "end_time", "duration"} & set(pm), nb_path.name
        for i, cell in enumerate(nb["cells"]):
            assert "execution" not in cell["metadata"], (nb_path.name, i)
            assert not {"start_time", "end_time", "duration"} & set(cell["metadata"].get("papermill", {}))
            assert cell["id"] == rendered.cell_id(i, cell), (nb_path.name, i)


# ------------------------------------------------------------------ where a run writes

def dry_run(*args: str) -> str:
    """The commands `make -n -B paper ARGS` would run (nothing is executed)."""
    make = shutil.which("make")
    if make is None:
        pytest.skip("GNU make not found")
    r = subprocess.run([make, "-n", "-B", "--no-print-directory", "paper", *args], cwd=paths.ROOT,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return r.stdout


#: a path into the committed artefacts' folders as a command names it (not "build/paper-x",
#: not ".../robusthunt/paper/...": the character before must not be part of a path)
COMMITTED = re.compile(r"(?<![\w/.-])(?:docs/notebooks|paper)/[\w./{},-]*")


def test_paper_size_run_writes_the_committed_artefacts():
    """The check below can fail: the paper-size dry run names the committed files."""
    out = dry_run()
    named = set(COMMITTED.findall(out))
    assert "docs/notebooks/.00_identification.running.ipynb" in named
    assert "-p output_dir paper " in out and "cd paper &&" in out
    assert {f"docs/notebooks/{n}.ipynb" for n in ("00_identification", "05_beyond_the_paper")} <= named


@pytest.mark.parametrize("args, folder", [(("QUICK=1",), "build/paper-quick"),
                                          (("NB_ARGS=-p seed 7",), "build/paper-args"),
                                          (("QUICK=1", "NB_ARGS=-p seed 7"), "build/paper-args")])
def test_quick_and_nb_args_runs_never_touch_the_committed_artefacts(args, folder):
    out = dry_run(*args)
    named = set(COMMITTED.findall(out))
    assert named <= {"paper/main.tex"}, named        # read (copied), never written
    assert f"-p output_dir {folder} " in out and f"cd {folder} &&" in out
    assert f"{folder}/notebooks/.03_matching_rules.running.ipynb" in out
    assert f"cp paper/main.tex {folder}/main.tex" in out
    assert ("build/paper-quick" in out) == (folder == "build/paper-quick")
