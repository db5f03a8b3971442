"""FreeSpace: where the robot's centre may stand on a costmap, and snapping points to it."""

import math

import numpy as np
import pytest

from grid_navigation.costmap import INSCRIBED, costmap_from_occupancy
from grid_navigation.geodesic import FreeSpace

RES = 0.05


def corridor():
    """A 3 m corridor along +x, 0.6 m wide between walls one cell thick, in unknown space."""
    grid = np.full((30, 80), -1, dtype=np.int8)
    grid[8:22, 5:67] = 100
    grid[9:21, 6:66] = 0
    return costmap_from_occupancy(grid, RES, (-0.3, -0.75, 0.0))


def test_the_grid_is_cropped_to_the_free_cells():
    costmap = corridor()
    space = FreeSpace(costmap)
    assert space.free.shape[0] < 12 and space.free[:, 0].any() and space.free[0, :].any()
    # Its cells are the costmap's.
    x, y = space.cell_centre(0, 0)
    assert costmap.cost_at(x, y) < INSCRIBED


def test_a_free_point_stays_and_a_point_by_the_wall_goes_to_the_nearest_free_cell():
    costmap = corridor()
    space = FreeSpace(costmap)
    assert space.open_point(1.0, 0.0, 0.3) == (1.0, 0.0)
    assert space.snap(1.0, 0.0, 0.3)[2] == 0.0
    x, y = space.open_point(1.0, 0.27, 0.3)      # 3 cm from the wall's face
    assert costmap.cost_at(x, y) < INSCRIBED and abs(x - 1.0) < 0.03 and 0.1 < y < 0.27
    row, col, step = space.snap(1.0, 0.27, 0.3)
    assert space.cell_centre(row, col) == (x, y) and step == pytest.approx(math.hypot(x - 1.0, y - 0.27))
    assert space.open_point(1.0, 0.27, 0.02) is None         # not within the radius asked for
    assert space.open_point(1.0, 2.0, 0.3) is None            # far outside the grid


def test_distances_run_along_the_free_space():
    space = FreeSpace(corridor())
    field = space.distances_from((0.5, 0.0))
    assert space.distance_at(field, (2.5, 0.0)) == pytest.approx(2.0, abs=0.06)
    assert space.distance_at(field, (2.5, 5.0)) == math.inf


def test_a_costmap_without_free_space_is_refused():
    costmap = costmap_from_occupancy(np.full((10, 10), 100, dtype=np.int8), RES, (0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="no free space"):
        FreeSpace(costmap)
