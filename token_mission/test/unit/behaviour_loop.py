"""Closed-loop runs of the behaviours on labyrinth_sim's robot and LiDAR."""

import math
import os

import numpy as np

from grid_navigation.planar import compose, inverse
from labyrinth_sim.camera_model import CameraModel
from labyrinth_sim.camera_render import CameraRenderer, encode_jpeg
from labyrinth_sim.lidar import ANGLE_INCREMENT, ANGLE_MIN, RANGE_MIN, Lidar
from labyrinth_sim.pixy import PixyModel
from labyrinth_sim.robot import Robot
from labyrinth_sim.world_loaders import load_world

from token_detector.percepts import percepts_from_scan
from token_detector.pixy_detector import PixycamDetector, block_offset
from token_detector.raspicam_detector import GroundProjection, RaspicamDetector

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                      "labyrinth_sim", "worlds")

CONTROL_PERIOD = 0.2   # s: the LDS-01 scans at 5 Hz, so a new percept each 0.2 s


def world_path(name):
    return os.path.join(WORLDS, name + ".yaml")


class ClosedLoop(object):
    """A simulated Burger in a world, driven by a step(percepts) function.

    The map frame is the start pose (as in phase 1); its pose is the true
    pose seen from there, a stand-in for the SLAM pose.
    """

    def __init__(self, world_name, seed=0, dropout_rate=0.0, control_period=CONTROL_PERIOD):
        self.control_period = control_period
        self.world = load_world(world_path(world_name))
        self.robot = Robot(self.world)
        self.lidar = Lidar(self.world, dropout_rate=dropout_rate, seed=seed)
        self.map_from_world = inverse(self.world.start)
        self.path = [self.robot.pose]

    def map_pose(self):
        return compose(self.map_from_world, self.robot.pose)

    def percepts(self, **others):
        scan = self.lidar.scan(self.robot.pose)
        others.setdefault("time", self.robot.time)
        return percepts_from_scan(scan, ANGLE_MIN, ANGLE_INCREMENT, RANGE_MIN,
                                  pose=self.map_pose(), **others)

    def step(self, command):
        self.robot.command(*command)
        self.robot.step(self.control_period)
        self.path.append(self.robot.pose)

    def path_length(self):
        return sum(math.hypot(b[0] - a[0], b[1] - a[1])
                   for a, b in zip(self.path, self.path[1:]))


class MissionLoop(ClosedLoop):
    """ClosedLoop with the camera and the Pixy too, at the node's rates.

    The camera renders a JPEG each step and the detector reads it back;
    the Pixy model sends PIXY_MESSAGES_PER_STEP messages a step (50 Hz at a
    0.1 s step) with the driver's empty messages.
    """

    PIXY_MESSAGES_PER_STEP = 5

    def __init__(self, world_name, seed=0, control_period=0.1):
        ClosedLoop.__init__(self, world_name, seed=seed, control_period=control_period)
        grid = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "token_detector",
                            "config", "camera_grid_410x308.csv")
        self.renderer = CameraRenderer(CameraModel.from_grid_csv(grid), lighting=0.5,
                                       noise_std=3.0, seed=seed)
        self.detector = RaspicamDetector(GroundProjection.from_grid_csv(grid))
        self.pixy = PixyModel()
        self.pixy_detector = PixycamDetector()
        self.rng = np.random.RandomState(seed)

    def percepts(self, **others):
        detections = self.detector.detect_jpeg(
            encode_jpeg(self.renderer.render(self.world, self.robot.pose)))
        points = []
        for _ in range(self.PIXY_MESSAGES_PER_STEP):
            self.pixy_detector.update(self.pixy.read(self.robot.pose, self.world.tokens,
                                                     self.rng))
            if self.pixy_detector.last_block is not None:
                x, y = block_offset(self.pixy_detector.last_block)
                points.append(compose(self.map_pose(), (x, y, 0.0))[:2])
        return ClosedLoop.percepts(self, detections=detections or [],
                                   on_token=self.pixy_detector.on_token, pixy_points=points,
                                   **others)
