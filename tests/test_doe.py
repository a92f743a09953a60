"""The design search (robusthunt.search.doe, Section 2.3 / Fig. 2) on small N.

The robustness indices use few samples here (``SMALL``: 24 perturbations, 6 conicities)
so that the whole file runs in well under a minute of compute; the logic is the same.
"""
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest

from robusthunt import cli, paths
from robusthunt.analysis import models
from robusthunt.analysis.indices import IndexSettings, robust_indices
from robusthunt.analysis.thresholds import load_thresholds
from robusthunt.model import eigen, units
from robusthunt.search import doe, searchsetup

SMALL = IndexSettings(n_par=24, n_conicities=6)
SMALL_TOML = """
[std_par]
n_samples = 24
relative_range = 0.20
seed = 20230101
ddof = 1
[std_lambda]
conicity_min = 0.05
conicity_max = 0.30
n_conicities = 6
ddof = 1
"""
# Table 2 of the paper, typed in here (independent of robusthunt/data/paper/design_space.csv)
LOWER = np.array([10, 3, 300, 10, 5, 5], float)
UPPER = np.array([100, 15, 5000, 50, 25, 25], float)
ORDER = ("zeta_low", "zeta_norm", "std_lambda", "std_par")


def small_run(**kw):
    kw.setdefault("progress", False)
    kw.setdefault("settings", SMALL)
    return doe.run(**kw)


@pytest.fixture(scope="module")
def full_indices():
    """Every index of 24 random designs, computed without filtering (robust_indices)."""
    designs = searchsetup.sample(24, 11)
    return designs, robust_indices(designs, settings=SMALL)


@pytest.fixture(scope="module")
def cutting_thresholds(full_indices):
    """Ranges that cut at every stage: each index keeps about its best 70 % (from the
    unfiltered values), so that designs fail at each of the four stages."""
    _, ri = full_indices
    q = {k: float(np.nanquantile(ri[k], 0.7)) for k in ORDER}
    return {"zeta_low": (-1.0, q["zeta_low"]), "zeta_norm": (-1.0, q["zeta_norm"]),
            "std_lambda": (-math.inf, q["std_lambda"]), "std_par": (-math.inf, q["std_par"])}


# ------------------------------------------------------------------ sampling

def test_random_sample_is_the_seeded_uniform_draw_scaled_to_table2():
    d = searchsetup.sample(50, 2023)
    expected = LOWER + np.random.default_rng(2023).uniform(size=(50, 6)) * (UPPER - LOWER)
    np.testing.assert_allclose(d, expected, rtol=1e-15)
    assert not np.array_equal(d, searchsetup.sample(50, 2024))


def test_lhs_has_one_point_per_stratum_and_sobol_stays_in_the_box():
    n = 20
    d = searchsetup.sample(n, 5, method="lhs")
    u = (d - LOWER) / (UPPER - LOWER)
    for p in range(6):  # a Latin hypercube: each of the n strata of each axis holds one point
        assert sorted(np.floor(u[:, p] * n).astype(int)) == list(range(n))
    s = searchsetup.sample(n, 5, method="sobol")
    assert s.shape == (n, 6) and np.all(s >= LOWER) and np.all(s <= UPPER)
    assert not np.allclose(s, d)


@pytest.mark.parametrize("kw, field", [({"method": "grid"}, "method"), ({"n": 0}, "n_sets"), ({"seed": -1}, "seed")])
def test_bad_sampling_arguments_name_the_field(kw, field):
    args = {"n": 5, "seed": 1, "method": "random", **kw}
    with pytest.raises(doe.DoeError, match=field):
        searchsetup.sample(**args)


# ------------------------------------------------------------------ the filter

def first_failure(values: dict, thresholds, order):
    for name in order:
        if not thresholds[name].passes([values[name]])[0]:
            return name
    return ""


def test_sequential_filter_skips_exactly_what_fig2_skips(full_indices, cutting_thresholds):
    designs, ri = full_indices
    setup = searchsetup.make_setup(len(designs), 11, thresholds=cutting_thresholds, settings=SMALL)
    th = setup.thresholds
    df = doe.filter_designs(designs, setup)
    stages_hit = set()
    for i in range(len(designs)):
        row, full = df.iloc[i], ri.iloc[i].to_dict()
        fail = first_failure(full, th, ORDER)
        stages_hit.add(fail)
        assert row["failed_at"] == fail
        assert bool(row["passed"]) == (fail == "")
        reached = ORDER[:ORDER.index(fail) + 1] if fail else ORDER
        for name in ORDER:
            if name not in reached:
                assert math.isnan(row[name]), (i, name)
            elif name == "std_par" and row["std_par_n"] < SMALL.n_par:
                # stopped early: a lower bound that already exceeds the threshold
                assert th["std_par"].max < row["std_par"] <= full["std_par"]
            else:
                assert row[name] == full[name], (i, name)
        assert pd.isna(row["std_par_n"]) == ("std_par" not in reached)
    assert stages_hit == {"", *ORDER}, f"the thresholds should cut at every stage, got {stages_hit}"


