"""Wall following: each behaviour on hand-made percepts (the closed-loop round trips are
token_mission's test_wall_following_closed_loop.py)."""
import math

import numpy as np
import pytest

from token_detector.percepts import Percepts, WallPoint
from token_detector.roundtrip_monitor import RoundtripMonitor
from token_detector.wall_following import (MAX_ANGULAR, MAX_LINEAR, FindWall, FollowWall, TurnTowardsWall,
                                           WallFollower, WallFollowingParams)


PARAMS = WallFollowingParams()


FAR = math.inf


def percepts(front=FAR, front_left=FAR, left=FAR, wall=None, pose=None, free_ahead=FAR):
    return Percepts(sectors={"front": front, "front_left": front_left, "left": left},
                    left_wall=wall, pose=pose, free_ahead=free_ahead)


def straight_wall(distance, heading_error=0.0):
    """Percepts beside a long straight wall on the left, turned towards it by heading_error."""
    return percepts(front_left=distance / math.sin(math.radians(60.0) + heading_error),
                    left=distance, wall=WallPoint(distance, math.pi / 2.0 - heading_error))


def test_params_reject_inconsistent_distances():
    with pytest.raises(ValueError):
        WallFollowingParams(wall_distance=0.4, detection_distance=0.3)
    with pytest.raises(ValueError):
        WallFollowingParams(stop_distance=0.5, slow_distance=0.4)
    with pytest.raises(ValueError):
        WallFollowingParams(min_free_ahead=0.2, slow_free_ahead=0.1)


def test_free_speed_falls_with_the_straight_run_left():
    assert PARAMS.free_speed(FAR) == pytest.approx(PARAMS.max_speed)
    assert PARAMS.free_speed(0.20) == pytest.approx(PARAMS.max_speed)
    assert PARAMS.free_speed(0.11) == pytest.approx(PARAMS.max_speed / 2.0)
    assert PARAMS.free_speed(0.02) == 0.0 and PARAMS.free_speed(0.0) == 0.0


def test_follow_wall_applicable_only_with_a_wall_in_reach():
    follow = FollowWall()
    assert follow.applicable(straight_wall(0.2))
    assert not follow.applicable(percepts())
    assert not follow.applicable(percepts(wall=WallPoint(0.35, math.pi / 2.0)))


def test_follow_wall_drives_straight_at_the_preferred_distance():
    linear, angular = FollowWall().act(straight_wall(PARAMS.wall_distance))
    assert linear == pytest.approx(PARAMS.max_speed)
    assert angular == pytest.approx(0.0, abs=1e-9)


def test_follow_wall_steers_back_to_the_preferred_distance():
    follow = FollowWall()
    assert follow.act(straight_wall(0.27))[1] > 0.0      # too far: turn left
    assert follow.act(straight_wall(0.14))[1] < 0.0      # too near: turn right
    assert follow.act(straight_wall(0.2, heading_error=0.3))[1] < 0.0   # heading in: right
    assert follow.act(straight_wall(0.2, heading_error=-0.3))[1] > 0.0  # heading out: left


def test_in_a_corridor_narrower_than_twice_the_wall_distance_the_robot_keeps_to_its_middle():
    # Phase 2's 0.30 m in a corridor with 0.18 m to each wall: straight on along its middle, and
    # turned towards the right wall (nearest ahead on the right) it turns left, away from it.
    follow = FollowWall(WallFollowingParams(wall_distance=0.30, detection_distance=0.40))
    middle = straight_wall(0.18)
    middle.sectors["right"] = 0.18
    assert follow.act(middle)[1] == pytest.approx(0.0, abs=1e-9)
    towards_right = percepts(front=0.3, front_left=0.45, left=0.19, wall=WallPoint(0.18, math.pi / 2 + 0.35))
    towards_right.sectors.update(front_right=0.22, right=0.18)
    assert follow.act(towards_right)[1] > 0.0
    assert follow.act(percepts(front=0.3, front_left=0.45, left=0.19, wall=WallPoint(0.18, math.pi / 2 + 0.35)))[1] < 0.0


def test_in_a_corner_with_walls_ahead_and_right_the_robot_turns_right_as_ever():
    # Measured on the lab world, from phase 2's start of a team robot: the left return ahead
    # (a corner), the right wall near: not a corridor, the wall ahead turns the robot right.
    follow = FollowWall(WallFollowingParams(wall_distance=0.30, detection_distance=0.40))
    corner = percepts(front=0.178, front_left=0.195, left=0.395, wall=WallPoint(0.178, 0.105))
    corner.sectors.update(front_right=0.156, right=0.150)
    assert follow.act(corner)[1] < -2.0


def test_follow_wall_turns_right_on_the_spot_before_a_wall_ahead():
    corner = percepts(front=0.18, front_left=0.25, left=0.2, wall=WallPoint(0.18, 0.05))
    linear, angular = FollowWall().act(corner)
    assert linear == pytest.approx(0.0)
    assert angular < -1.0


def test_follow_wall_leaves_a_dead_end_whose_side_walls_are_nearer():
    # Side walls at 0.16 m, the end wall at 0.19 m: the wall ahead must win.
    dead_end = percepts(front=0.19, front_left=0.2, left=0.16, wall=WallPoint(0.16, math.pi / 2))
    linear, angular = FollowWall().act(dead_end)
    assert linear == pytest.approx(0.0)
    assert angular < -1.0


