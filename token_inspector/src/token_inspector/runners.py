"""The runners that take the robot to a goal token: move_base first, a wall follower as backup.

``MoveBaseRunner`` holds the decisions around move_base's action (the node
does the actionlib calls): send the goal; count it reached once the
feedback pose is within ``reach_distance`` of the token (move_base's own
goal tolerance is about its pose, not about standing on the paper) or
move_base reports success; on any other result, or when the robot has not
come ``progress_distance`` from where it was for ``progress_time`` s while
move_base drives (DWA can shuttle back and forth at a corner for minutes
before move_base's own recoveries give up), or when no feedback came for
``progress_time`` s after sending (a move_base that died or restarted has
lost the goal, and one sent while it was down is never acknowledged),
count a failure and let the
wall follower drive for ``recovery_time`` s, so that the next try starts
from somewhere else; after ``max_failures`` consecutive failures give up
on move_base for this goal, and the node runs the ``WallFollowerRunner``
until the token is visited.

``WallFollowerRunner`` is an ordered list of behaviours, highest priority
first, with token_detector.arbiter's lifecycle:

1. Unstick (token_detector.unstick): told to move and not moving, back off;
2. TurnTowardsGoal: once per start, turn on the spot to face the goal,
   the way round whose sweep the scan shows clear (none if neither is);
3. TurnTowardsWall, 4. FollowWall: phase 1's left-wall following
   (token_detector.wall_following) with a larger wall distance, so that
   move_base does not start its next try inside the walls' inflated cost;
   both stand back while the goal is straight ahead, near and clear;
5. TowardsGoal: otherwise steer straight for the goal.

A recovery often starts where move_base gave up, next to a wall, and the
wall laws look only at the left side and the front cone; in contact the
wall is nearer than the LDS-01's 12 cm minimum range and its nearest part
drops out of the scan. So every command passes the ``MotionGuard``: the
forward speed capped by phase 1's free_speed (the straight run the
footprint has left, percepts.free_ahead), and the footprint's motion over
the next ``CHECK_TIME`` clear of the scan points (grid_navigation's check,
which lets a robot already too close move only away); else the robot only
turns, or else drives slowly straight ahead or back, whichever gets the
footprint farther from the scan points, until it has room to turn; or
stands. Phase 2's wall localizer (localizer.WallLocalizer) drives through
the same guard.

Percepts are token_detector.percepts.Percepts with ``pose`` in the map frame.
"""

import math

import numpy as np

from grid_navigation.dynamic_window import DynamicWindowController
from grid_navigation.planar import normalize_angle
from grid_navigation.recovery import CHECK_TIME

from token_detector.arbiter import Arbiter, Behaviour
from token_detector.unstick import RECOVERY_MARGIN, Unstick
from token_detector.wall_following import (FollowWall, TurnTowardsWall, WallFollowingParams,
                                           limit_command)

# MoveBaseRunner.step() answers, what the node has to do next.
SEND_GOAL = "send_goal"   # send the goal to move_base (again)
WAIT = "wait"             # move_base is on it
RECOVER = "recover"       # drive the wall follower (move_base's goal is over)
REACHED = "reached"       # the robot is at the token: stop move_base
GAVE_UP = "gave_up"       # too many failures in a row: switch to the WallFollowerRunner


