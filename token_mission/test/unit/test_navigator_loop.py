"""Closed loop in the simulator's worlds: random goals, perfect localization."""
import math

import numpy as np

from grid_navigation.navigator import SUCCEEDED, Navigator
from grid_navigation.planar import normalize_angle
from labyrinth_sim.lidar import Lidar
from labyrinth_sim.robot import OdometryDrift, Robot
from token_mission import navigator_loop

from test_global_planner_on_worlds import random_goals


def run_goals(world, data, origin, count, seed):
    nav = Navigator()
    nav.set_map(data, 0.05, origin)
    robot = Robot(world, drift=OdometryDrift.perfect())
    lidar = Lidar(world, seed=seed)
    rng = np.random.RandomState(seed)
    for x, y in random_goals(world, count, seed):
        yaw = rng.uniform(-math.pi, math.pi)
        outcome = navigator_loop.drive_to(nav, robot, lidar, (x, y, yaw))
        where = "goal (%.2f, %.2f, %.2f): %s %s" % (x, y, yaw, outcome.state, nav.message)
        assert outcome.state == SUCCEEDED, where
        assert outcome.bumps == 0, where
        assert math.hypot(robot.pose[0] - x, robot.pose[1] - y) < 0.05, where
        assert abs(normalize_angle(robot.pose[2] - yaw)) < math.radians(10), where


def test_small_world_many_goals(small):
    run_goals(*small, count=20, seed=1)


def test_lab_world_goals(lab):
    run_goals(*lab, count=5, seed=2)


def test_a_wall_the_map_lost_is_driven_round_now_and_planned_round_later(lab):
    # Phase 1's lab map once lost 50 cm of the wall at y = 0.6 above the bottom corridor
    # (beams that only grazed it cleared it); here 70 cm of it are cut out. The plan through
    # the gap fails on the real wall; the robot must find the way round (10.9 m), and later
    # goals must not try the gap again.
    world, data, origin = lab
    holed = data.copy()
    rows = slice(int((0.5 - origin[1]) / 0.05), int((0.7 - origin[1]) / 0.05) + 1)
    holed[rows, int((1.25 - origin[0]) / 0.05):int((1.95 - origin[0]) / 0.05) + 1] = 0
    nav = Navigator()
    nav.set_map(holed, 0.05, origin)
    below, above = (1.6, 0.3, math.pi), (1.6, 0.9, 0.0)
    assert nav.make_plan(below, above)[1] < 1.0
    robot = Robot(world, drift=OdometryDrift.perfect(), pose=below)
    lidar = Lidar(world, seed=3)
    outcome = navigator_loop.drive_to(nav, robot, lidar, above)
    assert outcome.state == SUCCEEDED and outcome.bumps == 0, nav.message
    outcome = navigator_loop.drive_to(nav, robot, lidar, below)
    assert outcome.state == SUCCEEDED and outcome.bumps == 0, nav.message
    nav.set_goal(above, robot.pose, robot.time)
    assert nav.plan_length > 5.0
