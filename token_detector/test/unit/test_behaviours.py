"""Token behaviours and the arbiter on hand-made percepts."""

import math
import pickle

import numpy as np
import pytest

from grid_navigation.costmap import INSCRIBED
from grid_navigation.planar import compose, inverse
from map_files.map_io import OccupancyMap
from map_files.token_file import Token
from token_detector.arbiter import Arbiter, Behaviour
from token_detector.behaviours import (GOAL_ACTIVE, GOAL_FAILED, GOAL_REACHED, CaptureToken,
                                       MoveTowardsToken, RevisitSighting, SlamCostmap, StepOntoToken,
                                       TokenPass, mapping_behaviours, search_behaviours)
from token_detector.percepts import Detection, Percepts, WallPoint
from token_detector.roundtrip_monitor import RoundtripMonitor
from token_detector.sightings import Sightings
from token_detector.token_registry import TokenRegistry
from token_detector.unstick import Unstick
from token_detector.wall_following import FindWall, WallFollower, WallFollowingParams


def detection(x, y):
    return Detection(x, y, math.hypot(x, y), math.atan2(y, x))


def registered(x, y, name=0):
    return Token(name, x, y, 0.0, False)


def sees(behaviour, percepts):
    """The arbiter's view of one behaviour on one step: it observes, then its guard answers."""
    behaviour.observe(percepts)
    return behaviour.applicable(percepts)


class Fixed(Behaviour):
    """A stand-in behaviour with a fixed answer; it logs its lifecycle in ``calls``."""

    def __init__(self, applicable, command, calls=None):
        self._applicable, self.command = applicable, command
        self.calls = [] if calls is None else calls

    def observe(self, percepts):
        self.calls.append(("observe", self))

    def applicable(self, percepts):
        return self._applicable

    def start(self, percepts):
        self.calls.append(("start", self))

    def act(self, percepts):
        self.calls.append(("act", self))
        return self.command

    def stop(self):
        self.calls.append(("stop", self))


def test_arbiter_runs_the_first_applicable_behaviour():
    low, high, off = Fixed(True, (0.1, 0.0)), Fixed(True, (0.2, 0.0)), Fixed(False, (9.0, 9.0))
    arbiter = Arbiter([off, high, low])
    assert arbiter.step(Percepts()) == (0.2, 0.0)
    assert arbiter.active is high
    assert Arbiter([off]).step(Percepts()) == (0.0, 0.0)


def test_arbiter_lets_every_behaviour_observe_and_starts_and_stops_the_one_that_drives():
    calls = []
    high, low = Fixed(False, (0.2, 0.0), calls), Fixed(True, (0.1, 0.0), calls)
    arbiter = Arbiter([high, low])
    arbiter.step(Percepts())
    assert calls == [("observe", high), ("observe", low), ("start", low), ("act", low)]
    del calls[:]
    arbiter.step(Percepts())                    # the same behaviour again: no new start
    assert calls == [("observe", high), ("observe", low), ("act", low)]
    del calls[:]
    high._applicable = True
    arbiter.step(Percepts())
    assert calls == [("observe", high), ("observe", low), ("stop", low), ("start", high), ("act", high)]
    del calls[:]
    high._applicable = low._applicable = False
    assert arbiter.step(Percepts()) == (0.0, 0.0) and arbiter.active is None
    assert calls == [("observe", high), ("observe", low), ("stop", high)]
    del calls[:]
    arbiter.stop()
    assert calls == []                          # nothing drove: nothing to stop


def test_behaviour_lists_in_priority_order():
    params, registry = WallFollowingParams(), TokenRegistry()
    mapping = mapping_behaviours(params, RoundtripMonitor())
    assert [type(b) for b in mapping] == [Unstick, WallFollower, FindWall]
    search = search_behaviours(params, registry)
    assert [type(b) for b in search] == [Unstick, StepOntoToken, CaptureToken, MoveTowardsToken,
                                         WallFollower, FindWall]
    # StepOntoToken and CaptureToken share one crossing.
    assert search[1].token_pass is search[2].token_pass


def test_token_pass_estimates_the_middle_of_the_sightings():
    crossing = TokenPass(pass_distance=0.05)
    assert not crossing.passed((0.0, 0.0))
    for x in (1.0, 1.03, 1.06, 1.1):
        crossing.observe((x, 2.0), 0.3)
    assert crossing.estimate() == pytest.approx((1.05, 2.0))
    assert crossing.yaw == 0.3
    assert not crossing.passed((1.14, 2.0)) and crossing.passed((1.16, 2.0))