def distance(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


class MoveBaseRunner(object):
    """Decisions around one goal at a time for move_base.

    reach_distance: feedback pose this near the goal (m) counts as reached.
    max_failures: consecutive failed tries before giving up (seed: 10).
    recovery_time: s the wall follower drives after a failure (seed: 12).
    progress_time, progress_distance: a try fails when the feedback pose has
    not come progress_distance (m) from where it was progress_time (s) ago,
    or no feedback came in the progress_time after sending (progress_time 0:
    only move_base's result counts).
    """

    def __init__(self, reach_distance=0.04, max_failures=10, recovery_time=12.0,
                 progress_time=30.0, progress_distance=0.5):
        if max_failures < 1:
            raise ValueError("max_failures must be at least 1")
        self.reach_distance = float(reach_distance)
        self.max_failures = int(max_failures)
        self.recovery_time = float(recovery_time)
        self.progress_time = float(progress_time)
        self.progress_distance = float(progress_distance)
        self.goal = None
        self.failures = 0   # consecutive, over goals: a success resets them
        self.stalled = False   # the last failure was no progress, not move_base's result
        self._state = None
        self._recover_until = None
        self._anchor = None    # (x, y, time) the robot has to get progress_distance from
        self._sent_at = None

    def start(self, goal_xy):
        """A new goal (map x, y): the next step sends it."""
        self.goal = (float(goal_xy[0]), float(goal_xy[1]))
        self._state = SEND_GOAL

    def sent(self, now):
        """The node has sent the goal at time now (s)."""
        if self._state == SEND_GOAL:
            self._state = WAIT
            self._anchor = None
            self._sent_at = float(now)

    def on_feedback(self, base_xy, now):
        """move_base's feedback pose (map x, y) at time now (s) while the goal is active."""
        if self._state != WAIT:
            return
        if distance(base_xy, self.goal) <= self.reach_distance:
            self._reached()
        elif self._anchor is None or distance(base_xy, self._anchor) >= self.progress_distance:
            self._anchor = (base_xy[0], base_xy[1], float(now))

    def visited(self):
        """The robot stands on the goal (by any evidence): a try still on is a success."""
        if self._state == WAIT:
            self._reached()

    def on_result(self, succeeded, now):
        """move_base finished the goal: succeeded, or failed in any other way, at time now (s)."""
        if self._state != WAIT:
            return   # a result after REACHED, or of a goal already given up
        if succeeded:
            self._reached()
        else:
            self.fail(now)

    def fail(self, now, stalled=False):
        """Count a failed try at time now (s): recover, or give up after too many."""
        self.failures += 1
        self.stalled = stalled
        if self.failures >= self.max_failures:
            self._state = GAVE_UP
        else:
            self._state = RECOVER
            self._recover_until = float(now) + self.recovery_time

    def _reached(self):
        self.failures = 0
        self._state = REACHED

    def step(self, now):
        """What to do at time now (s): one of SEND_GOAL, WAIT, RECOVER, REACHED, GAVE_UP."""
        if self._state == RECOVER and now >= self._recover_until:
            self._state = SEND_GOAL
        elif self._state == WAIT and self.progress_time > 0.0:
            since = self._sent_at if self._anchor is None else self._anchor[2]
            if now - since >= self.progress_time:
                self.fail(now, stalled=True)
        return self._state


ESCAPE_SPEED = 0.05   # m/s, straight ahead or back to get room when no wanted motion is safe


class Target(object):
    """The goal the WallFollowerRunner's behaviours share, and where it lies from the robot."""

    def __init__(self):
        self.xy = None
        self.aligned = False   # TurnTowardsGoal has done its turn since the last start
        self.obstacles = np.zeros((0, 2))   # the latest scan's points in base_footprint

    def distance(self, pose):
        return distance(pose, self.xy)

    def bearing(self, pose):
        """Angle (rad, left positive) from the robot's heading to the goal."""
        return normalize_angle(math.atan2(self.xy[1] - pose[1], self.xy[0] - pose[0]) - pose[2])


class TurnTowardsGoal(Behaviour):
    """Right after a start, turn on the spot until facing the goal.

    The footprint circle sits 3.2 cm behind the wheel axle, so a turn on the
    spot swings it round: with a wall close behind or beside, one way round
    (or both) presses it into the wall, the robot stalls and would push for
    the whole recovery. The turn goes the short way if grid_navigation's
    turn check finds its sweep clear of the scan points, else the long way;
    with no clear way it is done, and the wall behaviours drive on from
    where the robot stands.

    turn_check: an object with ``turn_is_safe(angle, obstacles)``
        (grid_navigation's DynamicWindowController, the Burger's footprint).
    """

    def __init__(self, target, tolerance=0.15, k_turn=2.0, turn_check=None):
        self.target = target
        self.tolerance = float(tolerance)
        self.k_turn = float(k_turn)
        self.turn_check = turn_check or DynamicWindowController()

    def applicable(self, percepts):
        return not self.target.aligned and percepts.pose is not None

    def act(self, percepts):
        bearing = self.target.bearing(percepts.pose)
        if abs(bearing) <= self.tolerance:
            self.target.aligned = True
            return 0.0, 0.0
        for angle in (bearing, bearing - math.copysign(2.0 * math.pi, bearing)):
            if self.turn_check.turn_is_safe(angle, self.target.obstacles):
                return limit_command(0.0, self.k_turn * angle)
        self.target.aligned = True
        return 0.0, 0.0


class UnlessGoalAhead(Behaviour):
    """A wall behaviour that stands back while the goal is near, straight ahead and clear.

    Without this the left-wall follower would drive past a token in the
    middle of a corridor forever; with it TowardsGoal takes the last metres.
    """

    def __init__(self, behaviour, target, near=0.5, cone=math.radians(15.0), clearance=0.15):
        self.behaviour = behaviour
        self.target = target
        self.near = float(near)
        self.cone = float(cone)
        self.clearance = float(clearance)

    def goal_ahead(self, percepts):
        if percepts.pose is None:
            return False
        gap = self.target.distance(percepts.pose)
        # The front sector's nearest return beyond the goal (plus the body's
        # reach) means nothing stands between the robot and the token.
        return (gap < self.near and abs(self.target.bearing(percepts.pose)) < self.cone
                and percepts.sectors["front"] > gap + self.clearance)

    def observe(self, percepts):
        self.behaviour.observe(percepts)

    def applicable(self, percepts):
        return not self.goal_ahead(percepts) and self.behaviour.applicable(percepts)

    def start(self, percepts):
        self.behaviour.start(percepts)

    def act(self, percepts):
        return self.behaviour.act(percepts)

    def stop(self):
        self.behaviour.stop()


class TowardsGoal(Behaviour):
    """Steer for the goal, slowing down for what is ahead (like FindWall, with a direction)."""

    def __init__(self, target, params, k_bearing=1.5):
        self.target = target
        self.params = params
        self.k_bearing = float(k_bearing)

    def applicable(self, percepts):
        return percepts.pose is not None

    def act(self, percepts):
        bearing = self.target.bearing(percepts.pose)
        # Turn first when the goal is well off the nose; slow near it so the base stops on it.
        linear = self.params.forward_speed(percepts.sectors["front"]) * max(0.0, math.cos(bearing))
        linear = min(linear, self.target.distance(percepts.pose))
        return limit_command(linear, self.k_bearing * bearing)


def phase2_wall_params(wall_distance=0.30, detection_distance=0.40, **others):
    """Phase 1's wall-following parameters with phase 2's larger wall distance."""
    return WallFollowingParams(wall_distance=wall_distance, detection_distance=detection_distance,
                               **others)


class WallFollowerRunner(object):
    """Unstick, TurnTowardsGoal, TurnTowardsWall, FollowWall, TowardsGoal, in that priority.

    wall_params: WallFollowingParams for the wall behaviours (phase2_wall_params).
    unstick: keyword arguments of token_detector.unstick.Unstick.
    """

    def __init__(self, wall_params=None, align_tolerance=0.15, near=0.5, unstick=None):
        self.target = Target()
        params = wall_params or phase2_wall_params()
        self.params = params
        self.guard = MotionGuard(params)
        self.motion_check = self.guard.motion_check
        self.command = None     # the last step's, for the percepts of the next
        self.unstick = Unstick(**(unstick or {}))
        self.arbiter = Arbiter([
            self.unstick,
            TurnTowardsGoal(self.target, align_tolerance, turn_check=self.motion_check),
            UnlessGoalAhead(TurnTowardsWall(params), self.target, near),
            UnlessGoalAhead(FollowWall(params), self.target, near),
            TowardsGoal(self.target, params),
        ])

    def start(self, goal_xy):
        """A new goal, or a new takeover for the same goal: face it first."""
        self.target.xy = (float(goal_xy[0]), float(goal_xy[1]))
        self.target.aligned = False
        self.guard.reset()

    @property
    def active(self):
        """The behaviour that gave the last command (None before any)."""
        return self.arbiter.active

    def step(self, percepts):
        """(linear, angular) for one control step, checked by the MotionGuard."""
        percepts.command = self.command
        self.target.obstacles = percepts.obstacles
        self.command = self.guard.check(self.arbiter.step(percepts), percepts)
        return self.command


class MotionGuard(object):
    """The checks every command of phase 2's wall followers passes (see the module's docstring).

    params: the WallFollowingParams whose free_speed caps the forward speed.
    The margin is RECOVERY_MARGIN: the wall followers drive beside walls (1-3
    cm after a move_base abort, a kidnapped start in a wall end's pocket),
    where move_base's 3 cm would forbid every turn, and a turn on the spot
    moves the footprint by centimetres only. Measured from a start in a
    pocket of the lab map 7token_round: the wall localizer without the guard
    turned its footprint into the wall again after every back-off and got
    away in 1 of 8 seeds' 60 s; with it, in all 8, without a bump.
    """

    def __init__(self, params):
        self.params = params
        self.motion_check = DynamicWindowController(safety_margin=RECOVERY_MARGIN)
        self.escape = 0.0   # the straight way out being driven (+1 ahead, -1 back, 0 none)

    def reset(self):
        self.escape = 0.0

    def check(self, command, percepts):
        """The command (linear, angular) as it may be driven, given percepts' obstacles and free_ahead."""
        obstacles = percepts.obstacles
        linear, angular = command
        linear = min(linear, self.params.free_speed(percepts.free_ahead))
        safe = self.motion_check.motion_is_safe
        if safe(linear, angular, CHECK_TIME, obstacles):
            self.escape = 0.0
            return linear, angular
        if angular and safe(0.0, angular, CHECK_TIME, obstacles):
            self.escape = 0.0
            return 0.0, angular
        # Once chosen, the way out is kept: with the LDS-01's +-1.5 cm noise the two ways
        # often look alike, and choosing anew each step would only rock the robot.
        if not self.escape:
            self.escape = self.motion_check.roomier_straight_way(ESCAPE_SPEED * CHECK_TIME, obstacles)
        if safe(self.escape * ESCAPE_SPEED, 0.0, CHECK_TIME, obstacles):
            return self.escape * ESCAPE_SPEED, 0.0
        self.escape = 0.0
        return 0.0, 0.0
