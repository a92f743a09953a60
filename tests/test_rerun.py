"""The re-run of one notebook (``make run-notebook``, robusthunt.cli.rerun): it says what it will do
before any eigenvalue is solved, refuses a new paper-size search unless asked, reports a bad
parameter in one line, keeps its output folder out of git, and reads Table 3 from its cache."""
import shutil
import subprocess
import sys
import uuid

import pandas as pd
import pytest

from robusthunt import paths
from robusthunt.analysis import models, table3
from robusthunt.analysis.designspace import PAPER_N_SETS, PAPER_SEED
from robusthunt.artefacts import computed, shipped
from robusthunt.cli import rerun
from robusthunt.paper import cache
from robusthunt.paper import params as parameters


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "robusthunt.cli.rerun", *args], cwd=paths.ROOT,
                          capture_output=True, text=True, timeout=600)


@pytest.mark.parametrize("args, says", [(["-p", "zeta_low_max", "abc"], "must be a finite number"),
                                        (["-p", "zeta_lw_max", "-0.3"], "did you mean 'zeta_low_max'"),
                                        (["-p", "zeta_low_max", "0.10"], "-p allow_new_search True")])
def test_a_bad_parameter_is_one_line_without_traceback(args, says):
    r = run_cli("03_matching_rules", *args)
    assert r.returncode == 2, r.stdout + r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and says in lines[0] and "Traceback" not in r.stderr, r.stderr
    assert "design search:" not in r.stdout         # refused before any plan is carried out


def test_a_wider_threshold_is_refused_with_the_time_a_new_search_takes(tmp_path):
    r = run_cli("03_matching_rules", "-p", "zeta_low_max", "0.10", "-p", "results_dir", str(tmp_path))
    assert r.returncode == 2
    seconds, basis = cache.search_estimate(PAPER_N_SETS, models.DEFAULT)
    assert f"NEW search of {PAPER_N_SETS:,} designs (about {round(seconds / 60)} min, {basis})" in r.stderr
    assert not list(tmp_path.iterdir())              # nothing started


def test_the_readme_example_says_it_refilters_and_its_folder_is_ignored():
    out = paths.ROOT / f"rerun-test-{uuid.uuid4().hex[:8]}"
    try:
        r = run_cli("03_matching_rules", "--out", str(out), "-p", "zeta_low_max", "-0.30")
        assert r.returncode == 0, r.stderr
        assert r.stdout.startswith("design search: re-filters the stored search "
                                   f"doe-{shipped.paper_key()}.parquet"), r.stdout
        (out / "03_matching_rules.ipynb").write_text("{}", encoding="utf-8")     # what papermill writes
        status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all", str(out)], cwd=paths.ROOT,
                                capture_output=True, text=True, check=True)
        assert status.stdout == ""
    finally:
        shutil.rmtree(out, ignore_errors=True)


def test_an_output_folder_with_other_files_is_left_alone(tmp_path):
    (tmp_path / "mine.txt").write_text("x", encoding="utf-8")
    assert not rerun.mark_output(tmp_path) and not (tmp_path / ".gitignore").exists()
    assert rerun.mark_output(tmp_path / "new") and rerun.mark_output(tmp_path / "new")   # marked, again
    with pytest.raises(rerun.UsageError, match="the repository itself"):
        rerun.mark_output(paths.ROOT)


def test_plans_of_the_stored_search(tmp_path):
    default = models.load(models.DEFAULT)
    th = default.thresholds
    stored = cache.plan_search(PAPER_N_SETS, PAPER_SEED, th, setup=default)
    assert stored.action == cache.STORED and stored.path.name == f"doe-{shipped.paper_key()}.parquet"
    narrow = cache.plan_search(PAPER_N_SETS, PAPER_SEED, th.override({"zeta_low": (-0.40, -0.30)}), setup=default)
    assert narrow.action == cache.REFILTER and not narrow.needs_permission and "no eigenvalue" in narrow.message()
    wide = cache.plan_search(PAPER_N_SETS, PAPER_SEED, th.override({"zeta_low": (-0.40, 0.10)}), setup=default)
    assert wide.action == cache.NEW and wide.needs_permission and wide.estimate_s > 0
    small = cache.plan_search(600, PAPER_SEED, th.override({"zeta_low": (-0.40, 0.10)}), tmp_path, setup=default)
    assert small.action == cache.NEW and not small.needs_permission


