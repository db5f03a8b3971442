"""Inflated costmap from an occupancy grid, with costmap_2d's cost values.

Every cell gets the cost of the robot's centre standing there:

- LETHAL (254): an obstacle cell (occupied, or unknown: the planner must not
  drive into space nobody has seen);
- INSCRIBED (253): closer to an obstacle than the inscribed radius, so the
  robot's body would touch it;
- 252 * exp(-cost_scaling_factor * (d - inscribed_radius)) for d up to the
  inflation radius, the exponential decay of costmap_2d's inflation layer;
- FREE (0) beyond.

d is the distance between cell centres, as in costmap_2d, less half a cell
diagonal: the wall surface may lie anywhere inside an occupied cell, and with
5 cm cells that half cell is a third of the Burger's radius. d therefore
never exceeds the true distance to the nearest point of an obstacle cell.
"""

import math

import numpy as np
from scipy import ndimage

FREE = 0
INSCRIBED = 253
LETHAL = 254
MAX_NON_LETHAL = 252

INFLATION_RADIUS = 0.5    # m, global_costmap/inflation_radius
OCCUPIED_THRESHOLD = 65   # OccupancyGrid values >= this are obstacles (map_server's 0.65)


class Costmap(object):
    """Costs (uint8, row 0 at the bottom) on a grid placed like an OccupancyGrid.

    origin is (x, y, yaw) of the lower-left corner of cell (0, 0).
    ``distance`` holds each cell's clearance (m): a lower bound of the distance
    from its centre to the nearest obstacle cell, 0 on obstacles.
    """

    def __init__(self, costs, distance, resolution, origin):
        self.costs = costs
        self.distance = distance
        self.resolution = float(resolution)
        self.origin = tuple(float(v) for v in origin)
        self._cos = math.cos(self.origin[2])
        self._sin = math.sin(self.origin[2])

    @property
    def shape(self):
        return self.costs.shape

    def world_to_cells(self, xs, ys):
        """(rows, cols) int arrays of the cells holding world points; may be outside."""
        dx = np.asarray(xs, dtype=float) - self.origin[0]
        dy = np.asarray(ys, dtype=float) - self.origin[1]
        u = self._cos * dx + self._sin * dy
        v = -self._sin * dx + self._cos * dy
        return (np.floor(v / self.resolution).astype(int),
                np.floor(u / self.resolution).astype(int))

    def clearance_at(self, xs, ys):
        """Clearance (m) at world points, interpolated between cell centres.

        Smoother than the cell values, whose 5 cm steps would otherwise
        decide alone how far a path stays from a wall.
        """
        dx = np.asarray(xs, dtype=float) - self.origin[0]
        dy = np.asarray(ys, dtype=float) - self.origin[1]
        u = (self._cos * dx + self._sin * dy) / self.resolution - 0.5
        v = (-self._sin * dx + self._cos * dy) / self.resolution - 0.5
        return ndimage.map_coordinates(self.distance, [v, u], order=1, mode="constant", cval=0.0)

    def world_to_cell(self, x, y):
        """(row, col) of the cell holding world point (x, y); may be outside."""
        rows, cols = self.world_to_cells(x, y)
        return int(rows), int(cols)

    def cell_to_world(self, row, col):
        """World (x, y) of a cell's centre."""
        u, v = (col + 0.5) * self.resolution, (row + 0.5) * self.resolution
        return (self.origin[0] + self._cos * u - self._sin * v,
                self.origin[1] + self._sin * u + self._cos * v)

    def contains(self, row, col):
        return 0 <= row < self.costs.shape[0] and 0 <= col < self.costs.shape[1]

    def cost_at(self, x, y):
        """Cost of the cell under world point (x, y); LETHAL outside the grid."""
        row, col = self.world_to_cell(x, y)
        if not self.contains(row, col):
            return LETHAL
        return int(self.costs[row, col])


