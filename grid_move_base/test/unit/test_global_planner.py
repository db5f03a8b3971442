import math

import numpy as np
import pytest

from grid_move_base import costmap, geodesic, global_planner
from grid_move_base.global_planner import PlanningError, make_plan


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


def random_goals(world, count, seed, min_clearance=0.15):
    rng = np.random.RandomState(seed)
    goals = []
    x_min, y_min, x_max, y_max = world.bounds
    while len(goals) < count:
        x, y = rng.uniform(x_min, x_max), rng.uniform(y_min, y_max)
        xs, ys = np.array([x]), np.array([y])
        if not world.is_solid(xs, ys)[0] and world.distance_to_walls(xs, ys)[0] > min_clearance:
            goals.append((x, y))
    return goals


def test_lengths_close_to_map_geodesic(lab):
    world, data, origin = lab
    cm = costmap.costmap_from_occupancy(data, 0.05, origin)
    free, free_origin = geodesic.costmap_free_space(cm)
    reference = geodesic.geodesic_distances(free, cm.resolution, free_origin, world.start)
    ratios = []
    for goal in random_goals(world, 25, seed=3):
        _, length = make_plan(cm, world.start, goal)
        best = geodesic.distance_at(reference, cm.resolution, free_origin, goal)
        if best > 1.0:
            ratios.append(length / best)
    assert len(ratios) >= 20
    # The path keeps 2 cm more than the inscribed radius round wall ends, the
    # reference none: a few percent longer, never shorter by more than the
    # reference's own grid error.
    assert np.median(ratios) < 1.05
    assert 0.98 < min(ratios) and max(ratios) < 1.05


def test_lengths_close_to_true_world_geodesic(small):
    # The issue 4 acceptance: within 5 % of the shortest path of the Burger's
    # circle in the true walls (1 cm reference), not just in the 5 cm map.
    world, data, origin = small
    cm = costmap.costmap_from_occupancy(data, 0.05, origin)
    free, free_origin = geodesic.world_free_space(world, 0.105, 0.01)
    reference = geodesic.geodesic_distances(free, 0.01, free_origin, world.start)
    ratios = []
    for goal in random_goals(world, 25, seed=4):
        path, length = make_plan(cm, world.start, goal)
        best = geodesic.distance_at(reference, 0.01, free_origin, goal)
        if best > 1.0:
            ratios.append(length / best)
        # A 5 cm map can put a wall 1.5 cm nearer than its conservative clearance says, so the
        # plan may graze a real wall by that much (the controller goes round what it sees), no more.
        xs, ys = zip(*global_planner.densify(path, 0.01))
        assert world.distance_to_walls(np.array(xs), np.array(ys)).min() > 0.105 - 0.015
    assert len(ratios) >= 10
    assert max(ratios) < 1.05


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