def test_step_onto_token_applicability():
    step = StepOntoToken(TokenPass())
    free = {"front": 1.0}
    assert step.applicable(Percepts(sectors=free, pose=(0.0, 0.0, 0.0), on_token=True))
    assert not step.applicable(Percepts(sectors=free, pose=(0.0, 0.0, 0.0)))
    assert not step.applicable(Percepts(sectors=free, on_token=True))              # no pose
    assert not step.applicable(Percepts(sectors={"front": 0.15}, pose=(0.0, 0.0, 0.0),
                                        on_token=True))                            # wall ahead
    assert not step.applicable(Percepts(sectors=free, pose=(0.0, 0.0, 0.0), on_token=True,
                                        free_ahead=0.02))        # a wall end in the way
    # Within 20 cm of a registered token (from the Pixy's view point, 9 cm ahead).
    assert not step.applicable(Percepts(sectors=free, pose=(0.0, 0.0, 0.0), on_token=True,
                                        tokens=[registered(0.25, 0.0)]))
    assert step.applicable(Percepts(sectors=free, pose=(0.0, 0.0, 0.0), on_token=True,
                                    tokens=[registered(0.35, 0.0)]))


def test_step_onto_token_drives_slowly_straight_and_records_sightings():
    crossing = TokenPass()
    step = StepOntoToken(crossing)
    free = {"front": 1.0}
    # Two Pixy sightings since the last step, where the robot was when it saw them.
    snapshot = Percepts(sectors=free, pose=(1.0, 1.02, math.pi / 2), on_token=True,
                        pixy_points=[(0.99, 1.09), (0.99, 1.1)])
    assert sees(step, snapshot)
    assert step.act(snapshot) == pytest.approx((0.22 / 7.0, 0.0))
    assert crossing.sightings == [(0.99, 1.09), (0.99, 1.1)]
    assert crossing.yaw == math.pi / 2
    # Still crossing after the debounced state dropped, until the view is past.
    assert step.applicable(Percepts(sectors=free, pose=(1.0, 1.03, math.pi / 2)))
    assert not step.applicable(Percepts(sectors=free, pose=(1.0, 1.1, math.pi / 2)))


def test_sightings_count_while_a_wall_ahead_stops_the_crossing():
    # The wall follower drives on: its Pixy sightings still belong to the crossing.
    crossing = TokenPass()
    step = StepOntoToken(crossing)
    blocked = Percepts(sectors={"front": 0.15}, pose=(1.0, 1.0, 0.0), on_token=True,
                       pixy_points=[(1.09, 1.0)])
    assert not sees(step, blocked)
    assert crossing.sightings == [(1.09, 1.0)]
    # A registered token's sightings are no crossing.
    sees(step, Percepts(pose=(2.0, 1.0, 0.0), pixy_points=[(2.09, 1.0)],
                   tokens=[registered(2.1, 1.0)]))
    assert crossing.sightings == [(1.09, 1.0)]


def test_capture_token_registers_once_when_the_crossing_is_over(tmp_path):
    registry = TokenRegistry(str(tmp_path / "tokens.json"))
    crossing = TokenPass()
    capture = CaptureToken(crossing, registry)
    for y in (0.0, 0.05, 0.12):
        crossing.observe((1.0, y), math.pi / 2)
    over = Percepts(pose=(1.0, 0.12, math.pi / 2))      # view point 9 cm past the last
    assert not capture.applicable(Percepts(pose=(1.0, 0.0, math.pi / 2)))
    assert not capture.applicable(Percepts(pose=(1.0, 0.12, math.pi / 2), on_token=True))
    assert capture.applicable(over)
    assert capture.act(over) == (0.0, 0.0)
    assert registry.tokens == [Token(0, 1.0, 0.06, math.pi / 2, False)]
    assert not capture.applicable(over)                 # once per crossing
    # The same token crossed again: no duplicate.
    crossing.observe((1.02, 0.1), 0.0)
    capture.act(Percepts(pose=(1.3, 0.1, 0.0)))
    assert len(registry) == 1 and capture.last_token is None


