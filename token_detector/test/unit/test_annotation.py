"""image_viewer's pictures: raw frames to BGR, and the detections drawn where they are."""
import os
from collections import namedtuple

import cv2
import numpy as np
import pytest

from token_detector.annotation import BLOB_BGR, DETECTION_BGR, annotate, bgr_of_raw, floor_to_pixel
from token_detector.raspicam_detector import GroundProjection, RaspicamDetector

GRID_CSV = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config",
                        "camera_grid_410x308.csv")
FLOOR_BGR = (168, 188, 200)
RED_BGR = (42, 36, 205)

RawImage = namedtuple("RawImage", "encoding width height step data")


def test_a_padded_rgb8_frame_comes_out_bgr_without_its_padding():
    rgb = np.zeros((2, 3, 3), dtype=np.uint8)
    rgb[..., 0] = 200        # red in RGB
    padded = np.concatenate([rgb.reshape(2, 9), np.full((2, 3), 77, dtype=np.uint8)], axis=1)
    image = bgr_of_raw(RawImage("rgb8", 3, 2, 12, padded.tobytes()))
    assert image.shape == (2, 3, 3)
    assert (image[..., 2] == 200).all() and (image[..., :2] == 0).all()


@pytest.mark.parametrize("encoding, step, size", [
    ("bayer_rggb8", 9, 18),   # not an encoding the viewer converts
    ("rgb8", 6, 18),          # a row shorter than width * channels
    ("rgb8", 9, 12)])         # fewer bytes than step * height
def test_a_raw_frame_it_cannot_read_is_none(encoding, step, size):
    assert bgr_of_raw(RawImage(encoding, 3, 2, step, bytes(size))) is None


def test_the_detection_is_marked_at_its_floor_point_and_the_blob_outlined():
    projection = GroundProjection.from_grid_csv(GRID_CSV)
    image = np.full((308, 410, 3), FLOOR_BGR, dtype=np.uint8)
    cv2.rectangle(image, (199, 137), (219, 151), RED_BGR, thickness=-1)
    detector = RaspicamDetector(projection)
    (detection,) = detector.detect(image)
    annotated = annotate(image, detector)
    u, v = floor_to_pixel(projection, detection.x, detection.y)
    assert 199 <= u <= 219 and 137 <= v <= 151
    assert tuple(annotated[v, u]) == DETECTION_BGR
    assert tuple(annotated[137, 199]) == BLOB_BGR
    assert (image[137, 199] == RED_BGR).all()    # the input frame is left as it was
