"""dhkin.book.grid: the grid search's counts, the band model and aliasing."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import dhkin
from dhkin.book import grid, paper
from dhkin.singularities import analyse


@pytest.fixture(scope="module")
def listing():
    robot = dhkin.load_robot("wam6_listing")
    return robot, analyse(robot)


def test_shift_zero_is_the_papers_search(listing):
    robot, result = listing
    det = result.blocks["det_J11"]
    assert grid.grid_counts(det, [0.0], variables=robot.symbols[1:3])[0] == len(
        paper.grid_search(det)) == 22


def test_aliasing_of_the_folded_elbow_line(listing):
    """The line theta3 = 326.31 deg is parallel to the rows: the count follows the offset."""
    robot, result = listing
    det = result.blocks["det_J11"]
    counts = grid.grid_counts(det, [0.0, 0.2, 0.31], variables=robot.symbols[1:3])
    assert counts.tolist() == [22, 50, 736]
    along = grid.grid_counts(result.blocks["det_J11"], [0.0, 0.31], variables=robot.symbols[1:3],
                             shift="theta2")
    assert abs(int(along[1]) - int(along[0])) < 20


def test_band_model_holds_for_curves_at_an_angle():
    """Lines crossing the grid at an irrational slope: N = 2 delta L / (|grad| h^2), any shift.

    sin(theta2 - k theta3) is zero on two lines across the square [0, 2 pi)^2, each of length
    2 pi sqrt(1 + k^2), where |grad| = sqrt(1 + k^2): N = 8 pi delta / h^2. A rational slope
    (or k = 1, through the grid points) would alias like the elbow line.
    """
    x, y = sp.symbols("theta2 theta3")
    f = sp.sin(x - sp.sqrt(2) / 3 * y)
    delta, h = 1e-3, np.deg2rad(1.0)
    expected = 8 * np.pi * delta / h**2
    counts = grid.grid_counts(f, np.linspace(0, 0.9, 10), step_deg=1.0, threshold=delta)
    assert np.all(np.abs(counts - expected) / expected < 0.05)
    aliased = grid.grid_counts(sp.sin(x - y), [0.0, 0.5], threshold=delta)
    assert aliased.tolist() == [720, 0]


def test_band_model_numbers_for_table_2():
    robot = dhkin.load_robot("wam6")
    model = grid.band_model(robot, analyse(robot), count=721)
    assert model["found"] == 8 and 6 < model["expected"] < 9
    assert np.isclose(model["length_deg"]["elbow"], 720)


def test_table4_reason_and_reach(listing):
    robot, result = listing
    found = paper.grid_search(result.blocks["det_J11"])
    text = grid.table4_reason(robot, result, found)
    assert "326.31" in text and "1.1$ cm" in text and "42°" in text and "325°" in text
    assert "folded" in grid.table4_reason(robot, result, found, short=True)
    reach = grid.elbow_line_reach(robot)
    assert np.isclose(reach["folded"], 0.5518 - np.hypot(0.45, 0.3))


def test_grid_shift_figure():
    fig = grid.grid_shift_figure({"a": [0, 3, 10]}, [0.0, 0.5, 0.9], line_deg=326.31)
    assert fig.layout.yaxis.type == "log" and "deg" in fig.layout.xaxis.title.text
    assert list(fig.data[0].customdata) == [0, 3, 10] and fig.data[0].y[0] == 0.5
    assert np.isclose(fig.layout.shapes[0].x0, 0.31)


def test_grid_counts_rejects_other_symbols():
    x, y, z = sp.symbols("theta2 theta3 theta4")
    with pytest.raises(ValueError, match="theta4"):
        grid.grid_counts(sp.sin(x) + z, [0.0])
    with pytest.raises(ValueError, match="shift"):
        grid.grid_counts(sp.sin(x), [0.0], shift="theta5")
