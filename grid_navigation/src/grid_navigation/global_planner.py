"""Global planner: A* on the inflated costmap, then shortcutting.

A* searches the 8-connected grid. A step costs its length (1 or sqrt(2)
cells) times ``1 + cost_factor * cost / 252``, so the path keeps away from
walls where the inflation says it is cheap to do so, and the octile distance
stays an admissible heuristic. Diagonal steps may not squeeze between two
blocked cells.

8-connected grid paths are up to 8 % longer than the straight line, so the
cell path is shortcut (string pulling): from each kept vertex the path jumps
to the farthest later vertex it sees along a straight segment that keeps
``path_clearance`` beyond the inscribed radius (less only where the search's
own path had less). The search's cost weighting chooses the way round each
wall.

String pulling can only jump between the search's cells, which round every
wall end with the inflation's wide berth, so the shortcut path is then
pulled taut like a rope: resampled a few centimetres apart, each vertex
moves half way to the midpoint of its neighbours, and one that comes
nearer a wall than the wanted clearance is pushed back out along the
clearance gradient. The rope wraps each wall end at that clearance, and
the length approaches the geodesic shortest path of a robot that much
wider (measured against the true world in test_global_planner). Going
round a wall end costs pi times the extra clearance, so it is kept small;
the local controller keeps its own margin from the walls it sees.
"""

import heapq
import math

import numpy as np

from grid_navigation.costmap import INSCRIBED, LETHAL, MAX_NON_LETHAL

SQRT2 = math.sqrt(2.0)
# (row step, col step, length in cells)
NEIGHBOURS = ((0, 1, 1.0), (1, 0, 1.0), (0, -1, 1.0), (-1, 0, 1.0),
              (1, 1, SQRT2), (1, -1, SQRT2), (-1, 1, SQRT2), (-1, -1, SQRT2))


ROPE_SPACING = 0.03        # m between the rope's vertices
ROPE_ITERATIONS = 100      # enough to settle round a wall end (smoothing spreads a vertex per step)
ROPE_TOLERANCE = 0.003     # m of clearance the interpolated field may lose between samples


class PlanningError(Exception):
    """No plan; ``reason`` is one of the module's REASON_* codes."""

    def __init__(self, reason, message):
        Exception.__init__(self, message)
        self.reason = reason


REASON_OUTSIDE_MAP = "outside_map"
REASON_IN_OBSTACLE = "in_obstacle"
REASON_NO_PATH = "no_path"
REASON_START_BLOCKED = "start_blocked"


def octile(d_row, d_col):
    """Grid distance (cells) of the shortest 8-connected path without obstacles."""
    a, b = abs(d_row), abs(d_col)
    return max(a, b) + (SQRT2 - 1.0) * min(a, b)


def traversable_cells(costmap, start_cell, escape_radius):
    """Boolean grid of cells A* may enter.

    Cells closer to a wall than the inscribed radius are closed, except near
    the start: a robot that localization (or a bump) puts into that band must
    still be able to plan its way out, through anything but obstacle cells.
    """
    open_cells = costmap.costs < INSCRIBED
    radius = int(math.ceil(escape_radius / costmap.resolution))
    r0, c0 = start_cell
    # Clipped to the grid: a slice past the edge selects fewer cells than mgrid makes.
    rows = slice(max(r0 - radius, 0), min(r0 + radius + 1, costmap.shape[0]))
    cols = slice(max(c0 - radius, 0), min(c0 + radius + 1, costmap.shape[1]))
    rr, cc = np.mgrid[rows, cols]
    near = (rr - r0) ** 2 + (cc - c0) ** 2 <= radius ** 2
    open_cells[rows, cols] |= near & (costmap.costs[rows, cols] < LETHAL)
    return open_cells


