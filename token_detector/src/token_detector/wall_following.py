"""Left-wall following, written once for both phases.

Phase 1 maps the labyrinth with it; phase 2 (token_inspector's
WallFollowerRunner and WallLocalizer) reuses it with a larger wall distance,
so every behaviour here takes its distances as parameters.

The controller looks at the nearest LiDAR return on the left side
(percepts.left_wall: range r and bearing theta). Driving along a straight
wall at distance d with heading error phi (positive = turned towards the
wall), that return lies at r = d and theta = pi/2 - phi, so

    angular = k_distance * (r - wall_distance) + k_bearing * (theta - pi/2)

is a PD law on the wall distance: linearised, phi'' + k_bearing phi' +
k_distance v phi = 0, critically damped near k_bearing = 2 sqrt(k_distance v).
The same law handles corners without special cases: a wall ahead pulls the
nearest return towards the front (theta -> 0, turn right), a wall that ends
leaves its end point abeam and then behind (theta > pi/2, turn left round it).
Between two walls nearer than twice the wall distance (phase 2's 0.30 m in a
0.40 m corridor) the law aims at the middle, and a wall ahead on the right
turns the robot left (FollowWall). Round a wall end the robot keeps the
distance it has, down to min_wrap_distance, instead of widening its circle
to the wall distance (TurnTowardsWall).

The behaviours here have guards and commands only (token_detector.arbiter's
lifecycle, with nothing to observe, start or stop).
"""

import math

from token_detector.arbiter import Behaviour

MAX_LINEAR = 0.22    # m/s, TurtleBot3 Burger
MAX_ANGULAR = 2.84   # rad/s


def clamp(value, low, high):
    return max(low, min(high, value))


def limit_command(linear, angular):
    """A command within the Burger's speed limits."""
    return clamp(linear, -MAX_LINEAR, MAX_LINEAR), clamp(angular, -MAX_ANGULAR, MAX_ANGULAR)


