"""Sphinx configuration of the robusthunt documentation (`make docs`).

Pages are MyST Markdown; the executed notebooks docs/notebooks/NN_*.ipynb are shown as
committed (myst-nb, never re-executed).  Generated at build time, never committed
(.gitignore):

* ``docs/api/<module>.md``: one API page per public module of the package (every
  ``robusthunt`` module found by :func:`pkgutil.walk_packages` whose name has no part
  starting with ``_``), autodoc + numpydoc; :func:`public_modules` is the list;
* ``docs/_generated/explorer.html`` and ``docs/_generated/static/plotly.min.js``: the design
  explorer (:mod:`robusthunt.artefacts.explorer`: every design of the shipped search that passes Table 1);
* MyST substitutions (``{{ name }}``) of values read from the data files, so that
  model.md states the values in force (:func:`data_substitutions`).
"""
from __future__ import annotations

import importlib
import inspect
import pkgutil
import tomllib
import warnings
from pathlib import Path

import robusthunt
from robusthunt import paths
from robusthunt.analysis.designspace import PAPER_N_SETS
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.artefacts import explorer

HERE = Path(__file__).resolve().parent
API_DIR = HERE / "api"
GENERATED = HERE / "_generated"

project = "robusthunt"
author = "robusthunt contributors"
copyright = "2026, robusthunt contributors"
release = version = robusthunt.__version__

extensions = [
    "myst_nb",             # MyST Markdown pages + .ipynb (brings myst_parser)
    "sphinx.ext.autodoc",
    "numpydoc",            # the Parameters / Returns / Raises sections of the docstrings
    "sphinx.ext.napoleon",  # Google sections only (napoleon_numpy_docstring = False), see below
    "sphinx.ext.mathjax",
    "sphinx-mathjax-offline",  # MathJax 3 copied into _static/mathjax: no CDN, works offline
]

# --- sources
exclude_patterns = [
    "_build",
    "_generated",
    "**/.ipynb_checkpoints",
    "notebooks/*.html",       # nbconvert's copies (make paper)
    "notebooks/.*",           # papermill's unfinished runs (.NN_*.running.ipynb)
    "notebooks/.gitignore",
]
source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb"}

# --- MyST: $...$ and $$...$$ math, amsmath environments, {{ substitutions }}
myst_enable_extensions = ["dollarmath", "amsmath", "substitution"]
myst_heading_anchors = 3

# --- notebooks: shown as committed, never executed here
nb_execution_mode = "off"
nb_merge_streams = True

# --- API reference (autodoc + numpydoc)
autodoc_member_order = "bysource"
autodoc_typehints = "signature"
numpydoc_show_class_members = False   # autodoc lists the members; no autosummary tables
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks: set[str] = set()  # parse, do not lint (ruff and the tests do that)
# napoleon for the docstrings still written with Google sections ("Args:", "Attributes:"):
# numpydoc cannot parse those, and robusthunt/paper/plots.py, most of them, cannot take the
# longer numpydoc form and stay under the 500-line limit (tests/test_structure.py).
napoleon_google_docstring = True
napoleon_numpy_docstring = False
napoleon_use_rtype = False
# numpydoc also reads the docstrings of third-party objects the package exposes (numba's
# dispatchers) and warns (a Python warning, not Sphinx's) about their Google sections
warnings.filterwarnings("ignore", message="Unknown section", category=UserWarning, module="numpydoc")

# --- HTML: the pydata theme
html_theme = "pydata_sphinx_theme"
html_title = f"robusthunt {release}"
html_static_path = ["_static", "_generated/static"]
html_favicon = "_static/favicon.svg"
html_context = {"default_mode": "light"}  # the theme's switch starts from a valid mode
#: pages whose content wants the width (the notebooks' tables, the explorer's plot): no right-hand
#: sidebar; their "on this page" contents move below the left one's navigation
#: (exact page names: a second wildcard pattern beside "**" would be a warning)
WIDE_PAGES = [*(f"notebooks/{p.stem}" for p in sorted((HERE / "notebooks").glob("[0-9]*.ipynb"))), "explorer"]
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "header_links_before_dropdown": 7,
    "secondary_sidebar_items": {"**": ["page-toc"], **{name: [] for name in WIDE_PAGES}},
}
templates_path = ["_templates"]
html_css_files = ["robusthunt.css"]   # docs/_static/robusthunt.css: code wraps, outputs scroll in their cell


def leaf_pages() -> list[str]:
    """The top-level pages without a toctree of their own (docs/*.md but the start page).

    Their "Section Navigation" (the theme's ``sidebar-nav-bs``, the current section's child
    pages) would be empty, so they get the site's navigation instead
    (``_templates/sidebar-site-nav.html``)."""
    return sorted(p.stem for p in HERE.glob("*.md") if p.stem != "index"
                  and "{toctree}" not in p.read_text(encoding="utf-8"))


html_sidebars = {"**": ["sidebar-nav-bs"], **{name: ["sidebar-site-nav"] for name in leaf_pages()}}
html_sidebars.update({name: [*html_sidebars.get(name, ["sidebar-nav-bs"]), "page-toc"] for name in WIDE_PAGES})
html_show_sourcelink = False

# --- design explorer (robusthunt.artefacts.explorer): every design of the shipped paper-size search
# that passes Table 1 (about 2 MB of data plus plotly's 4.8 MB bundle, loaded by that page only;
# tests/test_docs_browser.py times its drawing in software WebGL); written by write_explorer below


