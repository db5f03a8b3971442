#!/usr/bin/env python3
"""Benchmark of phase 2 in the simulator: N random kidnapped starts per world, both strategies.

    bench_phase2.py [--runs 10] [--worlds small lab loop island LAB_MAP.yaml ...] [--speed 4]
                    [--phase1 OUT] [--logs DIR] [--record DIR]

Each run launches launch/sim_phase2.launch on a master of its own, from the
same random start for ``shortest_tour`` and the seed's ``nearest``, with a
monitor (this script with --monitor) recording the truth. Shipped YAML
worlds are rasterised at 5 cm into a map (map = sim_world, as if phase 1
had mapped them perfectly), or, with --phase1 OUT, phase 1's own map and
tokens from OUT/WORLD/ (bench_mission.py's outputs); map_server maps (the
lab maps) are their own world. Prints per world and strategy: localization successes (true error
< 5 cm; and against the map, i.e. against where the map's walls put the true pose, which on
phase 1's maps differs from the truth by the map's own error, see sim_runs.MapDisplacement)
and time, tour time, driven / optimal tour length (the optimum over
geodesics from the true pose where the tour began), token visits, Finished,
bumps; and the median ratio. --record keeps each run's amcl_pose, scans and truth
(WORLD_RUN_STRATEGY.json) for bench_gate.py to replay the localization gate on.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

from labyrinth_sim.world_loaders import load_world, resolve_world
from labyrinth_sim.world_map import world_occupancy_map
from map_files.map_io import centred_origin, load_map, save_map
from map_files.token_file import Token, write_tokens
from token_mission import sim_runs
from token_mission.evaluation import longest_press

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
LAB_MAPS = [os.path.join(ROOT, "maps", "lab", name, "saved-map.yaml")
            for name in ("5token_full", "7token_round")]
WORLDS = os.path.join(ROOT, "labyrinth_sim", "worlds")
STRATEGIES = ("shortest_tour", "nearest")
RESOLUTION = 0.05
LOCALIZED_WITHIN = 0.05   # m, acceptance: true error of the localized estimate
IDENTITY = (0.0, 0.0, 0.0)


def world_files(name, workdir, phase1_out=None):
    """(world argument, map yaml, token file, world, map frame's pose in the world) of a world.

    name: a world name or a map_server map (its own world, map = world);
    phase1_out: a folder of phase 1 outputs per world (bench_mission's or
    run_mission's, OUT/WORLD/): the map and tokens phase 1 saved there, whose
    map frame is the world's start pose.
    """
    if name.endswith(".yaml") and os.path.isfile(name) and "image" in open(name).read():
        # The nodes run in ROS_HOME: a relative path would not reach them.
        name = os.path.abspath(name)
        # map_server maps are all called saved-map: name them by their folder.
        world = load_world(name)
        world.name = os.path.basename(os.path.dirname(name))
        return name, name, os.path.join(os.path.dirname(name), "token_positions.json"), world, IDENTITY
    world = resolve_world(name, WORLDS)
    if phase1_out:
        folder = os.path.abspath(os.path.join(phase1_out, name.replace(":", "-").replace(os.sep, "_")))
        return (name, os.path.join(folder, "saved-map.yaml"), os.path.join(folder, "token_positions.json"),
                world, world.start)
    stem = os.path.join(workdir, world.name)
    # Written as gmapping writes maps, which is how amcl reads them (map_io.centred_origin).
    grid = world_occupancy_map(world, RESOLUTION)
    grid.origin = centred_origin(grid.origin, grid.resolution)
    save_map(stem, grid)
    tokens = os.path.join(workdir, world.name + "_tokens.json")
    write_tokens(tokens, [Token(t.name, t.x, t.y, 0.0, False) for t in world.tokens])
    return name, stem + ".yaml", tokens, world, IDENTITY


def run_once(world_arg, map_yaml, tokens, map_in_world, start, strategy, speed, port, workdir, time_limit,
             log=None, record=None, faults="[]"):
    """One run's figures; log: a file for the launch's output (None: discarded); record: a file
    for the run's amcl_pose, scan and truth messages (None: not kept); faults: the simulator's
    (a YAML list, labyrinth_sim.faults; sim time from the launch)."""
    copy = os.path.join(workdir, "tokens_%s.json" % strategy)
    shutil.copyfile(tokens, copy)
    result = os.path.join(workdir, "result_%s.json" % strategy)
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    output = open(log, "w") if log else subprocess.DEVNULL
    launch = subprocess.Popen(
        ["roslaunch", "-p", str(port), os.path.join(ROOT, "launch", "sim_phase2.launch"),
         "world:=" + world_arg, "map_file:=" + map_yaml, "token_file:=" + copy,
         "start_x:=%r" % start[0], "start_y:=%r" % start[1], "start_yaw:=%r" % start[2],
         "strategy:=" + strategy, "speed:=%s" % speed, "faults:=" + faults],
        env=env, stdout=output, stderr=subprocess.STDOUT)
    try:
        subprocess.run([sys.executable, os.path.realpath(__file__), "--monitor", result,
                        "--map", map_yaml, "--tokens", tokens, "--world", world_arg,
                        "--time-limit", str(time_limit)] + (["--record", record] if record else []) + [
                        "--map-in-world"] + ["%r" % value for value in map_in_world], env=env, check=False)
    finally:
        launch.terminate()
        launch.wait()
        if log:
            output.close()
    with open(result) as f:
        return json.load(f)


def monitor(args):
    """Record one run (a node on the run's master) and write its figures as JSON."""
    import rospy
    from geometry_msgs.msg import PointStamped, PoseStamped, PoseWithCovarianceStamped
    from rosgraph_msgs.msg import Log
    from sensor_msgs.msg import LaserScan

    from grid_navigation.planar import yaw_from_quaternion

    world = resolve_world(args.world, WORLDS)
    distances = sim_runs.map_distances(args.map, args.tokens)
    record = sim_runs.RunRecord(tuple(args.map_in_world))
    # The tokens of the map (phase 1 names them in the order it found them) at their true places.
    tokens = sim_runs.true_tokens_in_map(world, tuple(args.map_in_world),
                                         [(name, x, y) for name, (x, y) in distances.positions.items()])
    rospy.init_node("bench_phase2_monitor", disable_signals=True)

    def on_truth(msg):
        q = msg.pose.orientation
        record.add_truth(msg.header.stamp.to_sec(), (msg.pose.position.x, msg.pose.position.y,
                                                     yaw_from_quaternion(q.x, q.y, q.z, q.w)))

    bumps_at = []   # (sim s since the start, true x, y in the world): where to look

    def on_bump(msg):
        record.bumps += 1
        bumps_at.append((msg.header.stamp.to_sec() - (record.started or 0.0), msg.point.x, msg.point.y))
    rospy.Subscriber("/sim/true_pose", PoseStamped, on_truth)
    rospy.Subscriber("/sim/bump", PointStamped, on_bump)
    rospy.Subscriber("/rosout", Log, lambda m: m.name == "/inspector" and record.add_log(
        m.header.stamp.to_sec(), m.msg), queue_size=100)
    raw = {"map": args.map, "map_in_world": args.map_in_world, "amcl_pose": [], "scan": []}
    if args.record:
        rospy.Subscriber("/amcl_pose", PoseWithCovarianceStamped, lambda m: raw["amcl_pose"].append(
            [m.header.stamp.to_sec(), m.pose.pose.position.x, m.pose.pose.position.y,
             yaw_from_quaternion(m.pose.pose.orientation.x, m.pose.pose.orientation.y,
                                 m.pose.pose.orientation.z, m.pose.pose.orientation.w)]
            + list(m.pose.covariance)), queue_size=100)
        rospy.Subscriber("/scan", LaserScan, lambda m: raw["scan"].append(
            [m.header.stamp.to_sec(), m.angle_min, m.angle_increment, m.range_min, m.range_max,
             [round(r, 4) for r in m.ranges]]), queue_size=100)
    # Sim time from the truth's stamps: this node may start before roslaunch sets /use_sim_time.
    # The inspector ends with Finished, or stops without the tokens it gave up.
    while not rospy.is_shutdown() and record.finished is None and record.stopped is None and (
            not record.truth or record.truth[-1][0] - record.started < args.time_limit):
        time.sleep(0.2)
    figures = {"finished": record.finished is not None, "bumps": record.bumps, "bumps_at": bumps_at,
               "longest_press": longest_press([t for t, _, _ in bumps_at]),
               "visited": sorted(name for _, name in record.visited), "given_up": sorted(record.given_up),
               "tokens": sorted(distances.positions)}
    if record.localized is not None:
        error, _ = record.localization_error()
        map_error, _ = record.localization_error(
            sim_runs.MapDisplacement(world, sim_runs.map_as_localized(load_map(args.map)),
                                     tuple(args.map_in_world)))
        figures.update(localization_time=record.localized[0] - record.started,
                       localization_error=error, map_error=map_error)
        if record.finished is not None:
            begin = record.true_pose_at(record.localized[0])
            optimum = sim_runs.optimal_tour(distances, begin[:2])
            figures.update(tour_time=record.finished - record.localized[0],
                           ratio=record.driven(record.localized[0], record.finished) / optimum,
                           unstood=record.unstood_tokens(tokens))
    with open(args.monitor, "w") as f:
        json.dump(figures, f)
    if args.record:
        raw.update(truth=record.truth, started=record.started, localized=record.localized, figures=figures)
        with open(args.record, "w") as f:
            json.dump(raw, f)


def summary(results):
    ok = [r for r in results if r.get("localization_error", math.inf) < LOCALIZED_WITHIN]
    ok_on_map = [r for r in results if r.get("map_error", math.inf) < LOCALIZED_WITHIN]
    done = [r for r in results if r["finished"] and sorted(r["visited"]) == r["tokens"]
            and not r.get("unstood")]
    ratios = [r["ratio"] for r in results if "ratio" in r]

    def mean(key):
        values = [r[key] for r in results if key in r]
        return np.mean(values) if values else math.nan
    return ("localized %d/%d (%.1f s; %d against the map), all visited + Finished %d/%d, "
            "tour %.1f s, driven/optimal median %.3f (max %.3f), bumps %d, longest press %.1f s"
            % (len(ok), len(results), mean("localization_time"), len(ok_on_map), len(done),
               len(results), mean("tour_time"), np.median(ratios) if ratios else math.nan,
               max(ratios) if ratios else math.nan, sum(r["bumps"] for r in results),
               max(r["longest_press"] for r in results)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=10, help="random starts per world")
    parser.add_argument("--worlds", nargs="+", default=["small", "lab", "loop", "island"] + LAB_MAPS,
                        help="shipped worlds, random:N, or map_server yaml files (their own world)")
    parser.add_argument("--strategies", nargs="+", default=list(STRATEGIES), choices=STRATEGIES,
                        help="scheduler strategies")
    parser.add_argument("--speed", default="4", help="simulation speed (times real time)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the start poses")
    parser.add_argument("--port", type=int, default=11680, help="port of the runs' ROS master")
    parser.add_argument("--time-limit", type=float, default=900.0, help="sim s per run")
    parser.add_argument("--faults", default="[]", help="faults for the simulator, a YAML list "
                        "(labyrinth_sim.faults), e.g. \"[{kind: lidar_silent, start: 60, duration: 5}]\"")
    parser.add_argument("--monitor", help=argparse.SUPPRESS)
    parser.add_argument("--map", help=argparse.SUPPRESS)
    parser.add_argument("--tokens", help=argparse.SUPPRESS)
    parser.add_argument("--world", help=argparse.SUPPRESS)
    parser.add_argument("--map-in-world", type=float, nargs=3, default=IDENTITY, help=argparse.SUPPRESS)
    parser.add_argument("--phase1", help="phase 1 outputs per world (bench_mission.py --out, OUT/WORLD/): "
                        "run phase 2 on the maps and tokens phase 1 saved there")
    parser.add_argument("--logs", help="keep each run's launch output in this folder "
                        "(WORLD_RUN_STRATEGY.log)")
    parser.add_argument("--record", help="keep each run's amcl_pose, scan and truth messages in this folder "
                        "(WORLD_RUN_STRATEGY.json, for bench_gate.py)")
    args = parser.parse_args()
    if args.monitor:
        return monitor(args)
    rng = np.random.default_rng(args.seed)
    workdir = tempfile.mkdtemp(prefix="bench_phase2_")
    # A recording names its map: kept beside it, not in the workdir removed at the end.
    maps = os.path.join(os.path.abspath(args.record), "maps") if args.record else workdir
    for folder in (args.logs, args.record and maps):
        if folder:
            os.makedirs(folder, exist_ok=True)
    try:
        for name in args.worlds:
            world_arg, map_yaml, tokens, world, map_in_world = world_files(
                name, maps, None if name.endswith(".yaml") else args.phase1)
            reachable = sim_runs.reaches_all(sim_runs.map_distances(map_yaml, tokens), map_in_world)
            results = {strategy: [] for strategy in args.strategies}
            for run in range(args.runs):
                start = sim_runs.random_start(world, reachable, rng)
                for strategy in args.strategies:
                    stem = "%s_%d_%s" % (world.name, run, strategy)
                    log = args.logs and os.path.join(args.logs, stem + ".log")
                    record = args.record and os.path.join(args.record, stem + ".json")
                    result = run_once(world_arg, map_yaml, tokens, map_in_world, start, strategy,
                                      args.speed, args.port, workdir, args.time_limit, log, record, args.faults)
                    result["start"] = start   # in the world frame, to repeat the run
                    results[strategy].append(result)
                    print("%s run %d %s: %s" % (world.name, run, strategy, json.dumps(result)), flush=True)
            for strategy in args.strategies:
                print("%-14s %-13s %s" % (world.name, strategy, summary(results[strategy])), flush=True)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
