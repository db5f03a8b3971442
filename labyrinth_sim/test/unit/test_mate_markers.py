"""The team mates' markers the simulator draws are sighted where the robots stand (token_inspector.mate_sighting)."""
import math

import numpy as np
import pytest

from camera_fixtures import GRID_CSV, StandInWorld
from labyrinth_sim.camera_model import CameraModel
from labyrinth_sim.camera_render import MARKER_BOTTOM, MARKER_RADIUS, CameraRenderer, encode_jpeg
from labyrinth_sim.team import MARKER_RGB
from token_detector.raspicam_detector import GroundProjection, decode_jpeg
from token_inspector.mate_sighting import MateSighting

OPEN_FLOOR = StandInWorld(segments=[(-5.0, 5.0, 5.0, 5.0)])


@pytest.fixture(scope="module")
def camera():
    return CameraModel.from_grid_csv(GRID_CSV)


@pytest.fixture(scope="module")
def renderer(camera):
    return CameraRenderer(camera, lighting=0.5, noise_std=2.0, seed=3)


@pytest.fixture(scope="module")
def sighting(camera):
    return MateSighting(GroundProjection.from_grid_csv(GRID_CSV), camera.position, MARKER_BOTTOM, MARKER_RADIUS)


def seen(renderer, sighting, marker, world=OPEN_FLOOR, colour=MARKER_RGB[0]):
    """What the sighting makes of a frame (noise, uneven light, JPEG) showing a marker at (x, y)."""
    image = renderer.render(world, (0.0, 0.0, 0.0), [tuple(marker) + (tuple(reversed(colour)),)])
    return sighting.centres(decode_jpeg(encode_jpeg(image)))


@pytest.mark.parametrize("colour", MARKER_RGB)
@pytest.mark.parametrize("distance", [0.18, 0.3, 0.45, 0.6])
@pytest.mark.parametrize("bearing", [-0.4, 0.0, 0.2])
def test_a_near_mate_is_placed_within_5_cm(renderer, sighting, colour, distance, bearing):
    marker = (distance * math.cos(bearing), distance * math.sin(bearing))
    found = seen(renderer, sighting, marker, colour=colour)
    assert len(found) == 1
    assert math.hypot(*np.subtract(found[0], marker)) < 0.05


@pytest.mark.parametrize("bearing", [-0.4, 0.0, 0.2])
def test_a_farther_mate_is_never_placed_farther_than_it_is(renderer, sighting, bearing):
    for distance in (0.8, 0.95):
        found = seen(renderer, sighting, (distance * math.cos(bearing), distance * math.sin(bearing)))
        assert len(found) == 1
        assert distance - 0.2 < math.hypot(*found[0]) < distance + 0.02


def test_beyond_the_sighting_range_and_behind_a_wall_no_mate(renderer, sighting):
    assert seen(renderer, sighting, (1.3, 0.0)) == []
    assert seen(renderer, sighting, (0.5, 0.0), StandInWorld(segments=[(0.3, 1.0, 0.3, -1.0)])) == []


def test_two_mates_nearest_first(renderer, sighting):
    image = renderer.render(OPEN_FLOOR, (0.0, 0.0, 0.0), [(0.7, 0.25, (220, 90, 30)), (0.35, -0.1, (60, 170, 40))])
    found = sighting.centres(image)
    assert len(found) == 2
    assert math.hypot(found[0][0] - 0.35, found[0][1] + 0.1) < 0.05 and found[1][0] > 0.5
