"""Shipped results (robusthunt.artefacts.shipped): manifest, lookup by key with sha256, comparison, reproduce."""
import hashlib
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from robusthunt.analysis.indices import IndexSettings
from robusthunt.artefacts import bitwise, shipped
from robusthunt.search import doe, searchsetup

SMALL = IndexSettings(n_par=12, n_conicities=4)  # cheap std_par / std_lambda: the logic is the same
N, SEED = 60, 1


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    """A finished tiny search, shipped into its own folder."""
    root = tmp_path_factory.mktemp("shipped")
    out = root / "run" / "doe.parquet"
    doe.run(n_sets=N, seed=SEED, out=out, settings=SMALL, progress=False, chunk_size=30)
    setup = searchsetup.make_setup(n_sets=N, seed=SEED, settings=SMALL, chunk_size=30)
    entry = shipped.ship(out, directory=root / "shipped", machine="test machine")
    return root, out, setup, entry


def test_write_manifest_and_lookup_hit(tiny):
    root, out, setup, entry = tiny
    assert entry["config_key"] == setup.key()
    assert entry["n_sets"] == N and entry["seed"] == SEED and entry["machine"] == "test machine"
    assert entry["wall_time_s"] >= 0
    manifest = shipped.read_manifest(root / "shipped")
    assert [e["file"] for e in manifest] == [f"doe-{setup.key()}.parquet"]
    assert manifest[0]["sha256"] == hashlib.sha256(out.read_bytes()).hexdigest()
    hit = shipped.lookup(setup.key(), root / "shipped")
    assert hit == root / "shipped" / f"doe-{setup.key()}.parquet"
    assert bitwise.compare(pd.read_parquet(hit), pd.read_parquet(out)) == []
    # writing the same file again replaces its entry
    shipped.write_manifest(hit, setup, machine="again")
    assert [e["machine"] for e in shipped.read_manifest(root / "shipped")] == ["again"]


def test_config_key_of_dict_equals_setup_key(tiny):
    _, out, setup, _ = tiny
    _, config = doe.load_results(out)
    assert shipped.config_key(config) == setup.key() == shipped.config_key(setup)


def test_lookup_other_key_or_no_manifest_is_none(tiny, tmp_path):
    root, _, _, _ = tiny
    other = searchsetup.make_setup(n_sets=N, seed=SEED + 1, settings=SMALL, chunk_size=30).key()
    assert shipped.lookup(other, root / "shipped") is None
    assert shipped.lookup(other, tmp_path) is None  # no manifest at all


def test_write_manifest_refuses_another_configuration(tiny, tmp_path):
    _, out, _, _ = tiny
    other = searchsetup.make_setup(n_sets=N, seed=SEED + 1, settings=SMALL, chunk_size=30)
    with pytest.raises(shipped.ShippedFileError, match="seed"):
        shipped.write_manifest(out, other)


def test_sha_mismatch_raises_naming_the_file(tiny, tmp_path):
    root, _, setup, _ = tiny
    d = tmp_path / "copy"
    shutil.copytree(root / "shipped", d)
    f = d / f"doe-{setup.key()}.parquet"
    data = bytearray(f.read_bytes())
    data[len(data) // 2] ^= 0xFF
    f.write_bytes(bytes(data))
    with pytest.raises(shipped.ShippedFileError, match="sha256 mismatch") as err:
        shipped.lookup(setup.key(), d)
    assert str(f) in str(err.value)
    f.unlink()
    with pytest.raises(shipped.ShippedFileError, match="missing") as err:
        shipped.lookup(setup.key(), d)
    assert f.name in str(err.value)


def test_corrupt_manifest_names_it(tmp_path):
    (tmp_path / "manifest.toml").write_text("[[results]\nfile = ", encoding="utf-8")
    with pytest.raises(shipped.ShippedFileError, match="manifest.toml"):
        shipped.lookup("0" * 16, tmp_path)


def test_compare_identical_and_one_changed_value(tiny):
    _, out, _, _ = tiny
    a, _ = doe.load_results(out)
    b = a.copy()
    assert bitwise.compare(a, b) == []
    assert a["std_par"].isna().any()  # NaN == NaN for the comparison
    i = int(np.flatnonzero(b["zeta_norm"].notna())[0])
    b.loc[i, "zeta_norm"] = np.nextafter(b.loc[i, "zeta_norm"], 1.0)  # one ulp: bit equality
    diffs = bitwise.compare(a, b)
    assert len(diffs) == 1 and "'zeta_norm'" in diffs[0] and f"row {i}" in diffs[0]


def test_compare_names_dtypes_columns_and_missing_values(tiny):
    _, out, _, _ = tiny
    a, _ = doe.load_results(out)
    assert any("dtype" in d and "'passed'" in d for d in bitwise.compare(a, a.assign(passed=a["passed"].astype(int))))
    assert any("only in the first" in d for d in bitwise.compare(a, a.drop(columns=["failed_at"])))
    assert any("row count" in d for d in bitwise.compare(a, a.iloc[:-1]))
    b = a.copy()
    j = int(np.flatnonzero(b["std_par_n"].notna())[0])
    b.loc[j, "std_par_n"] = pd.NA
    assert any("'std_par_n'" in d for d in bitwise.compare(a, b))
    z = pd.DataFrame({"x": [0.0]})
    assert bitwise.compare(z, pd.DataFrame({"x": [-0.0]}))  # bit equality: 0.0 != -0.0


def test_reproduce_tiny_identical_then_different(tiny, tmp_path):
    root, _, _, _ = tiny
    kw = dict(n_sets=N, seed=SEED, directory=root / "shipped", progress=False, settings=SMALL, chunk_size=30)
    assert shipped.reproduce(tmp_path / "again.parquet", **kw) == []
    # a shipped file that differs in one value (re-shipped, so its sha256 verifies) is reported
    d = tmp_path / "changed"
    shutil.copytree(root / "shipped", d)
    f = shipped.lookup(searchsetup.make_setup(n_sets=N, seed=SEED, settings=SMALL, chunk_size=30).key(), d)
    table = pq.read_table(f)
    df = table.to_pandas()
    df.loc[3, "kpx"] += 1.0
    pq.write_table(pa.Table.from_pandas(df, preserve_index=False).replace_schema_metadata(table.schema.metadata), f)
    shipped.write_manifest(f)
    diffs = shipped.reproduce(tmp_path / "again.parquet", **{**kw, "directory": d})
    assert len(diffs) == 1 and "'kpx'" in diffs[0] and "row 3" in diffs[0]
    with pytest.raises(shipped.ShippedError, match="nothing shipped"):
        shipped.reproduce(tmp_path / "x.parquet", **{**kw, "seed": SEED + 5})
    assert not (tmp_path / "x.parquet").exists()  # refused before running


def test_paper_key_and_cli_check():
    assert shipped.paper_key() == searchsetup.make_setup(n_sets=50_000, seed=2023).key()
    r = subprocess.run([sys.executable, "-m", "robusthunt.cli.shipped", "--help"], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0 and "reproduce" in r.stdout and "ship" in r.stdout
