"""Is a drive getting anywhere? RevisitSighting's watch on move_base.

move_base's own oscillation check only counts how far the robot went, and
its recoveries (rotations, cleared costmaps) start it afresh: at a wall end
DWA shuttled back and forth along a corridor, 0.9 m each way, for 330 s of
phase 1's search on gmapping's lab map before move_base gave up. So the watch
follows what is left of the way: the distance along the corridors to the
goal must shrink.
"""


class ProgressWatch(object):
    """Stalled once the way left has not shrunk by distance (m) in time (s)."""

    def __init__(self, time=30.0, distance=0.5):
        self.time = float(time)
        self.distance = float(distance)
        self._best = None      # (way left, time) to beat by distance

    def reset(self):
        self._best = None

    def update(self, way_left, now):
        """way_left (m) to the goal at time now (s)."""
        if self._best is None or way_left <= self._best[0] - self.distance:
            self._best = (float(way_left), float(now))

    def stalled(self, now):
        return self._best is not None and now - self._best[1] >= self.time
