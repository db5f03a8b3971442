"""Runs the mission's phases in the simulator with the mission recorder.

Used by the README's mission command, the benchmarks and the rostest. Each
phase is one ``roslaunch`` of the repository's launch/sim_phase1.launch or
sim_phase2.launch together with recorder.launch, on a master of its own
(other engineers' masters run on 11311). A phase ends by itself (its
required node stops: token_detector with every token found, the inspector
after Finished), or is stopped with SIGINT once the recording's sim time
passes the timeout, so the recorder still writes its last state.
``run_mission`` chains phase 1, a kidnapped phase 2 on phase 1's map and
tokens, and the mission report.
"""
import math
import os
import re
import shutil
import signal
import socket
import subprocess
import threading
import time

import numpy as np
import rospkg
import yaml

from labyrinth_sim.world_loaders import resolve_world
from map_files.map_io import MapError
from map_files.token_file import TokenFileError
from token_mission import sim_runs
from token_mission.evaluation import stopped_by_itself
from token_mission.recording import RecordingError, read_recording, write_recording
from token_mission.report import MAP_FILE, TOKEN_FILE, make_report

RECORDING = 'recording.json'
POLL = 2.0           # wall s between looks at the recording
STARTUP = 120.0      # wall s the nodes may take before the sim clock runs
STOP_GRACE = 30.0    # wall s for roslaunch to stop its nodes after SIGINT
TEAM_SPACING = 0.5   # m at least between two robots' start poses
# A team's log lines name their node (/tb3_0/inspector), rospy's and roscpp's alike; the time
# stays where progress_lines finds it.
TEAM_LOG = '[${severity}] [${time}]: [${node}] ${message}'


def free_port():
    """A TCP port nobody listens on now (the kernel's pick), for a private ROS master."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(('localhost', 0))
        return probe.getsockname()[1]


def recorded_runs(path):
    """The recording's runs so far; none before it is first written."""
    try:
        return read_recording(path)
    except RecordingError:
        return {}


def recorded_sim_time(runs, run):
    """The sim time run (or its team's parts, RUN/ROBOT) reached in runs; 0 before any."""
    return max([0.0] + [part.end_time for name, part in runs.items() if name.split('/')[0] == run])


class RunResult(object):
    """How a run ended: by itself (roslaunch exited before the timeout) or stopped; its wall time."""

    def __init__(self, stopped_by_itself, returncode, wall_time, log_path):
        self.stopped_by_itself = stopped_by_itself
        self.returncode = returncode
        self.wall_time = wall_time
        self.log_path = log_path


# Lines of a phase's output worth showing on a terminal: the recorder's
# progress, the phases' milestones, and whatever went wrong.
PROGRESS = re.compile(r'^\[mission\]|Initial roundtrip|token_detector: (token \d+ at|map saved)'
                      r'|inspector: (localized at|token \d+ visited)|^Finished|/inspector\] Finished|FATAL|ERROR')


def progress_lines(line):
    """The default progress filter: print the lines PROGRESS picks, without ROS's log prefix."""
    if PROGRESS.search(line):
        print(re.sub(r'^\[ ?INFO\] \[[0-9.]+, ([0-9]+)\.?[0-9]*\]: ', r'[mission] \1 s sim  ', line.rstrip()),
              flush=True)


def worlds_dir():
    return os.path.join(rospkg.RosPack().get_path('labyrinth_sim'), 'worlds')


def run_phase(run, launch_file, arguments, output_dir, speed, timeout, progress=None, done=None, environment=()):
    """One phase (run 'phase1' or 'phase2') of launch/LAUNCH_FILE with the recorder; a RunResult.

    arguments: roslaunch arguments (name: value) besides the recorder's and
    speed; timeout: sim seconds after which the phase is stopped;
    progress: called with every output line (all of them go to RUN.log);
    done(runs): True when the recording's runs say the phase is over (a team's
    launch goes on after each robot's inspector ends), None: when the launch ends;
    environment: (name, value) pairs for the launch's environment.
    """
    recording = os.path.join(output_dir, RECORDING)
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port, **dict(environment))
    package = rospkg.RosPack().get_path('token_mission')
    repo = os.path.dirname(package)  # the package sits in the repository root, next to launch/
    arguments = dict(arguments, speed='%g' % speed, output=recording, run=run)
    command = (['roslaunch', '-p', str(port), os.path.join(repo, 'launch', launch_file),
                os.path.join(package, 'launch', 'recorder.launch')] +
               ['%s:=%s' % item for item in sorted(arguments.items())])
    log_path = os.path.join(output_dir, run + '.log')
    # Wall-clock safety net, should the sim clock stall: the sim timeout at the asked speed, with slack.
    deadline = time.time() + STARTUP + (3.0 * timeout / speed if speed > 0 else timeout)
    started = time.time()
    with open(log_path, 'w') as log:
        # A session of its own, so SIGINT reaches roslaunch and not the caller.
        launch = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  start_new_session=True, universal_newlines=True, errors='replace')

        def copy_output():
            for line in launch.stdout:
                log.write(line)
                if progress is not None:
                    progress(line)
        copier = threading.Thread(target=copy_output, daemon=True)
        copier.start()
        try:
            while launch.poll() is None:
                time.sleep(POLL)
                runs = recorded_runs(recording)
                if recorded_sim_time(runs, run) > timeout or time.time() > deadline:
                    break
                if done is not None and done(runs):
                    stop_launch(launch)
        except KeyboardInterrupt:
            # Ctrl-C reaches only this process (roslaunch has a session of its own): pass it on.
            stop_launch(launch)
            raise
        stopped_by_itself = launch.poll() is not None
        if not stopped_by_itself:
            stop_launch(launch)
        copier.join(STOP_GRACE)
    return RunResult(stopped_by_itself, launch.returncode, time.time() - started, log_path)


