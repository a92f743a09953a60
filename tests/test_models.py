"""The named models as explicit objects (robusthunt.analysis.models.Setup): two models in one process.

There is no "model in use": each computation is given its model.  The handbook and the
identified models are evaluated alternately in one process (so that any cache or module
state left by one would show in the other), and each one's numbers are compared with an
independent reference: a fresh subprocess that computes with that model alone, through the
command line (the only place besides the notebooks' parameters where a model is named).
"""
from __future__ import annotations

import ast
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import robusthunt as rh
from robusthunt import paths
from robusthunt.analysis import indices, models, table3
from robusthunt.analysis.thresholds import load_thresholds
from robusthunt.cli import main
from robusthunt.model import stability
from robusthunt.names import INDEX_NAMES
from robusthunt.search import doe, searchsetup

PACKAGE = Path(rh.__file__).resolve().parent
DATA = Path(__file__).parent / "data"
SET = "s1"


def _cli(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    clean = {k: v for k, v in os.environ.items() if k != models.ENVIRONMENT}
    return subprocess.run([sys.executable, "-m", "robusthunt", *args], env={**clean, **(env or {})},
                          capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def reference() -> dict[str, dict[str, float]]:
    """Model name -> the Table 3 indices of s1, each from a fresh process computing with that model only.

    The handbook model is chosen there by ``$ROBUSTHUNT_MODEL``, the identified one by ``--model``,
    the physical one as the default (neither).
    """
    out = {}
    for name, args, env in (("handbook", (), {models.ENVIRONMENT: "handbook"}),
                            ("identified", ("--model", "identified"), None),
                            ("physical", (), None)):
        res = _cli(*args, "evaluate", "--set", SET, "--json", env=env)
        assert res.returncode == 0, res.stderr
        out[name] = json.loads(res.stdout)["indices"]
    return out


def _numbers(setup: models.Setup, design: np.ndarray) -> dict[str, float]:
    """The indices of one design with ``setup`` by three routes: the indices, Table 3, the search."""
    ind = indices.robust_indices(design, setup).iloc[0]
    tab = table3.compute(setup=setup).loc[SET]
    search = searchsetup.make_setup(n_sets=1, seed=0, thresholds={i: (-np.inf, np.inf) for i in INDEX_NAMES},
                                    setup=setup)
    filt = doe.filter_designs(design[None, :], search).iloc[0]
    for i in INDEX_NAMES:
        assert tab[i] == ind[i] and filt[i] == ind[i], i
    cond = load_thresholds()["zeta_norm"]
    zeta = stability.hunting_zeta(design, cond.speed_kmh, cond.conicity, setup=setup)
    assert zeta == ind["zeta_norm"]
    return {i: float(ind[i]) for i in INDEX_NAMES}


def test_handbook_and_identified_alternately_each_get_their_own_numbers(reference):
    design = table3.design_of(SET)
    got = {"handbook": [], "identified": []}
    for name in ("handbook", "identified", "handbook", "identified", "handbook"):
        got[name].append(_numbers(models.load(name), design))
    for name, runs in got.items():
        for run in runs:
            assert run == reference[name], name
    # the two models differ clearly, so the comparison above can fail
    assert abs(reference["handbook"]["zeta_norm"] - reference["identified"]["zeta_norm"]) > 1e-3
    # and each agrees with its own stored reference: the handbook regression table of commit
    # b7bdee2, the indices the identification predicted for its chosen model
    hand = pd.read_csv(DATA / "handbook_table3.csv", comment="#").set_index("set").loc[SET]
    np.testing.assert_allclose([reference["handbook"][i] for i in INDEX_NAMES], [float(hand[i]) for i in INDEX_NAMES],
                               rtol=0, atol=1e-11)      # that table is LAPACK's on another CPU; ours is HQR's
    ident = json.loads(paths.IDENTIFICATION.read_text(encoding="utf-8"))["predicted"][0]
    np.testing.assert_allclose([reference["identified"][i] for i in INDEX_NAMES], ident, rtol=0, atol=1e-12)


def test_a_setup_is_a_value_and_a_cache_key():
    a, b = models.load("handbook"), models.load("handbook")
    assert a is not b and a == b and hash(a) == hash(b)
    ident = models.load("identified")
    assert ident != a and len({a, b, ident}) == 2
    fewer = ident.replace(settings=indices.IndexSettings(n_par=20))
    assert fewer != ident and fewer.name == ident.name
    # the search key follows the model's values, not a module state
    keys = {n: searchsetup.make_setup(n_sets=10, seed=1, setup=models.load(n)).key() for n in models.names()}
    assert keys["handbook"] != keys["identified"]
    assert searchsetup.make_setup(n_sets=10, seed=1).key() == keys[models.DEFAULT]


def test_the_default_is_the_physical_model_read_from_its_files():
    assert models.DEFAULT == "physical" and models.names() == tuple(paths.MODELS)
    s = models.load()
    assert s.name == "physical" and s.vehicle == rh.load_vehicle(paths.PHYSICAL / "vehicle.toml")
    assert models.load("identified").vehicle.carbody_inertias_exchanged == 1
    assert models.load("handbook").vehicle.b_yd == pytest.approx(1.35)
    assert models.other("identified") == "handbook" and models.other("handbook") == "physical"


def test_unknown_model_is_refused():
    with pytest.raises(models.ModelError, match="unknown model 'nope'.*identified"):
        models.load("nope")


def test_environment_variable_is_read_only_by_the_command_line(reference, monkeypatch, capsys):
    # in this process: the CLI reads it ...
    monkeypatch.setenv(models.ENVIRONMENT, "handbook")
    assert main(["evaluate", "--set", SET, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["indices"] == reference["handbook"]
    assert main(["--model", "identified", "evaluate", "--set", SET, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["indices"] == reference["identified"]
    # ... the library does not: without a setup it computes with the default model
    assert indices.robust_indices(table3.design_of(SET)).iloc[0].to_dict() == reference[models.DEFAULT]
    monkeypatch.setenv(models.ENVIRONMENT, "nope")
    assert main(["evaluate", "--set", SET, "--json"]) == 2
    assert "$ROBUSTHUNT_MODEL: unknown model 'nope'" in capsys.readouterr().err


def test_notebook_parameter_becomes_a_setup_in_params_only():
    from robusthunt.paper import params
    assert params.model_setup({"model_name": "handbook"}) == models.load("handbook")
    assert params.model_setup({}) == models.load()


# ------------------------------------------------------------------ no module holds the model

def _modules() -> list[tuple[Path, ast.Module]]:
    return [(p, ast.parse(p.read_text(encoding="utf-8"))) for p in sorted(PACKAGE.rglob("*.py"))]


def test_the_model_selection_state_is_gone():
    for name in ("select_model", "using", "current", "_current", "load_model", "Model"):
        assert not hasattr(models, name), name
    assert not hasattr(stability, "clear_defaults") and not hasattr(doe, "_EVALUATORS")


def test_no_module_holds_or_rebinds_the_current_model():
    loaders = {"load", "load_vehicle", "load_hunting_rule", "load_index_settings", "resolve", "model_setup"}
    bad = []
    for path, tree in _modules():
        rel = path.relative_to(PACKAGE.parent).as_posix()
        for node in ast.walk(tree):
            if isinstance(node, ast.Global):
                bad.append(f"{rel}:{node.lineno}: global {', '.join(node.names)}")
            if isinstance(node, (ast.Assign, ast.AugAssign, ast.AnnAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                for t in targets:
                    for el in (t.elts if isinstance(t, ast.Tuple) else [t]):
                        if isinstance(el, ast.Attribute) and isinstance(el.value, ast.Name) and el.value.id == "paths":
                            bad.append(f"{rel}:{node.lineno}: rebinds paths.{el.attr}")
            if isinstance(node, ast.FunctionDef):
                cached = any("cache" in ast.unparse(d) for d in node.decorator_list)
                if cached and not (node.args.args or node.args.kwonlyargs or node.args.posonlyargs):
                    bad.append(f"{rel}:{node.lineno}: {node.name}() caches a value of no argument")
        for node in tree.body:  # module level: no model object loaded at import
            value = getattr(node, "value", None)
            if isinstance(node, (ast.Assign, ast.AnnAssign)) and isinstance(value, ast.Call):
                f = value.func
                name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
                if name in loaders:
                    bad.append(f"{rel}:{node.lineno}: module-level {ast.unparse(node)}")
            if isinstance(node, ast.If) and "environ" in ast.unparse(node.test):
                bad.append(f"{rel}:{node.lineno}: reads the environment at import")
    assert not bad, "\n".join(bad)


def test_model_names_are_read_only_at_the_edges():
    """``$ROBUSTHUNT_MODEL`` only in the command line; ``model_name`` only in the notebooks' parameters."""
    where = {"ENVIRONMENT": set(), "model_name": set()}
    for path, tree in _modules():
        rel = path.relative_to(PACKAGE).as_posix()
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr == "ENVIRONMENT":
                where["ENVIRONMENT"].add(rel)
            if isinstance(node, ast.Constant) and node.value in ("ROBUSTHUNT_MODEL", "model_name"):
                where["ENVIRONMENT" if node.value == "ROBUSTHUNT_MODEL" else "model_name"].add(rel)
    assert where["ENVIRONMENT"] <= {"analysis/models.py", "cli/main.py"} and "cli/main.py" in where["ENVIRONMENT"]
    assert where["model_name"] == {"paper/params.py"}


def test_handbook_record_is_readable():
    rec = models.handbook_record()
    assert rec["run"]["n_sets"] == 50000
    assert set(rec["counts"]) == {"first", "second", "third"}
