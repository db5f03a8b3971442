"""The robot's recent map poses by time, to judge a reading with the pose of when it was taken.

A Pixy message is processed a little after it was taken, and the control
loop that uses it runs later still; at the simulator's 6x, or on a busy
remote PC, the robot has moved on by then (phase 1 put tokens 1-2 cm ahead
of where they lie, and phase 2 once counted the token it was leaving as the
next one's visit). Composing a Pixy block with the pose at the message's own
stamp puts the sighting where it belongs.

A camera frame has the same problem the other way round when the odometry
comes late (a robot clock behind the remote PC's): the newest pose is older
than the frame, so a frame waits until the pose of its own time has come.

Poses may come from several sources (phase 2: pose_tf and move_base's
feedback) whose stamps interleave out of order; callbacks add them from
their own threads.
"""

import bisect
import threading

from grid_navigation.planar import normalize_angle


class PoseHistory(object):
    """Stamped (x, y, yaw) poses of the last ``span`` seconds, in stamp order, thread-safe."""

    def __init__(self, span=2.0):
        self.span = float(span)
        self.stamps = []
        self.poses = []
        self._lock = threading.Lock()

    def add(self, stamp, pose):
        stamp = float(stamp)
        with self._lock:
            if self.stamps and stamp < self.stamps[-1] - self.span:
                # The clock ran backwards (a bag or simulation restarted): start afresh.
                self.stamps, self.poses = [], []
            index = bisect.bisect_right(self.stamps, stamp)
            self.stamps.insert(index, stamp)
            self.poses.insert(index, pose)
            old = bisect.bisect_left(self.stamps, self.stamps[-1] - self.span)
            del self.stamps[:old], self.poses[:old]

    def newest(self):
        """The newest pose's stamp, None while there is none."""
        with self._lock:
            return self.stamps[-1] if self.stamps else None

    def near(self, stamp):
        """(stamp, pose) stamped nearest stamp, None while there is none."""
        with self._lock:
            if not self.stamps:
                return None
            after = bisect.bisect_left(self.stamps, stamp)
            candidates = [i for i in (after - 1, after) if 0 <= i < len(self.stamps)]
            best = min(candidates, key=lambda i: abs(self.stamps[i] - stamp))
            return self.stamps[best], self.poses[best]

    def at(self, stamp):
        """The pose at stamp, interpolated; the nearest end outside the span; None when empty."""
        with self._lock:
            if not self.stamps:
                return None
            after = bisect.bisect_left(self.stamps, stamp)
            if after == 0:
                return self.poses[0]
            if after == len(self.stamps):
                return self.poses[-1]
            t0, t1 = self.stamps[after - 1], self.stamps[after]
            (x0, y0, a0), (x1, y1, a1) = self.poses[after - 1], self.poses[after]
        f = (stamp - t0) / (t1 - t0) if t1 > t0 else 0.0
        return (x0 + f * (x1 - x0), y0 + f * (y1 - y0),
                normalize_angle(a0 + f * normalize_angle(a1 - a0)))


def newest_placed(frames, poses, max_age):
    """The newest of ``frames`` that ``poses`` can place, with the pose of its time.

    frames: (stamp, reading) in stamp order; poses: a PoseHistory.
    Returns (reading, pose), or None when no frame up to the newest pose's
    stamp is less than max_age s older than it.
    """
    newest = poses.newest()
    if newest is None:
        return None
    for stamp, reading in reversed(frames):
        if stamp <= newest:
            return (reading, poses.at(stamp)) if newest - stamp < max_age else None
    return None
