"""Geodesic path lengths: hand-computed ones on simple grids, and the real lab maps."""
import math
import os

import numpy as np
import pytest

from grid_navigation.costmap import costmap_from_occupancy
from grid_navigation.global_planner import make_plan
from map_files.map_io import load_map
from map_files.token_file import Token, read_tokens
from token_inspector.geodesic import GeodesicMap, TokenDistances

MAPS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "maps", "lab")
RES = 0.05


def centre(row, col):
    """World point of a cell centre of the test grids (origin 0, 5 cm cells)."""
    return ((col + 0.5) * RES, (row + 0.5) * RES)


def room(rows=40, cols=40):
    """OccupancyGrid values of an empty room with a one-cell wall around it."""
    occupancy = np.zeros((rows, cols), dtype=np.int8)
    occupancy[0, :] = occupancy[-1, :] = occupancy[:, 0] = occupancy[:, -1] = 100
    return occupancy


def length(geodesic, a, b):
    field, step = geodesic.field_from(*a)
    return geodesic.length_in_field(field, *b) + step


def test_straight_lines_in_an_open_room():
    geodesic = GeodesicMap(room(), RES, (0.0, 0.0, 0.0))
    # Along a row, a diagonal and a (1, 2) direction: all exact grid moves.
    assert length(geodesic, centre(10, 8), centre(10, 30)) == pytest.approx(22 * RES)
    assert length(geodesic, centre(10, 10), centre(25, 25)) == pytest.approx(15 * math.sqrt(2) * RES)
    assert length(geodesic, centre(10, 10), centre(20, 30)) == pytest.approx(math.sqrt(500) * RES)
    # Any other direction is at most 1.3 % longer than the straight line.
    a, b = centre(5, 6), centre(33, 17)
    straight = math.hypot(b[0] - a[0], b[1] - a[1])
    assert straight <= length(geodesic, a, b) <= 1.013 * straight


def test_detour_round_the_end_of_a_wall():
    occupancy = room()
    occupancy[:30, 20] = 100     # a wall up from the bottom, its end at row 29
    geodesic = GeodesicMap(occupancy, RES, (0.0, 0.0, 0.0))
    # The robot's centre keeps more than inscribed radius + half a cell diagonal
    # (0.105 + 0.035 m = 2.81 cells) from cell centres: round the wall's end that
    # is a circle of radius ~2.83 cells about cell (29, 20). Shortest path from
    # (10, 10) to (10, 30): tangent, arc over the top, tangent.
    wall_end, start = np.array([29.0, 20.0]), np.array([10.0, 10.0])
    radius = 2.83
    d = np.linalg.norm(start - wall_end)
    tangent = math.sqrt(d * d - radius * radius)
    from_up = math.acos(np.dot(start - wall_end, [1.0, 0.0]) / d)   # angle of the start from straight up
    arc = 2.0 * (from_up - math.acos(radius / d))
    expected = (2.0 * tangent + radius * arc) * RES                   # 2.473 m
    assert length(geodesic, centre(10, 10), centre(10, 30)) == pytest.approx(expected, rel=0.02)
    # Far more than the 1.0 m straight through the wall.
    assert expected > 2.4


def test_unreachable_room_is_infinite():
    occupancy = room()
    occupancy[:, 20] = 100       # two closed rooms
    geodesic = GeodesicMap(occupancy, RES, (0.0, 0.0, 0.0))
    assert length(geodesic, centre(10, 10), centre(10, 30)) == math.inf


def test_points_near_walls_snap_to_free_space():
    geodesic = GeodesicMap(room(), RES, (0.0, 0.0, 0.0))
    # Row 2 is two cells from the bottom wall, inside the inscribed band; row 3 is free.
    assert geodesic.check_point(*centre(2, 10)) is None
    assert length(geodesic, centre(2, 10), centre(20, 10)) == pytest.approx(18 * RES)
    assert geodesic.check_point(*centre(0, 10)) == "lies in an occupied or unknown cell"
    assert geodesic.check_point(-1.0, 0.5) == "is outside the map"


def test_approach_point_of_a_point_in_the_inscribed_band_is_the_nearest_free_cell():
    geodesic = GeodesicMap(room(), RES, (0.0, 0.0, 0.0))
    assert geodesic.approach_point(0.52, 1.03) == (0.52, 1.03)      # free: the point itself
    x, y = geodesic.approach_point(*centre(2, 10))                 # two cells above the wall
    assert (x, y) == pytest.approx(centre(3, 10))
    assert geodesic.check_point(x, y) is None and geodesic.snap(x, y)[2] == 0.0
    occupancy = room()
    occupancy[1:15, :] = 100
    with pytest.raises(ValueError, match="no free space"):
        GeodesicMap(occupancy, RES, (0.0, 0.0, 0.0)).approach_point(*centre(1, 20))


