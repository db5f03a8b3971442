"""Burger drive: limits, ramps, timeout, clamping, wall contact, odometry drift."""

import math

import numpy as np
import pytest

from labyrinth_sim.robot import (ANGULAR_ACCEL, COMMAND_TIMEOUT, LINEAR_ACCEL, MAX_ANGULAR,
                                 MAX_LINEAR, OdometryDrift, Robot)
from labyrinth_sim.world import BURGER_CENTRE_OFFSET, BURGER_RADIUS, World


def room(size=4.0, thickness=0.1):
    """A closed square room, inside [0, size]^2."""
    half, t = size / 2.0, thickness
    return World.from_boxes("room", [
        (half, -t / 2, size + 2 * t, t, 0.0), (half, size + t / 2, size + 2 * t, t, 0.0),
        (-t / 2, half, t, size, 0.0), (size + t / 2, half, t, size, 0.0)], start=(half, half, 0.0))


def drive(robot, linear, angular, seconds, dt=0.02):
    for _ in range(int(round(seconds / dt))):
        robot.command(linear, angular)
        robot.step(dt)


def in_start_frame(robot, start):
    """The true pose relative to the start pose, comparable with odometry."""
    x0, y0, yaw0 = start
    dx, dy = robot.pose[0] - x0, robot.pose[1] - y0
    c, s = math.cos(yaw0), math.sin(yaw0)
    return (c * dx + s * dy, -s * dx + c * dy, math.atan2(math.sin(robot.pose[2] - yaw0),
                                                         math.cos(robot.pose[2] - yaw0)))


def test_speed_limits():
    robot = Robot(room(), drift=OdometryDrift.perfect())
    drive(robot, 5.0, 50.0, 1.0)   # long enough for both ramps (0.09 s and 0.89 s)
    assert robot.linear == pytest.approx(MAX_LINEAR)
    assert robot.angular == pytest.approx(MAX_ANGULAR)
    assert robot.odom_twist == pytest.approx((MAX_LINEAR, MAX_ANGULAR))


def test_acceleration_ramps():
    robot = Robot(room(), drift=OdometryDrift.perfect())
    robot.command(MAX_LINEAR, -MAX_ANGULAR)
    robot.step(0.04)
    assert robot.linear == pytest.approx(LINEAR_ACCEL * 0.04)
    assert robot.angular == pytest.approx(-ANGULAR_ACCEL * 0.04)
    robot.command(MAX_LINEAR, -MAX_ANGULAR)
    robot.step(0.4)
    assert robot.linear == pytest.approx(MAX_LINEAR)
    assert robot.angular == pytest.approx(-ANGULAR_ACCEL * 0.44)   # still ramping (needs 0.89 s)
    robot.command(0.0, 0.0)
    robot.step(0.02)
    assert robot.linear == pytest.approx(MAX_LINEAR - LINEAR_ACCEL * 0.02)


def test_command_timeout_stops_the_robot():
    robot = Robot(room(), drift=OdometryDrift.perfect())
    robot.command(0.2, 0.0)
    robot.step(COMMAND_TIMEOUT - 0.05)
    assert robot.linear == pytest.approx(0.2)
    robot.step(0.07)   # the command goes stale at 0.5 s, then the robot brakes
    # ~0.02 s of braking; the timeout is resolved to one substep (<= 0.01 s).
    assert 0.2 - LINEAR_ACCEL * 0.03 < robot.linear < 0.2 - LINEAR_ACCEL * 0.01
    robot.step(0.2)
    assert robot.linear == 0.0
    still = robot.pose
    robot.step(1.0)
    assert robot.pose == still
    assert robot.time == pytest.approx(COMMAND_TIMEOUT - 0.05 + 1.27)


def test_repeated_commands_keep_it_moving():
    robot = Robot(room(), drift=OdometryDrift.perfect())
    drive(robot, 0.1, 0.0, 2.0, dt=0.1)
    assert robot.linear == pytest.approx(0.1)
    assert robot.pose[0] - 2.0 == pytest.approx(0.1 * 2.0 - 0.1 ** 2 / (2 * LINEAR_ACCEL), abs=1e-3)


@pytest.mark.parametrize("linear,angular,expected", [
    (float("nan"), float("nan"), (0.0, 0.0)),
    (float("inf"), float("-inf"), (MAX_LINEAR, -MAX_ANGULAR)),
    (-1e300, 1e300, (-MAX_LINEAR, MAX_ANGULAR)),
    (0.1, -1.0, (0.1, -1.0)),
])
def test_commands_are_clamped(linear, angular, expected):
    robot = Robot(room(), drift=OdometryDrift.perfect())
    drive(robot, linear, angular, 1.0)
    assert (robot.linear, robot.angular) == pytest.approx(expected)
    assert all(math.isfinite(v) for v in robot.pose)


