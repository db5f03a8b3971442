"""A token is visited only when the robot stands on it."""
import math

import pytest

from token_detector.pose_history import PoseHistory
from token_inspector.visit import Evidence, LookAround, VisitCheck, base_on_token, pixy_point


def test_pixy_point_is_ahead_of_the_base():
    x, y = pixy_point((1.0, 2.0, math.pi / 2), forward=0.09)
    assert abs(x - 1.0) < 1e-12 and abs(y - 2.09) < 1e-12


def test_base_within_half_the_token_side():
    assert base_on_token((1.04, 2.0), (1.0, 2.0))
    assert not base_on_token((1.06, 2.0), (1.0, 2.0))


def test_base_on_token_counts_without_pixy():
    check = VisitCheck()
    assert check.reason((1.0, 1.03, 0.0), (1.0, 1.0), pixy_on_token=False) == "base"


def test_near_is_not_on():
    check = VisitCheck()
    # 8 cm short of the token, Pixy sees nothing: not visited.
    assert not check.visited((0.92, 1.0, 0.0), (1.0, 1.0), pixy_on_token=False)


def test_pixy_sighting_of_the_goal_counts():
    check = VisitCheck(pixy_forward=0.09)
    # Base 9 cm short, facing the token: the Pixy looks at its centre.
    assert check.reason((0.91, 1.0, 0.0), (1.0, 1.0), pixy_on_token=True) == "pixy"


def test_pixy_sighting_of_another_token_does_not_count():
    check = VisitCheck(pixy_forward=0.09)
    # Facing away from the goal, 30 cm from it: the Pixy sees some other token.
    assert not check.visited((1.3, 1.0, 0.0), (1.0, 1.0), pixy_on_token=True)


def test_unknown_pose_is_never_a_visit():
    assert not VisitCheck().visited(None, (0.0, 0.0), pixy_on_token=True)


def test_a_stale_pose_is_never_a_visit():
    check = VisitCheck(pixy_forward=0.09, max_pose_age=0.2, max_evidence_age=1.0)
    # Pixy sighting, the view point on the goal by a pose 0.5 s from it (in a turn on the spot its
    # yaw was a radian behind and the Pixy saw the token the robot was leaving): no visit.
    assert check.reason((0.91, 1.0, 0.0), (1.0, 1.0), pixy_on_token=True, pose_age=0.5) is None
    assert check.reason((0.91, 1.0, 0.0), (1.0, 1.0), pixy_on_token=True, pose_age=0.1) == "pixy"
    # The base on the token by a pose that came late: the robot stood there at its stamp.
    assert check.reason((1.0, 1.0, 0.0), (1.0, 1.0), pixy_on_token=False, pose_age=0.5) == "base"
    assert check.reason((1.0, 1.0, 0.0), (1.0, 1.0), pixy_on_token=False, pose_age=1.5) is None


def test_a_sighting_is_judged_with_the_pose_of_its_time():
    # 5token_full run 8: leaving token 4 in a turn on the spot the Pixy saw token 4 again; pose_tf,
    # 0.5 s late and its yaw a radian behind, put the view point on the next goal, token 1.
    check = VisitCheck(pixy_forward=0.09, max_pose_age=0.2)
    goal = (0.85, 0.085)
    history = PoseHistory()
    late_pose_tf = (0.768, -0.078, 0.963)     # the pose of t = 16.6 s
    history.add(16.6, late_pose_tf)
    history.add(17.15, (0.736, -0.069, -0.48))  # move_base feedback, the pose of the sighting
    assert math.hypot(*[a - b for a, b in zip(pixy_point(late_pose_tf), goal)]) < 0.10
    assert check.judge(goal, 17.2, [17.17], history, [(late_pose_tf, 17.17)]) is None
    # Facing the goal at the sighting: a visit, also once its pose came late; an old sighting is none.
    history.add(17.18, (0.80, 0.02, math.atan2(0.065, 0.05)))
    assert check.judge(goal, 17.25, [17.17, 17.18], history, []) == ("pixy", 17.18)
    assert check.judge(goal, 17.7, [17.17, 17.18], history, []) == ("pixy", 17.18)
    assert check.judge(goal, 18.5, [17.17, 17.18], history, []) is None


def test_a_sighting_waits_for_the_pose_of_its_time():
    # Odometry 0.5 s late (the robot's clock lags): the Pixy sees the token at 10.0 s, the pose of
    # 10.0 s arrives at 10.5 s; the sightings since are of poses not yet known.
    check = VisitCheck(pixy_forward=0.09, max_pose_age=0.2, max_evidence_age=1.0)
    goal, history = (1.0, 1.0), PoseHistory()
    history.add(9.5, (0.5, 1.0, 0.0))
    sightings = [10.0, 10.2, 10.4]
    assert check.judge(goal, 10.4, sightings, history, []) is None
    history.add(10.0, (0.91, 1.0, 0.0))
    # The newest sighting within max_pose_age of a pose now known.
    assert check.judge(goal, 10.5, sightings + [10.5], history, []) == ("pixy", 10.2)


