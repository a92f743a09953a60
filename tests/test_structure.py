"""The package's shape: no module over about 500 lines, no import cycle inside the package,
imports only downward through the layers of subpackages, every public name of before the
restructuring still importable."""
import ast
import importlib
import inspect
from pathlib import Path

import pandas as pd
import pytest

from robusthunt import paths
from robusthunt.errors import RobusthuntError

PACKAGE = Path(__file__).resolve().parent.parent / "robusthunt"
MAX_LINES = 500


def _modules() -> dict[str, Path]:
    out = {}
    for p in sorted(PACKAGE.rglob("*.py")):
        parts = p.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = p
    return out


def _imports(name: str, path: Path, known: set[str]) -> set[str]:
    """Package modules that ``name`` imports (at any level, function bodies included)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".")
            if node.level:
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            found.add(target)
            found |= {f"{target}.{a.name}" for a in node.names}
    return {m for m in found if m in known and m != name}


def test_no_module_is_over_about_500_lines():
    long = {n: len(p.read_text().splitlines()) for n, p in _modules().items()}
    assert not {n: k for n, k in long.items() if k > MAX_LINES}


def test_no_import_cycle_inside_the_package():
    mods = _modules()
    graph = {n: _imports(n, p, set(mods)) for n, p in mods.items()}
    # a package's __init__ importing its own submodules, and a submodule importing a sibling
    # through the package, are not cycles of logic; drop edges from a module to its parents
    graph = {n: {m for m in deps if not n.startswith(m + ".")} for n, deps in graph.items()}
    state: dict[str, int] = {}
    path: list[str] = []

    def visit(n):
        state[n] = 1
        path.append(n)
        for m in graph[n]:
            if state.get(m) == 1:
                raise AssertionError("import cycle: " + " -> ".join(path[path.index(m):] + [m]))
            if m not in state:
                visit(m)
        path.pop()
        state[n] = 2

    for n in graph:
        if n not in state:
            visit(n)


#: the layers, bottom up: a module may import its own subpackage and the layers below it only
#: ("top": the shared top-level modules paths, errors, names, store, datafiles); two
#: subpackages of one rank (identification and beyond; artefacts and forensics) do not import
#: each other.  The root package (the public facade), ``robusthunt.models`` (the facade's name for
#: robusthunt.analysis.models) and ``__main__`` import anything.
LAYERS = {"top": 0, "model": 1, "analysis": 2, "search": 3, "identification": 4, "beyond": 4,
          "artefacts": 5, "forensics": 5, "paper": 6, "cli": 7}
FACADE = {"robusthunt", "robusthunt.__main__", "robusthunt.models"}


def _layer(name: str, mods: dict[str, Path]) -> str:
    parts = name.split(".")
    if len(parts) == 2 and mods[name].name != "__init__.py":
        return "top"
    return parts[1]


def _upward_imports(mods: dict[str, Path]) -> list[str]:
    bad = []
    for n, p in mods.items():
        if n in FACADE:
            continue
        mine = _layer(n, mods)
        for m in _imports(n, p, set(mods)):
            if m in FACADE or n.startswith(m + "."):
                continue  # the root (only for robusthunt.__version__, see below) or a parent package
            theirs = _layer(m, mods)
            if theirs != mine and LAYERS[theirs] >= LAYERS[mine]:
                bad.append(f"{n} ({mine}) imports {m} ({theirs})")
        # from the root package only the version: everything else has a module of its own
        for node in ast.walk(ast.parse(p.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module is None and node.level == n.count(".") + (
                    p.name == "__init__.py"):
                bad += [f"{n} imports robusthunt.{a.name}" for a in node.names
                        if a.name != "__version__" and f"robusthunt.{a.name}" not in mods]
    return bad


def test_every_subpackage_has_a_layer_and_says_it():
    mods = _modules()
    for n, p in mods.items():
        if n not in FACADE:
            assert _layer(n, mods) in LAYERS, f"{n}: a subpackage without a layer in LAYERS"
        if p.name == "__init__.py" and n.count(".") == 1:
            doc = " ".join((ast.get_docstring(ast.parse(p.read_text(encoding="utf-8"))) or "").split())
            assert "Layer" in doc and "may import" in doc, f"{n}: the docstring names no layer"


def test_imports_go_only_down_the_layers():
    assert not _upward_imports(_modules())


S1 = [88.4, 5.92, 4009, 43.6, 6.67, 15.4]   # Table 3's s1 (kN/mm, kN s/m)
INDICES = {"zeta_low", "zeta_norm", "std_par", "std_lambda"}
DESIGN = {"kpx", "kpy", "csx", "csy", "kncsx", "kncsy"}


def _wheelset(f, yaw_stiffness):
    return f(1639, 822, 5e6, yaw_stiffness, 1.0e7, 0.7465, 0.43, 0.17)


def _indices_of_s1(f):
    df = f([S1])
    return len(df) == 1 and INDICES <= set(df.columns)


def _stages_of_three_rows(f):
    """Three search rows (failed at zeta_low, failed at std_par, passed): every stage is
    reached by no more designs than the one before, the first by all three."""
    t = f(pd.DataFrame({"failed_at": ["zeta_low", "std_par", ""], "passed": [False, False, True]}))
    return t["reached"].iloc[0] == 3 and list(t["reached"]) == sorted(t["reached"], reverse=True)


def _takes(*names):
    return lambda f: callable(f) and set(names) <= set(inspect.signature(f).parameters)


#: module, name, a small call of it (or a check of its kind) that must hold
PUBLIC = [
    ("robusthunt", "load_vehicle", lambda f: f(paths.model_files(paths.DEFAULT_MODEL)[0]).m_w > 0),
    ("robusthunt", "hunting_zeta", lambda f: -1 < float(f([S1], 350, 0.17)[0]) < 0),
    ("robusthunt", "robust_indices", _indices_of_s1),
    ("robusthunt", "critical_speed", lambda f: 20 < float(f(S1, 0.17)) < 800),
    ("robusthunt", "wheelset_critical_speed", lambda f: 0 < _wheelset(f, 1e6) < _wheelset(f, 1e7) < float("inf")),
    ("robusthunt.cli", "main", lambda f: f(["frobnicate"]) == 2),
    ("robusthunt.cli", "build_parser", lambda f: f().parse_args(["evaluate", "--set", "s1"]).set == "s1"),
    ("robusthunt.cli", "UsageError", lambda c: issubclass(c, RobusthuntError)),
    ("robusthunt.search.doe", "run", _takes("n_sets", "seed", "out", "resume")),
    ("robusthunt.search.doe", "check_order", lambda f: sorted(f(None)) == sorted(INDICES)),
    ("robusthunt.search.doe", "stage_counts", _stages_of_three_rows),
    ("robusthunt.search.doe", "condition_results", _takes("df")),
    ("robusthunt.search.doe", "condition_designs", _takes("df")),
    ("robusthunt.search.doe", "DoeError", lambda c: issubclass(c, RobusthuntError) and issubclass(c, ValueError)),
    ("robusthunt.search.doe", "load_results", _takes("path")),
    ("robusthunt.search.doe", "COLUMNS", lambda c: (DESIGN | INDICES | {"passed"}) <= set(c)),
]


@pytest.mark.parametrize("module,name,works", PUBLIC, ids=[f"{m}.{n}" for m, n, _ in PUBLIC])
def test_public_names_keep_working(module, name, works):
    """Each public name of before the restructuring is still importable from its module and does
    its job (a small call or a check of its kind), not merely present."""
    obj = getattr(importlib.import_module(module), name)
    assert works(obj), f"{module}.{name}"


def test_package_errors_share_one_base_and_stay_value_errors():
    from robusthunt import datafiles, errors
    from robusthunt.analysis import indices
    from robusthunt.model import modes, vehicle
    from robusthunt.paper import params
    from robusthunt.search import doe
    for cls in (vehicle.VehicleFileError, datafiles.DataFileError, indices.IndexSettingsError, modes.HuntingRuleError,
                doe.DoeError, doe.ConfigMismatchError, doe.CorruptFileError, params.ParameterError):
        assert issubclass(cls, errors.RobusthuntError) and issubclass(cls, ValueError), cls


def test_every_package_exception_derives_from_robusthunt_error():
    """Every exception class defined in robusthunt/ (found by parsing, not listed by hand)."""
    import ast

    from robusthunt import errors
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        module = "robusthunt." + ".".join(path.relative_to(PACKAGE).with_suffix("").parts).replace(".__init__", "")
        module = module.removesuffix(".__init__")
        for node in ast.parse(path.read_text(encoding="utf-8")).body:
            if isinstance(node, ast.ClassDef) and node.name.endswith(("Error", "Exception")):
                found.append(getattr(importlib.import_module(module), node.name))
    assert len(found) >= 19
    for cls in found:
        assert issubclass(cls, errors.RobusthuntError), cls


def test_side_command_lines_share_the_error_path():
    """Every command line lives in cli/ and reports through robusthunt.errors.run_command (the side
    commands through robusthunt.cli.errors.side_main, which calls it); no other module parses
    arguments or runs as ``__main__``."""
    commands = sorted(p.stem for p in (PACKAGE / "cli").glob("*.py") if 'if __name__ == "__main__"' in
                      p.read_text(encoding="utf-8"))
    assert commands == ["claims", "computed", "eigen_check", "outputs", "population", "readings", "readme", "rendered",
                        "rerun", "rule_derivation", "shipped"]
    for module in commands:
        text = (PACKAGE / "cli" / f"{module}.py").read_text(encoding="utf-8")
        assert "side_main(" in text and "ArgumentParser(" not in text and "except " not in text, module
    main_text = (PACKAGE / "cli" / "main.py").read_text(encoding="utf-8")
    assert "run_command(" in main_text and "except (ValueError, OSError)" not in main_text
    outside = [str(p.relative_to(PACKAGE)) for p in PACKAGE.rglob("*.py")
               if p.relative_to(PACKAGE).parts[0] not in ("cli", "__main__.py")
               and ("argparse" in p.read_text(encoding="utf-8")
                    or 'if __name__ == "__main__"' in p.read_text(encoding="utf-8"))]
    assert outside == []
