"""Log-odds occupancy grid that integrates laser scans.

Each cell keeps the log-odds l = log(p / (1 - p)) of being occupied, 0 meaning
"never observed". A scan adds ``hit`` to the cell of every beam end point and
``miss`` to every cell a beam crossed on its way there (inverse sensor model of
Thrun, Burgard and Fox, Probabilistic Robotics, ch. 9). Clamping keeps cells
able to change their mind when the world (or the pose estimate) changes.

A noisy return marks its cell only as strongly as it is likely to lie in
it: the hit's log-odds is scaled by the probability that a range error of
the beam's sigma stays within half a cell. The LDS-01's +-5 % at 2 m
spreads a wall's hits over the cell in front of it too; at full weight
those stray hits outvote the beams crossing that cell and thicken every
wall seen from afar by a cell towards the robot.

Beams are traced with a DDA line between cell centres: ``n = max(|dr|, |dc|)``
steps of at most one cell along each axis, the same cells Bresenham's
algorithm visits, but computed for all beams at once with numpy.

Alongside the log-odds, every cell keeps weighted statistics of the beam end
points that fell into it (weight, first and second moments of x and y), the
sub-cell information a likelihood map for scan matching needs: a wall band
two or three cells thick from range noise still has its hits centred on the
true wall face, so their mean locates the wall far better than any cell
centre (the normal distributions transform, Biber and Strasser 2003). The
statistics are kept apart by the direction the beam travelled, in
BEARING_BINS sectors: the two faces of a 5 cm wall lie in neighbouring cells,
and only the side they were seen from tells them apart. Beams that graze a
thin wall from either side still share a sector, so each cell also sums the
directions its beams travelled: a face is only ever seen from its front,
which the scan matcher checks, and only beams that travel as those that saw
it may clear it.

The grid grows in whole metres whenever a scan reaches beyond its edge, so the
robot may start anywhere and explore any labyrinth.

Layout as in nav_msgs/OccupancyGrid: ``log_odds[row, col]``, row 0 at the
bottom, cell (0, 0) has its lower-left corner at ``origin``.
"""

import math

import numpy as np
from scipy.special import erf

OCCUPIED = 100
FREE = 0
UNKNOWN = -1

# log(0.7 / 0.3) and log(0.4 / 0.6): a single hit outweighs two misses, so thin
# walls seen at a glance survive rays that pass just beside them.
LOG_ODDS_HIT = 0.85
LOG_ODDS_MISS = -0.4
LOG_ODDS_MIN = -2.0
LOG_ODDS_MAX = 3.5
# Published thresholds, the probabilities map_saver uses (0.65 and 0.196).
OCCUPIED_LOG_ODDS = math.log(0.65 / 0.35)
FREE_LOG_ODDS = math.log(0.196 / 0.804)
GROW_STEP = 1.0   # metres added beyond a scan that leaves the grid
# LogOddsGrid.hit_stats[bin, k, row, col]: for beams whose bearing falls in
# sector bin (centred on bin * 2 pi / BEARING_BINS), k indexes the sums of
# the weights w, of w x, w y, w x^2, w x y and w y^2, and of w cos(b) and
# w sin(b) for the beams' world bearings b.
BEARING_BINS = 8
HIT_STAT_COUNT = 8
# A beam clears a cell's wall face only within this angle (rad) of the beams that saw it.
CLEARING_CONE = math.radians(45.0)


def bearing_bin(bearings):
    """Sector of world beam bearings (rad), sector 0 centred on +x."""
    return np.mod(np.rint(np.asarray(bearings) / (2.0 * math.pi / BEARING_BINS)), BEARING_BINS).astype(np.int64)


def ray_cells(start, ends):
    """Cells (rows, cols) on the lines from cell start to each end cell, and the ray of each.

    The end cells themselves are left out: they hold the obstacle.
    """
    r0, c0 = start
    dr = ends[:, 0] - r0
    dc = ends[:, 1] - c0
    steps = np.maximum(np.abs(dr), np.abs(dc))
    total = int(steps.sum())
    if total == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    ray = np.repeat(np.arange(len(ends)), steps)
    k = np.arange(total) - np.repeat(np.cumsum(steps) - steps, steps)
    t = k / steps[ray].astype(float)
    rows = r0 + np.rint(t * dr[ray]).astype(np.int64)
    cols = c0 + np.rint(t * dc[ray]).astype(np.int64)
    return rows, cols, ray


