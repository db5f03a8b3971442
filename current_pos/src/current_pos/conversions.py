"""ROS messages to and from the plain values the algorithms take: planar poses, maps, markers.

Every node converts here, so that the quaternions, the row order of a map
(row 0 at the origin, as in map_io.OccupancyMap) and its origin's yaw are
handled once. A planar pose is (x, y, yaw).
"""
import numpy as np
from geometry_msgs.msg import PoseStamped, Quaternion, TransformStamped
from nav_msgs.msg import OccupancyGrid
from visualization_msgs.msg import Marker

from grid_navigation.planar import quaternion_from_yaw, yaw_from_quaternion
from map_files.map_io import OccupancyMap


def planar_from_pose(pose):
    """(x, y, yaw) of a geometry_msgs/Pose."""
    p, q = pose.position, pose.orientation
    return (p.x, p.y, yaw_from_quaternion(q.x, q.y, q.z, q.w))


def planar_from_transform(transform):
    """(x, y, yaw) of a geometry_msgs/TransformStamped's transform."""
    t, q = transform.transform.translation, transform.transform.rotation
    return (t.x, t.y, yaw_from_quaternion(q.x, q.y, q.z, q.w))


def fill_pose(pose_msg, pose):
    """Set a geometry_msgs/Pose to the planar pose."""
    pose_msg.position.x, pose_msg.position.y = pose[0], pose[1]
    q = pose_msg.orientation
    q.x, q.y, q.z, q.w = quaternion_from_yaw(pose[2])


def pose_stamped(pose, frame_id, stamp):
    """geometry_msgs/PoseStamped of a planar pose."""
    msg = PoseStamped()
    msg.header.frame_id, msg.header.stamp = frame_id, stamp
    fill_pose(msg.pose, pose)
    return msg


def marker(namespace, marker_id, marker_type, pose, scale, rgba, frame_id, stamp, z=0.0):
    """visualization_msgs/Marker (ADD) of marker_type at the planar pose, z up."""
    msg = Marker(ns=namespace, id=int(marker_id), type=marker_type, action=Marker.ADD)
    msg.header.frame_id, msg.header.stamp = frame_id, stamp
    fill_pose(msg.pose, pose)
    msg.pose.position.z = z
    msg.scale.x, msg.scale.y, msg.scale.z = scale
    msg.color.r, msg.color.g, msg.color.b, msg.color.a = rgba
    return msg


def stamped_transform(stamp, parent, child, pose, z=0.0):
    """geometry_msgs/TransformStamped placing child at the planar pose in parent (z up)."""
    msg = TransformStamped()
    msg.header.stamp, msg.header.frame_id, msg.child_frame_id = stamp, parent, child
    msg.transform.translation.x, msg.transform.translation.y, msg.transform.translation.z = pose[0], pose[1], z
    r = msg.transform.rotation
    r.x, r.y, r.z, r.w = quaternion_from_yaw(pose[2])
    return msg


def occupancy_map_from_msg(msg):
    """map_io.OccupancyMap of a nav_msgs/OccupancyGrid."""
    info = msg.info
    data = np.asarray(msg.data, dtype=np.int8).reshape(info.height, info.width)
    q = info.origin.orientation
    yaw = yaw_from_quaternion(q.x, q.y, q.z, q.w)
    return OccupancyMap(data, info.resolution, (info.origin.position.x, info.origin.position.y, yaw))


def msg_from_occupancy_map(grid, frame_id, stamp):
    """nav_msgs/OccupancyGrid of a map_io.OccupancyMap."""
    msg = OccupancyGrid()
    msg.header.frame_id, msg.header.stamp = frame_id, stamp
    msg.info.map_load_time = stamp
    msg.info.resolution = grid.resolution
    msg.info.height, msg.info.width = grid.data.shape
    x, y, yaw = grid.origin
    msg.info.origin.position.x, msg.info.origin.position.y = x, y
    msg.info.origin.orientation = Quaternion(*quaternion_from_yaw(yaw))
    msg.data = grid.data.ravel().tolist()
    return msg
