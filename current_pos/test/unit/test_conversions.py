"""current_pos.conversions: maps, poses, transforms and markers to messages and back."""
import math
import os

import numpy as np
import pytest
import rospy
from visualization_msgs.msg import Marker

from current_pos.conversions import (marker, msg_from_occupancy_map, occupancy_map_from_msg, planar_from_pose,
                                     planar_from_transform, pose_stamped, stamped_transform)
from map_files.map_io import OccupancyMap, load_map

LAB_MAP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "maps", "lab",
                       "5token_full", "saved-map.yaml")


def test_a_real_map_survives_the_round_trip_through_a_message():
    grid = load_map(LAB_MAP)
    msg = msg_from_occupancy_map(grid, 'map', rospy.Time(12, 5))
    assert (msg.info.width, msg.info.height) == (grid.data.shape[1], grid.data.shape[0])
    assert msg.header.frame_id == 'map' and msg.header.stamp == rospy.Time(12, 5)
    back = occupancy_map_from_msg(msg)
    assert np.array_equal(back.data, grid.data)
    assert back.resolution == pytest.approx(grid.resolution)
    assert back.origin == pytest.approx(grid.origin)


def test_row_zero_is_the_row_at_the_origin():
    data = np.zeros((2, 3), dtype=np.int8)
    data[0, 2] = 100  # bottom row, rightmost cell
    msg = msg_from_occupancy_map(OccupancyMap(data, 0.5, (1.0, 2.0, math.pi / 2)), 'map', rospy.Time(0))
    assert list(msg.data) == [0, 0, 100, 0, 0, 0]
    assert occupancy_map_from_msg(msg).origin == pytest.approx((1.0, 2.0, math.pi / 2))


def test_a_message_whose_data_does_not_fit_its_size_is_rejected():
    # A ValueError is what the inspector's on_map reports as an unreadable map.
    msg = msg_from_occupancy_map(OccupancyMap(np.zeros((20, 60), dtype=np.int8), 0.05,
                                              (0.0, 0.0, 0.0)), 'map', rospy.Time(0))
    msg.data = [0] * 100
    with pytest.raises(ValueError):
        occupancy_map_from_msg(msg)


def test_poses_transforms_and_markers_carry_the_planar_pose():
    pose = (1.5, -0.25, 2.0)
    stamped = pose_stamped(pose, 'map', rospy.Time(3))
    assert stamped.header.frame_id == 'map' and stamped.header.stamp == rospy.Time(3)
    assert planar_from_pose(stamped.pose) == pytest.approx(pose)
    transform = stamped_transform(rospy.Time(3), 'odom', 'base_footprint', pose, z=0.1)
    assert (transform.header.frame_id, transform.child_frame_id) == ('odom', 'base_footprint')
    assert planar_from_transform(transform) == pytest.approx(pose)
    assert transform.transform.translation.z == 0.1
    cube = marker('visited', 7, Marker.CUBE, pose, (0.1, 0.1, 0.01), (0.1, 0.8, 0.1, 1.0), 'map',
                  rospy.Time(3), z=0.2)
    assert (cube.ns, cube.id, cube.type, cube.action) == ('visited', 7, Marker.CUBE, Marker.ADD)
    assert planar_from_pose(cube.pose) == pytest.approx(pose) and cube.pose.position.z == 0.2
    assert (cube.scale.x, cube.color.g, cube.header.frame_id) == (0.1, pytest.approx(0.8), 'map')