class WallFollowingParams(object):
    """Distances (m, from the LiDAR) and gains of the left-wall follower.

    wall_distance: preferred distance to the left wall.
    detection_distance: a wall nearer than this counts as "the wall".
    max_speed: forward speed on a free straight wall (seed: 0.13 m/s).
    stop_distance, slow_distance: forward speed falls linearly from
        max_speed with the front range at slow_distance to zero at
        stop_distance, so the robot turns on the spot in front of a wall.
    k_distance (rad/s per m), k_bearing (rad/s per rad): the PD gains.
    k_front: rad/s of right turn with the front at stop_distance, growing
        linearly from zero at slow_distance. It starts inner corners early
        and gets the robot out of dead ends, where the side walls are nearer
        than the wall ahead.
    min_wrap_distance: round a wall end (TurnTowardsWall) the robot circles
        the end at the distance it has, between this and wall_distance. A
        wall distance above it (phase 2's 0.30 m) widened the circle into
        the far side of a gap narrower than twice the wall distance (lab
        world: a 0.55 m gap beside a dead end, where phase 2's wall
        localizer turned back, round and round, for the whole run);
        phase 1's 0.20 m, this default, is the distance known to clear
        wall ends.
    min_free_ahead, slow_free_ahead: forward speed also falls linearly from
        max_speed with percepts.free_ahead (the straight run left before the
        footprint touches a return) at slow_free_ahead to zero at
        min_free_ahead. The front sector is a 30 degree cone: a wall end
        20-30 degrees off the heading, or at the edge of a diagonal sector,
        can be in the robot's way while the front reads clear (see
        free_speed).
    """

    def __init__(self, wall_distance=0.20, detection_distance=0.30, max_speed=0.13,
                 stop_distance=0.19, slow_distance=0.40, k_distance=5.0, k_bearing=1.6,
                 k_front=2.0, min_wrap_distance=0.20, min_free_ahead=0.02, slow_free_ahead=0.20):
        if not 0.0 < wall_distance < detection_distance:
            raise ValueError("need 0 < wall_distance < detection_distance, got %r and %r"
                             % (wall_distance, detection_distance))
        if not stop_distance < slow_distance:
            raise ValueError("need stop_distance < slow_distance")
        if not min_free_ahead < slow_free_ahead:
            raise ValueError("need min_free_ahead < slow_free_ahead")
        self.wall_distance = float(wall_distance)
        self.detection_distance = float(detection_distance)
        self.max_speed = float(max_speed)
        self.stop_distance = float(stop_distance)
        self.slow_distance = float(slow_distance)
        self.k_distance = float(k_distance)
        self.k_bearing = float(k_bearing)
        self.k_front = float(k_front)
        self.min_wrap_distance = float(min_wrap_distance)
        self.min_free_ahead = float(min_free_ahead)
        self.slow_free_ahead = float(slow_free_ahead)

    @classmethod
    def from_dict(cls, values):
        """Params from a mapping (e.g. the YAML ``wall_following`` block)."""
        return cls(**dict(values))

    def narrow(self, wall, right):
        """Is the robot in a corridor narrower than twice the wall distance: the left-wall return
        (WallPoint) beside it, and it and the nearest range on the right that near?"""
        beside = abs(wall.bearing - math.pi / 2.0) < math.pi / 4.0
        return beside and wall.range + right < 2.0 * self.wall_distance

    def steering(self, wall, right=math.inf, wrapping=False):
        """The PD turn rate for a left-wall return (WallPoint) and the nearest range on the right:
        in a narrow gap, towards its middle; wrapping round a wall end, never wider than the
        distance the robot has (min_wrap_distance)."""
        # Far beyond the preferred distance the robot should curve in, not
        # spin: the distance error counts at most up to the detection range.
        target = min(self.wall_distance, 0.5 * (wall.range + right)) if self.narrow(wall, right) else self.wall_distance
        if wrapping:
            target = clamp(wall.range, min(self.min_wrap_distance, target), target)
        error = min(wall.range, self.detection_distance) - target
        return self.k_distance * error + self.k_bearing * (wall.bearing - math.pi / 2.0)

    def front_closeness(self, front):
        """0 with the front at slow_distance or farther, 1 at stop_distance or nearer."""
        free = (front - self.stop_distance) / (self.slow_distance - self.stop_distance)
        return 1.0 - clamp(free, 0.0, 1.0)

    def forward_speed(self, front):
        """Forward speed for the free range ahead."""
        return self.max_speed * (1.0 - self.front_closeness(front))

    def free_speed(self, free_ahead):
        """Forward speed for the straight run left (percepts.free_ahead).

        A cap on top of forward_speed: with a wall end in the footprint's
        way but outside the front cone, the robot only turns instead of
        pressing into the wall end. Along a wall at the wall distance, or
        round a wall end on the left, nothing is in the footprint's path
        and the cap is max_speed.
        """
        free = (free_ahead - self.min_free_ahead) / (self.slow_free_ahead - self.min_free_ahead)
        return self.max_speed * clamp(free, 0.0, 1.0)


def wall_in_reach(percepts, params):
    wall = percepts.left_wall
    return wall is not None and wall.range <= params.detection_distance


class TurnTowardsWall(Behaviour):
    """The wall on the left ends: curve left round its end.

    Applicable when nothing is ahead or ahead-left but a wall is still in
    reach on the left (its end point, abeam or behind). The command circles
    that point: curvature 1/r keeps it abeam, the PD terms pull the radius
    to the wall distance.
    """

    def __init__(self, params=None):
        self.params = params or WallFollowingParams()

    def applicable(self, percepts):
        reach = self.params.detection_distance
        return (percepts.sectors["front"] > reach and percepts.sectors["front_left"] > reach
                and wall_in_reach(percepts, self.params))

    def act(self, percepts):
        wall = percepts.left_wall
        linear = self.params.max_speed
        return limit_command(linear, linear / wall.range + self.params.steering(wall, percepts.sectors["right"],
                                                                                wrapping=True))


