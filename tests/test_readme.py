"""The README for readers: short, current times, no tracker references, a re-run example that works."""
import hashlib
import os
import re
import shlex
import subprocess

import pytest

from robusthunt import paths
from robusthunt.artefacts import measurements, readme

README = (paths.ROOT / "README.md").read_text(encoding="utf-8")


def test_readme_is_short():
    assert len(README.splitlines()) <= 300


def test_readme_times_are_the_newest_measurements():
    assert readme.block(README, "timings") == measurements.markdown_table()


def test_readme_scorecard_has_a_row_per_item():
    """The README's scorecard block has one row per item the registries know (as the PDF's)."""
    from robusthunt.analysis import table3
    from robusthunt.paper import rules, scorecard
    pub = table3.load_published()
    ours = pub.set_index("set")[list(table3.INDEX_NAMES)]
    card = scorecard.build(table3.compare(ours, pub), ours, None, None, None)
    rows = [l for l in readme.block(README, "scorecard").splitlines() if l.startswith("| ") and "---" not in l][1:]
    assert len(rows) == len(card)
    for key, rule in rules.REGISTRY.items():
        assert any(rule.where in r for r in rows), key


def test_newest_measurement_wins(tmp_path):
    p = tmp_path / "m.toml"
    p.write_text('[[measurement]]\nwhat = "x"\nseconds = 100\ndate = "2026-01-01"\n'
                 '[[measurement]]\nwhat = "x"\nseconds = 70\ndate = "2026-02-01"\n')
    rows = measurements.newest(measurements.load(p))
    assert [r["seconds"] for r in rows] == [70]
    assert measurements.duration(70) == "1 min 10 s"
    p.write_text('[[measurement]]\nwhat = "x"\ndate = "2026-01-01"\n')
    with pytest.raises(measurements.MeasurementsError, match=r"measurement\[0\]\.seconds': missing"):
        measurements.load(p)


def test_readme_names_no_issue_numbers():
    assert not re.search(r"issue\s*#?\d|#\d+\b", README, re.I)


def _sha(p):
    return hashlib.sha256(p.read_bytes()).hexdigest()


def rerun_example(out, quick: bool) -> list[str]:
    """The README's re-run command as arguments, its OUT folder moved to ``out``; ``quick``:
    with ``-p quick True`` in its NB_ARGS (the small search the README names beside it)."""
    block = README.split("<!-- rerun-example -->", 1)[1]
    cmd = re.search(r"```sh\n(.*?)\n```", block, re.S).group(1).strip()
    args = shlex.split(cmd)
    assert args[:2] == ["make", "run-notebook"]
    args = [f"OUT={out}" if a.startswith("OUT=") else a for a in args]
    nb_args = [i for i, a in enumerate(args) if a.startswith("NB_ARGS=")]
    assert len(nb_args) == 1, args
    if quick and "-p quick True" not in args[nb_args[0]]:
        args[nb_args[0]] = args[nb_args[0]].replace("NB_ARGS=", "NB_ARGS=-p quick True ", 1)
    return args


@pytest.mark.parametrize("quick", [True, pytest.param(False, marks=pytest.mark.slow)], ids=["quick", "as-written"])
def test_rerun_example_works_as_written(tmp_path, quick):
    """The README's re-run command (its OUT folder moved to a temporary one): as written (the
    paper-size search, shipped, `make test-all`) and with ``-p quick True`` (a 600-design
    search, computed or cached in data/results/, `make test`); it writes its outputs there and
    touches no committed artefact."""
    out = tmp_path / "myrun"
    args = rerun_example(out, quick)
    committed = [paths.PAPER / "main.pdf", *sorted(paths.RENDERED.glob("*.ipynb"))]
    before = {p: _sha(p) for p in committed}
    r = subprocess.run(args, cwd=paths.ROOT, capture_output=True, text=True, timeout=1200,
                       env={**os.environ, "PYTHONUNBUFFERED": "1"})
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    nb = out / "03_matching_rules.ipynb"
    assert nb.exists()
    text = nb.read_text(encoding="utf-8")
    assert "-0.3" in text                                   # the parameter reached the notebook
    assert (out / "generated").is_dir() and any((out / "generated").iterdir())
    assert {p: _sha(p) for p in committed} == before
