"""The four robust indices: definitions, and Table 3 against the published values."""
import numpy as np
import pandas as pd
import pytest

import robusthunt
from robusthunt.analysis import indices, models, table3
from robusthunt.analysis.thresholds import load_thresholds
from robusthunt.model import stability


def test_std_lambda_is_std_over_the_conicity_grid(table3_designs):
    settings = models.load().settings
    d = table3_designs[:2]
    z = np.column_stack([robusthunt.hunting_zeta(d, 350, lam) for lam in settings.conicities()])
    got = indices.evaluator().std_lambda(d)
    np.testing.assert_allclose(got, np.std(z, axis=1, ddof=settings.ddof_lambda), atol=1e-12)
    assert settings.conicities()[0] == pytest.approx(0.05) and settings.conicities()[-1] == pytest.approx(0.30)


def test_zeta_low_and_norm_use_table1_conditions(table3_designs):
    t = load_thresholds()
    assert (t["zeta_low"].speed_kmh, t["zeta_low"].conicity) == (200, 0.05)
    df = robusthunt.robust_indices(table3_designs[:1], settings=indices.IndexSettings(n_par=20))
    assert list(df.columns) == ["zeta_low", "zeta_norm", "std_par", "std_lambda"]
    assert df.zeta_low.iloc[0] == pytest.approx(stability.hunting_zeta_reference(table3_designs[:1], 200, 0.05)[0])
    assert df.zeta_norm.iloc[0] == pytest.approx(stability.hunting_zeta_reference(table3_designs[:1], 350, 0.17)[0])


def test_perturbation_factors_are_seeded_uniform():
    s = models.load().settings
    f1, f2 = s.factors(), s.factors()
    np.testing.assert_array_equal(f1, f2)
    assert f1.shape == (1000, 6)
    assert 0.8 <= f1.min() and f1.max() <= 1.2
    assert np.allclose(f1.mean(axis=0), 1.0, atol=0.02)


# Independent modelling of this vehicle (assumed heights, damper layout, hunting rule)
# lands within about these mean absolute errors per column of Table 3.  The tolerances
# are of the order the issue states; they are not fitted to our numbers.
TOLERANCE = {"zeta_low": 0.045, "zeta_norm": 0.045, "std_par": 0.015, "std_lambda": 0.025}


def test_table3_against_published_values():
    long, mae = table3.comparison()
    wide = table3.wide(long)
    with pd.option_context("display.width", 200, "display.max_columns", 20):
        print("\nTable 3, published vs ours:\n", wide.round(3).to_string(), "\nMAE:\n", mae.round(4).to_string())
    for name, tol in TOLERANCE.items():
        assert mae[name] < tol, f"{name}: mean |ours - paper| = {mae[name]:.4f} >= {tol}"
    # signs: every published index of Table 3 is a stable design; ours too
    assert (long[long["index"].isin(["zeta_low", "zeta_norm"])].ours < 0).all()


def test_bad_threshold_file(tmp_path):
    from robusthunt.datafiles import DataFileError
    p = tmp_path / "thresholds.csv"
    p.write_text("index,speed_kmh,conicity,min,max,description\n"
                 "zeta_low,200,0.05,0.05,-0.40,x\nzeta_norm,350,0.17,-0.25,-0.15,x\n"
                 "std_par,350,0.17,,0.045,x\nstd_lambda,350,0.17,,0.15,x\n")
    with pytest.raises(DataFileError, match=r"thresholds.csv: field 'zeta_low.min/max'.*upside down"):
        load_thresholds(p)
    p.write_text("index,speed_kmh,conicity,min,max,description\nzeta_high,200,0.05,0,1,x\n")
    with pytest.raises(DataFileError, match="unknown index"):
        load_thresholds(p)
    with pytest.raises(ValueError, match="upside down"):
        load_thresholds().override({"zeta_norm": (-0.15, -0.25)})


def test_bad_design_space_file(tmp_path):
    from edits import replaced
    from robusthunt import paths
    from robusthunt.analysis.designspace import load_design_space
    from robusthunt.datafiles import DataFileError
    text = replaced(paths.DESIGN_SPACE.read_text(), "csy,kN s/m,10,18", "csy,kN s/m,10,8")
    p = tmp_path / "design_space.csv"
    p.write_text(text)
    with pytest.raises(DataFileError, match="csy.*increase"):
        load_design_space(p)


def test_design_space_bins():
    from robusthunt.analysis.designspace import load_design_space
    ds = load_design_space()
    d = np.array([[10, 3, 300, 10, 5, 5], [27.9, 5.5, 2200, 49, 13.0, 25]])
    np.testing.assert_array_equal(ds.bins(d), [[1, 1, 1, 1, 1, 1], [1, 2, 3, 5, 2, 5]])
