"""robusthunt.artefacts.explorer (the docs' design explorer) against the shipped search's own verdicts."""
import json
import math

import numpy as np
import pandas as pd
import pytest

from robusthunt.analysis import models
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.artefacts import explorer
from robusthunt.artefacts import shipped as shipped_results
from robusthunt.names import INDEX_NAMES, PARAMETER_NAMES
from robusthunt.paper import rules
from robusthunt.search import discrete


@pytest.fixture(scope="module")
def shipped():
    return explorer.shipped_search()


def test_the_search_shown_is_the_current_default_models(shipped):
    _, entry = shipped
    assert entry["config_key"] == shipped_results.paper_key(models.load(models.DEFAULT))


def test_every_design_that_passes_table1_is_shown(shipped):
    results, _ = shipped
    shown = explorer.designs(results)
    passing = (results["failed_at"] == "").to_numpy()      # failed at no stage of the filter
    assert len(shown) == int(passing.sum()) and shown.notna().all().all()
    assert list(shown.columns) == list(PARAMETER_NAMES + INDEX_NAMES)
    np.testing.assert_array_equal(shown["kpx"].to_numpy(), results.loc[passing, "kpx"].to_numpy())


def test_presets_give_the_manuscripts_counts(shipped):
    """Table 1: the designs the search marked ``passed``; each condition: the designs of
    notebook 03's condition groups (robusthunt.paper.rules.condition_groups), which the
    manuscript counts."""
    results, entry = shipped
    shown = explorer.designs(results)
    presets = explorer.presets(shown)
    passed = results[results["passed"].astype(bool)]
    assert explorer.count(shown, presets[explorer.TABLE1]) == len(passed)
    groups = rules.condition_groups(passed, load_conditions())
    paper = dict(zip(discrete.load_paper_counts()["condition"], discrete.load_paper_counts()["paper_count"]))
    rows = {r["name"]: r for r in explorer.preset_rows(shown, int(entry["n_sets"]))}
    for cond in load_conditions():
        assert explorer.count(shown, presets[cond.name]) == len(groups[cond.number]), cond.name
        assert rows[cond.name]["ours"] == len(groups[cond.number]) and rows[cond.name]["paper"] == paper[cond.number]
    assert rows[explorer.TABLE1]["paper"] is None


@pytest.mark.parametrize("values, expected", [([10.009, 99.785], (10.0, 100.0)), ([-0.39939, 0.0298], (-0.4, 0.03)),
                                              ([-0.24999, -0.15002], (-0.25, -0.15)),
                                              ([0.01775, 0.045249], (0.017, 0.046)), ([301.45, 4999.6], (300, 5000))])
def test_axis_ends_are_rounded_and_hold_every_value(values, expected):
    lo, hi, decimals = explorer.axis_range(np.array(values))
    assert (lo, hi) == pytest.approx(expected, abs=1e-12)
    assert lo <= min(values) and hi >= max(values)
    assert decimals <= 3 and all(float(f"{v:.{decimals}f}") == v for v in (lo, hi))  # short labels, exact


def test_table1_preset_is_the_thresholds_with_open_sides_at_the_axis_ends(shipped):
    results, _ = shipped
    shown = explorer.designs(results)
    table1 = explorer.presets(shown)[explorer.TABLE1]
    for name, c in load_thresholds().items():
        lo, hi, _ = explorer.axis_range(shown[name].to_numpy())
        assert table1[name][0] == (lo if math.isinf(c.min) else c.min)
        assert table1[name][1] == (hi if math.isinf(c.max) else c.max)


def test_page_html_embeds_the_figure_and_no_cdn(shipped):
    results, entry = shipped
    shown = explorer.designs(results)
    html = explorer.page_html(shown, int(entry["n_sets"]))
    assert f'id="{explorer.PLOT_ID}"' in html and 'src="_static/plotly.min.js"' in html and "cdn" not in html
    spec = json.loads(html[html.index("var spec = ") + len("var spec = "):html.index(";\n", html.index("var spec = "))])
    dims = spec["figure"]["data"][0]["dimensions"]
    assert spec["figure"]["data"][0]["type"] == "parcoords" and len(dims) == 10
    assert dims[0]["values"] == shown["kpx"].tolist()
    assert all(d["range"][0] <= min(d["values"]) and d["range"][1] >= max(d["values"]) for d in dims)
    n0 = explorer.count(shown, explorer.presets(shown)[explorer.TABLE1])
    assert f">{n0:,} of {len(shown):,} designs remain<" in html
    for cond in load_conditions():
        assert f'data-preset="{cond.name}"' in html


def test_missing_column_is_named():
    with pytest.raises(ValueError, match="missing columns"):
        explorer.designs(pd.DataFrame({"kpx": [1.0]}))
    with pytest.raises(ValueError, match="passed"):
        explorer.designs(pd.DataFrame({c: [1.0] for c in PARAMETER_NAMES + INDEX_NAMES}))
