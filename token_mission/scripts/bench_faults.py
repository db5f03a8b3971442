#!/usr/bin/env python3
"""bench_faults: each fault of a lab day injected at a set moment of a phase, on several seeds: one table.

    bench_faults.py [--seeds 0 1 2] [--phase1-world small] [--phase2-map LAB_MAP.yaml]
                    [--only lidar_silent wheel_stall ...] [--skip-none] [--out DIR]

Phase 1's faults run the whole phase 1 (token_mission.sim_run.run_phase1, the
real gmapping) on --phase1-world and are judged with the mission report
against the world's truth; phase 2's run bench_phase2.py from the seed's random
kidnapped start on --phase2-map (a real lab map, its own world: amcl,
move_base, the scheduler and the inspector). 'none' is each phase without a
fault, to compare with. Prints per fault and phase: the outcome of each seed
(finished in sim s, with phase 1's largest token error on the saved map; or how
it failed), tokens lost (not found or not visited) and duplicated or visited
twice (phase 1: duplicates and false tokens), wall contacts and the longest
press on a wall.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

from labyrinth_sim.world_loaders import load_world, resolve_world
from map_files.token_file import read_tokens
from token_detector.mission import CARRIED_OFF
from token_mission import sim_runs
from token_mission.evaluation import Point, count_bumps, longest_press, score_tokens, to_map_frame
from token_mission.recording import RecordingError, read_recording
from token_mission.report import MAP_FILE, TOKEN_FILE, ReportError, make_report
from token_mission.sim_run import RECORDING, yaml_argument, run_phase1, worlds_dir

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
LAB_MAP = os.path.join(ROOT, "maps", "lab", "7token_round", "saved-map.yaml")
NO_END = 100000.0   # s: a fault that lasts the whole run

# Phase 1 on small.yaml maps until about 90 s and is done at about 140 s: 30 s is the round trip.
PHASE1_FAULTS = [
    ("none", None),
    ("lidar_silent", {"kind": "lidar_silent", "start": 30, "duration": 5}),
    ("lidar_zero", {"kind": "lidar_zero", "start": 30, "duration": 5}),
    ("lidar_dropout", {"kind": "lidar_dropout", "start": 30, "duration": 30, "fraction": 0.3}),
    ("camera_silent", {"kind": "camera_silent", "start": 30, "duration": 30}),
    ("pixy_silent", {"kind": "pixy_silent", "start": 30, "duration": 30}),
    ("tf_delay", {"kind": "tf_delay", "start": 0, "duration": NO_END, "delay": 0.5}),
    ("wheel_stall", {"kind": "wheel_stall", "start": 30, "duration": 5}),
    ("odom_slip", {"kind": "odom_slip", "start": 30, "duration": 5, "fraction": 0.3}),
    ("kidnap", {"kind": "kidnap", "start": 30}),         # pose: a random free one per seed
]
# Phase 2 on the lab map localizes by about 45 s sim: 60 s is the tour.
PHASE2_FAULTS = [
    ("none", None),
    ("lidar_silent", {"kind": "lidar_silent", "start": 60, "duration": 5}),
    ("lidar_zero", {"kind": "lidar_zero", "start": 60, "duration": 5}),
    ("lidar_dropout", {"kind": "lidar_dropout", "start": 60, "duration": 30, "fraction": 0.3}),
    ("pixy_silent", {"kind": "pixy_silent", "start": 60, "duration": 10}),
    ("tf_delay", {"kind": "tf_delay", "start": 0, "duration": NO_END, "delay": 0.5}),
    ("wheel_stall", {"kind": "wheel_stall", "start": 60, "duration": 5}),
    ("odom_slip", {"kind": "odom_slip", "start": 60, "duration": 10, "fraction": 0.3}),
    ("kidnap", {"kind": "kidnap", "start": 60}),         # pose: a random free one per seed
    ("wall_moved", {"kind": "wall_moved", "start": 0}),  # box: at a random free place per seed
]
WALL_BOX = (0.15, 0.05)   # m, the moved wall piece: shorter than the robot is wide, so it narrows a way
TOKEN_CLEARANCE = 0.3     # m from every token to a moved wall piece or a kidnapped robot
PHASE1_TIMEOUT = 600.0    # sim s of a phase 1 run (small maps and searches in about 140)
KIDNAP_NEAR = 1.0         # m, phase 1's kidnap lands this near a token: inside the labyrinth


def phase1_row(world, fault, seed, out):
    folder = os.path.join(out, "phase1_%s_%d" % (fault["kind"] if fault else "none", seed))
    tokens = len(resolve_world(world, worlds_dir()).tokens)
    result = run_phase1(world, tokens, folder, speed=4, timeout=PHASE1_TIMEOUT, seed=seed,
                        faults=[fault] if fault else [])
    run, carried_off = carried_off_at(folder)
    if carried_off is not None:
        # It stopped on purpose, the token file as it was: what it holds is judged, not the stop.
        found, false = phase1_tokens(folder, world)
        contacts = [t for t, _, _ in run.bumps]
        return {"outcome": "stopped: carried off, noticed after %.1f s; %d/%d found, %d false, map %s" % (
                    carried_off - fault["start"], found, tokens, false,
                    "saved" if os.path.exists(os.path.join(folder, MAP_FILE)) else "not saved yet"),
                "lost": tokens - found, "duplicated": false, "bumps": count_bumps(contacts),
                "longest_press": longest_press(contacts)}
    try:
        m = make_report(folder, worlds_dir(), world)["phase1"]
    except ReportError as error:
        # No map: the round trip did not end (or the detector died) before the phase was stopped.
        outcome = ("failed: no map saved in %.0f s" % PHASE1_TIMEOUT if not result.stopped_by_itself
                   else "failed: %s" % error)
        return {"outcome": outcome, "lost": None, "duplicated": None, "bumps": None, "longest_press": None}
    if not result.stopped_by_itself:
        outcome = "failed: %d/%d found by %.0f s" % (m["tokens_found"], m["tokens_true"], m["sim_time"])
    elif m["tokens_found"] < m["tokens_true"] or m["false_tokens"]:
        outcome = "failed: stopped at %.0f s with %d/%d found, %d false" % (
            m["sim_time"], m["tokens_found"], m["tokens_true"], m["false_tokens"])
    else:
        outcome = "finished %.0f s, error max %.1f cm" % (m["sim_time"], 100 * m["error_max"])
    return {"outcome": outcome, "lost": len(m["missed"]), "duplicated": m["duplicates"] + m["false_tokens"],
            "bumps": m["bumps"], "longest_press": m["longest_press"]}


def carried_off_at(folder):
    """(the recorded phase 1, sim time its detector said the robot was carried off or None)."""
    try:
        run = read_recording(os.path.join(folder, RECORDING))["phase1"]
    except (RecordingError, KeyError):
        return None, None
    return run, next((t for t, phase in run.phase_events() if phase == CARRIED_OFF), None)


def phase1_tokens(folder, world):
    """(true tokens found, false or duplicate ones) in folder's token file (none: none found yet)."""
    path = os.path.join(folder, TOKEN_FILE)
    found = [Point(t.name, t.x, t.y) for t in read_tokens(path)] if os.path.exists(path) else []
    world = resolve_world(world, worlds_dir())
    score = score_tokens(found, to_map_frame(world.start, world.tokens))
    return len(score.matches), len(score.false) + len(score.duplicates)


