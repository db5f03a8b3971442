"""What the behaviours see: one plain snapshot of the robot's senses.

The node fills a ``Percepts`` from its latest messages; tests build them by
hand. Everything here is plain data built by pure functions, so a behaviour's
decision depends on nothing but the snapshot (and its own small state).

LiDAR geometry follows the LDS-01 scan: beam angles counter-clockwise from
straight ahead, ranges measured from the sensor. A beam without return reads
0.0 (or anything below range_min); it means "nothing seen", never "touching".
"""

import math
from collections import namedtuple

import numpy as np

from grid_navigation.scan import scan_points

# Sector name -> (centre, half width) in degrees, counter-clockwise from the
# front. The seed looked at 30 degree wide cones; the rear is of no use to a
# robot that only drives forward.
SECTORS = {
    "front": (0.0, 15.0),
    "front_left": (45.0, 15.0),
    "left": (90.0, 15.0),
    "back_left": (135.0, 15.0),
    "front_right": (-45.0, 15.0),
    "right": (-90.0, 15.0),
    "back_right": (-135.0, 15.0),
}

# The beams that may show "the wall on the left": from a little right of the
# front (a wall straight ahead is the next wall to follow) round to the back.
LEFT_WALL_FROM_DEG = -15.0
LEFT_WALL_TO_DEG = 180.0

# The Burger's footprint seen from the LiDAR: base_scan sits 3.2 cm behind
# base_footprint, at the centre of the circle (radius 10.5 cm) round the
# robot's plate. PATH_HALF_WIDTH adds a margin for the LDS-01's +-1.5 cm
# near accuracy and for the body turning a little on the way.
FOOTPRINT_RADIUS = 0.105
PATH_HALF_WIDTH = FOOTPRINT_RADIUS + 0.02
BASE_SCAN = (-0.032, 0.0, 0.0)    # base_scan's (x, y, yaw) in base_footprint
RANGE_MAX = 3.5                   # m, LDS-01

WallPoint = namedtuple("WallPoint", "range bearing")
WallPoint.__doc__ = """Nearest LiDAR return: range (m) and bearing (rad, left positive)."""

Detection = namedtuple("Detection", "x y distance angle")
Detection.__doc__ = """A token seen by the camera, on the floor in the robot frame
(base_footprint: x forward, y left, metres), with its distance and bearing."""


class Percepts(object):
    """One snapshot of everything the behaviours may look at.

    sectors: sector name -> nearest range (m), math.inf when nothing is seen.
    left_wall: WallPoint of the nearest return on the left side, or None.
    pose: robot (x, y, yaw) in the map frame, or None while unknown.
    detections: camera Detections, nearest first.
    camera_pose: the map pose when the camera took those detections'
        frame; pose when not given.
    on_token: the Pixy (debounced) reports a token under the robot.
    pixy_points: map (x, y) of the floor under every Pixy block since the
        last snapshot, each placed with the pose when the Pixy saw it.
    tokens: registered tokens (objects with x and y in the map frame).
    free_ahead: how far (m) the robot can drive straight ahead before its
        footprint touches a LiDAR return (see free_ahead_from_ranges),
        math.inf when nothing is in the way.
    obstacles: (N, 2) array of the scan's returns in base_footprint.
    scan_pose: the map pose when the scan was taken (it is up to 0.2 s
        old), or None when not known.
    placed_scan: (stamp, returns in base_footprint as obstacles, odometry
        pose) of the newest scan whose odometry pose of its own time has come,
        or None: with the odometry late, scan_pose is the newest pose instead.
    map: the SLAM map (map_files.map_io.OccupancyMap), or None; the same
        object until a new map arrives.
    time: seconds (ROS time in the node).
    command: (linear, angular) the driver gave at its previous step, or None
        (none yet, or move_base drove); the driver fills it in (unstick).
    """

    def __init__(self, sectors=None, left_wall=None, pose=None, detections=(), camera_pose=None,
                 on_token=False, pixy_points=(), tokens=(), free_ahead=math.inf,
                 obstacles=None, scan_pose=None, placed_scan=None, map=None, time=0.0, command=None):
        self.sectors = dict((name, math.inf) for name in SECTORS)
        self.sectors.update(sectors or {})
        self.left_wall = left_wall
        self.free_ahead = float(free_ahead)
        self.pose = pose
        self.detections = list(detections)
        self._camera_pose = camera_pose
        self.on_token = bool(on_token)
        self.pixy_points = list(pixy_points)
        self.tokens = list(tokens)
        self.obstacles = np.zeros((0, 2)) if obstacles is None else obstacles
        self.scan_pose = scan_pose
        self.placed_scan = placed_scan
        self.map = map
        self.time = float(time)
        self.command = command

    @property
    def camera_pose(self):
        return self.pose if self._camera_pose is None else self._camera_pose

    def __repr__(self):
        return "Percepts(%r)" % self.__dict__


