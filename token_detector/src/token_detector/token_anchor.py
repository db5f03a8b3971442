"""Keep a registered token where the current SLAM map puts it.

gmapping does not only correct the robot's pose: when it resamples onto a
particle with another history it redraws whole parts of the map 10-20 cm
away (random:1:angled on the real stack: the first five tokens of one
region ended 17-25 cm off their place on the final map, and the search
registered each of them a second time when it crossed them again). A token
kept at the map coordinates of its capture is right for the map of that
moment only.

So a token keeps the LiDAR scan of its capture and the pose the scan was
placed with. ``relocate`` matches that scan to a later map (a likelihood
field, as amcl's sensor model scores beams, with a weak prior on small
corrections), coarse then fine, and moves the token with the correction.
A scan that matches nowhere well (too few returns, an open room out of
range) leaves the token where it is.
"""

from collections import namedtuple

import numpy as np
from scipy.ndimage import distance_transform_edt

from grid_navigation.likelihood_field import occupied_cells
from grid_navigation.planar import compose, inverse, transform_points
from map_files.map_io import corner_of_centred_origin

Anchor = namedtuple("Anchor", "pose points")
Anchor.__doc__ = """Capture scan: map pose (x, y, yaw) the scan was placed with, and its
returns ((N, 2) array) in that pose's frame."""

SIGMA_HIT = 0.05            # m; a return this far from a wall counts ~0.6 as much
Z_HIT, Z_RAND = 0.95, 0.05  # a return on no wall (a person, a stale wall) costs little
PRIOR_SIGMA = 0.15          # m and rad-at-1-m; among equal matches the smallest correction wins
REACH = 0.30                # m searched around the capture pose
YAW_REACH = 0.08            # rad
COARSE_STEP, FINE_STEP = 0.03, 0.01
YAW_STEP = 0.04            # rad, coarse; the fine search halves it twice
MIN_POINTS = 30             # fewer returns than this pin nothing down
MIN_MATCHED = 0.5           # share of returns within 2 sigma of a wall at the best correction
MAX_POINTS = 120            # returns used (evenly thinned): enough, and cheap


def offsets(reach, step, yaw_reach, yaw_step):
    """(dx, dy, dyaw) candidates of a box search, the zero correction included."""
    steps = np.arange(-reach, reach + 1e-9, step)
    steps = steps - steps[np.argmin(np.abs(steps))]
    yaws = np.arange(-yaw_reach, yaw_reach + 1e-9, yaw_step)
    yaws = yaws - yaws[np.argmin(np.abs(yaws))]
    return np.array(np.meshgrid(steps, steps, yaws, indexing="ij")).reshape(3, -1).T


class WallDistance(object):
    """Distance (m) from any map point to the nearest occupied cell of an OccupancyMap.

    The map is read as gmapping writes it, with its origin at the centre of
    cell (0, 0): its pose estimates use that convention, and a map read by
    the corner would pull every relocated token half a cell (1.4 cm at 2 cm
    cells) off its registration.
    """

    def __init__(self, grid):
        occupied = occupied_cells(grid.data)
        self.resolution = grid.resolution
        self.map_to_grid = inverse(corner_of_centred_origin(grid.origin, grid.resolution))
        if occupied.any():
            self.distance = distance_transform_edt(~occupied) * grid.resolution
        else:
            self.distance = np.full(grid.data.shape, np.inf)

    def at(self, xy):
        """Distances at map points xy ((..., 2) array); inf off the map."""
        x0, y0, yaw0 = self.map_to_grid
        c, s = np.cos(yaw0), np.sin(yaw0)
        gx = x0 + c * xy[..., 0] - s * xy[..., 1]
        gy = y0 + s * xy[..., 0] + c * xy[..., 1]
        col = np.floor(gx / self.resolution).astype(int)
        row = np.floor(gy / self.resolution).astype(int)
        rows, cols = self.distance.shape
        inside = (row >= 0) & (row < rows) & (col >= 0) & (col < cols)
        result = np.full(col.shape, np.inf)
        result[inside] = self.distance[row[inside], col[inside]]
        return result


def log_scores(walls, anchor, candidates):
    """Per (dx, dy, dyaw) correction of the anchor's pose: the scan's log likelihood plus the prior,
    and each return's distance to the nearest wall."""
    x, y, yaw = anchor.pose
    points = np.asarray(anchor.points, dtype=float)
    # The returns in the map frame, relative to the scan pose's position (the correction turns about it).
    rel = transform_points((0.0, 0.0, yaw), points)
    dyaw = candidates[:, 2:3]
    cd, sd = np.cos(dyaw), np.sin(dyaw)
    px = x + candidates[:, 0:1] + cd * rel[:, 0] - sd * rel[:, 1]
    py = y + candidates[:, 1:2] + sd * rel[:, 0] + cd * rel[:, 1]
    d = walls.at(np.stack([px, py], axis=-1))
    beams = np.log(Z_HIT * np.exp(-0.5 * (d / SIGMA_HIT) ** 2) + Z_RAND)
    prior = -0.5 * (np.hypot(candidates[:, 0], candidates[:, 1]) ** 2 + candidates[:, 2] ** 2) / PRIOR_SIGMA ** 2
    return beams.sum(axis=1) + prior, d


def correction(walls, anchor):
    """(dx, dy, dyaw) that puts the anchor's scan on the map's walls; None when the scan pins nothing."""
    points = np.asarray(anchor.points, dtype=float)
    if len(points) < MIN_POINTS:
        return None
    if len(points) > MAX_POINTS:
        points = points[np.linspace(0, len(points) - 1, MAX_POINTS).astype(int)]
    anchor = Anchor(anchor.pose, points)
    coarse = offsets(REACH, COARSE_STEP, YAW_REACH, YAW_STEP)
    scores, _ = log_scores(walls, anchor, coarse)
    best = coarse[np.argmax(scores)]
    fine = offsets(COARSE_STEP, FINE_STEP, YAW_STEP / 2.0, YAW_STEP / 4.0) + best
    scores, distances = log_scores(walls, anchor, fine)
    index = int(np.argmax(scores))
    if np.mean(distances[index] < 2.0 * SIGMA_HIT) < MIN_MATCHED:
        return None
    return tuple(float(v) for v in fine[index])


def relocate(walls, anchor, xy):
    """Map point xy, taken with the anchor's scan, moved as the map moved the scan; xy itself when unmatched."""
    corrected = correction(walls, anchor)
    if corrected is None:
        return tuple(xy)
    dx, dy, dyaw = corrected
    x, y, yaw = anchor.pose
    # The point in the capture pose's frame, put back at the corrected pose.
    local = compose(inverse(anchor.pose), (xy[0], xy[1], 0.0))
    moved = compose((x + dx, y + dy, yaw + dyaw), local)
    return moved[0], moved[1]
