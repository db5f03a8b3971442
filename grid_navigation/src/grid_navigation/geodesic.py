"""Shortest paths for a round robot on a free-space grid.

The free configuration space is every point at least the robot's radius from
a solid region: of the map the planner sees (``costmap_free_space``: the
cells not closer than the inscribed radius), or of a simulator world for the
benchmarks (labyrinth_sim.world_map.world_free_space). Distances are
Dijkstra's on a fine grid whose moves are all steps
(dr, dc) with |dr|, |dc| <= 3 and gcd 1: 32 directions, no two more than
18.4 deg apart, so a straight line is overestimated by at most
1 / cos(9.2 deg) - 1 = 1.3 %, far less than the 8 % of an 8-connected grid.
A move is allowed when the cells it passes through are all free.
"""

import math

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from grid_navigation.costmap import INSCRIBED

MAX_STEP = 3


def moves():
    """(dr, dc) of the 32 grid moves."""
    return [(dr, dc) for dr in range(-MAX_STEP, MAX_STEP + 1) for dc in range(-MAX_STEP, MAX_STEP + 1)
            if (dr or dc) and math.gcd(abs(dr), abs(dc)) == 1]


def costmap_free_space(costmap):
    """(free grid, origin) of a costmap's cells outside the inscribed band.

    Only for costmaps without rotation, like every map the robot makes.
    """
    return costmap.costs < INSCRIBED, costmap.origin[:2]


class FreeSpace(object):
    """A costmap's free space (``costmap_free_space``), and the nearest free cell to any point.

    The grid is cropped to the free cells' bounding box: Dijkstra builds a
    graph over every cell it is given, and a map is mostly unknown space
    round them. ``free``, ``resolution`` and ``origin`` (x, y of cell (0, 0)'s
    lower-left corner) are what geodesic_distances takes.

    A point outside free space (a robot pressed against a wall, a token
    recorded closer to one than the robot's radius) snaps to the nearest free
    cell's centre, if that is within the radius asked for: the robot can
    stand on such a token from a few cm away, though a planner refuses the
    token itself as a goal.
    """

    def __init__(self, costmap):
        free, origin = costmap_free_space(costmap)
        rows, cols = np.nonzero(free)
        if not len(rows):
            raise ValueError("the map has no free space for the robot")
        self.free = free[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
        self.resolution = float(costmap.resolution)
        self.origin = (origin[0] + cols.min() * self.resolution, origin[1] + rows.min() * self.resolution)
        _, (self._nearest_row, self._nearest_col) = ndimage.distance_transform_edt(
            ~self.free, return_indices=True)

    def cell_centre(self, row, col):
        """World point of a cell's centre."""
        return (self.origin[0] + (col + 0.5) * self.resolution,
                self.origin[1] + (row + 0.5) * self.resolution)

    def snap(self, x, y, radius):
        """(row, col, step): the free cell of (x, y) and the distance to get there; None beyond radius.

        A point in a free cell is measured from that cell's centre, like
        every length of a geodesic field (step 0). Any other point goes to
        the nearest free cell's centre.
        """
        row = int(math.floor((y - self.origin[1]) / self.resolution))
        col = int(math.floor((x - self.origin[0]) / self.resolution))
        rows, cols = self.free.shape
        if 0 <= row < rows and 0 <= col < cols and self.free[row, col]:
            return row, col, 0.0
        inside = min(max(row, 0), rows - 1), min(max(col, 0), cols - 1)
        row, col = int(self._nearest_row[inside]), int(self._nearest_col[inside])
        cx, cy = self.cell_centre(row, col)
        step = math.hypot(cx - x, cy - y)
        return None if step > radius else (row, col, step)

    def open_point(self, x, y, radius):
        """Where the robot's centre goes to stand on (x, y): the point itself when it is free,
        else the nearest free cell's centre; None when there is none within radius."""
        snapped = self.snap(x, y, radius)
        if snapped is None:
            return None
        row, col, step = snapped
        return (x, y) if step == 0.0 else self.cell_centre(row, col)

    def distances_from(self, point):
        """Geodesic distance (m) from a free point to every cell of the grid."""
        return geodesic_distances(self.free, self.resolution, self.origin, point)

    def distance_at(self, distances, point):
        """A field's distance to a world point (inf where unreachable or off the grid)."""
        return distance_at(distances, self.resolution, self.origin, point)


def _shifted(grid, dr, dc):
    """grid[r + dr, c + dc] at every (r, c); False off the grid."""
    out = np.zeros_like(grid)
    rows, cols = grid.shape
    out[max(-dr, 0):rows - max(dr, 0), max(-dc, 0):cols - max(dc, 0)] = \
        grid[max(dr, 0):rows + min(dr, 0), max(dc, 0):cols + min(dc, 0)]
    return out


def geodesic_distances(free, resolution, origin, start):
    """Shortest free-space distance (m) from world point start to every cell."""
    rows, cols = free.shape
    index = np.arange(rows * cols).reshape(rows, cols)
    sources, targets, lengths = [], [], []
    for dr, dc in moves():
        allowed = free & _shifted(free, dr, dc)
        # Cells the move's segment passes through, sampled at a quarter cell.
        steps = 4 * max(abs(dr), abs(dc))
        for k in range(1, steps):
            allowed &= _shifted(free, int(round(dr * k / steps)), int(round(dc * k / steps)))
        r, c = np.nonzero(allowed)
        sources.append(index[r, c])
        targets.append(index[r + dr, c + dc])
        lengths.append(np.full(len(r), math.hypot(dr, dc) * resolution))
    graph = coo_matrix((np.concatenate(lengths), (np.concatenate(sources), np.concatenate(targets))),
                       shape=(rows * cols, rows * cols)).tocsr()
    row = int((start[1] - origin[1]) / resolution)
    col = int((start[0] - origin[0]) / resolution)
    if not (0 <= row < rows and 0 <= col < cols and free[row, col]):
        raise ValueError("start (%.2f, %.2f) is not in free space" % (start[0], start[1]))
    return dijkstra(graph, indices=index[row, col]).reshape(rows, cols)


def distance_at(distances, resolution, origin, point):
    """The reference distance to a world point (inf where unreachable or off the grid)."""
    row = int(math.floor((point[1] - origin[1]) / resolution))
    col = int(math.floor((point[0] - origin[0]) / resolution))
    if not (0 <= row < distances.shape[0] and 0 <= col < distances.shape[1]):
        return math.inf
    return float(distances[row, col])
