"""Goal state machine of a move_base-like navigator, without ROS (phase 1's in-process search driver).

A goal goes through

    ACTIVE --(at the goal pose)--> SUCCEEDED
    ACTIVE --(see reasons below)--> ABORTED
    ACTIVE --(cancel)--> PREEMPTED

and is aborted, with a reason, when it lies outside the map or in a wall
(right away), when no path reaches it (right away, or after the recoveries
if the robot is already on its way), when the robot stays stuck after every
recovery, or when it takes longer than ``goal_timeout``.

While ACTIVE the navigator replans every ``planner_period`` seconds and when
the robot strays from the plan. When the controller reports BLOCKED for
``controller_patience`` seconds, or the robot makes no progress for
``oscillation_timeout`` seconds, the scan points that are not walls of the
map are added to the costmap and the path is replanned around them; if that
does not help either, the recoveries run in turn (rotate, back off), each
followed by a replan.

Marked obstacles stay for later goals, as in move_base's obstacle layer: a
wall that the map lost (a SLAM map can lose a stretch of a thin wall) is
there for good, and planning every later goal through the gap again would
fail the same way. They are cleared, and the goal planned on
the map alone (move_base's clear_costmap recovery), when they cover the
goal, or when a new goal's first plan fails with them: marks made from a
poor pose estimate must not fail every goal after them.
"""

import math

import numpy as np

from grid_navigation import costmap as costmap_module
from grid_navigation import global_planner
from grid_navigation.dynamic_window import ARRIVED, BLOCKED, DynamicWindowController
from grid_navigation.global_planner import PlanningError, make_plan
from grid_navigation.planar import transform_points
from grid_navigation.recovery import BackOffRecovery, RotateRecovery

IDLE = "idle"
ACTIVE = "active"
SUCCEEDED = "succeeded"
ABORTED = "aborted"
PREEMPTED = "preempted"

REASON_GOAL_OUTSIDE_MAP = "goal_outside_map"
REASON_GOAL_IN_WALL = "goal_in_wall"
REASON_NO_PATH = "no_path"
REASON_STUCK = "stuck"
REASON_TIMEOUT = "timeout"
REASON_NO_MAP = "no_map"

# Planner failures that no driving around can fix, and how a goal reports them.
GOAL_FAILURES = {global_planner.REASON_OUTSIDE_MAP: REASON_GOAL_OUTSIDE_MAP,
                 global_planner.REASON_IN_OBSTACLE: REASON_GOAL_IN_WALL,
                 REASON_NO_MAP: REASON_NO_MAP}

# Failures of a goal's first plan that obstacles marked from scans may cause: a goal or start
# in a marked cell, or marks that close every way (a goal in a marked cell, at any replan).
MARKS_MAY_CAUSE = (global_planner.REASON_IN_OBSTACLE, global_planner.REASON_NO_PATH,
                   global_planner.REASON_START_BLOCKED)

DEFAULTS = {
    "inscribed_radius": 0.105,       # m, Burger
    "inflation_radius": 0.5,         # global_costmap/inflation_radius
    "cost_scaling_factor": 80.0,     # global_costmap/cost_scaling_factor
    "cost_factor": 3.0,              # how much inflation cost lengthens a step
    "path_clearance": 0.02,          # m beyond the inscribed radius the plan keeps round wall ends
    "planner_period": 2.0,           # s between replans (1 / planner_frequency)
    "max_path_deviation": 0.3,       # m off the plan before replanning at once
    "controller_patience": 3.0,      # s blocked before replanning around the scan
    "goal_timeout": 300.0,           # s; 0 disables
    "oscillation_timeout": 10.0,     # s without moving oscillation_distance counts as blocked
    "oscillation_distance": 0.1,     # m
    "obstacle_min_wall_distance": 0.1,  # m; scan points nearer the map's walls are those walls
    "obstacle_range": 1.5,           # m; farther scan points are not marked
}

PROGRESS_RESET = 0.3   # m travelled after a recovery before the recoveries start over


def to_current_base_frame(points, scan_pose, pose):
    """Points in the base frame at map pose scan_pose, moved into the base frame at pose."""
    placed = transform_points(scan_pose, points)
    dx, dy = placed[:, 0] - pose[0], placed[:, 1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=1)