def astar(costmap, start_cell, goal_cell, open_cells, cost_factor):
    """Cells from start to goal (inclusive) of the cheapest path, or None."""
    height, width = costmap.shape
    passable = open_cells.ravel().tolist()
    # At once, not cell by cell: for gmapping's map that loop took half of each plan.
    costs = np.minimum(costmap.costs, MAX_NON_LETHAL).astype(float)
    weight = (1.0 + cost_factor * costs / MAX_NON_LETHAL).ravel().tolist()
    start = start_cell[0] * width + start_cell[1]
    goal = goal_cell[0] * width + goal_cell[1]
    goal_row, goal_col = goal_cell
    g = {start: 0.0}
    parent = {start: None}
    closed = set()
    frontier = [(octile(start_cell[0] - goal_row, start_cell[1] - goal_col), start)]
    while frontier:
        _, index = heapq.heappop(frontier)
        if index == goal:
            break
        if index in closed:
            continue
        closed.add(index)
        row, col = divmod(index, width)
        for d_row, d_col, length in NEIGHBOURS:
            r, c = row + d_row, col + d_col
            if not (0 <= r < height and 0 <= c < width):
                continue
            neighbour = r * width + c
            if not passable[neighbour] or neighbour in closed:
                continue
            if d_row and d_col and not (passable[row * width + c] and passable[r * width + col]):
                continue
            cost = g[index] + length * weight[neighbour]
            if cost < g.get(neighbour, math.inf):
                g[neighbour] = cost
                parent[neighbour] = index
                heapq.heappush(frontier, (cost + octile(r - goal_row, c - goal_col), neighbour))
    if goal not in parent:
        return None
    cells = []
    index = goal
    while index is not None:
        cells.append(divmod(index, width))
        index = parent[index]
    return cells[::-1]


def segment_samples(costmap, a, b):
    """Points (xs, ys) along a segment between world points, a quarter cell apart."""
    length = math.hypot(b[0] - a[0], b[1] - a[1])
    t = np.linspace(0.0, 1.0, max(int(math.ceil(4.0 * length / costmap.resolution)), 1) + 1)
    return a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])


def segment_clearance(costmap, a, b):
    """Smallest clearance (m) along a segment, 0 where it crosses an obstacle cell."""
    xs, ys = segment_samples(costmap, a, b)
    rows, cols = costmap.world_to_cells(xs, ys)
    height, width = costmap.shape
    if rows.min() < 0 or cols.min() < 0 or rows.max() >= height or cols.max() >= width:
        return 0.0
    if (costmap.costs[rows, cols] == LETHAL).any():
        return 0.0
    return float(costmap.clearance_at(xs, ys).min())


def shortcut(costmap, points, clearances, wanted_clearance):
    """String-pull a polyline without losing clearance.

    A shortcut must keep wanted_clearance, or where the skipped stretch
    itself had less (a narrow passage, a start next to a wall), as much as
    that stretch had.
    """
    kept = [0]
    anchor = 0
    while anchor < len(points) - 1:
        best = anchor + 1
        skipped = min(clearances[anchor], clearances[best])
        for j in range(anchor + 2, len(points)):
            skipped = min(skipped, clearances[j])
            if segment_clearance(costmap, points[anchor], points[j]) < min(wanted_clearance, skipped):
                break
            best = j
        kept.append(best)
        anchor = best
    return [points[i] for i in kept]


def clearance_gradient(costmap, xs, ys):
    """(gx, gy): the direction in which the interpolated clearance grows, per metre."""
    h = 0.5 * costmap.resolution
    gx = (costmap.clearance_at(xs + h, ys) - costmap.clearance_at(xs - h, ys)) / (2.0 * h)
    gy = (costmap.clearance_at(xs, ys + h) - costmap.clearance_at(xs, ys - h)) / (2.0 * h)
    return gx, gy


