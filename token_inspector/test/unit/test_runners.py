"""MoveBaseRunner's decisions and the WallFollowerRunner's behaviours, on hand-made inputs."""
import math

import numpy as np
import pytest

from token_detector.percepts import Percepts, WallPoint
from token_inspector.runners import (GAVE_UP, REACHED, RECOVER, SEND_GOAL, WAIT, FollowWall, MoveBaseRunner,
                                     TowardsGoal, TurnTowardsGoal, TurnTowardsWall, WallFollowerRunner,
                                     phase2_wall_params)


def sent_runner(**kwargs):
    runner = MoveBaseRunner(**kwargs)
    runner.start((2.0, 1.0))
    assert runner.step(0.0) == SEND_GOAL
    runner.sent(0.0)
    assert runner.step(0.0) == WAIT
    return runner


def test_reached_by_feedback_distance():
    runner = sent_runner(reach_distance=0.04)
    runner.on_feedback((1.9, 1.0), 1.0)
    assert runner.step(1.0) == WAIT
    runner.on_feedback((1.97, 1.0), 1.1)
    assert runner.step(1.1) == REACHED


def test_success_result_is_reached():
    runner = sent_runner()
    runner.on_result(True, 5.0)
    assert runner.step(5.0) == REACHED


def test_failure_hands_over_to_the_wall_follower_for_recovery_time():
    runner = sent_runner(recovery_time=12.0)
    runner.on_result(False, 10.0)
    assert runner.step(10.0) == RECOVER
    assert runner.step(21.9) == RECOVER
    assert runner.step(22.0) == SEND_GOAL
    assert runner.failures == 1


def test_gives_up_after_consecutive_failures_only():
    runner = sent_runner(max_failures=3, recovery_time=1.0)
    now = 0.0
    for _ in range(2):
        runner.on_result(False, now)
        now += 1.0
        assert runner.step(now) == SEND_GOAL
        runner.sent(now)
    runner.on_result(True, now)          # a success in between resets the count
    runner.start((0.0, 0.0))
    for _ in range(2):
        runner.step(now)
        runner.sent(now)
        runner.on_result(False, now)
        now += 1.0
    assert runner.step(now) == SEND_GOAL
    runner.sent(now)
    runner.on_result(False, now)
    assert runner.step(now + 100.0) == GAVE_UP


def test_results_after_reaching_are_ignored():
    runner = sent_runner()
    runner.on_feedback((2.0, 1.0), 1.0)
    runner.on_result(False, 1.0)   # the cancel the node sent after REACHED
    assert runner.step(1.0) == REACHED
    assert runner.failures == 0


def test_a_try_without_progress_fails():
    """DWA shuttling 0.3 m back and forth for 30 s: a failure, then the wall follower."""
    runner = sent_runner(progress_time=30.0, progress_distance=0.5, recovery_time=12.0)
    for i in range(300):
        now = 0.1 * i
        runner.on_feedback((1.0 + 0.15 * math.sin(0.5 * now), 0.5), now)
        assert runner.step(now) == WAIT
    runner.on_feedback((1.0, 0.5), 30.0)
    assert runner.step(30.0) == RECOVER and runner.stalled and runner.failures == 1
    assert runner.step(42.0) == SEND_GOAL


def test_a_goal_nobody_answers_fails():
    """move_base died (or was restarting) when the goal went out: no feedback ever comes."""
    runner = sent_runner(progress_time=30.0, recovery_time=12.0)
    assert runner.step(29.9) == WAIT
    assert runner.step(30.0) == RECOVER and runner.stalled
    assert runner.step(42.0) == SEND_GOAL
    runner.sent(42.0)
    runner.on_feedback((1.0, 0.5), 43.0)   # the restarted move_base took the goal
    assert runner.step(72.0) == WAIT


def test_a_slow_but_steady_try_goes_on():
    runner = sent_runner(progress_time=30.0, progress_distance=0.5)
    for i in range(1200):   # 0.02 m/s: 0.5 m every 25 s
        now = 0.1 * i
        runner.on_feedback((0.002 * i, 0.0), now)
        assert runner.step(now) == WAIT


def test_a_visit_while_move_base_drives_is_a_success():
    runner = sent_runner(max_failures=2, recovery_time=1.0)
    runner.on_result(False, 0.0)
    assert runner.failures == 1
    runner.step(1.0)
    runner.sent(1.0)
    runner.visited()   # the Pixy saw the token before move_base arrived
    assert runner.step(1.0) == REACHED and runner.failures == 0


def test_bad_max_failures():
    with pytest.raises(ValueError):
        MoveBaseRunner(max_failures=0)


def wall_on_left(pose, front=math.inf):
    # A straight wall 0.3 m to the left: the front-left sector (30-60 deg) sees it at 0.3 / sin 60.
    return Percepts(sectors={"left": 0.3, "front_left": 0.3 / math.sin(math.radians(60)),
                             "front": front},
                    left_wall=WallPoint(0.3, math.pi / 2), pose=pose)


