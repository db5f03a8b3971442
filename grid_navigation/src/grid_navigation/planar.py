"""Planar (SE(2)) pose algebra for poses carried in 3D ROS messages.

A pose is a tuple (x, y, yaw). The robot moves on the floor, so roll and pitch
of every transform it meets are zero and the planar part is all that matters.
"""
import math

import numpy as np


def yaw_from_quaternion(x, y, z, w):
    """Rotation about z of a quaternion (the yaw of ZYX Euler angles)."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def quaternion_from_yaw(yaw):
    """(x, y, z, w) of a pure rotation about z."""
    return (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def normalize_angle(angle):
    """Angle wrapped into [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def compose(a, b):
    """Pose b (given in frame A's child) expressed in frame A's parent: a * b."""
    ax, ay, ayaw = a
    bx, by, byaw = b
    c, s = math.cos(ayaw), math.sin(ayaw)
    return (ax + c * bx - s * by, ay + s * bx + c * by, normalize_angle(ayaw + byaw))


def transform_points(a, points):
    """(N, 2) points given in frame A's child expressed in frame A's parent, as compose does for one pose."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return np.stack([a[0] + c * points[:, 0] - s * points[:, 1], a[1] + s * points[:, 0] + c * points[:, 1]], axis=1)


def inverse(a):
    """The pose that undoes a: compose(a, inverse(a)) is the identity."""
    ax, ay, ayaw = a
    c, s = math.cos(ayaw), math.sin(ayaw)
    return (-c * ax - s * ay, s * ax - c * ay, normalize_angle(-ayaw))
