#!/usr/bin/env python3
"""Record the bag replay fixture: camera and Pixy while driving over a token.

Runs labyrinth_sim's Simulation (plain Python, no ROS master) in the small
world with the robot started 0.65 m short of token 0, turned 7 degrees off
the straight line so the token sits off the image axis, and drives straight
over it at full speed. The camera frames and Pixy messages are written to a
ROS 1 bag exactly as the simulator node would publish them (zero Pixy stamp
for an empty message), plus one truncated camera frame, so replays exercise
the corrupt-frame path too.

Next to the bag goes the ground truth as JSON: the true tokens, and for
every camera frame and every Pixy message the true robot pose, the tokens
the camera sees whole and the tokens under the Pixy's view.

    python3 token_mission/scripts/make_detection_bag.py [OUT_DIR]

Deterministic (fixed seed): rerunning it reproduces the committed fixture.
"""

import argparse
import json
import math
import os

import rosbag
import rospkg
import rospy

from labyrinth_sim.camera_model import IMAGE_HEIGHT, IMAGE_WIDTH, CameraModel
from labyrinth_sim.pixy import PixyModel, rectangle_corners
from labyrinth_sim.sensor_messages import camera_message, pixy_message
from labyrinth_sim.simulation import Simulation
from labyrinth_sim.world_loaders import load_world

NAME = "detection_drive"
CAMERA_TOPIC = "/raspicam_node/image/compressed"
PIXY_TOPIC = "/my_pixy/block_data"
START = (0.42, 0.85, math.pi / 2.0 - 0.12)   # token 0 of small.yaml is at (0.5, 1.5)
DURATION = 3.5     # s: the Pixy leaves the token at ~2.95 s, then the debounce runs out
SPEED = 0.22       # m/s
SEED = 7
CORRUPT_AFTER = 1.0   # s: the truncated copy of the frame at this time follows it


def robot_frame(pose, points):
    """World floor points (N, 2) in the robot frame, as (N, 3) with z = 0."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return [(c * (px - x) + s * (py - y), -s * (px - x) + c * (py - y), 0.0)
            for px, py in points]


def tokens_in_view(camera, pose, tokens):
    """Names of the tokens whose four corners all lie inside the image."""
    names = []
    for token in tokens:
        corners = rectangle_corners(token.x, token.y, token.size / 2.0, token.size / 2.0,
                                    token.yaw)
        u, v = camera.project(robot_frame(pose, corners))
        inside = (u >= 0) & (u < IMAGE_WIDTH) & (v >= 0) & (v < IMAGE_HEIGHT)
        if inside.all():
            names.append(token.name)
    return names


def tokens_under_pixy(pixy, pose, tokens):
    """Names of the tokens overlapping the Pixy's view, ignoring the driver's empty messages."""
    return [token.name for token in tokens if pixy.observe(pose, [token])]


def record(out_dir):
    sim_dir = rospkg.RosPack().get_path("labyrinth_sim")
    grid = os.path.join(rospkg.RosPack().get_path("token_detector"), "config",
                        "camera_grid_410x308.csv")
    world = load_world(os.path.join(sim_dir, "worlds", "small.yaml"), start=START)
    sim = Simulation(world, grid, seed=SEED, sensors=("camera", "pixy"))
    # The same calibration the renderer uses: tells which tokens the frame shows whole.
    camera = CameraModel.from_grid_csv(grid)
    pixy = PixyModel()
    truth = {"world": "labyrinth_sim/worlds/small.yaml", "start": list(START), "seed": SEED,
             "tokens": [{"name": t.name, "x": t.x, "y": t.y, "size": t.size} for t in world.tokens],
             "camera_topic": CAMERA_TOPIC, "pixy_topic": PIXY_TOPIC,
             "camera": [], "corrupt_camera_stamps": [], "pixy": []}
    bag_path = os.path.join(out_dir, NAME + ".bag")
    with rosbag.Bag(bag_path, "w") as bag:
        while sim.time < DURATION:
            sim.command(SPEED, 0.0)
            for reading in sim.step():
                stamp = rospy.Time.from_sec(reading.stamp)
                pose = [round(value, 6) for value in sim.robot.pose]
                if reading.kind == "camera":
                    bag.write(CAMERA_TOPIC, camera_message(stamp, reading.data), stamp)
                    truth["camera"].append({"stamp": stamp.to_sec(), "pose": pose,
                                            "in_view": tokens_in_view(camera, pose, world.tokens)})
                    if not truth["corrupt_camera_stamps"] and reading.stamp >= CORRUPT_AFTER:
                        # What a dropped Wi-Fi packet leaves: the first half of a frame.
                        corrupt_stamp = rospy.Time.from_sec(reading.stamp + 0.05)
                        bag.write(CAMERA_TOPIC, camera_message(
                            corrupt_stamp, reading.data[:len(reading.data) // 2]), corrupt_stamp)
                        truth["corrupt_camera_stamps"].append(corrupt_stamp.to_sec())
                elif reading.kind == "pixy":
                    bag.write(PIXY_TOPIC, pixy_message(stamp, reading.data), stamp)
                    truth["pixy"].append({"stamp": stamp.to_sec(), "pose": pose,
                                          "empty": not reading.data,
                                          "under": tokens_under_pixy(pixy, pose, world.tokens)})
    truth_path = os.path.join(out_dir, NAME + ".json")
    with open(truth_path, "w") as stream:
        json.dump(truth, stream, indent=1)
        stream.write("\n")
    return bag_path, truth_path


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out_dir", nargs="?", default=os.path.join(
        rospkg.RosPack().get_path("token_detector"), "test", "fixtures"))
    args = parser.parse_args()
    if not os.path.isdir(args.out_dir):
        os.makedirs(args.out_dir)
    for path in record(args.out_dir):
        print("%s: %d bytes" % (path, os.path.getsize(path)))


if __name__ == "__main__":
    main()
