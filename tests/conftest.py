"""Shared fixtures: the default vehicle, rule and the published Table 3 (reference data); one
numba thread per test in a pytest-xdist worker (``make test`` runs ``-n 2``: the two workers
share the cores, instead of each starting a thread per core)."""
import os

import numba
import numpy as np
import pandas as pd
import pytest

import robusthunt
from robusthunt import paths
from robusthunt.model import units


@pytest.fixture(scope="session")
def vehicle():
    return robusthunt.models.load().vehicle


@pytest.fixture(scope="session")
def rule():
    return robusthunt.models.load().rule


@pytest.fixture(scope="session")
def table3():
    return pd.read_csv(paths.PAPER_TABLE3, comment="#")


@pytest.fixture(scope="session")
def table3_designs(table3):
    return table3[list(units.DESIGN_COLUMNS)].to_numpy(float)


@pytest.fixture(scope="session")
def random_designs():
    """Twelve designs drawn uniformly over Table 2 (independent of robusthunt.search.doe)."""
    lo = np.array([10, 3, 300, 10, 5, 5], float)
    hi = np.array([100, 15, 5000, 50, 25, 25], float)
    return lo + np.random.default_rng(7).random((12, 6)) * (hi - lo)


@pytest.fixture(autouse=True)
def _one_numba_thread_per_xdist_worker(request):
    """In an xdist worker every test starts with one numba thread (a test may set more itself,
    e.g. to compare thread counts; tests marked ``numba_threads`` start with numba's default)."""
    if "PYTEST_XDIST_WORKER" not in os.environ:
        yield
        return
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS if request.node.get_closest_marker("numba_threads")
                          else 1)
    yield


def pytest_configure(config):
    """Before the xdist workers start (in the controller of ``-n 2`` and more): compile the numba
    kernels once, in two processes side by side (``tests/numba_warmup.py``), so that the workers
    load them from numba's on-disk cache instead of both compiling the same kernels at once.
    ``ROBUSTHUNT_NO_WARMUP=1`` skips it; a failed warm-up only warns (the tests compile themselves)."""
    import subprocess
    import sys
    import time
    from pathlib import Path

    workers = getattr(config.option, "numprocesses", None)
    if (hasattr(config, "workerinput") or not isinstance(workers, int) or workers < 2
            or os.environ.get("ROBUSTHUNT_NO_WARMUP")):
        return
    script = Path(__file__).with_name("numba_warmup.py")
    env = {**os.environ, "NUMBA_NUM_THREADS": "1"}
    t = time.perf_counter()
    procs = [subprocess.Popen([sys.executable, str(script), str(part)], env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True) for part in (0, 1)]
    for p in procs:
        out, _ = p.communicate()
        if p.returncode != 0:
            print(f"warning: numba warm-up failed (the tests compile the kernels themselves):\n{out[-2000:]}")
    print(f"numba kernels compiled in {time.perf_counter() - t:.0f} s before the workers start")
