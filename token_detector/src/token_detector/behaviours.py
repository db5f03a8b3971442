"""Phase 1 behaviours, in the two priority lists the arbiter runs.

The lists (mapping round trip, token search) are spelled out in
``mapping_behaviours`` and ``search_behaviours``; every behaviour has the
lifecycle of token_detector.arbiter (observe, a guard without side effects,
start, act, stop).

Token positions come from the Pixy, not the camera: the Pixy sees a patch
only ~4 cm long at a known place under the robot's front, so the track of
its sightings while the robot drives straight over a token brackets the
token from its near edge to its far edge, and the midpoint of the first and
last sighting is the token centre. The camera only steers the robot there.

Beyond the seed, the search list has RevisitSighting between the camera's
MoveTowardsToken and the wall follower: it drives, on the SLAM map, to the
places where the camera saw tokens during the mapping round trip (and since),
so the wall follower only runs once every sighting is settled.
"""

import math

from grid_navigation.costmap import costmap_from_occupancy
from grid_navigation.geodesic import FreeSpace
from grid_navigation.planar import compose, inverse

from token_detector.arbiter import Behaviour
from token_detector.pixy_detector import PIXY_FORWARD
from token_detector.progress import ProgressWatch
from token_detector.token_anchor import Anchor
from token_detector.token_registry import DUPLICATE_DISTANCE, any_registered_token_within_distance
from token_detector.unstick import Unstick
from token_detector.wall_following import WallFollowingParams, clamp, left_wall_behaviours, limit_command


def pixy_view_point(pose, forward=PIXY_FORWARD):
    """Map (x, y) of the floor point at the centre of the Pixy's view."""
    x, y, _ = compose(pose, (forward, 0.0, 0.0))
    return x, y


class TokenPass(object):
    """Map points where the Pixy saw the token while the robot crossed it.

    pass_distance: the crossing is over once the Pixy's view centre is this
    far from the last sighting (half the ~4 cm view plus a margin), which,
    unlike a count of empty messages, cannot be fooled by the driver's
    empty messages.
    """

    def __init__(self, pass_distance=0.05):
        self.pass_distance = float(pass_distance)
        self.sightings = []
        self.yaw = None

    def observe(self, point, yaw):
        if not self.sightings:
            self.yaw = yaw
        self.sightings.append(tuple(point))

    def passed(self, view_point):
        if not self.sightings:
            return False
        last = self.sightings[-1]
        return math.hypot(view_point[0] - last[0], view_point[1] - last[1]) > self.pass_distance

    def estimate(self):
        """Token centre: midway between the first and the last sighting."""
        (x0, y0), (x1, y1) = self.sightings[0], self.sightings[-1]
        return 0.5 * (x0 + x1), 0.5 * (y0 + y1)

    def reset(self):
        self.sightings = []
        self.yaw = None


