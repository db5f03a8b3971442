"""Judging a phase 2 run in the simulator against the ground truth (tests and benchmarks only).

The mission never sees the truth; this module does, after the fact:

- ``random_start``: a kidnapped start pose in a simulator world, clear of
  the walls and with every token reachable on the map;
- ``MapDisplacement``: how far a map phase 1 built has moved its walls
  near a pose, which no localizer on that map can make up for;
- ``RunRecord``: the true poses (/sim/true_pose), the inspector's log lines
  and the bumps of one run, turned into figures: localization error and
  time, tour time, driven length, whether the robot stood on each token it
  reported, and the optimal tour length from the true pose where the tour
  began (geodesics and Held-Karp from token_inspector itself).

Poses of the truth are in the world frame ``sim_world``; the map frame is
``map_in_world`` within it (identity for a map_server map used as the world,
phase 1's start pose for a map phase 1 built).
"""

import math
import re

import numpy as np
from scipy.spatial import cKDTree

from grid_navigation.likelihood_field import LikelihoodField, occupied_cells
from grid_navigation.planar import compose, inverse, normalize_angle
from labyrinth_sim.lidar import RANGE_MAX, RANGE_MIN, Lidar
from labyrinth_sim.pixy import PixyModel
from labyrinth_sim.world import Token
from map_files.map_io import OccupancyMap, corner_of_centred_origin, load_map
from token_detector.pixy_detector import PIXY_FORWARD
from token_inspector import tour
from token_inspector.geodesic import GeodesicMap, TokenDistances
from token_inspector.schedule import load_tokens
from token_inspector.visit import pixy_point

PIXY = PixyModel()
# The Pixy detector keeps "on token" through empty_limit (5) empty 50 Hz messages, so the
# sighting a visit names may be this long (s) after the Pixy last saw the token.
HELD_SIGHTING = 0.1
# The truth comes at 30 Hz, the Pixy at 50 Hz: a sighting between two truth samples shows only
# in the sample after it (7token_round run 8, seed 100: a view 8.8 cm from the centre saw the
# edge at 24.84 s, truth at 24.83 and 24.87 s).
TRUTH_PERIOD = 1.0 / 30.0
START_CLEARANCE = 0.05   # m between the robot's footprint and any wall at the start
FOOTPRINT_RADIUS = 0.105
FOOTPRINT_OFFSET = -0.032   # footprint centre ahead of base_footprint

# MapDisplacement scores scans with phase 2's amcl sensor model (param/amcl.yaml;
# laser_likelihood_max_dist is TurtleBot3's), the mean beam log likelihood weighed as this
# many independent beams (amcl multiplies all 60 of its beams, which makes the posterior
# over offsets needlessly sharp for a mean).
AMCL_Z_HIT, AMCL_Z_RAND, AMCL_SIGMA_HIT, AMCL_MAX_DIST = 0.95, 0.05, 0.1, 2.0
INDEPENDENT_BEAMS = 30.0

# MapDisplacement's search about the rigid pose: a SLAM map turned by a degree is 12 cm off 7 m
# from where it began (gmapping, lab world), so a coarse search that far finds the place, and
# a fine one about it the mean (one wide fine search spreads it by up to a cm).
DISPLACEMENT_REACH = 0.16        # m, the coarse search
DISPLACEMENT_COARSE_STEP = 0.02  # m
DISPLACEMENT_FINE_REACH = 0.06   # m about the coarse search's best offset
DISPLACEMENT_STEP = 0.005        # m
DISPLACEMENT_YAW_REACH = 0.04    # rad
DISPLACEMENT_YAW_STEP = 0.01     # rad

LOCALIZED = re.compile(r"inspector: localized at \((\S+), (\S+), (\S+)\) at t=(\S+) s")
ON_TOKEN = re.compile(r"inspector: on token (\d+) \(\w+ at t=(\S+) s\)")
VISITED = re.compile(r"inspector: token (\d+) visited")
NEXT_TOKEN = re.compile(r"inspector: next token (\d+) at")
GIVEN_UP = re.compile(r"inspector: token (\d+) not reached in \S+ s; the scheduler gave it up")
STOPPED = "inspector: stopped without tokens"