class FollowWall(Behaviour):
    """Keep the wall on the left at the preferred distance.

    Applicable whenever a wall is in reach on the left side (the front
    included: a wall ahead is the next one to follow). Slows down as the
    front closes in and while turning sharply.
    """

    def __init__(self, params=None):
        self.params = params or WallFollowingParams()

    def applicable(self, percepts):
        return wall_in_reach(percepts, self.params)

    def act(self, percepts):
        wall, right, front = percepts.left_wall, percepts.sectors["right"], percepts.sectors["front"]
        turn = -self.params.k_front * self.params.front_closeness(front)
        if self.params.narrow(wall, right) and percepts.sectors["front_right"] < percepts.sectors["front_left"]:
            # Between two walls nearer than the preferred distance allows, a small turn to the
            # right brings the right wall into the front cone, and turning right from it turned
            # the robot on into it, round and round (measured: a 0.40 m corridor with phase 2's
            # 0.30 m, for the whole run): there the robot turns away from the nearer side.
            turn = -turn
        angular = self.params.steering(wall, right) + turn
        linear = self.params.forward_speed(front)
        # A sharp turn is a corner: take it slowly so the body stays clear.
        linear /= 1.0 + abs(angular)
        return limit_command(linear, angular)


class FindWall(Behaviour):
    """No wall in reach: drive ahead on a slight left curve until one is.

    Always applicable, so it is the last behaviour of every list. Seed
    command: 0.1 m/s, 0.1 rad/s (a 1 m radius). It stops short of a wall
    ahead that is not (yet) the left wall: one in the front sector, or one
    in the footprint's way (free_speed), such as the wall end on the right
    that a token approach given up next to it leaves behind (lab world);
    it then only turns left, away from it.
    """

    def __init__(self, linear=0.1, angular=0.1, params=None):
        self.linear = float(linear)
        self.angular = float(angular)
        self.params = params or WallFollowingParams()

    def applicable(self, percepts):
        return True

    def act(self, percepts):
        linear = min(self.linear, self.params.forward_speed(percepts.sectors["front"]),
                     self.params.free_speed(percepts.free_ahead))
        return limit_command(linear, self.angular)


class WallFollower(Behaviour):
    """TurnTowardsWall, then FollowWall; reports wall contact to a RoundtripMonitor.

    monitor: an object with ``update(pose)`` (see roundtrip_monitor), or None
    when nobody needs to know about round trips (phase 2).

    The forward speed is capped by free_speed: the left-wall laws look only
    at the left side and the front cone, and in the token search the robot
    may leave a token behind with a wall end ahead-right.
    """

    def __init__(self, params=None, monitor=None):
        self.params = params or WallFollowingParams()
        self.behaviours = [TurnTowardsWall(self.params), FollowWall(self.params)]
        self.monitor = monitor

    def applicable(self, percepts):
        return any(behaviour.applicable(percepts) for behaviour in self.behaviours)

    def act(self, percepts):
        if self.monitor is not None:
            self.monitor.update(percepts.pose)
        for behaviour in self.behaviours:
            if behaviour.applicable(percepts):
                linear, angular = behaviour.act(percepts)
                return min(linear, self.params.free_speed(percepts.free_ahead)), angular
        raise RuntimeError("WallFollower.act called while not applicable")


def left_wall_behaviours(params=None, monitor=None):
    """Follow the left wall, or find one when there is none: the list every left-wall driver uses.

    The phase 1 mapping round trip, the end of phase 1's search and phase 2's
    localization drive with it, so all of them keep WallFollower's free_speed
    cap (phase 2's localizer once drove into a wall end without it).
    """
    params = params or WallFollowingParams()
    return [WallFollower(params, monitor), FindWall(params=params)]
