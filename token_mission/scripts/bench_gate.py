#!/usr/bin/env python3
"""Replays the localization gate on recorded phase 2 runs (bench_phase2.py --record DIR).

    bench_gate.py DIR_OR_FILES... [--min-agreement 0.9] [--tolerance 0.05]
                  [--confirm-distance 2.0] [--confirm-path 3.0] [--confirm-turn 1.5]
                  [--max-misfit-time 20.0]

For every recording it pairs each amcl_pose with the scan of the same stamp,
scores the scan against the map at the estimate (grid_navigation.scan_agreement)
and feeds the LocalizationGate as the inspector does. Prints per run when the
gate would pass and how far the passing estimate lies from the truth, and over
all of amcl's sure estimates the agreement by true error (within 5 cm, 5-20 cm,
farther), so that a gate can be chosen without rerunning the simulator, and how
far from the truth amcl's estimates stay after the gate has passed (median and
90th percentile: the visit checks rely on them), and when the gate would first
call the cloud stuck (sure with no scan fitting) and how far amcl was from the
truth then: a stuck call on a right cloud throws a localization away. The
replay does not spread the particles again: a run counts from the first global
localization to its end.
"""
import argparse
import bisect
import glob
import json
import math
import os
import sys

import numpy as np

from grid_navigation.planar import compose, normalize_angle
from labyrinth_sim.lidar import MOUNT_X, MOUNT_Y
from map_files.map_io import load_map
from token_inspector.localizer import LocalizationGate, estimate_from_covariance
from grid_navigation.scan_agreement import ScanAgreement

LIDAR_MOUNT = (MOUNT_X, MOUNT_Y, 0.0)
LOCALIZED_WITHIN = 0.05            # m, the acceptance's bound on the true error
BANDS = ((0.0, 0.05), (0.05, 0.20), (0.20, math.inf))
# s after the recording's first truth before the inspector has spread the particles: it waits
# for the map, the scan and the services first.
SPREAD_AFTER = 1.0


def truth_at(truth, stamps, stamp):
    index = min(bisect.bisect_left(stamps, stamp), len(truth) - 1)
    return truth[index][1]


def replay(record, args, agreements_by_band):
    grid = load_map(record["map"])
    agreement = ScanAgreement.from_map(grid, args.tolerance)
    gate = LocalizationGate(min_agreement=args.min_agreement, confirm_distance=args.confirm_distance,
                            confirm_path=args.confirm_path, confirm_turn=args.confirm_turn,
                            max_misfit_time=args.max_misfit_time)
    gate.start(record["started"] + SPREAD_AFTER)
    scans = {round(scan[0], 3): scan for scan in record["scan"]}
    truth = record["truth"]
    stamps = [t for t, _ in truth]
    passed, stuck, after = None, None, []
    for row in record["amcl_pose"]:
        x, y, yaw = truth_at(truth, stamps, row[0])
        error = math.hypot(row[1] - x, row[2] - y)
        if passed is not None:
            after.append(error)
            continue
        estimate = estimate_from_covariance(row[0], row[1:4], row[4:])
        scan = scans.get(round(row[0], 3))
        share = None
        if scan is not None:
            _, angle_min, increment, range_min, range_max, ranges = scan
            angles = angle_min + increment * np.arange(len(ranges))
            share = agreement.fraction(compose(tuple(row[1:4]), LIDAR_MOUNT), ranges, angles,
                                       range_min, range_max)
        if gate.confident(estimate) and share is not None and row[0] > gate.started:
            for band, (low, high) in enumerate(BANDS):
                if low <= error < high:
                    agreements_by_band[band].append(share)
        if gate.update(estimate, share):
            passed = (estimate.stamp - record["started"], error, abs(normalize_angle(row[3] - yaw)))
        if stuck is None and gate.stuck:
            stuck = (estimate.stamp - record["started"], error)
    return passed, stuck, after


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("recordings", nargs="+", help="bench_phase2.py --record folders or their JSON files")
    parser.add_argument("--min-agreement", type=float, default=0.9)
    parser.add_argument("--tolerance", type=float, default=0.05, help="m from a beam's end to a wall")
    parser.add_argument("--confirm-distance", type=float, default=2.0)
    parser.add_argument("--confirm-path", type=float, default=3.0)
    parser.add_argument("--confirm-turn", type=float, default=1.5, help="rad")
    parser.add_argument("--max-misfit-time", type=float, default=20.0, help="s")
    args = parser.parse_args()
    files = []
    for path in args.recordings:
        files += sorted(glob.glob(os.path.join(path, "*.json"))) if os.path.isdir(path) else [path]
    bands = [[] for _ in BANDS]
    passed = good = 0
    for path in files:
        with open(path) as f:
            record = json.load(f)
        result, stuck, after = replay(record, args, bands)
        name = os.path.splitext(os.path.basename(path))[0]
        stuck_text = ("stuck after %.1f s, %.1f cm from the truth" % (stuck[0], 100.0 * stuck[1])
                      if stuck else "never stuck")
        if result is None:
            print("%-40s never passes; %s" % (name, stuck_text))
            continue
        passed += 1
        good += result[1] < LOCALIZED_WITHIN
        print("%-40s passes after %6.1f s, %5.1f cm and %.3f rad from the truth; then amcl %s; %s" % (
            name, result[0], 100.0 * result[1], result[2],
            "median %.1f cm, p90 %.1f cm" % (100 * np.median(after), 100 * np.percentile(after, 90))
            if after else "-", stuck_text))
    print("passed %d of %d, %d within %.0f cm" % (passed, len(files), good, 100 * LOCALIZED_WITHIN))
    for (low, high), shares in zip(BANDS, bands):
        if shares:
            print("sure estimates %4.0f-%4.0f cm off: %5d, agreement p10 %.2f median %.2f max %.2f" % (
                100 * low, 100 * high, len(shares), np.percentile(shares, 10), np.median(shares),
                max(shares)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
