"""OS-level failures at the edges (issue 14, point 5): one line naming the path, what was
kept and the resume command; nothing already written is lost.

The failures are injected by monkeypatching the write (pyarrow's ``write_table``,
``shutil.copyfile``, ``os.replace``) or ``Path.mkdir`` to raise ``OSError`` with ENOSPC
(full disk), EROFS (read-only folder) or EACCES (no permission), as the OS would.
"""
import errno
import os
import pathlib
import shutil

import pandas as pd
import pyarrow.parquet as pq
import pytest

from robusthunt import errors, store
from robusthunt.artefacts import shipped
from robusthunt.cli import main as cli_main
from robusthunt.cli import shipped as shipped_cli
from robusthunt.search import doe
from test_doe import SMALL_TOML  # the small index settings of the search tests, one copy

FAILURES = {errno.ENOSPC: "No space left on device", errno.EROFS: "Read-only file system",
            errno.EACCES: "Permission denied"}


def _doe_args(out):
    return ["doe", "--n-sets", "24", "--seed", "5", "--out", str(out), "--chunk-size", "4", "--no-progress",
            "--index-settings", str(out.parent / "small.toml")]


def _one_line(err: str) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


@pytest.mark.parametrize("code", sorted(FAILURES))
def test_search_write_failure_is_one_line_and_keeps_the_finished_chunks(tmp_path, monkeypatch, capsys, code):
    out = tmp_path / "doe.parquet"
    (tmp_path / "small.toml").write_text(SMALL_TOML)
    real = pq.write_table
    calls = []

    def failing(table, where, *a, **kw):
        calls.append(where)
        if len(calls) == 3:                         # the third chunk: the disk is full / read-only / denied
            raise OSError(code, FAILURES[code], str(where))
        return real(table, where, *a, **kw)

    monkeypatch.setattr(pq, "write_table", failing)
    assert cli_main(_doe_args(out)) == 2
    line = _one_line(capsys.readouterr().err)
    run_dir = doe.run_dir_for(out)
    chunk = run_dir / "chunk-00002.parquet"
    assert str(chunk) in line and f"[{errno.errorcode[code]}]" in line
    assert "kept: 2 finished chunk(s) of 6" in line and line.endswith("--resume")
    # the two finished chunks survive and are readable; no temporary file is left
    assert sorted(p.name for p in run_dir.glob("chunk-*.parquet")) == ["chunk-00000.parquet", "chunk-00001.parquet"]
    assert not list(run_dir.glob(".*.tmp-*")) and not out.exists()
    for p in run_dir.glob("chunk-*.parquet"):
        assert len(pq.read_table(p)) == 4
    # the resume command of the message finishes the run, equal to an uninterrupted one
    monkeypatch.setattr(pq, "write_table", real)
    assert cli_main([*_doe_args(out), "--resume"]) == 0
    resumed, cfg = doe.load_results(out)
    assert cfg["run"]["chunks_resumed"] == 2
    (tmp_path / "whole").mkdir()
    (tmp_path / "whole" / "small.toml").write_text(SMALL_TOML)
    assert cli_main(_doe_args(tmp_path / "whole" / "doe.parquet")) == 0
    whole, _ = doe.load_results(tmp_path / "whole" / "doe.parquet")
    pd.testing.assert_frame_equal(resumed, whole, check_exact=True)


@pytest.mark.parametrize("code", [errno.EROFS, errno.EACCES])
def test_search_into_a_folder_that_cannot_be_made(tmp_path, monkeypatch, capsys, code):
    (tmp_path / "small.toml").write_text(SMALL_TOML)
    out = tmp_path / "out" / "doe.parquet"

    def no_mkdir(self, *a, **kw):
        raise OSError(code, FAILURES[code], str(self))

    monkeypatch.setattr(pathlib.Path, "mkdir", no_mkdir)
    args = _doe_args(out)
    args[args.index("--index-settings") + 1] = str(tmp_path / "small.toml")
    assert cli_main(args) == 2
    line = _one_line(capsys.readouterr().err)
    assert f"cannot write {doe.run_dir_for(out)}" in line and f"[{errno.errorcode[code]}]" in line
    assert "kept: 0 finished chunk(s)" in line and "python -m robusthunt doe" in line and line.endswith("--resume")


def test_final_results_file_that_cannot_be_written_keeps_every_chunk(tmp_path, monkeypatch, capsys):
    out = tmp_path / "doe.parquet"
    (tmp_path / "small.toml").write_text(SMALL_TOML)
    real = os.replace

    def failing(src, dst):
        if pathlib.Path(dst) == out:
            raise OSError(errno.ENOSPC, FAILURES[errno.ENOSPC], str(dst))
        return real(src, dst)

    monkeypatch.setattr(os, "replace", failing)
    assert cli_main(_doe_args(out)) == 2
    line = _one_line(capsys.readouterr().err)
    assert f"cannot write {out}" in line and "kept: 6 finished chunk(s) of 6" in line
    assert len(list(doe.run_dir_for(out).glob("chunk-*.parquet"))) == 6 and not out.exists()
    monkeypatch.setattr(os, "replace", real)
    assert cli_main([*_doe_args(out), "--resume"]) == 0
    assert doe.load_results(out)[1]["run"]["chunks_resumed"] == 6


def test_a_missing_input_file_is_one_line(tmp_path, capsys):
    assert cli_main(["stats", str(tmp_path / "nothing.parquet")]) == 2
    assert str(tmp_path / "nothing.parquet") in _one_line(capsys.readouterr().err)


