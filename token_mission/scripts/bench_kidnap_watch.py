#!/usr/bin/env python3
"""bench_kidnap_watch: how well phase 1's kidnap watch tells a carried-off robot from one that drives.

Takes simulated scans (labyrinth_sim's Lidar, with noise) from random free poses of each world
and scores, as token_detector.kidnap_watch does, a second scan against the first in the
odometry frame: after the robot drove for LAG s (0.22 m/s forward or a turn at up to 1.5 rad/s,
odometry 3 % off in distance and 0.02 rad in heading), or after it was carried to a random free
place (kidnapped: odometry says it stood). Prints per world and case the percentiles of the
share of the second scan's returns near the first's, and how many fell below the watch's
min_share. A drive that does not fit is a false alarm the watch's hold must ride out; a kidnap
that fits is one it can miss.

    python3 token_mission/scripts/bench_kidnap_watch.py --worlds small lab random:0 random:1:rooms:angled
"""
import argparse
import math

import numpy as np

from labyrinth_sim.lidar import ANGLE_INCREMENT, ANGLE_MIN, RANGE_MAX, RANGE_MIN, Lidar
from labyrinth_sim.world_loaders import resolve_world
from token_detector.kidnap_watch import KidnapWatch
from token_detector.percepts import scan_returns
from token_mission.sim_run import worlds_dir

SPEED, TURN_RATE = 0.22, 1.5      # m/s, rad/s: the detector's fastest
LAGS = (0.2, 0.6, 1.0)            # s between the scans: the scan before, and a reference held that long


def free_pose(world, rng):
    x0, y0, x1, y1 = world.bounds
    while True:
        pose = (rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-math.pi, math.pi))
        if not world.footprint_collides(*pose):
            return pose


def driven(world, pose, lag, rng):
    """(true pose after lag s of driving from pose, the odometry's), or None when it would hit a wall."""
    x, y, yaw = pose
    if rng.random() < 0.5:
        distance, turn = SPEED * lag, 0.0
    else:
        distance, turn = 0.0, rng.choice([-1.0, 1.0]) * TURN_RATE * lag
    true = (x + distance * math.cos(yaw), y + distance * math.sin(yaw), yaw + turn)
    if world.footprint_collides(*true):
        return None
    scale = 1.0 + rng.normal(0.0, 0.03)
    odometry_yaw = yaw + turn + rng.normal(0.0, 0.02)
    return true, (x + scale * distance * math.cos(yaw), y + scale * distance * math.sin(yaw), odometry_yaw)


def share(watch, lidar, first, second, odometry_second):
    """The second scan's share near the first, each placed at its odometry pose (the first's is its truth)."""
    def placed(pose, odometry):
        returns = scan_returns(lidar.scan(pose), ANGLE_MIN, ANGLE_INCREMENT, RANGE_MIN, RANGE_MAX)
        return watch.in_odometry(returns, odometry)
    points, _ = placed(first, first)
    second_points, ranges = placed(second, odometry_second)
    if len(points) < watch.min_beams or len(second_points) < watch.min_beams:
        return None
    watch.refer_to(points)
    return watch.share(second_points, ranges)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", nargs="+", default=["small", "lab", "loop", "island"])
    parser.add_argument("--poses", type=int, default=300, help="start poses per world and case")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--min-share", type=float, default=KidnapWatch().min_share, help="the watch's min_share")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    watch = KidnapWatch(min_share=args.min_share)
    print("share of a scan's returns near the first scan's (p1/p5/p50/p95/p99), below min_share %.2f" % watch.min_share)
    for name in args.worlds:
        world = resolve_world(name, worlds_dir())
        lidar = Lidar(world, seed=args.seed)
        cases = dict(("drove %.1f s" % lag, []) for lag in LAGS)
        cases["kidnapped"] = []
        while min(len(values) for values in cases.values()) < args.poses:
            first = free_pose(world, rng)
            for lag in LAGS:
                step = driven(world, first, lag, rng)
                if step is not None:
                    cases["drove %.1f s" % lag].append(share(watch, lidar, first, *step))
            cases["kidnapped"].append(share(watch, lidar, first, free_pose(world, rng), first))
        for case, values in cases.items():
            values = np.array([v for v in values if v is not None])
            print("%-10s %-12s %s  below: %d of %d" % (
                name, case, "/".join("%.2f" % p for p in np.percentile(values, [1, 5, 50, 95, 99])),
                int(np.sum(values < watch.min_share)), len(values)))


if __name__ == "__main__":
    main()
