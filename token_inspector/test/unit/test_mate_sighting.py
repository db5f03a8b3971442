"""Team mates' markers in camera frames (token_inspector.mate_sighting), on hand-painted images."""
import math
import os

import cv2
import numpy as np
import pytest

from token_detector.raspicam_detector import GroundProjection
from token_inspector.mate_sighting import MateSighting

GRID_CSV = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "token_detector", "config",
                        "camera_grid_410x308.csv")
CAMERA = (0.0, 0.0, 0.15)


@pytest.fixture(scope="module")
def projection():
    return GroundProjection.from_grid_csv(GRID_CSV)


def frame(*blobs):
    """A 410x308 beige floor with filled rectangles ((u0, v0, u1, v1), (b, g, r))."""
    image = np.full((308, 410, 3), (168, 188, 200), np.uint8)
    for (u0, v0, u1, v1), colour in blobs:
        cv2.rectangle(image, (u0, v0), (u1, v1), colour, -1)
    return image


def test_the_body_stands_beyond_where_the_rims_ray_meets_the_floor(projection):
    sighting = MateSighting(projection, CAMERA, 0.09, 0.06)
    (x, y), = sighting.centres(frame(((180, 0, 230, 100), (220, 90, 30))))
    floor = projection.to_ground((205.0, 100.0))[0]
    # The rim is 6 of the camera's 15 cm below it: 40 % of the way to the floor point, then a radius on.
    assert math.hypot(x, y) == pytest.approx(0.4 * math.hypot(*floor) + 0.06, abs=1e-6)
    assert math.atan2(y, x) == pytest.approx(math.atan2(floor[1], floor[0]), abs=1e-6)


def test_red_tokens_and_the_grey_floor_are_no_mates(projection):
    sighting = MateSighting(projection, CAMERA, 0.09, 0.06)
    assert sighting.centres(frame(((180, 150, 230, 200), (42, 36, 205)))) == []
    assert sighting.centres(frame()) == []


def test_lower_in_the_image_is_nearer_and_comes_first(projection):
    sighting = MateSighting(projection, CAMERA, 0.09, 0.06)
    found = sighting.centres(frame(((40, 0, 90, 60), (60, 170, 40)), ((300, 0, 360, 140), (220, 90, 30))))
    assert len(found) == 2 and math.hypot(*found[0]) < math.hypot(*found[1])
    assert found[0][1] < 0.0 < found[1][1]    # the right of the image is the robot's right


def test_beyond_max_distance_left_out(projection):
    far = frame(((180, 0, 230, 40), (220, 90, 30)))
    assert MateSighting(projection, CAMERA, 0.09, 0.06, max_distance=5.0).centres(far)
    assert MateSighting(projection, CAMERA, 0.09, 0.06, max_distance=0.3).centres(far) == []


def test_a_rim_at_or_above_the_camera_is_refused(projection):
    with pytest.raises(ValueError):
        MateSighting(projection, CAMERA, 0.15, 0.06)
