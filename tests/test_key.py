"""The one key of every cached or shipped artefact (robusthunt.key), over parsed values.

Against independent references: hashlib and json for the definition, copies of the data
files (comments added, other paths) for what must not enter a key, values changed in
memory for what must.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import shutil
import subprocess
import sys
import tomllib

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from edits import replaced
from robusthunt import key, paths
from robusthunt.analysis import models
from robusthunt.analysis.indices import IndexSettings
from robusthunt.artefacts import computed, rekey, shipped
from robusthunt.errors import DoeError
from robusthunt.identification import identify
from robusthunt.model import eigen
from robusthunt.model.vehicle import load_vehicle
from robusthunt.paper import cache
from robusthunt.search import doe, population, searchsetup
from robusthunt.store import METADATA_KEY

SMALL = IndexSettings(n_par=12, n_conicities=4)  # cheap indices: the keys and files are the same logic


@pytest.fixture(scope="module")
def default():
    return models.load()


def _with_comments(src, dst):
    """A copy of a TOML file with a comment line added above every table and at the end."""
    text = src.read_text(encoding="utf-8")
    edited = "# a comment added by the test\n" + text.replace("\n[", "\n# another comment\n[") + "\n# the end\n"
    assert edited != text and tomllib.loads(edited) == tomllib.loads(text)
    dst.write_text(edited, encoding="utf-8")
    return dst


# --------------------------------------------------------------- the definition

def test_the_key_is_the_sha256_of_schema_kind_and_values_as_sorted_json():
    values = {"n": 3, "x": 0.1, "v": np.array([1.5, -0.0]), "t": (1, 2)}
    text = json.dumps({"schema": key.SCHEMA, "kind": "k", "values": {"n": 3, "t": [1, 2], "v": [1.5, -0.0],
                                                                      "x": 0.1}},
                      sort_keys=True, separators=(",", ":"))
    assert key.artefact_key("k", values) == hashlib.sha256(text.encode()).hexdigest()[:16]
    assert key.artefact_key("other", values) != key.artefact_key("k", values)


def test_floats_hash_by_value_and_survive_a_json_round_trip():
    x = 0.1 + 0.2                                                   # 0.30000000000000004, not 0.3
    assert key.artefact_key("k", {"x": x}) != key.artefact_key("k", {"x": 0.3})
    assert key.artefact_key("k", {"x": np.float64(x)}) == key.artefact_key("k", {"x": x})
    back = json.loads(json.dumps({"x": x, "inf": float("inf"), "none": None}))
    assert key.artefact_key("k", back) == key.artefact_key("k", {"x": x, "inf": float("inf"), "none": None})
    with pytest.raises(TypeError, match="object"):
        key.artefact_key("k", {"x": object()})


def test_a_schema_bump_changes_every_key(monkeypatch, default):
    before = {"search": shipped.paper_key(default), "table": computed.table_key("t", {"n": 1}, default)}
    assert shipped.lookup(before["search"]) is not None
    monkeypatch.setattr(key, "SCHEMA", key.SCHEMA + 1)
    after = {"search": shipped.paper_key(default), "table": computed.table_key("t", {"n": 1}, default)}
    assert all(after[k] != before[k] for k in before)
    assert shipped.lookup(after["search"]) is None


# --------------------------------------------------------------- values, not files

def test_a_value_changed_in_memory_changes_the_key_and_nothing_shipped_is_served(default):
    heavy = default.replace(vehicle=default.vehicle.replace(m_c=default.vehicle.m_c * 1.5))
    assert heavy.vehicle.sha256 == default.vehicle.sha256          # the file's identity is unchanged ...
    assert shipped.paper_key(heavy) != shipped.paper_key(default)  # ... the key follows the values
    assert shipped.lookup(shipped.paper_key(default)) is not None
    assert shipped.lookup(shipped.paper_key(heavy)) is None
    for changed in (default.replace(rule=dataclasses.replace(default.rule, f_max_hz=11.0)),
                    default.replace(settings=dataclasses.replace(default.settings, n_par=999))):
        assert shipped.paper_key(changed) != shipped.paper_key(default)
        assert shipped.lookup(shipped.paper_key(changed)) is None
    assert population.report_key(setup=heavy) != population.report_key(setup=default)
    assert computed.table_key("t", {"n": 1}, heavy) != computed.table_key("t", {"n": 1}, default)


def test_the_search_cache_serves_nothing_for_a_model_changed_in_memory(tmp_path, monkeypatch, default):
    from robusthunt.analysis.thresholds import load_thresholds
    computed_runs = []
    monkeypatch.setattr(doe, "run", lambda **kw: computed_runs.append(kw) or (_ for _ in ()).throw(RuntimeError("run")))
    served = cache.cached_search(50_000, 2023, load_thresholds(), results_dir=tmp_path, progress=False, setup=default)
    assert served.source.startswith("shipped") and computed_runs == []
    heavy = default.replace(vehicle=default.vehicle.replace(m_c=default.vehicle.m_c * 1.5))
    with pytest.raises(RuntimeError, match="run"):                      # neither shipped nor refiltered: computed
        cache.cached_search(50_000, 2023, load_thresholds(), results_dir=tmp_path, progress=False, setup=heavy)
    assert computed_runs[0]["setup"] is heavy


def test_every_key_field_of_the_search_counts():
    base = searchsetup.make_setup(n_sets=10, seed=1)
    other_solver = next(x for x in eigen.SOLVERS if x != eigen.DEFAULT_SOLVER)
    for change in ({"n_sets": 11}, {"seed": 2}, {"method": "sobol"}, {"early_reject": False},
                   {"solver": other_solver}, {"order": ("zeta_norm", "zeta_low", "std_lambda", "std_par")},
                   {"thresholds": {"zeta_norm": (-0.5, -0.2)}}):
        assert searchsetup.make_setup(**{"n_sets": 10, "seed": 1, **change}).key() != base.key(), change
    assert searchsetup.make_setup(n_sets=10, seed=1, chunk_size=3).key() == base.key()   # not a value of the rows


def test_provenance_never_enters_a_key(default):
    moved = default.replace(vehicle=dataclasses.replace(default.vehicle, source="/elsewhere/v.toml", sha256="0" * 64))
    assert shipped.paper_key(moved) == shipped.paper_key(default)
    cfg = searchsetup.make_setup(n_sets=10, seed=1).config()
    assert searchsetup.search_key({**cfg, "provenance": {"package_version": "9.9"}, "run": {"x": 1}}) == \
        searchsetup.search_key(cfg)


def test_a_comment_edit_in_a_copy_of_a_data_file_keeps_the_key(tmp_path, default):
    vehicle_file, rule_file, settings_file = paths.model_files(models.DEFAULT)
    identified = vehicle_file.parent / paths.IDENTIFIED_FILE   # the generated values beside the vehicle file
    if identified.exists():
        shutil.copyfile(identified, tmp_path / paths.IDENTIFIED_FILE)
    edited = load_vehicle(_with_comments(vehicle_file, tmp_path / "vehicle.toml"))
    assert edited.sha256 != default.vehicle.sha256 and edited.source != default.vehicle.source
    copy = default.replace(vehicle=edited)
    assert shipped.paper_key(copy) == shipped.paper_key(default)
    assert shipped.lookup(shipped.paper_key(copy)) is not None     # the shipped search is still served
    # the population check: its file copied with comments, the designs beside it
    spec = _with_comments(population.SPEC, tmp_path / "population.toml")
    designs = tomllib.loads(spec.read_text())["population"]["designs"]
    shutil.copyfile(population.SPEC.parent / designs, tmp_path / designs)
    assert population.report_key(spec, setup=default) == population.report_key(setup=default)
    # the identification: the candidates copied with comments, its base files named by absolute paths
    cands_file = identify.IDENTIFICATIONS["physical"][0]
    text = _with_comments(cands_file, tmp_path / "c.toml").read_text()
    for k in ("base_vehicle", "base_rule", "base_settings"):
        rel = tomllib.loads(cands_file.read_text())["settings"][k]
        text = text.replace(f'{k} = "{rel}"', f'{k} = "{(cands_file.parent / rel).resolve()}"')
        assert str((cands_file.parent / rel).resolve()) in text
    (tmp_path / "c.toml").write_text(text)
    ev = identify.load_evidence()
    assert identify.config_key(identify.load_candidates(tmp_path / "c.toml"), ev) == identify.config_key(
        identify.load_candidates(cands_file), ev)


def test_the_shipped_default_search_is_found_for_the_default_model():
    r = subprocess.run([sys.executable, "-m", "robusthunt.cli.shipped", "current"], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    entry = next(e for e in shipped.read_manifest() if e["config_key"] == shipped.paper_key())
    assert entry["n_sets"] == 50_000 and entry["seed"] == 2023


def test_the_stored_caches_are_current():
    for name, (cands, result, _) in identify.IDENTIFICATIONS.items():
        stored = identify.load_result(result)
        assert stored["key"] == identify.config_key(identify.load_candidates(cands), identify.load_evidence()), name
    for name in models.names():
        s, p = models.load(name), population.report_path(name)
        if p.exists():
            assert json.loads(p.read_text())["key"] == population.report_key(setup=s), name


def test_the_solver_enters_every_key_computed_with_it(monkeypatch, default, tmp_path):
    """The population report is computed with the default solver, the identification with its
    candidates file's: each key changes with that solver, nothing else changed."""
    from robusthunt.model import eigen
    pop = population.report_key(setup=default)
    monkeypatch.setattr(eigen, "DEFAULT_SOLVER", "lapack")
    assert population.report_key(setup=default) != pop
    monkeypatch.undo()
    assert population.report_key(setup=default) == pop
    cands_path, _, _ = identify.IDENTIFICATIONS["physical"]
    models_dir = cands_path.parent.parent
    for name in ("physical", "handbook"):
        shutil.copytree(models_dir / name, tmp_path / name)
    other = tmp_path / "physical" / cands_path.name
    text = other.read_text(encoding="utf-8")
    other.write_text(replaced(text, 'solver = "hqr"', 'solver = "lapack"'), encoding="utf-8")
    ev = identify.load_evidence()
    assert (identify.config_key(identify.load_candidates(other), ev)
            != identify.config_key(identify.load_candidates(cands_path), ev))


