"""Stuck: the robot is told to move and does not. Back off the way it came, then hand back.

In contact a wall is nearer than the LDS-01's 12 cm minimum range and drops
out of the scan, so every rule that keeps the robot off walls by looking at
the scan (the sectors, free_ahead, the runners' motion check) sees the way
clear and presses on. Measured on a lab map: phase 2's localization drove
into a wall end at 20 s and pressed there until the 900 s limit; in the
closed loop, 5 of 30 starts within 6 cm of the lab world's walls pressed
for their whole 120 s. Only the pose tells: it stands still.

``StuckWatch`` compares what the robot was told over the last ``window``
seconds (the commands, percepts.command) with how its pose moved: stuck when
the commands would have driven it ``min_distance`` or turned it ``min_turn``
and it made less than ``max_share`` of both. The pose is amcl's or the
SLAM's; their corrections move it by a few cm at most, well below what a
driving robot makes in a few seconds.

``Unstick`` is the behaviour that takes over, first in every list: it drives
``back_distance`` straight against the stuck commands' direction, where the
robot has just come from (its own free space, though the scan cannot see the
wall it touches); if they only turned (the footprint swung into a wall), the
straight way that leaves more room to the scan's points (the touching wall's
farther parts are in the scan); then the other behaviours drive again, now
with the wall in view. Stuck again at the same place, it tries the next way
out, farther. A robot wedged where no way out is free (closed loop: starts
in pockets of a lab map barely larger than the footprint) still bumps again
after each back-off, but never presses for longer than the window.
"""

import math
from collections import deque

from grid_navigation.dynamic_window import DynamicWindowController
from grid_navigation.planar import normalize_angle
from grid_navigation.recovery import CHECK_TIME

from token_detector.arbiter import Behaviour

# m kept from scan points while backing off, and by the phase 2 runner's turns and escapes.
RECOVERY_MARGIN = 0.015
TURN_ROUND_SLACK = 1.5      # the time a turn may take, over its angle at turn_speed
TURN_ROUND_TOLERANCE = 0.05    # rad short of pi a turn round ends: a heading change never exceeds pi


class StuckWatch(object):
    """Do the robot's poses follow its commands? See the module's docstring.

    max_gap: s between two samples beyond which the watch starts afresh (another
    driver had the robot, or the loop stalled).
    """

    def __init__(self, window=3.0, min_distance=0.05, min_turn=0.5, max_share=0.2, max_gap=0.5):
        if window <= 0.0 or not 0.0 < max_share < 1.0:
            raise ValueError("need window > 0 and 0 < max_share < 1, got %r and %r" % (window, max_share))
        self.window = float(window)
        self.min_distance = float(min_distance)
        self.min_turn = float(min_turn)
        self.max_share = float(max_share)
        self.max_gap = float(max_gap)
        self.samples = deque()      # (time, pose, command)

    def reset(self):
        self.samples.clear()

    def update(self, time, pose, command):
        """Take one control step: its time (s), map pose and the command given before it.

        True when the robot has been stuck for the whole window.
        """
        if pose is None or command is None:
            self.reset()
            return False
        if self.samples and time - self.samples[-1][0] > self.max_gap:
            self.reset()
        self.samples.append((float(time), pose, command))
        # Keep one sample at or beyond the window's start, so that what is judged spans the window.
        while len(self.samples) > 2 and time - self.samples[1][0] >= self.window:
            self.samples.popleft()
        if time - self.samples[0][0] < self.window:
            return False
        told_distance = told_turn = turned = 0.0
        # Each sample's command is the one given at the sample before: it drove in between.
        for (t0, pose0, _), (t1, pose1, command) in zip(self.samples, list(self.samples)[1:]):
            told_distance += abs(command[0]) * (t1 - t0)
            told_turn += abs(command[1]) * (t1 - t0)
            turned += abs(normalize_angle(pose1[2] - pose0[2]))
        first, last = self.samples[0][1], self.samples[-1][1]
        moved = math.hypot(last[0] - first[0], last[1] - first[1])
        if told_distance < self.min_distance and told_turn < self.min_turn:
            return False
        return (moved <= self.max_share * max(told_distance, self.min_distance)
                and turned <= self.max_share * max(told_turn, self.min_turn))

    def pressed(self):
        """(way, turn): the signs (+1, -1, 0) of the window's forward and turn commands, 0 for
        a way they did not drive (an average below max_share of min_distance or min_turn)."""
        n = len(self.samples)
        told = [self.window * sum(command[k] for _, _, command in self.samples) / n for k in (0, 1)]
        least = (self.max_share * self.min_distance, self.max_share * self.min_turn)
        return tuple(0.0 if abs(value) < low else math.copysign(1.0, value) for value, low in zip(told, least))


