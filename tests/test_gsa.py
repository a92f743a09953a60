"""robusthunt.beyond.gsa: the SALib wrapper against the closed-form Sobol' indices of the Ishigami
function, and the vehicle outputs on a tiny sample."""
import math

import numpy as np
import pytest

pytest.importorskip("SALib")

from robusthunt.beyond import gsa
from robusthunt.model import units  # noqa: E402


def ishigami(x, a=7.0, b=0.1):
    """sin x1 + a sin^2 x2 + b x3^4 sin x1, inputs uniform on [-pi, pi]^3."""
    return np.sin(x[:, 0]) + a * np.sin(x[:, 1]) ** 2 + b * x[:, 2] ** 4 * np.sin(x[:, 0])


def ishigami_analytic(a=7.0, b=0.1):
    """Closed form (Ishigami & Homma 1990; Sobol' & Levitan 1999):
    V1 = 1/2 (1 + b pi^4/5)^2, V2 = a^2/8, V13 = b^2 pi^8 (1/18 - 1/50), V3 = 0, V = V1 + V2 + V13."""
    pi = math.pi
    v1 = 0.5 * (1 + b * pi ** 4 / 5) ** 2
    v2 = a ** 2 / 8
    v13 = b ** 2 * pi ** 8 * (1 / 18 - 1 / 50)
    v = v1 + v2 + v13
    # the total variance also follows directly from the moments of the function:
    assert math.isclose(v, a ** 2 / 8 + b * pi ** 4 / 5 + b ** 2 * pi ** 8 / 18 + 0.5)
    return np.array([v1, v2, 0.0]) / v, np.array([v1 + v13, v2, v13]) / v


def test_ishigami_indices_within_their_intervals():
    s1, st = ishigami_analytic()
    assert np.allclose(s1, [0.314, 0.442, 0.0], atol=1e-3) and np.allclose(st, [0.558, 0.442, 0.244], atol=1e-3)
    bounds = [[-math.pi, math.pi]] * 3
    df = gsa.sobol_indices(ishigami, bounds, ["x1", "x2", "x3"], n=4096, seed=3, num_resamples=200)
    assert list(df.columns[:6]) == list(gsa.GSA_COLUMNS)
    assert (df["n_runs"] == 4096 * 5).all()
    # inside the 95 % bootstrap interval, widened to at least 0.02 where the interval is very tight
    for col, exact in (("S1", s1), ("ST", st)):
        half = np.maximum(df[f"{col}_conf"].to_numpy(), 0.02)
        assert np.all(np.abs(df[col].to_numpy() - exact) <= half), (col, df[col].to_numpy(), exact)


def test_several_outputs_and_nan_policy():
    def f(x):
        return np.column_stack([x[:, 0], 2 * x[:, 1] + 0.0 * x[:, 0]])
    df = gsa.sobol_indices(f, [[0, 1], [0, 1]], ["a", "b"], n=256, seed=1, output_names=["ya", "yb"])
    top = gsa.dominant_parameters(df)
    assert list(top["parameter"]) == ["a", "b"] and top["clear"].all()
    def g(x):
        return np.where(x[:, 0] > 0.99, np.nan, x[:, 0])
    with pytest.raises(ValueError, match="NaN"):
        gsa.sobol_indices(g, [[0, 1], [0, 1]], ["a", "b"], n=256, seed=1)
    df = gsa.sobol_indices(g, [[0, 1], [0, 1]], ["a", "b"], n=256, seed=1, nan_policy="median")
    assert df["n_nan"].iloc[0] > 0
    with pytest.raises(ValueError, match="problem_bounds"):
        gsa.sobol_indices(g, [[0, 1]], ["a", "b"], n=8, seed=1)


def test_vehicle_outputs_and_reduced_std_par():
    from robusthunt.search import searchsetup
    d = searchsetup.sample(6, 5)
    out = gsa.index_outputs(d, std_par_samples=20)
    assert list(out.columns) == ["zeta_low", "zeta_norm", "std_par", "std_lambda"] and out.shape == (6, 4)
    frame, summary = gsa.compare_std_par_samples(d[:3], reduced=10, full=40)
    assert summary["n"] == 3 and summary["reduced"] == 10 and summary["full"] == 40
    assert np.allclose(frame["full"], gsa.index_outputs(d[:3], indices=["std_par"], std_par_samples=40)["std_par"])
    df = gsa.vehicle_sobol(8, seed=1, indices=["zeta_norm"], std_par_samples=10, num_resamples=20)
    assert set(df["parameter"]) == set(units.DESIGN_COLUMNS) and df.attrs["n_designs"] == 64
