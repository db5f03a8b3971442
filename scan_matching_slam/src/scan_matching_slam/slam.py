"""Occupancy grid SLAM by scan-to-map matching, a stand-in for gmapping.

gmapping runs a particle filter whose particles each carry a map; with the
LDS-01 in a labyrinth of short corridors, one well matched trajectory is
enough, so this keeps a single pose and map (like Hector SLAM or
Cartographer's local SLAM without loop closure):

1. predict: move the last corrected pose by the odometry increment since the
   last processed scan;
2. correct: match the scan against the map built so far (ScanMatcher) around
   the prediction;
3. update: integrate the scan into the log-odds grid from the corrected pose.

With ``orthogonal_walls``, step 1 also takes the heading the scan's walls
measure (wall_heading): labyrinth walls meet at right angles, so the
heading modulo a quarter turn is observed absolutely and the map cannot
slowly turn as it grows.

Like gmapping, a scan is only processed after the robot moved linear_update
metres or turned angular_update radians, so a standing robot does not keep
reinforcing its own errors. As in gmapping, map -> odom starts as the
identity: the map frame is odometry's origin (the robot's start pose), not
wherever the robot happened to be when the first scan arrived, which on a
busy machine can be long after it started driving. ``map_to_odom`` is the
correction a node publishes as tf map -> odom.

Beams: a range of 0 (the LDS-01's "no return") or outside (range_min,
max_range) carries no information and is dropped. Returns within
max_urange mark their end cell occupied and the cells before it free.
Returns between max_urange and max_range are too noisy to place an obstacle
but still prove that the first max_urange metres of the beam are free.
"""

import math

import numpy as np

from current_pos.planar import compose, inverse, normalize_angle
from scan_matching_slam.occupancy_grid import LogOddsGrid
from scan_matching_slam.scan_matcher import NormalDistributionMap, ScanMatcher, transform_points
from scan_matching_slam.wall_heading import wall_direction, wrap_quarter

# gmapping's parameter names; values tuned for the LDS-01 on a Burger.
DEFAULTS = {
    'delta': 0.05,            # map resolution, m per cell
    # Beams used for the map and matching, m. All of the LDS-01's returns:
    # the long glancing beams down a corridor hold the heading best, and
    # cutting them at 3 m kept only the short-erring returns of walls near
    # 3 m, pulling those walls closer (lab, seeds 0-4: pose max 5.1 -> 4.2 cm).
    'maxUrange': 3.5,
    'maxRange': 3.5,          # longest valid return of the sensor, m
    'xmin': -10.0, 'ymin': -10.0, 'xmax': 10.0, 'ymax': 10.0,   # initial map extent, m
    'linearUpdate': 0.05,     # process a scan after this much travel, m
    'angularUpdate': 0.05,    # ... or this much rotation, rad
    'linear_window': 0.10,    # correlative search half-width, m
    'angular_window': 0.10,   # correlative search half-width, rad
    'sigma': 0.05,            # correlative search likelihood spread, m
    'ndt_window': 3,          # cells across the window of each cell's hit Gaussian
    # Odometry increment noise (1 sigma). The Burger's wheel odometry measures
    # distance well (scale errors of ~0.5 %) but heading poorly: a 0.5 %
    # difference between the wheels turns the estimate by ~0.05 rad per metre,
    # always the same way. A tight heading prior would feed that bias into
    # the map; a loose one leaves heading to the scan, which sees it best.
    'odom_sigma_xy': 0.002,        # m, floor
    'odom_sigma_xy_scale': 0.01,   # ... plus this share of the distance travelled
    'odom_sigma_yaw': 0.05,        # rad, floor
    'odom_sigma_yaw_scale': 0.05,  # ... plus this share of the turn and the travel
    # Neighbouring beams see the same wall with the same pose error, so they
    # are far from independent; inflating each beam's sigma by this factor
    # keeps one scan from overruling odometry on the strength of its count.
    'beam_sigma_factor': 1.5,
    # Not in gmapping: the labyrinth's walls all run along two perpendicular
    # directions (lattice pieces), so each scan measures the heading modulo a
    # quarter turn and the map stays straight (see wall_heading). 0 turns it
    # off, for rooms built otherwise.
    'orthogonal_walls': 1.0,
}


