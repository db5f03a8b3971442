#!/usr/bin/env python3
"""bench_stuck: how long phase 2's wall localizer presses on a wall from starts beside one.

Runs phase 2's left-wall following (token_inspector's wall distances) in labyrinth_sim's
Simulation three ways: the bare behaviour list, with Unstick first, and as the wall
localizer drives it (token_inspector.localizer.WallLocalizer: Unstick first and every
command through the runners' MotionGuard), from random free starts within --gap of a wall
(or every run from --start, the simulator's noise seeded 0, 1, ...): control at 10 Hz on
the latest scan and the true pose (no amcl), the previous command in the percepts as the
nodes give it. Prints per list and world the starts that pressed longer than --press s,
the longest press (a run of bump ticks without a 0.2 s break), the starts the robot got
--away m from, and the bump ticks of the worst starts.

    python3 token_mission/scripts/bench_stuck.py --worlds lab maps/lab/7token_round/saved-map.yaml
"""
import argparse
import math
import os
import sys
import types

import numpy as np
import rospkg

from labyrinth_sim.lidar import ANGLE_INCREMENT, ANGLE_MIN, RANGE_MIN
from labyrinth_sim.simulation import Simulation
from labyrinth_sim.world_loaders import resolve_world
from token_detector.arbiter import Arbiter
from token_detector.percepts import percepts_from_scan
from token_detector.raspicam_detector import shipped_grid
from token_detector.unstick import Unstick
from token_detector.wall_following import left_wall_behaviours
from token_inspector.localizer import WallLocalizer
from token_inspector.runners import phase2_wall_params
from token_mission.evaluation import longest_press

CONTROL_PERIOD = 0.1    # s, the inspector's control_rate
NEVER_LOCALIZED = types.SimpleNamespace(localized=None)   # a gate that never passes: the localizer drives on


def starts_near_walls(world, count, gap, rng):
    """count free poses whose footprint is within gap (m) of a wall."""
    x0, y0, x1, y1 = world.bounds
    poses = []
    while len(poses) < count:
        pose = (rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-math.pi, math.pi))
        if not world.footprint_collides(*pose) and world.footprint_gap([pose]) < gap:
            poses.append(pose)
    return poses


def run(world, grid, start, duration, driver, seed=0):
    """(longest press s, bump ticks, farthest m from start) of one driver ("bare", "Unstick",
    "localizer") from start."""
    sim = Simulation(world, grid, sensors=("scan",), seed=seed)
    sim.teleport(start)
    if driver == "localizer":
        step = WallLocalizer(NEVER_LOCALIZED, phase2_wall_params()).step
    else:
        step = Arbiter(([Unstick()] if driver == "Unstick" else []) + left_wall_behaviours(phase2_wall_params())).step
    scan, command, next_control = None, None, 0.0
    contacts, farthest = [], 0.0
    while sim.time < duration:
        for reading in sim.step():
            if reading.kind == "scan":
                scan = reading.data
            elif reading.kind == "bump":
                contacts.append(reading.stamp)
        farthest = max(farthest, math.hypot(sim.robot.pose[0] - start[0], sim.robot.pose[1] - start[1]))
        if scan is None or sim.time + 1e-9 < next_control:
            continue
        next_control += CONTROL_PERIOD
        percepts = percepts_from_scan(scan, ANGLE_MIN, ANGLE_INCREMENT, RANGE_MIN, pose=sim.robot.pose,
                                      time=sim.time, command=command)
        command = step(percepts)
        sim.command(*command)
    return longest_press(contacts), len(contacts), farthest


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", nargs="+", default=["lab"], help="world names, paths or random:SEED")
    parser.add_argument("--starts", type=int, default=20, help="starts per world")
    parser.add_argument("--start", type=float, nargs=3, metavar=("X", "Y", "YAW"),
                        help="every run from this pose (world frame), the noise seeded apart")
    parser.add_argument("--gap", type=float, default=0.06, help="m, most a start's footprint is from a wall")
    parser.add_argument("--duration", type=float, default=90.0, help="sim s per start")
    parser.add_argument("--press", type=float, default=5.0, help="s of pressing counted as a failure")
    parser.add_argument("--away", type=float, default=0.3, help="m from its start that counts as got away")
    parser.add_argument("--seed", type=int, default=1, help="seed of the starts")
    args = parser.parse_args()
    pack = rospkg.RosPack()
    grid = shipped_grid()
    worlds_dir = os.path.join(pack.get_path("labyrinth_sim"), "worlds")
    print("list        world            presses > %.0f s  longest s  got away  bump ticks of the worst 3" % args.press)
    for name in args.worlds:
        world = resolve_world(name, worlds_dir)
        if args.start:
            runs = [(tuple(args.start), seed) for seed in range(args.starts)]
        else:
            runs = [(start, 0) for start in starts_near_walls(world, args.starts, args.gap,
                                                              np.random.default_rng(args.seed))]
        for driver in ("bare", "Unstick", "localizer"):
            results = sorted((run(world, grid, start, args.duration, driver, seed) for start, seed in runs),
                             reverse=True)
            print("%-11s %-16s %2d of %-10d %-10.1f %-9s %s" % (
                driver, os.path.basename(name)[:16], sum(1 for press, _, _ in results if press > args.press),
                len(runs), results[0][0], "%d/%d" % (sum(1 for r in results if r[2] >= args.away), len(runs)),
                " ".join(str(bumps) for _, bumps, _ in results[:3])))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
