"""The assumption-sensitivity table."""
import pytest

from robusthunt.analysis import assumptions, models
from robusthunt.analysis.table3 import comparison as table3_comparison


def test_variants_load_and_change_one_assumption(vehicle):
    variants = assumptions.load_variants()
    assert len(variants) >= 5
    for v in variants:
        changed = vehicle.replace(**v["changes"])
        assert changed != vehicle


def test_adopted_row_equals_table3_comparison():
    _, mae = table3_comparison()
    small = [assumptions.load_variants()[0]]
    df = assumptions.assumption_sensitivity(models.load(), small)
    assert df.iloc[0]["zeta_low"] == pytest.approx(mae["zeta_low"])
    assert df.iloc[0]["std_par"] == pytest.approx(mae["std_par"])
    assert df.iloc[1]["zeta_norm"] != pytest.approx(df.iloc[0]["zeta_norm"])