def _valid_returns(ranges, angle_min, angle_increment, range_min):
    """Bearings (rad, wrapped to [-pi, pi)) and ranges of the beams that saw something."""
    ranges = np.asarray(ranges, dtype=float)
    bearings = angle_min + angle_increment * np.arange(len(ranges))
    valid = np.isfinite(ranges) & (ranges >= range_min)
    bearings = np.mod(bearings[valid] + math.pi, 2.0 * math.pi) - math.pi
    return bearings, ranges[valid]


def _in_window(bearings, low_deg, high_deg):
    """Which bearings lie in [low, high] degrees, wrapping round +-180."""
    offset = np.mod(np.degrees(bearings) - low_deg, 360.0)
    return offset <= high_deg - low_deg + 1e-9


def sectors_from_ranges(ranges, angle_min, angle_increment, range_min=0.12):
    """Nearest range per SECTORS entry; math.inf where no beam saw anything."""
    bearings, values = _valid_returns(ranges, angle_min, angle_increment, range_min)
    sectors = {}
    for name, (centre, half_width) in SECTORS.items():
        inside = values[_in_window(bearings, centre - half_width, centre + half_width)]
        sectors[name] = float(inside.min()) if len(inside) else math.inf
    return sectors


def nearest_left_wall(ranges, angle_min, angle_increment, range_min=0.12):
    """WallPoint of the nearest return on the left side, or None."""
    bearings, values = _valid_returns(ranges, angle_min, angle_increment, range_min)
    inside = _in_window(bearings, LEFT_WALL_FROM_DEG, LEFT_WALL_TO_DEG)
    if not inside.any():
        return None
    bearings, values = bearings[inside], values[inside]
    nearest = int(np.argmin(values))
    return WallPoint(float(values[nearest]), float(bearings[nearest]))


def free_ahead_from_ranges(ranges, angle_min, angle_increment, range_min=0.12,
                          half_width=PATH_HALF_WIDTH):
    """Straight run (m) left before a disc of radius half_width round the LiDAR touches a return.

    The sectors cannot tell this: the front cone is only 30 degrees wide and
    a wall end 20-30 degrees off the heading (between the front and the
    front-left/right cones) or at the edge of a diagonal cone can be in the
    robot's way while every sector reads clear enough. A return at (x, y)
    in the LiDAR frame with |y| < half_width meets the disc after
    x - sqrt(half_width^2 - y^2) of driving; the nearest such return counts.
    math.inf when no return lies in the corridor ahead.
    """
    bearings, values = _valid_returns(ranges, angle_min, angle_increment, range_min)
    x, y = values * np.cos(bearings), values * np.sin(bearings)
    in_path = (x > 0.0) & (np.abs(y) < half_width)
    if not in_path.any():
        return math.inf
    run = x[in_path] - np.sqrt(half_width ** 2 - y[in_path] ** 2)
    return max(0.0, float(run.min()))


def scan_returns(ranges, angle_min, angle_increment, range_min=0.12, range_max=RANGE_MAX):
    """(N, 2) returns of one scan in base_footprint."""
    return scan_points(ranges, angle_min, angle_increment, range_min, range_max, BASE_SCAN)


def percepts_from_scan(ranges, angle_min, angle_increment, range_min=0.12, range_max=RANGE_MAX,
                       **others):
    """Percepts with the LiDAR part taken from one scan; others as Percepts."""
    return Percepts(sectors=sectors_from_ranges(ranges, angle_min, angle_increment, range_min),
                    left_wall=nearest_left_wall(ranges, angle_min, angle_increment, range_min),
                    free_ahead=free_ahead_from_ranges(ranges, angle_min, angle_increment,
                                                      range_min),
                    obstacles=scan_returns(ranges, angle_min, angle_increment, range_min, range_max),
                    **others)
