"""The mission recording: what mission_recorder saw of a run, as JSON.

One file holds the runs of one mission, by name (``phase1``, ``phase2``):
each phase is its own launch with its own simulator, so each run has its own
sim clock, starting at 0 with the simulator::

    {"format": 1, "runs": {"phase1": {
        "world": "small",                   # the simulator world, or null
        "world_is_map": false,              # true: the world is a saved map, so sim_world = map
        "start": [x, y, yaw],               # first true pose (sim_world), or null
        "end_time": 182.4,                  # sim time of the last update (s)
        "trajectory": [[t, x, y, yaw], ...],  # true poses (sim_world), ~5 Hz
        "true_tokens": [{"name": 0, "x": .., "y": ..}],   # sim_world
        "bumps": [[t, x, y], ...],          # wall contacts (sim_world)
        "phases": {"/token_detector/phase": [[t, "mapping"], ...]},  # one entry per change
        "found_tokens": [{"name": 0, "x": .., "y": .., "t": ..}],   # map frame, t first seen
        "tour": [{"name": 3, "x": .., "y": .., "t": ..}]}}}         # phase 2's visits (map frame), t first seen

Writing is atomic (map_files.atomic_file), so a killed run leaves the last
complete version.
"""
import json
import math

from map_files.atomic_file import write_atomically

FORMAT = 1


def team_run_name(run, robot):
    """The name of robot's part of run: the run itself for the robot alone (robot ""), else RUN/ROBOT."""
    return run + "/" + robot if robot else run


def robot_topic(robot, topic):
    """topic (the robot alone's name for it) of the team robot named robot, in its namespace."""
    return "/" + robot + "/" + topic.lstrip("/") if robot else topic


def team_progress(members, touring):
    """Run.progress of a team (robot name -> Run, the robot alone named ""): each robot's phase
    and count, and the tokens the team found or visited (each counted once)."""
    phases, done, total = [], set(), 0
    for robot in sorted(members):
        phase, verb, count, total = members[robot].progress(touring)
        phases.append("%s %s %d" % (robot, phase, count) if robot else phase)
        done.update(token["name"] for token in (members[robot].tour if touring else members[robot].found_tokens))
    return ", ".join(phases), verb, len(done), total


class RecordingError(Exception):
    """A recording file is missing or malformed; the message names file and problem."""


class Run(object):
    """One run of the recording (see the module doc for the fields)."""

    def __init__(self, world=None, world_is_map=False, start=None, end_time=0.0, trajectory=(), true_tokens=(), bumps=(),
                 phases=None, found_tokens=(), tour=()):
        self.world = world
        self.world_is_map = world_is_map
        self.start = None if start is None else tuple(start)
        self.end_time = end_time
        self.trajectory = list(trajectory)
        self.true_tokens = list(true_tokens)
        self.bumps = list(bumps)
        self.phases = dict(phases or {})
        self.found_tokens = list(found_tokens)
        self.tour = list(tour)

    def add_pose(self, t, pose, period):
        """The true pose (x, y, yaw) at sim time t, kept at most every period s."""
        if self.start is None:
            self.start = tuple(pose)
        # Subsampled: the path length stays exact on straight runs and the file small.
        if not self.trajectory or t - self.trajectory[-1][0] >= period:
            self.trajectory.append([t] + list(pose))
        self.end_time = max(self.end_time, t)

    def add_phase(self, topic, t, phase):
        """A phase message on topic at time t; a repeated phase is no change."""
        changes = self.phases.setdefault(topic, [])
        if not changes or changes[-1][1] != phase:
            changes.append([t, phase])

    def set_found(self, tokens, now):
        """The detector's tokens now, [(name, x, y)]; each keeps the time it was first seen."""
        self.found_tokens = _first_seen(self.found_tokens, tokens, now)

    def set_tour(self, tokens, now):
        """The inspector's visited tokens now, [(name, x, y)] in visiting order; each keeps the time it was
        first seen."""
        self.tour = _first_seen(self.tour, tokens, now)

    def progress(self, touring):
        """(phase, 'visited' or 'found', how many, of how many true tokens) for a progress line.

        Phase 1 counts the tokens it found, phase 2 (touring) the ones it visited.
        """
        events = self.phase_events()
        done = self.tour if touring else self.found_tokens
        return (events[-1][1] if events else "waiting", "visited" if touring else "found", len(done),
                len(self.true_tokens))

    def phase_events(self):
        """Every topic's phase changes merged into one (time, phase) list in time order."""
        events = [(t, phase) for changes in self.phases.values() for t, phase in changes]
        return sorted(events, key=lambda event: event[0])

    def to_json(self):
        return {"world": self.world, "world_is_map": self.world_is_map, "start": None if self.start is None else list(self.start),
                "end_time": self.end_time, "trajectory": self.trajectory, "true_tokens": self.true_tokens,
                "bumps": self.bumps, "phases": self.phases, "found_tokens": self.found_tokens,
                "tour": self.tour}