def stop_launch(launch):
    """SIGINT to roslaunch, so the recorder writes its last state; SIGKILL if it hangs."""
    launch.send_signal(signal.SIGINT)
    try:
        launch.wait(STOP_GRACE)
    except subprocess.TimeoutExpired:
        os.killpg(launch.pid, signal.SIGKILL)
        launch.wait()


class MissionError(Exception):
    """The mission cannot go on (an unknown world, phase 1 left no map or tokens)."""


def yaml_argument(items):
    """The launch argument of a list of mappings (faults, robots): YAML on one line."""
    return yaml.safe_dump(list(items), default_flow_style=True, width=float('inf')).strip()


def run_phase1(world, num_tokens, output_dir, speed=8.0, timeout=1800.0, seed=0, rviz=False, progress=None,
               debug=False, faults=(), search_driver=None):
    """Phase 1 on world into output_dir (map, tokens, recording.json, phase1.log); a RunResult.

    debug: token_detector logs its active behaviour as it changes. faults: mappings for the
    simulator's ~faults (labyrinth_sim.faults). search_driver: sim_phase1.launch's argument
    (None: its default).

    The recording starts afresh: a stale run must not be mistaken for this one.
    """
    if not os.path.isdir(output_dir):
        os.makedirs(output_dir)
    recording = os.path.join(output_dir, RECORDING)
    if os.path.exists(recording):
        os.remove(recording)
    arguments = {'world': world, 'num_tokens': '%d' % num_tokens, 'output_dir': output_dir,
                 'seed': '%d' % seed, 'open_rviz': str(rviz).lower(), 'debug': str(debug).lower(),
                 'faults': yaml_argument(faults)}
    if search_driver is not None:
        arguments['search_driver'] = search_driver
    return run_phase('phase1', 'sim_phase1.launch', arguments, output_dir, speed, timeout, progress)


def phase2_token_file(output_dir):
    """A copy of phase 1's token file for phase 2 (its scheduler marks the found flags in it), with the
    recording's earlier phase 2 (alone or a team's) taken out: the recorder adds this one to phase 1's."""
    tokens = os.path.join(output_dir, 'phase2_tokens.json')
    shutil.copyfile(os.path.join(output_dir, TOKEN_FILE), tokens)
    recording = os.path.join(output_dir, RECORDING)
    try:
        runs = read_recording(recording)
    except RecordingError as error:
        raise MissionError(str(error))
    kept = dict((name, run) for name, run in runs.items() if name.split('/')[0] != 'phase2')
    if kept != runs:
        write_recording(recording, kept)
    return tokens


def run_phase2(world, output_dir, start, speed=8.0, timeout=1800.0, seed=0, rviz=False, progress=None, faults=()):
    """Phase 2 on phase 1's map and tokens in output_dir, kidnapped to start (x, y, yaw in the world).

    faults: as run_phase1's, their start times counted from the launch (before the teleport).
    The scheduler gets a copy of the token file (phase2_token_file); the run is added to
    recording.json as phase2.
    """
    return run_phase('phase2', 'sim_phase2.launch',
                     {'world': world, 'map_file': os.path.join(output_dir, MAP_FILE),
                      'token_file': phase2_token_file(output_dir),
                      'start_x': '%.3f' % start[0], 'start_y': '%.3f' % start[1], 'start_yaw': '%.3f' % start[2],
                      'seed': '%d' % seed, 'open_rviz': str(rviz).lower(),
                      'phase_topics': '[/inspector/phase]', 'tour_topic': '/inspector/tokens',
                      'faults': yaml_argument(faults)},
                     output_dir, speed, timeout, progress)


def team_names(count):
    return ['tb3_%d' % index for index in range(count)]