def test_move_towards_token_targets_the_nearest_unregistered_detection():
    move = MoveTowardsToken()
    pose = (1.0, 0.0, math.pi / 2)
    seen = Percepts(pose=pose, detections=[detection(0.4, 0.0), detection(0.6, 0.2)],
                    tokens=[registered(1.0, 0.4)])
    assert sees(move, seen)
    assert move.target == pytest.approx((0.8, 0.6))     # the nearest one is registered
    assert not sees(move, Percepts(detections=[detection(0.4, 0.0)]))   # no pose
    assert not sees(MoveTowardsToken(), Percepts(pose=pose))
    late = MoveTowardsToken()       # the frame was taken 0.2 m back along the robot's way
    assert sees(late, Percepts(pose=pose, camera_pose=(1.0, -0.2, math.pi / 2), detections=[detection(0.6, 0.2)]))
    assert late.target == pytest.approx((0.8, 0.4))


def test_move_towards_token_command_turns_to_the_token_and_slows_down_near_it():
    move = MoveTowardsToken()
    left = Percepts(pose=(0.0, 0.0, 0.0), detections=[detection(0.5, 0.2)])
    sees(move, left)
    linear, angular = move.act(left)
    assert angular == pytest.approx(1.2 * math.atan2(0.2, 0.5))
    assert linear == pytest.approx(0.1 * math.hypot(0.5, 0.2) + 0.05)
    near = Percepts(pose=(0.0, 0.0, 0.0), detections=[detection(0.25, 0.0)])
    sees(move, near)
    assert move.act(near)[0] < linear


def test_move_towards_token_keeps_clear_of_walls():
    move = MoveTowardsToken()
    ahead = Percepts(pose=(0.0, 0.0, 0.0), detections=[detection(0.5, 0.0)],
                     sectors={"front_left": 0.15})
    sees(move, ahead)
    assert move.act(ahead)[1] < 0.0                     # wall ahead-left: turn right
    ahead.sectors.update(front_left=math.inf, front_right=0.15)
    assert move.act(ahead)[1] > 0.0
    ahead.sectors.update(front_right=math.inf, front=0.19)
    assert move.act(ahead)[0] == pytest.approx(0.0)


def test_move_towards_token_only_turns_with_a_wall_end_in_its_way():
    # The lab world's trap: the token ahead-left past a wall end on the
    # right, front cone clear, front-right only a little inside the
    # clearance. The seed command drove on into the wall end.
    move = MoveTowardsToken()
    trap = Percepts(pose=(0.0, 0.0, 0.0), detections=[detection(0.35, 0.1)],
                    sectors={"front": 0.6, "front_left": 0.5, "front_right": 0.2})
    assert sees(move, trap)
    free_linear, free_angular = move.act(trap)
    assert free_linear > 0.05
    trap.free_ahead = 0.02
    assert move.act(trap) == pytest.approx((0.0, free_angular))
    trap.free_ahead = 0.11
    assert 0.0 < move.act(trap)[0] < free_linear


def approach(move, pose, token=(0.5, 0.0), **others):
    """One step of move alone on the view of a token at map `token` from `pose`: has it a target after?"""
    x, y, _ = compose(inverse(pose), (token[0], token[1], 0.0))
    percepts = Percepts(pose=pose, detections=[detection(x, y)], **others)
    if sees(move, percepts):
        move.act(percepts)
    return move.target is not None


def test_move_towards_token_gives_up_a_token_it_cannot_get_nearer_to():
    move = MoveTowardsToken(give_up_steps=40, min_progress=0.05)
    stuck = (0.0, 0.0, 0.0)
    assert all(approach(move, stuck) for _ in range(40))
    assert not approach(move, stuck)                        # 40 steps without progress
    assert move.target is None
    # Ignored while the wall follower drives on, even in plain view...
    assert not approach(move, (0.1, 0.0, 0.0))
    assert not approach(move, (0.1, 0.5, 0.0))
    # ... but another token is not.
    assert approach(move, (0.1, 0.5, 0.0), token=(1.0, 1.0))
    assert move.target == pytest.approx((1.0, 1.0))


def test_a_given_up_token_is_tried_again_once_the_robot_has_driven_on():
    move = MoveTowardsToken(give_up_steps=5, give_up_distance=1.0)
    for _ in range(6):
        approach(move, (0.0, 0.0, 0.0))
    assert move.given_up and not approach(move, (0.0, 0.0, 0.0))
    for y in (0.3, 0.6, 0.9):                               # 0.9 m driven
        assert not approach(move, (0.0, y, 0.0))
    assert approach(move, (0.0, 0.0, 0.0))                  # 1.8 m driven
    assert not move.given_up


