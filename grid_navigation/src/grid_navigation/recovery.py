"""Recovery behaviours, tried in turn when the robot cannot go on.

Like move_base's rotate_recovery and a back-off: each behaviour is started at
the current pose and then asked for a command every cycle until it says it is
done. Both check the live scan first and give up rather than drive into a
wall: a recovery that bumps would make things worse.
"""

import math

from grid_navigation.planar import normalize_angle

CHECK_TIME = 0.5   # s of motion checked against the scan before each command


class RotateRecovery(object):
    """Turn once on the spot, so the scan sees all around (and drift shows)."""

    name = "rotate"

    def __init__(self, controller, speed=1.0, angle=2.0 * math.pi):
        self.controller = controller
        self.speed = speed
        self.angle = angle
        self.turned = 0.0
        self.last_yaw = None

    def step(self, pose, obstacles):
        """(v, w), or None when done."""
        if self.last_yaw is not None:
            self.turned += abs(normalize_angle(pose[2] - self.last_yaw))
        self.last_yaw = pose[2]
        if self.turned >= self.angle:
            return None
        if not self.controller.motion_is_safe(0.0, self.speed, CHECK_TIME, obstacles):
            return None
        return 0.0, self.speed


class BackOffRecovery(object):
    """Drive straight back a little, away from whatever is in front."""

    name = "back_off"

    def __init__(self, controller, distance=0.15, speed=0.08):
        self.controller = controller
        self.distance = distance
        self.speed = speed
        self.start = None

    def step(self, pose, obstacles):
        """(v, w), or None when done."""
        if self.start is None:
            self.start = pose
        if math.hypot(pose[0] - self.start[0], pose[1] - self.start[1]) >= self.distance:
            return None
        if not self.controller.motion_is_safe(-self.speed, 0.0, CHECK_TIME, obstacles):
            return None
        return -self.speed, 0.0
