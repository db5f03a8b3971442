"""Has the robot been carried off? Phase 1's watch on its scans against each other along the odometry.

gmapping follows the robot by matching each scan near where odometry puts
it. A robot lifted and set down elsewhere (kidnapped: odometry does not
notice) stays, for gmapping, where it was, while its scans show another
place. gmapping cannot find it again: it folds those scans into the map at
the old place, and everything phase 1 does from then on lands on a false map
(the simulator's kidnap at 30 s on the small world: no round trip in 600 s,
or a false token).

The sign: two scans a moment apart, each put into the odometry frame by the
odometry pose of its own time, show the same walls; a kidnap breaks that
chain, and every scan after it shows walls the last scan before it does
not. A scan fits the reference scan by the share of its returns within
``tolerance + range_share * range`` of one of the reference's (the LDS-01's
noise and beam spacing grow with the range). A scan that fits becomes the
reference; one that does not leaves it in place, and the robot is carried
off once the scans have not fitted it for ``hold`` seconds. A single odd
scan does not count, the next one fits again.

Scoring the scans against gmapping's own map instead (89597e8 to eab4f93)
took a fault-free lab run for carried off: when gmapping switches to
another best particle, its pose jumps while the map it publishes is the old
particle's until the next update. Odometry and the scans are gmapping's
inputs, which a particle switch does not move.

Each scan is placed at the odometry pose of its own time (Percepts.placed_scan):
with the odometry 0.5 s late (the fault benchmark's tf_delay) the newest pose
puts a turning robot's scans off each other.
"""

import numpy as np
from scipy.spatial import cKDTree

from grid_navigation.planar import transform_points
from token_detector.percepts import BASE_SCAN


class KidnapWatch(object):
    """Watches placed scans against each other; ``observe`` says when the robot was carried off.

    min_share: the share of a scan's returns near the reference's below
    which it does not fit; hold: s of scans that do not fit before the
    verdict; tolerance (m) and range_share: how near a return must lie to
    one of the reference's; max_range: m, returns beyond are left out (their
    noise and spacing make anything fit); min_beams: returns a scan needs
    within max_range to count (the LDS-01 stopped, or the robot in the open).
    """

    def __init__(self, min_share=0.6, hold=1.0, tolerance=0.03, range_share=0.06, max_range=2.0,
                 min_beams=30, enabled=True):
        if not 0.0 < min_share < 1.0:
            raise ValueError("kidnap_watch min_share must lie between 0 and 1, got %r" % min_share)
        if hold <= 0.0:
            raise ValueError("kidnap_watch hold must be positive, got %r" % hold)
        self.min_share = float(min_share)
        self.hold = float(hold)
        self.tolerance = float(tolerance)
        self.range_share = float(range_share)
        self.max_range = float(max_range)
        self.min_beams = int(min_beams)
        self.enabled = bool(enabled)
        self.reference = None      # (stamp, odometry points, KD-tree) of the last scan that fitted
        self.unfit_since = None    # stamp of the first scan since then that did not fit
        self.last_stamp = None
        self.lowest = None         # the lowest share of a scan so far
        self.longest = 0.0         # s, the longest run of scans that did not fit so far

    def observe(self, percepts):
        """Score percepts' placed_scan (once per scan) against the reference; True once carried off."""
        if not self.enabled or percepts.placed_scan is None:
            return False
        stamp, returns, pose = percepts.placed_scan
        if stamp == self.last_stamp:
            return False
        if self.last_stamp is not None and stamp < self.last_stamp:
            self.reference = None     # the clock ran backwards (a bag or simulation restarted): start afresh
        self.last_stamp = stamp
        points, ranges = self.in_odometry(returns, pose)
        if len(points) < self.min_beams:
            return False
        if self.reference is not None:
            share = self.share(points, ranges)
            self.lowest = share if self.lowest is None else min(self.lowest, share)
            if share < self.min_share:
                if self.unfit_since is None:
                    self.unfit_since = stamp
                self.longest = max(self.longest, stamp - self.unfit_since)
                return stamp - self.unfit_since >= self.hold
        self.refer_to(points, stamp)
        return False

    def refer_to(self, points, stamp=0.0):
        """Make points (odometry frame, taken at stamp) the scan the next ones are scored against."""
        self.reference = (stamp, points, cKDTree(points))
        self.unfit_since = None

    def share(self, points, ranges):
        """Share of points (odometry frame, their ranges from the LiDAR) near the reference's."""
        distances, _ = self.reference[2].query(points)
        return float(np.mean(distances <= self.tolerance + self.range_share * ranges))

    def verdict(self):
        """What the scans watched show, for the log."""
        return ("for %.1f s no scan fitted the last one that did (taken at %.1f s): under %.0f%% of each one's "
                "returns lay near its walls where the odometry puts them" % (
                    self.last_stamp - self.unfit_since, self.reference[0], 100.0 * self.min_share))

    def closest(self):
        """How near the run came to a verdict, for the log."""
        if self.lowest is None:
            return "no scans were watched against each other"
        return ("consecutive scans fitted each other by %.0f%% of the returns at the least, the longest run "
                "that did not fit lasted %.1f s (carried off below %.0f%% for %.1f s)" % (
                    100.0 * self.lowest, self.longest, 100.0 * self.min_share, self.hold))

    def in_odometry(self, returns, pose):
        """The returns (base_footprint) within max_range of the LiDAR, in the odometry frame, and their ranges."""
        ranges = np.hypot(returns[:, 0] - BASE_SCAN[0], returns[:, 1] - BASE_SCAN[1])
        near = ranges <= self.max_range
        return transform_points(pose, returns[near]), ranges[near]