def map_distances(map_yaml, token_file):
    """TokenDistances on a saved map for the tokens of a token file, as the pathfinder has them."""
    grid = load_map(map_yaml)
    return TokenDistances(GeodesicMap(grid.data, grid.resolution, grid.origin),
                          load_tokens(token_file))


def reaches_all(distances, map_in_world=(0.0, 0.0, 0.0)):
    """reachable(x, y) for random_start: every token has a finite path from the world point."""
    world_to_map = inverse(map_in_world)

    def reachable(x, y):
        mx, my, _ = compose(world_to_map, (x, y, 0.0))
        try:
            return all(math.isfinite(distances.path_length(mx, my, name)) for name in distances.names())
        except ValueError:
            return False
    return reachable


def random_start(world, reachable, rng, tries=10000):
    """(x, y, yaw) in the world frame: footprint clear of walls, reachable(x, y) true."""
    x0, y0, x1, y1 = world.bounds
    for _ in range(tries):
        x, y, yaw = rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-math.pi, math.pi)
        cx, cy, _ = compose((x, y, yaw), (FOOTPRINT_OFFSET, 0.0, 0.0))
        clear = world.distance_to_walls(np.array([cx]), np.array([cy]))[0]
        if clear > FOOTPRINT_RADIUS + START_CLEARANCE and not world.footprint_collides(x, y, yaw) \
                and reachable(x, y):
            return x, y, yaw
    raise ValueError("no free, reachable start pose found in %d tries" % tries)


def map_as_localized(grid):
    """The map (map_io.OccupancyMap) as amcl reads it.

    amcl takes the file's origin for the centre of cell (0, 0), as gmapping
    writes it; costmap_2d and rviz for its lower-left corner (map_io). Read
    the other way, a map is half a cell off (1.4 cm at gmapping's 2 cm cells,
    3.5 cm at 5 cm), and so is every score against it.
    """
    return OccupancyMap(grid.data, grid.resolution, corner_of_centred_origin(grid.origin, grid.resolution))


class MapDisplacement(object):
    """Where a map's walls put a robot that truly stands at a pose.

    A map phase 1 built is not the world moved rigidly by map_in_world: its
    walls carry SLAM's pose error of when they were mapped, snapped to the
    map's cells. A localizer can only be as right as the map, so its true
    error there includes this displacement. ``at(pose)`` scores a noiseless
    scan of the world from the true pose (map frame) on the localizer's own
    likelihood field of the map (amcl's sensor model, AMCL_*) over sensor
    poses within DISPLACEMENT_REACH of the rigid one, then finer about the
    best of them, and returns the
    posterior mean offset (dx, dy, dyaw) in the map frame: within 1.5 cm on a
    map rasterised from the world. grid: the map as the localizer reads it
    (map_as_localized).
    """

    def __init__(self, world, grid, map_in_world):
        self.field = LikelihoodField(occupied_cells(grid.data), grid.resolution, grid.origin, AMCL_Z_HIT,
                                     AMCL_Z_RAND, AMCL_SIGMA_HIT, AMCL_MAX_DIST, RANGE_MAX)
        self.lidar = Lidar(world, noise=False)
        self.map_in_world = map_in_world
        self.world_to_map = inverse(map_in_world)
        yaws = np.arange(-DISPLACEMENT_YAW_REACH, DISPLACEMENT_YAW_REACH + 1e-9, DISPLACEMENT_YAW_STEP)
        self.coarse = offset_grid(DISPLACEMENT_REACH, DISPLACEMENT_COARSE_STEP, yaws)
        self.fine = offset_grid(DISPLACEMENT_FINE_REACH, DISPLACEMENT_STEP, yaws)

    def at(self, map_pose):
        sensor = self.lidar.sensor_pose(compose(self.map_in_world, map_pose))
        ranges = self.lidar.true_ranges(*sensor)
        usable = np.isfinite(ranges) & (ranges >= RANGE_MIN) & (ranges <= RANGE_MAX)
        ranges, angles = ranges[usable], self.lidar.beam_angles[usable]
        rigid = np.array(compose(self.world_to_map, sensor))

        def log_scan(offsets):
            log_beams = self.field.log_likelihoods(offsets + rigid, ranges, angles)
            return log_beams.mean(axis=1) * INDEPENDENT_BEAMS

        best = self.coarse[np.argmax(log_scan(self.coarse))]
        offsets = self.fine + (best[0], best[1], 0.0)
        scores = log_scan(offsets)
        weights = np.exp(scores - scores.max())
        return tuple(np.dot(weights, offsets) / weights.sum())