class LogOddsGrid(object):
    """A growing occupancy grid in log-odds, resolution metres per cell."""

    def __init__(self, resolution=0.05, bounds=(-1.0, -1.0, 1.0, 1.0),
                 hit=LOG_ODDS_HIT, miss=LOG_ODDS_MISS,
                 clamp=(LOG_ODDS_MIN, LOG_ODDS_MAX)):
        self.resolution = float(resolution)
        self.hit = float(hit)
        self.miss = float(miss)
        self.clamp = (float(clamp[0]), float(clamp[1]))
        xmin, ymin, xmax, ymax = bounds
        if not (xmax > xmin and ymax > ymin and self.resolution > 0.0):
            raise ValueError("grid needs positive size and resolution, got bounds %r" % (bounds,))
        self.origin = (float(xmin), float(ymin))
        cols = int(math.ceil((xmax - xmin) / self.resolution))
        rows = int(math.ceil((ymax - ymin) / self.resolution))
        self.log_odds = np.zeros((rows, cols), dtype=np.float32)
        # float64: second moments of map coordinates minus squared means must
        # keep variances of a few mm^2 at tens of metres from the origin.
        self.hit_stats = np.zeros((BEARING_BINS, HIT_STAT_COUNT, rows, cols))

    @property
    def shape(self):
        return self.log_odds.shape

    def cells(self, xs, ys):
        """(rows, cols) of the cells holding world points (may lie outside)."""
        cols = np.floor((np.asarray(xs) - self.origin[0]) / self.resolution).astype(np.int64)
        rows = np.floor((np.asarray(ys) - self.origin[1]) / self.resolution).astype(np.int64)
        return rows, cols

    def cell_centres(self, rows, cols):
        """World (x, y) of cell centres."""
        return (self.origin[0] + (np.asarray(cols) + 0.5) * self.resolution,
                self.origin[1] + (np.asarray(rows) + 0.5) * self.resolution)

    def grow_to(self, xmin, ymin, xmax, ymax):
        """Enlarge the grid (keeping its cells aligned) to cover the box."""
        rows, cols = self.shape
        res = self.resolution
        step = int(math.ceil(GROW_STEP / res))
        left = max(0, int(math.ceil((self.origin[0] - xmin) / res)))
        below = max(0, int(math.ceil((self.origin[1] - ymin) / res)))
        right = max(0, int(math.ceil((xmax - self.origin[0]) / res)) - cols)
        above = max(0, int(math.ceil((ymax - self.origin[1]) / res)) - rows)
        if not (left or below or right or above):
            return
        # Grow by whole steps so a robot driving along the edge does not
        # reallocate the grid on every scan.
        left, below, right, above = (-(-n // step) * step for n in (left, below, right, above))
        grown = np.zeros((rows + below + above, cols + left + right), dtype=np.float32)
        grown[below:below + rows, left:left + cols] = self.log_odds
        self.log_odds = grown
        stats = np.zeros((BEARING_BINS, HIT_STAT_COUNT) + grown.shape)
        stats[:, :, below:below + rows, left:left + cols] = self.hit_stats
        self.hit_stats = stats
        self.origin = (self.origin[0] - left * res, self.origin[1] - below * res)

    def integrate(self, sensor_xy, hits, free_ends=None, hit_weights=None, hit_sigmas=None):
        """Add one scan taken at sensor_xy (world x, y).

        hits: (N, 2) world points where beams hit an obstacle.
        free_ends: (M, 2) world points where beams ended without a hit (a
        return beyond the usable range): free space up to there, no obstacle.
        hit_weights: (N,) weight of each hit in the cell's hit statistics,
        typically 1 / range variance so that close looks at a wall define
        where it is; all 1 when not given.
        hit_sigmas: (N,) range noise (1 sigma, m) of each hit: a cell's hit
        update is hit times the probability, for its best hit, that the
        true end point lies within half a cell of the measured one; exact
        hits when not given.
        Each cell gets one update per scan, a hit if at least half of the beams that
        reached it ended there: near the robot many beams cross each cell, and
        one short noisy return among them must not mark it, nor ten passing
        beams count as ten observations.
        """
        hits = np.asarray(hits, dtype=float).reshape(-1, 2)
        free_ends = np.zeros((0, 2)) if free_ends is None else np.asarray(free_ends, float).reshape(-1, 2)
        ends = np.vstack([hits, free_ends])
        if not len(ends):
            return
        xs = np.append(ends[:, 0], sensor_xy[0])
        ys = np.append(ends[:, 1], sensor_xy[1])
        self.grow_to(xs.min(), ys.min(), xs.max(), ys.max())

        sensor = self.cells(sensor_xy[0], sensor_xy[1])
        end_rows, end_cols = self.cells(ends[:, 0], ends[:, 1])
        free_rows, free_cols, free_rays = ray_cells(sensor, np.stack([end_rows, end_cols], axis=1))
        # Cells where a beam ended without a hit are free too.
        free_rows = np.concatenate([free_rows, end_rows[len(hits):]])
        free_cols = np.concatenate([free_cols, end_cols[len(hits):]])
        free_rays = np.concatenate([free_rays, np.arange(len(hits), len(ends))])
        bearings = np.arctan2(ends[:, 1] - sensor_xy[1], ends[:, 0] - sensor_xy[0])
        keep = self._may_clear(free_rows, free_cols, free_rays, bearings)
        free_rows, free_cols = free_rows[keep], free_cols[keep]
        width = self.shape[1]
        size = self.log_odds.size
        hit_count = np.bincount(end_rows[:len(hits)] * width + end_cols[:len(hits)], minlength=size)
        miss_count = np.bincount(free_rows * width + free_cols, minlength=size)
        w = np.ones(len(hits)) if hit_weights is None else np.asarray(hit_weights, dtype=float)
        hx, hy = hits[:, 0], hits[:, 1]
        bearing = bearings[:len(hits)]
        sector = bearing_bin(bearing)
        values = np.stack([w, w * hx, w * hy, w * hx * hx, w * hx * hy, w * hy * hy,
                           w * np.cos(bearing), w * np.sin(bearing)])
        np.add.at(self.hit_stats, (sector[None, :], np.arange(HIT_STAT_COUNT)[:, None],
                                   end_rows[None, :len(hits)], end_cols[None, :len(hits)]), values)
        hit_cells = end_rows[:len(hits)] * width + end_cols[:len(hits)]
        if hit_sigmas is None:
            in_cell = np.ones(len(hits))
        else:
            in_cell = erf(0.5 * self.resolution / (math.sqrt(2.0) * np.asarray(hit_sigmas, dtype=float)))
        strength = np.zeros(size)
        np.maximum.at(strength, hit_cells, in_cell)
        flat = self.log_odds.reshape(-1)
        marked = (hit_count > 0) & (hit_count >= miss_count)
        flat[marked] += self.hit * strength[marked]
        flat[miss_count > hit_count] += self.miss
        np.clip(flat, self.clamp[0], self.clamp[1], out=flat)

    def _may_clear(self, rows, cols, rays, bearings):
        """Whether the beams rays (indices into bearings, world rad) may count a miss in these cells.

        A cell that holds a wall face (published occupied) is cleared only by
        a beam travelling within CLEARING_CONE of the beams that saw the
        face: only those show that the face is not there. A beam that
        grazes the face, or comes from the wall's other side, crosses the
        cell only by a small pose error: eleven scans of a turn on the spot
        0.04 rad off wiped 32 cm of a 5 cm wall beside the robot out.
        """
        may = self.log_odds[rows, cols] <= OCCUPIED_LOG_ODDS
        faces = np.nonzero(~may)[0]
        rows, cols = rows[faces], cols[faces]
        seen = self.hit_stats[:, 0, rows, cols].sum(axis=0)
        towards = self.hit_stats[:, 6:8, rows, cols].sum(axis=0)
        beam = bearings[rays[faces]]
        along = np.cos(beam) * towards[0] + np.sin(beam) * towards[1]
        may[faces] = along >= math.cos(CLEARING_CONE) * seen
        return may

    def occupied(self):
        """Boolean grid of cells more likely occupied than not."""
        return self.log_odds > 0.0

    def occupancy(self):
        """int8 grid for nav_msgs/OccupancyGrid: 100 occupied, 0 free, -1 unknown."""
        data = np.full(self.shape, UNKNOWN, dtype=np.int8)
        data[self.log_odds > OCCUPIED_LOG_ODDS] = OCCUPIED
        data[self.log_odds < FREE_LOG_ODDS] = FREE
        return data
