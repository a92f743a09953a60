"""robusthunt.paper.plots and plots_stability: every figure function on small synthetic data (no model evaluation)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402
from matplotlib.collections import LineCollection, PathCollection  # noqa: E402

from robusthunt.paper import plots, plots_stability  # noqa: E402

PARAMS = list(plots.PARAMS)


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def polylines(rows):
    df = pd.DataFrame(rows, columns=PARAMS + ["count"])
    df["share"] = df["count"] / df["count"].sum()
    return df


def texts(fig):
    out = []
    for ax in fig.axes:
        out += [ax.get_xlabel(), ax.get_ylabel(), ax.get_title()]
        if hasattr(ax, "get_zlabel"):
            out.append(ax.get_zlabel())
    return " | ".join(out)


def test_style_is_the_package_style():
    with plots.style():
        assert plt.rcParams["font.size"] == 8 and plt.rcParams["savefig.bbox"] == "tight"
    assert plots.param_label("csx") == r"$c_{sx}$ (kN s/m)"


def test_design_results_draws_one_line_per_design_and_polyline():
    rng = np.random.default_rng(0)
    fig = plots.design_results(rng.random((7, 6)), polylines([[1, 2, 3, 4, 5, 1, 3], [2, 2, 2, 2, 2, 2, 1]]))
    a, b = fig.axes[:2]
    assert len(a.collections[0].get_segments()) == 7
    segs = sum(len(c.get_segments()) for c in b.collections if isinstance(c, LineCollection))
    assert segs == 2
    assert "normalised value" in a.get_ylabel() and "interval" in b.get_ylabel()
    with pytest.raises(ValueError):
        plots.design_results(np.zeros((3, 5)), polylines([]))


def test_design_results_with_nothing():
    fig = plots.design_results(np.zeros((0, 6)), polylines([]))
    assert "0 passing designs" in fig.axes[0].get_title()


def test_bar3d_counts_panels_and_totals():
    c = np.zeros((5, 5, 5), int)
    c[0, 1, 2] = 4
    c[2, 0, 0] = 3
    fig = plots.bar3d_counts(c, "kpx", "csx", "kncsx")
    assert len(fig.axes) == 6
    totals = [p.get_height() for p in fig.axes[5].patches]
    assert totals == [4, 0, 3, 0, 0]
    assert "k_{px}" in texts(fig) and "Min" in fig.axes[0].get_title()
    with pytest.raises(ValueError, match=r"\(5, 5, 5\)"):
        plots.bar3d_counts(np.zeros((5, 5)), "kpx", "csx", "kncsx")


def test_index_boxplots_one_box_per_nonempty_group():
    rng = np.random.default_rng(1)
    def g(n):
        return pd.DataFrame(rng.random((n, 4)), columns=["zeta_low", "zeta_norm", "std_par", "std_lambda"])
    fig = plots.index_boxplots({"A": g(10), "B": g(0), "C": g(5)}, thresholds={"zeta_low": (-0.4, 0.05)})
    assert len(fig.axes) == 4
    for ax in fig.axes:
        assert len(ax.patches) == 2      # boxes of A and C; B is empty
        assert [t.get_text() for t in ax.get_xticklabels()] == ["A", "B", "C"]
    assert len(fig.axes[0].get_lines()) > 2 and fig.axes[0].get_ylabel() == "index value (-)"


def test_condition_designs_counts_grid():
    norm = np.full((3, 6), 0.5)
    bins = np.array([[1, 1, 1, 1, 1, 1], [1, 2, 3, 4, 5, 5], [5, 5, 5, 5, 5, 5]])
    fig = plots.condition_designs(norm, bins, {"s1 (paper)": np.linspace(0, 1, 6)}, title="x")
    grid = fig.axes[1].images[0].get_array()
    assert grid.shape == (5, 6) and grid[0, 0] == 2 and grid[4, 5] == 2 and grid.sum() == 18
    assert fig.axes[0].get_legend() is not None
    with pytest.raises(ValueError):
        plots.condition_designs(norm, bins[:2])
    plots.condition_designs(np.zeros((0, 6)), np.zeros((0, 6), int))   # empty condition draws
    assert fig.axes[0].get_title() == "(a) 3 designs: x"                  # names no condition: no paper count


def test_condition_designs_title_carries_the_papers_count():
    """Figs. 7-9: our count beside the paper's, read from robusthunt/data/paper/counts.csv here."""
    import pandas as pd

    from robusthunt import paths
    counts = pd.read_csv(paths.PAPER_COUNTS, comment="#").set_index("condition")["count"]
    names = pd.read_csv(paths.CONDITIONS, comment="#").set_index("condition")["name"]
    norm, bins = np.full((2, 6), 0.5), np.ones((2, 6), int)
    for k in counts.index:
        fig = plots.condition_designs(norm, bins, title=f"{names[k]}, index")
        assert fig.axes[0].get_title() == f"(a) 2 designs (paper: {counts[k]:,}): {names[k]}, index"
    fig = plots.condition_designs(norm, bins, title="any", published=7)
    assert fig.axes[0].get_title() == "(a) 2 designs (paper: 7): any"


