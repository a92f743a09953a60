"""The documentation site builds with Sphinx -W (warnings are errors), as `make docs` does, and
has what a reader needs: a page per public module, the six notebooks in order (as committed,
not executed), the model page with the values of the data files, the explorer, the
maintainers page."""
import json
import re
import shutil
import tomllib

import pandas as pd
import pytest

from docs_site import DOCS, build, built_site
from robusthunt import paths
from robusthunt.artefacts import shipped


@pytest.fixture(scope="session")
def site(tmp_path_factory):
    """The whole site (about a minute of Sphinx): its tests are the ``slow`` tier (`make test-all`);
    the small site of test_docs_show_committed_notebooks_not_hidden_or_html runs in `make test`."""
    return built_site(tmp_path_factory)


NOTEBOOKS = ("00_identification", "01_vehicle_model", "02_design_process", "03_matching_rules",
             "04_stability_analysis", "05_beyond_the_paper")


def package_modules() -> list[str]:
    """Every public module, from the files (not from docs/conf.py's list): robusthunt/**/*.py
    whose path has no part starting with ``_`` other than ``__init__.py``."""
    pkg = paths.ROOT / "robusthunt"
    names = []
    for p in sorted(pkg.rglob("*.py")):
        parts = p.relative_to(paths.ROOT).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        if any(part.startswith("_") for part in parts):
            continue
        names.append(".".join(parts))
    return names


def text_of(path) -> str:
    """A page's text: tags removed, white space collapsed."""
    html = path.read_text(encoding="utf-8")
    html = re.sub(r"<(script|style)\b.*?</\1>", " ", html, flags=re.S)
    return re.sub(r"\s+", " ", re.sub(r"<[^>]+>", " ", html)).replace(" ,", ",").replace("( ", "(").replace(" )", ")")


def shipped_search_counts() -> tuple[int, int]:
    """(designs, designs that pass Table 1) of the shipped paper-size search, read directly."""
    manifest = tomllib.loads((paths.DATA / "shipped" / "manifest.toml").read_text(encoding="utf-8"))
    # the default model's: several models' paper-size searches may be shipped
    entry = next(e for e in manifest["results"] if e["config_key"] == shipped.paper_key())
    df = pd.read_parquet(paths.DATA / "shipped" / entry["file"])
    return len(df), int(df["passed"].astype(bool).sum())


@pytest.mark.slow
def test_docs_build_without_warnings(site):
    for page in ("index.html", "model.html", "api.html", "notebooks.html", "explorer.html", "maintainers.html"):
        assert (site / page).is_file(), page
    assert "pydata-sphinx-theme" in (site / "index.html").read_text(encoding="utf-8")


@pytest.mark.slow
def test_every_public_module_has_an_api_page(site):
    modules = package_modules()
    assert len(modules) > 40 and "robusthunt.paper.rules.search" in modules and "robusthunt.cli.main" in modules
    api = (site / "api.html").read_text(encoding="utf-8")
    missing = []
    for name in modules:
        page = site / "api" / f"{name}.html"
        if not page.is_file() or f'id="module-{name}"' not in page.read_text(encoding="utf-8"):
            missing.append(name)
        elif f"api/{name}.html" not in api:
            missing.append(f"{name} (not linked from api.html)")
    assert not missing, missing


@pytest.mark.slow
def test_api_pages_show_numpydoc_sections(site):
    doe = (site / "api" / "robusthunt.search.doe.html").read_text(encoding="utf-8")
    assert 'id="robusthunt.search.doe.run"' in doe
    run = doe[doe.index('id="robusthunt.search.doe.run"'):]
    assert re.search(r"<dt[^>]*>Parameters", run) and re.search(r"<dt[^>]*>Returns", run)
    top = (site / "api" / "robusthunt.html").read_text(encoding="utf-8")
    for name in ("load_vehicle", "hunting_zeta", "robust_indices", "critical_speed"):
        assert f'id="robusthunt.{name}"' in top, name


@pytest.mark.slow
def test_six_notebooks_in_order(site):
    text = (site / "notebooks.html").read_text(encoding="utf-8")
    positions = []
    for nb in NOTEBOOKS:
        assert (site / "notebooks" / f"{nb}.html").is_file(), nb
        positions.append(text.index(f'href="notebooks/{nb}.html"'))
    assert positions == sorted(positions)