@pytest.mark.parametrize("heading_deg", range(0, 360, 15))
def test_full_speed_into_a_wall_stops_at_contact(heading_deg):
    world = room(size=1.6, thickness=0.02)   # thin walls: tunnelling would show
    yaw = math.radians(heading_deg)
    robot = Robot(world, pose=(0.8, 0.8, yaw), drift=OdometryDrift.perfect())
    bumped = False
    for _ in range(60):
        robot.command(MAX_LINEAR, 0.0)
        bumped |= robot.step(0.1)   # big steps: the robot substeps internally
        x, y, heading = robot.pose
        assert not world.footprint_collides(x, y, heading)
        assert 0.0 < x < 1.6 and 0.0 < y < 1.6
    assert bumped and robot.bumps > 0
    # In contact, not short of it: 2 mm further on, the footprint overlaps the wall.
    assert world.footprint_collides(x + 0.002 * math.cos(heading), y + 0.002 * math.sin(heading), heading)
    assert robot.pose[2] == pytest.approx(math.atan2(math.sin(yaw), math.cos(yaw)))


def test_can_back_away_after_a_bump():
    robot = Robot(room(size=1.6), pose=(0.8, 0.8, 0.0), drift=OdometryDrift.perfect())
    drive(robot, MAX_LINEAR, 0.0, 5.0)
    at_wall = robot.pose[0]
    drive(robot, -0.1, 0.0, 1.0)
    assert robot.pose[0] < at_wall - 0.05


def test_spinning_while_pushing_a_corner_never_overlaps():
    world = room(size=1.0, thickness=0.02)
    robot = Robot(world, pose=(0.5, 0.5, 0.7))
    for i in range(400):
        robot.command(MAX_LINEAR, MAX_ANGULAR * math.sin(i * 0.05))
        robot.step(0.05)
        assert not world.footprint_collides(*robot.pose)


def test_rejects_a_start_inside_a_wall():
    with pytest.raises(ValueError, match="overlaps a wall"):
        Robot(room(), pose=(0.05, 2.0, 0.0))


def test_perfect_odometry_matches_the_true_motion():
    robot = Robot(room(), drift=OdometryDrift.perfect())
    start = robot.pose
    drive(robot, 0.15, 0.6, 4.0)
    drive(robot, 0.2, -0.3, 3.0)
    assert robot.odom_pose == pytest.approx(in_start_frame(robot, start), abs=1e-9)


def test_wheel_scale_errors_scale_the_distance_but_leave_the_heading_to_the_imu():
    drift = OdometryDrift.perfect()
    drift.left_scale, drift.right_scale = 0.99, 1.03
    robot = Robot(room(), pose=(0.5, 2.0, 0.0), drift=drift)
    drive(robot, 0.2, 0.0, 5.0)
    travelled = robot.pose[0] - 0.5
    # The firmware's heading is the IMU's: unequal wheels do not bend the line.
    assert robot.odom_pose[2] == pytest.approx(0.0, abs=1e-12)
    assert robot.odom_pose[0] == pytest.approx(1.01 * travelled, rel=1e-9)


def test_gyro_bias_turns_the_heading_with_time_and_its_scale_with_the_turn():
    drift = OdometryDrift.perfect()
    drift.gyro_bias = 0.001
    robot = Robot(room(), pose=(0.8, 0.8, 0.0), drift=drift)
    drive(robot, 0.0, 0.0, 10.0)
    assert robot.odom_pose[2] == pytest.approx(0.001 * 10.0, rel=1e-6)
    drift.gyro_bias, drift.gyro_scale = 0.0, 1.02
    before = robot.odom_pose[2]
    drive(robot, 0.0, 1.0, 1.0)
    assert robot.odom_pose[2] - before == pytest.approx(1.02 * robot.pose[2], rel=1e-6)


def test_odometry_noise_grows_with_distance_as_modelled():
    sigma, errors = 0.01, []
    for seed in range(40):
        robot = Robot(room(), pose=(0.5, 2.0, 0.0), drift=OdometryDrift(0.0, sigma, seed))
        drive(robot, 0.2, 0.0, 5.0)
        errors.append(math.hypot(*robot.odom_pose[:2]) - (robot.pose[0] - 0.5))
    # Each wheel gets variance sigma^2 per metre; the mean of both, half that.
    expected = sigma * math.sqrt((robot.pose[0] - 0.5) / 2.0)
    assert 0.6 * expected < np.std(errors) < 1.5 * expected


def test_default_odometry_drifts_but_stays_realistic():
    robot = Robot(room())
    start = robot.pose
    drive(robot, 0.2, 0.4, 10.0)
    true = in_start_frame(robot, start)
    error = math.hypot(robot.odom_pose[0] - true[0], robot.odom_pose[1] - true[1])
    assert 1e-5 < error < 0.05 * 2.0   # nonzero, under 5 % of the 2 m driven