def test_a_candidates_file_without_a_valid_solver_is_refused(tmp_path):
    cands_path, _, _ = identify.IDENTIFICATIONS["physical"]
    text = cands_path.read_text(encoding="utf-8")
    bad = tmp_path / "model_candidates.toml"
    bad.write_text(replaced(text, 'solver = "hqr"', 'solver = "eispack"'), encoding="utf-8")
    with pytest.raises(identify.IdentificationError, match=r"model_candidates.toml: field 'settings.solver'"):
        identify.load_candidates(bad)
    bad.write_text(replaced(text, 'solver = "hqr"\n', ''), encoding="utf-8")
    with pytest.raises(identify.IdentificationError, match="solver"):
        identify.load_candidates(bad)


# --------------------------------------------------------------- every front end goes through the one function

def test_every_cached_front_end_goes_through_the_one_key_function(tmp_path, monkeypatch, default):
    kinds = []
    real = key.encode
    monkeypatch.setattr(key, "encode", lambda kind, values: kinds.append(kind) or real(kind, values))
    small = default.replace(settings=SMALL)
    # the design search (paper/cache.py): computed once, then found by its key
    first = cache.cached_search(6, 1, None, results_dir=tmp_path / "res", progress=False, setup=small)
    assert first.source == "computed" and "search" in kinds
    kinds.clear()
    assert cache.cached_search(6, 1, None, results_dir=tmp_path / "res", progress=False, setup=small).source == "cache"
    assert "search" in kinds
    # the shipped lookup of a results file's stored configuration
    kinds.clear()
    assert shipped.config_key(doe.load_results(first.path)[1]) == first.path.stem.removeprefix("doe-")
    assert kinds == ["search"]
    # a computed table
    kinds.clear()
    computed.cached_table("t", {"n": 1}, lambda: pd.DataFrame({"a": [1.0]}), results_dir=tmp_path, setup=small)
    assert "table" in kinds
    # the population report: a stored report of the right key is read back, not recomputed
    kinds.clear()
    rk = population.report_key(setup=small)
    (tmp_path / "pop.json").write_text(json.dumps({"key": rk, "stored": True}))
    assert population.cached_check(tmp_path / "pop.json", setup=small)["stored"]
    assert kinds.count("population") == 2
    # the identification: likewise
    kinds.clear()
    ik = identify.config_key(identify.load_candidates(), identify.load_evidence())
    (tmp_path / "id.json").write_text(json.dumps({"key": ik, "stored": True}))
    assert identify.cached_identification(tmp_path / "id.json", progress=False)["stored"]
    assert kinds.count("identification") == 2