def test_pass_set_is_the_same_whatever_the_order(cutting_thresholds):
    orders = [ORDER, tuple(reversed(ORDER)), ("std_par", "zeta_low", "std_lambda", "zeta_norm")]
    runs = [small_run(n_sets=30, seed=4, thresholds=cutting_thresholds, order=o, chunk_size=30) for o in orders]
    ref = runs[0]
    assert 0 < ref["passed"].sum() < len(ref)
    for o, df in zip(orders[1:], runs[1:]):
        assert df["passed"].tolist() == ref["passed"].tolist(), o
        both = df["passed"].to_numpy()
        for name in ORDER:  # passing designs have every index, identical in every order
            np.testing.assert_array_equal(df.loc[both, name].to_numpy(), ref.loc[both, name].to_numpy())
    rev = runs[1]  # reversed: std_par first, so every design has it
    assert rev["std_par"].notna().all()


def test_results_table_columns_and_metadata(tmp_path):
    out = tmp_path / "doe.parquet"
    df = small_run(n_sets=12, seed=3, out=out, chunk_size=5)
    assert list(df.columns) == list(doe.COLUMNS)
    assert df["design_id"].tolist() == list(range(12))
    loaded, cfg = doe.load_results(out)
    pd.testing.assert_frame_equal(loaded, df)
    assert cfg["n_sets"] == 12 and cfg["seed"] == 3 and cfg["method"] == "random"
    assert cfg["order"] == list(ORDER)
    assert cfg["vehicle"]["m_c"] == models.load().vehicle.m_c and cfg["eigen_solver"] == eigen.DEFAULT_SOLVER
    assert cfg["provenance"]["vehicle_sha256"] == models.load().vehicle.sha256   # provenance, not keyed
    assert cfg["thresholds"]["std_par"][3] == load_thresholds()["std_par"].max
    assert cfg["index_settings"]["n_par"] == 24
    import robusthunt
    assert cfg["provenance"]["package_version"] == robusthunt.__version__
    assert not doe.run_dir_for(out).exists(), "chunks are removed once the results file is written"
    np.testing.assert_array_equal(df[list(units.DESIGN_COLUMNS)].to_numpy(), searchsetup.sample(12, 3))


# ------------------------------------------------------------------ same results everywhere

def _threads_available() -> int:
    import os

    import numba
    return min(numba.config.NUMBA_NUM_THREADS, os.cpu_count() or 1)


@pytest.mark.skipif(_threads_available() < 2, reason="fewer than 2 threads on this machine: 1 vs 2 threads "
                    "would compare 1 thread with 1 thread (numba.config.NUMBA_NUM_THREADS, os.cpu_count())")
def test_one_and_two_threads_give_identical_results():
    import numba
    before = numba.get_num_threads()
    try:
        a = small_run(n_sets=16, seed=8, workers=1, chunk_size=16)
        b = small_run(n_sets=16, seed=8, workers=2, chunk_size=5)
    finally:
        numba.set_num_threads(before)
    pd.testing.assert_frame_equal(a, b, check_exact=True)


def test_dask_local_cluster_gives_identical_results():
    from dask.distributed import LocalCluster
    local = small_run(n_sets=12, seed=9, chunk_size=4)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        remote = small_run(n_sets=12, seed=9, chunk_size=4, scheduler=cluster.scheduler_address)
    pd.testing.assert_frame_equal(local, remote, check_exact=True)
    # --dask local: a LocalCluster of worker processes started by the run itself
    spawned = small_run(n_sets=12, seed=9, chunk_size=4, dask_local=True, workers=1)
    pd.testing.assert_frame_equal(local, spawned, check_exact=True)


# ------------------------------------------------------------------ long runs are safe

KILL_TOML = SMALL_TOML.replace("n_samples = 24", "n_samples = 300")  # slower chunks: time to kill


def cli_doe(out, *extra):
    return [sys.executable, "-m", "robusthunt", "doe", "--n-sets", "60", "--seed", "5", "--out", str(out),
            "--chunk-size", "4", "--no-progress", "--index-settings", str(out.parent / "small.toml"), *extra]


