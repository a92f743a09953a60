"""The documentation site built once per test session (tests/test_docs.py, tests/test_docs_browser.py).

:func:`built_site` builds docs/ with Sphinx -W (warnings are errors), as `make docs` does,
once per session; each test module wraps it in a ``site`` fixture.
"""
import subprocess
import sys

import pytest

from robusthunt import paths

DOCS = paths.ROOT / "docs"


def build(src, out, *options: str):
    """sphinx-build -b html -W --keep-going [options] ``src`` into ``out``; the build must succeed."""
    r = subprocess.run([sys.executable, "-m", "sphinx", "-b", "html", "-W", "--keep-going", "-q", *options,
                        str(src), str(out)],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout + r.stderr
    return out


_BUILT: dict = {}


def built_site(tmp_path_factory):
    """The built site of docs/ (a folder of HTML), built on the first call of the session."""
    pytest.importorskip("sphinx")
    pytest.importorskip("myst_nb")
    if "html" not in _BUILT:
        _BUILT["html"] = build(DOCS, tmp_path_factory.mktemp("docs") / "html")
    return _BUILT["html"]
