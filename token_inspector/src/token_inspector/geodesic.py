"""Path lengths on the map between the robot and the tokens.

The robot's centre may go where grid_navigation's planner lets it: the cells
of the inflated costmap outside the inscribed band (grid_navigation's
FreeSpace).
Lengths are grid_navigation's reference geodesic on that free space: Dijkstra
with 32 move directions, at most 1.3 % above the true shortest path. One
Dijkstra run from a token gives its distance to every cell at once, so
``TokenDistances`` keeps one such field per token and answers any
"from (x, y) to token k" by a lookup: the whole distance matrix and every
robot-to-token row cost n runs, once per map.

A point inside the inscribed band (a robot pressed against a wall, a token
recorded close to one) is moved to the nearest free cell, and the straight
step there counts towards its lengths. Tokens in occupied or unknown cells
are reported and get no field: the robot can never stand on them.
"""

import math

import numpy as np

from current_pos.conversions import occupancy_map_from_msg
from grid_navigation.costmap import costmap_from_occupancy, obstacle_cells
from grid_navigation.geodesic import FreeSpace

# Farthest a point may be moved to reach free space (m): a robot localized
# against a wall or a token near one, but not a point deep inside a wall.
SNAP_RADIUS = 0.25


class GeodesicMap(object):
    """Free space of an occupancy grid (grid_navigation's FreeSpace) and geodesic distance fields on it.

    occupancy: OccupancyGrid values (rows, cols), row 0 at the bottom;
    origin: (x, y, yaw) of cell (0, 0)'s lower-left corner, yaw 0.
    inscribed_radius: the robot's radius (m), as for grid_navigation's costmap.
    ``free``, ``resolution`` and ``origin`` are the FreeSpace's cropped grid.
    """

    def __init__(self, occupancy, resolution, origin, inscribed_radius=0.105,
                 snap_radius=SNAP_RADIUS):
        if abs(origin[2]) > 1e-9:
            raise ValueError("rotated maps (origin yaw %.3f) are not supported" % origin[2])
        occupancy = np.asarray(occupancy)
        costmap = costmap_from_occupancy(occupancy, resolution, origin,
                                         inscribed_radius=inscribed_radius)
        try:
            self.space = FreeSpace(costmap)
        except ValueError:
            raise ValueError("the map has no free space for a robot of radius %.3f m"
                             % inscribed_radius)
        self.free, self.resolution, self.origin = self.space.free, self.space.resolution, self.space.origin
        self.cell_centre = self.space.cell_centre
        self.obstacles = obstacle_cells(occupancy)
        self._map_origin = tuple(origin[:2])
        self._map_shape = occupancy.shape
        self.snap_radius = float(snap_radius)

    @classmethod
    def from_message(cls, msg, inscribed_radius=0.105, snap_radius=SNAP_RADIUS):
        """The GeodesicMap of a nav_msgs/OccupancyGrid message."""
        grid = occupancy_map_from_msg(msg)
        return cls(grid.data, grid.resolution, grid.origin, inscribed_radius, snap_radius)

    def _no_free_space(self, x, y):
        return ValueError("(%.2f, %.2f) has no free space within %.2f m" % (x, y, self.snap_radius))

    def approach_point(self, x, y):
        """Where the robot's centre should go to stand on (x, y) (FreeSpace.open_point);
        ValueError when no free cell is within snap_radius. A token phase 1 placed closer to a
        wall than the robot's radius is a goal move_base rejects."""
        point = self.space.open_point(x, y, self.snap_radius)
        if point is None:
            raise self._no_free_space(x, y)
        return point

    def clearance(self, x, y, reach=0.3):
        """Distance (m) from (x, y) to the nearest occupied or unknown cell of the map, at most reach."""
        row, col = self._map_cell(x, y)
        n = int(math.ceil(reach / self.resolution))
        top, left = max(row - n, 0), max(col - n, 0)
        rows, cols = np.nonzero(self.obstacles[top:row + n + 1, left:col + n + 1])
        if len(rows) == 0:
            return float(reach)
        # To the nearest cell's centre, less half a cell: a wall face may lie anywhere in its cell.
        xs = self._map_origin[0] + (cols + left + 0.5) * self.resolution
        ys = self._map_origin[1] + (rows + top + 0.5) * self.resolution
        return float(min(reach, max(0.0, np.hypot(xs - x, ys - y).min() - 0.5 * self.resolution)))

    def _map_cell(self, x, y):
        return (int(math.floor((y - self._map_origin[1]) / self.resolution)),
                int(math.floor((x - self._map_origin[0]) / self.resolution)))

    def check_point(self, x, y):
        """None for a point the robot may stand on (after snapping), else the problem."""
        row, col = self._map_cell(x, y)
        if not (0 <= row < self._map_shape[0] and 0 <= col < self._map_shape[1]):
            return "is outside the map"
        if self.obstacles[row, col]:
            return "lies in an occupied or unknown cell"
        try:
            self.snap(x, y)
        except ValueError as error:
            return str(error)
        return None

    def snap(self, x, y):
        """(row, col, step) of FreeSpace.snap; ValueError when no free cell is within snap_radius."""
        snapped = self.space.snap(x, y, self.snap_radius)
        if snapped is None:
            raise self._no_free_space(x, y)
        return snapped

    def field_from(self, x, y):
        """(distances, step): geodesic distance (m) from (x, y)'s free cell to every cell."""
        row, col, step = self.snap(x, y)
        return self.space.distances_from(self.cell_centre(row, col)), step

    def length_in_field(self, field, x, y):
        """Geodesic length from a field's source to (x, y) (inf where unreachable)."""
        row, col, step = self.snap(x, y)
        return float(field[row, col]) + step


class TokenDistances(object):
    """Geodesic lengths from any point to each token, one distance field per token.

    tokens: objects with ``name``, ``x`` and ``y`` (token_registry.Token).
    ``rejected`` maps the names of tokens the robot cannot stand on to the
    reason; ``moved`` maps tokens in the inscribed band to how far (m) they
    were moved to free space.
    """

    def __init__(self, geodesic_map, tokens):
        self.map = geodesic_map
        self.positions = {token.name: (token.x, token.y) for token in tokens}
        self.rejected = {}
        self.moved = {}
        self._fields = {}
        for token in tokens:
            problem = geodesic_map.check_point(token.x, token.y)
            if problem is not None:
                self.rejected[token.name] = "token %d at (%.2f, %.2f) %s" % (
                    token.name, token.x, token.y, problem)
                continue
            field, step = geodesic_map.field_from(token.x, token.y)
            self._fields[token.name] = (field, step)
            if step > 0.0:
                self.moved[token.name] = step

    def names(self):
        """Names of the tokens the robot can stand on (the ones not rejected), sorted."""
        return sorted(self._fields)

    def path_length(self, x, y, name):
        """Length (m) of the shortest path from (x, y) to token name; inf if unreachable.

        Raises ValueError for an unknown or rejected token, or a point with
        no free space nearby.
        """
        if name not in self.positions:
            raise ValueError("unknown token id %r (known: %s)"
                             % (name, ", ".join(str(n) for n in sorted(self.positions))))
        if name in self.rejected:
            raise ValueError(self.rejected[name])
        field, step = self._fields[name]
        return self.map.length_in_field(field, x, y) + step
