"""Discrete statistics (robusthunt.search.discrete, Section 3.1) on hand-made designs.

The expected counts are worked out by hand from Table 2 (typed in below), not from the code.
"""
import numpy as np
import pandas as pd
import pytest

from robusthunt.search import discrete

# Table 2 (paper): interval edges of each parameter
#   kpx 10 28 46 64 82 100 | kpy 3 5.4 7.8 10.2 12.6 15 | csx 300 1240 2180 3120 4060 5000
#   csy 10 18 26 34 42 50  | kncsx, kncsy 5 9 13 17 21 25
COLS = ["kpx", "kpy", "csx", "csy", "kncsx", "kncsy"]
DESIGNS = pd.DataFrame([
    # kpx   kpy   csx   csy  kncsx kncsy      bins by hand
    [20.0, 4.0, 500.0, 45.0, 6.0, 24.0],    # 1 1 1 5 1 5
    [27.0, 5.0, 1200., 49.0, 8.9, 22.0],    # 1 1 1 5 1 5
    [11.0, 3.1, 301.0, 43.0, 5.1, 21.5],    # 1 1 1 5 1 5
    [90.0, 14.0, 4500., 12.0, 20.0, 10.0],  # 5 5 5 1 4 2
    [50.0, 8.0, 2500., 30.0, 14.0, 15.0],   # 3 3 3 3 3 3
    [90.0, 14.0, 4900., 17.0, 18.0, 12.0],  # 5 5 5 1 4 2
], columns=COLS)


def test_bins_follow_table2_and_edges_go_to_the_lower_interval():
    b = discrete.bins(DESIGNS)
    assert b.values.tolist() == [[1, 1, 1, 5, 1, 5]] * 3 + [[5, 5, 5, 1, 4, 2], [3, 3, 3, 3, 3, 3], [5, 5, 5, 1, 4, 2]]
    edges = np.array([[28.0, 5.4, 1240, 18, 9, 9],       # upper edge of interval 1 -> 1
                      [28.001, 5.401, 1240.1, 18.01, 9.01, 9.01],  # just above -> 2
                      [10, 3, 300, 10, 5, 5],             # range minimum -> 1
                      [100, 15, 5000, 50, 25, 25]])       # range maximum -> 5
    assert discrete.bins(edges).values.tolist() == [[1] * 6, [2] * 6, [1] * 6, [5] * 6]


def test_values_outside_table2_are_refused_with_the_parameter_named():
    bad = DESIGNS.copy()
    bad.loc[2, "csy"] = 55.0
    with pytest.raises(ValueError, match="row 2 'csy'"):
        discrete.bins(bad)
    with pytest.raises(ValueError, match="column 'kncsy' missing"):
        discrete.bins(DESIGNS.drop(columns="kncsy"))


def test_polylines_are_counted_most_frequent_first():
    p = discrete.polylines(DESIGNS)
    assert p[COLS].values.tolist() == [[1, 1, 1, 5, 1, 5], [5, 5, 5, 1, 4, 2], [3, 3, 3, 3, 3, 3]]
    assert p["count"].tolist() == [3, 2, 1]
    np.testing.assert_allclose(p["share"], [3 / 6, 2 / 6, 1 / 6])
    assert discrete.polylines(DESIGNS.iloc[:0]).empty


def test_pair_table_has_every_cell():
    t = discrete.count_table(DESIGNS, "kpx", "csy")
    expected = np.zeros((5, 5), int)
    expected[0, 4] = 3  # kpx 1, csy 5
    expected[4, 0] = 2  # kpx 5, csy 1
    expected[2, 2] = 1  # kpx 3, csy 3
    assert t.index.name == "kpx" and t.columns.name == "csy"
    assert t.index.tolist() == [1, 2, 3, 4, 5] and t.columns.tolist() == [1, 2, 3, 4, 5]
    np.testing.assert_array_equal(t.to_numpy(), expected)


def test_triple_table_splits_by_the_third_parameter():
    # Fig. 4 layout: kpx x csx for each interval of kncsx
    t = discrete.count_table(DESIGNS, "kpx", "csx", by="kncsx")
    assert t.shape == (25, 5)
    assert t.loc[(1, 1), 1] == 3      # kncsx 1: kpx 1, csx 1
    assert t.loc[(4, 5), 5] == 2      # kncsx 4: kpx 5, csx 5
    assert t.loc[(3, 3), 3] == 1
    assert t.to_numpy().sum() == 6
    assert t.loc[2].to_numpy().sum() == 0 and t.loc[5].to_numpy().sum() == 0
    long = discrete.count_table(DESIGNS, "kpx", "csx", by="kncsx", long=True)
    assert list(long.columns) == ["kncsx", "kpx", "csx", "count"] and len(long) == 125
    assert long["count"].sum() == 6
    row = long[(long.kncsx == 4) & (long.kpx == 5) & (long.csx == 5)]
    assert row["count"].tolist() == [2]


def test_arrays_work_like_dataframes():
    a = discrete.polylines(DESIGNS.to_numpy())
    pd.testing.assert_frame_equal(a, discrete.polylines(DESIGNS))


def test_count_table_refuses_unknown_or_repeated_parameters():
    with pytest.raises(ValueError, match="unknown parameter 'kz'"):
        discrete.count_table(DESIGNS, "kpx", "kz")
    with pytest.raises(ValueError, match="different"):
        discrete.count_table(DESIGNS, "kpx", "kpx")


def test_comparison_with_the_paper_gives_the_ratio():
    cmp = discrete.compare_counts({1: 78, 2: 49, 3: 0})
    assert cmp["paper_count"].tolist() == [39, 49, 137]  # Figs. 7(a), 8(a), 9(a)
    np.testing.assert_allclose(cmp["ratio"], [2.0, 1.0, 0.0])