class StepOntoToken(Behaviour):
    """The Pixy sees a token not yet registered: drive slowly straight over it.

    Applicable while the (debounced) Pixy reports a token, or while a
    crossing has started and is not over, as long as the pose is known, the
    view point is not within the duplicate distance of a registered token
    and no wall is right ahead. Seed speed: a seventh of 0.22 m/s.

    "Right ahead" is the front sector within stop_distance (seed rule) or,
    since the 30 degree front cone misses wall ends a little off the
    heading, less than min_free_ahead of straight run left before the
    footprint meets a LiDAR return (percepts.free_ahead). The crossing is
    straight and slow, so it always makes progress until then; once
    blocked the wall follower takes over and CaptureToken registers what
    was crossed when the view has moved on.

    Every Pixy sighting counts, whoever drives (``observe``), and each
    comes placed where the robot was when the Pixy saw it
    (percepts.pixy_points): one sighting a control step, placed with the
    pose of the step, put the first and last sightings late whenever the
    loop lagged, and the token 1-2 cm ahead of where it lies (small world
    in a busy 6x simulation).
    """

    def __init__(self, token_pass, speed=0.22 / 7.0, stop_distance=0.19,
                 duplicate_distance=DUPLICATE_DISTANCE, pixy_forward=PIXY_FORWARD,
                 min_free_ahead=0.02):
        self.token_pass = token_pass
        self.speed = float(speed)
        self.stop_distance = float(stop_distance)
        self.duplicate_distance = float(duplicate_distance)
        self.pixy_forward = float(pixy_forward)
        self.min_free_ahead = float(min_free_ahead)

    def observe(self, percepts):
        if percepts.pose is None:
            return
        for point in percepts.pixy_points:
            if not any_registered_token_within_distance(point, percepts.tokens,
                                                        self.duplicate_distance):
                self.token_pass.observe(point, percepts.pose[2])

    def applicable(self, percepts):
        if percepts.pose is None:
            return False
        if (percepts.sectors["front"] <= self.stop_distance
                or percepts.free_ahead <= self.min_free_ahead):
            return False
        view = pixy_view_point(percepts.pose, self.pixy_forward)
        crossing = percepts.on_token or (self.token_pass.sightings
                                         and not self.token_pass.passed(view))
        return bool(crossing) and not any_registered_token_within_distance(
            view, percepts.tokens, self.duplicate_distance)

    def act(self, percepts):
        return self.speed, 0.0


class CaptureToken(Behaviour):
    """The crossing is over: register the token (the registry writes the file).

    Applicable once per crossing: there are sightings, the Pixy no longer
    reports the token and the view has moved past the last sighting. A
    token within the duplicate distance of a registered one (where the
    current map puts that one) is dropped.
    """

    def __init__(self, token_pass, registry, pixy_forward=PIXY_FORWARD):
        self.token_pass = token_pass
        self.registry = registry
        self.pixy_forward = float(pixy_forward)
        self.last_token = None
        self.crossing = None     # (x, y) of the last crossing, registered or not

    def applicable(self, percepts):
        return (percepts.pose is not None and not percepts.on_token
                and self.token_pass.passed(pixy_view_point(percepts.pose, self.pixy_forward)))

    def act(self, percepts):
        x, y = self.crossing = self.token_pass.estimate()
        # The scan of the capture lets the token follow the SLAM map's later corrections.
        anchor = None if percepts.scan_pose is None else Anchor(percepts.scan_pose, percepts.obstacles)
        self.last_token = self.registry.register(x, y, self.token_pass.yaw, anchor=anchor, grid=percepts.map)
        self.token_pass.reset()
        return 0.0, 0.0


