"""How well a mission run did, measured against the simulator's ground truth.

Plain data in, plain data out (no rospy), so the recorder, the report and the
benchmark agree on every number.

Frames: phase 1's map frame is the robot's start pose in the world, so a true
world position p lies at inverse(start) * p in the map. The found tokens are
already in the map frame; ``to_map_frame`` moves the truth there.

``lost_walls`` finds the true walls a saved map lets a planner through.

Token matching: every found token belongs to its nearest true token. A found
token with no true token within ``false_distance`` is a false token. Of the
found tokens that belong to one true token, the nearest is its match (its
distance the position error), the others are duplicates; so is a found token
closer than ``duplicate_distance`` to one registered before it (the
registry's own tolerance, which it should never let through).
"""
import math
from collections import namedtuple

import numpy as np
from scipy import ndimage

from grid_navigation.planar import compose, inverse
from labyrinth_sim.world import BURGER_RADIUS, body_centre
from map_files.map_io import OCCUPIED, UNKNOWN
from token_detector.token_registry import DUPLICATE_DISTANCE

# A found token farther than this from every true token marks nothing real:
# half the lab rule's 0.20 m token spacing, with room for the 10 cm token size.
FALSE_DISTANCE = 0.15
# A step between two recorded poses longer than this is a teleport (kidnapping),
# not driving: the Burger covers 0.22 m/s * 0.2 s = 4.4 cm between 5 Hz samples.
MAX_STEP = 0.3
# The simulator reports a wall contact at every step it lasts; contacts further
# apart than this (sim s) are separate bumps.
BUMP_GAP = 1.0
PRESS_BREAK = 0.2   # s without a contact tick (the simulator sends one per 10 ms step) that ends a press
# Phase names after which a run has stopped by itself.
FINAL_PHASES = ("done", "finished")
# m beyond touching between two robots' body centres at a contact: their poses are recorded at 5 Hz,
# and at 0.22 m/s each moves 4.4 cm between two.
CONTACT_SLACK = 0.05

Point = namedtuple("Point", "name x y")
Point.__doc__ = """A token: its tag number and position (m)."""

Match = namedtuple("Match", "true_name found_name error")


class TokenScore(object):
    """Outcome of matching found tokens to true ones (see the module doc).

    matches: one Match per true token that was found, by true name.
    missed: names of true tokens without a found token.
    duplicates, false: names of found tokens that are duplicates / false.
    """

    def __init__(self, num_true, num_found, matches, missed, duplicates, false):
        self.num_true = num_true
        self.num_found = num_found
        self.matches = matches
        self.missed = missed
        self.duplicates = duplicates
        self.false = false

    @property
    def errors(self):
        return [match.error for match in self.matches]

    @property
    def error_median(self):
        return median(self.errors)

    @property
    def error_max(self):
        return max(self.errors) if self.matches else None

    def as_dict(self):
        return {"tokens_true": self.num_true, "tokens_registered": self.num_found,
                "tokens_found": len(self.matches), "missed": self.missed,
                "duplicates": len(self.duplicates), "duplicate_names": self.duplicates,
                "false_tokens": len(self.false), "false_names": self.false,
                "error_median": self.error_median, "error_max": self.error_max,
                "matches": [{"true": m.true_name, "found": m.found_name, "error": m.error}
                            for m in self.matches]}


def median(values):
    """Median of a list of numbers, None for an empty one."""
    ordered = sorted(values)
    n = len(ordered)
    if n == 0:
        return None
    middle = n // 2
    return ordered[middle] if n % 2 else 0.5 * (ordered[middle - 1] + ordered[middle])


def to_map_frame(start, points):
    """World points (Point) moved into the map frame whose origin is the start pose (x, y, yaw)."""
    world_to_map = inverse(start)
    moved = []
    for point in points:
        x, y, _ = compose(world_to_map, (point.x, point.y, 0.0))
        moved.append(Point(point.name, x, y))
    return moved


def score_tokens(found, true, false_distance=FALSE_DISTANCE, duplicate_distance=DUPLICATE_DISTANCE):
    """Match found tokens (Points, in registration order) to true tokens (Points, same frame)."""
    claims = dict((t.name, []) for t in true)  # true name -> [(distance, found name)]
    false, duplicates = [], []
    for index, f in enumerate(found):
        if any(math.hypot(f.x - g.x, f.y - g.y) < duplicate_distance for g in found[:index]):
            duplicates.append(f.name)
        if not true:
            false.append(f.name)
            continue
        distance, nearest = min((math.hypot(f.x - t.x, f.y - t.y), t.name) for t in true)
        if distance > false_distance:
            false.append(f.name)
        else:
            claims[nearest].append((distance, f.name))
    matches, missed = [], []
    for t in sorted(true, key=lambda point: point.name):
        if not claims[t.name]:
            missed.append(t.name)
            continue
        ranked = sorted(claims[t.name])
        matches.append(Match(t.name, ranked[0][1], ranked[0][0]))
        duplicates.extend(name for _, name in ranked[1:] if name not in duplicates)
    return TokenScore(len(true), len(found), matches, missed, sorted(duplicates), false)


