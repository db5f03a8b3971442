import math
import os

import numpy as np
import pytest

from labyrinth_sim.lidar import ANGLE_INCREMENT, ANGLE_MIN, MOUNT_X, MOUNT_Y, RANGE_MAX, RANGE_MIN, Lidar
from labyrinth_sim.world_loaders import load_world
from scan_matching_slam.slam import WALL_DIRECTION_SCANS, ScanMatchingSlam, range_sigma
from scan_matching_slam.wall_heading import wall_direction, wrap_quarter

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'labyrinth_sim', 'worlds')


def sensor_points(lidar, pose):
    """End points of the usable returns in the sensor frame, and their range noise."""
    ranges = lidar.scan(pose)
    angles = ANGLE_MIN + ANGLE_INCREMENT * np.arange(len(ranges))
    usable = np.isfinite(ranges) & (ranges > RANGE_MIN) & (ranges < RANGE_MAX)
    r, a = ranges[usable], angles[usable]
    return np.stack([r * np.cos(a), r * np.sin(a)], axis=1), range_sigma(r)


@pytest.mark.parametrize('yaw', [0.0, 0.3, -0.7, 2.0])
def test_the_walls_direction_is_the_heading_modulo_a_quarter_turn(yaw):
    world = load_world(os.path.join(WORLDS, 'lab.yaml'))
    lidar = Lidar(world, noise=False)
    pose = (1.5, 0.9, yaw)
    points, sigmas = sensor_points(lidar, pose)
    phi, sigma = wall_direction(points, sigmas)
    # The lab's walls run along x and y: in the sensor frame they lie at -heading.
    assert wrap_quarter(phi + lidar.sensor_pose(pose)[2]) == pytest.approx(0.0, abs=1e-3)
    assert 0.0 < sigma < 0.005


def test_with_range_noise_the_error_stays_within_its_sigma():
    world = load_world(os.path.join(WORLDS, 'lab.yaml'))
    lidar = Lidar(world, seed=4)
    rng = np.random.RandomState(2)
    normalised = []
    while len(normalised) < 40:
        pose = (rng.uniform(0.2, 5.5), rng.uniform(0.2, 7.5), rng.uniform(-math.pi, math.pi))
        if world.footprint_collides(*pose):
            continue
        points, sigmas = sensor_points(lidar, pose)
        phi, sigma = wall_direction(points, sigmas)
        normalised.append(wrap_quarter(phi + lidar.sensor_pose(pose)[2]) / sigma)
    assert np.percentile(np.abs(normalised), 90) < 2.5


def test_no_straight_walls_no_direction():
    angles = np.linspace(-math.pi, math.pi, 360, endpoint=False)
    circle = np.stack([np.cos(angles), np.sin(angles)], axis=1)   # a round room, 1 m across
    assert wall_direction(circle, np.full(len(angles), 0.01)) is None
    assert wall_direction(np.zeros((5, 2)), np.full(5, 0.01)) is None


def test_standing_scans_settle_the_walls_direction_then_turns_do_not_move_it():
    world = load_world(os.path.join(WORLDS, 'small.yaml'))
    lidar = Lidar(world, seed=1)
    slam = ScanMatchingSlam((MOUNT_X, MOUNT_Y, 0.0))
    for _ in range(WALL_DIRECTION_SCANS):
        slam.add_scan((0.0, 0.0, 0.0), lidar.scan(world.start), ANGLE_MIN, ANGLE_INCREMENT, RANGE_MIN)
    # small starts facing +y along its walls: in the map frame they run along 0 and pi/2.
    assert slam.wall_direction == pytest.approx(0.0, abs=0.003)
    settled = slam.wall_direction
    x, y, yaw = world.start
    for step in range(1, 8):   # turning on the spot, odometry 2 % short of the truth
        turn = 0.1 * step
        slam.add_scan((0.0, 0.0, 0.98 * turn), lidar.scan((x, y, yaw + turn)), ANGLE_MIN, ANGLE_INCREMENT,
                      RANGE_MIN)
        assert slam.pose[2] == pytest.approx(turn, abs=0.005)
    assert slam.wall_direction == settled


def test_orthogonal_walls_off_leaves_the_heading_to_the_scan_matcher():
    world = load_world(os.path.join(WORLDS, 'small.yaml'))
    lidar = Lidar(world, seed=1)
    slam = ScanMatchingSlam((MOUNT_X, MOUNT_Y, 0.0), orthogonal_walls=0.0)
    for _ in range(WALL_DIRECTION_SCANS + 1):
        slam.add_scan((0.0, 0.0, 0.0), lidar.scan(world.start), ANGLE_MIN, ANGLE_INCREMENT, RANGE_MIN)
    assert slam.wall_direction is None