def pull_taut(costmap, points, wanted_clearance, spacing=ROPE_SPACING, iterations=ROPE_ITERATIONS):
    """The polyline pulled taut with its ends fixed, keeping its clearance.

    No vertex gets closer to a wall than wanted_clearance, or than it
    started if that was closer (a start next to a wall), and no move is made
    that would break this (a vertex squeezed between two walls). Should a
    segment of the result still cut nearer a wall than its vertices allow,
    the polyline is returned unchanged.
    """
    rope = np.array(densify(points, spacing), dtype=float)
    if len(rope) < 3:
        return list(points)
    floor = np.minimum(wanted_clearance, costmap.clearance_at(rope[:, 0], rope[:, 1]))
    inner_floor = floor[1:-1]
    for _ in range(iterations):
        inner = rope[1:-1]
        moved = inner + 0.5 * (0.5 * (rope[:-2] + rope[2:]) - inner)
        missing = np.maximum(inner_floor - costmap.clearance_at(moved[:, 0], moved[:, 1]), 0.0)
        gx, gy = clearance_gradient(costmap, moved[:, 0], moved[:, 1])
        # The gradient's norm is about 1 away from ridges; a flat one would push too far.
        norm = np.maximum(np.hypot(gx, gy), 0.5)
        moved = moved + (missing / norm)[:, None] * np.stack([gx, gy], axis=1)
        keeps = costmap.clearance_at(moved[:, 0], moved[:, 1]) >= inner_floor - ROPE_TOLERANCE
        rope[1:-1] = np.where(keeps[:, None], moved, inner)
    for i in range(len(rope) - 1):
        if segment_clearance(costmap, rope[i], rope[i + 1]) < min(floor[i], floor[i + 1]) - ROPE_TOLERANCE:
            return list(points)
    return [tuple(points[0])] + [(float(x), float(y)) for x, y in rope[1:-1]] + [tuple(points[-1])]


def path_length(points):
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(points, points[1:]))


def make_plan(costmap, start, goal, cost_factor=3.0, escape_radius=0.2, inscribed_radius=0.105,
              path_clearance=0.02):
    """Path [(x, y), ...] from start to goal (world points) and its length (m).

    Raises PlanningError when the start or goal lies outside the grid, the
    goal is in or too close to an obstacle, or no path connects them.
    """
    start_cell = costmap.world_to_cell(start[0], start[1])
    goal_cell = costmap.world_to_cell(goal[0], goal[1])
    if not costmap.contains(*start_cell):
        raise PlanningError(REASON_START_BLOCKED, "start (%.2f, %.2f) is outside the map" % start[:2])
    if not costmap.contains(*goal_cell):
        raise PlanningError(REASON_OUTSIDE_MAP, "goal (%.2f, %.2f) is outside the map" % goal[:2])
    goal_cost = int(costmap.costs[goal_cell])
    if goal_cost >= INSCRIBED:
        what = "in an obstacle" if goal_cost == LETHAL else "closer to an obstacle than the robot radius"
        raise PlanningError(REASON_IN_OBSTACLE, "goal (%.2f, %.2f) is %s" % (goal[0], goal[1], what))
    open_cells = traversable_cells(costmap, start_cell, escape_radius)
    if not open_cells[start_cell]:
        raise PlanningError(REASON_START_BLOCKED, "start (%.2f, %.2f) is in an obstacle" % start[:2])
    cells = astar(costmap, start_cell, goal_cell, open_cells, cost_factor)
    if cells is None:
        raise PlanningError(REASON_NO_PATH, "no path from (%.2f, %.2f) to (%.2f, %.2f)"
                            % (start[0], start[1], goal[0], goal[1]))
    points = [tuple(start[:2])] + [costmap.cell_to_world(r, c) for r, c in cells[1:-1]]
    points.append(tuple(goal[:2]))
    clearances = costmap.clearance_at([x for x, _ in points], [y for _, y in points]).tolist()
    path = shortcut(costmap, points, clearances, inscribed_radius + path_clearance)
    path = pull_taut(costmap, path, inscribed_radius + path_clearance)
    return path, path_length(path)


def densify(points, spacing):
    """The polyline resampled with vertices at most spacing apart (keeps the corners)."""
    dense = [points[0]]
    for a, b in zip(points, points[1:]):
        steps = max(int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / spacing)), 1)
        for k in range(1, steps + 1):
            dense.append((a[0] + (b[0] - a[0]) * k / steps, a[1] + (b[1] - a[1]) * k / steps))
    return dense
