"""RaspicamDetector on labyrinth_sim's renderer (camera fitted to the same real grid, lighting
and noise on) with tokens at known places: decoding, detections and their floor positions."""
import math
import os

import numpy as np
import pytest

from labyrinth_sim.camera_model import CameraModel
from labyrinth_sim.camera_render import CameraRenderer, encode_jpeg
from labyrinth_sim.world import Token as WorldToken
from token_detector.raspicam_detector import GroundProjection, RaspicamDetector, decode_jpeg


GRID_CSV = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "token_detector", "config",
                        "camera_grid_410x308.csv")
FLOOR_BGR = (168, 188, 200)


@pytest.fixture(scope="module")
def projection():
    return GroundProjection.from_grid_csv(GRID_CSV)


class Scene(object):
    """The parts of a labyrinth_sim World the renderer reads."""

    def __init__(self, tokens=(), segments=()):
        self.tokens = list(tokens)
        self.segments = np.asarray(segments, dtype=float).reshape(-1, 4)
        self.wall_height = 0.20


@pytest.fixture(scope="module")
def renderer():
    return CameraRenderer(CameraModel.from_grid_csv(GRID_CSV), lighting=0.6, noise_std=4.0,
                          seed=2)


def test_decode_jpeg_refuses_corrupt_frames_without_raising():
    image = np.full((308, 410, 3), FLOOR_BGR, dtype=np.uint8)
    data = encode_jpeg(image)
    assert decode_jpeg(data).shape == (308, 410, 3)
    assert decode_jpeg(data[:len(data) // 2]) is None          # truncated frame
    assert decode_jpeg(b"") is None
    assert decode_jpeg(b"\xff\xd8garbage\xff\xd9") is None
    assert decode_jpeg(None) is None
    damaged = bytearray(data)
    damaged[2:200] = b"\x00" * 198                             # headers wiped out
    assert decode_jpeg(bytes(damaged)) is None


def test_detections_of_rendered_tokens_land_within_a_few_cm(projection, renderer):
    detector = RaspicamDetector(projection)
    rng = np.random.RandomState(0)
    errors = []
    for _ in range(40):
        x = rng.uniform(0.25, 0.85)
        y = rng.uniform(-0.25, 0.25) * x / 0.6
        scene = Scene([WorldToken(0, x, y, yaw=rng.uniform(0.0, math.pi))])
        frame = encode_jpeg(renderer.render(scene, (0.0, 0.0, 0.0)))
        detections = detector.detect_jpeg(frame)
        assert len(detections) == 1
        found = detections[0]
        errors.append(math.hypot(found.x - x, found.y - y))
        assert found.distance == pytest.approx(math.hypot(found.x, found.y))
        assert found.angle == pytest.approx(math.atan2(found.y, found.x))
    # Measured over 105 tokens: median 2 mm, 90 % within 5 mm, worst 16 mm.
    assert np.median(errors) < 0.01
    assert max(errors) < 0.03


def test_detections_are_sorted_nearest_first_and_walls_are_not_tokens(projection, renderer):
    detector = RaspicamDetector(projection)
    wall = [(1.2, 1.0, 1.2, -1.0)]        # a wall across the view, 1.2 m ahead
    scene = Scene([WorldToken(0, 0.7, 0.15), WorldToken(1, 0.35, -0.05)], wall)
    detections = detector.detect(renderer.render(scene, (0.0, 0.0, 0.0)))
    assert len(detections) == 2
    assert detections[0].x == pytest.approx(0.35, abs=0.02)
    assert detections[1].x == pytest.approx(0.7, abs=0.03)
    assert detector.detect(renderer.render(Scene(segments=wall), (0.0, 0.0, 0.0))) == []


def test_tokens_beyond_the_maximum_distance_are_left_out(projection, renderer):
    scene = Scene([WorldToken(0, 0.95, 0.0)])
    image = renderer.render(scene, (0.0, 0.0, 0.0))
    assert RaspicamDetector(projection, max_distance=0.8).detect(image) == []
    assert len(RaspicamDetector(projection, max_distance=1.0).detect(image)) == 1
