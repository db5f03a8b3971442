"""TokenApproach: the orders of each control step on the way onto a token."""
import math

import numpy as np

from token_detector.percepts import Percepts, WallPoint
from token_inspector.approach import (COMMAND, DEBUG, END_GOAL, INFO, RELOCALIZE, SEND_GOAL, UNREACHED, VISITED,
                                      WARN, Standby, TokenApproach, approach_target)
from token_inspector.give_way import DRIVE, GO_ON, STAND
from token_inspector.runners import MoveBaseRunner, WallFollowerRunner

GOAL, TARGET = (2.0, 1.0), (2.0, 0.9)


def beside_a_wall():
    return Percepts(sectors={"left": 0.3, "front_left": 0.3 / math.sin(math.radians(60)), "front": math.inf},
                    left_wall=WallPoint(0.3, math.pi / 2), pose=(0.0, 0.0, 0.0))


class Beside(object):
    """A GeodesicMap that puts every token's target at TARGET, beside it: the token is near a wall."""

    def approach_point(self, x, y):
        return TARGET

    def clearance(self, x, y):
        return 0.1


class Open(object):
    """A GeodesicMap with room all round every token."""

    def approach_point(self, x, y):
        return (x, y)

    def clearance(self, x, y):
        return 0.3


def started(max_failures=3, recovery_time=12.0, give_up_time=0.0, progress_time=30.0):
    approach = TokenApproach(MoveBaseRunner(max_failures=max_failures, recovery_time=recovery_time,
                                            progress_time=progress_time),
                             WallFollowerRunner(), give_up_time)
    approach.start(4, GOAL, Beside(), 0.0)
    return approach


def step(approach, now, on_token=None, lost=False, blind=False):
    return approach.step(now, lambda: on_token, lost, beside_a_wall, blind)


def driving(approach):
    """The approach once move_base has its goal (sent at t = 0)."""
    step(approach, 0.0)
    approach.move_base_runner.sent(0.0)
    return approach


def failed(approach):
    """The approach once move_base failed its first goal at t = 1."""
    driving(approach).move_base_runner.on_result(False, 1.0)
    return approach


def kinds(orders):
    return [order[0] for order in orders if order[0] != DEBUG]


def test_the_goal_goes_to_move_base_once_then_it_drives():
    approach = started()
    assert (SEND_GOAL, TARGET) in step(approach, 0.0)
    approach.move_base_runner.sent(0.0)
    assert kinds(step(approach, 0.1)) == []          # move_base drives: nothing to do


def test_standing_on_the_token_ends_the_goal_and_reports_the_visit():
    approach = driving(started())
    assert step(approach, 0.1, on_token=("pixy", 0.05)) == [(END_GOAL,), (VISITED, ("pixy", 0.05))]


def test_a_token_not_reached_in_give_up_time_is_reported_unreached():
    # progress_time 0: move_base drives on for the whole time, its result alone would end a try
    approach = driving(started(give_up_time=300.0, progress_time=0.0))
    assert kinds(step(approach, 299.0)) == []
    assert step(approach, 300.5) == [(END_GOAL,), (UNREACHED,)]
    assert step(approach, 300.6, on_token=("base", 300.6)) == [(END_GOAL,), (VISITED, ("base", 300.6))]
    never = driving(started(progress_time=0.0))
    assert UNREACHED not in kinds(step(never, 1e6))


def test_a_lost_localization_ends_the_goal_and_asks_to_localize_again():
    approach = driving(started())
    assert step(approach, 0.1, lost=True) == [(END_GOAL,), (RELOCALIZE,)]
    approach.restart()
    assert (SEND_GOAL, TARGET) in step(approach, 0.2)


def test_a_failure_hands_over_to_the_wall_follower_for_the_recovery_time_then_move_base_again():
    approach = failed(started(recovery_time=12.0))
    assert kinds(step(approach, 1.1)) == [WARN, END_GOAL, COMMAND]
    assert kinds(step(approach, 1.2)) == [COMMAND]      # warned once
    assert (SEND_GOAL, TARGET) in step(approach, 13.5)


def test_after_max_failures_the_wall_follower_drives_alone():
    approach = failed(started(max_failures=1))
    orders = step(approach, 1.1)
    assert kinds(orders) == [WARN, END_GOAL] and "wall follower runner from now on" in orders[1][1]
    for now in (1.2, 30.0, 60.0):
        assert kinds(step(approach, now)) == [COMMAND]


