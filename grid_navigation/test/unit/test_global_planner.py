import math

import numpy as np
import pytest

from grid_navigation import costmap, geodesic, global_planner
from grid_navigation.global_planner import PlanningError, make_plan


def open_room():
    grid = np.zeros((60, 60), dtype=np.int8)
    grid[0, :] = grid[-1, :] = grid[:, 0] = grid[:, -1] = 100
    return grid


def test_straight_line_in_open_room():
    cm = costmap.costmap_from_occupancy(open_room(), 0.05, (0.0, 0.0, 0.0))
    path, length = make_plan(cm, (0.5, 0.6), (2.4, 2.1))
    assert path[0] == (0.5, 0.6) and path[-1] == (2.4, 2.1)
    assert length == pytest.approx(math.hypot(1.9, 1.5), rel=0.01)


def test_a_start_near_the_grid_edge_plans():
    # A narrow grid: the start's escape disc reaches past its top and bottom rows.
    grid = np.zeros((8, 60), dtype=np.int8)
    grid[0, :] = grid[-1, :] = grid[:, 0] = grid[:, -1] = 100
    cm = costmap.costmap_from_occupancy(grid, 0.05, (0.0, 0.0, 0.0))
    path, length = make_plan(cm, (0.3, 0.2), (2.5, 0.2), inscribed_radius=0.05)
    assert length == pytest.approx(2.2, rel=0.01)


def test_bad_goals_have_reasons():
    grid = open_room()
    grid[30, :] = 100   # seals the top half off
    cm = costmap.costmap_from_occupancy(grid, 0.05, (0.0, 0.0, 0.0))
    cases = [((5.0, 1.0), global_planner.REASON_OUTSIDE_MAP),
             ((1.0, 1.52), global_planner.REASON_IN_OBSTACLE),
             ((1.0, 2.5), global_planner.REASON_NO_PATH)]
    for goal, reason in cases:
        with pytest.raises(PlanningError) as error:
            make_plan(cm, (1.0, 0.5), goal)
        assert error.value.reason == reason


def test_densify_keeps_corners_and_spacing():
    dense = global_planner.densify([(0, 0), (1, 0), (1, 0.5)], 0.1)
    assert (1, 0) in [tuple(p) for p in dense]
    steps = np.hypot(*np.diff(np.array(dense), axis=0).T)
    assert steps.max() <= 0.1 + 1e-9
    assert global_planner.path_length(dense) == pytest.approx(1.5)


def test_the_way_to_a_point_off_the_grid_is_unknown_not_an_error():
    free = np.ones((10, 10), bool)
    field = geodesic.geodesic_distances(free, 0.1, (0.0, 0.0), (0.05, 0.05))
    assert geodesic.distance_at(field, 0.1, (0.0, 0.0), (0.95, 0.05)) == pytest.approx(0.9)
    for point in ((1.2, 0.5), (0.5, -0.05), (-0.05, 0.5)):
        assert geodesic.distance_at(field, 0.1, (0.0, 0.0), point) == math.inf
