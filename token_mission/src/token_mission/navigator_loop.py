"""Drive a Navigator in a simulated world without ROS, for tests and benchmarks.

The robot and lidar are labyrinth_sim's (``Robot``, ``Lidar``), passed in, so
this package does not need the simulator at run time. Localization is
perfect: the navigator gets the robot's true pose, in a map frame equal to
the world frame. Commands go out every control period, scans come every
scan period (the LDS-01's 5 Hz), as in the ROS node.
"""

import math

from grid_navigation.navigator import ACTIVE
from grid_navigation.scan import scan_points

LIDAR_RANGE_MIN = 0.12
LIDAR_RANGE_MAX = 3.5


def lidar_points(lidar, pose):
    """Scan points in the base frame from a labyrinth_sim Lidar at the true pose."""
    ranges = lidar.scan(pose)
    return scan_points(ranges, 0.0, 2.0 * math.pi / len(ranges), LIDAR_RANGE_MIN, LIDAR_RANGE_MAX,
                       sensor_pose=(lidar.mount[0], lidar.mount[1], 0.0))


class Outcome(object):
    """How one goal ended: final navigator state, reason, sim time taken, bumps."""

    def __init__(self, state, reason, duration, bumps, pose):
        self.state = state
        self.reason = reason
        self.duration = duration
        self.bumps = bumps
        self.pose = pose


def drive_to(navigator, robot, lidar, goal, control_period=0.1, scan_period=0.2, max_time=300.0):
    """Send goal and run until the navigator is done (or max_time of sim time)."""
    start_time = robot.time
    bumps_before = robot.bumps
    navigator.set_goal(goal, robot.pose, robot.time)
    obstacles, scan_pose = lidar_points(lidar, robot.pose), robot.pose
    next_scan = robot.time + scan_period
    while navigator.state == ACTIVE and robot.time - start_time < max_time:
        if robot.time >= next_scan - 1e-9:
            obstacles, scan_pose = lidar_points(lidar, robot.pose), robot.pose
            next_scan += scan_period
        v, w = navigator.update(robot.pose, obstacles, robot.time, control_period, scan_pose)
        robot.command(v, w)
        robot.step(control_period)
    return Outcome(navigator.state, navigator.reason, robot.time - start_time,
                   robot.bumps - bumps_before, robot.pose)