def test_resume_after_a_real_kill_gives_identical_results(tmp_path):
    out = tmp_path / "killed" / "doe.parquet"
    out.parent.mkdir()
    (out.parent / "small.toml").write_text(KILL_TOML)
    run_dir = doe.run_dir_for(out)
    proc = subprocess.Popen(cli_doe(out), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=paths.ROOT)
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None and not list(run_dir.glob("chunk-*.parquet")):
        time.sleep(0.02)
    assert proc.poll() is None, f"the run ended before it could be killed: {proc.stderr.read().decode()[-500:]}"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    chunks = list(run_dir.glob("chunk-*.parquet"))
    assert 1 <= len(chunks) < 15 and not out.exists()
    # without --resume the unfinished run is refused
    r = subprocess.run(cli_doe(out), capture_output=True, text=True, cwd=paths.ROOT)
    assert r.returncode == 2 and "--resume" in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run(cli_doe(out, "--resume"), capture_output=True, text=True, cwd=paths.ROOT)
    assert r.returncode == 0, r.stderr[-1000:]
    resumed, cfg = doe.load_results(out)
    assert cfg["run"]["chunks_resumed"] >= len(chunks)
    # the same search, never interrupted
    (tmp_path / "whole").mkdir()
    (tmp_path / "whole" / "small.toml").write_text(KILL_TOML)
    whole_out = tmp_path / "whole" / "doe.parquet"
    r = subprocess.run(cli_doe(whole_out), capture_output=True, text=True, cwd=paths.ROOT)
    assert r.returncode == 0, r.stderr[-1000:]
    whole, cfg2 = doe.load_results(whole_out)
    pd.testing.assert_frame_equal(resumed, whole, check_exact=True)
    assert {k: v for k, v in cfg.items() if k != "run"} == {k: v for k, v in cfg2.items() if k != "run"}


def unfinished_run(tmp_path, **kw):
    """A run directory with every chunk written but no results file (as if killed at the end)."""
    out = tmp_path / "doe.parquet"
    args = dict(n_sets=9, seed=2, out=out, chunk_size=3, keep_chunks=True, **kw)
    small_run(**args)
    out.unlink()
    return out, args


def test_resume_with_another_configuration_is_refused(tmp_path):
    out, args = unfinished_run(tmp_path)
    with pytest.raises(doe.ConfigMismatchError, match=r"seed: stored 2 vs now 3"):
        small_run(**{**args, "seed": 3, "resume": True})
    with pytest.raises(doe.ConfigMismatchError, match=r"thresholds\.zeta_norm"):
        small_run(**{**args, "thresholds": {"zeta_norm": (-0.3, -0.1)}, "resume": True})
    with pytest.raises(doe.ConfigMismatchError, match="order"):
        small_run(**{**args, "order": list(reversed(ORDER)), "resume": True})
    with pytest.raises(doe.ConfigMismatchError, match="index_settings"):
        small_run(**{**args, "settings": IndexSettings(n_par=25, n_conicities=6), "resume": True})
    with pytest.raises(doe.DoeError, match="--resume"):
        small_run(**args)  # no resume: the earlier run is not overwritten
    assert len(list(doe.run_dir_for(out).glob("chunk-*.parquet"))) == 3
    # the same configuration resumes (nothing left to compute) and equals a fresh run
    resumed = small_run(**{**args, "resume": True, "keep_chunks": False})
    fresh = small_run(n_sets=9, seed=2, chunk_size=3)
    pd.testing.assert_frame_equal(resumed, fresh, check_exact=True)
    # a finished results file is checked as well
    with pytest.raises(doe.ConfigMismatchError, match="n_sets"):
        small_run(n_sets=10, seed=2, out=out, chunk_size=3, resume=True)


def test_corrupt_chunk_gives_a_clear_error_and_is_not_deleted(tmp_path):
    out, args = unfinished_run(tmp_path)
    chunks = sorted(doe.run_dir_for(out).glob("chunk-*.parquet"))
    chunks[1].write_bytes(b"not a parquet file")
    with pytest.raises(doe.CorruptFileError, match=chunks[1].name):
        small_run(**{**args, "resume": True})
    assert sorted(doe.run_dir_for(out).glob("chunk-*.parquet")) == chunks
    assert chunks[1].read_bytes() == b"not a parquet file"


def test_corrupt_or_foreign_results_file_gives_a_clear_error(tmp_path):
    bad = tmp_path / "bad.parquet"
    bad.write_bytes(b"\x00" * 100)
    with pytest.raises(doe.CorruptFileError, match="bad.parquet"):
        doe.load_results(bad)
    foreign = tmp_path / "foreign.parquet"
    pd.DataFrame({"a": [1]}).to_parquet(foreign)
    with pytest.raises(doe.CorruptFileError, match="foreign.parquet.*robusthunt"):
        doe.load_results(foreign)
    assert cli.main(["stats", str(bad)]) == 2