def split_at_jumps(points, max_step=MAX_STEP):
    """The polyline through points ((x, y, ...) tuples) cut where it jumps (teleports) into pieces."""
    pieces = []
    for a, b in zip([None] + list(points), points):
        if a is None or math.hypot(b[0] - a[0], b[1] - a[1]) > max_step:
            pieces.append([])
        pieces[-1].append(b)
    return pieces


def path_length(points, max_step=MAX_STEP):
    """Length (m) of the polyline through points ((x, y, ...) tuples), not counting jumps."""
    return sum(math.hypot(b[0] - a[0], b[1] - a[1])
               for piece in split_at_jumps(points, max_step) for a, b in zip(piece, piece[1:]))


def phase_durations(events, end_time):
    """Seconds spent in each phase.

    events: (time, phase) in time order, one per change; a phase lasts until
    the next event, the last one until end_time. A phase entered twice adds up.
    """
    durations = {}
    for (time, phase), following in zip(events, list(events[1:]) + [(end_time, None)]):
        durations[phase] = durations.get(phase, 0.0) + max(0.0, following[0] - time)
    return durations


def count_bumps(stamps, gap=BUMP_GAP):
    """Separate wall contacts among the simulator's per-step contact stamps (sorted)."""
    return sum(1 for before, t in zip([None] + list(stamps), stamps) if before is None or t - before > gap)


def longest_press(stamps, gap=PRESS_BREAK):
    """The longest time (s) the robot pressed on a wall: a run of contact ticks (sorted stamps) without a gap over gap."""
    longest, first = 0.0, None
    for before, t in zip([None] + list(stamps), stamps):
        if before is None or t - before > gap:
            first = t
        longest = max(longest, t - first)
    return longest


def closest_to_walls(world, trajectory):
    """The smallest gap (m) between the Burger's footprint and a wall along [t, x, y, yaw] poses.

    Bumps only count contacts; the gap shows how near the runs without one came.
    """
    if not len(trajectory):
        return None
    return world.footprint_gap(np.asarray(trajectory, dtype=float)[:, 1:4])


def stopped_by_itself(events):
    """Whether the last phase event says the run ended on its own."""
    return bool(events) and events[-1][1] in FINAL_PHASES


def run_metrics(run, start=None, found=None, world=None):
    """Every figure of one recorded run (a recording.Run) as a JSON-ready dict.

    start: the map frame's origin in the world (phase 1's start pose); with
    found (Points in the map frame, registration order) the tokens are scored.
    world: the World the run drove in, for the closest approach to its walls.
    Times are sim seconds since the simulator started; a run that did not
    stop by itself counts until its last update.
    """
    events = run.phase_events()
    stopped = stopped_by_itself(events)
    end = events[-1][0] if stopped else run.end_time
    durations = phase_durations(events, end)
    metrics = {"sim_time": end, "stopped_by_itself": stopped, "last_phase": events[-1][1] if events else None,
               "phase_times": dict((p, d) for p, d in durations.items() if p not in FINAL_PHASES),
               "distance": path_length([pose[1:] for pose in run.trajectory]),
               "bumps": count_bumps([t for t, _, _ in run.bumps]), "bump_messages": len(run.bumps),
               "longest_press": longest_press([t for t, _, _ in run.bumps])}
    if found is not None:
        true = to_map_frame(start, [Point(t["name"], t["x"], t["y"]) for t in run.true_tokens])
        metrics.update(score_tokens(found, true).as_dict())
    if world is not None:
        metrics["closest_to_walls"] = closest_to_walls(world, run.trajectory)
    if run.tour:
        metrics["tour"] = [visit["name"] for visit in run.tour]
    return metrics


def pose_at(trajectory, t):
    """The recorded [t, x, y, yaw] nearest time t (trajectory in time order, not empty)."""
    times = [pose[0] for pose in trajectory]
    index = int(np.clip(np.searchsorted(times, t), 1, len(times) - 1)) if len(times) > 1 else 0
    return min(trajectory[max(0, index - 1):index + 1], key=lambda pose: abs(pose[0] - t))


def robot_contact(run, t, others):
    """Whether run's bump at time t touched another robot: a robot of others (Runs) then stood with
    its body within reach of this one's (their poses are sampled, so with CONTACT_SLACK)."""
    if not run.trajectory:
        return False
    here = body_centre(*pose_at(run.trajectory, t)[1:])
    return any(math.hypot(*np.subtract(body_centre(*pose_at(other.trajectory, t)[1:]), here))
               <= 2.0 * BURGER_RADIUS + CONTACT_SLACK for other in others if other.trajectory)


