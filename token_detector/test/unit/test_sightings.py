"""Sightings: camera detections clustered in the map frame."""

import math

import pytest

from map_files.token_file import Token
from token_detector.percepts import Detection, Percepts
from token_detector.sightings import Sightings


def detection(x, y):
    return Detection(x, y, math.hypot(x, y), math.atan2(y, x))


def test_detections_of_one_token_merge_into_their_mean():
    sightings = Sightings(merge_distance=0.2)
    for x in (1.0, 1.04, 1.08):
        sightings.add(x, 2.0)
    sightings.add(3.0, 2.0)
    first, second = sightings.sightings
    assert (first.x, first.y, first.detections) == (pytest.approx(1.04), 2.0, 3)
    assert (second.x, second.detections) == (3.0, 1)


def test_observe_moves_detections_into_the_map_frame():
    sightings = Sightings()
    # Robot at (1, 2) facing +y: a token 0.5 m ahead is at (1, 2.5).
    sightings.observe(Percepts(pose=(1.0, 2.0, math.pi / 2), detections=[detection(0.5, 0.0)]))
    sightings.observe(Percepts(pose=None, detections=[detection(0.5, 0.0)]))
    (only,) = sightings.sightings
    assert math.hypot(only.x - 1.0, only.y - 2.5) < 1e-9 and only.detections == 1


def test_detections_are_placed_with_the_pose_of_their_frame():
    sightings = Sightings()
    # The frame was taken at (1, 2); the robot has since driven on to (1.5, 2).
    sightings.observe(Percepts(pose=(1.5, 2.0, 0.0), camera_pose=(1.0, 2.0, 0.0), detections=[detection(0.5, 0.0)]))
    (only,) = sightings.sightings
    assert (only.x, only.y) == (pytest.approx(1.5), pytest.approx(2.0))


def test_pending_needs_enough_detections_and_no_token_there():
    sightings = Sightings(min_detections=3, max_attempts=2)
    for _ in range(3):
        sightings.add(1.0, 1.0)
    sightings.add(2.0, 2.0)          # seen once: a misdetection, maybe
    (seen,) = sightings.pending([])
    assert (seen.x, seen.y) == (1.0, 1.0)
    assert sightings.pending([Token(0, 1.1, 1.05, 0.0, False)]) == []
    seen.attempts = 1
    assert sightings.pending([]) == [seen]
    seen.attempts = 2
    assert sightings.pending([]) == []