NEAREST_SAMPLES = 4


class DisplacementField(object):
    """A MapDisplacement sampled on a lattice of free poses, for whole walls at once.

    Called with map-frame points (xs, ys arrays), it returns for each the
    (dx, dy) of the nearest lattice samples, weighed by inverse distance:
    where the map puts what truly lies there (each sample is a few mm
    uncertain, so one alone makes the figure jump). spacing: the lattice
    step (m, in the world); samples keep clearance (m) from every wall, so
    the scan is one the robot could take.
    """

    def __init__(self, displacement, world, spacing=0.3, clearance=0.15):
        self.spacing = float(spacing)
        x0, y0, x1, y1 = world.bounds
        wx, wy = np.meshgrid(np.arange(x0 + spacing / 2, x1, spacing), np.arange(y0 + spacing / 2, y1, spacing))
        wx, wy = wx.ravel(), wy.ravel()
        free = ~world.is_solid(wx, wy) & (world.distance_to_walls(wx, wy) >= clearance)
        samples = [compose(displacement.world_to_map, (x, y, 0.0))[:2] for x, y in zip(wx[free], wy[free])]
        self.points = np.array(samples).reshape(-1, 2)
        self.offsets = np.array([displacement.at((x, y, 0.0))[:2] for x, y in self.points]).reshape(-1, 2)
        self.tree = cKDTree(self.points) if len(self.points) else None

    def __call__(self, xs, ys):
        xs, ys = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
        if self.tree is None:
            return np.zeros(xs.shape), np.zeros(ys.shape)
        flat = np.stack([xs.ravel(), ys.ravel()], axis=1)
        distances, nearest = self.tree.query(flat, k=min(NEAREST_SAMPLES, len(self.points)))
        weights = 1.0 / (distances.reshape(len(flat), -1) + self.spacing / 4.0)
        weights /= weights.sum(axis=1, keepdims=True)
        nearest = nearest.reshape(len(flat), -1)
        return ((weights * self.offsets[nearest, 0]).sum(axis=1).reshape(xs.shape),
                (weights * self.offsets[nearest, 1]).sum(axis=1).reshape(ys.shape))


def offset_grid(reach, step, yaws):
    """(dx, dy, dyaw) offsets: x and y within reach (m) in steps, each with every yaw."""
    steps = np.arange(-reach, reach + 1e-9, step)
    return np.array([(dx, dy, dyaw) for dx in steps for dy in steps for dyaw in yaws])


def true_tokens_in_map(world, map_in_world, found):
    """For each found token (name, x, y in the map frame): the nearest true token, in the map frame.

    The result maps the found name to a labyrinth_sim Token of that name at
    the true position (with the true size and yaw), for ``unstood_tokens``:
    a map phase 1 built names its tokens in the order it found them.
    """
    world_to_map = inverse(map_in_world)
    true = [(token, compose(world_to_map, (token.x, token.y, token.yaw))) for token in world.tokens]
    result = {}
    for name, x, y in found:
        token, pose = min(true, key=lambda item: math.hypot(item[1][0] - x, item[1][1] - y))
        result[name] = Token(name, pose[0], pose[1], token.size, pose[2])
    return result


def optimal_tour(distances, start_xy):
    """Length (m) of the shortest open tour from start_xy (map frame) over every token the robot can stand on."""
    names = distances.names()
    start = np.array([distances.path_length(start_xy[0], start_xy[1], n) for n in names])
    lengths = np.array([[distances.path_length(*distances.positions[a], b) for b in names]
                        for a in names])
    costs = 0.5 * (lengths + lengths.T)
    order = tour.shortest_tour(start, costs)
    return tour.tour_length(order, start, costs)


def on_token_by_truth(true_pose, token):
    """Does the true pose stand on the token (a labyrinth_sim world Token)?

    The base within the token's extent, or the simulated Pixy's view overlapping it.
    """
    base = math.hypot(true_pose[0] - token.x, true_pose[1] - token.y)
    return base <= token.size / 2.0 or bool(PIXY.observe(true_pose, [token]))