def team_metrics(members, tokens):
    """The figures of a team's phase 2 (members: robot name -> recording.Run; tokens: the names in
    the token file) as a JSON-ready dict.

    tokens_visited: tokens some robot visited; visited_twice: tokens visited more than once;
    robot_contacts and wall_bumps: contact events (count_bumps) with another robot and with a
    wall; makespan: sim time when every one of tokens had been visited (None while one had not);
    done: sim time when the last robot was done (None while one is not): a robot still localizing
    when the others have visited every token has its part in done, not in makespan; distance:
    the robots' paths added up; visits: each robot's tour.
    """
    visits = dict((robot, [visit["name"] for visit in run.tour]) for robot, run in members.items())
    every_visit = [name for tour in visits.values() for name in tour]
    first_visit = {}    # token -> when a robot visited it first
    for visit in (visit for run in members.values() for visit in run.tour):
        first_visit[visit["name"]] = min(visit["t"], first_visit.get(visit["name"], visit["t"]))
    contacts = walls = 0
    for robot, run in members.items():
        others = [other for name, other in members.items() if name != robot]
        with_robot = [(t, robot_contact(run, t, others)) for t, _, _ in run.bumps]
        contacts += count_bumps([t for t, robot_hit in with_robot if robot_hit])
        walls += count_bumps([t for t, robot_hit in with_robot if not robot_hit])
    events = [run.phase_events() for run in members.values()]
    ends = [changes[-1][0] if stopped_by_itself(changes) else None for changes in events]
    return {"robots": len(members), "visits": visits, "tokens_visited": len(set(every_visit)),
            "visited_twice": len(every_visit) - len(set(every_visit)), "robot_contacts": contacts,
            "wall_bumps": walls,
            "makespan": max([first_visit[name] for name in tokens], default=0.0)
            if set(tokens) <= set(first_visit) else None,
            "done": None if None in ends else max(ends),
            "distance": sum(path_length([pose[1:] for pose in run.trajectory]) for run in members.values())}


def lost_walls(world, grid_data, origin, resolution, map_in_world=None, step=0.01, min_length=0.1,
               displacement=None):
    """Stretches of true wall the map has lost: [(length m, (x, y) in the map frame)], longest first.

    A point inside a wall (sampled every step metres) is lost when no
    occupied or unknown cell, what a planner takes for an obstacle, lies
    within one cell of the cell holding it: a planner would drive through.
    Touching lost points form a stretch, as long as its longer extent;
    stretches shorter than min_length are left out (the planner's
    inflation closes them). grid_data: the map's cells (map_io values);
    origin: the lower-left corner (x, y) of cell (0, 0); map_in_world: the
    map frame's pose in the world (default: the start). displacement: where
    the map puts each true point, (dx, dy) = displacement(xs, ys) in the map
    frame (sim_runs.DisplacementField); without it a map SLAM turned by a
    degree shows stretches of every far wall as lost.
    """
    data = np.asarray(grid_data)
    blocking = ndimage.binary_dilation((data == OCCUPIED) | (data == UNKNOWN), np.ones((3, 3), bool))
    xmin, ymin, xmax, ymax = world.bounds
    wx, wy = np.meshgrid(np.arange(xmin, xmax, step), np.arange(ymin, ymax, step))
    solid = world.is_solid(wx.ravel(), wy.ravel()).reshape(wx.shape)
    x0, y0, yaw = world.start if map_in_world is None else map_in_world
    c, s = math.cos(yaw), math.sin(yaw)
    xs = c * (wx - x0) + s * (wy - y0)
    ys = -s * (wx - x0) + c * (wy - y0)
    if displacement is not None:
        dx, dy = displacement(xs, ys)
        xs, ys = xs + dx, ys + dy
    cols = np.floor((xs - origin[0]) / resolution).astype(int)
    rows = np.floor((ys - origin[1]) / resolution).astype(int)
    inside = (rows >= 0) & (rows < data.shape[0]) & (cols >= 0) & (cols < data.shape[1])
    lost = np.zeros(solid.shape, bool)   # beyond the map: never seen, and no way there either
    seen = solid & inside
    lost[seen] = ~blocking[rows[seen], cols[seen]]
    labels, count = ndimage.label(lost, np.ones((3, 3), bool))
    stretches = []
    for i, box in enumerate(ndimage.find_objects(labels)):
        length = step * max(box[0].stop - box[0].start, box[1].stop - box[1].start)
        if length >= min_length:
            r, k = ndimage.center_of_mass(labels[box] == i + 1)
            r, k = int(round(r)) + box[0].start, int(round(k)) + box[1].start
            stretches.append((length, (float(xs[r, k]), float(ys[r, k]))))
    return sorted(stretches, reverse=True)
