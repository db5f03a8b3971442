"""The robot's recent map poses by time, to place a reading where the robot was when it was taken.

A Pixy message is processed a little after it was taken, and the control
loop that uses it runs later still; at the simulator's 6x, or on a busy
remote PC, the robot has moved on by then. Composing a Pixy block with the
pose at the message's own stamp puts the sighting where it belongs.
"""

import bisect

from current_pos.planar import normalize_angle


class PoseHistory(object):
    """Stamped (x, y, yaw) poses of the last ``span`` seconds, in stamp order."""

    def __init__(self, span=2.0):
        self.span = float(span)
        self.stamps = []
        self.poses = []

    def add(self, stamp, pose):
        if self.stamps and stamp < self.stamps[-1]:
            # The clock ran backwards (a bag or simulation restarted): start afresh.
            self.stamps, self.poses = [], []
        self.stamps.append(float(stamp))
        self.poses.append(tuple(pose))
        old = bisect.bisect_left(self.stamps, self.stamps[-1] - self.span)
        del self.stamps[:old], self.poses[:old]

    def at(self, stamp):
        """The pose at stamp, interpolated; the nearest end outside the span; None when empty."""
        if not self.stamps:
            return None
        after = bisect.bisect_left(self.stamps, stamp)
        if after == 0:
            return self.poses[0]
        if after == len(self.stamps):
            return self.poses[-1]
        t0, t1 = self.stamps[after - 1], self.stamps[after]
        (x0, y0, a0), (x1, y1, a1) = self.poses[after - 1], self.poses[after]
        f = (stamp - t0) / (t1 - t0)
        return (x0 + f * (x1 - x0), y0 + f * (y1 - y0),
                normalize_angle(a0 + f * normalize_angle(a1 - a0)))
