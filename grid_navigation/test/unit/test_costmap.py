import math

import numpy as np
import pytest

from grid_navigation import costmap


def test_inflation_follows_costmap_2d_decay():
    d = np.array([0.0, 0.05, 0.105, 0.15, 0.3, 0.49, 0.51])
    costs = costmap.inflation_costs(d, 0.105, 0.5, 80.0)
    assert costs[0] == costmap.LETHAL
    assert costs[1] == costmap.INSCRIBED and costs[2] == costmap.INSCRIBED
    assert costs[3] == int(252 * math.exp(-80 * (0.15 - 0.105)))
    assert costs[4] == int(252 * math.exp(-80 * (0.3 - 0.105)))
    assert costs[6] == 0


def test_unknown_and_outside_are_lethal_and_clearance_is_conservative():
    grid = np.zeros((20, 20), dtype=np.int8)
    grid[10, :] = 100
    grid[0:3, 0:3] = -1
    cm = costmap.costmap_from_occupancy(grid, 0.05, (0.0, 0.0, 0.0))
    assert cm.costs[10, 5] == costmap.LETHAL
    assert cm.costs[1, 1] == costmap.LETHAL
    assert cm.cost_at(-1.0, 0.2) == costmap.LETHAL
    # The wall cell row 10 spans y = 0.50..0.55; a cell centre at y = 0.725 is 0.175 away.
    assert 0.14 <= cm.distance[14, 10] <= 0.175
    x, y = cm.cell_to_world(14, 10)
    assert cm.world_to_cell(x, y) == (14, 10)


def test_rotated_origin_maps_points_consistently():
    grid = np.zeros((10, 10), dtype=np.int8)
    cm = costmap.costmap_from_occupancy(grid, 0.1, (1.0, 2.0, math.pi / 2))
    x, y = cm.cell_to_world(2, 3)
    assert cm.world_to_cell(x, y) == (2, 3)
    assert abs(x - (1.0 - 0.25)) < 1e-9 and abs(y - (2.0 + 0.35)) < 1e-9


@pytest.mark.parametrize("yaw", [0.0, 0.4])
def test_the_costmap_of_the_free_cells_box_has_the_whole_grids_costs(yaw):
    # As gmapping's map: a small room of known cells inside a large unknown grid.
    grid = np.full((120, 150), -1, dtype=np.int8)
    grid[40:70, 50:100] = 0
    grid[40, 50:100] = grid[69, 50:100] = grid[40:70, 50] = grid[40:70, 99] = 100
    grid[55, 60:80] = 100
    origin = (1.0, -2.0, yaw)
    whole = costmap.inflate(costmap.obstacle_cells(grid), 0.05, origin)
    cropped = costmap.costmap_from_occupancy(grid, 0.05, origin)
    assert cropped.shape[0] * cropped.shape[1] < whole.shape[0] * whole.shape[1] / 4
    rows, cols = np.mgrid[0:grid.shape[0], 0:grid.shape[1]]
    for row, col in zip(rows.ravel()[::7], cols.ravel()[::7]):
        x, y = whole.cell_to_world(row, col)
        assert cropped.cost_at(x, y) == whole.cost_at(x, y)
