"""Local controller: the dynamic window approach along the global plan.

Fox, Burgard and Thrun's dynamic window approach, scored against the plan
the way base_local_planner's trajectory rollout does. Each cycle:

1. Progress: the closest point of the plan, searched only ahead of the last
   one so the robot never re-follows a stretch it has done.
2. Local path: the next metre of the plan in the robot frame, bent away
   from the scan points it passes too close to. The plan runs close to the
   walls of a 5 cm map, which may put a wall end a few centimetres off; the
   robot goes round the wall it sees.
3. Carrot: the local path point ``lookahead`` ahead. If it lies far to the
   side (a corner, a U-turn round a wall end) and the footprint can swing
   round on the spot, the robot turns on the spot towards it. The footprint
   circle sits 3.2 cm behind the wheel axle, so a turn on the spot moves it
   on a small circle, away from a wall on the side the robot turns to: it
   is often free where every forward arc is not.
4. Dynamic window: the (v, w) reachable within one control period from the
   last command, within the Burger's limits, sampled on a grid, including a
   slow reverse (the lidar sees all round).
5. Rollout: each sample is driven, in simulation, at constant (v, w) for
   ``sim_time``, up to where the footprint would first come within
   ``safety_margin`` of a scan point. It is admissible when the robot,
   after one more cycle at that command, could still brake to a stop
   before that point.
6. Score (lower is better, in metres) of where the admissible trajectory
   ends: minus the progress along the local path, plus the distance from
   it, plus the heading error against the direction to the local path point
   ``lookahead`` beyond the end (a point that far on, not the path's
   tangent, so at a corner the robot turns into it instead of creeping),
   plus costmap_2d's inflation decay of its smallest clearance.
7. At the goal position it turns on the spot to the goal yaw.

When no motion helps the controller reports BLOCKED and the navigator's
recoveries take over.
"""

import math

import numpy as np

from grid_navigation.planar import normalize_angle

FOLLOWING = "following"
ROTATING = "rotating_to_goal"
ARRIVED = "arrived"
BLOCKED = "blocked"

DEFAULTS = {
    "max_vel_x": 0.22,          # m/s, Burger
    "min_vel_x": -0.05,         # m/s, slowest reverse sampled
    "max_vel_theta": 2.84,      # rad/s, Burger
    "min_in_place_vel_theta": 0.3,  # rad/s, slowest useful turn on the spot
    "acc_lim_x": 2.5,           # m/s^2, turtlebot3_navigation's Burger values
    "acc_lim_theta": 3.2,       # rad/s^2
    "vx_samples": 12,           # linear speeds sampled in the window
    "vth_samples": 15,          # turn rates sampled in the window
    "sim_time": 1.0,            # s of each simulated trajectory
    "lookahead": 0.35,          # m along the local path to the carrot
    "rotate_to_path_angle": 1.0,  # rad; a carrot further aside turns the robot on the spot...
    "rotate_done_angle": 0.3,   # rad; ...until it is this close to straight ahead
    "path_distance_bias": 4,  # weight of the end's distance from the local path
    "heading_bias": 0.04,       # m of score per rad of heading error
    "occdist_scale": 0.03,      # m of score at contact
    "xy_goal_tolerance": 0.05,  # m
    "yaw_goal_tolerance": 0.17,  # rad, ~10 deg
    "robot_radius": 0.105,      # m, footprint circle
    "footprint_offset": -0.032,  # m, circle centre on the base x axis
    # m kept between footprint and scan points. Below 1.5 cm the LDS-01 (range_min 0.12 m from the
    # footprint's centre) no longer sees the wall beside it, and its ranges are good to +-1.5 cm: with
    # 1.5 cm the robots came within 2 mm of walls in phase 2 and once touched one. 3 cm costs no time.
    "safety_margin": 0.03,
    "path_margin": 0.04,        # m beyond the safety margin the local path keeps from scan points
    "local_inflation_radius": 1.0,      # local_costmap/inflation_radius
    "local_cost_scaling_factor": 40.0,  # local_costmap/cost_scaling_factor
}