#: the modules that may hash anything, and why none of them makes a key
HASHERS = {"robusthunt/key.py": "the keys",
           "robusthunt/store.py": "short_hash (for key.py) and sha256_file (checksums of shipped files)",
           "robusthunt/model/vehicle.py": "Vehicle.sha256, provenance (compare=False)",
           "robusthunt/identification/evidence.py": "Candidates.sha256, provenance",
           "robusthunt/artefacts/rendered.py": "stable ids of notebook cells"}


def test_no_other_module_hashes_a_key():
    """The keys are made in robusthunt/key.py alone: no other module imports a hash function."""
    import ast
    found = set()
    for p in sorted((paths.ROOT / "robusthunt").rglob("*.py")):
        for node in ast.walk(ast.parse(p.read_text(encoding="utf-8"))):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module or "", *(a.name for a in node.names)] if isinstance(node, ast.ImportFrom) else [])
            if any(n in ("hashlib", "short_hash", "config_hash") for n in names):
                found.add(str(p.relative_to(paths.ROOT)))
    assert found == set(HASHERS)


# --------------------------------------------------------------- re-keying an old-format results file

def _old_format(path, dst, solver: str):
    """The results file ``path`` with its configuration written the way main 6c3f4f0 wrote it."""
    table = pq.read_table(path)
    cfg = json.loads(table.schema.metadata[METADATA_KEY])
    old = {k: v for k, v in cfg.items() if k not in ("vehicle", "provenance", "eigen_solver")}
    old.update({"vehicle_sha256": cfg["provenance"]["vehicle_sha256"], "vehicle_source": "data/physical/vehicle.toml",
                "package_version": "0.1.0"})
    if old["hunting_rule"]["max_frame_share"] == 1.0:
        del old["hunting_rule"]["max_frame_share"]
    if solver != "lapack":
        old["eigen_solver"] = solver
    pq.write_table(table.replace_schema_metadata({**table.schema.metadata, METADATA_KEY: json.dumps(old).encode()}),
                   dst)
    return dst


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("rekey")
    small = models.load().replace(settings=SMALL)
    out = {}
    for solver in ("lapack", "hqr"):
        path = root / f"{solver}.parquet"
        doe.run(n_sets=40, seed=4, out=path, setup=small, progress=False, solver=solver, chunk_size=15)
        out[solver] = (path, searchsetup.make_setup(n_sets=40, seed=4, setup=small, solver=solver, chunk_size=15))
    return root, small, out