def kinds(runner):
    active = runner.active
    return type(getattr(active, "behaviour", active))


def test_wall_follower_runner_first_faces_the_goal():
    runner = WallFollowerRunner()
    runner.start((0.0, 2.0))                 # straight left of a robot facing +x
    linear, angular = runner.step(wall_on_left((0.0, 0.0, 0.0)))
    assert kinds(runner) is TurnTowardsGoal
    assert linear == 0.0 and angular > 0.0
    runner.step(wall_on_left((0.0, 0.0, math.pi / 2)))   # now facing it: done turning
    runner.step(wall_on_left((0.0, 0.0, math.pi / 2)))
    assert kinds(runner) is FollowWall


def test_wall_follower_runner_turns_round_a_wall_end():
    runner = WallFollowerRunner()
    runner.start((5.0, 0.0))
    runner.target.aligned = True
    end = Percepts(sectors={}, left_wall=WallPoint(0.35, 2.0), pose=(0.0, 0.0, 0.0))
    runner.step(end)
    assert kinds(runner) is TurnTowardsWall


def test_goal_ahead_and_clear_beats_the_wall():
    runner = WallFollowerRunner(near=0.5)
    runner.start((0.3, 0.0))
    runner.target.aligned = True
    linear, angular = runner.step(wall_on_left((0.0, 0.0, 0.0), front=1.0))
    assert kinds(runner) is TowardsGoal
    assert 0.0 < linear <= 0.3 and abs(angular) < 1e-9


def test_goal_behind_a_wall_ahead_leaves_the_wall_follower_in_charge():
    runner = WallFollowerRunner(near=0.5)
    runner.start((0.3, 0.0))
    runner.target.aligned = True
    runner.step(wall_on_left((0.0, 0.0, 0.0), front=0.25))
    assert kinds(runner) is FollowWall


def test_towards_goal_stops_on_the_goal_and_turns_to_it():
    towards = TowardsGoal(WallFollowerRunner().target, phase2_wall_params())
    towards.target.xy = (0.0, 0.0)
    linear, _ = towards.act(Percepts(pose=(0.0, 0.0, 0.0)))
    assert linear == 0.0
    towards.target.xy = (0.0, -1.0)          # to the right, off the nose
    linear, angular = towards.act(Percepts(pose=(0.0, 0.0, 0.0)))
    assert linear == pytest.approx(0.0, abs=1e-9) and angular < 0.0


def test_wall_distance_is_larger_than_phase_one():
    params = phase2_wall_params()
    assert params.wall_distance > 0.20 and params.detection_distance > params.wall_distance


def wall_along(y):
    """Scan points (base_footprint) of a straight wall along the robot's heading at lateral y."""
    xs = np.linspace(-0.6, 0.6, 121)
    return np.stack([xs, np.full_like(xs, y)], axis=1)


def test_turn_towards_goal_goes_the_long_way_when_the_short_one_swings_into_a_wall():
    # Footprint centre 3.2 cm behind the axle: turning left by 1.95 rad swings it into a post
    # 12.5 cm behind-right of the LiDAR; the right turn round keeps it clear.
    bearing = 1.95
    post = np.array([[0.125 * math.cos(math.radians(-130.0)) - 0.032,
                      0.125 * math.sin(math.radians(-130.0))]])
    runner = WallFollowerRunner()
    runner.start((2.0 * math.cos(bearing), 2.0 * math.sin(bearing)))
    beside_post = wall_on_left((0.0, 0.0, 0.0))
    beside_post.obstacles = post
    linear, angular = runner.step(beside_post)
    assert kinds(runner) is TurnTowardsGoal
    assert linear == 0.0 and angular < 0.0
    linear, angular = runner.step(wall_on_left((0.0, 0.0, 0.0)))
    assert angular > 0.0                    # nothing in the way: the short way


def test_turn_towards_goal_gives_up_the_turn_between_two_walls():
    runner = WallFollowerRunner()
    runner.start((0.0, 2.0))
    walls = np.vstack([wall_along(-0.13), wall_along(0.13)])
    between = wall_on_left((0.0, 0.0, 0.0))
    between.obstacles = walls
    runner.step(between)
    assert runner.target.aligned            # no turn: the wall behaviours take over
    linear, angular = runner.step(between)
    assert kinds(runner) is not TurnTowardsGoal


def test_wall_follower_runner_does_not_drive_into_a_wall_end_beside_the_front_cone():
    # A wall end 25 degrees off the nose, 0.25 m ahead: outside the front cone, in the footprint's way.
    runner = WallFollowerRunner()
    runner.start((3.0, 0.0))
    runner.target.aligned = True
    percepts = Percepts(pose=(0.0, 0.0, 0.0), free_ahead=0.0)
    linear, _ = runner.step(percepts)
    assert linear == 0.0
