"""The ROS messages of the simulated robot's readings, as its drivers publish them.

Shared by the simulator node and the recorded test bags (token_mission's
make_detection_bag.py), so both carry the drivers' quirks: a Pixy frame
without blocks has an empty header (zero stamp, no frame), as pixy_node's.
Stamps are rospy.Time; poses are planar (x, y, yaw). prefix: a team robot's
frame prefix ("tb3_0/"), empty for a robot alone.
"""
import math

from geometry_msgs.msg import Point, PointStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CompressedImage, LaserScan
from visualization_msgs.msg import Marker, MarkerArray

from current_pos.conversions import fill_pose, marker, stamped_transform
from labyrinth_sim import lidar
from labyrinth_sim.pixy import PIXY_FORWARD, PIXY_HEIGHT
from pixy_msgs.msg import PixyBlock, PixyData

PIXY_FRAME = "pixy_frame"   # pixy_node's default ~frame_id
CAMERA_FRAME = "raspicam"
SCAN_FRAME = "base_scan"    # turtlebot3_description's LDS-01 frame
SCAN_TIME = 1.0 / 5.0       # s per LDS-01 turn
# Odometry covariance like turtlebot3_core's: the diagonal only.
POSE_COVARIANCE = [0.001, 0, 0, 0, 0, 0, 0, 0.001, 0, 0, 0, 0, 0, 0, 1e5, 0, 0, 0,
                   0, 0, 0, 1e5, 0, 0, 0, 0, 0, 0, 1e5, 0, 0, 0, 0, 0, 0, 0.001]


def quaternion_from_rpy(roll, pitch, yaw):
    """(x, y, z, w) of fixed-axis roll, pitch, yaw rotations (REP-103)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def pixy_message(stamp, blocks, prefix=""):
    """PixyData for labyrinth_sim.pixy blocks seen at stamp."""
    msg = PixyData()
    if blocks:
        msg.header.stamp, msg.header.frame_id = stamp, prefix + PIXY_FRAME
    for block in blocks:
        b = PixyBlock(type=PixyBlock.NORMAL_SIGNITURE, signature=block.signature, angle=block.angle)
        b.roi.x_offset, b.roi.y_offset = block.x, block.y
        b.roi.width, b.roi.height = block.width, block.height
        msg.blocks.append(b)
    return msg


def camera_message(stamp, jpeg, prefix=""):
    """The Raspberry Pi camera's sensor_msgs/CompressedImage of one JPEG frame."""
    msg = CompressedImage(format="jpeg", data=jpeg)
    msg.header.stamp, msg.header.frame_id = stamp, prefix + CAMERA_FRAME
    return msg


def scan_message(stamp, ranges, prefix=""):
    """The LDS-01's sensor_msgs/LaserScan of one turn's ranges (a numpy array, m)."""
    msg = LaserScan()
    msg.header.stamp, msg.header.frame_id = stamp, prefix + SCAN_FRAME
    msg.angle_min = lidar.ANGLE_MIN
    msg.angle_increment = lidar.ANGLE_INCREMENT
    msg.angle_max = lidar.ANGLE_MIN + lidar.ANGLE_INCREMENT * (lidar.BEAM_COUNT - 1)
    msg.scan_time = SCAN_TIME
    msg.time_increment = SCAN_TIME / lidar.BEAM_COUNT
    msg.range_min, msg.range_max = lidar.RANGE_MIN, lidar.RANGE_MAX
    msg.ranges = ranges.tolist()
    return msg


def odometry_message(stamp, odom_frame, base_frame, pose, velocity):
    """nav_msgs/Odometry of the odometry pose and the (linear, angular) velocity."""
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id, msg.child_frame_id = stamp, odom_frame, base_frame
    fill_pose(msg.pose.pose, pose)
    msg.pose.covariance = POSE_COVARIANCE
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = velocity
    return msg


def point_message(stamp, frame_id, xy):
    """geometry_msgs/PointStamped at (x, y) on the floor."""
    msg = PointStamped()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.point.x, msg.point.y = xy[0], xy[1]
    return msg


def sensor_frames(stamp, base_frame, camera_model, prefix=""):
    """The Burger's sensor frames below base_frame: LDS-01, the camera (as fitted to the grid), the Pixy."""
    raspicam = stamped_transform(stamp, base_frame, prefix + CAMERA_FRAME, (camera_model.position[0],
                                                                   camera_model.position[1], 0.0),
                                 z=camera_model.position[2])
    r = raspicam.transform.rotation
    r.x, r.y, r.z, r.w = quaternion_from_rpy(*camera_model.rpy)
    pixy = stamped_transform(stamp, base_frame, prefix + PIXY_FRAME, (PIXY_FORWARD, 0.0, 0.0), z=PIXY_HEIGHT)
    r = pixy.transform.rotation
    r.x, r.y, r.z, r.w = quaternion_from_rpy(0.0, math.pi / 2, 0.0)  # looking straight down
    return [stamped_transform(stamp, base_frame, prefix + "base_link", (0.0, 0.0, 0.0), z=0.010),
            stamped_transform(stamp, prefix + "base_link", prefix + SCAN_FRAME, (lidar.MOUNT_X, lidar.MOUNT_Y, 0.0),
                              z=lidar.MOUNT_Z - 0.010),
            raspicam, pixy]


def world_markers(world, frame_id, stamp):
    """(true tokens as a MarkerArray, walls as one LINE_LIST Marker) of a labyrinth_sim World."""
    tokens = MarkerArray()
    for token in world.tokens:
        tokens.markers.append(marker("true_tokens", token.name, Marker.CUBE, (token.x, token.y, token.yaw),
                                     (token.size, token.size, 0.002), (0.8, 0.0, 0.0, 1.0), frame_id, stamp))
    walls = Marker(type=Marker.LINE_LIST, action=Marker.ADD, ns="walls")
    walls.header.frame_id, walls.header.stamp = frame_id, stamp
    walls.pose.orientation.w = 1.0
    walls.scale.x = 0.02
    walls.color.r = walls.color.g = walls.color.b = 0.9
    walls.color.a = 1.0
    for x1, y1, x2, y2 in world.segments:
        walls.points.extend([Point(x=x1, y=y1), Point(x=x2, y=y2)])
    return tokens, walls
