"""A token follows the SLAM map: its capture scan is matched to a later, shifted map."""

import json
import math

import numpy as np
import pytest

from grid_navigation.planar import compose, inverse
from map_files.map_io import OccupancyMap
from token_detector.token_anchor import Anchor, WallDistance, correction, relocate
from token_detector.token_registry import TokenRegistry

RESOLUTION = 0.02
# A 3 x 2.4 m room with a wall stub and a pillar, so a scan pins x, y and yaw.
WALLS = [((0.0, 0.0), (3.0, 0.0)), ((3.0, 0.0), (3.0, 2.4)), ((3.0, 2.4), (0.0, 2.4)),
         ((0.0, 2.4), (0.0, 0.0)), ((1.2, 0.0), (1.2, 1.0)), ((2.2, 1.6), (2.5, 1.6)),
         ((2.5, 1.6), (2.5, 1.9))]


def room_map(shift=(0.0, 0.0), walls=WALLS):
    """The room drawn into a grid as gmapping draws it, every wall moved by shift (as a SLAM correction
    moves a region): a point falls in the cell whose centre is nearest, the origin is cell (0, 0)'s centre."""
    data = np.zeros((140, 170), dtype=np.int8)
    origin = (-0.2, -0.2, 0.0)
    for (x0, y0), (x1, y1) in walls:
        for f in np.linspace(0.0, 1.0, 400):
            x, y = x0 + f * (x1 - x0) + shift[0], y0 + f * (y1 - y0) + shift[1]
            data[int(round((y - origin[1]) / RESOLUTION)), int(round((x - origin[0]) / RESOLUTION))] = 100
    return OccupancyMap(data, RESOLUTION, origin)


def scan_from(pose, beams=360, range_max=3.5):
    """Returns of a noiseless scan of WALLS from pose, in the pose's frame."""
    points = []
    for angle in np.linspace(-math.pi, math.pi, beams, endpoint=False):
        heading = pose[2] + angle
        dx, dy = math.cos(heading), math.sin(heading)
        best = range_max
        for (x0, y0), (x1, y1) in WALLS:
            ex, ey = x1 - x0, y1 - y0
            denom = dx * ey - dy * ex
            if abs(denom) < 1e-12:
                continue
            t = ((x0 - pose[0]) * ey - (y0 - pose[1]) * ex) / denom
            u = ((x0 - pose[0]) * dy - (y0 - pose[1]) * dx) / denom
            if 0.0 < t < best and 0.0 <= u <= 1.0:
                best = t
        if best < range_max:
            points.append((best * math.cos(angle), best * math.sin(angle)))
    return np.array(points)


POSE = (0.6, 1.5, 0.3)
TOKEN = compose(POSE, (0.15, 0.0, 0.0))[:2]


def test_a_scan_on_its_own_map_needs_no_correction():
    dx, dy, dyaw = correction(WallDistance(room_map()), Anchor(POSE, scan_from(POSE)))
    assert math.hypot(dx, dy) < 0.006 and abs(dyaw) < 0.011


def test_a_map_moved_by_18_cm_moves_the_token_with_it():
    moved = relocate(WallDistance(room_map((0.18, -0.06))), Anchor(POSE, scan_from(POSE)), TOKEN)
    assert math.hypot(moved[0] - TOKEN[0] - 0.18, moved[1] - TOKEN[1] + 0.06) < 0.015


def test_a_scan_that_sees_nothing_leaves_the_token_where_it_is():
    assert relocate(WallDistance(room_map((0.18, 0.0))), Anchor(POSE, np.zeros((0, 2))), TOKEN) == TOKEN
    far = scan_from(POSE) + 5.0     # returns where the map has no walls
    assert relocate(WallDistance(room_map((0.18, 0.0))), Anchor(POSE, far), TOKEN) == TOKEN


def test_the_registry_knows_a_token_again_after_the_map_moved_it(tmp_path):
    path = str(tmp_path / "token_positions.json")
    registry = TokenRegistry(path)
    registry.register(TOKEN[0], TOKEN[1], POSE[2], anchor=Anchor(POSE, scan_from(POSE)), grid=room_map())
    # The SLAM redrew the room 18 cm further on; crossing the token again puts it there.
    shifted = room_map((0.18, 0.0))
    assert registry.register(TOKEN[0] + 0.18, TOKEN[1] + 0.01, 0.0, grid=shifted) is None
    assert len(registry) == 1
    assert registry.tokens[0].x == pytest.approx(TOKEN[0] + 0.18, abs=0.015)
    with open(path) as stream:
        assert json.load(stream)[0]["map_position"]["x"] == pytest.approx(TOKEN[0] + 0.18, abs=0.015)


def test_a_neighbour_27_cm_away_is_still_a_new_token():
    # The lab's 5token_full map has two tokens 27 cm apart.
    registry = TokenRegistry()
    registry.register(TOKEN[0], TOKEN[1], POSE[2], anchor=Anchor(POSE, scan_from(POSE)), grid=room_map())
    neighbour = compose(POSE, (0.42, 0.0, 0.0))
    assert registry.register(neighbour[0], neighbour[1], POSE[2], grid=room_map()) is not None
    assert len(registry) == 2


def test_relocate_all_puts_every_token_on_the_saved_map(tmp_path):
    path = str(tmp_path / "token_positions.json")
    registry = TokenRegistry(path)
    other = (2.0, 0.6, 2.0)
    for pose in (POSE, other):
        x, y, _ = compose(pose, (0.15, 0.0, 0.0))
        registry.register(x, y, pose[2], anchor=Anchor(pose, scan_from(pose)), grid=room_map())
    before = [(t.x, t.y) for t in registry.tokens]
    assert registry.relocate_all(room_map((-0.1, 0.12))) == pytest.approx(math.hypot(0.1, 0.12), abs=0.015)
    for (x, y), token in zip(before, registry.tokens):
        assert math.hypot(token.x - x + 0.1, token.y - y - 0.12) < 0.015
    with open(path) as stream:
        written = [(t["map_position"]["x"], t["map_position"]["y"]) for t in json.load(stream)]
    assert written == [(t.x, t.y) for t in registry.tokens]


def test_the_correction_turns_about_the_capture_pose():
    # A map turned by 3 degrees about the capture pose swings a point 1 m ahead by 5 cm.
    centre = (POSE[0], POSE[1], 0.0)

    def turned(x, y):
        return compose(centre, compose((0.0, 0.0, math.radians(3.0)), compose(inverse(centre), (x, y, 0.0))))[:2]

    walls = [tuple(turned(x, y) for x, y in wall) for wall in WALLS]
    ahead = compose(POSE, (1.0, 0.0, 0.0))[:2]
    moved = relocate(WallDistance(room_map(walls=walls)), Anchor(POSE, scan_from(POSE)), ahead)
    expected = turned(*ahead)
    assert math.hypot(moved[0] - expected[0], moved[1] - expected[1]) < 0.02
