"""The mission report of one output folder: report.json, summary.txt and report.png.

Inputs (all in the folder): phase 1's saved-map.yaml/.pgm and
token_positions.json, and recording.json from mission_recorder (run
``phase1``, and ``phase2`` once phase 2 ran, or a team's ``phase2/ROBOT`` each).

The map frame's origin in the world is phase 1's start pose: the named
world's own start (exact) when the world is known, else the first true pose
the recorder saw. A phase 2 run in a world that is the saved map itself
(``world_is_map``) is already in the map frame; phase 1 always starts the map.
"""
import json
import os

import cv2

from grid_navigation.planar import compose, inverse
from labyrinth_sim.world import WorldError
from labyrinth_sim.world_loaders import resolve_world
from map_files.atomic_file import write_atomically
from map_files.map_io import MapError, load_map
from map_files.token_file import TokenFileError, read_tokens
from token_mission import sim_runs
from token_mission.evaluation import (Point, lost_walls, path_length, run_metrics, score_tokens, split_at_jumps,
                                      stopped_by_itself, team_metrics)
from token_mission.recording import RecordingError, read_recording
from token_mission.report_drawing import Layers, draw_report

MAP_FILE = 'saved-map.yaml'
TOKEN_FILE = 'token_positions.json'
RECORDING_FILE = 'recording.json'
PHASES = ('phase1', 'phase2')


def phase_runs(runs):
    """The recorded runs' names in report order: phase1, then phase2, or a team's parts phase2/ROBOT
    (sim_run.run_team_phase2) by robot name."""
    return sorted((name for name in runs if name.split('/')[0] in PHASES), key=lambda name: (
        PHASES.index(name.split('/')[0]), name))


class ReportError(Exception):
    """An input is missing or malformed; the message names the file and the problem."""


def load_named_world(name, worlds_dir):
    try:
        return resolve_world(name, worlds_dir)
    except WorldError as error:
        raise ReportError('world %s: %s' % (name, error))


def map_origin(phase1, name, world):
    """(start pose in the world, where it came from) for the map frame; world: phase 1's, named name."""
    if world is not None:
        return world.start, 'world %s' % name
    if phase1.start is None:
        raise ReportError('the recording has no true pose of phase 1 and no world name: give --world NAME')
    return phase1.start, 'first recorded true pose'


def centimetres(value):
    return '-' if value is None else '%.1f cm' % (100.0 * value)


def seconds(value):
    return '-' if value is None else '%.0f s' % value


def summary_lines(report):
    """A few short lines per phase (the panel of the picture and summary.txt)."""
    lines = []
    for name in report['runs']:
        m = report[name]
        phase, _, robot = name.partition('/')
        lines.append('Phase %s%s' % (phase[-1], ', ' + robot if robot else ''))
        if 'tokens_true' in m:
            lines.append('  tokens %d/%d found, %d registered' % (m['tokens_found'], m['tokens_true'],
                                                              m['tokens_registered']))
            lines.append('  duplicates %d, false tokens %d' % (m['duplicates'], m['false_tokens']))
            lines.append('  error median %s, max %s%s' % (centimetres(m['error_median']), centimetres(m['error_max']),
                                                           ' on the map' if 'error_world_median' in m else ''))
            if 'error_world_median' in m:
                lines.append('  in the world frame %s, %s' % (centimetres(m['error_world_median']),
                                                             centimetres(m['error_world_max'])))
        if 'tour' in m:
            lines.append('  tour %s' % ' '.join(str(name) for name in m['tour']))
        if m.get('tour_ratio') is not None:
            lines.append('  tour %.1f m, %.2f x the optimum' % (m['tour_driven'], m['tour_ratio']))
        times = ', '.join('%s %.0f' % item for item in m['phase_times'].items())  # in the order entered
        lines.append('  sim %.0f s (%s)' % (m['sim_time'], times or 'no phases'))
        if 'lost_walls' in m:
            lines.append('  map lost %s' % (', '.join('%.2f m of wall at (%.2f, %.2f)' % tuple(stretch)
                                                     for stretch in m['lost_walls']) or 'no wall'))
        closest = m.get('closest_to_walls')
        lines.append('  driven %.1f m, bumps %d%s' % (m['distance'], m['bumps'], '' if closest is None else
                                                       ', closest to a wall %s' % centimetres(closest)))
        lines.append('  stopped by itself: %s' % ('yes' if m['stopped_by_itself'] else
                                                  'NO (last phase %s)' % (m['last_phase'] or 'none')))
    team = report.get('team')
    if team is not None:
        lines.append('Team of %d' % team['robots'])
        lines.append('  tokens visited %d, twice %d' % (team['tokens_visited'], team['visited_twice']))
        lines.append('  robot contacts %d, wall bumps %d' % (team['robot_contacts'], team['wall_bumps']))
        lines.append('  makespan %s (every robot done %s), driven %.1f m' % (
            seconds(team['makespan']), seconds(team['done']), team['distance']))
    return lines


