"""The labyrinth world: walls, paper tokens and the robot's start pose.

Walls come either as rectangles ("boxes", from YAML/SDF worlds and the
generator) or as a grid of solid cells (from a map_server map). Either way
the World derives

- ``segments``: the boundary of the solid region as oriented segments
  (x1, y1, x2, y2), solid on the LEFT when walking from (x1, y1) to
  (x2, y2); a ray from free space can only hit a segment from its right
  side, which lets the lidar skip half of them;
- a rasterised occupancy grid answering ``is_solid`` for many points at once.

Lab rules checked by ``validate``: tokens at least TOKEN_SPACING apart and
TOKEN_WALL_CLEARANCE from a wall (distances measured from token centres),
and the robot's start footprint clear of every wall.
"""

import math

import numpy as np
from scipy import ndimage

TOKEN_SIZE = 0.10            # paper tokens are about 10 x 10 cm
TOKEN_SPACING = 0.20         # lab rule: tokens at least 20 cm apart
TOKEN_WALL_CLEARANCE = 0.15  # lab rule: tokens at least 15 cm from a wall
DEFAULT_WALL_HEIGHT = 0.20

# TurtleBot3 Burger footprint from its URDF, in base_footprint (the wheel axle): the body box
# of 0.14 x 0.14 m centred 32 mm behind the axle, and the wheels (radius 0.033 m) out to
# +-0.089 m beside it, each as (x_min, x_max, y_min, y_max). The body ends 3.8 cm ahead of the
# axle: the 0.105 m circle about the body's centre used before reached 7.3 cm ahead, and kept
# the robot off wall ends that the real one passes (and that move_base's footprint, whose
# front is 2.5 cm ahead, plans past).
BURGER_BOXES = ((-0.102, 0.038, -0.070, 0.070), (-0.033, 0.033, -0.089, 0.089))
BURGER_CENTRE_OFFSET = -0.032   # x of the body's centre in base_footprint
# Radius of the circle around the body's centre that holds the whole footprint.
BURGER_RADIUS = max(math.hypot(x - BURGER_CENTRE_OFFSET, y) for x0, x1, y0, y1 in BURGER_BOXES
                    for x in (x0, x1) for y in (y0, y1))

# Radius of the circle around the body's centre that the footprint holds (the body's half width).
BURGER_INNER_RADIUS = 0.070
OUTLINE_STEP = 0.005      # m between the footprint outline's points that gaps are measured from

RASTER_RESOLUTION = 0.01  # occupancy raster for box worlds, metres per cell
NEARBY_RADIUS = 0.5       # walls cached around the robot for contact checks


class WorldError(Exception):
    """A world source is missing, malformed or breaks the lab rules."""


class Token(object):
    """A square paper token lying on the floor, centred at (x, y)."""

    def __init__(self, name, x, y, size=TOKEN_SIZE, yaw=0.0):
        self.name = int(name)
        self.x = float(x)
        self.y = float(y)
        self.size = float(size)
        self.yaw = float(yaw)

    def __repr__(self):
        return "Token(%d, %.3f, %.3f)" % (self.name, self.x, self.y)


def box_corners(box):
    """Corners of a box (cx, cy, w, h, yaw) counter-clockwise, shape (4, 2)."""
    cx, cy, w, h, yaw = box
    local = np.array([[-w, -h], [w, -h], [w, h], [-w, h]]) / 2.0
    c, s = math.cos(yaw), math.sin(yaw)
    return local.dot(np.array([[c, s], [-s, c]])) + (cx, cy)


def _inside_boxes_intervals(p, q, boxes, skip, candidates):
    """Parameter intervals [t0, t1] of segment p->q covered by other boxes.

    Cyrus-Beck clipping of the segment against each convex box; the box
    ``skip`` (the segment's own box) is left out; only the boxes in
    ``candidates`` (those whose bounding box meets the segment's) are tried. A segment lying on another
    box's edge counts as covered where the two boxes touch face to face
    (opposite directions), and, for edges running the same way, only by an
    earlier box, so a shared outline is kept exactly once.
    """
    intervals = []
    d = q - p
    for k in candidates:
        if k == skip:
            continue
        corners = box_corners(boxes[k])
        t0, t1 = 0.0, 1.0
        for i in range(4):
            a, b = corners[i], corners[(i + 1) % 4]
            edge = b - a
            # Inside a CCW polygon means left of every edge: cross(edge, x - a) > 0.
            start = edge[0] * (p[1] - a[1]) - edge[1] * (p[0] - a[0])
            rate = edge[0] * d[1] - edge[1] * d[0]
            if abs(rate) < 1e-12:
                on_edge_line = abs(start) <= 1e-10
                same_way = edge.dot(d) > 0.0
                if start < -1e-10 or (on_edge_line and same_way and k > skip):
                    t0, t1 = 1.0, 0.0
                    break
                continue
            t = -start / rate
            if rate > 0:
                t0 = max(t0, t)
            else:
                t1 = min(t1, t)
        if t1 - t0 > 1e-9:
            intervals.append((t0, t1))
    return intervals


