#!/usr/bin/env python3
"""bench_scan_agreement: the inspector's scan agreements at the truth and at wrong estimates.

Takes simulated scans (labyrinth_sim's Lidar, with noise) from random free poses of a map
world, optionally with a wall box the map lacks (the wall_moved fault), and scores each
against the map (grid_navigation.scan_agreement) from the true pose, from poses 15 and 30 cm
off, with the yaw 0.15 rad off and from a random free pose (kidnapped). Prints per case the
5th, 50th and 95th percentile of the share of beams on the map's walls (the gate's and the
lost check's) and of the unblocked share (the lost check's excuse for beams cut short).

    python3 token_mission/scripts/bench_scan_agreement.py --map maps/lab/7token_round/saved-map.yaml \\
        --box -0.944 -1.912 0.15 0.05 -0.698 --near 0.8
"""
import argparse
import math

import numpy as np

from labyrinth_sim.lidar import RANGE_MAX, RANGE_MIN, Lidar
from labyrinth_sim.world_loaders import load_map_world
from map_files.map_io import load_map
from grid_navigation.scan_agreement import ScanAgreement

CASES = ("truth", "15 cm off", "30 cm off", "yaw 0.15 off", "kidnapped")


def free_poses(world, count, rng, near=None, radius=math.inf):
    """count random poses whose footprint is free, within radius of near when given."""
    x0, y0, x1, y1 = world.bounds
    if near is not None:
        x0, y0, x1, y1 = near[0] - radius, near[1] - radius, near[0] + radius, near[1] + radius
    poses = []
    while len(poses) < count:
        pose = (rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-math.pi, math.pi))
        inside = near is None or math.hypot(pose[0] - near[0], pose[1] - near[1]) <= radius
        if inside and not world.footprint_collides(*pose):
            poses.append(pose)
    return poses


def estimates(truth, world, rng):
    """The estimate of each case for the true pose."""
    x, y, yaw = truth
    offsets = [rng.uniform(-math.pi, math.pi) for _ in range(2)]
    return (truth, (x + 0.15 * math.cos(offsets[0]), y + 0.15 * math.sin(offsets[0]), yaw),
            (x + 0.30 * math.cos(offsets[1]), y + 0.30 * math.sin(offsets[1]), yaw),
            (x, y, yaw + rng.choice([-0.15, 0.15])), free_poses(world, 1, rng)[0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", required=True, help="map_server yaml (the world is the map)")
    parser.add_argument("--box", type=float, nargs=5, metavar=("X", "Y", "LENGTH", "WIDTH", "YAW"),
                        help="a wall box the map lacks, as the wall_moved fault takes it")
    parser.add_argument("--near", type=float, default=math.inf, help="m, poses within this of the box")
    parser.add_argument("--poses", type=int, default=150, help="true poses")
    parser.add_argument("--tolerance", type=float, default=0.05, help="m, the inspector's scan_agreement_tolerance")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    world = load_map_world(args.map)
    agreement = ScanAgreement.from_map(load_map(args.map), args.tolerance)
    scanned = world.with_box(args.box) if args.box else world
    lidar = Lidar(scanned, seed=args.seed)
    near = args.box[:2] if args.box else None
    shares = dict((case, ([], [])) for case in CASES)
    for truth in free_poses(scanned, args.poses, rng, near, args.near):
        ranges = lidar.scan(truth)
        for case, estimate in zip(CASES, estimates(truth, world, rng)):
            sensor = lidar.sensor_pose(estimate)
            on_wall, unblocked = shares[case]
            on_wall.append(agreement.fraction(sensor, ranges, lidar.beam_angles, RANGE_MIN, RANGE_MAX) or 0.0)
            # None: every beam cut short, which excuses nothing (the lost check reads it as 0).
            unblocked.append(agreement.unblocked_fraction(sensor, ranges, lidar.beam_angles, RANGE_MIN,
                                                          RANGE_MAX) or 0.0)
    print("%s, %d poses%s" % (args.map, args.poses, ", box %s within %.1f m" % (args.box, args.near)
                              if args.box else ""))
    print("case          on walls p5/p50/p95   unblocked p5/p50/p95")
    for case in CASES:
        print("%-13s %-21s %s" % (case, *("%.2f/%.2f/%.2f" % tuple(np.percentile(values, [5, 50, 95]))
                                          for values in shares[case])))


if __name__ == "__main__":
    main()