def scores_against_map(run, found, world, grid, start):
    """Phase 1's token scores against where the saved map (as amcl reads it) puts each true token.

    The world-frame scores (run_metrics) move the truth into the map rigidly, so a map that
    SLAM turned by a degree puts a perfectly registered token 10 cm off at the far end. Phase 2
    drives by the map: what counts is the token's place among the map's walls
    (sim_runs.MapDisplacement).
    """
    displacement = sim_runs.MapDisplacement(world, grid, start)
    world_to_map = inverse(start)
    true = []
    for t in run.true_tokens:
        x, y, _ = compose(world_to_map, (t['x'], t['y'], 0.0))
        dx, dy, _ = displacement.at((x, y, 0.0))
        true.append(Point(t['name'], x + dx, y + dy))
    return score_tokens(found, true).as_dict()


def phase1_map_figures(run, found, world, grid, start, in_world):
    """Phase 1's scores against the saved map, with the world-frame median and max of in_world (its
    run_metrics) kept beside them, and the walls the map lost, each looked for where the map put it
    (phase 2's planners would drive into them)."""
    localized = sim_runs.map_as_localized(grid)
    figures = scores_against_map(run, found, world, localized, start)
    figures.update({'error_world_median': in_world['error_median'], 'error_world_max': in_world['error_max']})
    field = sim_runs.DisplacementField(sim_runs.MapDisplacement(world, localized, start), world)
    figures['lost_walls'] = [[length, x, y] for length, (x, y) in lost_walls(
        world, localized.data, localized.origin[:2], localized.resolution, start, displacement=field)]
    return figures


def tour_figures(run, in_map, folder):
    """Phase 2's tour against the best one: {} unless the run toured and stopped by itself.

    tour_driven: the true path (m) from the start of touring to the end;
    tour_optimum: the shortest tour over the saved map's geodesics (the
    pathfinder's own) from the true pose where touring began, through every
    token of the token file the map lets the robot reach; tour_ratio: the two
    divided. The robot may stop a few cm short of a token's centre (standing
    on it is enough), so a ratio a little under 1 is no measuring error.
    """
    events = run.phase_events()
    touring = [t for t, phase in events if phase == 'touring']
    if not touring or not stopped_by_itself(events):
        return {}
    poses = [in_map(run, x, y) for t, x, y, _ in run.trajectory if touring[0] <= t <= events[-1][0]]
    if not poses:
        return {}
    try:
        distances = sim_runs.map_distances(os.path.join(folder, MAP_FILE), os.path.join(folder, TOKEN_FILE))
        optimum = sim_runs.optimal_tour(distances, poses[0])
    except ValueError as error:
        return {'tour_problem': 'no optimal tour from %.2f, %.2f: %s' % (poses[0][0], poses[0][1], error)}
    driven = path_length(poses)
    return {'tour_driven': driven, 'tour_optimum': optimum,
            'tour_ratio': driven / optimum if optimum > 0.0 else None}


