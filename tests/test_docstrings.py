"""Every public function, method and class of the package has a numpydoc docstring (issue 14,
point 7), checked with numpydoc's own validator as python-control's docstring test does.

Public: a name without a leading ``_`` in the namespace of a public module (no part of the
module's name starts with ``_``), defined in that module (re-imports are checked where they are
defined). For each object :func:`problems` asks for

* a docstring with a one-line summary (numpydoc GL08, SS01);
* a ``Parameters`` section naming every parameter of the signature in the signature's order,
  each with a type and a description (PR01, PR02, PR03, PR04, PR07); ``self``/``cls`` are not
  named, ``*args``/``**kwargs`` are named with their stars. A class's parameters are those of
  its own ``__init__`` (a dataclass's fields); an inherited ``__init__`` (an exception's
  ``*args``) is documented where it is defined;
* a ``Returns`` section when the function returns something: a ``return`` with a value
  (numpydoc RT01) or a return annotation other than ``None``; a ``Yields`` section for a
  generator (YD01);
* no Google-style section lines (``Args:``, ``Returns:``, ...), no section numpydoc does not
  know (GL06) and none out of numpydoc's order (GL07).

Methods are checked like functions; a property needs its summary only.
"""
import importlib
import importlib.util
import inspect
import pkgutil
import re
import sys
import textwrap
import warnings

import pytest
from numpydoc.docscrape import get_doc_object
from numpydoc.validate import validate

import robusthunt

CHECKS = {"GL06", "GL07", "GL08", "SS01", "PR01", "PR02", "PR03", "PR04", "PR07", "RT01", "YD01"}
GOOGLE = re.compile(r"^\s*(Args|Arguments|Keyword Args|Kwargs|Parameters|Returns?|Yields?|Raises|"
                    r"Attributes|Examples?|Notes?|See Also|References|Warns|Warnings|"
                    r"Other Parameters)\s*:\s*$", re.M)

# modules whose docstrings are not yet numpydoc (issue 14, point 7): each is a strict xfail
# below, so that finishing one without removing it from this list fails the run
TODO: set[str] = set()


def public_modules() -> list[str]:
    names = ["robusthunt"]
    for info in pkgutil.walk_packages(robusthunt.__path__, "robusthunt."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return sorted(names)


def _plain(obj):
    """The Python function behind a numba dispatcher or an lru_cache wrapper."""
    obj = getattr(obj, "py_func", obj)
    return inspect.unwrap(obj)


def members(module) -> list[tuple[str, object]]:
    """``(qualified name, object)`` for the public functions, classes and methods of ``module``."""
    out = []
    for name, value in vars(module).items():
        if name.startswith("_") or getattr(value, "__module__", None) != module.__name__:
            continue
        if inspect.isclass(value):
            out.append((f"{module.__name__}.{name}", value))
            for attr, member in vars(value).items():
                if attr.startswith("_"):
                    continue
                if isinstance(member, (staticmethod, classmethod)):
                    member = member.__func__
                if isinstance(member, property) or inspect.isfunction(member):
                    out.append((f"{module.__name__}.{name}.{attr}", member))
        elif callable(value) and (inspect.isfunction(_plain(value))):
            out.append((f"{module.__name__}.{name}", _plain(value)))
    return out


def _own_init(cls) -> bool:
    init = cls.__dict__.get("__init__")
    return init is not None and getattr(init, "__module__", None) == cls.__module__


def _returns_by_annotation(func) -> bool:
    ann = inspect.signature(func, eval_str=False).return_annotation
    return ann not in (inspect.Signature.empty, None, "None", "NoReturn", "typing.NoReturn")


def problems(obj) -> list[str]:
    """What is missing from ``obj``'s docstring: numpydoc codes of :data:`CHECKS` and messages."""
    if isinstance(obj, property):
        doc = inspect.getdoc(obj) or ""
        if not doc.strip():
            return ["GL08 The object does not have a docstring"]
        return ["Google-style section line " + repr(m.group(0).strip())
                for m in GOOGLE.finditer(doc)]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = validate(get_doc_object(obj))
    found = [f"{code} {msg}" for code, msg in result["errors"] if code in CHECKS]
    if result["errors"] and any(code == "GL08" for code, _ in result["errors"]):
        return found
    found += [f"numpydoc: {w.message}" for w in caught if issubclass(w.category, UserWarning)]
    doc = inspect.getdoc(obj) or ""
    found += ["Google-style section line " + repr(m.group(0).strip()) for m in GOOGLE.finditer(doc)]
    if inspect.isclass(obj) and not _own_init(obj):
        # the signature is the base class's (an exception's *args): documented there
        found = [f for f in found if not f.startswith(("PR01", "PR02", "PR03"))]
    if inspect.isfunction(obj):
        parsed = get_doc_object(obj)
        if (not parsed["Returns"] and not parsed["Yields"] and _returns_by_annotation(obj)
                and not any(f.startswith("RT01") for f in found)):
            found.append("RT01 No Returns section found (the return annotation is not None)")
    return found


def module_problems(name: str) -> dict[str, list[str]]:
    module = importlib.import_module(name)
    out = {}
    for qualname, obj in members(module):
        found = problems(obj)
        if found:
            out[qualname] = found
    return out


def test_public_objects_are_found():
    """The walk sees the package: functions, dataclasses, numba kernels and methods."""
    names = {q for m in public_modules() for q, _ in members(importlib.import_module(m))}
    assert len(names) > 400
    for expected in ("robusthunt.model.vehicle.load_vehicle", "robusthunt.search.rundir.RunDirectory",
                     "robusthunt.model.batch_kernels.hunting_zeta_batch", "robusthunt.errors.RobusthuntError"):
        assert expected in names or any(n.startswith(expected) for n in names), expected
    assert "robusthunt.artefacts.shipped.RobusthuntError" not in names    # a re-import


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason="issue 14: docstrings to do"))
    if n in TODO else n for n in public_modules()])
