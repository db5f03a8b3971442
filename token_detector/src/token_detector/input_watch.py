"""Does a driver still have the inputs it drives on?

A robot whose LiDAR went silent, or whose every beam reads "no return" (its
motor stopped), must not drive on in the belief that its last scan still
holds: it stands still until the input is back, then drives on. Inputs it can
do without for a while (the camera, the Pixy) are only reported. The watch
judges; the node stops the robot and says why.
"""

from collections import namedtuple

Verdict = namedtuple("Verdict", "blind degraded resumed")
Verdict.__doc__ = """One look at the inputs.

blind: why the robot must stand still ("scan: nothing usable for 1.2 s"), or None.
degraded: which inputs it can do without are missing, or None.
resumed: seconds the robot stood blind, on the first look after its inputs are back; else None.
"""


class InputWatch(object):
    """Inputs by name with their timeouts (s): ``needed`` ones stop the robot, ``optional`` ones are reported.

    An input is missing once it has not been heard for longer than its
    timeout, or at once when its latest message could not be used. One that
    was never heard is not missing: nodes wait for their first messages.
    """

    def __init__(self, needed, optional=None):
        self.needed, self.optional = dict(needed), dict(optional or {})
        self.heard_at = {}
        self.unusable = set()
        self.blind_since = None

    def heard(self, name, now, usable=True):
        """A message of input name arrived at now (s); usable=False: it carried nothing to drive on."""
        if usable:
            self.heard_at[name] = now
            self.unusable.discard(name)
        else:
            self.unusable.add(name)

    def _missing(self, timeouts, now):
        return ["%s: nothing usable for %.1f s" % (name, now - self.heard_at[name]) for name in sorted(timeouts)
                if name in self.heard_at and (name in self.unusable or now - self.heard_at[name] > timeouts[name])]

    def check(self, now):
        """The Verdict at now."""
        blind, degraded = self._missing(self.needed, now), self._missing(self.optional, now)
        resumed = None
        if blind and self.blind_since is None:
            self.blind_since = now
        elif not blind and self.blind_since is not None:
            resumed, self.blind_since = now - self.blind_since, None
        return Verdict("; ".join(blind) or None, "; ".join(degraded) or None, resumed)


class RobotInputs(InputWatch):
    """The TurtleBot's inputs as the drivers of both phases use them.

    Needed: ``scan`` (5 Hz) and ``pose_tf`` (current_pos, at odometry's 30 Hz);
    reported: ``camera`` (10 Hz) and ``pixy`` (50 Hz, empty frames too). A
    scan with fewer than min_scan_returns returns is unusable: no room of a
    labyrinth leaves the LDS-01 (3.5 m) that blind, a stopped sensor does.
    """

    def __init__(self, scan_timeout=1.0, pose_timeout=0.5, camera_timeout=2.0, pixy_timeout=1.0,
                 min_scan_returns=10):
        InputWatch.__init__(self, {"scan": scan_timeout, "pose_tf": pose_timeout},
                            {"camera": camera_timeout, "pixy": pixy_timeout})
        self.min_scan_returns = int(min_scan_returns)

    def heard_scan(self, now, ranges, range_min, range_max):
        """A scan arrived; True when it is usable."""
        usable = sum(1 for r in ranges if range_min <= r <= range_max) >= self.min_scan_returns
        self.heard("scan", now, usable)
        return usable