def test_a_wall_follower_that_does_not_move_the_robot_backs_off_and_says_so():
    approach = failed(started(max_failures=1))
    step(approach, 1.1)
    warnings = []
    for k in range(50):     # 5 s of commands, the pose standing still (a wall the scan cannot see)
        orders = approach.step(1.2 + 0.1 * k, lambda: None, False,
                               lambda: Percepts(sectors={"left": 0.3}, left_wall=WallPoint(0.3, math.pi / 2),
                                                pose=(0.0, 0.0, 0.0), time=1.2 + 0.1 * k))
        warnings += [order[1] for order in orders if order[0] == WARN]
    assert warnings == ["token 4: the robot was told to move and did not; backing off"]


def test_a_blind_robot_ends_the_goal_stands_still_and_sends_it_again_when_it_sees():
    approach = driving(started())
    assert step(approach, 0.1, blind=True) == [(END_GOAL,), (COMMAND, 0.0, 0.0)]
    assert step(approach, 0.2, on_token=("pixy", 0.15), blind=True) == [(COMMAND, 0.0, 0.0)], \
        "nothing is judged while blind"
    assert (SEND_GOAL, TARGET) in step(approach, 5.0)


def test_a_blind_robot_on_the_wall_follower_alone_keeps_it():
    approach = failed(started(max_failures=1))
    assert kinds(step(approach, 1.1)) == [WARN, END_GOAL]
    step(approach, 1.2, blind=True)
    assert kinds(step(approach, 5.0)) == [COMMAND], "the wall follower drives on, move_base stays out"


def test_move_base_done_short_of_the_token_is_a_failure():
    approach = driving(started())
    approach.move_base_runner.on_result(True, 1.0)      # move_base says reached, the check says no
    orders = step(approach, 1.1)
    assert kinds(orders) == [END_GOAL, WARN] and approach.move_base_runner.failures == 1


def test_a_visit_by_the_base_alone_counts_after_one_turn_on_the_spot():
    approach = TokenApproach(MoveBaseRunner(), WallFollowerRunner())
    approach.start(4, GOAL, Open(), 0.0)
    driving(approach)
    yaw = [0.0]
    turning = lambda: Percepts(pose=GOAL + (yaw[0],))     # noqa: E731
    orders = approach.step(0.1, lambda: ("base", 0.1), False, turning)
    assert kinds(orders) == [END_GOAL, INFO, COMMAND] and orders[-1] == (COMMAND, 0.0, 1.0)
    for now in np.arange(0.2, 6.2, 0.1):
        yaw[0] = now - 0.1
        assert approach.step(now, lambda: ("base", now), False, turning) == [(COMMAND, 0.0, 1.0)]
    yaw[0] = 2 * math.pi + 0.05
    assert approach.step(6.5, lambda: ("base", 6.5), False, turning) == [(COMMAND, 0.0, 0.0),
                                                                         (VISITED, ("base", 0.1))]


def test_a_pixy_sighting_in_the_turn_makes_the_visit_and_a_lost_pose_ends_the_turn():
    approach = TokenApproach(MoveBaseRunner(), WallFollowerRunner())
    approach.start(4, GOAL, Open(), 0.0)
    driving(approach)
    step(approach, 0.1, on_token=("base", 0.1))
    assert step(approach, 0.2, on_token=None) == [(COMMAND, 0.0, 1.0)]
    assert step(approach, 0.3, on_token=("pixy", 0.28)) == [(COMMAND, 0.0, 0.0), (VISITED, ("pixy", 0.28))]
    approach.start(5, GOAL, Open(), 1.0)
    driving(approach)
    step(approach, 1.1, on_token=("base", 1.1))
    assert step(approach, 1.2, lost=True) == [(COMMAND, 0.0, 0.0), (RELOCALIZE,)]
    approach.restart()
    assert (SEND_GOAL, GOAL) in step(approach, 1.3, on_token=None)


def test_a_base_visit_beside_a_wall_or_without_a_map_counts_at_once():
    for free_space in (Beside(), None):
        approach = TokenApproach(MoveBaseRunner(), WallFollowerRunner())
        approach.start(4, GOAL, free_space, 0.0)
        driving(approach)
        assert step(approach, 0.1, on_token=("base", 0.1)) == [(END_GOAL,), (VISITED, ("base", 0.1))]


class FreeSpace(object):
    """A GeodesicMap's approach_point: free to the right of x = 1, nothing within reach left of x = 0."""

    def approach_point(self, x, y):
        if x < 0.0:
            raise ValueError("(%.2f, %.2f) has no free space within 0.25 m" % (x, y))
        return (x, y) if x >= 1.0 else (1.025, y)

    def clearance(self, x, y):
        return 0.3


