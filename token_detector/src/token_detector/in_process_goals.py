"""RevisitSighting's GoalClient that drives in this node: grid_navigation's Navigator.

grid_navigation's planner and local controller run in the detector's
control loop, on the SLAM map, and ``drive`` returns their command. It is
the default driver of phase 1's search: with the real move_base beside
gmapping (MoveBaseGoals) the lab search took 1247 s of sim time, or ran out
of time giving up sightings in the labyrinth's left part, where this one
took 921 s (README, "Phase 1's search driver").

The navigator sees the scan and, where the LiDAR is blind (BLIND_RANGE), the
map's walls. max_speed caps its forward speed (the Burger's 0.22 m/s, as
move_base drives in phase 2); control_period is its time step when it
(re)starts.

A plan stalls the control loop: the step that planned stops the robot, its
percepts being that much older, and the gap after it is no break. Before,
at 4x on a loaded machine, each plan's gap (2-3 s of sim time) sent the goal
afresh, which planned again: the robot drove in 0.5 s jerks, each on a
command the OpenCR kept for its 0.5 s timeout, and came within 1 cm of a
wall end. A break of other behaviours of at most resume_after seconds goes
on with the plan; after a longer one the goal is planned afresh, on the
latest map.

The navigator runs in the control loop, which at the simulator's 6x must
take under 17 ms a step, while the camera and the Pixy share the node:
move_base's 12 x 15 rollouts took 10 ms a step in the median and 43 ms in
the 90th percentile on the lab map, 6 x 9 take 2.5 and 9 ms (vx_samples,
vth_samples), with the same path. A replan costs 0.1-0.3 s, and the SLAM
map hardly changes once mapped, so it replans every planner_period seconds
(move_base's 2 s would be a replan every third of a second at 6x) and
whenever the robot strays from the plan.
"""

import math

import numpy as np

from grid_navigation.costmap import LETHAL
from grid_navigation.navigator import ACTIVE, SUCCEEDED, Navigator
from grid_navigation.planar import compose

from token_detector.behaviours import GOAL_ACTIVE, GOAL_FAILED, GOAL_REACHED
from token_detector.percepts import BASE_SCAN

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


class InProcessGoals(object):
    """GoalClient over a grid_navigation Navigator stepped by ``drive``."""

    def __init__(self, resume_after=0.5, max_speed=0.22, control_period=0.1, vx_samples=6, vth_samples=9,
                 planner_period=10.0):
        self.resume_after = float(resume_after)
        self.control_period = float(control_period)
        self.navigator = Navigator(
            controller_params={"max_vel_x": float(max_speed), "vx_samples": int(vx_samples),
                               "vth_samples": int(vth_samples)},
            planner_period=float(planner_period))
        self._map = None
        self._goal = None
        self._last_time = None
        self._planned = False      # the last step planned
        self._sent_now = False     # send() planned since the last step

    def available(self):
        return True

    def costmap_of(self, slam_map):
        if slam_map is not self._map:
            self._map = slam_map
            self.navigator.set_map(slam_map.data, slam_map.resolution, slam_map.origin)
        return self.navigator.costmap

    def send(self, goal, percepts):
        if (goal == self._goal and self.navigator.state == ACTIVE and self._last_time is not None
                and (percepts.time - self._last_time <= self.resume_after or self._planned)):
            return      # a short break: on with the plan
        self.costmap_of(percepts.map)
        self.navigator.set_goal(goal, percepts.pose, percepts.time)
        self._goal = goal
        self._last_time = None
        self._sent_now = True

    def state(self):
        if self.navigator.state == ACTIVE:
            return GOAL_ACTIVE
        return GOAL_REACHED if self.navigator.state == SUCCEEDED else GOAL_FAILED

    def cancel(self):
        """Nothing to stop: the navigator only drives through drive(), and send() resumes it."""

    def drive(self, percepts):
        now = percepts.time
        dt = self.control_period if self._last_time is None or self._planned else now - self._last_time
        self._last_time = now
        plan = self.navigator.plan
        pose = percepts.pose
        blind = blind_zone_walls(self.navigator.costmap, compose(pose, BASE_SCAN), percepts.scan_pose or pose)
        command = self.navigator.update(pose, np.vstack([percepts.obstacles, blind]), now, dt,
                                        percepts.scan_pose)
        self._planned = self.navigator.plan is not plan or self._sent_now
        self._sent_now = False
        return (0.0, 0.0) if self._planned or self.navigator.state != ACTIVE else command
