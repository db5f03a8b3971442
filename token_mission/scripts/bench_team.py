#!/usr/bin/env python3
"""The team benchmark (issue 19): phase 2 with 1 to 4 robots sharing the tokens, one table.

    bench_team.py [--worlds lab random:0] [--robots 1 2 3] [--coordinations claims central] [--starts 5]
                  [--first-start 0] [--speed 3] [--seed 0] [--out DIR]

Per world, phase 1 once (token_mission.sim_run.run_phase1, into OUT/WORLD/; a folder that
already holds phase 1's map, tokens and recording is reused), then for every start set S
from --first-start on (--starts of them), team size N and coordination C a team phase 2
(launch/sim_team_phase2.launch: each robot's amcl, move_base, scheduler and inspector, the
team mates in each local costmap) in
OUT/WORLD/startsS-robotsN-C/ (a team of one, once per start set whatever C, in
startsS-robots1/). Start set S is --seed + S's kidnapped starts (sim_run.kidnapped_starts),
robot i at its i-th for every N, so the team sizes start alike. A row per run: tokens
visited/in the token file, tokens visited twice, robot-robot contacts, wall bumps, makespan
(sim s from the simulator's start, localization included, until every token was visited; '!'
when one was not at the timeout), done (sim s until the last robot was done: a robot may still
localize after the others visited every token), total distance (m) and wall time. A team of one is the
team launch with one robot (tb3_0).
"""
import argparse
import os
import shutil
import statistics
import time

from labyrinth_sim.world import WorldError
from labyrinth_sim.world_loaders import resolve_world
from token_mission.evaluation import team_metrics
from token_mission.recording import RecordingError, read_recording
from token_mission.report import MAP_FILE, RECORDING_FILE, TOKEN_FILE
from token_mission.sim_run import (MissionError, kidnapped_starts, phase1_distances, run_phase1, run_team_phase2,
                                   worlds_dir)

COLUMNS = ('world', 'robots', 'mode', 'starts', 'visited', 'twice', 'contacts', 'wall bumps', 'makespan s',
           'done s', 'distance m', 'wall s')
WIDTHS = (18, 7, 8, 7, 8, 6, 9, 11, 11, 7, 11, 7)
PHASE1_FILES = (MAP_FILE, MAP_FILE.replace('.yaml', '.pgm'), TOKEN_FILE, RECORDING_FILE)


def line(cells):
    return ' '.join(str(cell).ljust(width) for cell, width in zip(cells, WIDTHS)).rstrip()


def phase1(world, out, speed, seed, timeout):
    """Phase 1's distances in out, run unless out already holds its files."""
    if not all(os.path.exists(os.path.join(out, name)) for name in PHASE1_FILES):
        run_phase1(world, len(resolve_world(world, worlds_dir()).tokens), out, speed, timeout, seed)
    return phase1_distances(out)


def team_run(world, phase1_out, out, starts, speed, seed, timeout, coordination, tokens):
    """One team phase 2 in out (phase 1's files copied in); team_metrics of its recording (tokens: the token
    file's names)."""
    os.makedirs(out, exist_ok=True)
    for name in PHASE1_FILES:
        shutil.copyfile(os.path.join(phase1_out, name), os.path.join(out, name))
    run_team_phase2(world, out, starts, speed, timeout, seed, coordination=coordination)
    runs = read_recording(os.path.join(out, RECORDING_FILE))
    return team_metrics(dict((name.split('/')[1], run) for name, run in runs.items() if name.startswith('phase2/')),
                        tokens)


def row(world, robots, coordination, start_set, figures, tokens, wall):
    def seconds(value):
        return '-!' if value is None else '%.0f' % value
    return (world, robots, coordination, start_set, '%d/%d' % (figures['tokens_visited'], tokens),
            figures['visited_twice'], figures['robot_contacts'], figures['wall_bumps'], seconds(figures['makespan']),
            seconds(figures['done']), '%.1f' % figures['distance'], '%.0f' % wall)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--worlds', nargs='*', default=['lab', 'random:0'], help='shipped worlds, paths or random:N')
    parser.add_argument('--robots', nargs='*', type=int, default=[1, 2, 3], help='team sizes (1 to 4)')
    parser.add_argument('--coordinations', nargs='*', default=['claims', 'central'],
                        choices=('found', 'claims', 'central'), help='how the teams share the tokens')
    parser.add_argument('--starts', type=int, default=5, help='start sets per world')
    parser.add_argument('--first-start', type=int, default=0, help='the first start set (to add sets to a folder)')
    parser.add_argument('--speed', type=float, default=3.0, help='simulation speed (times real time)')
    parser.add_argument('--seed', type=int, default=0, help="seed of the simulator's noise and of the first start set")
    parser.add_argument('--timeout-phase1', type=float, default=3600.0, help='sim s before phase 1 is stopped')
    parser.add_argument('--timeout-phase2', type=float, default=1800.0, help='sim s before a phase 2 is stopped')
    parser.add_argument('--out', default=os.path.join(os.getcwd(), 'bench_team'), help='output folder')
    args = parser.parse_args()
    if not all(1 <= robots <= 4 for robots in args.robots):
        parser.error('--robots: team sizes are 1 to 4')

    rows, makespans = [], {}
    print(line(COLUMNS), flush=True)
    for world in args.worlds:
        world_out = os.path.abspath(os.path.join(args.out, world.replace(':', '-').replace(os.sep, '_')))
        try:
            distances = phase1(world, world_out, args.speed, args.seed, args.timeout_phase1)
            for start_set in range(args.first_start, args.first_start + args.starts):
                starts = kidnapped_starts(resolve_world(world, worlds_dir()), distances, args.seed + start_set,
                                          max(args.robots))
                teams = sorted(set((robots, '-' if robots == 1 else coordination)
                                   for robots in args.robots for coordination in args.coordinations))
                for robots, coordination in teams:
                    started = time.time()
                    folder = 'starts%d-robots%d%s' % (start_set, robots, '' if robots == 1 else '-' + coordination)
                    figures = team_run(world, world_out, os.path.join(world_out, folder), starts[:robots], args.speed,
                                       args.seed, args.timeout_phase2, 'claims' if robots == 1 else coordination,
                                       sorted(distances.positions))
                    rows.append(row(world, robots, coordination, start_set, figures, len(distances.positions),
                                    time.time() - started))
                    makespans.setdefault((world, robots, coordination), []).append(figures['makespan'])
                    print(line(rows[-1]), flush=True)
        except (WorldError, MissionError, RecordingError) as error:
            print('%s: %s' % (world, error), flush=True)
    print('\nteam benchmark, speed %g, seed %d, outputs in %s' % (args.speed, args.seed, args.out))
    print(line(COLUMNS))
    for cells in rows:
        print(line(cells))
    print('\nmedian makespan (sim s; a run not done counts as the timeout)')
    for (world, robots, coordination), values in sorted(makespans.items()):
        median = statistics.median(args.timeout_phase2 if value is None else value for value in values)
        print('  %-18s %d robot%s %-8s %.0f' % (world, robots, ' ' if robots == 1 else 's', coordination, median))


if __name__ == '__main__':
    main()