def test_an_old_format_file_is_refused_by_ship_with_the_rekey_command(runs, tmp_path):
    root, _, out = runs
    old = _old_format(out["lapack"][0], tmp_path / "old.parquet", "lapack")
    with pytest.raises(DoeError, match="rekey"):
        searchsetup.search_key(doe.load_results(old)[1])
    with pytest.raises(shipped.ShippedFileError, match="rekey"):
        shipped.ship(old, directory=tmp_path / "shipped")
    assert not (tmp_path / "shipped" / "manifest.toml").exists()


@pytest.mark.parametrize("solver", ["lapack", "hqr"])
def test_rekey_takes_the_solver_from_old_metadata_and_checks_rows_bit_for_bit(runs, tmp_path, solver):
    root, small, out = runs
    path, search = out[solver]
    old = _old_format(path, tmp_path / f"old-{solver}.parquet", solver)
    entry = rekey.rekey(old, small, directory=tmp_path / "shipped", n_sample=6)
    assert entry["config_key"] == search.key() and old.exists()           # a file outside the folder is kept
    new = tmp_path / "shipped" / entry["file"]
    assert shipped.lookup(search.key(), tmp_path / "shipped") == new
    df_new, cfg = doe.load_results(new)
    assert cfg["eigen_solver"] == solver and cfg["run"]["rekeyed"]["from_file"] == old.name
    assert pq.read_table(new).equals(pq.read_table(path), check_metadata=False)   # rows untouched
    passed = df_new["passed"].to_numpy(bool)
    assert len(entry["checked_rows"]) == 6 and any(passed[entry["checked_rows"]]) == passed.any()


def test_rekey_refuses_a_changed_row_or_another_model(runs, tmp_path):
    root, small, out = runs
    path, search = out["lapack"]
    df, _ = doe.load_results(path)
    row = int(rekey.sample_ids(df, 6)[0])
    table = pq.read_table(path).to_pandas()
    table.loc[row, "kpx"] = np.nextafter(table.loc[row, "kpx"], np.inf)     # one ulp in one sampled row
    bad = tmp_path / "bad.parquet"
    pq.write_table(pa.Table.from_pandas(table, preserve_index=False).replace_schema_metadata(
        pq.read_table(path).schema.metadata), bad)
    with pytest.raises(rekey.RekeyError, match="kpx"):
        rekey.rekey(bad, small, directory=tmp_path / "shipped", n_sample=6)
    with pytest.raises(rekey.RekeyError, match="hunting_rule|index_settings"):
        rekey.rekey(path, models.load("identified"), directory=tmp_path / "shipped", n_sample=6)
    assert not (tmp_path / "shipped").exists() or not any((tmp_path / "shipped").iterdir())


def test_rekey_refuses_an_hqr_file_whose_metadata_claims_lapack(runs, tmp_path):
    """The solver is a value the rows depend on: HQR's rows are not LAPACK's, bit for bit."""
    root, small, out = runs
    lie = _old_format(out["hqr"][0], tmp_path / "lie.parquet", "lapack")
    with pytest.raises(rekey.RekeyError, match="solver 'lapack'.*zeta_low"):
        rekey.rekey(lie, small, directory=tmp_path / "shipped", n_sample=6)
