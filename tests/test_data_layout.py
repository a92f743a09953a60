"""The data laid out by role (issue 22, point 4): each model in its own folder of package data,
nothing generated inside a hand-edited file, and every model loading exactly as before the move.
"""
import json
import shutil
import subprocess
import tomllib

import pytest

from robusthunt import models, paths
from robusthunt.analysis.indices import load_index_settings
from robusthunt.analysis.thresholds import load_thresholds
from robusthunt.identification import evidence, identify, vehicle_file
from robusthunt.model.modes import load_hunting_rule
from robusthunt.model.vehicle import HAND_SECTIONS, load_vehicle, parse_vehicle

#: the revision before the move, and where each model's files were then
BEFORE = "6c3f4f0"
OLD_FILES = {"identified": ("data/vehicle.toml", "data/hunting_rule.toml", "data/index_settings.toml"),
             "handbook": ("data/handbook/vehicle.toml", "data/handbook/hunting_rule.toml",
                          "data/handbook/index_settings.toml"),
             "physical": ("data/physical/vehicle.toml", "data/physical/hunting_rule.toml",
                          "data/physical/index_settings.toml")}


def _old(path: str) -> str:
    if shutil.which("git") is None:
        pytest.skip("git is not installed: the files before the move cannot be read")
    r = subprocess.run(["git", "show", f"{BEFORE}:{path}"], cwd=paths.ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"revision {BEFORE} is not in this clone ({r.stderr.strip()})")
    return r.stdout


#: models whose values changed on purpose after the move (then checked against the move, 2026-12-20):
#: the physical model's rule was derived and its values refitted on 2026-12-23
CHANGED_SINCE = {"physical"}


@pytest.mark.parametrize("name", sorted(set(OLD_FILES) - CHANGED_SINCE))
def test_every_model_loads_as_before_the_move(tmp_path, name):
    """Vehicle (every field), rule and settings equal those read from the files before the move."""
    assert set(OLD_FILES) == set(paths.MODELS)
    vehicle_file_, rule_file, settings_file = OLD_FILES[name]
    (tmp_path / "rule.toml").write_text(_old(rule_file), encoding="utf-8")
    (tmp_path / "settings.toml").write_text(_old(settings_file), encoding="utf-8")
    (tmp_path / "thresholds.csv").write_text(_old("data/thresholds.csv"), encoding="utf-8")
    before = models.Setup(name, parse_vehicle(tomllib.loads(_old(vehicle_file_))),
                          load_hunting_rule(tmp_path / "rule.toml"), load_index_settings(tmp_path / "settings.toml"),
                          load_thresholds(tmp_path / "thresholds.csv"))
    now = models.load(name)
    assert now == before
    for field in now.vehicle.__dataclass_fields__:
        if field not in ("source", "sha256"):
            assert repr(getattr(now.vehicle, field)) == repr(getattr(before.vehicle, field)), field


@pytest.mark.parametrize("name", sorted(paths.MODELS))
def test_model_folders_are_symmetric_package_data(name):
    vehicle, rule, settings = paths.model_files(name)
    assert vehicle.parent == rule.parent == settings.parent == paths.MODELS_DIR / name
    assert paths.MODELS_DIR.is_relative_to(paths.ROOT / "robusthunt")
    hand = tomllib.loads(vehicle.read_text(encoding="utf-8"))
    assert set(hand) <= set(HAND_SECTIONS), f"{vehicle}: a generated section in the hand-edited file"


@pytest.mark.parametrize("name", sorted(identify.IDENTIFICATIONS))
def test_identified_files_are_what_the_writer_makes_of_the_stored_results(name):
    """Each identified.toml is generated: it is exactly the writer's text for the stored result."""
    candidates, result_file, _ = identify.IDENTIFICATIONS[name]
    result = json.loads(result_file.read_text(encoding="utf-8"))
    generated = paths.model_files(name)[0].with_name(paths.IDENTIFIED_FILE)
    text = generated.read_text(encoding="utf-8")
    assert text.startswith("# GENERATED: do not edit by hand.")
    assert set(tomllib.loads(text)) == {"identified"}
    rel = vehicle_file.relative_name(result_file)
    assert text == vehicle_file.identified_text(result, evidence.load_candidates(candidates), rel)


def test_write_identified_writes_beside_the_vehicle_file_only(tmp_path):
    candidates, result_file, _ = identify.IDENTIFICATIONS["physical"]
    hand = tmp_path / "vehicle.toml"
    hand.write_text(paths.model_files("physical")[0].read_text(encoding="utf-8"), encoding="utf-8")
    before = hand.read_bytes()
    out = vehicle_file.write_identified(hand, json.loads(result_file.read_text(encoding="utf-8")),
                                        evidence.load_candidates(candidates), "the result")
    assert out == tmp_path / "identified.toml" and hand.read_bytes() == before
    assert load_vehicle(hand) == models.load("physical").vehicle
