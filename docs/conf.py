"""Sphinx configuration of the robusthunt documentation (`make docs`).

Pages are MyST Markdown; the executed notebooks docs/notebooks/NN_*.ipynb are shown as
committed (myst-nb, never re-executed); the API reference comes from the docstrings
(autodoc + napoleon, which reads both the NumPy and the Google sections the package uses).
"""
from pathlib import Path

import robusthunt

HERE = Path(__file__).resolve().parent

project = "robusthunt"
author = "robusthunt authors"
copyright = "2026, robusthunt authors"
release = version = robusthunt.__version__

extensions = [
    "myst_nb",             # MyST Markdown pages + .ipynb (brings myst_parser)
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",  # NumPy and Google docstring sections, no strict validation
    "sphinx.ext.mathjax",
]

# --- sources
exclude_patterns = [
    "_build",
    "**/.ipynb_checkpoints",
    "notebooks/*.html",       # nbconvert's copies (make paper)
    "notebooks/.*",           # papermill's unfinished runs (.NN_*.running.ipynb)
    "notebooks/.gitignore",
]
source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb"}

# --- MyST: $...$ and $$...$$ math, amsmath environments
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3

# --- notebooks: shown as committed, never executed here
nb_execution_mode = "off"
nb_merge_streams = True

# --- API reference
autodoc_member_order = "bysource"
autodoc_typehints = "signature"
autodoc_default_options = {"members": False}
napoleon_google_docstring = True
napoleon_numpy_docstring = True
napoleon_use_rtype = False

# --- HTML: Sphinx's default theme (alabaster), no extra package
html_theme = "alabaster"
html_title = f"robusthunt {release}"
html_static_path: list[str] = []


def _notebooks_toctree(app, docname, source):
    """notebooks.md lists docs/notebooks/NN_*.ipynb with a glob toctree; with none committed
    yet, an empty glob would be a warning (an error under -W), so the toctree is replaced
    by a sentence."""
    if docname != "notebooks":
        return
    if not sorted((HERE / "notebooks").glob("[0-9]*.ipynb")):
        start, end = "<!-- notebooks-toctree -->", "<!-- /notebooks-toctree -->"
        text = source[0]
        if start in text and end in text:
            source[0] = (text[:text.index(start)]
                         + "*No rendered notebook is in `docs/notebooks/` yet: run `make paper`, then `make docs`.*\n"
                         + text[text.index(end) + len(end):])


def setup(app):
    app.connect("source-read", _notebooks_toctree)