def test_clearance_is_the_distance_to_the_nearest_wall_face_up_to_reach():
    geodesic = GeodesicMap(room(), RES, (0.0, 0.0, 0.0))
    # The bottom wall's cells end at y = 0.05: a point 0.30 up has 0.25 m; the top wall's begin at
    # y = 1.95, 0.925 m above the room's middle, out of the default reach.
    assert geodesic.clearance(1.025, 0.30) == pytest.approx(0.25)
    assert geodesic.clearance(1.025, 1.025) == 0.3
    assert geodesic.clearance(1.025, 1.025, reach=1.0) == pytest.approx(0.925)
    assert geodesic.clearance(*centre(0, 10)) == 0.0


def test_map_message_gives_the_same_free_space():
    class Message(object):
        class info(object):
            width, height, resolution = 40, 30, RES

            class origin(object):
                class position(object):
                    x, y = -1.0, 2.0

                class orientation(object):
                    x = y = z = 0.0
                    w = 1.0
    occupancy = room(30, 40)
    Message.data = occupancy.ravel().tolist()
    from_message = GeodesicMap.from_message(Message)
    direct = GeodesicMap(occupancy, RES, (-1.0, 2.0, 0.0))
    assert np.array_equal(from_message.free, direct.free) and from_message.origin == direct.origin


def test_free_pocket_too_far_from_free_space():
    occupancy = room()
    occupancy[1:15, :] = 100
    occupancy[1:15, 20] = 0      # a slot one cell wide, 70 cm deep
    geodesic = GeodesicMap(occupancy, RES, (0.0, 0.0, 0.0))
    assert "no free space within 0.25 m" in geodesic.check_point(*centre(2, 20))


def test_rotated_map_is_refused():
    with pytest.raises(ValueError, match="rotated"):
        GeodesicMap(room(), RES, (0.0, 0.0, 0.3))


def test_token_distances_reject_bad_tokens():
    occupancy = room()
    tokens = [Token(0, 0.5, 0.5, 0.0, False), Token(1, 1.5, 1.5, 0.0, False),
              Token(2, 0.025, 1.0, 0.0, False), Token(3, 0.5, 0.125, 0.0, False)]
    distances = TokenDistances(GeodesicMap(occupancy, RES, (0.0, 0.0, 0.0)), tokens)
    assert list(distances.rejected) == [2]
    assert "token 2 at (0.03, 1.00) lies in an occupied or unknown cell" == distances.rejected[2]
    assert list(distances.moved) == [3]
    with pytest.raises(ValueError, match="occupied"):
        distances.path_length(0.5, 0.5, 2)
    with pytest.raises(ValueError, match="unknown token id 7"):
        distances.path_length(0.5, 0.5, 7)
    with pytest.raises(ValueError, match="no free space"):
        distances.path_length(-3.0, 0.5, 0)
    assert distances.path_length(1.5, 1.5, 0) == pytest.approx(distances.path_length(0.5, 0.5, 1))


@pytest.mark.parametrize("name", ["5token_full", "7token_round"])
def test_lab_map_lengths_between_tokens(name):
    grid = load_map(os.path.join(MAPS, name, "saved-map.yaml"))
    tokens = read_tokens(os.path.join(MAPS, name, "token_positions.json"))
    distances = TokenDistances(GeodesicMap(grid.data, grid.resolution, grid.origin), tokens)
    assert distances.rejected == {}
    costmap = costmap_from_occupancy(grid.data, grid.resolution, grid.origin)
    # Lengths are measured between cell centres: up to half a diagonal off at each end.
    slack = math.sqrt(2.0) * grid.resolution
    ratios = []
    for a in tokens:
        for b in tokens:
            if a.name >= b.name:
                continue
            geodesic = distances.path_length(a.x, a.y, b.name)
            assert geodesic == pytest.approx(distances.path_length(b.x, b.y, a.name), abs=1e-9)
            straight = math.hypot(a.x - b.x, a.y - b.y)
            # Never shorter than the straight line ...
            assert geodesic >= straight - slack
            ratios.append(geodesic / straight)
            if tokens[1] in (a, b):
                # ... nor longer than a real plan (A* is slow on 2 cm cells: one token's pairs).
                _, planned = make_plan(costmap, (a.x, a.y, 0.0), (b.x, b.y))
                assert geodesic <= planned * 1.013 + slack
    if name == "7token_round":
        # Token 10 sits behind a wall from tokens 16 and 9: the path goes round it.
        assert max(ratios) > 1.08
