#!/usr/bin/env python3
"""bench_stuck: how long phase 2's wall localizer presses on a wall from starts beside one.

Runs the wall localizer's behaviour list (phase 2's left-wall following, token_inspector's
wall distances) in labyrinth_sim's Simulation, with and without Unstick first, from random
free starts within --gap of a wall: control at 10 Hz on the latest scan and the true pose
(no amcl), the previous command in the percepts as the nodes give it. Prints per list and
world the starts that pressed longer than --press s, the longest press (a run of bump ticks
without a 0.2 s break) and the bump ticks of the worst starts.

    python3 token_mission/scripts/bench_stuck.py --worlds lab maps/lab/7token_round/saved-map.yaml
"""
import argparse
import math
import os
import sys

import numpy as np
import rospkg

from labyrinth_sim.lidar import ANGLE_INCREMENT, ANGLE_MIN, RANGE_MIN
from labyrinth_sim.simulation import Simulation
from labyrinth_sim.world_loaders import resolve_world
from token_detector.arbiter import Arbiter
from token_detector.percepts import percepts_from_scan
from token_detector.unstick import Unstick
from token_detector.wall_following import left_wall_behaviours
from token_inspector.runners import phase2_wall_params
from token_mission.evaluation import longest_press

CONTROL_PERIOD = 0.1    # s, the inspector's control_rate


def starts_near_walls(world, count, gap, rng):
    """count free poses whose footprint is within gap (m) of a wall."""
    x0, y0, x1, y1 = world.bounds
    poses = []
    while len(poses) < count:
        pose = (rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-math.pi, math.pi))
        if not world.footprint_collides(*pose) and world.footprint_gap([pose]) < gap:
            poses.append(pose)
    return poses


def run(world, grid, start, duration, unstick):
    """(longest press s, bump ticks) of the wall localizer's list from start."""
    sim = Simulation(world, grid, sensors=("scan",))
    sim.teleport(start)
    behaviours = left_wall_behaviours(phase2_wall_params())
    arbiter = Arbiter(([Unstick()] if unstick else []) + behaviours)
    scan, command, next_control = None, None, 0.0
    contacts = []
    while sim.time < duration:
        for reading in sim.step():
            if reading.kind == "scan":
                scan = reading.data
            elif reading.kind == "bump":
                contacts.append(reading.stamp)
        if scan is None or sim.time + 1e-9 < next_control:
            continue
        next_control += CONTROL_PERIOD
        percepts = percepts_from_scan(scan, ANGLE_MIN, ANGLE_INCREMENT, RANGE_MIN, pose=sim.robot.pose,
                                      time=sim.time, command=command)
        command = arbiter.step(percepts)
        sim.command(*command)
    return longest_press(contacts), len(contacts)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", nargs="+", default=["lab"], help="world names, paths or random:SEED")
    parser.add_argument("--starts", type=int, default=20, help="starts per world")
    parser.add_argument("--gap", type=float, default=0.06, help="m, most a start's footprint is from a wall")
    parser.add_argument("--duration", type=float, default=90.0, help="sim s per start")
    parser.add_argument("--press", type=float, default=5.0, help="s of pressing counted as a failure")
    parser.add_argument("--seed", type=int, default=1, help="seed of the starts")
    args = parser.parse_args()
    pack = rospkg.RosPack()
    grid = os.path.join(pack.get_path("token_detector"), "config", "camera_grid_410x308.csv")
    worlds_dir = os.path.join(pack.get_path("labyrinth_sim"), "worlds")
    print("list        world            presses > %.0f s  longest s  bump ticks of the worst 3" % args.press)
    for name in args.worlds:
        world = resolve_world(name, worlds_dir)
        starts = starts_near_walls(world, args.starts, args.gap, np.random.default_rng(args.seed))
        for unstick in (False, True):
            results = sorted((run(world, grid, start, args.duration, unstick) for start in starts), reverse=True)
            print("%-11s %-16s %2d of %-10d %-10.1f %s" % (
                "Unstick" if unstick else "without", os.path.basename(name)[:16],
                sum(1 for press, _ in results if press > args.press), len(starts), results[0][0],
                " ".join(str(bumps) for _, bumps in results[:3])))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
