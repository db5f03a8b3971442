"""StuckWatch and Unstick: a robot told to move that does not, and the way out."""

import math

import numpy as np
import pytest

from token_detector.arbiter import Arbiter, Behaviour
from token_detector.percepts import Percepts
from token_detector.unstick import StuckWatch, Unstick

STEP = 0.1   # s, the nodes' control period


def feed(watch, seconds, command, poses):
    """Steps of STEP s with the same command; poses(t) gives the pose at each; the last answer."""
    stuck = False
    for k in range(int(round(seconds / STEP)) + 1):
        stuck = watch.update(k * STEP, poses(k * STEP), command)
    return stuck


def test_told_to_drive_and_standing_is_stuck_after_the_window():
    watch = StuckWatch(window=3.0)
    assert not feed(watch, 2.0, (0.1, 0.0), lambda t: (1.0, 2.0, 0.5))
    watch.reset()
    assert feed(watch, 3.0, (0.1, 0.0), lambda t: (1.0, 2.0, 0.5))
    assert watch.pressed() == (1.0, 0.0)


def test_a_robot_that_moves_as_told_is_not_stuck():
    watch = StuckWatch(window=3.0)
    assert not feed(watch, 5.0, (0.1, 0.0), lambda t: (0.1 * t, 0.0, 0.0))
    # Slower than told (a slope, a slipping wheel) but moving: not stuck.
    assert not feed(StuckWatch(), 5.0, (0.1, 0.0), lambda t: (0.03 * t, 0.0, 0.0))
    # A turn on the spot that turns.
    assert not feed(StuckWatch(), 5.0, (0.0, 1.0), lambda t: (0.0, 0.0, math.atan2(math.sin(t), math.cos(t))))


def test_a_turn_that_does_not_turn_is_stuck_and_so_is_backing_into_a_wall():
    watch = StuckWatch()
    assert feed(watch, 3.0, (0.0, -1.5), lambda t: (0.0, 0.0, 1.0))
    assert watch.pressed() == (0.0, -1.0)
    watch = StuckWatch()
    assert feed(watch, 3.0, (-0.05, 0.0), lambda t: (0.0, 0.0, 1.0))
    assert watch.pressed() == (-1.0, 0.0)


def test_standing_still_when_told_next_to_nothing_is_not_stuck():
    # 1 cm/s for 3 s is 3 cm: below min_distance, it could be amcl's jitter.
    assert not feed(StuckWatch(min_distance=0.05), 5.0, (0.01, 0.05), lambda t: (0.0, 0.0, 0.0))


def test_a_break_or_no_command_starts_the_watch_afresh():
    watch = StuckWatch(window=3.0, max_gap=0.5)
    feed(watch, 2.5, (0.1, 0.0), lambda t: (0.0, 0.0, 0.0))
    assert not watch.update(3.5, (0.0, 0.0, 0.0), (0.1, 0.0))        # 1 s without a step
    assert not watch.update(3.6, (0.0, 0.0, 0.0), None)               # move_base drove
    assert len(watch.samples) == 0
    assert not watch.update(3.7, None, (0.1, 0.0))                    # no pose


class Press(Behaviour):
    """Drives straight ahead whatever happens (a wall follower that cannot see the wall it touches)."""

    def applicable(self, percepts):
        return True

    def act(self, percepts):
        return 0.1, 0.0


def obstacles(*points):
    return np.array(points, dtype=float).reshape(-1, 2)


def test_unstick_takes_over_from_a_pressing_behaviour_backs_off_and_hands_back():
    arbiter = Arbiter([Unstick(window=3.0, back_distance=0.08, back_speed=0.05), Press()])
    pose, command, time = (1.0, 1.0, 0.0), None, 0.0
    taken_over = None
    for _ in range(60):
        percepts = Percepts(pose=pose, time=time, command=command, obstacles=obstacles((0.3, 0.4)))
        command = arbiter.step(percepts)
        if isinstance(arbiter.active, Unstick) and taken_over is None:
            taken_over = time
        if command[0] < 0.0:        # the wall stops it going ahead, not going back
            pose = (pose[0] + command[0] * STEP, pose[1], 0.0)
        time += STEP
    assert 3.0 <= taken_over <= 3.15     # the first step whose window is full
    # Backed off 8 cm (and no more), then Press drove (into the wall) again: 3 s later it would back off again.
    assert pose[0] == pytest.approx(0.92, abs=0.006)
    assert isinstance(arbiter.active, Press)