def test_move_towards_token_keeps_a_token_it_gets_nearer_to():
    move = MoveTowardsToken(give_up_steps=5, min_progress=0.05)
    # Slow progress (2 cm a step) and turning on the spot for a few steps
    # count as progress as long as each 5 cm comes within 5 steps.
    poses = [(-1.0 + 0.02 * i, 0.0, 0.0) for i in range(30)]
    poses[10:10] = [(poses[10][0], 0.0, 0.1 * k) for k in range(2)]
    assert all(approach(move, pose, token=(0.5, 0.0)) for pose in poses)
    # The target jitters between detections: still the same token.
    assert approach(move, poses[-1], token=(0.52, 0.01)) and not move.given_up


def test_search_hands_a_given_up_token_to_the_wall_follower():
    arbiter = Arbiter(search_behaviours(WallFollowingParams(), TokenRegistry(),
                                        move_towards={"give_up_steps": 3}))
    wall = {"front": 1.0, "front_left": 0.23, "left": 0.2}
    stuck = Percepts(sectors=wall, left_wall=WallPoint(0.2, math.pi / 2), pose=(0, 0, 0),
                     detections=[detection(0.5, 0.1)], free_ahead=0.0)
    behaviours = []
    for _ in range(5):
        arbiter.step(stuck)
        behaviours.append(type(arbiter.active))
    # The fourth step without progress gives up (and stands); the wall follower drives the next.
    assert behaviours == [MoveTowardsToken] * 4 + [WallFollower]


def test_move_towards_token_remembers_a_token_below_the_image():
    move = MoveTowardsToken()
    sees(move, Percepts(pose=(0.0, 0.0, 0.0), detections=[detection(0.25, 0.0)]))
    # Out of the picture but still ahead of the Pixy: keep going.
    assert sees(move, Percepts(pose=(0.1, 0.0, 0.0)))
    # Passed under the Pixy, or registered meanwhile: let go.
    assert not sees(move, Percepts(pose=(0.3, 0.0, 0.0)))
    sees(move, Percepts(pose=(0.0, 0.0, 0.0), detections=[detection(0.25, 0.0)]))
    assert not sees(move, Percepts(pose=(0.1, 0.0, 0.0), tokens=[registered(0.25, 0.0)]))


def test_search_priorities_on_one_snapshot():
    registry = TokenRegistry()
    arbiter = Arbiter(search_behaviours(WallFollowingParams(), registry))
    wall = {"front": 1.0, "front_left": 0.23, "left": 0.2}
    snapshot = Percepts(sectors=wall, left_wall=WallPoint(0.2, math.pi / 2), pose=(0, 0, 0),
                        detections=[detection(0.5, 0.1)], on_token=True, pixy_points=[(0.09, 0.0)])
    arbiter.step(snapshot)
    assert type(arbiter.active) is StepOntoToken
    snapshot.on_token, snapshot.pixy_points = False, []
    snapshot.pose = (0.3, 0.0, 0.0)
    arbiter.step(snapshot)
    assert type(arbiter.active) is CaptureToken and len(registry) == 1
    snapshot.tokens = registry.tokens
    arbiter.step(snapshot)
    assert type(arbiter.active) is MoveTowardsToken
    snapshot.detections = []
    arbiter.step(snapshot)
    assert type(arbiter.active) is WallFollower
    snapshot.left_wall, snapshot.sectors = None, Percepts().sectors
    arbiter.step(snapshot)
    assert type(arbiter.active) is FindWall


def corridor_map(length=3.0, width=0.6, resolution=0.05, closed_at=None):
    """A straight corridor along +x from x = 0, walls one cell thick round it.

    closed_at: x of a wall across the corridor.
    """
    rows, cols = int(round(width / resolution)) + 2, int(round(length / resolution)) + 2
    data = np.full((rows, cols), 0, dtype=np.int8)
    data[0, :] = data[-1, :] = data[:, 0] = data[:, -1] = 100
    if closed_at is not None:
        data[:, int(round(closed_at / resolution)) + 1] = 100
    # Cell (1, 1) starts at (0, -width / 2).
    return OccupancyMap(data, resolution, (-resolution, -width / 2 - resolution, 0.0))