class MoveTowardsToken(Behaviour):
    """The camera sees a token not yet registered: drive to it.

    The target is the nearest such detection, kept in the map frame. Near
    the robot a token drops out of the bottom of the image before the Pixy
    reaches it, so the target stays while it lies ahead within
    ``memory_distance`` of the Pixy's view point.

    Command (seed): linear = 0.1 * distance + 0.05, turning in proportion to
    the bearing. Like the wall follower it keeps clear of walls: a wall
    ahead-left or ahead-right nearer than ``wall_clearance`` pushes the
    heading away from it and the front range slows the robot.

    The sectors alone let it drive into walls. Lab world: token 11 seen
    past the end of a wall on the right pulls the heading onto the wall
    end, and the push away from it balances that pull only with the end
    some 12 cm from the LiDAR at 60 degrees right, a centimetre or two off
    the footprint; the forward speed looked at the front cone only, which
    the end never enters, so the robot drove on into it. In contact the end
    is nearer than the LiDAR's 12 cm minimum range and drops out of the
    sectors altogether: the seed command pressed on for ever. Two rules
    stop that:

    - the forward speed is also capped by the wall follower's free_speed
      (the straight run left before the footprint touches a return,
      percepts.free_ahead), so a robot whose way is blocked only turns;
    - a target it cannot get nearer to is given up: when the distance from
      the Pixy's view point to the target has not fallen by
      ``min_progress`` below its best for ``give_up_steps`` of its steps in a row
      (control steps: 40 are 4 s at the node's 10 Hz), detections within
      the duplicate distance of it are ignored until the robot has driven
      ``give_up_distance`` further. The wall follower takes over meanwhile
      and brings the robot round to see the token from elsewhere, and the
      token is not lost for good.
    """

    def __init__(self, wall_params=None, duplicate_distance=DUPLICATE_DISTANCE, k_bearing=1.2,
                 k_wall=4.0, wall_clearance=0.22, memory_distance=0.35,
                 pixy_forward=PIXY_FORWARD, give_up_steps=40, min_progress=0.05,
                 give_up_distance=1.0):
        self.wall_params = wall_params or WallFollowingParams()
        self.duplicate_distance = float(duplicate_distance)
        self.k_bearing = float(k_bearing)
        self.k_wall = float(k_wall)
        self.wall_clearance = float(wall_clearance)
        self.memory_distance = float(memory_distance)
        self.pixy_forward = float(pixy_forward)
        self.give_up_steps = int(give_up_steps)
        self.min_progress = float(min_progress)
        self.give_up_distance = float(give_up_distance)
        self.target = None
        self.given_up = []          # [(x, y), odometer reading when given up]
        self.odometer = 0.0         # m driven, summed from the poses seen
        self._last_pose = None
        self._best = math.inf       # nearest the view point got to the target
        self._stalled = 0           # steps in a row without min_progress

    def _ignored(self, point, percepts):
        return (any_registered_token_within_distance(point, percepts.tokens,
                                                     self.duplicate_distance)
                or any(math.hypot(point[0] - x, point[1] - y) <= self.duplicate_distance
                       for (x, y), _ in self.given_up))

    def _new_detection(self, percepts):
        for detection in percepts.detections:   # nearest first
            x, y, _ = compose(percepts.camera_pose, (detection.x, detection.y, 0.0))
            if not self._ignored((x, y), percepts):
                return x, y
        return None

    def _still_ahead(self, percepts):
        x, y, _ = compose(inverse(percepts.pose), (self.target[0], self.target[1], 0.0))
        ahead = x - self.pixy_forward
        return (ahead > -0.02 and math.hypot(ahead, y) <= self.memory_distance
                and not self._ignored(self.target, percepts))

    def _drive(self, pose):
        """Advance the odometer and forget give-ups the robot has driven far enough from."""
        if self._last_pose is not None:
            self.odometer += math.hypot(pose[0] - self._last_pose[0], pose[1] - self._last_pose[1])
        self._last_pose = pose
        self.given_up = [(point, start) for point, start in self.given_up
                         if self.odometer - start < self.give_up_distance]

    def _set_target(self, target):
        if (target is None or self.target is None
                or math.hypot(target[0] - self.target[0],
                              target[1] - self.target[1]) > self.duplicate_distance):
            # Another token (or none): its progress starts afresh.
            self._best, self._stalled = math.inf, 0
        self.target = target

    def _making_progress(self, percepts):
        """Count the steps without progress; False once it is time to give up."""
        view = pixy_view_point(percepts.pose, self.pixy_forward)
        distance = math.hypot(self.target[0] - view[0], self.target[1] - view[1])
        if distance < self._best - self.min_progress or self._best == math.inf:
            self._best, self._stalled = distance, 0
        else:
            self._stalled += 1
        return self._stalled < self.give_up_steps

    def observe(self, percepts):
        if percepts.pose is None:
            self._set_target(None)
            return
        self._drive(percepts.pose)
        seen = self._new_detection(percepts)
        if seen is not None:
            self._set_target(seen)
        elif self.target is not None and not self._still_ahead(percepts):
            self._set_target(None)

    def applicable(self, percepts):
        return percepts.pose is not None and self.target is not None

    def act(self, percepts):
        if not self._making_progress(percepts):
            # Progress counts only while this behaviour drives; the next step's guard hands on.
            self.given_up.append((self.target, self.odometer))
            self._set_target(None)
            return 0.0, 0.0
        x, y, _ = compose(inverse(percepts.pose), (self.target[0], self.target[1], 0.0))
        distance, bearing = math.hypot(x, y), math.atan2(y, x)
        linear = 0.1 * distance + 0.05
        angular = self.k_bearing * bearing
        sectors = percepts.sectors
        angular -= self.k_wall * max(0.0, self.wall_clearance - sectors["front_left"])
        angular += self.k_wall * max(0.0, self.wall_clearance - sectors["front_right"])
        linear = min(linear, self.wall_params.forward_speed(sectors["front"]),
                     self.wall_params.free_speed(percepts.free_ahead))
        return limit_command(clamp(linear, 0.0, self.wall_params.max_speed), angular)


