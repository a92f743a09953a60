"""The named models (robusthunt.models): selection everywhere, the handbook alternative."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

import robusthunt as rh
from robusthunt import models, paths
from robusthunt.cli import main


@pytest.fixture(autouse=True)
def _restore_default_model():
    yield
    models.select_model(models.DEFAULT)


def test_default_is_the_identified_model():
    assert models.current() == "identified"
    assert rh.load_vehicle().sha256 == rh.load_vehicle(paths.VEHICLE).sha256
    assert rh.load_vehicle().carbody_inertias_exchanged == 1


def test_using_switches_every_default_and_restores():
    s1 = [88.4, 5.92, 4009, 43.6, 6.67, 15.4]
    ident = rh.hunting_zeta(s1, 350, 0.17)
    with models.using("handbook"):
        assert models.current() == "handbook"
        assert rh.load_vehicle().b_yd == pytest.approx(1.35)
        hand = rh.hunting_zeta(s1, 350, 0.17)
        assert rh.robust_indices([s1])["zeta_norm"].iloc[0] == pytest.approx(hand)
    assert models.current() == "identified"
    assert rh.hunting_zeta(s1, 350, 0.17) == ident
    assert hand != pytest.approx(ident, abs=1e-3)
    assert models.other("identified") == "handbook" and models.other("handbook") == "identified"


def test_unknown_model_is_refused():
    with pytest.raises(models.ModelError, match="unknown model 'nope'"):
        models.select_model("nope")
    assert models.current() == "identified"


def test_cli_model_option_and_environment(capsys):
    assert main(["--model", "handbook", "evaluate", "--set", "s1", "--json"]) == 0
    hand = json.loads(capsys.readouterr().out)
    models.select_model("identified")
    assert main(["evaluate", "--set", "s1", "--json"]) == 0
    ident = json.loads(capsys.readouterr().out)
    assert hand != ident
    env = {**os.environ, models.ENVIRONMENT: "handbook"}
    out = subprocess.run([sys.executable, "-c", "import robusthunt as rh; print(rh.load_vehicle().b_yd)"],
                         env=env, capture_output=True, text=True, check=True).stdout
    assert float(out) == pytest.approx(1.35)


def test_handbook_record_is_readable():
    rec = models.handbook_record()
    assert rec["run"]["n_sets"] == 50000
    assert set(rec["counts"]) == {"first", "second", "third"}