def _small_results(tmp_path):
    out = tmp_path / "run" / "doe.parquet"
    out.parent.mkdir()
    (out.parent / "small.toml").write_text(SMALL_TOML)
    assert cli_main(_doe_args(out)) == 0
    return out


@pytest.mark.parametrize("code", sorted(FAILURES))
def test_ship_failure_keeps_the_results_and_the_manifest(tmp_path, monkeypatch, capsys, code):
    out = _small_results(tmp_path)
    capsys.readouterr()
    ship_dir = tmp_path / "shipped"
    ship_dir.mkdir()
    (ship_dir / "manifest.toml").write_text("# earlier manifest\n")
    before = out.read_bytes()
    monkeypatch.setattr(shipped, "SHIPPED", ship_dir)

    def no_copy(src, dst, *a, **kw):
        raise OSError(code, FAILURES[code], str(dst))

    monkeypatch.setattr(shutil, "copyfile", no_copy)
    assert shipped_cli.main(["ship", str(out)]) == 2
    line = _one_line(capsys.readouterr().err)
    key = shipped.config_key(doe.load_results(out)[1])
    assert str(ship_dir / f"doe-{key}.parquet") in line and f"[{errno.errorcode[code]}]" in line
    assert f"kept: the results file {out}" in line
    assert line.endswith(f"python -m robusthunt.cli.shipped ship {out}")
    assert out.read_bytes() == before and (ship_dir / "manifest.toml").read_text() == "# earlier manifest\n"
    assert sorted(p.name for p in ship_dir.iterdir()) == ["manifest.toml"]


def test_atomic_write_leaves_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "a.txt"
    target.write_text("old")
    monkeypatch.setattr(os, "replace", lambda *a: (_ for _ in ()).throw(OSError(errno.ENOSPC, "full")))
    with pytest.raises(errors.OutputError) as info:
        store.write_text_atomic(target, "new")
    assert info.value.errno == errno.ENOSPC and info.value.path == target
    assert target.read_text() == "old" and sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]
    assert isinstance(info.value, errors.RobusthuntError)


# --------------------------------------------------------------- a corrupt shipped file

def _corrupt_copy(tmp_path) -> tuple[pathlib.Path, str]:
    """data/shipped/ copied into tmp_path with its paper-size search file damaged (never data/shipped/)."""
    copy = tmp_path / "shipped"
    shutil.copytree(shipped.SHIPPED, copy)
    entry = next(e for e in shipped.read_manifest(copy) if e["config_key"] == shipped.paper_key())
    with open(copy / entry["file"], "r+b") as f:
        f.seek(1000)
        byte = f.read(1)
        f.seek(1000)
        f.write(bytes([byte[0] ^ 0xFF]))
    return copy, entry["file"]


def test_corrupt_shipped_search_stops_with_the_restore_command(tmp_path, monkeypatch, capsys):
    copy, name = _corrupt_copy(tmp_path)
    monkeypatch.setattr(shipped, "SHIPPED", copy)
    assert shipped_cli.main(["current"]) == 2        # 0: current, 1: nothing shipped, 2: corrupt
    line = _one_line(capsys.readouterr().err)
    assert "sha256 mismatch" in line and str(copy / name) in line
    assert f"git checkout -- {copy / name}" in line and "make paper RECOMPUTE=1" in line
    assert shipped_cli.main(["check"]) == 2


FAKE_PYTHON = """#!/bin/sh
echo "$@" >> "{log}"
case "$*" in
  *"robusthunt.cli.shipped current"*) exit {rc} ;;
  *"robusthunt.cli.shipped key"*) echo 0123456789abcdef ;;
esac
exit 0
"""


@pytest.mark.parametrize("current_rc,recompute,searched,make_ok", [
    (0, "", False, True),          # shipped and verified: nothing computed
    (1, "", True, True),           # nothing shipped for this configuration: the search runs
    (2, "", False, False),         # corrupt: make stops (the restore command is in shipped's message)
    (2, "1", True, True),          # corrupt, RECOMPUTE=1: the search runs
])
def test_make_search_stops_on_a_corrupt_shipped_file_unless_recompute(tmp_path, current_rc, recompute, searched,
                                                                      make_ok):
    if shutil.which("make") is None:
        pytest.skip("GNU make not found")
    from robusthunt import paths
    venv = tmp_path / "venv"
    (venv / "bin").mkdir(parents=True)
    log = tmp_path / "calls.log"
    py = venv / "bin" / "python"
    py.write_text(FAKE_PYTHON.format(log=log, rc=current_rc))
    py.chmod(0o755)
    (venv / ".installed").touch()
    os.utime(venv / ".installed", (4e9, 4e9))   # newer than environment.lock and pyproject.toml
    import subprocess
    r = subprocess.run(["make", "--no-print-directory", "search", f"VENV={venv}", f"RECOMPUTE={recompute}"],
                       cwd=paths.ROOT, capture_output=True, text=True, timeout=60)
    assert (r.returncode == 0) == make_ok, r.stderr
    calls = log.read_text().splitlines()
    assert calls[0] == "-m robusthunt.cli.shipped current"
    doe_calls = [c for c in calls if c.startswith("-m robusthunt doe")]
    assert doe_calls == (["-m robusthunt doe --out data/results/doe-0123456789abcdef.parquet --resume"]
                         if searched else [])