def _locus(by, values):
    rows = []
    for x in values:
        for mode, (f, z) in enumerate([(1.0, -0.3), (6.0, -0.1), (20.0, -0.05)]):
            rows.append({"speed_kmh": x if by == "speed_kmh" else 350.0, "conicity": x if by == "conicity" else 0.17,
                         "mode": mode, "zeta": z + 1e-4 * x, "freq_hz": f, "hunting": mode == 1})
    return pd.DataFrame(rows)


def test_root_loci_draw_modes_below_fmax_with_growing_symbols():
    loci = {"$s_1$": _locus("speed_kmh", np.linspace(20, 800, 5)), "$s_2$": _locus("speed_kmh", [100, 200])}
    fig = plots_stability.root_loci(loci, "speed_kmh", f_max_hz=15.0)
    ax = fig.axes[0]
    pts = [c for c in ax.collections if isinstance(c, PathCollection)]
    assert sum(len(c.get_offsets()) for c in pts) == 10       # the 20 Hz mode is not drawn
    sizes = pts[1].get_sizes()                                  # hunting points, by speed
    assert np.all(np.diff(sizes) > 0)
    assert "Hz" in ax.get_ylabel() and "zeta" in ax.get_xlabel()
    assert not fig.axes[2].get_visible()
    with pytest.raises(ValueError):
        plots_stability.root_loci(loci, "time")
    fig = plots_stability.root_loci({"a": _locus("conicity", np.linspace(0.02, 0.5, 4))}, "conicity", marker="o")
    assert "conicity" in fig.legends[0].get_title().get_text()


def test_zeta_contours_shapes_and_zero_line():
    v, lam = np.linspace(100, 600, 6), np.linspace(0.02, 0.5, 7)
    z = (v[:, None] - 400) / 1000 + 0 * lam
    fig = plots_stability.zeta_contours({"a": z, "b": z - 0.2}, v, lam)
    a, b = fig.axes[:2]
    assert "km/h" in a.get_ylabel() and "conicity" in a.get_xlabel()
    assert len(a.collections) == len(b.collections) + 1      # the zeta = 0 line only where zeta changes sign
    assert len(a.get_lines()) == 2                             # the two Table 1 conditions
    with pytest.raises(ValueError, match="shape"):
        plots_stability.zeta_contours({"a": z.T}, v, lam)


def test_modes_and_funnel():
    t = pd.DataFrame({"freq_hz": [1.0, 5.0], "zeta": [-0.1, -0.3], "share_wheelset": [0.2, 0.7],
                      "share_frame": [0.3, 0.3], "share_carbody": [0.5, 0.0], "hunting": [True, False]})
    fig = plots_stability.mode_shares(t)
    assert len(fig.axes[0].patches) == 6 and "hunting" in fig.axes[0].get_xticklabels()[0].get_text()
    st = pd.DataFrame({"stage": ["zeta_low", "zeta_norm", "std_lambda", "std_par"], "reached": [10, 9, 4, 4],
                       "passed": [9, 4, 4, 2]})
    fig = plots.search_funnel(st, 10)
    assert [p.get_width() for p in fig.axes[0].patches] == [10, 9, 4, 4, 2]


def test_save_writes_pdf_and_png(tmp_path):
    fig = plots.search_funnel(pd.DataFrame({"stage": ["zeta_low"], "reached": [2], "passed": [1]}), 2)
    out = plots.save(fig, tmp_path / "f", "x")
    assert [p.suffix for p in out] == [".pdf", ".png"] and all(p.stat().st_size > 1000 for p in out)
    assert out[1].read_bytes()[:4] == b"\x89PNG" and out[0].read_bytes()[:4] == b"%PDF"
