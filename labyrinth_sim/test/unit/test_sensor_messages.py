"""The simulated drivers' messages: what the robot's nodes read from them."""
import math

import numpy as np
import pytest
import rospy

from labyrinth_sim import lidar
from labyrinth_sim.pixy import PixyBlock
from labyrinth_sim.sensor_messages import (odometry_message, pixy_message, quaternion_from_rpy, scan_message,
                                           sensor_frames)

STAMP = rospy.Time(12, 500000000)


def rotate(q, v):
    """v rotated by the unit quaternion q = (x, y, z, w)."""
    x, y, z, w = q
    u = np.array([x, y, z])
    v = np.asarray(v, dtype=float)
    return 2.0 * u.dot(v) * u + (w * w - u.dot(u)) * v + 2.0 * w * np.cross(u, v)


def test_a_pixy_frame_without_blocks_has_the_drivers_empty_header():
    empty = pixy_message(STAMP, [])
    assert empty.header.stamp == rospy.Time(0) and empty.header.frame_id == "" and not empty.blocks
    seen = pixy_message(STAMP, [PixyBlock(1, 150, 100, 20, 14, 0)])
    assert seen.header.stamp == STAMP and seen.header.frame_id == "pixy_frame"
    assert (seen.blocks[0].roi.x_offset, seen.blocks[0].roi.width) == (150, 20)


def test_a_scan_covers_the_lidars_beams_in_its_frame():
    msg = scan_message(STAMP, np.full(lidar.BEAM_COUNT, 1.5))
    assert msg.header.frame_id == "base_scan" and len(msg.ranges) == lidar.BEAM_COUNT
    assert msg.angle_max == pytest.approx(msg.angle_min + (lidar.BEAM_COUNT - 1) * msg.angle_increment)
    assert msg.time_increment * lidar.BEAM_COUNT == pytest.approx(msg.scan_time)


def test_odometry_carries_pose_velocity_and_turtlebot3s_covariance():
    msg = odometry_message(STAMP, "odom", "base_footprint", (1.0, 2.0, math.pi / 2), (0.1, -0.5))
    assert (msg.header.frame_id, msg.child_frame_id) == ("odom", "base_footprint")
    assert msg.pose.pose.orientation.z == pytest.approx(math.sqrt(0.5))
    assert (msg.twist.twist.linear.x, msg.twist.twist.angular.z) == (0.1, -0.5)
    assert msg.pose.covariance[0] == msg.pose.covariance[35] == 0.001


def test_the_pixy_looks_straight_down_and_yaw_turns_about_z():
    assert rotate(quaternion_from_rpy(0.0, math.pi / 2, 0.0), (1.0, 0.0, 0.0)) == pytest.approx([0.0, 0.0, -1.0])
    assert rotate(quaternion_from_rpy(0.0, 0.0, math.pi / 2), (1.0, 0.0, 0.0)) == pytest.approx([0.0, 1.0, 0.0])


def test_the_sensor_frames_hang_below_the_base():
    class Camera(object):
        position, rpy = (0.07, 0.0, 0.12), (-1.9, 0.0, -1.57)

    frames = dict((t.child_frame_id, t) for t in sensor_frames(STAMP, "base_footprint", Camera()))
    assert set(frames) == {"base_link", "base_scan", "raspicam", "pixy_frame"}
    assert frames["base_scan"].header.frame_id == "base_link"
    assert frames["raspicam"].transform.translation.z == 0.12