def boxes_to_segments(boxes):
    """Boundary of the union of boxes as oriented segments, shape (N, 4).

    Each box edge is walked counter-clockwise (solid on the left) and the
    parts of it that lie inside other boxes are cut away, so joints between
    wall pieces leave no hidden internal edges.
    """
    segments = []
    all_corners = [box_corners(box) for box in boxes]
    lower = np.array([c.min(axis=0) for c in all_corners]).reshape(-1, 2) - 1e-9
    upper = np.array([c.max(axis=0) for c in all_corners]).reshape(-1, 2) + 1e-9
    for k, corners in enumerate(all_corners):
        for i in range(4):
            p, q = corners[i], corners[(i + 1) % 4]
            near = np.nonzero(np.all(lower <= np.maximum(p, q), axis=1)
                              & np.all(upper >= np.minimum(p, q), axis=1))[0]
            covered = sorted(_inside_boxes_intervals(p, q, boxes, k, near))
            t = 0.0
            for t0, t1 in covered + [(1.0, 1.0)]:
                if t0 - t > 1e-9:
                    a, b = p + (q - p) * t, p + (q - p) * t0
                    segments.append((a[0], a[1], b[0], b[1]))
                t = max(t, t1)
    return np.array(segments, dtype=float).reshape(-1, 4)


def _line_runs(edges):
    """(row, first_col, last_col + 1) of every run of True along axis 1."""
    padded = np.zeros((edges.shape[0], edges.shape[1] + 2), dtype=np.int8)
    padded[:, 1:-1] = edges
    steps = np.diff(padded, axis=1)
    rows, starts = np.nonzero(steps == 1)
    _, stops = np.nonzero(steps == -1)
    return rows, starts, stops


def grid_to_segments(solid):
    """Boundary of the solid cells as merged oriented segments in cell units.

    ``solid[row, col]`` is cell [col, col+1] x [row, row+1]. Everything
    outside the grid counts as solid. Collinear cell edges are merged into
    one segment per straight run, which keeps a map world to a few thousand
    segments instead of one per cell edge.
    """
    padded = np.ones((solid.shape[0] + 2, solid.shape[1] + 2), dtype=bool)
    padded[1:-1, 1:-1] = solid
    segments = []
    # Horizontal edges on the line y = r between padded rows r-1 and r.
    below, above = padded[:-1, :], padded[1:, :]
    for edges, forward in ((above & ~below, True), (below & ~above, False)):
        r, c0, c1 = _line_runs(edges)
        y = r.astype(float)
        x0, x1 = c0 - 1.0, c1 - 1.0
        # Solid above: walk +x to keep it on the left; solid below: walk -x.
        segments.append(np.stack([x0, y, x1, y] if forward else [x1, y, x0, y], axis=1))
    # Vertical edges on the line x = c between padded columns c-1 and c.
    left, right = padded[:, :-1], padded[:, 1:]
    for edges, down in ((right & ~left, True), (left & ~right, False)):
        c, r0, r1 = _line_runs(edges.T)
        x = c.astype(float)
        y0, y1 = r0 - 1.0, r1 - 1.0
        # Solid to the right: walk -y keeps it on the left; solid left: walk +y.
        segments.append(np.stack([x, y1, x, y0] if down else [x, y0, x, y1], axis=1))
    return np.concatenate(segments, axis=0)


def point_segment_distances(xs, ys, segments):
    """Distance from each point to each segment, shape (points, segments)."""
    px = np.asarray(xs, dtype=float).reshape(-1, 1)
    py = np.asarray(ys, dtype=float).reshape(-1, 1)
    ax, ay, bx, by = (segments[:, i] for i in range(4))
    ex, ey = bx - ax, by - ay
    length2 = np.maximum(ex * ex + ey * ey, 1e-18)
    t = np.clip(((px - ax) * ex + (py - ay) * ey) / length2, 0.0, 1.0)
    return np.hypot(px - (ax + t * ex), py - (ay + t * ey))


