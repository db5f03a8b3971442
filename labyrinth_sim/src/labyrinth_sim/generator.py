"""Random labyrinths that obey the lab rules.

The floor is a rows x cols grid of square cells one wall piece long. A
recursive backtracker carves a perfect maze (every cell reachable by
exactly one path); then a fraction of the remaining inner walls is opened
to make loops, but only where every wall stays connected to the outer wall,
so loops never create islands by accident. With ``islands=True`` one inner
wall piece is cut free of all its neighbours: an island.

Real labyrinths are not all one-piece corridors at right angles. ``rooms``
opens that many blocks of 2 x 2 or 2 x 3 cells into rooms (every wall inside
the block goes); ``angled`` also stands one wall piece at 45 degrees across a
walled corner of each room, touching both walls, so the corner behind it is closed
off (the robot never gets into a wedge it cannot turn in).

Walls are thin boxes on the grid lines, merged into straight runs, so a
corridor is ``piece - WALL_THICKNESS`` wide; with the default 0.6 m pieces
that is 0.55 m for the Burger's 0.21 m footprint. Tokens go one per cell,
near the cell centre, which keeps them far enough from walls and from each
other; the robot starts in cell (0, 0).
"""

import math
import random

from labyrinth_sim.world import TOKEN_WALL_CLEARANCE, Token, World

WALL_THICKNESS = 0.05
TOKEN_MARGIN = 0.02   # keep tokens this much inside the clearance rule


class Maze(object):
    """Wall pieces on a grid.

    Vertices are (i, j) with 0 <= i <= rows, 0 <= j <= cols at
    (j * piece, i * piece). A wall piece joins two adjacent vertices and is
    stored as a sorted pair of vertices.
    """

    def __init__(self, rows, cols):
        self.rows, self.cols = rows, cols
        self.walls = set()
        for i in range(rows + 1):
            for j in range(cols):
                self.walls.add(((i, j), (i, j + 1)))
        for i in range(rows):
            for j in range(cols + 1):
                self.walls.add(((i, j), (i + 1, j)))

    def wall_between(self, cell_a, cell_b):
        """The wall piece separating two adjacent cells (row, col)."""
        (r0, c0), (r1, c1) = sorted([cell_a, cell_b])
        if r0 == r1:   # side by side: the vertical piece at column c1
            return ((r0, c1), (r0 + 1, c1))
        return ((r1, c0), (r1, c0 + 1))

    def is_outer(self, wall):
        (i0, j0), (i1, j1) = wall
        return (i0 == i1 and i0 in (0, self.rows)) or (j0 == j1 and j0 in (0, self.cols))

    def open_cells(self, cell):
        """Neighbours of a cell reachable without crossing a wall."""
        r, c = cell
        result = []
        for n in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
            if 0 <= n[0] < self.rows and 0 <= n[1] < self.cols \
                    and self.wall_between(cell, n) not in self.walls:
                result.append(n)
        return result

    def islands(self):
        """Sets of wall pieces not connected to the outer wall."""
        neighbours = {}
        for a, b in self.walls:
            neighbours.setdefault(a, []).append(b)
            neighbours.setdefault(b, []).append(a)
        reached = set()
        stack = [v for w in self.walls if self.is_outer(w) for v in w]
        while stack:
            v = stack.pop()
            if v not in reached:
                reached.add(v)
                stack.extend(neighbours[v])
        loose = set(w for w in self.walls if w[0] not in reached)
        components = []
        while loose:
            component, stack = set(), [loose.pop()]
            while stack:
                wall = stack.pop()
                component.add(wall)
                for other in list(loose):
                    if set(other) & set(wall):
                        loose.discard(other)
                        stack.append(other)
            components.append(component)
        return components


def carve_perfect_maze(maze, rng):
    """Recursive backtracker (iterative): knock down walls along a random DFS."""
    start = (0, 0)
    visited = {start}
    stack = [start]
    while stack:
        r, c = stack[-1]
        unvisited = [n for n in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1))
                     if 0 <= n[0] < maze.rows and 0 <= n[1] < maze.cols and n not in visited]
        if not unvisited:
            stack.pop()
            continue
        n = rng.choice(unvisited)
        maze.walls.discard(maze.wall_between((r, c), n))
        visited.add(n)
        stack.append(n)


def open_loops(maze, rng, fraction):
    """Remove a fraction of inner walls, never leaving a wall detached."""
    inner = sorted(w for w in maze.walls if not maze.is_outer(w))
    rng.shuffle(inner)
    for wall in inner[:int(round(fraction * len(inner)))]:
        maze.walls.discard(wall)
        if maze.islands():
            maze.walls.add(wall)


def cut_island(maze, rng):
    """Detach one inner wall piece by removing every wall touching its ends."""
    candidates = sorted(w for w in maze.walls
                        if all(0 < i < maze.rows and 0 < j < maze.cols for i, j in w))
    if not candidates:
        raise ValueError("labyrinth too small for an island: need an inner wall piece")
    island = rng.choice(candidates)
    for wall in list(maze.walls):
        if wall != island and set(wall) & set(island):
            maze.walls.discard(wall)