def test_the_target_is_the_token_unless_it_lies_too_close_to_a_wall():
    assert approach_target(None, (0.5, 2.0)) == ((0.5, 2.0), None)
    assert approach_target(FreeSpace(), (1.5, 2.0)) == ((1.5, 2.0), None)
    target, note = approach_target(FreeSpace(), (0.95, 2.0))
    assert target == (1.025, 2.0) and "(1.02, 2.00) beside it" in note


def test_a_token_the_robot_cannot_get_near_goes_to_move_base_as_it_is_with_the_reason():
    target, note = approach_target(FreeSpace(), (-0.5, 2.0))
    assert target == (-0.5, 2.0) and "no free space" in note and "as it is" in note


def test_the_first_step_says_where_the_target_lies():
    approach = TokenApproach(MoveBaseRunner(), WallFollowerRunner())
    for goal, level in (((0.95, 2.0), INFO), ((-0.5, 2.0), WARN), ((1.5, 2.0), None)):
        approach.start(3, goal, FreeSpace(), 0.0)
        first, second = step(approach, 0.0), step(approach, 0.1)
        notes = [order for order in first + second if order[0] in (INFO, WARN)]
        assert [kind for kind, _ in notes] == ([level] if level else [])
        assert all(text.startswith("token 3 ") for _, text in notes)


def test_giving_way_drives_to_the_refuge_stands_there_then_goes_on_with_its_failures_as_they_were():
    approach = failed(started(recovery_time=0.5))
    step(approach, 1.1)
    runner = approach.move_base_runner
    assert runner.failures == 1
    refuge = (2.6, 0.8)
    way = [DRIVE, refuge, "tb3_0", None]
    orders = approach.step(1.2, lambda: None, False, beside_a_wall, False, lambda now: tuple(way))
    assert kinds(orders) == [END_GOAL, INFO, SEND_GOAL] and orders[-1] == (SEND_GOAL, refuge)
    assert "giving way to tb3_0" in orders[1][1]
    runner.sent(1.2)
    assert kinds(approach.step(1.3, lambda: None, False, beside_a_wall, False, lambda now: tuple(way))) == []
    runner.on_result(False, 1.4)        # move_base cannot get there either: stand where it is
    assert kinds(approach.step(1.5, lambda: None, False, beside_a_wall, False, lambda now: tuple(way))) == [
        END_GOAL, COMMAND]
    assert approach.step(1.6, lambda: None, False, beside_a_wall, False, lambda now: tuple(way)) == [
        (COMMAND, 0.0, 0.0)]
    way[:] = [GO_ON, None, None, "tb3_0 has passed"]
    orders = approach.step(9.0, lambda: None, False, beside_a_wall, False, lambda now: tuple(way))
    assert kinds(orders) == [END_GOAL, INFO] and orders[1][1] == "token 4: tb3_0 has passed; on to the token"
    assert runner.failures == 1
    assert (SEND_GOAL, TARGET) in approach.step(9.1, lambda: None, False, beside_a_wall, False, lambda now: None)


def test_standing_in_the_way_without_a_refuge_stops_the_robot_but_a_visit_still_counts():
    approach = driving(started())

    def way(now):
        return STAND, None, "tb3_0", None
    assert kinds(approach.step(0.5, lambda: None, False, beside_a_wall, False, way)) == [END_GOAL, INFO, COMMAND]
    evidence = ("pose_tf", 0.6)
    assert kinds(approach.step(0.6, lambda: evidence, False, beside_a_wall, False, way)) == [END_GOAL, VISITED]


def test_waiting_for_a_token_a_robot_in_the_way_drives_to_the_refuge_once_and_stands_after():
    standby = Standby()
    assert standby.step(None) == [] and standby.step((GO_ON, None, None, "tb3_0 has passed")) == []
    orders = standby.step((DRIVE, (1.0, 2.0), "tb3_0", None))
    assert kinds(orders) == [INFO, SEND_GOAL] and orders[1] == (SEND_GOAL, (1.0, 2.0)) and "tb3_0" in orders[0][1]
    assert standby.step((DRIVE, (1.0, 2.0), "tb3_0", None)) == []     # move_base is on it
    assert standby.step((STAND, None, "tb3_0", None)) == []
    assert kinds(standby.step((GO_ON, None, None, "tb3_0 has passed"))) == [END_GOAL, INFO]
    assert standby.step(None) == []
