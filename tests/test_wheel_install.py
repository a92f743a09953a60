"""The package installs: its wheel, installed non-editable into a fresh venv, works outside the checkout.

The wheel is built from a copy of the sources, installed with ``pip install --no-deps`` into a
venv made in ``tmp_path``.  The venv gets the dependencies (numpy, scipy, numba, ...) from the
shared venv through a ``.pth`` file that lists that venv's site-packages: a folder listed in a
``.pth`` file is put on ``sys.path`` without its own ``.pth`` files being run, so the checkout's
editable finder (``__editable__.robusthunt-*.pth``) stays off and ``import robusthunt`` finds
the installed copy (checked).  From another folder it then loads every named model and computes
ζ_low and ζ_norm of s1 (Table 1's conditions, the default model): equal to the checkout's.
Only these two indices: they need one numba kernel, whose first compile in the fresh venv is
most of this test's time; the other indices use the same package data.
"""
import json
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from robusthunt import paths

#: run in the fresh venv and here: what the package reads from its data, and s1's two indices
FACTS = r'''
import dataclasses, json
import numpy as np
import robusthunt as rh
from robusthunt import paths
from robusthunt.analysis import table3, thresholds

def facts():
    t1 = thresholds.load_thresholds()
    s1 = table3.design_of("s1")
    out = {"file": rh.__file__, "package_data": str(paths.PACKAGE_DATA),
           "setups": {n: repr(dataclasses.replace(s, vehicle=s.vehicle.replace(source="", sha256="")))
                      for n in rh.models.names() for s in [rh.load(n)]},
           "default": rh.load().name, "s1": [float(x) for x in s1]}
    for name in ("zeta_low", "zeta_norm"):
        c = t1[name]
        out[name] = float(np.asarray(rh.hunting_zeta(s1, c.speed_kmh, c.conicity)).ravel()[0])
    return out
'''


def _checkout_facts() -> dict:
    namespace: dict = {}
    exec(FACTS, namespace)
    return namespace["facts"]()


def _run(args, cwd, **kw):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env.update(PYTHONNOUSERSITE="1", NUMBA_NUM_THREADS=env.get("NUMBA_NUM_THREADS", "1"))
    r = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=1500, **kw)
    assert r.returncode == 0, f"{' '.join(map(str, args))} failed:\n{r.stdout}\n{r.stderr}"
    return r.stdout


def test_wheel_installs_and_computes_s1_like_the_checkout(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy2(paths.ROOT / name, src / name)
    shutil.copytree(paths.ROOT / "robusthunt", src / "robusthunt",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.nbi", "*.nbc"))
    dist = tmp_path / "dist"
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(dist), str(src)],
         cwd=tmp_path)
    wheel = next(dist.glob("robusthunt-*.whl"))

    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)], cwd=tmp_path)
    python = venv / "bin" / "python"
    fresh_site = Path(_run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                           cwd=tmp_path).strip())
    (fresh_site / "shared-venv.pth").write_text(sysconfig.get_paths()["purelib"] + "\n", encoding="utf-8")
    # pip itself comes from the shared venv (the .pth); it installs into the fresh venv's prefix
    _run([str(python), "-m", "pip", "install", "--no-deps", "--no-index", "-q", str(wheel)], cwd=tmp_path)

    work = tmp_path / "elsewhere"
    work.mkdir()
    out = _run([str(python), "-c", FACTS + "\nprint(json.dumps(facts()))"], cwd=work)
    theirs = json.loads(out.strip().splitlines()[-1])

    assert Path(theirs["file"]).resolve().is_relative_to(venv.resolve()), theirs["file"]
    assert Path(theirs["package_data"]).resolve().is_relative_to(fresh_site.resolve())
    assert not (Path(theirs["file"]).parent.parent / "data").exists()      # no checkout beside it
    ours = _checkout_facts()
    assert Path(ours["file"]).resolve().is_relative_to(paths.ROOT)
    assert theirs["default"] == ours["default"] == paths.DEFAULT_MODEL
    assert theirs["setups"] == ours["setups"] and set(ours["setups"]) == set(paths.MODELS)
    assert theirs["s1"] == ours["s1"]
    assert theirs["zeta_low"] == ours["zeta_low"] and theirs["zeta_norm"] == ours["zeta_norm"]
