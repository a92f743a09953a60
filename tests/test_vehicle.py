"""Loading and validating the vehicle file; unit conversion."""
import re

import numpy as np
import pytest

import robusthunt
from robusthunt import paths
from robusthunt.model import units
from robusthunt.model.vehicle import VehicleFileError, load_vehicle, section_table


def _write(tmp_path, text):
    p = tmp_path / "vehicle.toml"
    p.write_text(text)
    return p


@pytest.fixture
def original():
    return paths.VEHICLE.read_text()


def test_paper_values_converted_to_si(vehicle):
    assert vehicle.m_w == 1639
    assert vehicle.k_pz == pytest.approx(0.75e6)          # 0.75 kN/mm
    assert vehicle.c_sz == pytest.approx(10e3)            # 10 kN s/m
    assert vehicle.k_phi == pytest.approx(4.15e6)         # 4.15 MN m/rad
    assert vehicle.l1 == pytest.approx(1.0)               # 2 l1 = 2000 mm
    assert vehicle.l0 == pytest.approx(0.7465)
    assert vehicle.L == pytest.approx(8.6875)
    assert vehicle.sha256 and vehicle.source.endswith("vehicle.toml")


def test_design_units_round_trip():
    d = np.array([88.4, 5.92, 4009, 43.6, 6.67, 15.4])
    si = units.design_to_si(d)
    assert si[0] == pytest.approx(88.4e6) and si[2] == pytest.approx(4.009e6)
    # kN/mm = 1e6 N/m, kN s/m = 1e3 N s/m
    np.testing.assert_allclose(si, d * np.array([1e6, 1e6, 1e3, 1e3, 1e6, 1e6]))
    assert units.kmh_to_ms(360.0) == pytest.approx(100.0)


@pytest.mark.parametrize("edit, field, words", [
    (lambda s: re.sub(r"^m_w .*\n", "", s, flags=re.M), "paper.m_w", "missing"),
    (lambda s: s.replace("value = 1639,", "value = -1639,"), "paper.m_w", "positive"),
    (lambda s: s.replace("value = 2328,", "value = 0,"), "paper.m_f", "positive"),
    (lambda s: s.replace("value = 822,", "value = nan,"), "paper.I_wz", "not finite"),
    (lambda s: s.replace("[assumed]\n", "[assumed]\nh_x = { value = 1, unit = \"m\" }\n"), "assumed.h_x",
     "unknown key"),
    (lambda s: s.replace('value = 0.75,    unit = "kN/mm"', 'value = 0.75, unit = "kN/inch"'), "paper.k_pz",
     "unknown unit"),
    (lambda s: s.replace('value = 1639,    unit = "kg"', 'value = 1639, unit = "kN/mm"'), "paper.m_w",
     "expected a mass"),
    (lambda s: s.replace('value = 1639,    unit = "kg"', 'value = "heavy", unit = "kg"'), "paper.m_w", "not a number"),
])
def test_bad_vehicle_file_names_file_and_field(tmp_path, original, edit, field, words):
    bad = edit(original)
    assert bad != original
    p = _write(tmp_path, bad)
    with pytest.raises(VehicleFileError) as exc:
        load_vehicle(p)
    msg = str(exc.value)
    assert str(p) in msg and field in msg and words in msg


def test_corrupt_and_missing_vehicle_file(tmp_path):
    p = _write(tmp_path, "[paper\nm_w = ")
    with pytest.raises(VehicleFileError, match="not valid TOML"):
        load_vehicle(p)
    with pytest.raises(VehicleFileError, match="cannot be read"):
        load_vehicle(tmp_path / "nope.toml")


ALTERNATIVE = {"kg": ("t", 1e-3), "kg m2": ("t m2", 1e-3), "mm": ("m", 1e-3), "m": ("mm", 1e3),
               "kN/mm": ("N/m", 1e6), "kN s/m": ("N s/m", 1e3), "MN m/rad": ("kN m/rad", 1e3), "N": ("kN", 1e-3)}


def test_results_unchanged_in_other_units(tmp_path, vehicle, table3_designs):
    """The same vehicle written in other units gives the same SI values and the same ζ."""
    files = {"paper": [], "assumed": [], "identified": []}     # identified: the generated file beside it
    for section, lines in files.items():
        lines.append(f"[{section}]")
        for row in section_table(section, vehicle.source):      # the files the fixture was read from
            unit, f = ALTERNATIVE.get(row["unit"], (row["unit"], 1.0))
            lines.append(f'{row["name"]} = {{ value = {row["value"] * f!r}, unit = "{unit}" }}')
    assert len(files["identified"]) > 1, "the default model has identified values"
    p = _write(tmp_path, "\n".join(files["paper"] + files["assumed"]) + "\n")
    (tmp_path / "identified.toml").write_text("\n".join(files["identified"]) + "\n")
    other = load_vehicle(p)
    assert other.m_c == pytest.approx(vehicle.m_c, rel=1e-12)
    assert other.k_phi == pytest.approx(vehicle.k_phi, rel=1e-12)
    z0 = robusthunt.hunting_zeta(table3_designs, 350, 0.17, setup=robusthunt.models.load().replace(vehicle=vehicle))
    z1 = robusthunt.hunting_zeta(table3_designs, 350, 0.17, setup=robusthunt.models.load().replace(vehicle=other))
    np.testing.assert_allclose(z1, z0, rtol=1e-9, atol=1e-12)
