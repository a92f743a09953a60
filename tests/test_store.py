"""robusthunt.store: the one home of the artefact helpers, against independent references
(hashlib for the hashes, tomllib for the TOML writer, json for the JSON cleaning)."""
import hashlib
import json
import math
import tomllib

import numpy as np
import pytest

from robusthunt import store


def test_short_hash_of_several_parts_is_the_hash_of_their_concatenation():
    want = hashlib.sha256(b"abc" + "dé".encode() + b"\x00\x01").hexdigest()[:16]
    assert store.short_hash(b"abc", "dé", b"\x00\x01") == want


def test_sha256_file(tmp_path):
    p = tmp_path / "f.bin"
    data = bytes(range(256)) * 10_000          # more than one 1 MiB block
    p.write_bytes(data)
    assert store.sha256_file(p) == hashlib.sha256(data).hexdigest()


@pytest.mark.parametrize("value", [True, False, 0, -7, 3.0, 0.1, 1e-300, 2.5e10, "plain", "é \"quoted\" \\ back",
                                   [1, 2, 3], [0.5, "a", True], []])
def test_toml_value_round_trips_through_tomllib(value):
    assert tomllib.loads(f"x = {store.toml_value(value)}")["x"] == value


def test_toml_value_of_numpy_scalars():
    assert tomllib.loads(f"x = {store.toml_value(np.float64(0.1))}")["x"] == 0.1
    assert store.toml_value(np.float64(0.1)) == "0.1"


def test_jsonable():
    x = {1: (np.int64(3), np.float32(0.5), [np.float64(2.0)]), "b": np.bool_(True), "s": "t"}
    out = store.jsonable(x)
    assert json.loads(json.dumps(out, default=str)) == {"1": [3, 0.5, [2.0]], "b": "True", "s": "t"}
    assert type(out["1"][0]) is int and type(out["1"][1]) is float
    clean = store.jsonable({"v": [math.inf, -math.inf, math.nan, np.float64(np.nan), 1.5]}, nonfinite_as_none=True)
    assert json.dumps(clean, allow_nan=False) == '{"v": [null, null, null, null, 1.5]}'
    assert store.jsonable([math.inf])[0] == math.inf      # kept unless asked