def placed_fault(fault, seed, world, inside):
    """fault with the pose or box drawn for seed: a free place off the tokens where inside(x, y) holds."""
    if fault is None or fault["kind"] not in ("kidnap", "wall_moved"):
        return fault

    def allowed(px, py):
        # Off the tokens: a wall on one would take it out of the tour.
        return inside(px, py) and min(np.hypot(t.x - px, t.y - py) for t in world.tokens) > TOKEN_CLEARANCE
    x, y, yaw = sim_runs.random_start(world, allowed, np.random.default_rng(1000 + seed))
    if fault["kind"] == "kidnap":
        return dict(fault, pose=[x, y, yaw])
    return dict(fault, box=[x, y, WALL_BOX[0], WALL_BOX[1], yaw])


def phase1_places(world):
    """(world, inside) for placed_fault on a phase 1 world: near a token, so inside the labyrinth."""
    return world, lambda x, y: min(np.hypot(t.x - x, t.y - y) for t in world.tokens) < KIDNAP_NEAR


def phase2_places(lab_map):
    """(world, inside) for placed_fault on the lab map: where every token can be reached from."""
    tokens = os.path.join(os.path.dirname(lab_map), "token_positions.json")
    return load_world(lab_map), sim_runs.reaches_all(sim_runs.map_distances(lab_map, tokens))


