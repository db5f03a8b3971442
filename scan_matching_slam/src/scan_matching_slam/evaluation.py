"""Closed-loop evaluation of the SLAM in the labyrinth_sim core, without ROS.

Shared by the unit tests, the benchmark and the simulator rostest:

- ``lattice_tour``: a route that visits every reachable point of a square
  lattice laid over the world from the start pose (depth-first, driving back
  along the way it came), so every corridor of a labyrinth gets mapped;
- ``WaypointDriver``: turn on the spot, then drive straight, to each waypoint;
  it steers by the true pose: it is the test's scaffolding, not the mission;
- ``run_closed_loop``: robot, lidar and SLAM stepped together;
- ``wall_accuracy``: the share of the map's occupied cells near a true wall;
- ``lost_walls``: the true walls the map lets a planner through.
"""

import math
import time

import numpy as np
from scipy import ndimage

from current_pos.planar import compose, inverse, normalize_angle
from labyrinth_sim.lidar import ANGLE_INCREMENT, ANGLE_MIN, MOUNT_X, MOUNT_Y, RANGE_MIN, Lidar
from labyrinth_sim.robot import Robot
from scan_matching_slam.occupancy_grid import OCCUPIED, UNKNOWN


def _clear(world, xs, ys, clearance):
    xs, ys = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    return (~world.is_solid(xs, ys)) & (world.distance_to_walls(xs, ys) >= clearance)


def lattice_tour(world, spacing, clearance=0.15):
    """Waypoints (world x, y) of a depth-first tour of the free lattice points.

    The lattice has the start position as one of its points; a point is free
    with clearance metres to every wall, and two neighbours are joined when
    the straight line between them keeps that clearance.
    """
    sx, sy = world.start[0], world.start[1]
    xmin, ymin, xmax, ymax = world.bounds
    i_range = range(-int((sx - xmin) / spacing), int((xmax - sx) / spacing) + 1)
    j_range = range(-int((sy - ymin) / spacing), int((ymax - sy) / spacing) + 1)
    free = set()
    for i in i_range:
        for j in j_range:
            if _clear(world, [sx + i * spacing], [sy + j * spacing], clearance)[0]:
                free.add((i, j))
    t = np.linspace(0.0, 1.0, max(2, int(spacing / 0.02)))

    def joined(a, b):
        xs = sx + spacing * (a[0] + t * (b[0] - a[0]))
        ys = sy + spacing * (a[1] + t * (b[1] - a[1]))
        return bool(_clear(world, xs, ys, clearance).all())

    # Iterative depth-first search; every step forward is later retraced.
    visited = {(0, 0)}
    stack = [(0, 0)]
    tour = []
    while stack:
        here = stack[-1]
        for di, dj in ((1, 0), (0, 1), (-1, 0), (0, -1)):
            there = (here[0] + di, here[1] + dj)
            if there in free and there not in visited and joined(here, there):
                visited.add(there)
                stack.append(there)
                tour.append(there)
                break
        else:
            stack.pop()
            if stack:
                tour.append(stack[-1])
    return [(sx + i * spacing, sy + j * spacing) for i, j in tour]


class WaypointDriver(object):
    """Turn towards the next waypoint, then drive to it; None when done."""

    def __init__(self, waypoints, tolerance=0.03, speed=0.2, turn_speed=1.5):
        self.waypoints = list(waypoints)
        self.tolerance = tolerance
        self.speed = speed
        self.turn_speed = turn_speed

    def command(self, pose):
        """(linear, angular) for the true pose, or None after the last waypoint."""
        while self.waypoints:
            gx, gy = self.waypoints[0]
            distance = math.hypot(gx - pose[0], gy - pose[1])
            if distance > self.tolerance:
                break
            self.waypoints.pop(0)
        else:
            return None
        error = normalize_angle(math.atan2(gy - pose[1], gx - pose[0]) - pose[2])
        angular = max(-self.turn_speed, min(self.turn_speed, 3.0 * error))
        if abs(error) > 0.2:
            return 0.0, angular
        return min(self.speed, 1.5 * distance), angular


class ClosedLoopResult(object):
    """What a run produced: the SLAM, pose errors (m) at processed scans, times."""

    def __init__(self, slam, errors, sim_time, slam_cpu_time, bumps):
        self.slam = slam
        self.errors = np.asarray(errors)
        self.sim_time = sim_time
        self.slam_cpu_time = slam_cpu_time
        self.bumps = bumps