class RunRecord(object):
    """What happened in one run; stamps in sim seconds.

    map_in_world: the map frame's pose in sim_world.
    """

    def __init__(self, map_in_world=(0.0, 0.0, 0.0)):
        self.world_to_map = inverse(map_in_world)
        self.truth = []        # (stamp, (x, y, yaw) in the map frame)
        self.localized = None  # (stamp, estimate (x, y, yaw))
        self.started = None    # stamp of the first truth sample
        self.on_token = []     # (stamp of the evidence, name)
        self.visited = []      # (stamp, name)
        self.goals = []        # (stamp, name) of each token the scheduler gave
        self.finished = None   # stamp of Finished (every token visited)
        self.stopped = None    # stamp of the inspector's end without some tokens
        self.given_up = []     # names of the tokens the scheduler gave up
        self.bumps = 0

    def add_truth(self, stamp, world_pose):
        if self.started is None:
            self.started = stamp
        self.truth.append((stamp, compose(self.world_to_map, world_pose)))

    def add_log(self, stamp, text):
        """One of the inspector's log lines."""
        match = LOCALIZED.search(text)
        if match and self.localized is None:
            # The estimate's stamp, not the log line's: the robot moved on in between.
            values = [float(v) for v in match.groups()]
            self.localized = (values[3], tuple(values[:3]))
        match = ON_TOKEN.search(text)
        if match:
            # Judged at the evidence's stamp: the line may be logged well after it.
            self.on_token.append((float(match.group(2)), int(match.group(1))))
        match = VISITED.search(text)
        if match:
            self.visited.append((stamp, int(match.group(1))))
        match = NEXT_TOKEN.search(text)
        if match:
            self.goals.append((stamp, int(match.group(1))))
        match = GIVEN_UP.search(text)
        if match:
            self.given_up.append(int(match.group(1)))
        if text.strip() == "Finished" and self.finished is None:
            self.finished = stamp
        if text.startswith(STOPPED) and self.stopped is None:
            self.stopped = stamp

    def heading_for_next(self):
        """Has the scheduler given a goal since the last visit (and so heard of that visit)?"""
        return bool(self.goals) and (not self.visited or self.goals[-1][0] >= self.visited[-1][0])

    def true_pose_at(self, stamp):
        """The true pose (map frame) sampled nearest to stamp."""
        stamps = np.array([s for s, _ in self.truth])
        return self.truth[int(np.argmin(np.abs(stamps - stamp)))][1]

    def localization_error(self, displacement=None):
        """(position error m, yaw error rad) of the estimate that passed the gate.

        displacement: a MapDisplacement, to judge the estimate against where
        the map puts the true pose rather than against the true pose.
        """
        stamp, estimate = self.localized
        truth = self.true_pose_at(stamp)
        if displacement is not None:
            truth = tuple(np.add(truth, displacement.at(truth)))
        return (math.hypot(estimate[0] - truth[0], estimate[1] - truth[1]),
                abs(normalize_angle(estimate[2] - truth[2])))

    def driven(self, since, until):
        """True path length (m) between two stamps."""
        points = np.array([pose[:2] for stamp, pose in self.truth if since <= stamp <= until])
        if len(points) < 2:
            return 0.0
        return float(np.hypot(*np.diff(points, axis=0).T).sum())

    def unstood_tokens(self, tokens):
        """Names reported as reached although the truth was not on the token.

        tokens: name -> labyrinth_sim world Token in the map frame.
        """
        return [name for stamp, name in self.on_token
                if not any(on_token_by_truth(pose, tokens[name]) for when, pose in self.truth
                           if stamp - HELD_SIGHTING <= when <= stamp + TRUTH_PERIOD)]

    def describe_visits(self, tokens):
        """Per reported token: its name and the true base and Pixy view distances (m) to it."""
        lines = []
        for stamp, name in self.on_token:
            pose = self.true_pose_at(stamp)
            view = pixy_point(pose, PIXY_FORWARD)
            x, y = tokens[name].x, tokens[name].y
            lines.append("%d: base %.3f, pixy %.3f" % (name, math.hypot(pose[0] - x, pose[1] - y),
                                                       math.hypot(view[0] - x, view[1] - y)))
        return "; ".join(lines)
