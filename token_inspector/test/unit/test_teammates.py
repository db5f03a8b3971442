"""A team mate's body cuts the beams that meet it (token_inspector.teammates)."""
import math

import numpy as np
import pytest

from token_inspector.teammates import body_centres, cut_at_bodies, possible_bodies, robot_names, still_on_the_way

# A 360-beam scan, one beam per degree from straight ahead, every beam 3 m to a wall.
ANGLE_MIN, INCREMENT, RANGE_MIN = 0.0, math.radians(1.0), 0.12
WALLS = [3.0] * 360


def test_a_body_ahead_ends_the_beams_through_it_at_its_edge():
    ranges = cut_at_bodies(WALLS, ANGLE_MIN, INCREMENT, RANGE_MIN, [(1.0, 0.0)], 0.1)
    assert ranges[0] == pytest.approx(0.9)
    # A beam 5 degrees off passes 8.7 cm from the centre: it meets the disc, farther in.
    off = math.radians(5)
    assert ranges[5] == pytest.approx(math.cos(off) - math.sqrt(0.01 - math.sin(off) ** 2))
    assert ranges[6] == 3.0 and ranges[354] == 3.0 and ranges[180] == 3.0     # passes by, and behind
    assert np.count_nonzero(ranges < 3.0) == 11


def test_a_wall_nearer_than_the_body_keeps_its_range_and_no_return_gets_the_body():
    walls = list(WALLS)
    walls[0], walls[1], walls[2] = 0.5, float("inf"), 0.0
    ranges = cut_at_bodies(walls, ANGLE_MIN, INCREMENT, RANGE_MIN, [(1.0, 0.0)], 0.1)
    assert ranges[0] == 0.5
    assert 0.9 < ranges[1] < 0.91 and 0.9 < ranges[2] < 0.91
    assert ranges[200] == 3.0


def test_a_beam_without_a_return_and_without_a_body_stays_without_one():
    walls = [0.0] * 360
    ranges = cut_at_bodies(walls, ANGLE_MIN, INCREMENT, RANGE_MIN, [(0.0, 1.0)], 0.1)
    assert ranges[90] == pytest.approx(0.9) and ranges[0] == 0.0 and ranges[270] == 0.0


def test_a_body_touching_the_lidar_is_marked_at_the_minimum_range():
    ranges = cut_at_bodies(WALLS, ANGLE_MIN, INCREMENT, RANGE_MIN, [(0.15, 0.0)], 0.1)
    assert ranges[0] == RANGE_MIN


def test_body_centres_are_taken_into_the_scans_frame():
    # The LiDAR at (1, 1) facing +y; a team mate's base at (1, 3) facing -y: its centre 3.2 cm
    # behind its axle is at (1, 3.032), 2.032 m straight ahead of the LiDAR.
    (x, y), = body_centres([(1.0, 3.0, -math.pi / 2)], (1.0, 1.0, math.pi / 2), -0.032)
    assert x == pytest.approx(2.032) and y == pytest.approx(0.0, abs=1e-9)


def test_a_mate_placed_inside_this_robots_own_disc_is_left_out():
    # Two clouds sure on one look-alike place put the mate 4 cm from this robot's centre: no
    # Burger fits there. One 15 cm off, side by side, can be real and stays.
    centres = [(0.04, 0.0), (0.0, -0.15), (1.0, 0.0)]
    assert possible_bodies(centres, (0.0, 0.0), 0.105) == ([1, 2], [0])
    assert possible_bodies(centres, (1.0, 0.05), 0.105) == ([0, 1], [2])


def test_a_team_is_named_by_names_or_by_the_simulators_robots_list():
    assert robot_names(["tb3_0", "tb3_1"]) == ["tb3_0", "tb3_1"]
    assert robot_names([{"name": "tb3_0", "x": 1.0}, {"name": "tb3_1", "x": 2.0}]) == ["tb3_0", "tb3_1"]


def test_a_finished_robot_gives_way_while_a_mate_tours_on_and_is_heard_from():
    names = ["tb3_1", "tb3_2", "tb3_3"]
    phases = {"tb3_1": "touring", "tb3_2": "done", "tb3_3": "localizing"}
    heard = {"tb3_1": 95.0, "tb3_2": 99.0, "tb3_3": 99.0}
    assert still_on_the_way(names, phases, heard, 100.0, 10.0) == ["tb3_1", "tb3_3"]
    # tb3_1 silent for longer than the silence: stopped, no more waiting for it; one never heard is not waited for.
    assert still_on_the_way(names, phases, heard, 105.5, 10.0) == ["tb3_3"]
    assert still_on_the_way(["tb3_4"], {}, {}, 0.0, 10.0) == []