def run_closed_loop(world, waypoints, slam, drift=None, seed=0, dt=1.0 / 30.0,
                    scan_period=0.2, time_limit=3600.0, settle_time=2.0):
    """Drive the waypoints with a drifting Robot, feeding every scan to slam.

    The robot first stands settle_time seconds at the start, as token_detector
    does (its ~settle_time) so the SLAM sees the walls from a known heading.
    """
    robot = Robot(world, drift=drift)
    lidar = Lidar(world, seed=seed)
    driver = WaypointDriver(waypoints)
    to_map = inverse(world.start)    # the map frame is the start pose
    errors = []
    cpu = 0.0
    next_scan = 0.0
    while robot.time < time_limit:
        if robot.time >= next_scan - 1e-9:
            next_scan += scan_period
            ranges = lidar.scan(robot.pose)
            started = time.process_time()
            processed = slam.add_scan(robot.odom_pose, ranges, ANGLE_MIN, ANGLE_INCREMENT, RANGE_MIN)
            cpu += time.process_time() - started
            if processed:
                truth = compose(to_map, robot.pose)
                errors.append(math.hypot(slam.pose[0] - truth[0], slam.pose[1] - truth[1]))
        command = driver.command(robot.pose) if robot.time >= settle_time else (0.0, 0.0)
        if command is None:
            break
        robot.command(*command)
        robot.step(dt)
    return ClosedLoopResult(slam, errors, robot.time, cpu, robot.bumps)


def lidar_offset():
    """The LDS-01 mount in base_footprint, as the SLAM's sensor_offset."""
    return (MOUNT_X, MOUNT_Y, 0.0)


def wall_accuracy(world, grid_data, origin, resolution, tolerance=0.05):
    """Share of occupied cells whose centre lies within tolerance of a true wall.

    grid_data: occupancy grid (100 occupied) in the map frame, whose origin
    (x, y) is its lower-left corner; the map frame is the world's start pose.
    Cell centres inside a wall count as distance 0. Returns (share, count).
    """
    rows, cols = np.nonzero(np.asarray(grid_data) == OCCUPIED)
    if not len(rows):
        return 0.0, 0
    xs = origin[0] + (cols + 0.5) * resolution
    ys = origin[1] + (rows + 0.5) * resolution
    x0, y0, yaw = world.start
    c, s = math.cos(yaw), math.sin(yaw)
    wx, wy = x0 + c * xs - s * ys, y0 + s * xs + c * ys
    near = world.is_solid(wx, wy)
    far = ~near
    # The epsilon keeps a centre exactly tolerance away (a cell beside the
    # one holding the wall face) from failing on rounding.
    near[far] = world.distance_to_walls(wx[far], wy[far]) <= tolerance + 1e-9
    return float(near.mean()), len(rows)


def lost_walls(world, grid_data, origin, resolution, map_in_world=None, step=0.01, min_length=0.1):
    """Stretches of true wall the map has lost: [(length m, (x, y) in the map frame)], longest first.

    A point inside a wall (sampled every step metres) is lost when no
    occupied or unknown cell, what a planner takes for an obstacle, lies
    within one cell of the cell holding it: a planner would drive through.
    Touching lost points form a stretch, as long as its longer extent;
    stretches shorter than min_length are left out (the planner's
    inflation closes them). grid_data and origin as in wall_accuracy;
    map_in_world: the map frame's pose in the world (default: the start).
    """
    data = np.asarray(grid_data)
    blocking = ndimage.binary_dilation((data == OCCUPIED) | (data == UNKNOWN), np.ones((3, 3), bool))
    xmin, ymin, xmax, ymax = world.bounds
    wx, wy = np.meshgrid(np.arange(xmin, xmax, step), np.arange(ymin, ymax, step))
    solid = world.is_solid(wx.ravel(), wy.ravel()).reshape(wx.shape)
    x0, y0, yaw = world.start if map_in_world is None else map_in_world
    c, s = math.cos(yaw), math.sin(yaw)
    xs = c * (wx - x0) + s * (wy - y0)
    ys = -s * (wx - x0) + c * (wy - y0)
    cols = np.floor((xs - origin[0]) / resolution).astype(int)
    rows = np.floor((ys - origin[1]) / resolution).astype(int)
    inside = (rows >= 0) & (rows < data.shape[0]) & (cols >= 0) & (cols < data.shape[1])
    lost = np.zeros(solid.shape, bool)   # beyond the map: never seen, and no way there either
    seen = solid & inside
    lost[seen] = ~blocking[rows[seen], cols[seen]]
    labels, count = ndimage.label(lost, np.ones((3, 3), bool))
    stretches = []
    for i, box in enumerate(ndimage.find_objects(labels)):
        length = step * max(box[0].stop - box[0].start, box[1].stop - box[1].start)
        if length >= min_length:
            r, k = ndimage.center_of_mass(labels[box] == i + 1)
            r, k = int(round(r)) + box[0].start, int(round(k)) + box[1].start
            stretches.append((length, (float(xs[r, k]), float(ys[r, k]))))
    return sorted(stretches, reverse=True)
