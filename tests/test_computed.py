"""Cached computed tables (robusthunt.artefacts.computed)."""
from __future__ import annotations

import pandas as pd
import pytest

from robusthunt.artefacts import computed, shipped


def test_computed_once_then_cached_and_keyed_by_spec(tmp_path):
    calls = []

    def compute():
        calls.append(1)
        return pd.DataFrame({"a": [1.0, float("nan")], "b": ["x", "y"]})

    df1, info1 = computed.cached_table("t", {"n": 1}, compute, results_dir=tmp_path)
    df2, info2 = computed.cached_table("t", {"n": 1}, compute, results_dir=tmp_path)
    assert (info1["source"], info2["source"]) == ("computed", "cache") and len(calls) == 1
    pd.testing.assert_frame_equal(df1, df2)
    assert info2["seconds"] == pytest.approx(info1["seconds"])
    computed.cached_table("t", {"n": 2}, compute, results_dir=tmp_path)
    assert len(calls) == 2
    assert computed.table_key("t", {"n": 1}) != computed.table_key("t", {"n": 2})


def test_corrupt_cached_table_names_the_file(tmp_path):
    computed.cached_table("t", {"n": 3}, lambda: pd.DataFrame({"a": [1]}), results_dir=tmp_path)
    path = next(tmp_path.glob("t-*.parquet"))
    path.write_bytes(b"not parquet")
    with pytest.raises(shipped.ShippedFileError, match=str(path.name)):
        computed.cached_table("t", {"n": 3}, lambda: pd.DataFrame({"a": [1]}), results_dir=tmp_path)


def test_ship_lists_current_tables_in_the_manifest(tmp_path):
    res, dest = tmp_path / "results", tmp_path / "shipped"
    df, info = computed.cached_table("t", {"n": 4}, lambda: pd.DataFrame({"a": [2.5]}), results_dir=res)
    added = computed.ship(res, dest)
    assert [e["config_key"] for e in added] == [info["key"]]
    found = shipped.lookup(info["key"], dest)
    assert found is not None and found.name == f"t-{info['key']}.parquet"
