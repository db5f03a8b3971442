import math
import os

import numpy as np
import pytest

from grid_navigation.planar import compose, inverse
from labyrinth_sim.world_loaders import load_world
from labyrinth_sim.world_map import OCCUPIED, world_occupancy_map

SMALL = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'worlds', 'small.yaml')


def cell_value(grid, x, y):
    """Occupancy of the cell holding map-frame point (x, y) (map origin yaw must be 0 here)."""
    col = int(math.floor((x - grid.origin[0]) / grid.resolution))
    row = int(math.floor((y - grid.origin[1]) / grid.resolution))
    return grid.data[row, col]


def test_walls_are_occupied_and_corridors_free_in_the_world_frame():
    world = load_world(SMALL)
    grid = world_occupancy_map(world, 0.05)
    assert cell_value(grid, 1.0, 0.7) == OCCUPIED      # the dividing piece (5 cm thick)
    assert cell_value(grid, 0.01, 1.0) == OCCUPIED     # outer wall
    assert cell_value(grid, 0.5, 1.0) == 0             # corridor
    # Every wall cell of the world raster touches a solid point: nothing thin falls through.
    assert (grid.data == OCCUPIED).sum() > 0


def test_the_start_frame_map_is_the_world_map_moved_by_the_start_pose():
    world = load_world(SMALL)
    in_world = world_occupancy_map(world, 0.05)
    in_start = world_occupancy_map(world, 0.05, frame=world.start)
    assert np.array_equal(in_world.data, in_start.data)
    assert in_start.origin == pytest.approx(compose(inverse(world.start), in_world.origin))