# ------------------------------------------------------------------ thresholds and CLI

def test_upside_down_threshold_override_is_refused(capsys):
    with pytest.raises(doe.DoeError, match="zeta_norm.*upside down"):
        doe.run(n_sets=5, thresholds={"zeta_norm": (-0.15, -0.25)}, progress=False)
    with pytest.raises(doe.DoeError, match="unknown index"):
        doe.run(n_sets=5, thresholds={"zeta_max": (0, 1)}, progress=False)
    assert cli.main(["doe", "--n-sets", "5", "--threshold", "zeta_norm=-0.15,-0.25"]) == 2
    err = capsys.readouterr().err
    assert "upside down" in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("argv, word", [
    (["doe", "--n-sets", "0"], "positive"),
    (["doe", "--threshold", "zeta_norm=abc,1"], "not a number"),
    (["doe", "--threshold", "zeta_norm"], "INDEX=MIN,MAX"),
    (["doe", "--order", "zeta_low,zeta_norm"], "order"),
    (["doe", "--method", "grid"], "method"),
    (["doe", "--scheduler", "tcp://x:1", "--dask", "local"], "not allowed"),
    (["doe", "--solver", "magma"], "invalid choice"),
])
def test_bad_doe_arguments_exit_2_with_one_line(argv, word, capsys):
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert word in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_solver_option_is_recorded_and_gives_the_lapack_verdicts(tmp_path, capsys):
    from robusthunt.search.rundir import load_results
    runs = {}
    for solver in ("lapack", "hqr"):
        out = tmp_path / f"{solver}.parquet"
        argv = ["doe", "--n-sets", "12", "--seed", "3", "--out", str(out), "--no-progress", "--solver", solver]
        assert cli.main(argv) == 0
        runs[solver] = load_results(out)
    (a, ca), (b, cb) = runs["lapack"], runs["hqr"]
    assert ca["eigen_solver"] == "lapack" and cb["eigen_solver"] == "hqr"   # the solver is always keyed
    assert searchsetup.search_key(ca) != searchsetup.search_key(cb)
    assert np.array_equal(a["passed"], b["passed"]) and np.array_equal(a["failed_at"], b["failed_at"])
    for c in searchsetup.INDEX_COLUMNS:
        assert np.allclose(a[c], b[c], rtol=0, atol=1e-10, equal_nan=True)


def test_threshold_parsing_accepts_open_bounds():
    from robusthunt.cli.search import parse_threshold
    assert parse_threshold("std_par=,0.035") == ("std_par", (-math.inf, 0.035))
    assert parse_threshold("zeta_low=-0.4,") == ("zeta_low", (-0.4, math.inf))


def test_stats_command_prints_stages_conditions_and_paper_counts(tmp_path, capsys):
    out = tmp_path / "doe.parquet"
    df = small_run(n_sets=10, seed=1, out=out, chunk_size=10)
    assert cli.main(["stats", str(out)]) == 0
    text = capsys.readouterr().out
    paper = pd.read_csv(paths.PAPER_COUNTS, comment="#")
    for c in paper["count"]:
        assert f" {c} " in text
    assert "First Condition" in text and "std_lambda" in text
    assert f"{int(df['passed'].sum())} passing designs" in text


# ------------------------------------------------------------------ counting, from a hand-made table

def hand_table():
    rows = [  # zeta_low, zeta_norm, std_lambda, std_par, failed_at
        (-0.30, -0.20, 0.050, 0.030, ""),           # passes; conditions 1, 2, 3
        (-0.26, -0.16, 0.100, 0.040, ""),           # passes; condition 1
        (-0.10, -0.20, 0.055, 0.035, ""),           # passes; conditions 2, 3 (edges count)
        (-0.30, -0.10, np.nan, np.nan, "zeta_norm"),  # fails: conditions do not apply
        (-0.30, -0.20, 0.050, 0.050, "std_par"),
    ]
    df = pd.DataFrame(rows, columns=["zeta_low", "zeta_norm", "std_lambda", "std_par", "failed_at"])
    df["passed"] = df["failed_at"] == ""
    return df


def test_condition_counts_from_a_hand_made_table():
    res = doe.condition_results(hand_table())
    assert res["count"].tolist() == [2, 2, 2]
    assert res["index"].tolist() == ["zeta_low", "std_par", "std_lambda"]


def test_stage_counts_from_a_hand_made_table():
    s = doe.stage_counts(hand_table())
    assert s["reached"].tolist() == [5, 5, 4, 4]
    assert s["passed"].tolist() == [5, 4, 4, 3]
