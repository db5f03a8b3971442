import math

import numpy as np

from grid_navigation import dynamic_window
from grid_navigation.dynamic_window import ARRIVED, BLOCKED, FOLLOWING, DynamicWindowController

NO_SCAN = np.zeros((0, 2))


def wall_ahead(distance):
    """Scan points of a wall across the robot's path, distance ahead of base_footprint."""
    ys = np.linspace(-0.5, 0.5, 101)
    return np.stack([np.full_like(ys, distance), ys], axis=1)


def controller_on(points):
    controller = DynamicWindowController()
    controller.set_path(points, tuple(points[-1]) + (0.0,))
    return controller


def test_speeds_within_burger_limits_and_acceleration():
    controller = controller_on([(0.0, 0.0), (3.0, 1.0)])
    last_v, last_w = 0.0, 0.0
    for _ in range(20):
        v, w, state = controller.compute((0.0, 0.0, math.atan2(1.0, 3.0)), NO_SCAN, 0.1)
        assert state == FOLLOWING
        assert -0.05 <= v <= 0.22 and abs(w) <= 2.84
        assert abs(v - last_v) <= 2.5 * 0.1 + 1e-9 and abs(w - last_w) <= 3.2 * 0.1 + 1e-9
        last_v, last_w = v, w
    assert v > 0.2


def test_stops_before_a_wall_on_the_path():
    # A wall the map does not know, across the path 0.4 m ahead; the robot comes at full speed.
    controller = controller_on([(0.0, 0.0), (2.0, 0.0)])
    controller.command = (0.22, 0.0)
    x, yaw, closest = 0.0, 0.0, math.inf
    for _ in range(50):
        v, w, state = controller.compute((x, 0.0, yaw), wall_ahead(0.4 - x), 0.1)
        x += v * 0.1
        yaw += w * 0.1
        closest = min(closest, 0.4 - (x + 0.073))
    assert 0.01 <= closest < 0.1    # it got near, then stopped short of the margin
    angles = np.linspace(-math.pi, math.pi, 120, endpoint=False)
    boxed_in = np.stack([0.115 * np.cos(angles) - 0.032, 0.115 * np.sin(angles)], axis=1)
    fresh = controller_on([(0.0, 0.0), (2.0, 0.0)])
    assert fresh.compute((0.0, 0.0, 0.0), boxed_in, 0.1) == (0.0, 0.0, BLOCKED)
    v, _, state = controller_on([(0.0, 0.0), (2.0, 0.0)]).compute((0.0, 0.0, 0.0), wall_ahead(0.6), 0.1)
    assert state == FOLLOWING and v > 0.0


def test_turn_on_the_spot_swings_the_footprint_away_from_the_side_turned_to():
    controller = DynamicWindowController()
    # A wall along the left, 0.13 m from base_footprint: closer than the 0.137 m the footprint
    # sweeps turning all round, but a left turn moves the footprint's centre to the right.
    xs = np.linspace(-0.6, 0.6, 121)
    left_wall = np.stack([xs, np.full_like(xs, 0.13)], axis=1)
    assert controller.turn_is_safe(math.pi / 2, left_wall)
    assert not controller.turn_is_safe(-math.pi / 2, left_wall)


def test_turns_on_the_spot_towards_a_path_behind():
    # A U-turn: the path goes back past the robot, 0.4 m to its left.
    controller = controller_on([(0.0, 0.0), (0.05, 0.0), (0.05, 0.4), (-1.0, 0.4)])
    yaw = 0.0
    for _ in range(30):
        v, w, state = controller.compute((0.0, 0.0, yaw), NO_SCAN, 0.1)
        if not controller.turning:
            break
        assert state == FOLLOWING and v == 0.0 and w > 0.0
        yaw += w * 0.1
    # Until the carrot, 0.35 m along the path at (0.05, 0.3), is nearly ahead.
    assert abs(yaw - math.atan2(0.3, 0.05)) < 0.35


def test_local_path_bends_away_from_an_unmapped_obstacle():
    controller = controller_on([(0.0, 0.0), (1.0, 0.0)])
    controller.progress = 0.0
    post = np.array([[0.5, -0.05]])
    local = controller.local_path((0.0, 0.0, 0.0), post)
    x, y = local.at(0.5)
    footprint_centre = (float(x) - 0.032, float(y))
    assert math.hypot(footprint_centre[0] - 0.5, footprint_centre[1] + 0.05) > 0.105 + controller.p["safety_margin"]
    assert float(y) > 0.0


def test_turns_to_goal_yaw_then_arrives():
    controller = DynamicWindowController()
    controller.set_path([(0.0, 0.0), (0.01, 0.0)], (0.01, 0.0, 1.0))
    yaw, w_seen = 0.0, []
    for _ in range(100):
        v, w, state = controller.compute((0.0, 0.0, yaw), NO_SCAN, 0.1)
        if state == ARRIVED:
            break
        assert v == 0.0
        w_seen.append(w)
        yaw += w * 0.1
    assert state == ARRIVED
    assert abs(yaw - 1.0) < math.radians(10)
    assert max(w_seen) <= 2.84


def test_arc_poses_follow_a_circle():
    x, y, yaw = dynamic_window.arc_poses(0.2, 1.0, math.pi)
    np.testing.assert_allclose(np.hypot(x, y - 0.2), 0.2, atol=1e-9)
    xs, ys, _ = dynamic_window.arc_poses(np.array([0.1, 0.2]), np.array([0.0, 0.0]), 1.0)
    assert xs.shape == (2, 20) and xs[1, -1] == 0.2 and not ys.any()


def test_path_closest_on_a_stretch_of_zero_length():
    # A local path taken at the plan's very end is one point, doubled: s = [0, 0].
    path = dynamic_window.Path([(0.3, 0.1)])
    s, d = path.closest(np.array([0.0, 0.3]), np.array([0.0, 0.0]), 0.0, 0.6)
    np.testing.assert_allclose(s, [0.0, 0.0])
    np.testing.assert_allclose(d, [math.hypot(0.3, 0.1), 0.1])
    # The same with repeated points at the start of a longer path and s_from on them.
    path = dynamic_window.Path([(0.0, 0.0), (0.0, 0.0), (1.0, 0.0)])
    s, d = path.closest(0.5, 0.2, 0.0, 0.0)
    assert s[0] == 0.0 and abs(d[0] - math.hypot(0.5, 0.2)) < 1e-9


def test_follows_on_from_past_the_end_of_the_plan():
    # Swung 11 cm past the goal and facing back to it: the plan's nearest point is its end, the
    # local path one point (move_base crashed here with "attempt to get argmin of an empty
    # sequence", and the goal was aborted).
    controller = controller_on([(0.0, 0.0), (0.5, 0.0)])
    v, w, state = controller.compute((0.6, 0.05, -2.6), NO_SCAN, 0.1)
    assert controller.progress == 0.5
    assert state == FOLLOWING
