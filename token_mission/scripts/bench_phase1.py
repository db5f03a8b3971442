#!/usr/bin/env python3
"""Benchmark of phase 1 in the simulator: one table row per world.

Runs launch/sim_phase1.launch with the mission recorder (token_mission.sim_run,
a private ROS master per run) on the shipped worlds without islands and on
generated labyrinths random:0 .. random:N-1, writes each run's outputs and
mission report to OUT/WORLD/, and prints: tokens found/true, duplicates,
false tokens, position error median/max (cm), bumps, sim time of mapping and
of searching, distance driven, and whether the run stopped by itself (before
--timeout sim seconds).

    bench_phase1.py [--worlds small loop lab] [--random 10] [--speed 8] [--timeout 3000]
                    [--search-driver in_process|move_base] [--out DIR]
"""
import argparse
import os
import sys

import rospkg

from labyrinth_sim.world import WorldError
from labyrinth_sim.world_loaders import resolve_world
from token_mission.report import ReportError, make_report
from token_mission.sim_run import run_phase1

COLUMNS = ('world', 'found', 'dup', 'false', 'err med/max cm', 'bumps', 'mapping s', 'searching s',
           'driven m', 'stopped', 'wall s')
WIDTHS = (10, 6, 4, 6, 15, 6, 10, 12, 9, 8, 7)


def centimetres(value):
    return '-' if value is None else '%.1f' % (100.0 * value)


def row(world, metrics, result):
    times = metrics['phase_times']
    return (world, '%d/%d' % (metrics['tokens_found'], metrics['tokens_true']), str(metrics['duplicates']),
            str(metrics['false_tokens']),
            '%s/%s' % (centimetres(metrics['error_median']), centimetres(metrics['error_max'])),
            str(metrics['bumps']), '%.0f' % times.get('mapping', 0.0), '%.0f' % times.get('searching', 0.0),
            '%.1f' % metrics['distance'], 'yes' if result.stopped_by_itself else 'NO', '%.0f' % result.wall_time)


def line(cells):
    return '  '.join(cell.ljust(width) for cell, width in zip(cells, WIDTHS)).rstrip()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--worlds', nargs='*', default=['small', 'loop', 'lab'],
                        help='world names, paths or random:SEED (default: the shipped worlds without islands)')
    parser.add_argument('--random', type=int, default=10, help='generated labyrinths random:0..N-1 to add')
    parser.add_argument('--speed', type=float, default=8.0, help='simulation speed (times real time)')
    parser.add_argument('--timeout', type=float, default=3000.0, help='sim seconds after which a run is stopped')
    parser.add_argument('--seed', type=int, default=0, help="seed of the simulator's noise")
    parser.add_argument('--search-driver', choices=('in_process', 'move_base'),
                        help="what drives the search to the camera's sightings (default: sim_phase1.launch's)")
    parser.add_argument('--out', default=os.path.join(os.getcwd(), 'bench_phase1'), help='output folder')
    args = parser.parse_args()
    worlds_dir = os.path.join(rospkg.RosPack().get_path('labyrinth_sim'), 'worlds')
    worlds = args.worlds + ['random:%d' % seed for seed in range(args.random)]

    rows = []
    print(line(COLUMNS), flush=True)
    for world in worlds:
        try:
            num_tokens = len(resolve_world(world, worlds_dir).tokens)
        except WorldError as error:
            sys.exit('bench_phase1: %s' % error)
        output_dir = os.path.join(args.out, world.replace(':', '-').replace(os.sep, '_'))
        result = run_phase1(world, num_tokens, output_dir, args.speed, args.timeout, args.seed,
                            search_driver=args.search_driver)
        try:
            metrics = make_report(output_dir, worlds_dir, world)['phase1']
        except ReportError as error:
            print('%s: no report (%s); log %s' % (world, error, result.log_path), flush=True)
            continue
        rows.append(row(world, metrics, result))
        print(line(rows[-1]), flush=True)
    print('\nphase 1, speed %g, timeout %g sim s, search driver %s, outputs and reports in %s'
          % (args.speed, args.timeout, args.search_driver or 'default', args.out))
    print(line(COLUMNS))
    for cells in rows:
        print(line(cells))


if __name__ == '__main__':
    main()
