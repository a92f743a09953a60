"""One calling convention: the model travels as ``setup``, never as a vehicle and a rule apart.

The rule, checked over the signature of every public callable of the package:

* the callables are found by walking every module of ``robusthunt`` (``pkgutil.walk_packages``)
  and taking each module attribute whose name has no leading underscore and that is *defined*
  in that module (``__module__`` is the module: re-exports are checked where they are defined),
  unwrapping decorators (``functools.lru_cache``, ...): functions, classes (their constructor
  signature) and the public methods, properties excluded, of those classes;
* a *vehicle parameter* is one named ``vehicle`` or annotated with ``Vehicle``; a *rule
  parameter* is one named ``rule`` or annotated with ``HuntingRule`` (so a rename cannot hide one);
* **no** such callable has a vehicle parameter together with a rule parameter;
* a callable with a vehicle parameter also has a parameter named ``setup``;
* the only exceptions are the constructors and loaders of :data:`EXCEPTIONS`, each with its
  reason: the model object itself and what is assembled from a vehicle before any model exists
  (loaders take a file: ``load_vehicle(path)``, and pass the rule as it stands).

A second test checks that the default model is loaded in one place only: no module but
``robusthunt/model/setup.py`` names ``DEFAULT_MODEL``/``DEFAULT`` to load a model or calls
``load()`` without a name, so :func:`robusthunt.model.setup.resolve` is the one fallback.
"""
import ast
import importlib
import inspect
import pkgutil
import re
from pathlib import Path

import robusthunt

PACKAGE = Path(robusthunt.__file__).resolve().parent

#: documented exceptions: constructors and loaders (qualified name -> why it takes a vehicle / rule)
EXCEPTIONS = {
    "robusthunt.model.setup.Setup": "the model object itself: its constructor takes the parts it holds",
    "robusthunt.model.statespace.SystemParts": "a constructor: the design-independent matrices of one vehicle",
    "robusthunt.model.statespace.system_parts": "a constructor of SystemParts from a vehicle (below the model "
                                                "object: the hunting rule plays no part in it)",
    "robusthunt.model.car.build_model": "a constructor: the car (coordinates, bodies, elements) of a vehicle",
    "robusthunt.model.car.vehicle_values": "a constructor: the symbol -> value table of a vehicle for the assembly",
}


def _public_callables():
    seen = set()
    for info in pkgutil.walk_packages(robusthunt.__path__, "robusthunt."):
        if info.name.endswith("__main__"):
            continue
        mod = importlib.import_module(info.name)
        for name, obj in vars(mod).items():
            if name.startswith("_") or not callable(obj):
                continue
            target = inspect.unwrap(obj)
            if getattr(target, "__module__", None) != mod.__name__ or not (inspect.isfunction(target)
                                                                          or inspect.isclass(target)):
                continue
            qual = f"{mod.__name__}.{name}"
            if qual in seen:
                continue
            seen.add(qual)
            yield qual, obj
            if inspect.isclass(target):
                for attr, member in vars(target).items():
                    if not attr.startswith("_") and inspect.isfunction(inspect.unwrap(member)):
                        yield f"{qual}.{attr}", member


def _parameters(obj) -> set[str]:
    """Parameter names, with ``vehicle`` / ``rule`` standing for any parameter annotated Vehicle / HuntingRule."""
    try:
        params = inspect.signature(obj).parameters
    except (TypeError, ValueError):
        return set()
    out = set()
    for name, p in params.items():
        note = str(p.annotation)
        out.add(name)
        if re.search(r"\bVehicle\b", note):
            out.add("vehicle")
        if re.search(r"\bHuntingRule\b", note):
            out.add("rule")
    return out


def test_the_walk_finds_the_compute_functions():
    found = dict(_public_callables())
    for name in ("robusthunt.model.stability.hunting_zeta", "robusthunt.model.stability.critical_speed",
                 "robusthunt.analysis.indices.robust_indices", "robusthunt.search.doe.run",
                 "robusthunt.search.population.picks", "robusthunt.analysis.indices.Evaluator"):
        assert name in found, name
    assert len(found) > 300


def test_no_public_function_takes_a_vehicle_and_a_rule_or_a_vehicle_without_setup():
    bad = []
    for qual, obj in _public_callables():
        params = _parameters(obj)
        if qual in EXCEPTIONS:
            continue
        if {"vehicle", "rule"} <= params:
            bad.append(f"{qual}: takes vehicle and rule (take setup)")
        elif "vehicle" in params and "setup" not in params:
            bad.append(f"{qual}: takes a vehicle without setup")
    assert not bad, "\n".join(bad)


def test_the_exceptions_are_still_needed():
    found = dict(_public_callables())
    for qual in EXCEPTIONS:
        assert qual in found and "vehicle" in _parameters(found[qual]), f"{qual}: no longer an exception"


def test_the_rule_catches_a_vehicle_rule_pair_and_a_renamed_vehicle():
    """The check above, applied to functions written the old way, fails them."""
    from robusthunt.model.modes import HuntingRule
    from robusthunt.model.vehicle import Vehicle

    def old(designs, speed_kmh, conicity, vehicle=None, rule=None):
        return designs

    def renamed(designs, v: Vehicle, r: HuntingRule | None = None):
        return designs

    assert {"vehicle", "rule"} <= _parameters(old)
    assert {"vehicle", "rule"} <= _parameters(renamed) and "setup" not in _parameters(renamed)


def test_the_default_model_is_loaded_in_one_place():
    """Only robusthunt/model/setup.py turns "no model" into the default model."""
    home = PACKAGE / "model" / "setup.py"
    pattern = re.compile(r"model_files\(\s*(paths\.)?DEFAULT_MODEL|\b(models|setup)\.load\(\s*\)"
                         r"|\bload\(\s*((models|setup)\.)?DEFAULT\s*\)|load_(vehicle|hunting_rule|index_settings)\(\s*\)")
    offenders = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if path == home:
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call):
                text = ast.unparse(node)
                if pattern.search(text):
                    offenders.append(f"{path.relative_to(PACKAGE)}:{node.lineno}: {text}")
    assert not offenders, "\n".join(offenders)