def test_follow_wall_slows_down_as_the_front_closes_in():
    follow = FollowWall()
    speeds = [follow.act(percepts(front=front, wall=WallPoint(0.2, math.pi / 2)))[0]
              for front in (1.0, 0.35, 0.25)]
    assert speeds[0] > speeds[1] > speeds[2] > 0.0


def test_turn_towards_wall_applicable_when_the_wall_ends():
    turn = TurnTowardsWall()
    wall_end = percepts(left=0.22, wall=WallPoint(0.22, math.radians(100.0)))
    assert turn.applicable(wall_end)
    assert not turn.applicable(straight_wall(0.2))            # wall still ahead-left
    assert not turn.applicable(percepts(front=0.25, left=0.2, wall=WallPoint(0.2, 1.6)))
    assert not turn.applicable(percepts())                    # no wall at all


def test_turn_towards_wall_circles_the_wall_end():
    linear, angular = TurnTowardsWall().act(
        percepts(left=0.2, wall=WallPoint(0.2, math.pi / 2.0)))
    # Abeam at the preferred distance: a circle of that radius round the end.
    assert linear == pytest.approx(PARAMS.max_speed)
    assert angular == pytest.approx(PARAMS.max_speed / 0.2)


def test_find_wall_curves_slightly_left_and_is_always_applicable():
    find = FindWall()
    assert find.applicable(percepts())
    assert find.act(percepts()) == pytest.approx((0.1, 0.1))
    assert find.act(percepts(front=0.19))[0] == pytest.approx(0.0)


def test_find_wall_only_turns_with_a_wall_end_in_its_way():
    # Lab world: a token approach given up beside a wall end ahead-right,
    # the front cone clear and no left wall in reach. The seed command drove
    # on into the wall end; now it turns left, away from it, on the spot.
    blocked = percepts(front=0.6, free_ahead=0.01)
    assert FindWall().act(blocked) == pytest.approx((0.0, 0.1))
    assert FindWall().act(percepts(front=0.6, free_ahead=0.11))[0] == pytest.approx(
        PARAMS.max_speed / 2.0)


def test_wall_follower_stops_short_of_a_wall_end_in_its_way():
    along = straight_wall(0.2)
    linear, angular = WallFollower().act(along)
    assert linear > 0.1
    along.free_ahead = 0.01
    assert WallFollower().act(along) == pytest.approx((0.0, angular))


def test_commands_stay_within_the_burger_limits():
    behaviours = [FollowWall(), TurnTowardsWall(), FindWall()]
    rng = np.random.RandomState(1)
    for _ in range(300):
        wall = WallPoint(rng.uniform(0.12, 0.3), rng.uniform(-0.3, math.pi))
        snapshot = percepts(*rng.uniform(0.12, 1.0, 3), wall=wall)
        for behaviour in behaviours:
            linear, angular = behaviour.act(snapshot)
            assert abs(linear) <= MAX_LINEAR and abs(angular) <= MAX_ANGULAR


def test_wall_follower_prefers_turning_round_a_wall_end_to_following():
    follower = WallFollower()
    wall_end = percepts(left=0.2, wall=WallPoint(0.2, math.radians(95.0)))
    assert follower.applicable(wall_end)
    assert follower.act(wall_end) == TurnTowardsWall().act(wall_end)
    assert not follower.applicable(percepts())


def test_wall_follower_reports_poses_to_its_monitor():
    monitor = RoundtripMonitor()
    WallFollower(monitor=monitor).act(percepts(left=0.2, wall=WallPoint(0.2, 1.57),
                                               pose=(1.0, 2.0, 0.5)))
    assert monitor.start == (1.0, 2.0, 0.5)


def test_larger_wall_distance_for_phase_two():
    wide = WallFollowingParams(wall_distance=0.3, detection_distance=0.4)
    assert FollowWall(wide).act(straight_wall(0.3))[1] == pytest.approx(0.0, abs=1e-9)
    assert FollowWall(wide).act(straight_wall(0.2))[1] < 0.0


def test_round_a_wall_end_the_circle_is_never_widened_beyond_the_distance_the_robot_has():
    phase2 = WallFollowingParams(wall_distance=0.30, detection_distance=0.40)
    end = WallPoint(0.22, math.pi / 2.0)    # a wall end abeam, nearer than phase 2's 0.30 m
    assert phase2.steering(end) < 0.0, "along a wall the robot moves out to its distance"
    assert phase2.steering(end, wrapping=True) == pytest.approx(0.0), "round an end it keeps 0.22 m"
    assert phase2.steering(WallPoint(0.12, math.pi / 2.0), wrapping=True) < 0.0, "but not below 0.20 m"
    assert phase2.steering(WallPoint(0.35, math.pi / 2.0), wrapping=True) > 0.0, "and it closes in from afar"
    # Phase 1's wall distance is the least wrapping distance: its wall following is as before.
    phase1 = WallFollowingParams()
    for distance in (0.1, 0.15, 0.2, 0.25, 0.3):
        for right in (math.inf, 0.2):
            wall = WallPoint(distance, math.pi / 2.0 + 0.3)
            assert phase1.steering(wall, right, wrapping=True) == phase1.steering(wall, right)
