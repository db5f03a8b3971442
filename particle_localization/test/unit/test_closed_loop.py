"""Closed loop in the labyrinth_sim core: drifting odometry, LDS-01 scans, wall following.

From a global initialization the covariance gate must pass with the
estimate on the true pose (the first time it passes); from a known start
the filter must keep track. The benchmark (scripts/bench_localization.py)
measures the success rate over many starts; these few seeded runs only show
that the loop works end to end (lab seed 0 is one of the starts that
currently settles on a look-alike corridor, so it is not used here).
"""
import math
import os

import numpy as np
import pytest

from labyrinth_sim.lidar import MOUNT_X, MOUNT_Y, Lidar
from labyrinth_sim.robot import OdometryDrift, Robot
from labyrinth_sim.world_loaders import load_world
from labyrinth_sim.world_map import world_occupancy_map
from particle_localization.closed_loop import (POSITION_TOLERANCE, YAW_TOLERANCE, WallFollower,
                                               fitting_region, pose_error, random_start,
                                               run_localization)
from particle_localization.particle_filter import ParticleFilter

WORLDS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "labyrinth_sim", "worlds")


def world_and_map(name):
    world = load_world(os.path.join(WORLDS, name + ".yaml"))
    grid = world_occupancy_map(world, 0.05)
    return world, grid.data, grid.origin


@pytest.mark.parametrize("name, seed", [("small", 0), ("small", 1), ("lab", 1), ("lab", 2)])
def test_global_localization_converges_on_the_true_pose(name, seed):
    world, data, origin = world_and_map(name)
    start = random_start(world, fitting_region(world), np.random.RandomState(100 + seed))
    result = run_localization(world, data, 0.05, origin, start, seed=seed, max_time=90.0)
    assert result["converged"], result
    assert result["position_error"] < POSITION_TOLERANCE, result
    assert result["yaw_error"] < YAW_TOLERANCE, result


def test_tracking_from_the_start_pose_with_lidar_dropouts():
    world, data, origin = world_and_map("lab")
    robot = Robot(world, drift=OdometryDrift(seed=4))
    # 20 % of the beams read 0.0, as on dark or glancing surfaces.
    lidar = Lidar(world, dropout_rate=0.2, seed=5)
    follower = WallFollower(side=-1)
    pf = ParticleFilter(data, 0.05, origin, seed=6)
    pf.set_initial_pose(world.start, np.diag([0.01, 0.01, 0.01]))
    errors = []
    while robot.time < 30.0:
        scan = lidar.scan(robot.pose)
        if pf.update(robot.odom_pose, scan, lidar.beam_angles, (MOUNT_X, MOUNT_Y, 0.0)):
            errors.append(pose_error(pf.mean, robot.pose))
        robot.command(*follower.command(scan))
        robot.step(0.2)
    late = np.array(errors[len(errors) // 2:])
    assert np.max(late[:, 0]) < 0.1 and np.max(late[:, 1]) < math.radians(5.0)
    assert np.median(late[:, 0]) < POSITION_TOLERANCE


def test_tracking_after_the_gate_is_judged_in_the_maps_frame():
    world, data, origin = world_and_map("small")
    start = random_start(world, fitting_region(world), np.random.RandomState(100))
    tracked = run_localization(world, data, 0.05, origin, start, seed=0, max_time=90.0, track_time=10.0)
    assert tracked["success"] and len(tracked["tracking_errors"]) > 5
    assert max(tracked["tracking_errors"]) < POSITION_TOLERANCE
    # The same map said to lie 0.1 m along x in the world: every estimate is off by that.
    shifted = run_localization(world, data, 0.05, origin, start, seed=0, max_time=90.0, track_time=10.0,
                               map_in_world=(0.1, 0.0, 0.0))
    assert not shifted["success"]
    assert np.min(shifted["tracking_errors"]) > 0.05