def run_team_phase2(world, output_dir, starts, speed=3.0, timeout=1800.0, seed=0, progress=None, faults=(),
                    coordination='claims'):
    """Phase 2 of a team (launch/sim_team_phase2.launch), robot i named tb3_i standing at starts[i]
    (x, y, yaw in the world), on phase 1's map and tokens in output_dir, sharing the tokens by
    coordination (found, claims or central); a RunResult.

    The robots share one copy of the token file; each robot is recorded as run phase2/tb3_i. The
    launch is stopped once every robot's inspector is done.
    """
    names = team_names(len(starts))
    robots = [{'name': name, 'x': round(x, 3), 'y': round(y, 3), 'yaw': round(yaw, 3)}
              for name, (x, y, yaw) in zip(names, starts)]

    def all_done(runs):
        parts = [runs.get('phase2/' + name) for name in names]
        return all(part is not None and stopped_by_itself(part.phase_events()) for part in parts)
    return run_phase('phase2', 'sim_team_phase2.launch',
                     {'world': world, 'map_file': os.path.join(output_dir, MAP_FILE),
                      'token_file': phase2_token_file(output_dir), 'robots': yaml_argument(robots),
                      'seed': '%d' % seed, 'phase_topics': '[/inspector/phase]', 'tour_topic': '/inspector/tokens',
                      'faults': yaml_argument(faults), 'coordination': coordination},
                     output_dir, speed, timeout, progress, done=all_done, environment=[('ROSCONSOLE_FORMAT', TEAM_LOG)])


def phase1_distances(output_dir):
    """Geodesics on the map phase 1 saved in output_dir to the tokens it saved (sim_runs.map_distances)."""
    try:
        return sim_runs.map_distances(os.path.join(output_dir, MAP_FILE), os.path.join(output_dir, TOKEN_FILE))
    except (MapError, TokenFileError, ValueError) as error:
        raise MissionError('phase 1 left no usable map and tokens in %s: %s' % (output_dir, error))


def kidnapped_starts(world, distances, seed, count=1):
    """count random start poses in the world, clear of walls and of each other, each reaching every
    token on phase 1's map."""
    rng = np.random.default_rng(seed)
    reaches_all = sim_runs.reaches_all(distances, world.start)     # phase 1's map frame is the world's start pose
    starts = []
    try:
        for _ in range(count):
            starts.append(sim_runs.random_start(world, lambda x, y: reaches_all(x, y) and all(
                math.hypot(x - other[0], y - other[1]) >= TEAM_SPACING for other in starts), rng))
    except ValueError as error:
        raise MissionError('no kidnapped start for phase 2: %s' % error)
    return starts


def run_mission(world_name, output_dir, seed=0, speed=4.0, rviz=False, timeout=(3600.0, 1800.0),
                echo=print, progress=progress_lines, debug=False, robots=1, coordination='claims'):
    """Phase 1, a kidnapped phase 2 and the report in output_dir; the report dict.

    timeout: sim seconds for phase 1 and for phase 2; echo: where the
    mission's own lines go; progress: filter of the phases' output lines;
    debug: phase 1 logs its active behaviour (in phase1.log); robots: phase 2's
    team size (1: the robot alone, sim_phase2.launch; 2 to 4: sim_team_phase2.launch, sharing the
    tokens by coordination).
    """
    world = resolve_world(world_name, worlds_dir())
    echo('[mission] world %s: %d tokens, output in %s' % (world_name, len(world.tokens), output_dir))
    echo('[mission] phase 1: mapping round trip, then token search')
    result = run_phase1(world_name, len(world.tokens), output_dir, speed, timeout[0], seed, rviz, progress,
                        debug)
    echo('[mission] phase 1 %s after %.0f s wall; log %s' % (
        'done' if result.stopped_by_itself else 'stopped at the timeout', result.wall_time, result.log_path))
    distances = phase1_distances(output_dir)
    starts = kidnapped_starts(world, distances, seed, robots)
    for name, start in zip(team_names(robots) if robots > 1 else ['the robot'], starts):
        echo('[mission] phase 2: %s kidnapped to (%.2f, %.2f, %.2f)' % ((name,) + tuple(start)))
    echo('[mission] phase 2: localize, then visit %d tokens' % len(distances.positions))
    if robots > 1:
        result = run_team_phase2(world_name, output_dir, starts, speed, timeout[1], seed, progress,
                                 coordination=coordination)
    else:
        result = run_phase2(world_name, output_dir, starts[0], speed, timeout[1], seed, rviz, progress)
    echo('[mission] phase 2 %s after %.0f s wall; log %s' % (
        'done' if result.stopped_by_itself else 'stopped at the timeout', result.wall_time, result.log_path))
    report = make_report(output_dir, worlds_dir(), world_name)
    echo('[mission] report: %s' % ', '.join(os.path.join(output_dir, name)
                                            for name in ('report.png', 'report.json', 'summary.txt')))
    return report
