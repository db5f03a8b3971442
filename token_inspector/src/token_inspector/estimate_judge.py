"""Each amcl estimate judged on the very scan amcl computed it from.

amcl_pose carries the stamp of the scan amcl used, but the estimate and the
scan reach the inspector on two topics in either order: a scan that came
first waits in a short queue, an estimate that came first waits for its
scan. Every estimate is then scored (the share of the scan's beams that end
on the map's walls seen from it, grid_navigation.scan_agreement) and handed
to the WallLocalizer's gate until it passes, to the LostCheck after that.

Plain Python, thread-safe: the node feeds scans and estimates from their
callbacks and reads ``lost`` from its control loop.
"""

import threading
from collections import deque, namedtuple

from grid_navigation.planar import compose

SCANS_KEPT = 30     # latest scans kept to find the one an estimate was computed from
SAME_STAMP = 1e-3   # s; an amcl_pose carries its scan's stamp
SCAN_GAP = 0.5      # s; a scan further than this from a moment tells nothing of it (the LiDAR turns at 5 Hz)

Scan = namedtuple("Scan", "stamp frame ranges angle_min angle_increment range_min range_max")
Scan.__doc__ = """A LaserScan's fields the scan agreement needs (stamp in s)."""


class EstimateJudge(object):
    """Pairs estimates with scans and feeds the gate, then the lost check.

    localizer: the WallLocalizer whose gate decides; lost_check: the
    LostCheck once localized; mount_of(frame): the (x, y, yaw) of a scan
    frame on the base, or None while unknown.
    """

    def __init__(self, localizer, lost_check, mount_of, scans_kept=SCANS_KEPT):
        self.localizer = localizer
        self.lost_check = lost_check
        self.mount_of = mount_of
        self.scan_agreement = None   # ScanAgreement of the latest map
        self.lost = False            # the scans stopped fitting the map after the gate passed
        self.lock = threading.Lock()
        self._scans = deque(maxlen=scans_kept)
        self._pending = None         # an estimate whose scan has not come yet

    @property
    def checks_scans(self):
        return self.localizer.gate.min_agreement > 0.0 or self.lost_check.window > 0

    def start(self, now):
        """Global localization started: the gate and the lost check begin anew."""
        with self.lock:
            self.localizer.gate.start(now)
            self.lost_check.reset()
            self.lost = False

    def on_scan(self, scan):
        """Keep scan; returns the waiting log message of an estimate it completes, or None."""
        with self.lock:
            self._scans.append(scan)
            pending = self._pending
            if pending is None or abs(scan.stamp - pending.stamp) >= SAME_STAMP:
                return None
            self._pending = None
        return self._judge(pending, scan)

    def on_estimate(self, estimate):
        """Judge estimate on its scan (later, when that has not come yet); a log message or None."""
        if not self.checks_scans:
            return self._judge(estimate)
        with self.lock:
            scan = next((s for s in reversed(self._scans) if abs(s.stamp - estimate.stamp) < SAME_STAMP),
                        None)
            if scan is None:
                self._pending = estimate
                return None
        return self._judge(estimate, scan)

    def agreement(self, pose, scan, unblocked=False):
        """Share of scan's beams that end on the map's walls seen from the base's map pose (x, y, yaw),
        of those not cut short when unblocked (scan_agreement); None if unknown."""
        mount = self.mount_of(scan.frame)
        if self.scan_agreement is None or mount is None:
            return None
        angles = [scan.angle_min + i * scan.angle_increment for i in range(len(scan.ranges))]
        share = self.scan_agreement.unblocked_fraction if unblocked else self.scan_agreement.fraction
        return share(compose(pose, mount), scan.ranges, angles, scan.range_min, scan.range_max)

    def agreement_at(self, poses, stamp):
        """agreement of the scan taken nearest stamp (s), seen from poses' pose of that scan's time
        (a PoseHistory); None if unknown, or if no scan was taken within SCAN_GAP of stamp."""
        with self.lock:
            scan = min(self._scans, key=lambda s: abs(s.stamp - stamp), default=None)
        if scan is None or abs(scan.stamp - stamp) > SCAN_GAP:
            return None
        pose = poses.at(scan.stamp)
        return None if pose is None else self.agreement(pose, scan)

    def _judge(self, estimate, scan=None):
        """Hand the estimate to the gate, or once localized to the lost check, with its scan's
        agreement (none without a scan).

        Returns why a sure estimate did not pass, for the log, or None.
        """
        gate = self.localizer.gate
        pose = (estimate.x, estimate.y, estimate.yaw)
        agreement = None if scan is None else self.agreement(pose, scan)
        with self.lock:
            if gate.localized is not None:
                unblocked = None if agreement is None else self.agreement(pose, scan, unblocked=True)
                if self.lost_check.update(agreement, unblocked):
                    self.lost = True
                return None
            self.localizer.update(estimate, agreement)
        if (gate.localized is not None or gate.started is None or not gate.confident(estimate)
                or gate.fits(agreement)):
            return None
        if agreement is None:
            return "amcl is sure, but its scan cannot be checked yet (no map, or no LiDAR mount)"
        return "amcl is sure, but only %.0f%% of its scan meets the map's walls there (%.0f%% needed)" % (
            100.0 * agreement, 100.0 * gate.min_agreement)
