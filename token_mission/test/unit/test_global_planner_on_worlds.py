"""The global planner on the simulator's worlds: plan lengths against the map's geodesic and
the true walls' shortest paths."""
import numpy as np

from grid_navigation import costmap, geodesic, global_planner
from grid_navigation.global_planner import make_plan
from labyrinth_sim.world_map import world_free_space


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
    free, free_origin = world_free_space(world, 0.105, 0.01)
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
