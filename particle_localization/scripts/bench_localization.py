#!/usr/bin/env python3
"""Benchmark: global localization from random starts in the labyrinth_sim core.

For every world (the shipped labyrinth_sim worlds and the real lab maps used
as worlds), runs N random starts anywhere in the largest free region where
the robot fits, drives by wall following with the default odometry drift,
and prints how many runs passed the covariance gate with the right pose,
the median and maximum convergence time (sim s) and the filter's CPU
seconds per simulated second. No ROS needed.

With --track S each run goes on S sim seconds after the gate passed and the
true position error of every update since is summarised (median, p95,
share beyond 4 and 5 cm): how precise the localizer is on that map. With
--phase1 OUT the worlds are names (lab, random:0, ...) and the localizer
gets phase 1's map OUT/WORLD/saved-map.yaml (bench_mission.py --out, ':' as
'-'), whose frame is the world's start pose: the errors then include the
map's own.

    bench_localization.py [--runs 20] [--max-time 120] [--track S] [--phase1 OUT] [WORLD ...]
"""
import argparse
import glob
import os
import sys
import time

import numpy as np

from labyrinth_sim.world import WorldError
from labyrinth_sim.world_loaders import load_world, resolve_world
from map_files.map_io import MapError, load_map
from labyrinth_sim.world_map import world_occupancy_map
from particle_localization.closed_loop import fitting_region, random_start, run_localization

HERE = os.path.dirname(os.path.abspath(__file__))
SHIPPED = os.path.join(HERE, "..", "..", "labyrinth_sim", "worlds")
LAB_MAPS = os.path.join(HERE, "..", "..", "maps", "lab")
# m: a gate passed farther than this from the truth chose a look-alike place (corridors are 0.6 m apart).
RIGHT_PLACE = 0.3


def default_worlds():
    return (sorted(glob.glob(os.path.join(SHIPPED, "*.yaml")))
            + sorted(glob.glob(os.path.join(LAB_MAPS, "*", "saved-map.yaml"))))


def localizer_map(path, world):
    """The map the localizer gets: the map file itself, or the world rasterised at 5 cm."""
    with open(path) as f:
        is_map = any(line.startswith("image:") for line in f)
    if is_map:
        grid = load_map(path)
        return grid.data, grid.resolution, grid.origin
    grid = world_occupancy_map(world, 0.05)
    return grid.data, grid.resolution, grid.origin


def phase1_map(name, phase1_out):
    """(world, map data, resolution, origin, map frame in the world) of phase 1's map of a world."""
    world = resolve_world(name, SHIPPED)
    grid = load_map(os.path.join(phase1_out, name.replace(":", "-").replace(os.sep, "_"), "saved-map.yaml"))
    return world, grid.data, grid.resolution, grid.origin, world.start


def bench_world(path, runs, max_time, track_time=0.0, phase1_out=None):
    if phase1_out:
        world, data, resolution, origin, map_in_world = phase1_map(path, phase1_out)
    else:
        world = load_world(path)
        (data, resolution, origin), map_in_world = localizer_map(path, world), (0.0, 0.0, 0.0)
    region = fitting_region(world)
    rng = np.random.RandomState(2024)
    results = []
    started = time.time()
    for seed in range(runs):
        start = random_start(world, region, rng)
        results.append(run_localization(world, data, resolution, origin, start, seed=seed,
                                        max_time=max_time, track_time=track_time,
                                        map_in_world=map_in_world))
        r = results[-1]
        print("  run %2d: %-7s %6.1f s  error %.3f m %.2f deg" % (
            seed, "ok" if r["success"] else ("WRONG" if r["converged"] else "no-conv"),
            r["time"], r["position_error"], np.degrees(r["yaw_error"])), flush=True)
    times = [r["time"] for r in results if r["success"]] or [float("nan")]
    name = os.path.relpath(path, os.path.join(SHIPPED, "..", "..")) if path.startswith(
        os.path.abspath(SHIPPED)) else path
    print("%s: %d/%d localized, convergence median %.1f s max %.1f s (sim), "
          "CPU %.3f s per sim s, %.0f s wall" % (
              name, sum(r["success"] for r in results), runs, np.median(times), np.max(times),
              np.mean([r["cpu_per_sim_s"] for r in results]), time.time() - started), flush=True)
    # Runs whose gate passed on the right place, however precisely; a look-alike place is
    # a failure of another kind (counted above).
    right_place = [r for r in results if r["converged"] and r["position_error"] < RIGHT_PLACE]
    tracked = np.concatenate([r["tracking_errors"] for r in right_place] + [[]])
    if len(tracked):
        print("%s: tracking after the gate, %d runs, %d updates: error median %.3f m, p95 %.3f m, "
              "beyond 4 cm %.1f %%, beyond 5 cm %.1f %%" % (
                  name, len(right_place), len(tracked), np.median(tracked), np.percentile(tracked, 95),
                  100.0 * np.mean(tracked > 0.04), 100.0 * np.mean(tracked > 0.05)), flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("worlds", nargs="*", help="world files (default: shipped worlds + lab maps)")
    parser.add_argument("--runs", type=int, default=20, help="random starts per world")
    parser.add_argument("--max-time", type=float, default=120.0, help="sim seconds per run")
    parser.add_argument("--track", type=float, default=0.0,
                        help="sim seconds to go on after the gate, measuring the tracking error")
    parser.add_argument("--phase1", help="phase 1 outputs per world (OUT/WORLD/saved-map.yaml); "
                        "the worlds are then names")
    args = parser.parse_args()
    if args.phase1 and not args.worlds:
        parser.error("--phase1 needs the world names")
    for path in args.worlds or default_worlds():
        try:
            bench_world(path if args.phase1 else os.path.abspath(path), args.runs, args.max_time,
                        args.track, args.phase1)
        except (WorldError, MapError) as error:
            print("error: %s" % error, file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