# States of a GoalClient's goal.
GOAL_ACTIVE, GOAL_REACHED, GOAL_FAILED = "active", "reached", "failed"


class SlamCostmap(object):
    """The inflated costmap of the latest SLAM map, built once per map object.

    A GoalClient whose planner runs elsewhere (move_base) picks and snaps
    the search's goals on this twin of the costmap there.
    """

    def __init__(self):
        self._map = self._costmap = None

    def of(self, slam_map):
        if slam_map is not self._map:
            self._map = slam_map
            self._costmap = costmap_from_occupancy(slam_map.data, slam_map.resolution, slam_map.origin)
        return self._costmap


class RevisitSighting(Behaviour):
    """Beyond the seed: drive to where the camera saw a token not registered yet.

    The pending sighting (token_detector.sightings) nearest along the
    corridors of the SLAM map becomes the goal of goals, a GoalClient:
    grid_navigation's navigator in this node (InProcessGoals, the default)
    or the move_base action (MoveBaseGoals). Nearest in a straight line would
    not do: on the lab world the token closest to the start that way is 12 m
    round by the corridors. On the way the camera sees the token again and
    MoveTowardsToken, higher in the list, takes over: the arbiter then
    stops this behaviour, which cancels the goal, and a later turn sends it
    again. A goal that ends without a token registered there (arrived, or
    given up: no plan, stuck) is an attempt on the sighting; Sightings drops
    it after its max_attempts. So is a goal whose way left along the
    corridors has not shrunk by progress_distance (m) in progress_time (s)
    (token_detector.progress): it is cancelled.

    The goal is the sighting itself or, next to a wall, the nearest point
    within snap_radius where the robot's centre may be, facing the way from
    the robot, so that the camera looks on along it. A sighting the current
    map leaves no such point for (a wall mapped over it since) is an
    attempt too, without a goal.

    A GoalClient has ``available()``, ``costmap_of(slam_map)`` (the costmap
    its goals are planned on, kept while the map object stays the same),
    ``send((x, y, yaw), percepts)``,
    ``drive(percepts)`` (the command, or None while move_base drives on
    cmd_vel itself), ``state()`` (GOAL_ACTIVE, GOAL_REACHED or GOAL_FAILED)
    and ``cancel()``; while it is not available, the search goes on by wall
    following.
    """

    def __init__(self, sightings, goals, snap_radius=0.3, progress_time=30.0, progress_distance=0.5):
        self.sightings = sightings
        self.goals = goals
        self.snap_radius = float(snap_radius)
        self.progress = ProgressWatch(progress_time, progress_distance)
        self.target = None
        self._sent = None       # the target whose goal the GoalClient has
        self._way = None        # (FreeSpace, geodesic field) of the way to _way_to's goal
        self._way_to = None
        self._free_space = None     # (costmap, its FreeSpace or None when it has none)

    def applicable(self, percepts):
        return (percepts.pose is not None and percepts.map is not None and self.goals.available()
                and bool(self.sightings.pending(percepts.tokens)))

    def act(self, percepts):
        pending = self.sightings.pending(percepts.tokens)
        if self.target not in pending:
            # Kept while other behaviours drove, unless a token was registered there meanwhile.
            self.target = self._nearest(pending, percepts)
        if self._sent is not self.target and not self._send(percepts):
            return self._give_up()
        command = self.goals.drive(percepts)
        way_left = self._way[0].distance_at(self._way[1], percepts.pose[:2])
        if math.isfinite(way_left):
            self.progress.update(way_left, percepts.time)
        if self.goals.state() == GOAL_ACTIVE:
            if not self.progress.stalled(percepts.time):
                return command
            self.stop()
        return self._give_up()

    def _give_up(self):
        self.target.attempts += 1
        self.target = self._sent = None
        return 0.0, 0.0

    def _send(self, percepts):
        """Send the target's goal; False when the map leaves no place to stand near it."""
        space = self._space(percepts)
        goal = None if space is None else space.open_point(self.target.x, self.target.y, self.snap_radius)
        if goal is None:
            return False
        pose = percepts.pose
        self.goals.send((goal[0], goal[1], math.atan2(goal[1] - pose[1], goal[0] - pose[0])), percepts)
        if self._way_to is not self.target:
            self._way = (space, space.distances_from(goal))
            self._way_to = self.target
        self._sent = self.target
        self.progress.reset()
        return True

    def stop(self):
        """Another behaviour drives: a move_base must stop driving this goal."""
        if self._sent is not None:
            self.goals.cancel()
            self._sent = None

    def _space(self, percepts):
        """The FreeSpace of the costmap the goals are planned on, made once per costmap."""
        costmap = self.goals.costmap_of(percepts.map)
        if self._free_space is None or self._free_space[0] is not costmap:
            try:
                space = FreeSpace(costmap)
            except ValueError:
                space = None
            self._free_space = (costmap, space)
        return self._free_space[1]

    def _nearest(self, pending, percepts):
        """The sighting nearest along the corridors (in a straight line when none is reachable)."""
        space = self._space(percepts)
        pose = percepts.pose
        start = None if space is None else space.open_point(pose[0], pose[1], self.snap_radius)
        distances = {}
        if start is not None:
            field = space.distances_from(start)
            for sighting in pending:
                goal = space.open_point(sighting.x, sighting.y, self.snap_radius) or (sighting.x, sighting.y)
                distances[sighting] = space.distance_at(field, goal)
        return min(pending, key=lambda s: (distances.get(s, math.inf), s.distance(pose[0], pose[1])))