SIM_STEP = 0.05        # s between poses of a simulated trajectory
SEARCH_WINDOW = 1.0    # m of plan searched ahead for the closest point, and the local path's length
LOCAL_SPACING = 0.025  # m between local path points
END_SEARCH = 0.6       # m of local path a trajectory end is matched to (not the far side of a U-turn)
TURN_STEP = 0.05       # rad between footprint poses of a checked turn on the spot
TURN_OVERSHOOT = 0.2   # rad beyond the wanted yaw a turn is checked for (it has to brake)
STALL_SPEED = 0.005    # m/s; a best command slower than this...
STALL_TURN = 0.1       # rad/s ...and turning slower than this is getting nowhere
STALL_LOOKAHEAD = 0.15  # m; when stalled, the robot first turns to face the path this far on
SCAN_REACH = 0.7       # m; farther scan points cannot touch the footprint within sim_time


def arc_poses(v, w, duration, step=SIM_STEP):
    """Robot-frame poses (x, y, yaw) along constant (v, w) for duration.

    v and w are scalars or arrays of shape (S,); the poses have shape (T,)
    or (S, T).
    """
    t = np.arange(1, int(math.ceil(duration / step - 1e-9)) + 1) * step
    v = np.asarray(v, dtype=float)[..., None]
    w = np.asarray(w, dtype=float)[..., None]
    yaw = w * t
    straight = np.abs(w) < 1e-6
    radius = v / np.where(straight, 1.0, w)
    x = np.where(straight, v * t, radius * np.sin(yaw))
    y = np.where(straight, 0.0, radius * (1.0 - np.cos(yaw)))
    return x, y, yaw


def footprint_clearance(obstacles, x, y, yaw, offset, radius):
    """Distance from the footprint circle to the nearest obstacle, at poses of any shape."""
    x = np.asarray(x, dtype=float)
    if not len(obstacles):
        return np.full(x.shape, np.inf)
    cx = (x + offset * np.cos(yaw)).ravel()
    cy = (np.asarray(y, dtype=float) + offset * np.sin(yaw)).ravel()
    d = np.hypot(obstacles[:, 0][None, :] - cx[:, None], obstacles[:, 1][None, :] - cy[:, None])
    return (d.min(axis=1) - radius).reshape(x.shape)


def inflation_cost(clearance, inflation_radius, cost_scaling_factor, radius):
    """costmap_2d's inflation decay of footprint clearances: 1 at contact, 0 beyond the radius."""
    clearance = np.maximum(np.asarray(clearance, dtype=float), 0.0)
    return np.where(clearance + radius > inflation_radius, 0.0, np.exp(-cost_scaling_factor * clearance))


class Path(object):
    """A polyline with cumulative arc lengths, for progress along it."""

    def __init__(self, points):
        points = np.asarray(points, dtype=float).reshape(-1, 2)
        if len(points) == 1:
            points = np.vstack([points, points])
        self.points = points
        self.s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
        self.length = float(self.s[-1])

    def closest(self, xs, ys, s_from, s_to):
        """(arc lengths, distances) of the path points nearest each (x, y), with s in [s_from, s_to]."""
        xs = np.atleast_1d(np.asarray(xs, dtype=float))
        ys = np.atleast_1d(np.asarray(ys, dtype=float))
        s_from = min(max(s_from, 0.0), self.length)
        s_to = min(max(s_to, s_from), self.length)
        # The last segment at most: with repeated points (a one-point path is doubled, a plan's
        # end reached leaves one) "right" would pass them all and leave no segment to search.
        first = min(max(int(np.searchsorted(self.s, s_from, side="right")) - 1, 0), len(self.points) - 2)
        last = max(min(int(np.searchsorted(self.s, s_to, side="left")), len(self.points) - 1), first + 1)
        a = self.points[first:last]
        seg = self.s[first + 1:last + 1] - self.s[first:last]
        direction = (self.points[first + 1:last + 1] - a) / np.maximum(seg, 1e-12)[:, None]
        along = ((xs[:, None] - a[None, :, 0]) * direction[None, :, 0]
                 + (ys[:, None] - a[None, :, 1]) * direction[None, :, 1])
        s = np.clip(self.s[first:last][None, :] + np.clip(along, 0.0, seg[None, :]), s_from, s_to)
        px, py = self.at(s)
        d = np.hypot(px - xs[:, None], py - ys[:, None])
        best = d.argmin(axis=1)
        rows = np.arange(len(xs))
        return s[rows, best], d[rows, best]

    def at(self, s):
        """Path points (x, y) at arc lengths s (clamped to the ends)."""
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length)
        i = np.clip(np.searchsorted(self.s, s, side="right") - 1, 0, len(self.points) - 2)
        seg = self.s[i + 1] - self.s[i]
        t = np.where(seg > 0, (s - self.s[i]) / np.maximum(seg, 1e-12), 0.0)
        a, b = self.points[i], self.points[i + 1]
        return a[..., 0] + t * (b[..., 0] - a[..., 0]), a[..., 1] + t * (b[..., 1] - a[..., 1])