@pytest.mark.slow
def test_model_page_states_the_values_of_the_data_files(site):
    text = text_of(site / "model.html")
    assert "{{" not in text
    _, rule_file, settings_file = paths.model_files(paths.DEFAULT_MODEL)   # the page describes the default model
    rule = tomllib.loads(rule_file.read_text(encoding="utf-8"))
    for table in rule.values():  # whatever keys the rule has (another rule may have others)
        for key, value in table.items():
            shown = f"{value:g}" if isinstance(value, float) else str(value)
            assert f"{key} = {shown}" in text, key
    settings = tomllib.loads(settings_file.read_text(encoding="utf-8"))
    lam = settings["std_lambda"]
    assert (f"over {lam['n_conicities']} evenly spaced conicities "
            f"{lam['conicity_min']:g}–{lam['conicity_max']:g}") in text
    assert f"= {settings['std_par']['n_samples']} perturbed designs" in text


@pytest.mark.slow
def test_explorer_page_states_its_sample(site):
    html = (site / "explorer.html").read_text(encoding="utf-8")
    assert 'id="explorer-plot"' in html and 'id="explorer-count"' in html
    assert (site / "_static" / "plotly.min.js").stat().st_size > 1_000_000
    assert "cdn.plot.ly" not in html and "https://cdn" not in html
    text = text_of(site / "explorer.html")
    assert "{{" not in text
    n_sets, n_full = shipped_search_counts()
    m = re.search(r"All ([\d,]+) designs of the shipped ([\d,]+)-design search \(configuration key (\w+)\) that "
                  r"pass Table 1", text)
    assert m, "the explorer page does not state which designs it shows"
    assert m[1] == f"{n_full:,}" and m[2] == f"{n_sets:,}" and m[3] == shipped.paper_key()
    assert f"of {n_full:,} designs remain" in text


def tiny_notebook(title, shown_output):
    """A notebook whose committed output is not what executing it would give."""
    return {"nbformat": 4, "nbformat_minor": 5,
            "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
            "cells": [{"cell_type": "markdown", "id": "m1", "metadata": {}, "source": f"# {title}\n\nText."},
                      {"cell_type": "code", "id": "c1", "metadata": {}, "execution_count": 1, "source": "1 + 1",
                       "outputs": [{"output_type": "execute_result", "execution_count": 1, "metadata": {},
                                    "data": {"text/plain": shown_output}}]}]}


def test_docs_show_committed_notebooks_not_hidden_or_html(tmp_path):
    """Rendered notebooks are shown as committed (never executed: the committed output of
    ``1 + 1`` is kept); papermill's hidden unfinished runs and nbconvert's HTML copies are
    left out.  A small site: docs/conf.py and docs/notebooks.md as they are, a start page
    that lists only the notebooks, and no API pages or explorer (``robusthunt_generate=0``)."""
    src = tmp_path / "docs"
    (src / "notebooks").mkdir(parents=True)
    for name in ("conf.py", "notebooks.md"):
        shutil.copy(DOCS / name, src / name)
    shutil.copytree(DOCS / "_static", src / "_static")
    (src / "index.md").write_text("# Tiny site\n\n```{toctree}\nnotebooks\n```\n", encoding="utf-8")
    nb_dir = src / "notebooks"
    (nb_dir / "01_tiny.ipynb").write_text(json.dumps(tiny_notebook("Tiny one", "'as committed 41'")),
                                          encoding="utf-8")
    (nb_dir / ".02_tiny.running.ipynb").write_text(json.dumps(tiny_notebook("Running", "2")), encoding="utf-8")
    (nb_dir / "01_tiny.html").write_text("<html>not a source</html>", encoding="utf-8")
    out = build(src, tmp_path / "html", "-D", "robusthunt_generate=0")
    page = (out / "notebooks" / "01_tiny.html").read_text(encoding="utf-8")
    assert "as committed 41" in page
    assert not list((out / "notebooks").glob(".*running*"))
    assert "Tiny one" in (out / "notebooks.html").read_text(encoding="utf-8")