def test_evidence_judges_with_each_sources_newest_pose_and_forgets_a_source():
    check = VisitCheck(pixy_forward=0.09, max_pose_age=0.2)
    evidence = Evidence(("pose_tf", "feedback"))
    goal = (1.0, 1.0)
    evidence.add_pose("pose_tf", 5.0, (0.5, 1.0, 0.0))
    evidence.add_pose("feedback", 5.1, (1.01, 1.0, 0.0))
    assert evidence.judge(check, goal, 5.15) == ("base", 5.1)
    evidence.forget("feedback")
    assert evidence.pose("feedback") is None
    assert evidence.judge(check, goal, 5.15) is None
    # The Pixy's sighting is judged with the pose of its time, whichever source gave it.
    evidence.add_sighting(5.1)
    assert evidence.judge(check, (1.1, 1.0), 5.15) == ("pixy", 5.1)


def test_a_base_visit_needs_the_scan_of_its_time_to_fit_the_map():
    agreements = {5.0: 0.6, 6.0: 0.95}      # a kidnap: the scans stopped fitting, then amcl found the robot

    def agreement_at(history, stamp):
        return agreements.get(stamp)

    check = VisitCheck(min_agreement=0.85)
    evidence = Evidence(("pose_tf",), agreement_at)
    evidence.add_pose("pose_tf", 5.0, (1.0, 1.0, 0.0))
    assert evidence.judge(check, (1.0, 1.0), 5.1) is None
    evidence.add_sighting(5.0)      # a Pixy sighting of the goal still counts: a token was there
    assert evidence.judge(check, (1.09, 1.0), 5.1) == ("pixy", 5.0)
    evidence.add_pose("pose_tf", 6.0, (1.0, 1.0, 0.0))
    assert evidence.judge(check, (1.0, 1.0), 6.1) == ("base", 6.0)
    evidence.add_pose("pose_tf", 7.0, (1.0, 1.0, 0.0))     # no scan of that time: unknown
    assert evidence.judge(check, (1.0, 1.0), 7.1) is None
    assert evidence.judge(VisitCheck(min_agreement=0.0), (1.0, 1.0), 7.1) == ("base", 7.0)


def turn(look, sightings=(), speed=1.0, dt=0.1, until=30.0):
    """Steps a begun LookAround at 10 Hz with the robot turning at speed (rad/s): (evidence, time) at its end.

    sightings: (from, to) times (s) the visit check sees the goal with the Pixy then.
    """
    now = 0.0
    while now < until:
        now += dt
        seen = any(start <= now <= end for start, end in sightings)
        done = look.step(("pixy", round(now, 3)) if seen else ("base", 0.0), (1.0, 1.0, speed * now), now)
        if done is not None:
            return done, now
    raise AssertionError("still turning after %.0f s" % until)


def test_a_base_visit_stands_after_one_whole_turn_without_a_sighting():
    look = LookAround(speed=1.0)
    assert look.begin(("base", 0.0), 0.3, (1.0, 1.0, 0.0), 0.0) and look.turning
    evidence, now = turn(look)
    assert evidence == ("base", 0.0) and 2 * math.pi <= now < 2 * math.pi + 0.2 and not look.turning


def test_a_sighting_in_the_turn_ends_it_with_the_pixy_evidence():
    look = LookAround()
    look.begin(("base", 0.0), 0.3, (1.0, 1.0, 0.0), 0.0)
    evidence, now = turn(look, sightings=[(2.0, 3.0)])
    assert evidence == ("pixy", 2.0) and not look.turning


def test_no_turn_near_a_wall_or_at_speed_zero():
    assert not LookAround(clearance=0.15).begin(("base", 0.0), 0.12, (1.0, 1.0, 0.0), 0.0)
    assert not LookAround(speed=0.0).begin(("base", 0.0), 0.3, (1.0, 1.0, 0.0), 0.0)


def test_a_robot_that_does_not_turn_stops_trying_after_two_turns_time():
    look = LookAround(speed=1.0)
    look.begin(("base", 0.0), 0.3, (1.0, 1.0, 0.0), 0.0)
    evidence, now = turn(look, speed=0.0)       # the wheels stall: the yaw stays
    assert evidence == ("base", 0.0) and now == pytest.approx(4 * math.pi, abs=0.1)
