"""RaspicamDetector on hand-made images: the real grid's homography, red mask, blobs."""
import os

import cv2
import numpy as np
import pytest

from token_detector.raspicam_detector import (GroundProjection, RaspicamDetector, load_grid, polygon_centroid,
                                              colour_blobs, colour_mask)


GRID_CSV = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config",
                        "camera_grid_410x308.csv")


FLOOR_BGR = (168, 188, 200)


RED_BGR = (42, 36, 205)


@pytest.fixture(scope="module")
def projection():
    return GroundProjection.from_grid_csv(GRID_CSV)


def test_homography_reproduces_the_real_grid(projection):
    pixels, ground = load_grid(GRID_CSV)
    errors = projection.errors(pixels, ground)
    inside = (pixels[:, 0] > 0) & (pixels[:, 0] < 409)
    # Measured: median 4.1 mm, worst 24 mm inside the image (far corners);
    # the border-clamped points (left out of the fit) reach 42 mm.
    assert np.median(errors[inside]) < 0.006
    assert errors[inside].max() < 0.03
    assert errors.max() < 0.05


def test_pixels_above_the_horizon_have_no_floor_point(projection):
    # The grid puts the horizon ~100 px above the image (v = 0 is 3.6 m ahead).
    assert np.isnan(projection.to_ground([[205.0, -150.0]])).all()
    assert not np.isnan(projection.to_ground([[205.0, 300.0]])).any()


def test_red_mask_takes_both_ends_of_the_hue_circle():
    image = np.full((60, 90, 3), FLOOR_BGR, dtype=np.uint8)
    image[10:30, 10:30] = (30, 30, 200)     # hue ~0: low end
    image[10:30, 50:70] = (90, 30, 200)     # hue ~173: high end
    image[40:42, 40:42] = (30, 30, 200)     # a speck: removed by the opening
    mask = colour_mask(image)
    assert mask[20, 20] == 255 and mask[20, 60] == 255
    assert mask[41, 41] == 0
    assert mask[50, 80] == 0
    assert len(colour_blobs(mask)) == 2


def test_polygon_centroid_of_a_square_and_a_triangle():
    square = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])
    assert polygon_centroid(square) == pytest.approx([1.0, 1.0])
    triangle = np.array([[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]])
    assert polygon_centroid(triangle) == pytest.approx([1.0, 1.0])


def test_hand_made_image_with_a_red_square_on_the_grid(projection):
    # A red square drawn round the grid point 0.4 m ahead, on the centre line.
    image = np.full((308, 410, 3), FLOOR_BGR, dtype=np.uint8)
    cv2.rectangle(image, (199, 137), (219, 151), RED_BGR, thickness=-1)
    detections = RaspicamDetector(projection).detect(image)
    assert len(detections) == 1
    assert detections[0].x == pytest.approx(0.4, abs=0.02)
    assert detections[0].y == pytest.approx(0.0, abs=0.01)
