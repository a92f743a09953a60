"""robusthunt.artefacts.explorer (the docs' design explorer) against the shipped search's own verdicts."""
import json
import math

import numpy as np
import pandas as pd
import pytest

from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.artefacts import explorer
from robusthunt.names import INDEX_NAMES, PARAMETER_NAMES


@pytest.fixture(scope="module")
def shipped():
    return explorer.shipped_search()


def test_all_fully_evaluated_designs_under_table1_are_the_passing_ones(shipped):
    """With every fully evaluated design shown, the Table 1 preset keeps exactly the designs the
    search marked ``passed`` (its sequential filter), and each Section 3.2 preset the designs
    that pass Table 1 and that condition."""
    results, entry = shipped
    shown, n_full = explorer.designs(results, n=len(results), seed=0)
    assert len(shown) == n_full == int(results[list(INDEX_NAMES)].notna().all(axis=1).sum())
    presets = explorer.presets(shown)
    assert explorer.count(shown, presets["Table 1"]) == int(results["passed"].sum())
    passed = results[results["passed"]]
    for cond in load_conditions():
        label = next(k for k in presets if k.startswith(cond.name))
        expected = int(cond.passes(passed[cond.index].to_numpy()).sum())
        assert explorer.count(shown, presets[label]) == expected, cond.name


def test_subsample_is_seeded_and_fully_evaluated(shipped):
    results, _ = shipped
    a, n_full = explorer.designs(results, n=300, seed=1)
    b, _ = explorer.designs(results, n=300, seed=1)
    c, _ = explorer.designs(results, n=300, seed=2)
    assert len(a) == 300 and a.equals(b) and not a.equals(c)
    assert list(a.columns) == list(PARAMETER_NAMES + INDEX_NAMES) and a.notna().all().all()
    full = results[results[list(INDEX_NAMES)].notna().all(axis=1)]
    # every drawn design is a design of the search, values unchanged
    for col in ("kpx", "zeta_norm", "std_par"):
        assert np.isin(a[col].to_numpy(), full[col].to_numpy()).all()


def test_table1_preset_is_the_thresholds_with_open_sides_at_the_data(shipped):
    results, _ = shipped
    shown, _ = explorer.designs(results, n=500, seed=0)
    table1 = explorer.presets(shown)["Table 1"]
    for name, c in load_thresholds().items():
        lo, hi = table1[name]
        assert lo == (shown[name].min() if math.isinf(c.min) else c.min)
        assert hi == (shown[name].max() if math.isinf(c.max) else c.max)


def test_page_html_embeds_the_figure_and_no_cdn(shipped, tmp_path):
    results, _ = shipped
    shown, _ = explorer.designs(results, n=200, seed=0)
    html = explorer.page_html(shown)
    assert f'id="{explorer.PLOT_ID}"' in html and 'src="_static/plotly.min.js"' in html and "cdn" not in html
    spec = json.loads(html[html.index("var spec = ") + len("var spec = "):html.index(";\n", html.index("var spec = "))])
    dims = spec["figure"]["data"][0]["dimensions"]
    assert spec["figure"]["data"][0]["type"] == "parcoords" and len(dims) == 10
    assert dims[0]["values"] == shown["kpx"].tolist()
    n0 = explorer.count(shown, explorer.presets(shown)["Table 1"])
    assert f">{n0} of 200 designs remain<" in html


def test_missing_column_is_named():
    with pytest.raises(ValueError, match="missing columns"):
        explorer.designs(pd.DataFrame({"kpx": [1.0]}), n=1, seed=0)
