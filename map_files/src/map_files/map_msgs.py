"""nav_msgs/OccupancyGrid to and from map_io.OccupancyMap.

Every node that serves, saves or reads a map converts here, so the row order
(row 0 at the origin, as in both) and the origin's yaw are handled once.
"""
import numpy as np
from geometry_msgs.msg import Quaternion
from nav_msgs.msg import OccupancyGrid

from grid_navigation.planar import quaternion_from_yaw, yaw_from_quaternion
from map_files.map_io import OccupancyMap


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