class Navigator(object):
    """Plans and drives to one goal at a time; plain data in, (v, w) out."""

    def __init__(self, controller_params=None, **params):
        unknown = set(params) - set(DEFAULTS)
        if unknown:
            raise ValueError("unknown navigator parameters: %s" % ", ".join(sorted(unknown)))
        self.p = dict(DEFAULTS, **params)
        self.controller = DynamicWindowController(**(controller_params or {}))
        self.static_obstacles = None
        self.static_costmap = None   # the map's own, kept: marks come and go on top of it
        self.costmap = None
        self.map_resolution = None
        self.map_origin = None
        self._marked = None      # static obstacles plus those marked from scans, or None
        self._planned_at = None  # when the last plan was made, until the next update
        self.state = IDLE
        self.reason = ""
        self.message = ""
        self.goal = None
        self.plan = []
        self.plan_length = 0.0

    # Map and planning -------------------------------------------------

    def set_map(self, occupancy, resolution, origin):
        """Take a map (OccupancyGrid values, row 0 at the bottom)."""
        self.map_resolution = float(resolution)
        self.static_obstacles, self.map_origin = costmap_module.crop_to_free(
            costmap_module.obstacle_cells(occupancy), self.map_resolution, origin, self.p["inflation_radius"])
        self.static_costmap = self._inflate(self.static_obstacles)
        self.costmap = self.static_costmap
        self._marked = None

    def _inflate(self, obstacles):
        return costmap_module.inflate(obstacles, self.map_resolution, self.map_origin,
                                      inscribed_radius=self.p["inscribed_radius"],
                                      inflation_radius=self.p["inflation_radius"],
                                      cost_scaling_factor=self.p["cost_scaling_factor"])

    def make_plan(self, start, goal):
        """(path, length) on the current costmap; raises PlanningError."""
        if self.costmap is None:
            raise PlanningError(REASON_NO_MAP, "no map received yet")
        return make_plan(self.costmap, start, goal, cost_factor=self.p["cost_factor"],
                         inscribed_radius=self.p["inscribed_radius"],
                         path_clearance=self.p["path_clearance"])

    def mark_scan_obstacles(self, pose, obstacles):
        """Add scan points that are not the map's walls to the costmap."""
        if not len(obstacles):
            return
        near = np.hypot(obstacles[:, 0], obstacles[:, 1]) <= self.p["obstacle_range"]
        placed = transform_points(pose, obstacles[near])
        rows, cols = self.costmap.world_to_cells(placed[:, 0], placed[:, 1])
        height, width = self.static_obstacles.shape
        inside = (rows >= 0) & (rows < height) & (cols >= 0) & (cols < width)
        rows, cols = rows[inside], cols[inside]
        static_distance = self.static_costmap.distance[rows, cols]
        new = static_distance > self.p["obstacle_min_wall_distance"]
        if not new.any():
            return
        obstacles_grid = self.static_obstacles.copy() if self._marked is None else self._marked
        obstacles_grid[rows[new], cols[new]] = True
        self._marked = obstacles_grid
        self.costmap = self._inflate(obstacles_grid)

    def clear_marks(self):
        """Forget the obstacles marked from scans: the costmap is the map's again."""
        if self._marked is not None:
            self._marked = None
            self.costmap = self.static_costmap

    # Goals --------------------------------------------------------------

    def set_goal(self, goal, pose, now):
        """Start driving to goal (x, y, yaw) from pose; returns the new state."""
        self.controller.reset()
        self.goal = tuple(goal)
        self.start_time = now
        self.blocked_since = None
        self.progress_pose, self.progress_time = pose, now
        self.replanned_around = False
        self.recoveries = []
        self.recovery = None
        self.last_recovery_pose = None
        self.state = ACTIVE
        self.recoveries = self._new_recoveries()
        self._replan(pose, now, first=True)
        return self.state

    def _new_recoveries(self):
        return [RotateRecovery(self.controller), BackOffRecovery(self.controller)]

    def cancel(self):
        """Preempt the goal; the robot stops."""
        if self.state == ACTIVE:
            self._finish(PREEMPTED, "", "goal cancelled")

    def _finish(self, state, reason, message):
        self.state = state
        self.reason = reason
        self.message = message
        self.controller.reset()

    def _replan(self, pose, now, first=False):
        """Plan from pose; False if that failed.

        A bad goal aborts at once. So does any failure of the first plan, as
        move_base would after planner_patience: nothing has changed since
        the goal arrived. Later, a failure is left to the recoveries.
        """
        self.last_plan_time = self._planned_at = now
        try:
            path, length = self.make_plan(pose, self.goal)
        except PlanningError as error:
            if self._marked is not None and (error.reason == global_planner.REASON_IN_OBSTACLE or
                                             first and error.reason in MARKS_MAY_CAUSE):
                self.clear_marks()
                return self._replan(pose, now, first)
            if first or error.reason in GOAL_FAILURES:
                self._finish(ABORTED, GOAL_FAILURES.get(error.reason, REASON_NO_PATH), str(error))
            return False
        self.plan, self.plan_length = path, length
        self.controller.set_path(path, self.goal)
        return True

    def update(self, pose, obstacles, now, dt, scan_pose=None):
        """(v, w) for this cycle; pose in the map frame, obstacles (N, 2) in the base frame.

        scan_pose, when known, is the robot's map pose when the scan was
        taken; the points are then moved to where they are now. A 5 Hz scan
        is up to 0.2 s old: turning at full rate, the robot has turned half a
        radian since, which would put a wall end 7 cm off.
        """
        if self.state != ACTIVE:
            return 0.0, 0.0
        if self._planned_at is not None:
            # The robot stood while the last plan was made: a plan of the lab's 2 cm map took
            # 1-2 s (20 s on a busy machine), 6-120 s of a 6x simulation. Counted as driving time,
            # every update replanned, or found no progress, and the robot stood for minutes.
            lost = max(now - self._planned_at - dt, 0.0)
            self.last_plan_time += lost
            self.progress_time += lost
            self._planned_at = None
        if scan_pose is not None and len(obstacles):
            obstacles = to_current_base_frame(obstacles, scan_pose, pose)
        if self.p["goal_timeout"] > 0 and now - self.start_time > self.p["goal_timeout"]:
            self._finish(ABORTED, REASON_TIMEOUT, "goal not reached within %.0f s" % self.p["goal_timeout"])
            return 0.0, 0.0
        if self.recovery is not None:
            command = self.recovery.step(pose, obstacles)
            if command is not None:
                return command
            self.recovery = None
            self.blocked_since = None
            self.last_recovery_pose = pose
            if not self._replan(pose, now):
                return self._next_recovery(pose, obstacles, now, "no path after recovery")
        if self.last_recovery_pose is not None and math.hypot(
                pose[0] - self.last_recovery_pose[0], pose[1] - self.last_recovery_pose[1]) > PROGRESS_RESET:
            # Going well again: should it get stuck later, start over with the recoveries.
            self.last_recovery_pose = None
            self.recoveries = self._new_recoveries()
            self.replanned_around = False
        if not self.controller.xy_reached and (
                now - self.last_plan_time >= self.p["planner_period"]
                or self.controller.distance_from_path(pose) > self.p["max_path_deviation"]):
            if not self._replan(pose, now):
                if self.state != ACTIVE:
                    return 0.0, 0.0
                return self._next_recovery(pose, obstacles, now, "no path from the current pose")
        v, w, state = self.controller.compute(pose, obstacles, dt)
        if state == ARRIVED:
            self._finish(SUCCEEDED, "", "goal reached")
            return 0.0, 0.0
        if math.hypot(pose[0] - self.progress_pose[0], pose[1] - self.progress_pose[1]) \
                > self.p["oscillation_distance"] or self.controller.xy_reached:
            self.progress_pose, self.progress_time = pose, now
        elif now - self.progress_time > self.p["oscillation_timeout"]:
            # Turning back and forth without getting anywhere is being blocked too.
            self.progress_pose, self.progress_time = pose, now
            if self._replan_around(pose, obstacles, now):
                return 0.0, 0.0
            return self._next_recovery(pose, obstacles, now, "no progress")
        if state != BLOCKED:
            self.blocked_since = None
            return v, w
        if self.blocked_since is None:
            self.blocked_since = now
        if now - self.blocked_since < self.p["controller_patience"]:
            return 0.0, 0.0
        self.blocked_since = None
        if self._replan_around(pose, obstacles, now):
            return 0.0, 0.0
        return self._next_recovery(pose, obstacles, now, "blocked")

    def _replan_around(self, pose, obstacles, now):
        """Once per stretch of progress: mark the scan's obstacles and replan; False if not done."""
        if self.replanned_around:
            return False
        self.replanned_around = True
        self.mark_scan_obstacles(pose, obstacles)
        return self._replan(pose, now)

    def _next_recovery(self, pose, obstacles, now, why):
        if self.state != ACTIVE:
            return 0.0, 0.0
        if not self.recoveries:
            self._finish(ABORTED, REASON_STUCK, "stuck (%s) after all recoveries" % why)
            return 0.0, 0.0
        self.recovery = self.recoveries.pop(0)
        self.controller.command = (0.0, 0.0)
        return 0.0, 0.0

