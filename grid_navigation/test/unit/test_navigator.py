import numpy as np
import pytest

from grid_navigation import navigator
from grid_navigation.global_planner import PlanningError
from grid_navigation.navigator import ABORTED, ACTIVE, PREEMPTED, Navigator


def room_navigator():
    grid = np.zeros((40, 40), dtype=np.int8)
    grid[0, :] = grid[-1, :] = grid[:, 0] = grid[:, -1] = 100
    grid[20, :] = 100       # the top half is sealed off
    grid[5:8, 30:33] = -1   # an unknown patch
    nav = Navigator()
    nav.set_map(grid, 0.05, (0.0, 0.0, 0.0))
    return nav


def test_bad_goals_abort_at_once_with_reasons():
    nav = room_navigator()
    start = (0.5, 0.5, 0.0)
    for goal, reason in [((-1.0, 0.5, 0.0), navigator.REASON_GOAL_OUTSIDE_MAP),
                         ((0.5, 1.02, 0.0), navigator.REASON_GOAL_IN_WALL),
                         ((1.57, 0.32, 0.0), navigator.REASON_GOAL_IN_WALL),
                         ((0.5, 1.5, 0.0), navigator.REASON_NO_PATH)]:
        assert nav.set_goal(goal, start, 0.0) == ABORTED
        assert nav.reason == reason and nav.message


def test_no_map_aborts():
    nav = Navigator()
    assert nav.set_goal((1.0, 1.0, 0.0), (0.0, 0.0, 0.0), 0.0) == ABORTED
    assert nav.reason == navigator.REASON_NO_MAP


def test_cancel_and_timeout():
    nav = room_navigator()
    assert nav.set_goal((1.5, 0.5, 0.0), (0.5, 0.5, 0.0), 0.0) == ACTIVE
    assert nav.plan[-1] == (1.5, 0.5)
    nav.cancel()
    assert nav.state == PREEMPTED
    nav.p["goal_timeout"] = 5.0
    nav.set_goal((1.5, 0.5, 0.0), (0.5, 0.5, 0.0), 0.0)
    assert nav.update((0.5, 0.5, 0.0), np.zeros((0, 2)), 6.0, 0.1) == (0.0, 0.0)
    assert nav.state == ABORTED and nav.reason == navigator.REASON_TIMEOUT


def test_blocked_robot_recovers_then_aborts_stuck():
    nav = room_navigator()
    nav.set_goal((1.5, 0.5, 0.0), (0.5, 0.5, 0.0), 0.0)
    # A box around the robot that the map does not know: nothing can move it.
    angles = np.linspace(-np.pi, np.pi, 90, endpoint=False)
    box = np.stack([0.125 * np.cos(angles) - 0.032, 0.125 * np.sin(angles)], axis=1)
    t = 0.0
    while nav.state == ACTIVE and t < 60.0:
        v, w = nav.update((0.5, 0.5, 0.0), box, t, 0.1)
        assert (v, w) == (0.0, 0.0)
        t += 0.1
    assert nav.state == ABORTED and nav.reason == navigator.REASON_STUCK


def test_marks_are_cleared_when_they_cover_the_goal_or_leave_a_new_goal_no_path():
    nav = room_navigator()
    # Scan points across the whole room at x = 1.0 (a phantom: the map has no wall there).
    ys = np.arange(0.06, 0.95, 0.02)
    nav.mark_scan_obstacles((0.0, 0.0, 0.0), np.stack([np.full(len(ys), 1.0), ys], axis=1))
    with pytest.raises(PlanningError):
        nav.make_plan((0.5, 0.5, 0.0), (1.5, 0.5, 0.0))
    assert nav.set_goal((1.5, 0.5, 0.0), (0.5, 0.5, 0.0), 0.0) == ACTIVE
    assert nav.plan[-1] == (1.5, 0.5)
    # A mark on the goal itself (seen from a wrong pose) does not make it a goal in a wall.
    nav.mark_scan_obstacles((0.0, 0.0, 0.0), np.array([[1.0, 0.5], [1.02, 0.5]]))
    assert nav.set_goal((1.0, 0.5, 0.0), (0.5, 0.5, 0.0), 0.0) == ACTIVE
    # Nor does one made on the way, at the next periodic replan.
    nav.mark_scan_obstacles((0.0, 0.0, 0.0), np.array([[1.0, 0.5], [1.02, 0.5]]))
    nav.update((0.5, 0.5, 0.0), np.zeros((0, 2)), nav.p["planner_period"], 0.1)
    assert nav.state == ACTIVE


def test_a_plan_that_takes_longer_than_the_planner_period_still_lets_the_robot_drive():
    # In a fast simulation the node's loop stops while it plans: the next update comes 30 s of
    # sim time later, beyond the planner period. It must drive then, not plan again.
    nav = room_navigator()
    pose = (0.5, 0.5, 0.0)
    assert nav.set_goal((1.5, 0.5, 0.0), pose, 0.0) == ACTIVE
    plan = nav.plan
    v, _ = nav.update(pose, np.zeros((0, 2)), 30.0, 0.1)
    assert nav.plan is plan and v > 0.0
