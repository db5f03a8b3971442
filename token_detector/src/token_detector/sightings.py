"""Where the camera has seen tokens, remembered in the map frame.

Beyond the seed. The mapping round trip ignores tokens, but its camera sees
nearly all of them: a left-wall round trip drives every corridor both ways.
Remembering those sightings lets the search drive straight to each token
(RevisitSighting) instead of a second wall-following round trip, which on the
lab world also gets caught circling a loop of corridors, never reaching the
tokens off it.

A sighting is a cluster of camera detections: a detection joins the nearest
sighting within ``merge_distance`` (the seed's duplicate tolerance) and moves
its centre to the running mean, else it starts a new one. A sighting needs
``min_detections`` to count, so a single misdetection does not send the
robot across the labyrinth. It is settled once a token is registered within
the duplicate distance, and dropped after ``max_attempts`` drives to it that
ended without one (the token was not there, or could not be reached).
"""

import math

from grid_navigation.planar import compose

from token_detector.token_registry import DUPLICATE_DISTANCE, any_registered_token_within_distance


class Sighting(object):
    """Mean map position of a cluster of detections, and how often it was driven to."""

    def __init__(self, x, y):
        self.x, self.y = float(x), float(y)
        self.detections = 1
        self.attempts = 0

    def add(self, x, y):
        self.detections += 1
        self.x += (x - self.x) / self.detections
        self.y += (y - self.y) / self.detections

    def distance(self, x, y):
        return math.hypot(self.x - x, self.y - y)

    def __repr__(self):
        return "Sighting(%.3f, %.3f, detections=%d, attempts=%d)" % (
            self.x, self.y, self.detections, self.attempts)


class Sightings(object):
    """Camera sightings of tokens in the map frame (see the module docstring)."""

    def __init__(self, merge_distance=DUPLICATE_DISTANCE, min_detections=3, max_attempts=2):
        self.merge_distance = float(merge_distance)
        self.min_detections = int(min_detections)
        self.max_attempts = int(max_attempts)
        self.sightings = []

    def observe(self, percepts):
        """Add the percepts' camera detections, moved into the map frame by the pose of their frame."""
        if percepts.camera_pose is None:
            return
        for detection in percepts.detections:
            x, y, _ = compose(percepts.camera_pose, (detection.x, detection.y, 0.0))
            self.add(x, y)

    def add(self, x, y):
        nearest = min(self.sightings, key=lambda s: s.distance(x, y), default=None)
        if nearest is not None and nearest.distance(x, y) <= self.merge_distance:
            nearest.add(x, y)
        else:
            self.sightings.append(Sighting(x, y))

    def pending(self, tokens):
        """Sightings still worth a drive: seen often enough, not tried out, no token registered there."""
        return [s for s in self.sightings
                if s.detections >= self.min_detections and s.attempts < self.max_attempts
                and not any_registered_token_within_distance((s.x, s.y), tokens, DUPLICATE_DISTANCE)]
