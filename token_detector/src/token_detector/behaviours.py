"""Phase 1 behaviours and the subsumption arbiter that picks one per step.

Each behaviour has ``applicable(percepts) -> bool`` and
``act(percepts) -> (linear, angular)``. The arbiter runs the first applicable
behaviour of its ordered list; the two lists (mapping round trip, token
search) are spelled out in ``mapping_behaviours`` and ``search_behaviours``.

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

import numpy as np

from current_pos.planar import compose, inverse
from grid_move_base.costmap import INSCRIBED, LETHAL
from grid_move_base.geodesic import costmap_free_space, distance_at, geodesic_distances
from grid_move_base.navigator import ACTIVE, Navigator

from token_detector.percepts import BASE_SCAN
from token_detector.pixy_detector import PIXY_FORWARD
from token_detector.token_registry import DUPLICATE_DISTANCE, any_registered_token_within_distance
from token_detector.wall_following import (FindWall, WallFollower, WallFollowingParams, clamp,
                                           limit_command)


class Arbiter(object):
    """Runs the first applicable behaviour of an ordered list (highest priority first)."""

    def __init__(self, behaviours):
        self.behaviours = list(behaviours)
        self.active = None

    def step(self, percepts):
        """(linear, angular) of the first applicable behaviour; it is kept in ``active``."""
        for behaviour in self.behaviours:
            if behaviour.applicable(percepts):
                self.active = behaviour
                return behaviour.act(percepts)
        self.active = None
        return 0.0, 0.0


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


class StepOntoToken(object):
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

    Every Pixy sighting counts, whoever drives (it is taken in
    ``applicable``, which the arbiter asks first every step), and each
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

    def applicable(self, percepts):
        if percepts.pose is None:
            return False
        for point in percepts.pixy_points:
            if not any_registered_token_within_distance(point, percepts.tokens,
                                                        self.duplicate_distance):
                self.token_pass.observe(point, percepts.pose[2])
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


class CaptureToken(object):
    """The crossing is over: register the token (the registry writes the file).

    Applicable once per crossing: there are sightings, the Pixy no longer
    reports the token and the view has moved past the last sighting. A
    token within the duplicate distance of a registered one is dropped.
    """

    def __init__(self, token_pass, registry, pixy_forward=PIXY_FORWARD):
        self.token_pass = token_pass
        self.registry = registry
        self.pixy_forward = float(pixy_forward)
        self.last_token = None

    def applicable(self, percepts):
        return (percepts.pose is not None and not percepts.on_token
                and self.token_pass.passed(pixy_view_point(percepts.pose, self.pixy_forward)))

    def act(self, percepts):
        x, y = self.token_pass.estimate()
        self.last_token = self.registry.register(x, y, self.token_pass.yaw)
        self.token_pass.reset()
        return 0.0, 0.0


class MoveTowardsToken(object):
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
      ``min_progress`` below its best for ``give_up_steps`` steps in a row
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
            x, y, _ = compose(percepts.pose, (detection.x, detection.y, 0.0))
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

    def applicable(self, percepts):
        if percepts.pose is None:
            self._set_target(None)
            return False
        self._drive(percepts.pose)
        seen = self._new_detection(percepts)
        if seen is not None:
            self._set_target(seen)
        elif self.target is not None and not self._still_ahead(percepts):
            self._set_target(None)
        if self.target is not None and not self._making_progress(percepts):
            self.given_up.append((self.target, self.odometer))
            self._set_target(None)
        return self.target is not None

    def act(self, percepts):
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


def open_point_near(costmap, x, y, radius):
    """Nearest point to (x, y), within radius, where the robot's centre may be; None if none is.

    A token next to a wall lies closer to it than the robot's radius, a goal
    the planner refuses, though the robot can stand on the token from there.
    """
    row, col = costmap.world_to_cell(x, y)
    reach = int(math.ceil(radius / costmap.resolution))
    rows = np.arange(max(row - reach, 0), min(row + reach + 1, costmap.shape[0]))
    cols = np.arange(max(col - reach, 0), min(col + reach + 1, costmap.shape[1]))
    if not len(rows) or not len(cols):
        return None
    rr, cc = np.meshgrid(rows, cols, indexing="ij")
    distance = np.hypot(rr - row, cc - col) * costmap.resolution
    candidates = (costmap.costs[rr, cc] < INSCRIBED) & (distance <= radius)
    if not candidates.any():
        return None
    best = np.argmin(np.where(candidates, distance, np.inf))
    if distance.flat[best] == 0.0:
        return x, y
    return costmap.cell_to_world(int(rr.flat[best]), int(cc.flat[best]))


# The LDS-01 returns nothing nearer than 12 cm, and the footprint's edge is
# 10.5 cm from it: a wall the robot touches, or all but touches, is missing
# from the scan. The map's walls stand in for it there.
BLIND_RANGE = 0.13


def blind_zone_walls(costmap, lidar, reference, blind_range=BLIND_RANGE):
    """The costmap's obstacle cells within blind_range of the LiDAR's map (x, y).

    Each cell is its point nearest the LiDAR: the wall's face lies somewhere
    in the cell, and the cell's centre may be half its diagonal (3.5 cm)
    beyond the face, more than the controller's margin. As points in the
    base frame at the map pose reference, the frame the scan's points are
    in (its pose when taken).
    """
    row, col = costmap.world_to_cell(lidar[0], lidar[1])
    reach = int(math.ceil(blind_range / costmap.resolution)) + 1
    rows = np.arange(max(row - reach, 0), min(row + reach + 1, costmap.shape[0]))
    cols = np.arange(max(col - reach, 0), min(col + reach + 1, costmap.shape[1]))
    rr, cc = np.meshgrid(rows, cols, indexing="ij")
    walls = costmap.costs[rr, cc] == LETHAL
    xs, ys = costmap.cell_to_world(rr[walls], cc[walls])
    half = 0.5 * costmap.resolution
    xs, ys = np.clip(lidar[0], xs - half, xs + half), np.clip(lidar[1], ys - half, ys + half)
    near = np.hypot(xs - lidar[0], ys - lidar[1]) <= blind_range
    dx, dy = xs[near] - reference[0], ys[near] - reference[1]
    c, s = math.cos(reference[2]), math.sin(reference[2])
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=1)


class RevisitSighting(object):
    """Beyond the seed: drive to where the camera saw a token not registered yet.

    The pending sighting (token_detector.sightings) nearest along the
    corridors becomes the goal of a grid_move_base Navigator, the move_base
    stand-in's planner and local controller run in this process, on the SLAM
    map. Nearest in a straight line would not do: on the lab world the token
    closest to the start that way is 12 m round by the corridors. On the way the
    camera sees the token again and MoveTowardsToken, higher in the list,
    takes over. A drive that ends without a token registered there (the
    robot arrived, or the navigator gave up: no path, stuck) is an attempt
    on the sighting; Sightings drops it after its max_attempts.

    The goal is the sighting itself or, next to a wall, the nearest point
    within snap_radius where the robot's centre may be. While higher
    behaviours drive, the navigator's clocks (replanning, progress) stand
    still, so after a break of more than resume_after seconds the goal is
    sent afresh, on the latest map. The navigator sees the scan and, where
    the LiDAR is blind (BLIND_RANGE), the map's walls. max_speed caps the navigator's forward
    speed (the Burger's 0.22 m/s, as move_base drives in phase 2);
    control_period is the navigator's time step when it (re)starts.

    A plan stalls the control loop: the step that planned stops the robot,
    its percepts being that much older, and the gap after it is no break.
    Before, at 4x on a loaded machine, each plan's gap (2-3 s of sim time)
    sent the goal afresh, which planned again: the robot drove in 0.5 s
    jerks, each on a command the OpenCR kept for its 0.5 s timeout, and came
    within 1 cm of a wall end.

    The navigator runs in the control loop, which at the simulator's 6x
    must take under 17 ms a step, while the camera and the Pixy share the
    node: move_base's 12 x 15 rollouts took 10 ms a step in the median and
    43 ms in the 90th percentile on the lab map, 6 x 9 take 2.5 and 9 ms
    (vx_samples, vth_samples), with the same path. A replan costs 0.1-0.3 s,
    and the SLAM map hardly changes once mapped, so it replans every
    planner_period seconds (move_base's 2 s would be a replan every third
    of a second at 6x) and whenever the robot strays from the plan.
    """

    def __init__(self, sightings, snap_radius=0.3, resume_after=0.5, max_speed=0.22,
                 control_period=0.1, vx_samples=6, vth_samples=9, planner_period=10.0):
        self.sightings = sightings
        self.snap_radius = float(snap_radius)
        self.resume_after = float(resume_after)
        self.control_period = float(control_period)
        self.navigator = Navigator(
            controller_params={"max_vel_x": float(max_speed), "vx_samples": int(vx_samples),
                               "vth_samples": int(vth_samples)},
            planner_period=float(planner_period))
        self.target = None
        self._map = None
        self._last_time = None
        self._planned = False

    def applicable(self, percepts):
        if percepts.pose is None or percepts.map is None:
            return False
        pending = self.sightings.pending(percepts.tokens)
        if self.target is not None and self.target not in pending:
            self.target = None      # registered meanwhile
        if self.target is None and pending:
            self._use_map(percepts.map)
            self.target = self._nearest(pending, percepts.pose)
            self._last_time = None
        return self.target is not None

    def _use_map(self, slam_map):
        if slam_map is not self._map:
            self._map = slam_map
            self.navigator.set_map(slam_map.data, slam_map.resolution, slam_map.origin)

    def _goal_point(self, sighting):
        return open_point_near(self.navigator.costmap, sighting.x, sighting.y,
                               self.snap_radius) or (sighting.x, sighting.y)

    def _nearest(self, pending, pose):
        """The sighting nearest along the corridors (in a straight line when none is reachable)."""
        costmap = self.navigator.costmap
        start = open_point_near(costmap, pose[0], pose[1], self.snap_radius)
        distances = {}
        if start is not None:
            free, origin = costmap_free_space(costmap)
            field = geodesic_distances(free, costmap.resolution, origin, start)
            for sighting in pending:
                distances[sighting] = distance_at(field, costmap.resolution, origin,
                                                  self._goal_point(sighting))
        return min(pending, key=lambda s: (distances.get(s, math.inf), s.distance(pose[0], pose[1])))

    def act(self, percepts):
        now = percepts.time
        plan = self.navigator.plan
        if self._last_time is None or (now - self._last_time > self.resume_after and not self._planned):
            self._send_goal(percepts)
            dt = self.control_period
        else:
            dt = self.control_period if self._planned else now - self._last_time
        self._last_time = now
        command = (0.0, 0.0)
        if self.navigator.state == ACTIVE:
            pose = percepts.pose
            lidar = compose(pose, BASE_SCAN)
            blind = blind_zone_walls(self.navigator.costmap, lidar, percepts.scan_pose or pose)
            command = self.navigator.update(pose, np.vstack([percepts.obstacles, blind]), now, dt,
                                            percepts.scan_pose)
        if self.navigator.state != ACTIVE:
            self.target.attempts += 1
            self.target = None
            return 0.0, 0.0
        self._planned = self.navigator.plan is not plan
        return (0.0, 0.0) if self._planned else command

    def _send_goal(self, percepts):
        self._use_map(percepts.map)
        goal = self._goal_point(self.target)
        pose = percepts.pose
        yaw = math.atan2(goal[1] - pose[1], goal[0] - pose[0])
        self.navigator.set_goal((goal[0], goal[1], yaw), pose, percepts.time)


def mapping_behaviours(wall_params, monitor):
    """The first round trip: follow the left wall, find one when there is none."""
    return [WallFollower(wall_params, monitor), FindWall(params=wall_params)]


def search_behaviours(wall_params, registry, pass_distance=0.05, step_onto=None,
                      move_towards=None, sightings=None, revisit=None):
    """The token search, highest priority first.

    step_onto, move_towards, revisit: keyword arguments of StepOntoToken,
    MoveTowardsToken and RevisitSighting (e.g. from the parameter file).
    sightings: the camera's Sightings to revisit; None searches as the seed
    did, by wall following alone.
    """
    token_pass = TokenPass(pass_distance)
    step = StepOntoToken(token_pass, **(step_onto or {}))
    revisit = None if sightings is None else RevisitSighting(sightings, **(revisit or {}))
    return [behaviour for behaviour in (
        step,
        CaptureToken(token_pass, registry, pixy_forward=step.pixy_forward),
        MoveTowardsToken(wall_params, **(move_towards or {})),
        revisit,
        WallFollower(wall_params),
        FindWall(params=wall_params)) if behaviour is not None]
