"""ROBOTIS LDS-01 laser distance sensor as mounted on the TurtleBot3 Burger.

Like the real driver (hls_lfcd_lds_driver) a scan has 360 beams, one per
degree, the first at angle 0 (straight ahead) and counting
counter-clockwise; valid ranges are 0.12 to 3.5 m and a beam with no
return, or a target closer than 0.12 m, reads 0.0. Publishing at SCAN_RATE
(~5 Hz) is the node's job.

Range noise follows the LDS-01 datasheet accuracy, +-15 mm for 0.12-0.5 m
and +-5 % for 0.5-3.5 m. The datasheet figure is taken as a 2-sigma bound:
errors are gaussian with sigma = half the bound, clipped to the bound. An
optional dropout rate makes random beams read 0.0, as dark or glancing
surfaces do on the real sensor.

Ray casting is exact against the world's oriented wall segments. To stay
well under a millisecond on map worlds with thousands of segments, each
scan keeps only segments that face the sensor and lie within range, then
pairs each segment with just the beams inside its angular extent, so the
work grows with what the sensor sees rather than with beams x segments.
"""

import math

import numpy as np

from labyrinth_sim.raycast import SegmentCaster

SCAN_RATE = 5.0             # Hz: the LDS-01 turns at about 300 rpm
BEAM_COUNT = 360
ANGLE_MIN = 0.0
ANGLE_INCREMENT = 2.0 * math.pi / BEAM_COUNT
ANGLE_MAX = 2.0 * math.pi   # what the real driver reports, although 359 deg is the last beam
RANGE_MIN = 0.12
RANGE_MAX = 3.5
NEAR_LIMIT = 0.5            # datasheet boundary between the two accuracy bands
NEAR_ACCURACY = 0.015       # metres, for 0.12-0.5 m
FAR_ACCURACY = 0.05         # fraction of range, for 0.5-3.5 m

# Mounting on the Burger (base_scan in the URDF), relative to base_footprint.
MOUNT_X = -0.032
MOUNT_Y = 0.0
MOUNT_Z = 0.172



def accuracy_bound(ranges):
    """Datasheet accuracy (+- metres) at each true range."""
    ranges = np.asarray(ranges, dtype=float)
    return np.where(ranges < NEAR_LIMIT, NEAR_ACCURACY, FAR_ACCURACY * ranges)


class Lidar(object):
    """Simulated LDS-01 scans of a World."""

    def __init__(self, world, noise=True, dropout_rate=0.0, seed=0,
                 mount=(MOUNT_X, MOUNT_Y, MOUNT_Z)):
        self.noise = noise
        self.dropout_rate = float(dropout_rate)
        self.mount = mount
        self.rng = np.random.RandomState(seed)
        self.beam_angles = ANGLE_MIN + ANGLE_INCREMENT * np.arange(BEAM_COUNT)
        self.set_world(world)

    def set_world(self, world):
        """Scan world from now on (its walls changed)."""
        self.world = world
        self._caster = SegmentCaster(world.segments)

    def sensor_pose(self, pose):
        """World (x, y, yaw) of the sensor for a base_footprint pose."""
        x, y, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        return (x + c * self.mount[0] - s * self.mount[1],
                y + s * self.mount[0] + c * self.mount[1], yaw)

    def true_ranges(self, sensor_x, sensor_y, sensor_yaw):
        """Exact distance along each beam to the first wall; inf where none."""
        # The beams sweep above walls lower than the sensor.
        if self.world.wall_height <= self.mount[2]:
            return np.full(BEAM_COUNT, np.inf)
        ranges, _ = self._caster.cast(sensor_x, sensor_y, sensor_yaw + ANGLE_MIN, ANGLE_INCREMENT,
                                      BEAM_COUNT, RANGE_MAX)
        return ranges

    def scan(self, pose):
        """One scan (float32 array of 360 ranges) from base_footprint pose."""
        ranges = self.true_ranges(*self.sensor_pose(pose))
        if self.noise:
            finite = np.isfinite(ranges)
            bound = accuracy_bound(ranges[finite])
            error = np.clip(self.rng.normal(0.0, 0.5, bound.shape), -1.0, 1.0) * bound
            ranges[finite] += error
        no_return = ~np.isfinite(ranges) | (ranges < RANGE_MIN) | (ranges > RANGE_MAX)
        if self.dropout_rate > 0.0:
            no_return |= self.rng.random_sample(BEAM_COUNT) < self.dropout_rate
        ranges[no_return] = 0.0
        return ranges.astype(np.float32)
