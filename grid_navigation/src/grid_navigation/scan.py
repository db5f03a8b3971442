"""Obstacle points from a LaserScan, in the robot's base frame."""

import math

import numpy as np


def scan_points(ranges, angle_min, angle_increment, range_min, range_max,
                sensor_pose=(0.0, 0.0, 0.0)):
    """(N, 2) array of the beams' hit points in the base frame.

    Beams without a usable return are dropped: 0.0 (the LDS-01's "no
    return", also what it reads for targets closer than range_min), inf,
    NaN, and anything outside [range_min, range_max]. sensor_pose is the
    sensor's (x, y, yaw) in the base frame.
    """
    ranges = np.asarray(ranges, dtype=float)
    angles = angle_min + angle_increment * np.arange(len(ranges))
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(ranges) & (ranges >= range_min) & (ranges <= range_max) & (ranges > 0.0)
    r, a = ranges[valid], angles[valid] + sensor_pose[2]
    return np.stack([sensor_pose[0] + r * np.cos(a), sensor_pose[1] + r * np.sin(a)], axis=1)