def _first_seen(before, tokens, now):
    first_seen = dict((token["name"], token["t"]) for token in before)
    return [{"name": name, "x": x, "y": y, "t": first_seen.get(name, now)} for name, x, y in tokens]


def _numbers(value, count, where):
    if not isinstance(value, (list, tuple)) or len(value) != count or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value):
        raise ValueError("%s must be a list of %d numbers, got %r" % (where, count, value))
    return [float(v) for v in value]


def _points(items, where, with_time=False):
    if not isinstance(items, list):
        raise ValueError("%s must be a list" % where)
    points = []
    for index, item in enumerate(items):
        here = "%s[%d]" % (where, index)
        if not isinstance(item, dict) or not isinstance(item.get("name"), int):
            raise ValueError("%s must be an object with an integer name" % here)
        keys = ("x", "y", "t") if with_time else ("x", "y")
        values = _numbers([item.get(key) for key in keys], len(keys), here + " x/y" + ("/t" if with_time else ""))
        point = dict(zip(keys, values))
        point["name"] = item["name"]
        points.append(point)
    return points


def _run_from_json(item, where):
    if not isinstance(item, dict):
        raise ValueError("%s must be an object" % where)
    world = item.get("world")
    if world is not None and not isinstance(world, str):
        raise ValueError("%s.world must be a name or null" % where)
    world_is_map = item.get("world_is_map", False)
    if not isinstance(world_is_map, bool):
        raise ValueError("%s.world_is_map must be true or false" % where)
    start = item.get("start")
    phases = item.get("phases", {})
    if not isinstance(phases, dict):
        raise ValueError("%s.phases must be an object of topic: [[t, phase], ...]" % where)
    checked_phases = {}
    for topic, changes in phases.items():
        if not isinstance(changes, list) or not all(
                isinstance(c, list) and len(c) == 2 and isinstance(c[1], str) for c in changes):
            raise ValueError("%s.phases[%s] must be a list of [t, phase]" % (where, topic))
        checked_phases[topic] = [[_numbers(c[:1], 1, "%s.phases[%s] time" % (where, topic))[0], c[1]]
                                 for c in changes]
    return Run(
        world=world,
        world_is_map=world_is_map,
        start=None if start is None else _numbers(start, 3, where + ".start"),
        end_time=_numbers([item.get("end_time", 0.0)], 1, where + ".end_time")[0],
        trajectory=[_numbers(p, 4, "%s.trajectory[%d]" % (where, i))
                    for i, p in enumerate(_list(item, "trajectory", where))],
        true_tokens=_points(item.get("true_tokens", []), where + ".true_tokens"),
        bumps=[_numbers(p, 3, "%s.bumps[%d]" % (where, i)) for i, p in enumerate(_list(item, "bumps", where))],
        phases=checked_phases,
        found_tokens=_points(item.get("found_tokens", []), where + ".found_tokens", with_time=True),
        tour=_points(item.get("tour", []), where + ".tour", with_time=True))


def _list(item, key, where):
    value = item.get(key, [])
    if not isinstance(value, list):
        raise ValueError("%s.%s must be a list" % (where, key))
    return value


def read_recording(path):
    """The runs of a recording file by name; RecordingError names the file and the problem."""
    try:
        with open(path) as stream:
            data = json.load(stream)
    except (IOError, OSError) as error:
        raise RecordingError("%s: cannot read: %s" % (path, error.strerror or error))
    except ValueError as error:
        raise RecordingError("%s: not valid JSON: %s" % (path, error))
    if not isinstance(data, dict) or data.get("format") != FORMAT or not isinstance(data.get("runs"), dict):
        raise RecordingError("%s: not a mission recording (expected {\"format\": %d, \"runs\": {...}})"
                             % (path, FORMAT))
    try:
        return dict((name, _run_from_json(item, "runs." + name)) for name, item in data["runs"].items())
    except ValueError as error:
        raise RecordingError("%s: %s" % (path, error))


def write_recording(path, runs):
    """Write runs (name -> Run) atomically."""
    content = {"format": FORMAT, "runs": dict((name, run.to_json()) for name, run in runs.items())}
    write_atomically(path, (json.dumps(content, separators=(",", ":")) + "\n").encode("utf-8"))
