#!/usr/bin/env python3
"""Benchmark: tour lengths of the scheduler's strategies against the optimum.

On both lab maps and every shipped simulator world, from random start poses,
a robot that reaches each goal exactly asks the scheduler for goal after goal;
the tour length of each strategy is summed over geodesic path lengths and
divided by the optimal tour from that start, which the benchmark computes on
its own from the full geodesic distance matrix (Held–Karp, and brute force
too where the tokens are few enough).

Strategies: ``shortest_tour`` (the default), ``nearest`` over path lengths,
the seed as it was (nearest by straight-line distance), and the local search
alone (what ``shortest_tour`` does beyond 13 tokens).

Usage: bench_tour.py [--starts 10] [--seed 0]
"""
import argparse
import glob
import itertools
import math
import os
import time

import numpy as np

from labyrinth_sim.world_loaders import load_world
from labyrinth_sim.world_map import world_occupancy_map
from map_files.map_io import load_map
from map_files.token_file import Token, read_tokens
from token_inspector import tour
from token_inspector.geodesic import GeodesicMap, TokenDistances
from token_inspector.schedule import Scheduler, handout_order

ROOT = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..")
BRUTE_FORCE_LIMIT = 8   # 8! orders are quick; beyond, Held–Karp alone gives the optimum


def environments():
    """(name, occupancy, resolution, origin, tokens) of the lab maps and the simulator worlds."""
    for path in sorted(glob.glob(os.path.join(ROOT, "maps", "lab", "*", "saved-map.yaml"))):
        folder = os.path.dirname(path)
        grid = load_map(path)
        yield ("lab/" + os.path.basename(folder), grid.data, grid.resolution, grid.origin,
               read_tokens(os.path.join(folder, "token_positions.json")))
    for path in sorted(glob.glob(os.path.join(ROOT, "labyrinth_sim", "worlds", "*.yaml"))):
        world = load_world(path)
        grid = world_occupancy_map(world, 0.05)
        tokens = [Token(t.name, t.x, t.y, 0.0, False) for t in world.tokens]
        yield "world/" + world.name, grid.data, 0.05, grid.origin, tokens


def straight_lines(tokens):
    positions = {token.name: (token.x, token.y) for token in tokens}
    return lambda x, y, name: math.hypot(positions[name][0] - x, positions[name][1] - y)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--starts", type=int, default=10, help="random start poses per map")
    parser.add_argument("--seed", type=int, default=0, help="random generator seed")
    args = parser.parse_args()
    columns = ("shortest_tour", "nearest", "seed_straight", "local_search")
    ratios = {column: [] for column in columns}
    print("%-18s %6s  %s" % ("map", "tokens", "  ".join("%-22s" % c for c in columns)))
    print("%-18s %6s  %s" % ("", "", "  ".join("%-22s" % "median / max ratio" for _ in columns)))
    for name, occupancy, resolution, origin, tokens in environments():
        rng = np.random.RandomState(args.seed)
        started = time.time()
        distances = TokenDistances(GeodesicMap(occupancy, resolution, origin), tokens)
        field_time = time.time() - started
        valid = [token for token in tokens if token.name not in distances.rejected]
        by_name = {token.name: token for token in valid}
        costs = np.array([[distances.path_length(a.x, a.y, b.name) for b in valid] for a in valid])
        rows, cols = np.nonzero(distances.map.free)
        per_map = {column: [] for column in columns}
        plan_times = []
        for k in rng.permutation(len(rows)):
            if len(plan_times) == args.starts:
                break
            start = distances.map.cell_centre(rows[k], cols[k])
            start_costs = np.array([distances.path_length(start[0], start[1], t.name) for t in valid])
            if not np.isfinite(start_costs).all():
                continue   # a pocket of free space cut off from the tokens (laser streaks outside)

            def length(names):
                index = {t.name: i for i, t in enumerate(valid)}
                return tour.tour_length([index[n] for n in names], start_costs, costs)
            began = time.time()
            optimum = tour.tour_length(tour.held_karp(start_costs, costs), start_costs, costs)
            plan_times.append(time.time() - began)
            if len(valid) <= BRUTE_FORCE_LIMIT:
                brute = min(tour.tour_length(order, start_costs, costs)
                            for order in itertools.permutations(range(len(valid))))
                assert abs(brute - optimum) < 1e-9, "Held–Karp missed the optimum"
            orders = {
                "shortest_tour": handout_order(Scheduler(valid, distances.path_length), start),
                "nearest": handout_order(Scheduler(valid, distances.path_length, "nearest"), start),
                "seed_straight": handout_order(Scheduler(valid, straight_lines(valid), "nearest"), start),
                "local_search": [valid[i].name for i in tour.local_search(start_costs, costs)],
            }
            for column, order in orders.items():
                assert sorted(order) == sorted(by_name)
                per_map[column].append(length(order) / optimum)
        for column in columns:
            ratios[column].extend(per_map[column])
        print("%-18s %6d  %s   (%d starts; fields %.2f s, optimum %.3f s)" % (
            name, len(valid), "  ".join("%7.3f / %-12.3f" % (np.median(per_map[c]), max(per_map[c]))
                                         for c in columns),
            len(plan_times), field_time, max(plan_times)))
    print("%-18s %6s  %s" % ("all", "", "  ".join("%7.3f / %-12.3f" % (np.median(ratios[c]), max(ratios[c]))
                                                  for c in columns)))


if __name__ == "__main__":
    main()