def seen(sightings, x, y, times=3):
    for _ in range(times):
        sightings.add(x, y)


class Goals(object):
    """A GoalClient that records the goals; state is what move_base would say of the last."""

    def __init__(self, available=True):
        self.is_available = available
        self.sent, self.cancels, self.goal_state = [], 0, GOAL_ACTIVE
        self.costmap_of = SlamCostmap().of

    def available(self):
        return self.is_available

    def send(self, goal, percepts):
        self.sent.append(goal)
        self.goal_state = GOAL_ACTIVE

    def drive(self, percepts):
        return None

    def state(self):
        return self.goal_state

    def cancel(self):
        self.cancels += 1


def test_revisit_sighting_needs_a_map_a_pending_sighting_and_move_base():
    sightings = Sightings()
    goals = Goals()
    revisit = RevisitSighting(sightings, goals)
    corridor = Percepts(pose=(0.3, 0.0, 0.0), map=corridor_map())
    assert not revisit.applicable(corridor)
    seen(sightings, 2.0, 0.0, times=1)
    assert not revisit.applicable(corridor)       # one frame is not enough
    seen(sightings, 2.5, 0.0)
    seen(sightings, 2.0, 0.0)
    assert not revisit.applicable(Percepts(pose=(0.3, 0.0, 0.0)))
    goals.is_available = False
    assert not revisit.applicable(corridor)
    goals.is_available = True
    assert revisit.applicable(corridor) and revisit.target is None      # chosen once it drives
    revisit.act(corridor)
    assert (revisit.target.x, revisit.target.y) == (2.0, 0.0)     # the nearest
    corridor.tokens = [registered(2.02, 0.01)]
    assert revisit.applicable(corridor)
    revisit.act(corridor)
    assert revisit.target.x == 2.5
    corridor.tokens.append(registered(2.5, 0.0, name=1))
    assert not revisit.applicable(corridor)


def test_revisit_sighting_sends_one_goal_facing_on_and_lets_move_base_drive():
    sightings = Sightings()
    seen(sightings, 2.0, 0.0)
    goals = Goals()
    revisit = RevisitSighting(sightings, goals)
    snapshot = Percepts(pose=(0.3, -0.1, 0.0), map=corridor_map())
    assert revisit.applicable(snapshot)
    for _ in range(3):
        assert revisit.act(snapshot) is None
    (x, y, yaw), = goals.sent
    assert (x, y) == (2.0, 0.0) and yaw == pytest.approx(math.atan2(0.1, 1.7))
    goals.goal_state = GOAL_REACHED     # there, and no token registered: an attempt
    assert revisit.act(snapshot) == (0.0, 0.0)
    assert sightings.sightings[0].attempts == 1 and revisit.target is None


def test_a_failed_goal_counts_as_an_attempt():
    sightings = Sightings(max_attempts=1)
    seen(sightings, 2.0, 0.0)
    goals = Goals()
    revisit = RevisitSighting(sightings, goals)
    snapshot = Percepts(pose=(0.3, 0.0, 0.0), map=corridor_map(closed_at=1.0))
    assert revisit.applicable(snapshot)
    revisit.act(snapshot)
    goals.goal_state = GOAL_FAILED
    assert revisit.act(snapshot) == (0.0, 0.0)
    assert sightings.sightings[0].attempts == 1 and revisit.target is None
    assert not revisit.applicable(snapshot)


def test_a_sighting_the_map_has_walled_over_is_an_attempt_without_a_goal():
    # random:2:angled (real stack, 9786a3e): the SLAM map later put a wall where the camera
    # had seen a token, and computing the way to it stopped the node.
    sightings = Sightings()
    seen(sightings, 1.5, 0.9)       # 0.6 m beyond the corridor's wall: no place to stand within 0.3 m
    goals = Goals()
    revisit = RevisitSighting(sightings, goals, snap_radius=0.3)
    snapshot = Percepts(pose=(0.3, 0.0, 0.0), map=corridor_map())
    assert revisit.applicable(snapshot)
    assert revisit.act(snapshot) == (0.0, 0.0)
    assert goals.sent == [] and sightings.sightings[0].attempts == 1 and revisit.target is None