def test_numpydoc_docstrings(name):
    found = module_problems(name)
    assert not found, "\n".join(f"{q}: {'; '.join(p)}" for q, p in found.items())


def test_todo_lists_only_modules():
    assert TODO <= set(public_modules())


# --- the checker itself, on a module written for the purpose

BROKEN = '''
from dataclasses import dataclass


def good(speed: float, *args, scale: int = 1, **kwargs) -> float:
    """Scale a speed.

    Parameters
    ----------
    speed : float
        Speed, m/s.
    *args
        Ignored.
    scale : int
        Factor.
    **kwargs
        Ignored.

    Returns
    -------
    float
        ``scale * speed``, m/s.
    """
    return scale * speed


def no_doc(x):
    return x


def missing_param(a: float, b: float) -> None:
    """Do nothing.

    Parameters
    ----------
    a : float
        First.
    """


def wrong_order(a: float, b: float) -> None:
    """Do nothing.

    Parameters
    ----------
    b : float
        Second.
    a : float
        First.
    """


def no_type(a) -> None:
    """Do nothing.

    Parameters
    ----------
    a
        First.
    """


def no_returns(a: float) -> float:
    """Return a.

    Parameters
    ----------
    a : float
        First.
    """
    return a


def annotated_only(a: float) -> float:
    """Raise, but promise a float.

    Parameters
    ----------
    a : float
        First.
    """
    raise NotImplementedError


def generator(n: int):
    """Count.

    Parameters
    ----------
    n : int
        How many.
    """
    yield from range(n)


def google(a: float) -> float:
    """Return a.

    Args:
        a: first.

    Returns:
        a.
    """
    return a


@dataclass
class Fields:
    """Two fields, one documented.

    Parameters
    ----------
    a : float
        First.
    """
    a: float
    b: float

    def method(self, c: float) -> float:
        """Add.

        Parameters
        ----------
        d : float
            Not a parameter.

        Returns
        -------
        float
            Sum.
        """
        return self.a + c


class Failure(ValueError):
    """An error: its parameters are ValueError's."""
'''


@pytest.fixture
def broken(tmp_path, monkeypatch):
    (tmp_path / "rh_broken_docs.py").write_text(textwrap.dedent(BROKEN), encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    spec = importlib.util.spec_from_file_location("rh_broken_docs", tmp_path / "rh_broken_docs.py")
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, "rh_broken_docs", module)
    spec.loader.exec_module(module)
    return {q.removeprefix("rh_broken_docs."): problems(o) for q, o in members(module)}


def _codes(found: list[str]) -> set[str]:
    return {f.split()[0] for f in found}


def test_checker_passes_a_complete_docstring(broken):
    assert broken["good"] == []
    assert broken["Failure"] == []      # inherited __init__: documented by ValueError


def test_checker_finds_each_missing_part(broken):
    assert _codes(broken["no_doc"]) == {"GL08"}
    assert _codes(broken["missing_param"]) == {"PR01"}
    assert "'b'" in broken["missing_param"][0]
    assert _codes(broken["wrong_order"]) == {"PR03"}
    assert _codes(broken["no_type"]) == {"PR04"}
    assert _codes(broken["no_returns"]) == {"RT01"}
    assert _codes(broken["annotated_only"]) == {"RT01"}
    assert _codes(broken["generator"]) == {"YD01"}
    assert "Google-style" in " ".join(broken["google"])
    assert "PR01" in _codes(broken["Fields"])               # field b
    assert _codes(broken["Fields.method"]) >= {"PR01", "PR02"}
