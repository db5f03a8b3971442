"""Has the wall follower been once round the labyrinth?

The start is the map pose at the first wall contact. The round trip is done
when the robot has left the start area and comes back to the same pose:
within ``start_radius`` of the start point and heading the same way (within
``heading_tolerance``). The heading matters: following the left wall into a
dead end and back out passes the start point a corridor width minus two wall
distances away (about 0.15 m in 0.55 m corridors), but facing the other way.
"""

import math

from grid_navigation.planar import normalize_angle


class RoundtripMonitor(object):
    """Watches map poses; ``done`` turns true once, at the end of the round trip.

    start_radius: seed 0.20 m, the "near the start" distance.
    leave_radius: seed 0.25 m; the robot must get farther than this from the
        start before coming back counts.
    heading_tolerance: rad; poses facing the other way are not "the same".
    """

    def __init__(self, start_radius=0.20, leave_radius=0.25, heading_tolerance=math.pi / 2.0):
        if leave_radius < start_radius:
            raise ValueError("leave_radius must not be smaller than start_radius")
        self.start_radius = float(start_radius)
        self.leave_radius = float(leave_radius)
        self.heading_tolerance = float(heading_tolerance)
        self.start = None
        self.left_start = False
        self.done = False

    def update(self, pose):
        """Take the pose (x, y, yaw) of a wall-following step; None is ignored."""
        if pose is None or self.done:
            return self.done
        if self.start is None:
            self.start = tuple(pose)
            return False
        distance = math.hypot(pose[0] - self.start[0], pose[1] - self.start[1])
        if distance > self.leave_radius:
            self.left_start = True
        heading_error = abs(normalize_angle(pose[2] - self.start[2]))
        if (self.left_start and distance <= self.start_radius
                and heading_error <= self.heading_tolerance):
            self.done = True
        return self.done