def load_inputs(folder):
    """(map, found tokens, runs) of the folder; ReportError for anything missing or broken."""
    try:
        grid = load_map(os.path.join(folder, MAP_FILE))
        found = read_tokens(os.path.join(folder, TOKEN_FILE))
        runs = read_recording(os.path.join(folder, RECORDING_FILE))
    except (MapError, TokenFileError, RecordingError) as error:
        raise ReportError(str(error))
    if 'phase1' not in runs:
        raise ReportError('%s: no phase1 run recorded' % os.path.join(folder, RECORDING_FILE))
    return grid, [Point(t.name, t.x, t.y) for t in found], runs


def make_report(folder, worlds_dir, world_name=None):
    """Write report.json, summary.txt and report.png into folder; return the report dict."""
    grid, found, runs = load_inputs(folder)
    names = dict((phase, run.world) for phase, run in runs.items())
    names['phase1'] = world_name or names['phase1']
    worlds = dict((name, load_named_world(name, worlds_dir)) for name in set(names.values()) if name)
    start, start_source = map_origin(runs['phase1'], names['phase1'], worlds.get(names['phase1']))
    world_to_map = inverse(start)

    def in_map(run, x, y):
        return (x, y) if run.world_is_map and run is not runs['phase1'] else compose(world_to_map, (x, y, 0.0))[:2]

    report = {'folder': os.path.abspath(folder), 'world': world_name or runs['phase1'].world,
              'start': list(start), 'start_source': start_source, 'runs': phase_runs(runs)}
    layers = Layers(found_tokens=[(t.name, t.x, t.y) for t in found])
    for name in report['runs']:
        run, phase = runs[name], name.split('/')[0]
        pieces = split_at_jumps([in_map(run, pose[1], pose[2]) for pose in run.trajectory])
        report[name] = run_metrics(run, start, found if phase == 'phase1' else None, worlds.get(names[name]))
        if phase == 'phase1' and worlds.get(names[phase]) is not None:
            report[phase].update(phase1_map_figures(run, found, worlds[names[phase]], grid, start, report[phase]))
        if name == 'phase2':    # the optimum of a team's part is not its own tour's
            report[phase].update(tour_figures(run, in_map, folder))
        layers.trajectories.append(('phase %s%s true path' % (phase[-1], name[len(phase):].replace('/', ' ')),
                                    pieces))
        layers.bumps.extend(in_map(run, x, y) for _, x, y in run.bumps)
        if phase == 'phase1':
            layers.true_tokens = [(t['name'],) + in_map(run, t['x'], t['y']) for t in run.true_tokens]
        if run.tour:
            # Phase 2 starts where the robot was kidnapped to: the last piece of its path.
            layers.tours.append((len(layers.trajectories) - 1, (pieces[-1][:1] if pieces else []) +
                                 [(visit['x'], visit['y']) for visit in run.tour]))
    team = dict((name.split('/')[1], runs[name]) for name in report['runs'] if '/' in name)
    if team:
        report['team'] = team_metrics(team, [t.name for t in found])
    lines = summary_lines(report)
    title = 'Mission report: %s' % (report['world'] or os.path.basename(os.path.abspath(folder)))
    image = draw_report(grid, layers, title, lines)
    ok, png = cv2.imencode('.png', image)
    if not ok:
        raise ReportError('OpenCV could not encode the report image')
    write_atomically(os.path.join(folder, 'report.png'), png.tobytes())
    write_atomically(os.path.join(folder, 'report.json'), (json.dumps(report, indent=2) + '\n').encode('utf-8'))
    write_atomically(os.path.join(folder, 'summary.txt'), ('\n'.join([title] + lines) + '\n').encode('utf-8'))
    return report
