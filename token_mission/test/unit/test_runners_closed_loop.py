"""Phase 2's wall followers in closed loop on labyrinth_sim's Robot and Lidar: the WallFollowerRunner in a
real lab map, the WallLocalizer in a narrow corridor."""
import math
import os

import pytest
import yaml

from labyrinth_sim import lidar as lidar_module
from labyrinth_sim.lidar import Lidar
from labyrinth_sim.robot import OdometryDrift, Robot
from labyrinth_sim.world_loaders import load_world
from token_detector.percepts import percepts_from_scan
from token_detector.wall_following import WallFollowingParams
from token_inspector.localizer import LocalizationGate, WallLocalizer
from token_inspector.runners import WallFollowerRunner


LAB_MAP = os.path.join(os.path.dirname(__file__), "..", "..", "..", "maps", "lab", "5token_full",
                       "saved-map.yaml")


TOKEN_4 = (0.746, -0.163)
HEADON = os.path.join(os.path.dirname(__file__), "..", "worlds", "headon", "headon.yaml")
HEADON_CORRIDOR = (1.5, 4.0)    # its x range
LAB_WORLD = os.path.join(os.path.dirname(__file__), "..", "..", "..", "labyrinth_sim", "worlds", "lab.yaml")
INSPECTOR_PARAMS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "token_inspector", "param",
                                "inspector.yaml")


def drive(world, pose, step, done, duration, control_period=0.1):
    """Closed loop as the inspector runs it: step(percepts) -> command until done(robot) or duration
    s; the robot."""
    robot = Robot(world, pose=pose, drift=OdometryDrift.perfect())
    lidar = Lidar(world, seed=0)
    next_scan = 0.0
    while robot.time < duration and not done(robot):
        if robot.time >= next_scan - 1e-9:
            ranges = lidar.scan(robot.pose)
            next_scan += 1.0 / lidar_module.SCAN_RATE
        percepts = percepts_from_scan(ranges, lidar_module.ANGLE_MIN, lidar_module.ANGLE_INCREMENT,
                                      lidar_module.RANGE_MIN, lidar_module.RANGE_MAX, pose=robot.pose,
                                      time=robot.time)
        robot.command(*step(percepts))
        robot.step(control_period)
    return robot


def drive_wall_follower_runner(world, pose, goal, duration=60.0):
    """The runner towards goal: (bumps, final pose); stops on the goal (5 cm)."""
    runner = WallFollowerRunner()
    runner.start(goal)
    robot = drive(world, pose, runner.step,
                  lambda robot: math.hypot(robot.pose[0] - goal[0], robot.pose[1] - goal[1]) <= 0.05, duration)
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


def in_headon_corridor(pose):
    return HEADON_CORRIDOR[0] < pose[0] < HEADON_CORRIDOR[1]


@pytest.mark.parametrize("pose", [
    (3.589, 0.733, -2.293),    # a kidnapped start of bench_phase2.py: the robot spun there for 400 s
    (3.0, 0.75, 0.0),
    (2.5, 0.70, -1.0),
    (2.2, 0.72, -2.9),
])
def test_the_wall_localizer_leaves_a_corridor_narrower_than_twice_its_wall_distance(pose):
    # The headon world's corridor is 0.40 m wide, phase 2's wall distance 0.30 m.
    robot = drive(load_world(HEADON), pose, wall_localizer().step, lambda robot: not in_headon_corridor(robot.pose),
                  40.0)
    assert robot.bumps == 0
    assert not in_headon_corridor(robot.pose)


def wall_localizer():
    with open(INSPECTOR_PARAMS) as f:
        return WallLocalizer(LocalizationGate(), WallFollowingParams.from_dict(yaml.safe_load(f)["wall_following"]))


def test_the_wall_localizer_leaves_a_corner_with_walls_ahead_and_right():
    # Where a team robot of bench_team.py stood for 1500 s on the lab world: its left return ahead
    # and the right wall near were taken for a narrow corridor, its right turn cancelled.
    start = (5.815, 4.379, -0.278)
    robot = drive(load_world(LAB_WORLD), start, wall_localizer().step,
                  lambda robot: math.hypot(robot.pose[0] - start[0], robot.pose[1] - start[1]) > 0.5, 40.0)
    assert robot.bumps == 0
    assert math.hypot(robot.pose[0] - start[0], robot.pose[1] - start[1]) > 0.5


@pytest.mark.parametrize("start", [(3.87, 1.52, 0.0), (4.65, 1.47, 3.0), (4.4, 1.5, 3.1)])
def test_the_wall_localizer_takes_a_gap_narrower_than_twice_its_wall_distance(start):
    # Lab world: a corridor 0.56 m wide with a dead end west and a 0.55 m gap in its north wall.
    # Widening its circle round the gap's wall end to 0.30 m took the robot to the gap's far
    # side, where it turned back into the dead end, round and round (a benchmark run, 70 s, until
    # amcl settled on a look-alike of that loop; from these starts for 60 s of 60 before).
    robot = drive(load_world(LAB_WORLD), start, wall_localizer().step, lambda robot: robot.pose[1] > 1.95, 40.0)
    assert robot.bumps == 0
    assert robot.pose[1] > 1.95, "still in the corridor at %s" % (robot.pose,)