def test_a_stalled_turn_backs_off_the_roomier_way():
    unstick = Unstick()
    for k in range(31):
        unstick.observe(Percepts(pose=(0.0, 0.0, 0.0), time=k * STEP, command=(0.0, 1.5),
                                 obstacles=obstacles((0.15, 0.05), (0.15, -0.05))))   # a wall just ahead
    assert unstick.applicable(Percepts(pose=(0.0, 0.0, 0.0)))
    assert unstick.escape[0][0][0] < 0.0 and unstick.escape[0][0][1] == 0.0
    wall_behind = Unstick()
    for k in range(31):
        wall_behind.observe(Percepts(pose=(0.0, 0.0, 0.0), time=k * STEP, command=(0.0, 1.5),
                                     obstacles=obstacles((-0.2, 0.05), (-0.2, -0.05))))
    assert wall_behind.escape[0][0][0] > 0.0


def test_with_both_straight_ways_blocked_it_turns_against_the_turn_it_was_told():
    wedge = obstacles((0.08, 0.0), (-0.16, 0.0))     # close ahead and behind
    unstick = Unstick(turn_speed=0.5)
    for k in range(31):
        unstick.observe(Percepts(pose=(0.0, 0.0, 0.0), time=k * STEP, command=(0.0, 1.5), obstacles=wedge))
    assert unstick.escape[0][0] == (0.0, -0.5)


def test_wedged_it_takes_the_way_that_keeps_most_room_and_stops_before_touching():
    unstick = Unstick()
    unstick.motion_check.motion_is_safe = lambda v, w, duration, points: False
    room = obstacles((0.3, 0.0))        # far ahead, nothing behind: backing keeps most room
    for k in range(31):
        unstick.observe(Percepts(pose=(0.0, 0.0, 0.0), time=k * STEP, command=(0.0, 1.5), obstacles=room))
    assert unstick.escape[0][0] == (-0.05, 0.0)
    assert unstick.act(Percepts(pose=(0.0, 0.0, 0.0), time=3.2, obstacles=room)) == (-0.05, 0.0)
    # A point right where the footprint is going ends it.
    assert unstick.act(Percepts(pose=(-0.01, 0.0, 0.0), time=3.3, obstacles=obstacles((-0.15, 0.0)))) == (0.0, 0.0)
    assert unstick.escape is None


def test_pressing_into_something_unseen_at_one_place_a_third_time_it_backs_off_and_turns_round():
    # Nothing in the scan (a team mate below the LiDAR's plane): each back-off leads back into the press.
    arbiter = Arbiter([Unstick(window=3.0, back_distance=0.08, turn_speed=0.5, turn_round_after=2), Press()])
    unstick = arbiter.behaviours[0]
    pose, command, time, stages = (1.0, 1.0, 0.0), None, 0.0, None
    while time < 60.0 and not (stages is not None and unstick.escape is None):
        percepts = Percepts(pose=pose, time=time, command=command, obstacles=obstacles())
        command = arbiter.step(percepts)
        x, y, yaw = pose
        if command[0] < 0.0:         # only backing off and turning move it
            x += command[0] * STEP * math.cos(yaw)
        yaw += command[1] * STEP
        pose = (x, y, math.atan2(math.sin(yaw), math.cos(yaw)))
        if stages is None and unstick.escape is not None and len(unstick.escape) == 2:
            stages = (unstick.backoffs, [stage[:3] for stage in unstick.escape])
        time += STEP
    # Back, then ahead (into the press again), then the third way out: back three times as far (cut
    # to max_time, 4 s at 5 cm/s), and round.
    assert stages == (3, [((-0.05, 0.0), 0.24, 1.5), ((0.0, -0.5), math.inf, math.pi)])
    assert x == pytest.approx(1.0 - 0.08 - 0.20, abs=0.01)
    assert abs(pose[2]) == pytest.approx(math.pi, abs=0.1)


def test_pressing_into_a_wall_it_sees_it_does_not_turn_round():
    arbiter = Arbiter([Unstick(window=3.0, turn_round_after=2), Press()])
    unstick = arbiter.behaviours[0]
    wall = obstacles(*[(0.09, y) for y in np.linspace(-0.3, 0.3, 13)])     # the wall it touches, in view
    pose, command, time, most_stages = (0.0, 0.0, 0.0), None, 0.0, 0
    while time < 40.0:
        command = arbiter.step(Percepts(pose=pose, time=time, command=command, obstacles=wall))
        most_stages = max(most_stages, len(unstick.escape or []))
        time += STEP
    assert unstick.backoffs >= 3 and most_stages == 1


def test_without_turn_round_after_it_never_turns_round():
    arbiter = Arbiter([Unstick(window=3.0), Press()])
    unstick, most_stages, time, command = arbiter.behaviours[0], 0, 0.0, None
    while time < 40.0:
        command = arbiter.step(Percepts(pose=(0.0, 0.0, 0.0), time=time, command=command, obstacles=obstacles()))
        most_stages = max(most_stages, len(unstick.escape or []))
        time += STEP
    assert unstick.backoffs >= 3 and most_stages == 1