def open_rooms(maze, rng, count):
    """Open count blocks of 2 x 2 or 2 x 3 cells into rooms, apart from each other; their blocks.

    A block whose inner walls held other walls to the outer wall is not opened: no islands.
    """
    blocks = []
    for _ in range(100 * count):
        if len(blocks) == count:
            break
        rows, cols = rng.choice([(2, 2), (2, 3), (3, 2)])
        if rows > maze.rows or cols > maze.cols:
            continue
        r, c = rng.randrange(maze.rows - rows + 1), rng.randrange(maze.cols - cols + 1)
        # A cell's gap between two rooms keeps each room's walls standing.
        if any(r <= r1 + h and r1 <= r + rows and c <= c1 + w and c1 <= c + cols for r1, c1, h, w in blocks):
            continue
        cells = [(r + i, c + j) for i in range(rows) for j in range(cols)]
        inside = set(maze.wall_between(a, b) for a in cells for b in cells
                     if a < b and abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1) & maze.walls
        maze.walls -= inside
        if maze.islands():   # the walls inside held others to the outer wall
            maze.walls |= inside
            continue
        blocks.append((r, c, rows, cols))
    if len(blocks) < count:
        raise ValueError("%d rooms do not fit in a %d x %d labyrinth" % (count, maze.rows, maze.cols))
    return blocks


def corner_panels(maze, rng, blocks, piece):
    """A wall piece at 45 degrees across a walled corner of each room that has one; (box, cell) pairs.

    The piece's ends lie on the two walls of the corner (caps overlapping them), so the
    triangle behind it is closed.
    """
    reach = piece / math.sqrt(2.0)   # from the corner along each wall to the piece's ends
    panels = []
    for r, c, rows, cols in blocks:
        corners = []
        for i, di in ((r, 1), (r + rows, -1)):
            for j, dj in ((c, 1), (c + cols, -1)):
                along_row = tuple(sorted([(i, j), (i, j + dj)]))
                along_col = tuple(sorted([(i, j), (i + di, j)]))
                if along_row in maze.walls and along_col in maze.walls:
                    cell = (i if di > 0 else i - 1, j if dj > 0 else j - 1)
                    if cell != (0, 0):   # the robot starts there
                        corners.append((i, j, di, dj, cell))
        if not corners:
            continue
        i, j, di, dj, cell = rng.choice(corners)
        x, y = j * piece, i * piece
        box = (x + dj * reach / 2.0, y + di * reach / 2.0, piece + WALL_THICKNESS, WALL_THICKNESS,
               math.atan2(di, -dj))
        panels.append((box, cell))
    return panels


def wall_boxes(maze, piece):
    """Wall pieces merged into straight runs, as boxes (cx, cy, w, h, yaw)."""
    boxes = []
    for horizontal in (True, False):
        lines = maze.rows + 1 if horizontal else maze.cols + 1
        length = maze.cols if horizontal else maze.rows
        for line in range(lines):
            run_start = None
            for k in range(length + 1):
                if horizontal:
                    present = k < length and ((line, k), (line, k + 1)) in maze.walls
                else:
                    present = k < length and ((k, line), (k + 1, line)) in maze.walls
                if present and run_start is None:
                    run_start = k
                elif not present and run_start is not None:
                    # Square caps: each run reaches half a thickness past its ends.
                    middle = 0.5 * (run_start + k) * piece
                    size = (k - run_start) * piece + WALL_THICKNESS
                    if horizontal:
                        boxes.append((middle, line * piece, size, WALL_THICKNESS, 0.0))
                    else:
                        boxes.append((line * piece, middle, WALL_THICKNESS, size, 0.0))
                    run_start = None
    return boxes


def generate_labyrinth(seed, rows, cols, piece=0.6, islands=False, tokens=None,
                       loop_fraction=0.1, rooms=0, angled=False):
    """A random labyrinth World, the same for the same arguments.

    tokens: how many tokens (default: about one cell in three, at most
    rows * cols - 1). loop_fraction: share of inner walls opened for loops.
    rooms: blocks of cells opened into rooms; angled: a 45-degree wall piece
    across a walled corner of each room that has one.
    """
    rng = random.Random(seed)
    maze = Maze(rows, cols)
    carve_perfect_maze(maze, rng)
    open_loops(maze, rng, loop_fraction)
    if islands:
        cut_island(maze, rng)
    blocks = open_rooms(maze, rng, rooms)
    panels = corner_panels(maze, rng, blocks, piece) if angled else []

    # No token in a cell a panel cuts: the closed triangle and the panel take its middle.
    cut = set(cell for _, cell in panels)
    cells = [(r, c) for r in range(rows) for c in range(cols) if (r, c) != (0, 0) and (r, c) not in cut]
    count = max(1, rows * cols // 3) if tokens is None else tokens
    if count > len(cells):
        raise ValueError("%d tokens do not fit in %d cells" % (count, len(cells)))
    # Tokens stay within `reach` of a cell centre, so they keep the clearance
    # from the walls and, one per cell, end up more than 0.2 m apart.
    reach = 0.5 * (piece - WALL_THICKNESS) - TOKEN_WALL_CLEARANCE - TOKEN_MARGIN
    if reach < 0.0:
        raise ValueError("piece %.2f m is too small for the token clearance" % piece)
    token_list = []
    for name, (r, c) in enumerate(rng.sample(cells, count)):
        token_list.append(Token(name, (c + 0.5) * piece + rng.uniform(-reach, reach),
                                (r + 0.5) * piece + rng.uniform(-reach, reach),
                                yaw=rng.uniform(-math.pi, math.pi)))

    # Start facing an open neighbour of the first cell.
    r, c = maze.open_cells((0, 0))[0]
    start = (0.5 * piece, 0.5 * piece, math.atan2(r, c))
    world = World.from_boxes("labyrinth-%d-%dx%d" % (seed, rows, cols),
                             wall_boxes(maze, piece) + [box for box, _ in panels], token_list, start)
    world.validate(world.name)
    return world