def public_modules() -> list[str]:
    """Every public module of the package: no name part starts with ``_`` (``__main__`` is not one)."""
    names = ["robusthunt"]
    for info in pkgutil.walk_packages(robusthunt.__path__, "robusthunt."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return sorted(names)


def _summary(name: str) -> str:
    doc = inspect.getdoc(importlib.import_module(name)) or ""
    first = doc.strip().split("\n\n")[0].replace("\n", " ").strip()
    return first.replace("|", "\\|")


def write_api_pages() -> str:
    """Write ``docs/api/<module>.md`` for every public module; return the module table (Markdown)."""
    API_DIR.mkdir(exist_ok=True)
    names = public_modules()
    wanted = {f"{n}.md" for n in names}
    for old in API_DIR.glob("*.md"):
        if old.name not in wanted:
            old.unlink()
    rows = ["| module | what it does |", "|---|---|"]
    for n in names:
        # the package's own __all__ is its public interface (documented there); elsewhere an
        # __all__ re-exports (robusthunt.cli: main is also a submodule), so members are
        # documented where they are defined
        extra = "" if n == "robusthunt" else "   :ignore-module-all:\n"
        page = (f"# `{n}`\n\n```{{eval-rst}}\n.. automodule:: {n}\n   :members:\n   :show-inheritance:\n"
                f"{extra}```\n")
        path = API_DIR / f"{n}.md"
        if not path.is_file() or path.read_text(encoding="utf-8") != page:
            path.write_text(page, encoding="utf-8")
        rows.append(f"| {{doc}}`{n} <api/{n}>` | {_summary(n)} |")
    return "\n".join(rows) + "\n"


def _toml(path: Path) -> dict:
    return tomllib.loads(path.read_text(encoding="utf-8"))


def _get(data: dict, path: Path, key: str):
    node = data
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise KeyError(f"{path}: field '{key}' missing (docs/conf.py reads it for docs/model.md)")
        node = node[part]
    return node


def _fmt(v) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


def data_substitutions() -> dict[str, str]:
    """MyST substitutions read from the data files (docs/model.md uses them).

    ``default_model``: its name; ``hunting_rule``: every value of its rule file as ``key = value`` (whatever
    keys the rule has now) and ``std_par_*`` / ``std_lambda_*``: the default model's rule and index
    settings (``paths.model_files(paths.DEFAULT_MODEL)``, ``robusthunt/data/models/physical/`` now);
    ``<index>_speed`` / ``<index>_conicity`` / ``<index>_range``: robusthunt/data/paper/thresholds.csv;
    ``conditions``: robusthunt/data/paper/single_index_conditions.csv.
    """
    _, rule_file, settings_file = paths.model_files(paths.DEFAULT_MODEL)
    rule = _toml(rule_file)
    flat = []

    def walk(node, prefix=""):
        for k, v in node.items():
            if isinstance(v, dict):
                walk(v, f"{prefix}{k}.")
            else:
                flat.append(f"`{prefix}{k} = {_fmt(v)}`")
    walk(rule)
    s = {"hunting_rule": ", ".join(flat), "default_model": paths.DEFAULT_MODEL,
         "rule_file": f"`{rule_file.relative_to(paths.ROOT).as_posix()}`",
         "settings_file": f"`{settings_file.relative_to(paths.ROOT).as_posix()}`"}
    settings = _toml(settings_file)
    for key in ("std_par.n_samples", "std_par.relative_range", "std_par.ddof", "std_lambda.conicity_min",
                "std_lambda.conicity_max", "std_lambda.n_conicities", "std_lambda.ddof"):
        s[key.replace(".", "_")] = _fmt(_get(settings, settings_file, key))
    rr = float(_get(settings, settings_file, "std_par.relative_range"))
    s["std_par_factor"] = f"U({1 - rr:g}, {1 + rr:g})"
    for name, c in load_thresholds().items():
        s[f"{name}_speed"] = _fmt(c.speed_kmh)
        s[f"{name}_conicity"] = _fmt(c.conicity)
        lo = "−∞" if c.min == float("-inf") else _fmt(c.min)
        hi = "∞" if c.max == float("inf") else _fmt(c.max)
        s[f"{name}_range"] = f"[{lo}, {hi}]"
    s["conditions"] = "; ".join(f"{c.name}: {c.index} in [{'−∞' if c.min == float('-inf') else _fmt(c.min)}, "
                                f"{'∞' if c.max == float('inf') else _fmt(c.max)}]" for c in load_conditions())
    return s


def write_explorer() -> dict[str, str]:
    """Write the explorer's HTML fragment and plotly.min.js; return its substitutions."""
    info = explorer.write(GENERATED / "explorer.html", GENERATED / "static")
    return {"explorer_shown": f"{info['shown']:,}", "explorer_n_sets": f"{info['n_sets']:,}",
            "explorer_key": info["config_key"], "explorer_table1": f"{info['table1']:,}",
            "explorer_model": paths.DEFAULT_MODEL, "paper_n_sets": f"{PAPER_N_SETS:,}"}


MODULE_TABLE: list[str] = []  # filled by _generate


def _generate(app, config):
    """Write the generated pages and files, set the substitutions (config-inited).

    ``-D robusthunt_generate=0`` (tests/test_docs.py's small site of notebooks only) skips
    the API pages and the explorer."""
    subs = data_substitutions()
    if config.robusthunt_generate:
        MODULE_TABLE[:] = [write_api_pages()]
        subs.update(write_explorer())
    else:
        config.html_static_path = [p for p in config.html_static_path if not p.startswith("_generated")]
    config.myst_substitutions = {**subs, **config.myst_substitutions}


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


def _module_table(app, docname, source):
    """``<!-- module-table -->`` in a page becomes the generated table of every public module."""
    source[0] = source[0].replace("<!-- module-table -->", "".join(MODULE_TABLE))


def setup(app):
    app.add_config_value("robusthunt_generate", True, "env", bool)
    app.connect("config-inited", _generate)
    app.connect("source-read", _notebooks_toctree)
    app.connect("source-read", _module_table)
