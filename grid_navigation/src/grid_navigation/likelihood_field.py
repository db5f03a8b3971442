"""Likelihood-field laser model (Probabilistic Robotics, section 6.4).

Each beam end point is looked up in a precomputed field holding, for every
map cell, the log likelihood of a beam ending there:

    p(z) = z_hit * exp(-d^2 / (2 sigma_hit^2)) + z_rand / range_max

where d is the distance from the cell to the nearest occupied cell, capped
at ``max_dist`` (amcl's laser_likelihood_max_dist). As in amcl the Gaussian
is left unnormalised, so z_hit and z_rand weigh "close to a wall" against
"anything at all" directly. End points outside the map score only the
random part.

The distance transform measures from cell centre to cell centre, but a beam
reflects off the face of an occupied cell, half a cell nearer; subtracting
that half cell keeps coarse (5 cm) maps from pushing every wall outwards.

Beams reading 0.0 (the LDS-01's "no return"), NaN, inf, below range_min or
at range_max carry no position information about a wall and are skipped, as
amcl skips max-range readings.
"""

import math

import numpy as np
from scipy import ndimage

from grid_navigation.costmap import OCCUPIED_THRESHOLD


def occupied_cells(data):
    """Bool grid of the cells a map_server map calls occupied, from OccupancyGrid values."""
    return np.asarray(data) >= OCCUPIED_THRESHOLD


class LikelihoodField(object):
    """Log beam likelihoods over an occupancy grid, for many poses at once.

    occupied: bool grid (rows, cols), row 0 at the bottom (smallest y).
    resolution: metres per cell; origin: (x, y, yaw) of cell (0, 0)'s
    lower-left corner, as in a map_server map.
    """

    def __init__(self, occupied, resolution, origin=(0.0, 0.0, 0.0), z_hit=0.95, z_rand=0.05,
                 sigma_hit=0.2, max_dist=2.0, range_max=3.5):
        occupied = np.asarray(occupied, dtype=bool)
        self.resolution = float(resolution)
        self.origin = tuple(float(v) for v in origin)
        self.shape = occupied.shape
        if occupied.any():
            distance = ndimage.distance_transform_edt(~occupied) * self.resolution
            distance = np.maximum(distance - 0.5 * self.resolution, 0.0)
        else:
            distance = np.full(occupied.shape, np.inf)
        distance = np.minimum(distance, max_dist)
        self.distance = distance
        random_part = z_rand / range_max
        likelihood = z_hit * np.exp(-distance ** 2 / (2.0 * sigma_hit ** 2)) + random_part
        # One extra entry after the flattened grid scores end points off the map.
        self._log_table = np.append(np.log(likelihood).ravel(), math.log(random_part))
        self.log_random = math.log(random_part)

    def cell_indices(self, xs, ys):
        """Flat indices into the field for world points; off-map points get the last slot."""
        x0, y0, yaw = self.origin
        dx, dy = xs - x0, ys - y0
        if yaw != 0.0:   # map_server maps have none; the turn costs as much as the rest
            c, s = math.cos(yaw), math.sin(yaw)
            dx, dy = c * dx + s * dy, -s * dx + c * dy
        cols = np.floor(dx / self.resolution).astype(np.int64)
        rows = np.floor(dy / self.resolution).astype(np.int64)
        rows_n, cols_n = self.shape
        inside = (rows >= 0) & (rows < rows_n) & (cols >= 0) & (cols < cols_n)
        return np.where(inside, rows * cols_n + cols, rows_n * cols_n)

    def log_likelihoods(self, poses, ranges, angles):
        """Log likelihood of each beam from each sensor pose, shape (poses, beams).

        poses: (N, 3) sensor poses in the map frame; ranges, angles: the
        beams to use (already filtered, see ``usable_beams``), angles in the
        sensor frame.
        """
        poses = np.asarray(poses, dtype=float)
        # End points in the sensor frame, turned by each pose's yaw: a cos and sin per pose, not per beam.
        bx, by = ranges * np.cos(angles), ranges * np.sin(angles)
        c, s = np.cos(poses[:, 2:3]), np.sin(poses[:, 2:3])
        xs = poses[:, 0:1] + c * bx - s * by
        ys = poses[:, 1:2] + s * bx + c * by
        return self._log_table[self.cell_indices(xs, ys)]


def usable_beams(ranges, angles, range_min, range_max, max_beams):
    """At most max_beams evenly spread beams with a real return: (ranges, angles).

    Invalid beams are dropped before the spread is chosen, so a scan with
    many 0.0 readings still contributes max_beams valid ones when it has them.
    """
    ranges = np.asarray(ranges, dtype=float)
    angles = np.asarray(angles, dtype=float)
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(ranges) & (ranges >= max(range_min, 1e-6)) & (ranges < range_max)
    index = np.nonzero(valid)[0]
    if max_beams > 0 and len(index) > max_beams:
        index = index[np.linspace(0, len(index) - 1, max_beams).round().astype(np.int64)]
    return ranges[index], angles[index]