def obstacle_cells(occupancy, unknown_is_lethal=True, occupied_threshold=OCCUPIED_THRESHOLD):
    """Boolean grid of obstacle cells from OccupancyGrid values (-1, 0..100)."""
    occupancy = np.asarray(occupancy)
    obstacles = occupancy >= occupied_threshold
    if unknown_is_lethal:
        obstacles |= occupancy < 0
    return obstacles


def inflation_costs(distance, inscribed_radius, inflation_radius, cost_scaling_factor):
    """costmap_2d's inflation cost for distances (m) to the nearest obstacle."""
    distance = np.asarray(distance, dtype=float)
    decay = MAX_NON_LETHAL * np.exp(-cost_scaling_factor * (distance - inscribed_radius))
    costs = np.where(distance <= inflation_radius, decay, 0.0)
    costs = np.where(distance <= inscribed_radius, INSCRIBED, costs)
    costs = np.where(distance <= 0.0, LETHAL, costs)
    return costs.astype(np.uint8)


def inflate(obstacles, resolution, origin, inscribed_radius=0.105, inflation_radius=INFLATION_RADIUS,
            cost_scaling_factor=80.0):
    """Costmap of a boolean obstacle grid (row 0 at the bottom)."""
    obstacles = np.asarray(obstacles, dtype=bool)
    # Outside the grid is unknown, hence an obstacle: pad with a ring of them.
    free = np.pad(~obstacles, 1, mode="constant", constant_values=False)
    centre_distance = ndimage.distance_transform_edt(free)[1:-1, 1:-1] * resolution
    distance = np.where(obstacles, 0.0, centre_distance - 0.5 * math.sqrt(2.0) * resolution)
    costs = inflation_costs(distance, inscribed_radius, inflation_radius, cost_scaling_factor)
    return Costmap(costs, distance, resolution, origin)


def crop_to_free(obstacles, resolution, origin, margin=0.5):
    """(obstacles, origin) of the bounding box of a grid's free cells, margin (m) wider.

    gmapping's map is 20 m square, at 2 cm a million cells of which the lab
    leaves some 6 % free, and every costmap, plan and geodesic over the
    whole grid took seconds. All beyond the box is obstacle; within the
    margin (the inflation radius) the walls stay cells, so that costs and
    the walls seen near the free space are those of the whole grid.
    """
    box = bounding_box(~obstacles, resolution, origin, margin)
    if box is None:
        return obstacles, tuple(origin)
    rows, cols, shifted = box
    return obstacles[rows, cols], shifted


def bounding_box(cells, resolution, origin, margin):
    """(row slice, column slice, origin of the box) of the bounding box of a bool grid's true cells,
    margin (m) wider; None when no cell is true. origin: (x, y, yaw) of cell (0, 0)'s corner."""
    rows, cols = np.flatnonzero(cells.any(axis=1)), np.flatnonzero(cells.any(axis=0))
    if not len(rows):
        return None
    pad = int(math.ceil(margin / resolution))
    row0, col0 = max(int(rows[0]) - pad, 0), max(int(cols[0]) - pad, 0)
    row1, col1 = int(rows[-1]) + pad + 1, int(cols[-1]) + pad + 1
    c, s = math.cos(origin[2]), math.sin(origin[2])
    u, v = col0 * resolution, row0 * resolution
    shifted = (origin[0] + c * u - s * v, origin[1] + s * u + c * v, origin[2])
    return slice(row0, row1), slice(col0, col1), shifted


def costmap_from_occupancy(occupancy, resolution, origin, unknown_is_lethal=True, **inflation):
    """Inflated costmap of an OccupancyGrid-valued array, cropped to its free cells' box."""
    obstacles, origin = crop_to_free(obstacle_cells(occupancy, unknown_is_lethal), resolution, origin,
                                     inflation.get("inflation_radius", INFLATION_RADIUS))
    return inflate(obstacles, resolution, origin, **inflation)
