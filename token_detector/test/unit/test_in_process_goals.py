"""InProcessGoals: grid_navigation's navigator driving RevisitSighting's goals in the node."""

import math

import numpy as np

from grid_navigation.costmap import costmap_from_occupancy
from grid_navigation.planar import compose
from token_detector.behaviours import GOAL_ACTIVE, GOAL_FAILED, RevisitSighting
from token_detector.in_process_goals import BLIND_RANGE, InProcessGoals, blind_zone_walls
from token_detector.percepts import BASE_SCAN, Percepts
from token_detector.sightings import Sightings

from test_behaviours import corridor_map, seen


def test_the_navigator_drives_along_the_corridor_to_the_sighting():
    sightings = Sightings()
    seen(sightings, 2.0, 0.0)
    revisit = RevisitSighting(sightings, InProcessGoals())
    snapshot = Percepts(pose=(0.3, 0.0, 0.0), map=corridor_map(), time=10.0)
    assert revisit.applicable(snapshot)
    linear = 0.0
    for step in range(5):
        snapshot.time = 10.0 + 0.1 * step
        linear, angular = revisit.act(snapshot)
    assert linear > 0.0 and abs(angular) < 0.5
    assert sightings.sightings[0].attempts == 0


def test_a_step_that_planned_stops_and_its_stall_is_no_break():
    # A plan takes 0.1-0.3 s: seconds of sim time at 4x on a loaded machine.
    goals = InProcessGoals(resume_after=0.5)
    goal = (2.0, 0.0, 0.0)
    snapshot = Percepts(pose=(0.3, 0.0, 0.0), map=corridor_map(), time=10.0)
    goals.send(goal, snapshot)
    assert goals.drive(snapshot) == (0.0, 0.0)      # its percepts are as old as the plan took
    plan = goals.navigator.plan
    snapshot.time = 12.5
    goals.send(goal, snapshot)      # after the stall of a plan: on with it
    linear, _ = goals.drive(snapshot)
    assert goals.navigator.plan is plan and linear > 0.0
    # A break after a step that did not plan (another behaviour drove) plans afresh.
    snapshot.time = 14.0
    goals.send(goal, snapshot)
    assert goals.drive(snapshot) == (0.0, 0.0) and goals.navigator.plan is not plan
    assert goals.state() == GOAL_ACTIVE


def test_an_unreachable_sighting_fails_and_counts_as_an_attempt():
    sightings = Sightings(max_attempts=1)
    seen(sightings, 2.0, 0.0)
    goals = InProcessGoals()
    revisit = RevisitSighting(sightings, goals)
    snapshot = Percepts(pose=(0.3, 0.0, 0.0), map=corridor_map(closed_at=1.0), time=1.0)
    assert revisit.applicable(snapshot)
    assert revisit.act(snapshot) == (0.0, 0.0)
    assert goals.state() == GOAL_FAILED
    assert sightings.sightings[0].attempts == 1 and revisit.target is None
    assert not revisit.applicable(snapshot)


def scan_of(slam_map, pose, range_min=0.12):
    """Base-frame points of the map's walls the LiDAR at pose would return (not nearer than range_min)."""
    rows, cols = np.nonzero(slam_map.data == 100)
    xs = slam_map.origin[0] + (cols + 0.5) * slam_map.resolution
    ys = slam_map.origin[1] + (rows + 0.5) * slam_map.resolution
    lx, ly, _ = compose(pose, BASE_SCAN)
    seen_cells = np.hypot(xs - lx, ys - ly) >= range_min
    c, s = math.cos(pose[2]), math.sin(pose[2])
    dx, dy = xs[seen_cells] - pose[0], ys[seen_cells] - pose[1]
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=1)


def test_walls_the_lidar_cannot_see_come_from_the_map():
    slam_map = corridor_map()
    costmap = costmap_from_occupancy(slam_map.data, 0.05, slam_map.origin)
    # LiDAR 8.5 cm below the top wall's cells (y = 0.3 to 0.35): each is its lower edge.
    near = blind_zone_walls(costmap, (1.0, 0.215), (1.032, 0.215, 0.0))
    assert len(near) and np.all(np.hypot(near[:, 0] + 0.032, near[:, 1]) <= BLIND_RANGE + 1e-9)
    assert np.allclose(near[:, 1], 0.085)
    assert np.abs(near[:, 0] + 0.032).min() < 1e-9     # straight above it
    # 11 cm below them: the cells' centres would be out of range, their edges are not.
    assert len(blind_zone_walls(costmap, (1.0, 0.19), (1.032, 0.19, 0.0)))
    assert len(blind_zone_walls(costmap, (1.0, 0.0), (1.032, 0.0, 0.0))) == 0


def test_the_navigator_is_shown_the_walls_the_lidar_cannot_see():
    # Lab world, 2142 s into a search: a wall corner 12 cm from the LiDAR,
    # inside the LDS-01's minimum range, was missing from the scan and the
    # local controller drove into it.
    slam_map = corridor_map()
    goals = InProcessGoals()
    seen_by_navigator = []
    update = goals.navigator.update
    goals.navigator.update = lambda pose, obstacles, *others: (
        seen_by_navigator.append(obstacles), update(pose, obstacles, *others))[1]
    # LiDAR 9 cm from the face of the top wall (its cells span y = 0.3 to 0.35).
    pose = (0.8, 0.21, 0.0)
    scan = scan_of(slam_map, pose)
    snapshot = Percepts(pose=pose, map=slam_map, obstacles=scan)
    goals.send((2.5, 0.0, 0.0), snapshot)
    goals.drive(snapshot)
    (obstacles,) = seen_by_navigator
    extra = obstacles[len(scan):]
    assert len(extra) and np.allclose(extra[:, 1], 0.09)
    assert np.all(np.hypot(extra[:, 0] + 0.032, extra[:, 1]) <= BLIND_RANGE + 1e-9)