def phase2_row(fault, seed, lab_map, out):
    command = [sys.executable, os.path.join(os.path.dirname(os.path.realpath(__file__)), "bench_phase2.py"),
               "--runs", "1", "--seed", str(seed), "--strategies", "shortest_tour", "--speed", "5",
               "--worlds", lab_map, "--logs", os.path.join(out, "phase2_%s_%d" % (fault["kind"] if fault else "none",
                                                                                 seed)),
               "--faults", yaml_argument([fault] if fault else [])]
    lines = subprocess.run(command, stdout=subprocess.PIPE, universal_newlines=True, check=False).stdout.splitlines()
    runs = [json.loads(line.split(": ", 1)[1]) for line in lines if " run 0 shortest_tour: " in line]
    if not runs:
        return {"outcome": "failed: no result", "lost": None, "duplicated": None, "bumps": None,
                "longest_press": None}
    r = runs[0]
    twice = len(r["visited"]) - len(set(r["visited"]))
    lost = len(set(r["tokens"]) - set(r["visited"]))
    if "localization_time" not in r:
        outcome = "failed: never localized"
    elif r["finished"] and not lost and not r.get("unstood"):
        outcome = "finished %.0f s" % (r["localization_time"] + r["tour_time"])
    else:
        outcome = "failed: %d/%d visited%s%s" % (
            len(set(r["visited"])), len(r["tokens"]),
            ", %d not on the token" % len(r["unstood"]) if r.get("unstood") else "",
            ", gave up %s" % ", ".join(map(str, r["given_up"])) if r.get("given_up") else "")
    return {"outcome": outcome, "lost": lost, "duplicated": twice, "bumps": r["bumps"],
            "longest_press": r["longest_press"]}


def total(rows, key):
    values = [row[key] for row in rows]
    return "?" if None in values else ("%.1f" % max(values) if key == "longest_press" else str(sum(values)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2], help="simulator and start seeds")
    parser.add_argument("--phase1-world", default="small", help="shipped world of the phase 1 runs")
    parser.add_argument("--phase2-map", default=LAB_MAP, help="map_server map (its own world) of the phase 2 runs")
    parser.add_argument("--only", nargs="+", help="these faults only (and none)")
    parser.add_argument("--skip-none", action="store_true",
                        help="leave out the runs without a fault (a lab phase 1 takes 11 min)")
    parser.add_argument("--phases", nargs="+", default=["1", "2"], choices=["1", "2"], help="phases to run")
    parser.add_argument("--out", default=os.path.join(ROOT, ".ws", "bench_faults"), help="runs' outputs and logs")
    args = parser.parse_args()
    # The nodes run in ROS_HOME: relative paths would not reach them.
    lab_map, args.out = os.path.abspath(args.phase2_map), os.path.abspath(args.out)
    table = []
    # Only the phases that run: phase 2's needs geodesics over the whole lab map.
    places = dict((phase, phase1_places(resolve_world(args.phase1_world, worlds_dir())) if phase == "1"
                   else phase2_places(lab_map)) for phase in args.phases)
    for phase, faults in (("1", PHASE1_FAULTS), ("2", PHASE2_FAULTS)):
        if phase not in args.phases:
            continue
        for name, fault in faults:
            if (args.only and name != "none" and name not in args.only) or (args.skip_none and name == "none"):
                continue
            rows = []
            for seed in args.seeds:
                placed = placed_fault(fault, seed, *places[phase])
                if phase == "1":
                    row = phase1_row(args.phase1_world, placed, seed, args.out)
                else:
                    row = phase2_row(placed, seed, lab_map, args.out)
                print("phase %s %s seed %d: %s" % (phase, name, seed, json.dumps(row)), flush=True)
                rows.append(row)
            table.append((name, phase, rows))
    print("\n| fault | phase | outcome per seed | lost | duplicated | bumps | longest press (s) |")
    print("|---|---|---|---|---|---|---|")
    for name, phase, rows in table:
        print("| %s | %s | %s | %s | %s | %s | %s |" % (name, phase, "; ".join(row["outcome"] for row in rows),
                                                      total(rows, "lost"), total(rows, "duplicated"),
                                                      total(rows, "bumps"), total(rows, "longest_press")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
