#!/usr/bin/env python3
"""Benchmark: map a labyrinth_sim world in closed loop, without ROS.

A drifting Burger drives a depth-first tour of a lattice over the world
(default: lab.yaml, lattice 0.6 m, i.e. every labyrinth piece) while the SLAM
eats every 5 Hz scan. Prints the share of map wall cells within 5 cm of a true
wall, the corrected pose error (median, max) against the truth at processed
scans, the true walls the map lost (stretches a planner would drive
through), and SLAM CPU seconds per simulated second. --world takes a path or
a name in labyrinth_sim/worlds (small, lab, loop, island), --seed a comma
list (0,1,2): one run each.
"""
import argparse
import os

import numpy as np

from labyrinth_sim.robot import OdometryDrift
from labyrinth_sim.world_loaders import load_world
from scan_matching_slam.evaluation import lattice_tour, lidar_offset, lost_walls, run_closed_loop, wall_accuracy
from scan_matching_slam.slam import ScanMatchingSlam

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'labyrinth_sim', 'worlds')


def world_path(name):
    """A world file path, or the file of a name in labyrinth_sim/worlds."""
    if os.path.exists(name):
        return name
    return os.path.join(WORLDS, name + '.yaml')


def seeds(text):
    try:
        return [int(seed) for seed in text.split(',')]
    except ValueError:
        raise argparse.ArgumentTypeError('seeds are integers separated by commas, got %r' % text)


def bench(world, spacing, seed, delta):
    route = lattice_tour(world, spacing)
    slam = ScanMatchingSlam(sensor_offset=lidar_offset(), delta=delta)
    result = run_closed_loop(world, route, slam, drift=OdometryDrift(seed=seed), seed=seed)
    share, cells = wall_accuracy(world, slam.grid.occupancy(), slam.grid.origin, slam.grid.resolution)
    print('world %s, seed %d: %d waypoints, %.0f s simulated, %d scans processed, %d bumps'
          % (world.name, seed, len(route), result.sim_time, slam.processed_scans, result.bumps))
    print('wall cells within 5 cm of a true wall: %.1f %% of %d' % (100.0 * share, cells))
    print('pose error: median %.3f m, max %.3f m' % (np.median(result.errors), result.errors.max()))
    lost = lost_walls(world, slam.grid.occupancy(), slam.grid.origin, slam.grid.resolution)
    print('lost walls: %d stretches%s' % (len(lost), ''.join(
        ', %.2f m at (%.2f, %.2f)' % (length, x, y) for length, (x, y) in lost)))
    print('SLAM CPU: %.4f s per simulated s' % (result.slam_cpu_time / result.sim_time))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--world', default='lab', help='world file, or small, lab, loop, island')
    parser.add_argument('--spacing', type=float, default=0.6, help='tour lattice spacing, m')
    parser.add_argument('--seed', type=seeds, default=[0], help='odometry drift and lidar noise seeds, e.g. 0,1,2')
    parser.add_argument('--delta', type=float, default=0.05, help='map resolution, m')
    args = parser.parse_args()
    world = load_world(world_path(args.world))
    for seed in args.seed:
        bench(world, args.spacing, seed, args.delta)


if __name__ == '__main__':
    main()