def test_a_goal_the_robot_gets_nowhere_on_is_cancelled_as_an_attempt():
    sightings = Sightings()
    seen(sightings, 2.0, 0.0)
    goals = Goals()
    revisit = RevisitSighting(sightings, goals, progress_time=30.0, progress_distance=0.5)
    snapshot = Percepts(pose=(0.3, 0.0, 0.0), map=corridor_map(), time=100.0)
    assert revisit.applicable(snapshot)
    for step in range(300):     # DWA shuttling 0.9 m back and forth
        snapshot.pose, snapshot.time = (0.3 + 0.9 * (step % 2), 0.0, 0.0), 100.0 + 0.1 * step
        assert revisit.act(snapshot) is None
    snapshot.time = 130.2      # 30 s after it came 0.9 m nearer
    assert revisit.act(snapshot) == (0.0, 0.0)
    assert goals.cancels == 1 and sightings.sightings[0].attempts == 1 and revisit.target is None


def test_a_behaviour_taking_over_cancels_the_goal_and_the_next_turn_sends_it_afresh():
    sightings = Sightings()
    seen(sightings, 2.0, 0.0)
    goals = Goals()
    camera = Fixed(False, (0.1, 0.0))
    arbiter = Arbiter([camera, RevisitSighting(sightings, goals)])
    snapshot = Percepts(pose=(0.3, 0.0, 0.0), map=corridor_map())
    assert arbiter.step(snapshot) is None and len(goals.sent) == 1
    camera._applicable = True
    assert arbiter.step(snapshot) == (0.1, 0.0) and goals.cancels == 1
    arbiter.step(snapshot)
    assert goals.cancels == 1       # cancelled once
    camera._applicable = False
    assert arbiter.step(snapshot) is None and len(goals.sent) == 2
    arbiter.stop()
    assert goals.cancels == 2


def test_revisit_sighting_picks_the_nearest_along_the_corridors():
    # Two corridors, below and above a wall along y = 0 that ends at x = 2.45.
    u_map = corridor_map(width=1.4)
    u_map.data[13:16, :50] = 100
    sightings = Sightings()
    seen(sightings, 0.3, 0.55)      # 0.8 m away through the wall, 5 m round it
    seen(sightings, 2.0, -0.25)     # 1.7 m along the corridor
    revisit = RevisitSighting(sightings, Goals())
    start = Percepts(pose=(0.3, -0.25, 0.0), map=u_map)
    assert revisit.applicable(start)
    revisit.act(start)
    assert (revisit.target.x, revisit.target.y) == (2.0, -0.25)


def test_a_sighting_at_a_wall_is_approached_from_where_the_robot_fits():
    sightings = Sightings()
    seen(sightings, 1.0, 0.28)      # 2 cm from the corridor's wall
    goals = Goals()
    revisit = RevisitSighting(sightings, goals, snap_radius=0.3)
    snapshot = Percepts(pose=(0.3, 0.0, 0.0), map=corridor_map())
    revisit.act(snapshot)
    (x, y, _), = goals.sent
    assert goals.costmap_of(snapshot.map).cost_at(x, y) < INSCRIBED and abs(x - 1.0) < 0.06 and y < 0.2


def test_no_guard_changes_anything():
    # Every behaviour of the search on one busy snapshot: a token under the Pixy, one in
    # the camera, a pending sighting on the map and a wall on the left.
    sightings = Sightings()
    seen(sightings, 2.0, 0.0)
    behaviours = search_behaviours(WallFollowingParams(), TokenRegistry(), sightings=sightings, goals=Goals())
    snapshot = Percepts(sectors={"front": 1.0, "front_left": 0.23, "left": 0.2},
                        left_wall=WallPoint(0.2, math.pi / 2), pose=(0.3, 0.0, 0.0), map=corridor_map(),
                        detections=[detection(0.5, 0.1)], on_token=True, pixy_points=[(0.39, 0.0)])
    for behaviour in behaviours:
        behaviour.observe(snapshot)
    state = pickle.dumps(behaviours)
    assert sum(behaviour.applicable(snapshot) for behaviour in behaviours) >= 4
    assert pickle.dumps(behaviours) == state


def test_search_revisits_sightings_between_the_camera_and_the_wall_follower():
    search = search_behaviours(WallFollowingParams(), TokenRegistry(), sightings=Sightings(), goals=Goals())
    assert [type(b) for b in search] == [Unstick, StepOntoToken, CaptureToken, MoveTowardsToken,
                                         RevisitSighting, WallFollower, FindWall]
