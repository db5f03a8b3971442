#!/usr/bin/env python3
"""The project's benchmark: the whole mission on every shipped world and on generated labyrinths, one table.

    bench_mission.py [--worlds small loop lab island] [--random 10] [--options '' rooms angled]
                     [--speed 4] [--seed 0] [--out DIR]

Per world, token_mission.sim_run.run_mission (the README's mission command, on the real
gmapping, map_server, amcl and move_base): phase 1, phase 2 from a random kidnapped start
on phase 1's map and tokens, and the mission report in OUT/WORLD/. The generated labyrinths are random:0..N-1,
plain and with each of --options (rooms, 45-degree walls). The table has a row per
world: phase 1
tokens found/true, position error median/max against the saved map (where it puts each
true token, token_mission.sim_runs.MapDisplacement) and in the world frame, phase 1 sim time, the metres
of true wall phase 1's map lost (token_mission.evaluation.lost_walls); phase 2
localization sim time, tokens visited/found, driven/optimal tour ratio (the
optimum over the saved map's geodesics from the true pose where the tour
began); bumps of both phases and the closest the footprint came to a wall
(gap), the mission's total sim time and wall time.
A phase that did not stop by itself before its timeout is marked with '!'.
Figures are sim seconds unless said.
"""
import argparse
import os
import time

from labyrinth_sim.world import WorldError
from token_mission.report import ReportError
from token_mission.sim_run import MissionError, run_mission

COLUMNS = ('world', 'p1 found', 'err med/max cm', 'world cm', 'p1 s', 'lost m', 'p2 loc s', 'visited',
           'tour ratio', 'bumps', 'gap cm', 'mission s', 'wall s')
WIDTHS = (18, 9, 15, 10, 7, 7, 9, 8, 11, 6, 7, 10, 7)


def line(cells):
    return ' '.join(str(cell).ljust(width) for cell, width in zip(cells, WIDTHS)).rstrip()


def mark(phase):
    return '' if phase.get('stopped_by_itself') else '!'


def closest(*phases):
    gaps = [p['closest_to_walls'] for p in phases if p.get('closest_to_walls') is not None]
    return '%.1f' % (100 * min(gaps)) if gaps else '-'


def row(world, report, wall):
    p1, p2 = report['phase1'], report.get('phase2', {})
    errors, in_world = ('-' if p1.get(median) is None else '%.1f/%.1f' % (100 * p1[median], 100 * p1[maximum])
                        for median, maximum in (('error_median', 'error_max'),
                                                ('error_world_median', 'error_world_max')))
    localizing = p2.get('phase_times', {}).get('localizing')
    ratio = p2.get('tour_ratio')
    lost = p1.get('lost_walls')
    return (world, '%d/%d' % (p1['tokens_found'], p1['tokens_true']), errors, in_world, '%.0f%s' % (p1['sim_time'], mark(p1)),
            '-' if lost is None else '%.2f' % sum(length for length, _, _ in lost),
            '-' if localizing is None else '%.1f' % localizing,
            '%d/%d' % (len(p2.get('tour', [])), p1['tokens_registered']) if p2 else '-',
            '-' if ratio is None else '%.3f' % ratio, str(p1['bumps'] + p2.get('bumps', 0)), closest(p1, p2),
            '%.0f%s' % (p1['sim_time'] + p2.get('sim_time', 0.0), mark(p2) if p2 else '!'), '%.0f' % wall)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--worlds', nargs='*', default=['small', 'loop', 'lab', 'island'], help='shipped worlds or paths')
    parser.add_argument('--random', type=int, default=10, help='generated labyrinths random:0..N-1 to add')
    parser.add_argument('--options', nargs='*', default=['', 'rooms', 'angled'],
                        help='options of the generated labyrinths, each a set of rows (random:N:OPTION; '
                        "'' for the plain ones)")
    parser.add_argument('--speed', type=float, default=4.0, help='simulation speed (times real time)')
    parser.add_argument('--seed', type=int, default=0, help="seed of the simulator's noise and the kidnapped start")
    parser.add_argument('--timeout-phase1', type=float, default=3600.0, help='sim s before phase 1 is stopped')
    parser.add_argument('--timeout-phase2', type=float, default=1800.0, help='sim s before phase 2 is stopped')
    parser.add_argument('--out', default=os.path.join(os.getcwd(), 'bench_mission'), help='output folder')
    args = parser.parse_args()
    worlds = args.worlds + ['random:%d%s' % (seed, ':' + option if option else '')
                            for option in args.options for seed in range(args.random)]

    rows = []
    print(line(COLUMNS), flush=True)
    for world in worlds:
        out = os.path.abspath(os.path.join(args.out, world.replace(':', '-').replace(os.sep, '_')))
        started = time.time()
        try:
            report = run_mission(world, out, args.seed, args.speed, timeout=(args.timeout_phase1, args.timeout_phase2),
                                 echo=lambda text: None, progress=None)
        except (WorldError, MissionError, ReportError) as error:
            print('%s: %s' % (world, error), flush=True)
            continue
        rows.append(row(world, report, time.time() - started))
        print(line(rows[-1]), flush=True)
    print('\nmission benchmark, speed %g, seed %d, outputs and reports in %s (! = stopped at the timeout)'
          % (args.speed, args.seed, args.out))
    print(line(COLUMNS))
    for cells in rows:
        print(line(cells))


if __name__ == '__main__':
    main()