def mapping_behaviours(wall_params, monitor, unstick=None):
    """The first round trip: follow the left wall, find one when there is none, and back off
    a wall the robot presses on (unstick: keyword arguments of Unstick)."""
    return [Unstick(**(unstick or {}))] + left_wall_behaviours(wall_params, monitor)


def search_behaviours(wall_params, registry, pass_distance=0.05, step_onto=None,
                      move_towards=None, sightings=None, goals=None, revisit=None, unstick=None):
    """The token search, highest priority first.

    step_onto, move_towards, revisit, unstick: keyword arguments of StepOntoToken,
    MoveTowardsToken, RevisitSighting and Unstick (e.g. from the parameter file).
    sightings: the camera's Sightings to revisit with move_base through goals
    (a GoalClient); None searches as the seed did, by wall following alone.
    """
    token_pass = TokenPass(pass_distance)
    step = StepOntoToken(token_pass, **(step_onto or {}))
    revisit = None if sightings is None else RevisitSighting(sightings, goals, **(revisit or {}))
    return [behaviour for behaviour in (
        Unstick(**(unstick or {})),
        step,
        CaptureToken(token_pass, registry, pixy_forward=step.pixy_forward),
        MoveTowardsToken(wall_params, **(move_towards or {})),
        revisit) if behaviour is not None] + left_wall_behaviours(wall_params)