def test_allow_new_search_lifts_the_guard_and_quick_needs_none():
    ns = rerun.namespace("03_matching_rules", {"zeta_low_max": 0.10})
    with pytest.raises(parameters.ParameterError, match="allow_new_search"):
        parameters.check_parameters(ns, "03_matching_rules")
    assert parameters.check_parameters({**ns, "allow_new_search": True}, "03_matching_rules")["allow_new_search"]
    assert parameters.check_parameters({**ns, "quick": True}, "03_matching_rules")["quick"]


def test_search_estimate_is_the_newest_measured_search_of_the_model_scaled():
    rows = [{"what": "paper-size search, physical model, HQR (x)", "seconds": 2000, "date": "2026-12-01"},
            {"what": "paper-size search, physical model, LAPACK", "seconds": 3000, "date": "2026-12-05"},
            {"what": "paper-size search, identified model", "seconds": 1000, "date": "2026-12-09"},
            {"what": "paper-size search projection, HQR", "seconds": 10, "date": "2026-12-10"}]
    seconds, basis = cache.search_estimate(PAPER_N_SETS // 2, "physical", rows)
    assert seconds == 1500 and "LAPACK" in basis and "2026-12-05" in basis
    assert cache.search_estimate(PAPER_N_SETS, "handbook", rows)[0] == 1000     # no own: the newest search
    assert cache.search_estimate(PAPER_N_SETS, "physical", rows[3:]) is None


def test_notebook_parameters_cell_is_read_with_the_injected_values():
    ns = rerun.namespace("03_matching_rules", {"zeta_low_max": -0.3})
    assert ns["zeta_low_max"] == -0.3 and ns["allow_new_search"] is False and ns["quick"] is False
    assert rerun.papermill_value("-0.30") == -0.3 and rerun.papermill_value("True") is True


def test_make_runs_the_check_before_papermill():
    r = subprocess.run(["make", "-n", "run-notebook", "NB=03_matching_rules", "OUT=x", "NB_ARGS=-p zeta_low_max -0.3"],
                       cwd=paths.ROOT, capture_output=True, text=True, check=True)
    lines = [line for line in r.stdout.splitlines() if "robusthunt.cli.rerun" in line or "papermill" in line]
    assert "robusthunt.cli.rerun 03_matching_rules --out x -p zeta_low_max -0.3" in lines[0]
    assert "papermill" in lines[1]


def test_table3_is_shipped_for_the_default_model(monkeypatch, tmp_path):
    """The README example reads Table 3; nothing computes it (table3.compute would raise)."""
    default = models.load(models.DEFAULT)
    monkeypatch.setattr(table3, "compute", lambda *a, **k: pytest.fail("Table 3 computed"))
    ours = cache.cached_table3(None, default, results_dir=tmp_path)     # an empty cache: a fresh clone
    assert list(ours.index) == [str(s) for s in table3.load_published()["set"]]
    key = computed.table_key("table3", {"sets": list(ours.index),
                                        "designs": table3.designs(table3.load_published()).tolist()}, default)
    assert computed.find("table3", key, tmp_path)[1] == "shipped"


def test_cached_table3_equals_a_fresh_computation(tmp_path, monkeypatch):
    published = table3.load_published().iloc[:1]
    fresh = table3.compute(published)
    first = cache.cached_table3(published, results_dir=tmp_path)
    monkeypatch.setattr(table3, "compute", lambda *a, **k: pytest.fail("computed twice"))
    again = cache.cached_table3(published, results_dir=tmp_path)
    pd.testing.assert_frame_equal(first, fresh, check_exact=True)
    pd.testing.assert_frame_equal(again, fresh, check_exact=True)
