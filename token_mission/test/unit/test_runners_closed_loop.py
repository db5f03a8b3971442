"""WallFollowerRunner in closed loop on labyrinth_sim's Robot and Lidar in a real lab map."""
import math
import os

import pytest

from labyrinth_sim import lidar as lidar_module
from labyrinth_sim.lidar import Lidar
from labyrinth_sim.robot import OdometryDrift, Robot
from labyrinth_sim.world_loaders import load_world
from token_detector.percepts import percepts_from_scan
from token_inspector.runners import WallFollowerRunner


LAB_MAP = os.path.join(os.path.dirname(__file__), "..", "..", "..", "maps", "lab", "5token_full",
                       "saved-map.yaml")


TOKEN_4 = (0.746, -0.163)


def drive_wall_follower_runner(world, pose, goal, duration=60.0, control_period=0.1):
    """Closed loop as the inspector runs it: (bumps, final pose); stops on the goal (5 cm)."""
    robot = Robot(world, pose=pose, drift=OdometryDrift.perfect())
    lidar = Lidar(world, seed=0)
    runner = WallFollowerRunner()
    runner.start(goal)
    next_scan = 0.0
    while robot.time < duration and math.hypot(robot.pose[0] - goal[0], robot.pose[1] - goal[1]) > 0.05:
        if robot.time >= next_scan - 1e-9:
            ranges = lidar.scan(robot.pose)
            next_scan += 1.0 / lidar_module.SCAN_RATE
        percepts = percepts_from_scan(ranges, lidar_module.ANGLE_MIN, lidar_module.ANGLE_INCREMENT,
                                      lidar_module.RANGE_MIN, lidar_module.RANGE_MAX, pose=robot.pose)
        robot.command(*runner.step(percepts))
        robot.step(control_period)
    return robot.bumps, robot.pose


@pytest.mark.parametrize("pose", [
    # Recorded when the simulator placed the map's walls half a cell (2.5 cm) up and right of
    # where gmapping saw them: moved with the walls, so they stand as near to them as then.
    (0.510, -0.265, -2.857),   # where the 5token_full run pressed into the wall for 1128 steps
    (0.319, -0.271, -1.080),
    (0.136, -0.274, -2.364),
    (0.689, 0.414, 0.230),
])
def test_wall_follower_runner_from_beside_a_wall_reaches_the_token_without_contact(pose):
    # Starts 1-3 cm from a wall, as after a move_base abort: turning on the spot towards the goal,
    # or the wall law's turn, swung the footprint into the wall until the recovery time ran out.
    bumps, end = drive_wall_follower_runner(load_world(LAB_MAP), pose, TOKEN_4)
    assert bumps == 0
    assert math.hypot(end[0] - TOKEN_4[0], end[1] - TOKEN_4[1]) <= 0.05
