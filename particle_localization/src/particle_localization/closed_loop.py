"""Closed-loop localization runs in the labyrinth_sim core, without ROS.

For the unit tests and the benchmark: a simulated Burger with drifting
odometry and an LDS-01 drives by a scan-only wall follower while the
particle filter localizes it from a global initialization. Ground truth is
used only to pick start poses and to judge the result.

A run "converges" the first time the covariance diagonal (x, y, yaw) falls
below the gate; it succeeds if, at that very moment, the estimate is also
within the position and yaw tolerances. A filter that settles on a wrong
mode with a small covariance therefore fails the run, as it would fool a
localizer that waits for that gate.
"""

import math
import time

import numpy as np
from scipy import ndimage

from current_pos.planar import compose, inverse
from labyrinth_sim.lidar import MOUNT_X, MOUNT_Y, RANGE_MAX, RANGE_MIN, Lidar
from labyrinth_sim.robot import OdometryDrift, Robot
from labyrinth_sim.world import BURGER_CENTRE_OFFSET, BURGER_RADIUS
from particle_localization.motion_model import wrap
from particle_localization.particle_filter import ParticleFilter

COVARIANCE_GATE = 0.007
POSITION_TOLERANCE = 0.05
YAW_TOLERANCE = math.radians(3.0)
SCAN_PERIOD = 0.2   # s, the LDS-01's 5 Hz


def fitting_region(world, resolution=0.02):
    """Centres of the robot's footprint circle in the largest free region where
    it fits and can turn on the spot.

    Returns an (M, 2) array of candidate centres on a grid.
    """
    x0, y0, x1, y1 = world.bounds
    xs = np.arange(x0, x1, resolution) + 0.5 * resolution
    ys = np.arange(y0, y1, resolution) + 0.5 * resolution
    gx, gy = np.meshgrid(xs, ys)
    free = ~world.is_solid(gx, gy)
    # Turning on the spot swings the footprint circle around base_footprint,
    # so the circle needs room for twice its offset; one more cell covers
    # the raster's own rounding.
    room = BURGER_RADIUS + 2.0 * abs(BURGER_CENTRE_OFFSET) + resolution
    fits = ndimage.distance_transform_edt(free) * resolution > room
    labels, count = ndimage.label(fits)
    if not count:
        raise ValueError("%s: the robot fits nowhere" % world.name)
    largest = np.argmax(np.bincount(labels.ravel())[1:]) + 1
    inside = labels == largest
    return np.stack([gx[inside], gy[inside]], axis=1)


def random_start(world, region, rng):
    """A random collision-free base_footprint pose with its footprint centre in region."""
    while True:
        cx, cy = region[rng.randint(len(region))]
        yaw = rng.uniform(-math.pi, math.pi)
        pose = (cx - BURGER_CENTRE_OFFSET * math.cos(yaw), cy - BURGER_CENTRE_OFFSET * math.sin(yaw),
                yaw)
        if not world.footprint_collides(*pose):
            return pose


class WallFollower(object):
    """Follows the wall on one side at a fixed distance, from the scan alone.

    side: +1 follows the left wall, -1 the right one. When no wall is near
    on that side it arcs towards it for a while, then drives straight, so
    it neither spins on the spot in open rooms nor runs past every opening.
    """

    FRONT_CLEARANCE = 0.35   # m: closer than this ahead, turn on the spot
    LOST_WALL = 0.6          # m: no wall within this on the side
    ARC_STEPS = 12           # scans of arcing towards a lost wall before going straight

    def __init__(self, side=1, distance=0.28, speed=0.18):
        self.side = side
        self.distance = distance
        self.speed = speed
        self._lost_for = 0

    def command(self, ranges):
        """(linear, angular) for a 360-beam scan, beam i at i degrees."""
        r = np.asarray(ranges, dtype=float).copy()
        r[~(r > 0.0)] = np.inf   # 0.0 and NaN: no return, nothing there
        front = min(r[:31].min(), r[-30:].min())
        side_beams = r[45:136] if self.side > 0 else r[225:316]
        side = side_beams.min()
        if front < self.FRONT_CLEARANCE:
            self._lost_for = 0
            # Backing off a little while turning frees a footprint that
            # cannot swing round where it stands.
            return -0.05, -self.side * 1.5
        if side > self.LOST_WALL:
            self._lost_for += 1
            turn = 0.6 if self._lost_for <= self.ARC_STEPS else 0.0
            return self.speed, self.side * turn
        self._lost_for = 0
        return self.speed, -self.side * float(np.clip(4.0 * (self.distance - side), -1.2, 1.2))


def pose_error(estimate, truth):
    """(position error m, absolute yaw error rad)."""
    return (math.hypot(estimate[0] - truth[0], estimate[1] - truth[1]),
            abs(float(wrap(estimate[2] - truth[2]))))


def run_localization(world, map_data, resolution, origin, start, seed=0, max_time=120.0,
                     track_time=0.0, map_in_world=(0.0, 0.0, 0.0), **params):
    """Drive from start with a global initialization until the covariance gate passes.

    Returns a dict: converged (bool), success (bool), time (sim s of the
    first gate pass, or max_time), position_error, yaw_error, cpu_per_sim_s
    (filter CPU seconds per simulated second), particles (final count).
    With track_time > 0 the run goes on that long after the gate passed and
    tracking_errors holds the position error (m) of every update since.
    map_in_world: the map frame's pose in the world (a phase 1 map's frame
    is the world's start pose), to judge the estimate against the truth.
    """
    rng = np.random.RandomState(seed)
    robot = Robot(world, pose=start, drift=OdometryDrift(seed=seed))
    lidar = Lidar(world, seed=seed + 1)
    follower = WallFollower(side=1 if rng.uniform() < 0.5 else -1)
    pf = ParticleFilter(map_data, resolution, origin, range_max=RANGE_MAX, seed=seed + 2, **params)
    sensor_offset = (MOUNT_X, MOUNT_Y, 0.0)
    world_to_map = inverse(map_in_world)
    cpu = 0.0
    started = time.process_time()
    pf.global_localization()
    cpu += time.process_time() - started
    result = {"converged": False, "success": False, "time": max_time, "tracking_errors": []}
    while robot.time < (result["time"] + track_time if result["converged"] else max_time):
        scan = lidar.scan(robot.pose)
        started = time.process_time()
        updated = pf.update(robot.odom_pose, scan, lidar.beam_angles, sensor_offset, RANGE_MIN,
                            RANGE_MAX)
        cpu += time.process_time() - started
        truth = compose(world_to_map, robot.pose)
        if updated and result["converged"]:
            result["tracking_errors"].append(pose_error(pf.mean, truth)[0])
        elif updated and np.all(np.diag(pf.covariance) < COVARIANCE_GATE):
            position_error, yaw_error = pose_error(pf.mean, truth)
            result.update(converged=True, time=robot.time, position_error=position_error,
                          yaw_error=yaw_error,
                          success=position_error < POSITION_TOLERANCE and yaw_error < YAW_TOLERANCE)
            if track_time <= 0.0:
                break
        robot.command(*follower.command(scan))
        robot.step(SCAN_PERIOD)
    if not result["converged"]:
        result["position_error"], result["yaw_error"] = pose_error(pf.mean, compose(world_to_map, robot.pose))
    result["cpu_per_sim_s"] = cpu / max(robot.time, SCAN_PERIOD)
    result["particles"] = len(pf.particles)
    return result
