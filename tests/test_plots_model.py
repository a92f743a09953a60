"""Fig. 1 (robusthunt.paper.plots_model): every element of the model is placed where the
model's matrices make it act, and the figure draws.

The expected counts and positions come from the paper's printed geometry (Appendix Table 1,
the vehicle file's [paper]) and the element counts of the vehicle file, not from the layout."""
import dataclasses
from collections import Counter

import matplotlib.pyplot as plt
import numpy as np
import pytest

from robusthunt.analysis import models
from robusthunt.model import car
from robusthunt.paper import plots_model


@pytest.fixture(scope="module")
def layout(vehicle):
    return plots_model.model_layout(models.load())


def test_every_element_is_placed_once(vehicle, layout):
    m = car.build_model(vehicle)
    assert [e.name for e in layout.elements] == [e.name for e in m.elements]
    # counted from the vehicle: per axle box (4 wheelsets x 2 sides) kpx, kpy, k_pz, c_pz; per air spring
    # (2 bogies x 2 sides) k_sx, k_sy, k_sz, c_sz; one anti-roll bar per bogie; the Maxwell dampers
    n_maxwell = 2 * 2 * vehicle.n_yd + 2 * vehicle.n_ld
    assert n_maxwell == 25 - 17                       # the paper's 25 coordinates minus the 17 body ones
    assert len(layout.elements) == 4 * 2 * 4 + 2 * 2 * 4 + 2 + n_maxwell
    kinds = Counter((e.kind, e.direction) for e in layout.elements)
    assert kinds == {("spring", "x"): 8 + 4, ("spring", "y"): 8 + 4, ("spring", "z"): 8 + 4, ("dashpot", "z"): 8 + 4,
                     ("spring", "roll"): 2, ("maxwell", "x"): 4 * vehicle.n_yd, ("maxwell", "y"): 2 * vehicle.n_ld}
    assert len(layout.bodies) == 7


def test_positions_follow_the_printed_geometry(layout):
    # Appendix Table 1 as printed: 2 l1 = 2000 mm, 2 l2 = 2200 mm, 2b = 2500 mm, 2L = 17375 mm, l_b = 480 mm
    l1, l2, b, L, lb = 1.0, 1.1, 1.25, 8.6875, 0.48
    by = {e.name: e for e in layout.elements}
    for i, wx in enumerate([L + b, L - b, -L + b, -L - b], start=1):
        for side, s in (("left", 1), ("right", -1)):
            e = by[f"primary_x_w{i}_{side}"]
            assert e.point[1] == pytest.approx(s * l1)
            assert abs(e.point[0] - wx) == pytest.approx(lb)          # the rotating arm's joint
            assert by[f"primary_z_w{i}_{side}"].point[:2] == pytest.approx((wx, s * l1))
            assert e.bodies == (f"wheelset{i}", f"frame{(i + 1) // 2}")
    for j, fx in ((1, L), (2, -L)):
        for side, s in (("left", 1), ("right", -1)):
            assert by[f"secondary_z_f{j}_{side}"].point[:2] == pytest.approx((fx, s * l2))
        assert by[f"antiroll_f{j}"].direction == "roll" and by[f"antiroll_f{j}"].point[:2] == pytest.approx((fx, 0))
    yaw = [e for e in layout.elements if e.name.startswith("yaw_damper")]
    assert all(e.direction == "x" and e.label == "$c_{sx}$, $k_{ncsx}$" for e in yaw)
    lat = [e for e in layout.elements if e.name.startswith("lateral_damper")]
    assert all(e.direction == "y" and e.point[1] == 0 for e in lat)
    assert sorted(e.slot for e in lat) == [0, 0, 1, 1]               # two dampers side by side per bogie


def test_a_point_that_is_not_the_matrices_one_is_refused(vehicle):
    m = car.build_model(vehicle)
    e = m.elements[0]
    moved = dataclasses.replace(e, point=(e.point[0], e.point[1] + 0.1, e.point[2]))
    bad = dataclasses.replace(m, elements=(moved, *m.elements[1:]))
    with pytest.raises(ValueError, match="does not match"):
        plots_model.model_layout(models.load(), bad)


def test_figure_draws_every_view_and_label(layout):
    fig = plots_model.model_figure(layout)
    assert len(fig.axes) == 3
    texts = {t.get_text() for ax in fig.axes for t in ax.texts}
    for label in ("$k_{px}$", "$k_{py}$", "$c_{sx}$, $k_{ncsx}$", "$c_{sy}$, $k_{ncsy}$", "$k_{pz}$", "$k_{sz}$",
                  "$k_{\\phi}$"):
        assert label in texts
    # (a) shows every element as a marker
    assert sum(len(line.get_xdata()) for line in fig.axes[0].lines if line.get_linestyle() == "None") == \
        len(layout.elements)
    fig.canvas.draw()
    assert np.asarray(fig.canvas.buffer_rgba()).std() > 0
    plt.close(fig)
