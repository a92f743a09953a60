"""Packaging: the core imports no optional dependency, the console script, the extras."""
import json
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from robusthunt import paths

# Optional dependencies (extras paper, dask, docs, test, beyond) that importing the core
# must not pull in: they are needed only by the notebooks, Dask runs, docs and tests.
OPTIONAL = ("papermill", "jupytext", "nbformat", "nbconvert", "ipykernel", "IPython", "dask", "distributed",
            "pytest", "sphinx", "myst_nb", "SALib", "pymoo")


def test_core_import_pulls_in_no_optional_dependency():
    code = ("import json, sys; import robusthunt, robusthunt.search.doe, robusthunt.model.stability, "
            "robusthunt.analysis.indices, "
            "robusthunt.artefacts.shipped, robusthunt.artefacts.rendered, robusthunt.cli.shipped; "
            f"print(json.dumps(sorted({{m.split('.')[0] for m in sys.modules}} & set({list(OPTIONAL)!r}))))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout.strip().splitlines()[-1]) == []


def _script():
    exe = Path(sys.executable).parent / "robusthunt"
    if not exe.exists():
        pytest.skip(f"console script {exe} not installed (run `make venv`)")
    return exe


def test_console_script_help_matches_python_m():
    a = subprocess.run([str(_script()), "--help"], capture_output=True, text=True, timeout=300)
    b = subprocess.run([sys.executable, "-m", "robusthunt", "--help"], capture_output=True, text=True, timeout=300)
    assert a.returncode == 0, a.stderr
    assert b.returncode == 0, b.stderr
    assert a.stdout == b.stdout
    assert "evaluate" in a.stdout


def test_pyproject_core_and_extras():
    meta = tomllib.loads((paths.ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    names = [d.split(">")[0].split("<")[0].split("[")[0].split("=")[0].strip().lower() for d in meta["dependencies"]]
    assert names == ["numpy", "scipy", "pandas", "pyarrow", "matplotlib", "numba", "tqdm"]
    assert any("<2.6" in d for d in meta["dependencies"] if d.startswith("numpy"))
    assert set(meta["optional-dependencies"]) >= {"paper", "dask", "docs", "test", "beyond", "build"}
    assert meta["scripts"]["robusthunt"] == "robusthunt.cli:main"


def test_lock_pins_every_extra_with_hashes():
    lock = (paths.ROOT / "environment.lock").read_text(encoding="utf-8")
    pinned = {line.split("==")[0].lower() for line in lock.splitlines() if "==" in line and not line.startswith(" ")}
    for name in ("numpy", "numba", "papermill", "dask", "distributed", "sphinx", "myst-nb", "pytest", "ruff",
                 "salib", "pymoo", "setuptools", "wheel"):
        assert name in pinned, name
    assert "--all-extras" in lock.splitlines()[1]
    assert lock.count("--hash=sha256:") >= len(pinned)