class Unstick(Behaviour):
    """First in every behaviour list: once its StuckWatch says stuck, back off, then hand back.

    window, min_distance, min_turn, max_share: the StuckWatch's.
    The ways out, in this order: back_distance (m) at back_speed (m/s)
    straight against the way the robot pressed, or, if it only turned, the
    roomier straight way and then the other; turn_back (rad) at turn_speed
    (rad/s) against the turn it was told, then with it. It takes the first
    that grid_navigation's motion check allows (RECOVERY_MARGIN from the
    scan's points); wedged, with none allowed, the one that keeps the
    footprint farthest from them, for as long as it gets no closer. It keeps
    it until made, until that check forbids going on, or for max_time s.

    Stuck again within retry_distance of the last back-off, the way taken
    then led back into the press: this time it starts with the next way and
    goes farther (two, then three times back_distance and turn_back), so the
    other behaviours start from somewhere else. With turn_round_after n (0:
    never), the n + 1-th back-off in a row and after, if the scan shows the way
    it pressed clear, back off farther and turn round (pi rad, given the time it
    takes): what it keeps pressing into there is something the LiDAR cannot see,
    such as a team mate on its way towards it, and a wall follower turned round
    leaves the way it came.
    """

    def __init__(self, window=3.0, min_distance=0.05, min_turn=0.5, max_share=0.2, back_distance=0.08,
                 back_speed=0.05, turn_back=0.5, turn_speed=0.5, max_time=4.0, retry_distance=0.3, turn_round_after=0):
        self.watch = StuckWatch(window, min_distance, min_turn, max_share)
        self.back_distance = float(back_distance)
        self.back_speed = float(back_speed)
        self.turn_back = float(turn_back)
        self.turn_speed = float(turn_speed)
        self.max_time = float(max_time)
        self.retry_distance = float(retry_distance)
        self.turn_round_after = int(turn_round_after)
        self.motion_check = DynamicWindowController(safety_margin=RECOVERY_MARGIN)
        self.escape = None      # while backing off, its stages: [(command, distance, turn, time, least clearance)]
        self.stage_start = None     # (pose, time) where the stage under way began
        self.retries = 0        # back-offs in a row within retry_distance of each other
        self.escape_start = None    # where the last back-off began
        self.backoffs = 0       # times it took over, for the drivers' logs

    def _ways_out(self, obstacles):
        way, turn = self.watch.pressed()
        if way:
            straight = [(-way * self.back_speed, 0.0), (way * self.back_speed, 0.0)]
        else:
            roomier = self.motion_check.roomier_straight_way(self.back_distance, obstacles)
            straight = [(roomier * self.back_speed, 0.0), (-roomier * self.back_speed, 0.0)]
        turn = turn or 1.0
        ways = straight + [(0.0, -turn * self.turn_speed), (0.0, turn * self.turn_speed)]
        first = self.retries % len(ways)
        return ways[first:] + ways[:first]

    def _clearance(self, command, obstacles):
        return self.motion_check.motion_clearance(command[0], command[1], CHECK_TIME, obstacles)

    def _allowed(self, command, obstacles, least):
        if least is None:
            return self.motion_check.motion_is_safe(command[0], command[1], CHECK_TIME, obstacles)
        return self._clearance(command, obstacles) >= least

    def observe(self, percepts):
        if self.escape is not None or not self.watch.update(percepts.time, percepts.pose, percepts.command):
            return
        pose = percepts.pose
        last = self.escape_start
        again = last is not None and math.hypot(pose[0] - last[0], pose[1] - last[1]) < self.retry_distance
        self.retries = self.retries + 1 if again else 0
        self.escape_start = pose
        obstacles = percepts.obstacles
        scale = 1.0 + min(self.retries, 2)
        way, turn = self.watch.pressed()
        if (way and 0 < self.turn_round_after <= self.retries
                and self._allowed((way * self.back_speed, 0.0), obstacles, None)):
            # Back off first: touching whatever it pressed into, the footprint has no room to turn.
            back = (-way * self.back_speed, 0.0)
            command, least = ((back, None) if self._allowed(back, obstacles, None)
                              else self._widest(self._ways_out(obstacles), obstacles))
            turn_round = ((0.0, -(turn or 1.0) * self.turn_speed), math.inf, math.pi,
                          TURN_ROUND_SLACK * math.pi / self.turn_speed, None)
        else:
            command, least = self._choose(self._ways_out(obstacles), obstacles)
            turn_round = None
        self.escape = [(command, scale * self.back_distance, scale * self.turn_back, self.max_time, least)]
        if turn_round is not None:
            self.escape.append(turn_round)

    def _choose(self, ways, obstacles):
        """(command, least): the first of ways the motion check allows (least None), else _widest's."""
        allowed = next((c for c in ways if self._allowed(c, obstacles, None)), None)
        return (allowed, None) if allowed is not None else self._widest(ways, obstacles)

    def _widest(self, ways, obstacles):
        """(command, least): wedged, the way that keeps the footprint farthest from the scan's points,
        and the clearance it must keep."""
        clearances = [self._clearance(c, obstacles) for c in ways]
        best = clearances.index(max(clearances))
        return ways[best], clearances[best] - 0.005

    def applicable(self, percepts):
        return self.escape is not None and percepts.pose is not None

    def start(self, percepts):
        self.backoffs += 1

    def act(self, percepts):
        command, distance, turn, limit, least = self.escape[0]
        if self.stage_start is None:
            self.stage_start = (percepts.pose, percepts.time)
        (x, y, yaw), started = self.stage_start
        moved = math.hypot(percepts.pose[0] - x, percepts.pose[1] - y)
        turned = abs(normalize_angle(percepts.pose[2] - yaw))
        if (moved >= distance or turned >= min(turn, math.pi - TURN_ROUND_TOLERANCE) or percepts.time - started >= limit
                or not self._allowed(command, percepts.obstacles, least)):
            self.escape, self.stage_start = self.escape[1:] or None, None
            if self.escape is None:
                self.watch.reset()
            return 0.0, 0.0
        return command
