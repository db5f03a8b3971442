"""Has the robot been carried off? Phase 1's watch on its scans against its own map.

gmapping follows the robot by matching each scan near where odometry puts
it. A robot lifted and set down elsewhere (kidnapped: odometry does not
notice) stays, for gmapping, where it was, while its scans show another
place. gmapping cannot find it again: it folds those scans into the map at
the old place (every 0.5 s, turtlebot3_slam's temporalUpdate, even while
the robot stands), and everything phase 1 does from then on lands on a false
map: the simulator's kidnap at 30 s on the small world left phase 1 with no
round trip in 600 s, or with a false token.

The sign is the scan's unblocked share (grid_navigation.scan_agreement):
of the beams that end on a wall of the map or run through one, the share
that end on one. Beams into the part not mapped yet count for neither, so
the growing map's frontier is no miss; a carried-off robot's beams run
through the walls of the corridor the map has it in. Counting the beams that
end in the open as misses too (3c074be) made a kidnap plainer, but took a
fault-free lab run for carried off at 140 s. What it misses: a robot put
down where gmapping still has it at the edge of a little map (the lab
world at 30 s, seed 1: most beams ended in the unknown part or in the open,
those counted fitted by 0.76 until gmapping drew the new place in). Carried
off: the
median share of the last ``hold`` seconds of scans is below
``min_agreement``. A median, not one scan: a look-alike spot fits a scan or
two, and gmapping's own corrections shift the map for a moment. Only two
seconds, because the sign does not last: in one of three kidnaps on the
small world (seed 0, 1.2 m and 110 degrees away) gmapping's estimate slid
0.6 m within 1.5 s onto a look-alike place of its map, where the scans
fitted again (0.98), and a 5 s median never fell below 0.59. Without a
kidnap the lowest 5 s median of three small-world runs was 0.99.

Each scan is scored at the pose of its own time (Percepts.placed_scan): with
the odometry 0.5 s late all along (the fault benchmark's tf_delay), scored at
the newest pose instead, two of three runs were taken for carried off while
the robot turned.
"""

import math
from collections import deque

import numpy as np

from grid_navigation.planar import compose
from grid_navigation.scan_agreement import ScanAgreement
from token_detector.percepts import BASE_SCAN


class KidnapWatch(object):
    """Watches the percepts' scans against their map; ``observe`` says when the robot was carried off.

    min_agreement: the median unblocked share below which the scans no longer
    fit the map; hold: s of scans the median is taken over (and at least that
    long watched); tolerance: m between a beam's end and a wall face that
    still fits; min_beams: beams a scan needs on or through the map's walls
    to count (the first scans of a small map have few).
    """

    def __init__(self, min_agreement=0.5, hold=2.0, tolerance=0.05, min_beams=30, enabled=True):
        if not 0.0 < min_agreement < 1.0:
            raise ValueError("kidnap_watch min_agreement must lie between 0 and 1, got %r" % min_agreement)
        if hold <= 0.0:
            raise ValueError("kidnap_watch hold must be positive, got %r" % hold)
        self.min_agreement = float(min_agreement)
        self.hold = float(hold)
        self.tolerance = float(tolerance)
        self.min_beams = int(min_beams)
        self.enabled = bool(enabled)
        self.shares = deque()     # (time, share) of the last hold seconds
        self.lowest = None        # the lowest median of a full hold so far: how near the run came
        self._map = self._agreement = None

    def observe(self, percepts):
        """Score percepts' placed_scan on its map; True once the robot is carried off."""
        if not self.enabled or percepts.map is None or percepts.placed_scan is None:
            return False
        share = self._share(percepts)
        if share is None:
            return False
        now = percepts.time
        self.shares.append((now, share))
        if now - self.shares[0][0] < self.hold:
            return False
        while now - self.shares[0][0] > self.hold:
            self.shares.popleft()
        median = self.median()
        self.lowest = median if self.lowest is None else min(self.lowest, median)
        return median < self.min_agreement

    def median(self):
        """The median share of the scans watched, or None before the first."""
        return float(np.median([share for _, share in self.shares])) if self.shares else None

    def verdict(self):
        """What the scans watched show, for the log."""
        return "for %.0f s only %.0f%% of the scan fitted the map where the SLAM has the robot" % (
            self.hold, 100.0 * (self.median() or 0.0))

    def closest(self):
        """How near the run came to a verdict, for the log."""
        if self.lowest is None:
            return "no scan was watched against the map"
        return "the scans fitted the map by %.0f%% at the least (median over %.0f s; carried off below %.0f%%)" % (
            100.0 * self.lowest, self.hold, 100.0 * self.min_agreement)

    def _share(self, percepts):
        if percepts.map is not self._map:
            self._map = percepts.map
            self._agreement = ScanAgreement.from_map(percepts.map, self.tolerance)
        returns, pose = percepts.placed_scan
        if len(returns) < self.min_beams:
            return None
        # The returns back from base_footprint into the LiDAR's own polar frame.
        mount_x, mount_y, mount_yaw = BASE_SCAN
        dx, dy = returns[:, 0] - mount_x, returns[:, 1] - mount_y
        c, s = math.cos(mount_yaw), math.sin(mount_yaw)
        xs, ys = c * dx + s * dy, c * dy - s * dx
        return self._agreement.unblocked_fraction(compose(pose, BASE_SCAN), np.hypot(xs, ys),
                                                  np.arctan2(ys, xs), 0.0, math.inf, self.min_beams)