# Scans whose view of the walls settles their direction in the map frame.
WALL_DIRECTION_SCANS = 10
# Odometry motion (m, rad) since the last processed scan below which the robot stands still.
STANDING_STILL = (0.002, 0.002)


def range_sigma(ranges):
    """LDS-01 range noise (1 sigma): half its datasheet accuracy, +-15 mm up to
    0.5 m and +-5 % beyond."""
    return np.where(ranges < 0.5, 0.0075, 0.025 * ranges)


class ScanMatchingSlam(object):
    """Single-trajectory occupancy grid SLAM.

    sensor_offset: pose (x, y, yaw) of the laser in the base frame.
    Other keyword arguments: the names in DEFAULTS.
    """

    def __init__(self, sensor_offset=(0.0, 0.0, 0.0), **params):
        unknown = set(params) - set(DEFAULTS)
        if unknown:
            raise ValueError("unknown SLAM parameters: %s" % ", ".join(sorted(unknown)))
        self.params = dict(DEFAULTS, **params)
        p = self.params
        if not 0.0 < p['maxUrange'] <= p['maxRange']:
            raise ValueError("need 0 < maxUrange (%g) <= maxRange (%g)" % (p['maxUrange'], p['maxRange']))
        self.sensor_offset = tuple(float(v) for v in sensor_offset)
        self.grid = LogOddsGrid(p['delta'], (p['xmin'], p['ymin'], p['xmax'], p['ymax']))
        self.matcher = ScanMatcher(p['linear_window'], p['angular_window'], p['sigma'],
                                   beam_sigma_factor=p['beam_sigma_factor'])
        self.pose = None            # corrected base pose in the map frame
        self.map_to_odom = None
        self.last_odom = None       # odometry pose at the last processed scan
        self.processed_scans = 0
        self.last_inlier_fraction = 0.0
        self.wall_direction = None  # rad modulo a quarter turn, in the map frame, once settled
        self.wall_votes = np.zeros(3)  # scans, precision-weighted cos and sin of 4 x direction

    def scan_points(self, ranges, angle_min, angle_increment, range_min):
        """Base-frame end points of usable hits, and of beams cut at maxUrange."""
        ranges = np.asarray(ranges, dtype=float)
        angles = angle_min + angle_increment * np.arange(len(ranges))
        valid = np.isfinite(ranges) & (ranges > range_min) & (ranges < self.params['maxRange'])
        hit = valid & (ranges <= self.params['maxUrange'])
        cut = valid & ~hit
        sx, sy, syaw = self.sensor_offset
        points = []
        for mask, length in ((hit, ranges[hit]), (cut, self.params['maxUrange'])):
            beam = np.stack([length * np.cos(angles[mask]), length * np.sin(angles[mask])], axis=1)
            points.append(transform_points((sx, sy, syaw), beam))
        return points[0], points[1]

    def odometry_information(self, step):
        """Inverse covariance of an odometry increment step (dx, dy, dyaw).

        Wheel odometry errs by a share of what the wheels rolled (scale
        errors, slip) plus a small floor; turning on the spot errs mostly
        in yaw.
        """
        p = self.params
        travel = math.hypot(step[0], step[1])
        sigma_xy = p['odom_sigma_xy'] + p['odom_sigma_xy_scale'] * travel
        sigma_yaw = p['odom_sigma_yaw'] + p['odom_sigma_yaw_scale'] * (abs(step[2]) + travel)
        return np.diag([sigma_xy ** -2, sigma_xy ** -2, sigma_yaw ** -2])

    def wall_heading_prior(self, measured, predicted, information):
        """The odometry prior (predicted pose, information) with the heading the walls measure.

        measured: (phi, sigma), the walls' direction in the base frame
        (wall_heading.wall_direction).
        """
        phi, sigma = measured
        heading = predicted[2] + wrap_quarter(self.wall_direction - phi - predicted[2])
        odometry_weight, wall_weight = information[2, 2], sigma ** -2
        yaw = (odometry_weight * predicted[2] + wall_weight * heading) / (odometry_weight + wall_weight)
        information = information.copy()
        information[2, 2] += wall_weight
        return (predicted[0], predicted[1], yaw), information

    def beams(self, hits):
        """Bearings (rad, base frame) and range noise (m) of the beams to base-frame end points."""
        beam_x, beam_y = hits[:, 0] - self.sensor_offset[0], hits[:, 1] - self.sensor_offset[1]
        return np.arctan2(beam_y, beam_x), range_sigma(np.hypot(beam_x, beam_y))

    def vote_wall_direction(self, measured, yaw):
        """Add one scan's view of the walls' direction in the map frame, seen from heading yaw.

        The first WALL_DIRECTION_SCANS scans with walls settle it (their
        mean, modulo a quarter turn, weighed by precision): one scan alone
        errs by a few milliradians, which would turn the whole map. Scans
        taken standing still at the start pose vote with its exact heading;
        once the robot moves, with the corrected one.
        """
        phi, sigma = measured
        folded, weight = 4.0 * (yaw + phi), sigma ** -2
        self.wall_votes += (1.0, weight * math.cos(folded), weight * math.sin(folded))
        if self.wall_votes[0] >= WALL_DIRECTION_SCANS:
            self.wall_direction = wrap_quarter(0.25 * math.atan2(self.wall_votes[2], self.wall_votes[1]))

    def local_map(self, pose):
        """Normal distributions map around pose, as far as a scan can reach."""
        p = self.params
        reach = p['maxUrange'] + p['linear_window'] + 0.5
        rows, cols = self.grid.cells(np.array([pose[0] - reach, pose[0] + reach]),
                                     np.array([pose[1] - reach, pose[1] + reach]))
        height, width = self.grid.shape
        r0, r1 = np.clip(rows, 0, height)
        c0, c1 = np.clip(cols, 0, width)
        origin = (self.grid.origin[0] + c0 * self.grid.resolution,
                  self.grid.origin[1] + r0 * self.grid.resolution)
        return NormalDistributionMap(self.grid.hit_stats[:, :, r0:r1, c0:c1], origin, self.grid.resolution,
                                     int(p['ndt_window']))

    def add_scan(self, odom_pose, ranges, angle_min, angle_increment, range_min=0.0):
        """Feed one scan taken at odometry pose odom_pose; True if it was processed."""
        odom_pose = tuple(float(v) for v in odom_pose)
        if self.pose is None:
            self.pose = odom_pose
            predicted = self.pose
            step = predicted
        else:
            step = compose(inverse(self.last_odom), odom_pose)
            if (math.hypot(step[0], step[1]) < self.params['linearUpdate']
                    and abs(step[2]) < self.params['angularUpdate']):
                if self.wall_direction is None and self.params['orthogonal_walls'] and (
                        math.hypot(step[0], step[1]) < STANDING_STILL[0] and abs(step[2]) < STANDING_STILL[1]):
                    # Standing still, the robot's heading is known: its scans each add a view.
                    hits, _ = self.scan_points(ranges, angle_min, angle_increment, range_min)
                    walls = wall_direction(hits, self.beams(hits)[1], self.sensor_offset[:2])
                    if walls is not None:
                        self.vote_wall_direction(walls, normalize_angle(self.pose[2] + step[2]))
                return False
            predicted = compose(self.pose, step)
        hits, free_ends = self.scan_points(ranges, angle_min, angle_increment, range_min)
        bearings, sigmas = self.beams(hits)
        information = self.odometry_information(step)
        walls = wall_direction(hits, sigmas, self.sensor_offset[:2]) if self.params['orthogonal_walls'] else None
        if walls is not None and self.wall_direction is not None:
            predicted, information = self.wall_heading_prior(walls, predicted, information)
        if self.processed_scans:
            pose, self.last_inlier_fraction = self.matcher.match(
                self.local_map(predicted), hits, bearings, sigmas, predicted, information)
            predicted = (pose[0], pose[1], normalize_angle(pose[2]))
        self.pose = predicted
        self.last_odom = odom_pose
        self.map_to_odom = compose(self.pose, inverse(odom_pose))
        if walls is not None and self.wall_direction is None:
            self.vote_wall_direction(walls, self.pose[2])
        sensor = compose(self.pose, self.sensor_offset)
        # Weighing each hit by its range precision lets close looks at a
        # wall, not far glimpses of it, define where the map has it.
        self.grid.integrate(sensor[:2], transform_points(self.pose, hits),
                            transform_points(self.pose, free_ends), hit_weights=sigmas ** -2,
                            hit_sigmas=sigmas)
        self.processed_scans += 1
        return True

    def corrected_pose(self, odom_pose):
        """Base pose in the map frame for any odometry pose (after the first scan)."""
        return compose(self.map_to_odom, odom_pose)