def footprint_outline(step=OUTLINE_STEP):
    """Points (M, 2) along the outlines of BURGER_BOXES, in base_footprint."""
    points = []
    for x0, x1, y0, y1 in BURGER_BOXES:
        corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)]
        for (ax, ay), (bx, by) in zip(corners, corners[1:]):
            n = max(1, int(math.ceil(math.hypot(bx - ax, by - ay) / step)))
            t = np.arange(n) / n
            points.append(np.column_stack((ax + t * (bx - ax), ay + t * (by - ay))))
    return np.vstack(points)


def segments_cross_box(segments, box):
    """Which segments (N, 4) touch the axis-aligned box (x_min, x_max, y_min, y_max)?

    Liang-Barsky clipping: the segment's parameter interval inside each slab of the box.
    """
    ax, ay, bx, by = (segments[:, i] for i in range(4))
    x_min, x_max, y_min, y_max = box
    dx, dy = bx - ax, by - ay
    enter = np.zeros(len(segments))
    leave = np.ones(len(segments))
    touching = np.ones(len(segments), dtype=bool)
    for p, q in ((-dx, ax - x_min), (dx, x_max - ax), (-dy, ay - y_min), (dy, y_max - ay)):
        parallel = p == 0.0
        touching &= ~(parallel & (q < 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(parallel, 0.0, q / np.where(parallel, 1.0, p))
        enter = np.where(p < 0.0, np.maximum(enter, t), enter)
        leave = np.where(p > 0.0, np.minimum(leave, t), leave)
    return touching & (enter <= leave)


def body_centre(x, y, yaw):
    """(x, y) of the Burger's body centre for a base_footprint pose: BURGER_CENTRE_OFFSET behind the axle."""
    return x + BURGER_CENTRE_OFFSET * math.cos(yaw), y + BURGER_CENTRE_OFFSET * math.sin(yaw)


def footprint_corners(box, pose):
    """The corners (4, 2) of a footprint box (x_min, x_max, y_min, y_max) of a robot at pose, in the world."""
    x_min, x_max, y_min, y_max = box
    corners = np.array([(x_min, y_min), (x_max, y_min), (x_max, y_max), (x_min, y_max)])
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return np.column_stack([x + c * corners[:, 0] - s * corners[:, 1], y + s * corners[:, 0] + c * corners[:, 1]])


def to_base(points, pose):
    """World points (N, 2) in the base_footprint of a robot at pose."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    ex, ey = points[:, 0] - x, points[:, 1] - y
    return np.column_stack([c * ex + s * ey, -s * ex + c * ey])


def footprints_overlap(a, b):
    """Do Burgers at base_footprint poses a and b (x, y, yaw) touch?

    Only if an edge of one's boxes touches one of the other's boxes: neither
    box fits inside the other Burger's boxes without touching an edge (the
    6.6 x 17.8 cm wheel box fits in the 14 x 14 cm body at no angle).
    """
    (ax, ay), (bx, by) = body_centre(*a), body_centre(*b)
    if math.hypot(ax - bx, ay - by) > 2.0 * BURGER_RADIUS:
        return False
    for box_b in BURGER_BOXES:
        corners = to_base(footprint_corners(box_b, b), a)   # a's boxes are axis-aligned there
        edges = np.hstack([corners, np.roll(corners, -1, axis=0)])
        if any(segments_cross_box(edges, box_a).any() for box_a in BURGER_BOXES):
            return True
    return False


class World(object):
    """A 2D labyrinth: walls, tokens, start pose and fast spatial queries.

    Build it with ``World.from_boxes`` or ``World.from_grid``. ``start`` may
    be None at construction; loaders then pick ``most_open_pose()``.

    Attributes: name, segments (N, 4), tokens, start (x, y, yaw),
    wall_height, bounds (xmin, ymin, xmax, ymax) of the walls, boxes
    ((B, 5) array of cx, cy, w, h, yaw; None for a grid world), and
    warnings: what ``validate`` let pass but a user should hear.
    """

    def __init__(self, name, segments, solid, raster_origin, raster_resolution,
                 tokens=(), start=None, wall_height=DEFAULT_WALL_HEIGHT, boxes=None):
        self.name = name
        self.segments = np.asarray(segments, dtype=float).reshape(-1, 4)
        self.tokens = list(tokens)
        self.start = None if start is None else tuple(float(v) for v in start)
        self.wall_height = float(wall_height)
        self.warnings = []
        self.boxes = None if boxes is None else np.asarray(boxes, dtype=float).reshape(-1, 5)
        # Raster: solid[row, col] covers the cell whose lower-left corner is
        # raster_origin + resolution * (col, row) in the raster frame, which is
        # the world frame rotated by raster_origin[2].
        self._solid = np.asarray(solid, dtype=bool)
        self._raster_origin = tuple(float(v) for v in raster_origin)
        self._resolution = float(raster_resolution)
        self._clearance = None
        self._nearby = None   # (x, y, segments within NEARBY_RADIUS of (x, y))
        if len(self.segments):
            xs = self.segments[:, [0, 2]]
            ys = self.segments[:, [1, 3]]
            self.bounds = (xs.min(), ys.min(), xs.max(), ys.max())
        else:
            self.bounds = (0.0, 0.0, 0.0, 0.0)

    @classmethod
    def from_boxes(cls, name, boxes, tokens=(), start=None, wall_height=DEFAULT_WALL_HEIGHT):
        """A world whose walls are rectangles (cx, cy, w, h, yaw)."""
        boxes = np.asarray(boxes, dtype=float).reshape(-1, 5)
        segments = boxes_to_segments(boxes)
        if len(boxes):
            corners = np.concatenate([box_corners(b) for b in boxes])
            lower = corners.min(axis=0) - RASTER_RESOLUTION
            upper = corners.max(axis=0) + RASTER_RESOLUTION
        else:
            lower, upper = np.zeros(2), np.zeros(2) + RASTER_RESOLUTION
        cols, rows = np.ceil((upper - lower) / RASTER_RESOLUTION).astype(int)
        solid = np.zeros((rows, cols), dtype=bool)
        for box in boxes:
            cx, cy, w, h, yaw = box
            corners = box_corners(box)
            c0, r0 = np.floor((corners.min(axis=0) - lower) / RASTER_RESOLUTION).astype(int)
            c1, r1 = np.ceil((corners.max(axis=0) - lower) / RASTER_RESOLUTION).astype(int)
            c0, r0 = max(c0, 0), max(r0, 0)
            c1, r1 = min(c1, cols), min(r1, rows)
            gx = lower[0] + (np.arange(c0, c1) + 0.5) * RASTER_RESOLUTION - cx
            gy = lower[1] + (np.arange(r0, r1) + 0.5) * RASTER_RESOLUTION - cy
            gx, gy = np.meshgrid(gx, gy)
            c, s = math.cos(yaw), math.sin(yaw)
            inside = (np.abs(c * gx + s * gy) <= w / 2) & (np.abs(-s * gx + c * gy) <= h / 2)
            solid[r0:r1, c0:c1] |= inside
        return cls(name, segments, solid, (lower[0], lower[1], 0.0), RASTER_RESOLUTION,
                   tokens, start, wall_height, boxes=boxes)

    @classmethod
    def from_grid(cls, name, solid, resolution, origin, tokens=(), start=None,
                  wall_height=DEFAULT_WALL_HEIGHT):
        """A world from a grid of solid cells (row 0 at the bottom).

        origin is (x, y, yaw) of the grid's lower-left corner, as in a
        map_server map.
        """
        solid = np.asarray(solid, dtype=bool)
        x0, y0, yaw = origin
        cells = grid_to_segments(solid) * resolution
        c, s = math.cos(yaw), math.sin(yaw)
        segments = np.empty_like(cells)
        for i in (0, 2):
            segments[:, i] = x0 + c * cells[:, i] - s * cells[:, i + 1]
            segments[:, i + 1] = y0 + s * cells[:, i] + c * cells[:, i + 1]
        return cls(name, segments, solid, origin, resolution, tokens, start, wall_height)

    def with_box(self, box):
        """This world with one more wall box (cx, cy, w, h, yaw); tokens and start kept."""
        box = np.asarray(box, dtype=float).reshape(1, 5)
        if self.boxes is not None:
            world = World.from_boxes(self.name, np.concatenate([self.boxes, box]), self.tokens, self.start,
                                     self.wall_height)
        else:
            # A grid world gets the box's cells: the lidar and the contact checks see the same wall.
            rows, cols = np.indices(self._solid.shape)
            x0, y0, yaw = self._raster_origin
            c, s = math.cos(yaw), math.sin(yaw)
            u, v = (cols + 0.5) * self._resolution, (rows + 0.5) * self._resolution
            dx, dy = x0 + c * u - s * v - box[0, 0], y0 + s * u + c * v - box[0, 1]
            cb, sb = math.cos(box[0, 4]), math.sin(box[0, 4])
            inside = (np.abs(cb * dx + sb * dy) <= box[0, 2] / 2) & (np.abs(-sb * dx + cb * dy) <= box[0, 3] / 2)
            world = World.from_grid(self.name, self._solid | inside, self._resolution, self._raster_origin,
                                    self.tokens, self.start, self.wall_height)
        world.warnings = list(self.warnings)
        return world

    def _raster_cells(self, xs, ys):
        """(row, col) raster indices of world points (may be out of range)."""
        x0, y0, yaw = self._raster_origin
        dx = np.asarray(xs, dtype=float) - x0
        dy = np.asarray(ys, dtype=float) - y0
        c, s = math.cos(yaw), math.sin(yaw)
        cols = np.floor((c * dx + s * dy) / self._resolution).astype(np.int64)
        rows = np.floor((-s * dx + c * dy) / self._resolution).astype(np.int64)
        return rows, cols

    def is_solid(self, xs, ys):
        """True for points inside a wall or outside the world (vectorised).

        Answered from the raster, so exact to its cell size: 1 cm for box
        worlds, the map resolution for grid worlds.
        """
        rows, cols = self._raster_cells(xs, ys)
        height, width = self._solid.shape
        inside = (rows >= 0) & (rows < height) & (cols >= 0) & (cols < width)
        result = np.ones(rows.shape, dtype=bool)
        result[inside] = self._solid[rows[inside], cols[inside]]
        return result

    def distance_to_walls(self, xs, ys):
        """Exact distance from each point to the nearest wall boundary."""
        xs = np.asarray(xs, dtype=float)
        if not len(self.segments):
            return np.full(xs.shape, np.inf)
        return point_segment_distances(xs, ys, self.segments).min(axis=1).reshape(xs.shape)

    def _clearance_raster(self):
        """Distance (metres) from each raster cell centre to the nearest solid cell."""
        if self._clearance is None:
            free = np.pad(~self._solid, 1)
            self._clearance = ndimage.distance_transform_edt(free)[1:-1, 1:-1] * self._resolution
        return self._clearance

    def footprint_collides(self, x, y, yaw):
        """Does the Burger at base_footprint pose (x, y, yaw) overlap a wall?"""
        cx, cy = body_centre(x, y, yaw)
        rows, cols = self._raster_cells(np.array([cx]), np.array([cy]))
        height, width = self._solid.shape
        if not (0 <= rows[0] < height and 0 <= cols[0] < width):
            return True
        # The raster distance is off by at most a cell diagonal; when it shows
        # plenty of room, the exact test against the segments is not needed.
        if self._clearance_raster()[rows[0], cols[0]] - 1.5 * self._resolution > BURGER_RADIUS:
            return False
        if self._solid[rows[0], cols[0]]:
            return True
        nearby = self._segments_near(cx, cy)
        if not len(nearby):
            return False
        # The segments in base_footprint, where the footprint's boxes are axis-aligned.
        local = to_base(nearby.reshape(-1, 2), (x, y, yaw)).reshape(-1, 4)
        return any(segments_cross_box(local, box).any() for box in BURGER_BOXES)

    def footprint_gap(self, poses):
        """Smallest gap (m) between the footprint and a wall over base_footprint poses (N, 3).

        Measured from points along the boxes' outlines (OUTLINE_STEP apart), for the poses
        whose body centre is near enough a wall that one of them can be the closest.
        """
        poses = np.asarray(poses, dtype=float).reshape(-1, 3)
        x, y, yaw = poses.T
        cx, cy = x + BURGER_CENTRE_OFFSET * np.cos(yaw), y + BURGER_CENTRE_OFFSET * np.sin(yaw)
        centre = self.distance_to_walls(cx, cy)
        # Each pose's gap lies between these two: only poses whose lower bound is below the
        # best upper bound can be the closest.
        candidates = np.flatnonzero(centre - BURGER_RADIUS <= (centre - BURGER_INNER_RADIUS).min())
        outline = footprint_outline()
        best = np.inf
        for chunk in np.array_split(candidates, max(1, len(candidates) // 20)):
            c, s = np.cos(yaw[chunk])[:, None], np.sin(yaw[chunk])[:, None]
            px = x[chunk][:, None] + c * outline[:, 0] - s * outline[:, 1]
            py = y[chunk][:, None] + s * outline[:, 0] + c * outline[:, 1]
            best = min(best, float(self.distance_to_walls(px.ravel(), py.ravel()).min()))
        return best

    def _segments_near(self, x, y):
        """Segments that can touch a footprint centred at (x, y), cached.

        A cache taken at c holds every segment within NEARBY_RADIUS of c, so
        for a centre within NEARBY_RADIUS - BURGER_RADIUS of c it holds every
        segment the footprint could touch: successive contact checks of a
        moving robot reuse it instead of scanning all walls.
        """
        cache = self._nearby
        if cache is None or math.hypot(x - cache[0], y - cache[1]) > NEARBY_RADIUS - BURGER_RADIUS:
            distances = point_segment_distances([x], [y], self.segments)[0]
            cache = self._nearby = (x, y, self.segments[distances < NEARBY_RADIUS])
        return cache[2]

    def most_open_pose(self):
        """The free raster cell farthest from any solid cell, as (x, y, 0.0).

        Used as the start pose when a source gives none: the middle of the
        widest open area, where the robot surely fits.
        """
        clearance = self._clearance_raster()
        row, col = np.unravel_index(np.argmax(clearance), clearance.shape)
        x0, y0, yaw = self._raster_origin
        u, v = (col + 0.5) * self._resolution, (row + 0.5) * self._resolution
        c, s = math.cos(yaw), math.sin(yaw)
        # Step back so base_footprint sits where the footprint circle is centred.
        x = x0 + c * u - s * v - BURGER_CENTRE_OFFSET
        return (x, y0 + s * u + c * v, 0.0)

    def validate(self, source, token_clearance=TOKEN_WALL_CLEARANCE, recorded_tokens=False):
        """Raise WorldError (message starting with source) if a lab rule is broken.

        recorded_tokens: the tokens are positions a robot recorded (a map_server map's
        token file), which lie closer to walls than the rule when the robot measured a
        few cm off: a token nearer a wall than token_clearance is then a warning in
        ``warnings``; one inside a wall is still an error.
        """
        if not len(self.segments):
            raise WorldError("%s: the world has no walls" % source)
        names = [t.name for t in self.tokens]
        for name in set(names):
            if names.count(name) > 1:
                raise WorldError("%s: token name %d is used twice" % (source, name))
        if self.tokens:
            xs = np.array([t.x for t in self.tokens])
            ys = np.array([t.y for t in self.tokens])
            inside = self.is_solid(xs, ys)
            clearance = self.distance_to_walls(xs, ys)
            for token, solid, dist in zip(self.tokens, inside, clearance):
                where = "token %d at (%.2f, %.2f)" % (token.name, token.x, token.y)
                if solid:
                    raise WorldError("%s: %s lies inside a wall" % (source, where))
                if dist < token_clearance:
                    problem = "%s: %s is %.3f m from a wall (the lab rule is at least %.2f m)" % (
                        source, where, dist, token_clearance)
                    if not recorded_tokens:
                        raise WorldError(problem)
                    self.warnings.append(problem)
            gaps = np.hypot(xs[:, None] - xs[None, :], ys[:, None] - ys[None, :])
            gaps[np.diag_indices(len(xs))] = np.inf
            i, j = np.unravel_index(np.argmin(gaps), gaps.shape)
            if gaps[i, j] < TOKEN_SPACING:
                raise WorldError("%s: tokens %d and %d are %.3f m apart (at least %.2f m needed)"
                                 % (source, self.tokens[i].name, self.tokens[j].name,
                                    gaps[i, j], TOKEN_SPACING))
        if self.start is None:
            raise WorldError("%s: no start pose" % source)
        x, y, yaw = self.start
        if not all(math.isfinite(v) for v in self.start):
            raise WorldError("%s: start pose %r is not finite" % (source, self.start))
        if self.footprint_collides(x, y, yaw):
            raise WorldError("%s: start pose (%.2f, %.2f, %.2f): the robot footprint overlaps "
                             "a wall" % (source, x, y, yaw))