class DynamicWindowController(object):
    """Follows a path to a goal pose; see the module docstring."""

    def __init__(self, **params):
        unknown = set(params) - set(DEFAULTS)
        if unknown:
            raise ValueError("unknown controller parameters: %s" % ", ".join(sorted(unknown)))
        self.p = dict(DEFAULTS, **params)
        self.path = None
        self.goal = None
        self.progress = 0.0
        self.xy_reached = False
        self.turning = False
        self.turn_lookahead = self.p["lookahead"]
        self.command = (0.0, 0.0)

    def set_path(self, points, goal):
        """Follow a new plan [(x, y), ...] to goal (x, y, yaw); keeps the current speed."""
        self.path = Path(points)
        self.goal = tuple(goal)
        self.progress = 0.0

    def reset(self):
        """Forget the goal, e.g. for a new one."""
        self.path = None
        self.goal = None
        self.xy_reached = False
        self.turning = False
        self.command = (0.0, 0.0)

    def distance_from_path(self, pose):
        return float(self.path.closest(pose[0], pose[1], self.progress, self.progress + SEARCH_WINDOW)[1][0])

    def compute(self, pose, obstacles, dt):
        """(v, w, state) for the map pose (x, y, yaw) and base-frame scan points."""
        p = self.p
        x, y, yaw = pose
        gx, gy, gyaw = self.goal
        goal_distance = math.hypot(gx - x, gy - y)
        if not self.xy_reached:
            # Overshooting a goal that is already within tolerance counts as arrival:
            # turning back for the last centimetres would only wobble.
            behind = (gx - x) * math.cos(yaw) + (gy - y) * math.sin(yaw) < 0.0
            if goal_distance < 0.5 * p["xy_goal_tolerance"] or (
                    behind and goal_distance < p["xy_goal_tolerance"]):
                self.xy_reached = True
        if len(obstacles):
            obstacles = obstacles[np.hypot(obstacles[:, 0], obstacles[:, 1]) < SCAN_REACH]
        if self.xy_reached:
            return self._rotate_to_goal(normalize_angle(gyaw - yaw), obstacles, dt)
        return self._follow(pose, obstacles, dt)

    # Safety -------------------------------------------------------------

    def clearance(self, obstacles):
        """Distance (m) from the footprint, where it stands, to the nearest scan point."""
        p = self.p
        return float(footprint_clearance(obstacles, 0.0, 0.0, 0.0, p["footprint_offset"], p["robot_radius"]))

    def _floor(self, obstacles):
        """Clearance a motion must keep: the margin or, already inside it (a noisy beam,
        a tight spot), no less than now, so the robot can always get out."""
        return min(self.p["safety_margin"], self.clearance(obstacles) - 1e-3)

    def motion_clearance(self, v, w, duration, obstacles):
        """The least distance (m) from the footprint to a scan point while driving (v, w) for duration."""
        p = self.p
        xs, ys, yaws = arc_poses(v, w, duration)
        return float(footprint_clearance(obstacles, xs, ys, yaws, p["footprint_offset"], p["robot_radius"]).min())

    def motion_is_safe(self, v, w, duration, obstacles):
        """Does (v, w) for duration keep the footprint out of the safety margin?"""
        return self.motion_clearance(v, w, duration, obstacles) >= self._floor(obstacles)

    def roomier_straight_way(self, distance, obstacles):
        """+1 (ahead) or -1 (back): whichever straight run of distance (m) leaves the footprint
        farther from the scan points; ahead when they tie."""
        p = self.p
        ahead, back = (footprint_clearance(obstacles, way * distance, 0.0, 0.0, p["footprint_offset"],
                                           p["robot_radius"]) for way in (1.0, -1.0))
        return 1.0 if ahead >= back else -1.0

    def turn_is_safe(self, angle, obstacles):
        """Can the robot turn on the spot by angle (rad, signed), braking from its speed first?

        It coasts v^2 / (2 a) before it stands, then the footprint swings
        through angle and a little beyond, while it brakes the turn.
        """
        p = self.p
        v = self.command[0]
        coast = math.copysign(v * v / (2.0 * p["acc_lim_x"]), v)
        sweep = abs(angle) + TURN_OVERSHOOT
        yaws = math.copysign(1.0, angle) * np.linspace(0.0, sweep, int(math.ceil(sweep / TURN_STEP)) + 1)
        clearance = footprint_clearance(obstacles, np.full(yaws.shape, coast), np.zeros(yaws.shape), yaws,
                                        p["footprint_offset"], p["robot_radius"])
        return bool(clearance.min() >= self._floor(obstacles))

    # Behaviours ---------------------------------------------------------

    def _turn_command(self, angle, dt):
        """Turn on the spot by angle: the fastest rate that still stops in time (w^2 = 2 a angle)."""
        p = self.p
        w = min(p["max_vel_theta"], 0.8 * math.sqrt(2.0 * p["acc_lim_theta"] * abs(angle)))
        w = math.copysign(max(w, p["min_in_place_vel_theta"]), angle)
        last_w = self.command[1]
        step = p["acc_lim_theta"] * dt
        self.command = (0.0, min(max(w, last_w - step), last_w + step))
        return self.command

    def _rotate_to_goal(self, error, obstacles, dt):
        p = self.p
        if abs(error) < 0.5 * p["yaw_goal_tolerance"]:
            self.command = (0.0, 0.0)
            return 0.0, 0.0, ARRIVED
        # The short way round, or the long way if the short one swings the footprint into a wall.
        for angle in (error, error - math.copysign(2.0 * math.pi, error)):
            if self.turn_is_safe(angle, obstacles):
                v, w = self._turn_command(angle, dt)
                return v, w, ROTATING
        self.command = (0.0, 0.0)
        if abs(error) < p["yaw_goal_tolerance"]:
            return 0.0, 0.0, ARRIVED   # a wall too close to turn: within tolerance is good enough
        return 0.0, 0.0, BLOCKED

    def dynamic_window(self, dt):
        """(vs, ws) sample grids of the speeds reachable within dt of the last command."""
        p = self.p
        last_v, last_w = self.command
        v_low = max(p["min_vel_x"], last_v - p["acc_lim_x"] * dt)
        v_high = min(p["max_vel_x"], last_v + p["acc_lim_x"] * dt)
        w_low = max(-p["max_vel_theta"], last_w - p["acc_lim_theta"] * dt)
        w_high = min(p["max_vel_theta"], last_w + p["acc_lim_theta"] * dt)
        vs = np.linspace(v_low, v_high, p["vx_samples"])
        ws = np.linspace(w_low, w_high, p["vth_samples"])
        # Standing on the wheels' axle and driving straight are always worth a try.
        if v_low < 0.0 < v_high:
            vs = np.append(vs, 0.0)
        if w_low < 0.0 < w_high:
            ws = np.append(ws, 0.0)
        vs, ws = np.meshgrid(vs, ws)
        return vs.ravel(), ws.ravel()

    def local_path(self, pose, obstacles):
        """The plan ahead in the robot frame, each point pushed out of the scan points' way.

        A point whose footprint (centred behind it, facing along the path)
        would come within the safety margin plus ``path_margin`` of a scan
        point moves straight away from that point by what is missing.
        """
        p = self.p
        end = min(self.progress + SEARCH_WINDOW, self.path.length)
        s = np.append(np.arange(self.progress, end, LOCAL_SPACING), end)
        px, py = self.path.at(s)
        c, si = math.cos(pose[2]), math.sin(pose[2])
        lx = c * (px - pose[0]) + si * (py - pose[1])
        ly = -si * (px - pose[0]) + c * (py - pose[1])
        if len(obstacles) and len(s) > 1:
            heading = np.arctan2(np.gradient(ly), np.gradient(lx))
            cx = lx + p["footprint_offset"] * np.cos(heading)
            cy = ly + p["footprint_offset"] * np.sin(heading)
            dx = cx[:, None] - obstacles[None, :, 0]
            dy = cy[:, None] - obstacles[None, :, 1]
            d = np.hypot(dx, dy)
            nearest = d.argmin(axis=1)
            rows = np.arange(len(s))
            d_min = np.maximum(d[rows, nearest], 1e-6)
            push = np.maximum(p["robot_radius"] + p["safety_margin"] + p["path_margin"] - d_min, 0.0)
            bx = cx + push * dx[rows, nearest] / d_min
            by = cy + push * dy[rows, nearest] / d_min
            # In a passage too narrow for the margin a push only moves the point nearer the other
            # side: a point keeps its place unless moving gains clearance.
            gained = np.hypot(bx[:, None] - obstacles[None, :, 0], by[:, None] - obstacles[None, :, 1]).min(axis=1) > d_min
            lx = np.where(gained, lx + bx - cx, lx)
            ly = np.where(gained, ly + by - cy, ly)
        return Path(np.stack([lx, ly], axis=1))

    def score(self, local, ends, clearance):
        """Cost of trajectories ending at robot-frame poses ends = (x, y, yaw) with smallest clearance."""
        p = self.p
        ex, ey, eyaw = ends
        end_s, end_d = local.closest(ex, ey, 0.0, END_SEARCH)
        cx, cy = local.at(end_s + p["lookahead"])
        wanted = np.arctan2(cy - ey, cx - ex)
        # Right at the path's end the direction to it means nothing.
        near_end = np.hypot(cx - ex, cy - ey) < 0.5 * p["xy_goal_tolerance"]
        heading_error = np.where(near_end, 0.0, np.abs(np.arctan2(np.sin(wanted - eyaw), np.cos(wanted - eyaw))))
        obstacle = inflation_cost(clearance, p["local_inflation_radius"], p["local_cost_scaling_factor"],
                                  p["robot_radius"])
        return (-end_s + p["path_distance_bias"] * end_d + p["heading_bias"] * heading_error
                + p["occdist_scale"] * obstacle)

    def _follow(self, pose, obstacles, dt):
        p = self.p
        x, y, _ = pose
        self.progress = float(self.path.closest(x, y, self.progress, self.progress + SEARCH_WINDOW)[0][0])
        local = self.local_path(pose, obstacles)
        if not self.turning:
            self.turn_lookahead = p["lookahead"]
        cx, cy = local.at(min(self.turn_lookahead, local.length))
        alpha = math.atan2(float(cy), float(cx))
        # Hysteresis: once turning on the spot, turn until the carrot is nearly ahead.
        limit = p["rotate_done_angle"] if self.turning else p["rotate_to_path_angle"]
        self.turning = abs(alpha) > limit and self.turn_is_safe(alpha, obstacles)
        if self.turning:
            v, w = self._turn_command(alpha, dt)
            return v, w, FOLLOWING

        vs, ws = self.dynamic_window(dt)
        xs, ys, yaws = arc_poses(vs, ws, p["sim_time"])
        clearance = footprint_clearance(obstacles, xs, ys, yaws, p["footprint_offset"], p["robot_radius"])
        # Each trajectory counts up to where it would first come within the margin...
        inside = clearance < self._floor(obstacles)
        clear_steps = np.where(inside.any(axis=1), inside.argmax(axis=1), inside.shape[1])
        # ...and is admissible if, after one more cycle at it, the robot can brake before that.
        needed = dt + np.maximum(np.abs(vs) / p["acc_lim_x"], np.abs(ws) / p["acc_lim_theta"]) + SIM_STEP
        admissible = clear_steps * SIM_STEP >= needed
        last = np.maximum(clear_steps - 1, 0)
        rows = np.arange(len(vs))
        ends = (np.where(clear_steps > 0, xs[rows, last], 0.0), np.where(clear_steps > 0, ys[rows, last], 0.0),
                np.where(clear_steps > 0, yaws[rows, last], 0.0))
        counted = np.arange(clearance.shape[1])[None, :] < np.maximum(clear_steps, 1)[:, None]
        smallest = np.where(counted, clearance, np.inf).min(axis=1)
        costs = np.where(admissible, self.score(local, ends, smallest), np.inf)
        best = int(np.argmin(costs))
        if not admissible[best] or (abs(vs[best]) < STALL_SPEED and abs(ws[best]) < STALL_TURN):
            # Nothing gets anywhere, typically having cut a corner and now facing the wall end:
            # turning on the spot to face the path right ahead (or else the carrot) may still.
            for lookahead in (STALL_LOOKAHEAD, p["lookahead"]):
                tx, ty = local.at(min(lookahead, local.length))
                angle = math.atan2(float(ty), float(tx))
                if abs(angle) > p["rotate_done_angle"] and self.turn_is_safe(angle, obstacles):
                    self.turning = True
                    self.turn_lookahead = lookahead
                    v, w = self._turn_command(angle, dt)
                    return v, w, FOLLOWING
            self.command = (0.0, 0.0)
            return 0.0, 0.0, BLOCKED
        self.command = (float(vs[best]), float(ws[best]))
        return self.command[0], self.command[1], FOLLOWING
