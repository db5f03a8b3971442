"""The mission report's picture: the saved map with tokens and trajectories, drawn with OpenCV.

Everything is drawn in the map frame. The map is cropped to its known cells
(and anything drawn outside them), enlarged to about TARGET_SIZE pixels with
whole pixels per cell so walls stay crisp, and a side panel carries the
legend and the key figures, so nothing covers the labyrinth.
"""
import math

import cv2
import numpy as np

from grid_navigation.planar import compose, inverse
from map_files.map_io import FREE, OCCUPIED

TARGET_SIZE = 900       # px, the longer side of the map area
MARGIN = 0.3            # m of map around what is drawn
PANEL_WIDTH = 380       # px, legend and figures
FONT = cv2.FONT_HERSHEY_SIMPLEX
TOKEN_SIZE = 0.10       # m, the paper tokens' side

# BGR colours, distinguishable for most colour-blind readers too.
WHITE, BLACK = (255, 255, 255), (0, 0, 0)
UNKNOWN_GREY, WALL_GREY = (200, 200, 200), (60, 60, 60)
TRUE_COLOUR = (40, 160, 40)       # green squares
FOUND_COLOUR = (30, 30, 220)      # red discs
# Paths in order: phase 1 blue, phase 2 (a team's first robot) orange, a team's others teal,
# magenta, ochre; a tour is dashed in its path's colour, darker.
PATH_COLOURS = [(200, 110, 0), (0, 150, 255), (150, 150, 0), (170, 0, 190), (0, 170, 200)]
TOUR_SHADE = 0.55
BUMP_COLOUR = (0, 0, 0)


class Layers(object):
    """What to draw, all in the map frame (m).

    trajectories: [(label, [[(x, y), ...], ...])], one per phase (a team's phase 2: per robot),
        in phase order; each a list of pieces (a teleport starts a new one).
    true_tokens, found_tokens: [(name, x, y)].
    tours: [(index, [(x, y), ...])], a phase 2 robot's tour from its start through the tokens in
        visiting order, and the index of its trajectory.
    bumps: [(x, y)].
    """

    def __init__(self, trajectories=(), true_tokens=(), found_tokens=(), tours=(), bumps=()):
        self.trajectories = list(trajectories)
        self.true_tokens = list(true_tokens)
        self.found_tokens = list(found_tokens)
        self.tours = list(tours)
        self.bumps = list(bumps)

    def points(self):
        xy = [p for _, pieces in self.trajectories for piece in pieces for p in piece]
        xy += [p for _, tour in self.tours for p in tour] + list(self.bumps)
        return xy + [(x, y) for _, x, y in self.true_tokens + self.found_tokens]


class MapView(object):
    """Map-frame metres to pixels of the cropped, enlarged map."""

    def __init__(self, grid, extra_points):
        self.grid = grid
        self.map_to_grid = inverse(grid.origin)
        rows, cols = np.nonzero(grid.data != -1)
        if len(rows) == 0:  # nothing known: keep the whole grid
            rows, cols = np.array([0, grid.height - 1]), np.array([0, grid.width - 1])
        cells = [(c, r) for c, r in ((cols.min(), rows.min()), (cols.max() + 1, rows.max() + 1))]
        cells += [self.cell(x, y) for x, y in extra_points]
        pad = MARGIN / grid.resolution
        xs, ys = [c for c, _ in cells], [r for _, r in cells]
        self.col0, self.row0 = int(math.floor(min(xs) - pad)), int(math.floor(min(ys) - pad))
        self.cols = int(math.ceil(max(xs) + pad)) - self.col0
        self.rows = int(math.ceil(max(ys) + pad)) - self.row0
        self.scale = max(1, int(TARGET_SIZE / max(self.cols, self.rows)))  # px per cell

    def cell(self, x, y):
        """Fractional (col, row) of a map-frame point."""
        gx, gy, _ = compose(self.map_to_grid, (x, y, 0.0))
        return gx / self.grid.resolution, gy / self.grid.resolution

    def pixel(self, x, y):
        col, row = self.cell(x, y)
        # Image rows grow downwards, map rows upwards.
        return (int(round((col - self.col0) * self.scale)),
                int(round((self.rows - (row - self.row0)) * self.scale)))

    def metres(self, length):
        return length / self.grid.resolution * self.scale

    def background(self):
        """The map's cells in the crop (outside the grid: unknown), enlarged, as BGR."""
        image = np.full((self.rows, self.cols, 3), UNKNOWN_GREY, dtype=np.uint8)
        r0, c0 = max(0, self.row0), max(0, self.col0)
        r1, c1 = min(self.grid.height, self.row0 + self.rows), min(self.grid.width, self.col0 + self.cols)
        if r1 > r0 and c1 > c0:
            data = self.grid.data[r0:r1, c0:c1]
            window = image[r0 - self.row0:r1 - self.row0, c0 - self.col0:c1 - self.col0]
            window[data == FREE] = WHITE
            window[data >= OCCUPIED // 2] = WALL_GREY
        image = image[::-1]
        return cv2.resize(image, (self.cols * self.scale, self.rows * self.scale), interpolation=cv2.INTER_NEAREST)


def path_colour(index):
    return PATH_COLOURS[index % len(PATH_COLOURS)]


def tour_colour(index):
    return tuple(int(TOUR_SHADE * channel) for channel in path_colour(index))


def text(image, position, words, colour, scale=0.5, thickness=1):
    """Text with a white halo, readable on walls and paths alike."""
    cv2.putText(image, words, position, FONT, scale, WHITE, thickness + 3, cv2.LINE_AA)
    cv2.putText(image, words, position, FONT, scale, colour, thickness, cv2.LINE_AA)


def dashed_line(image, a, b, colour, dash=10):
    length = math.hypot(b[0] - a[0], b[1] - a[1])
    for start in np.arange(0.0, length, 2 * dash):
        end = min(length, start + dash)
        p = tuple(int(round(a[i] + (b[i] - a[i]) * start / length)) for i in range(2))
        q = tuple(int(round(a[i] + (b[i] - a[i]) * end / length)) for i in range(2))
        cv2.line(image, p, q, colour, 2, cv2.LINE_AA)


def scale_bar(image, view):
    """A bar of a round length, about a fifth of the map's width, bottom left."""
    metres = max(0.1, view.grid.resolution * view.cols / 5.0)
    length = min((s for s in (0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0) if s >= metres), default=10.0)
    pixels = int(round(view.metres(length)))
    x0, y0 = 15, image.shape[0] - 15
    cv2.rectangle(image, (x0 - 5, y0 - 28), (x0 + max(pixels, 45) + 5, y0 + 6), WHITE, -1)
    cv2.line(image, (x0, y0), (x0 + pixels, y0), BLACK, 3)
    for x in (x0, x0 + pixels):
        cv2.line(image, (x, y0 - 6), (x, y0 + 3), BLACK, 2)
    label = '%g m' % length if length >= 1.0 else '%d cm' % round(100 * length)
    cv2.putText(image, label, (x0, y0 - 10), FONT, 0.5, BLACK, 1, cv2.LINE_AA)


def draw_map_layers(view, layers):
    image = view.background()
    for index, (_, pieces) in enumerate(layers.trajectories):
        lines = [np.array([view.pixel(x, y) for x, y in piece], dtype=np.int32) for piece in pieces]
        cv2.polylines(image, lines, False, path_colour(index), 2, cv2.LINE_AA)
    for index, tour in layers.tours:
        for a, b in zip(tour, tour[1:]):
            dashed_line(image, view.pixel(*a), view.pixel(*b), tour_colour(index))
    for x, y in layers.bumps:
        u, v = view.pixel(x, y)
        cv2.drawMarker(image, (u, v), BUMP_COLOUR, cv2.MARKER_TILTED_CROSS, 12, 2)
    half = max(3, int(round(view.metres(TOKEN_SIZE / 2))))
    for name, x, y in layers.true_tokens:
        u, v = view.pixel(x, y)
        cv2.rectangle(image, (u - half, v - half), (u + half, v + half), TRUE_COLOUR, 2)
        text(image, (u + half + 3, v + half + 12), str(name), TRUE_COLOUR)
    radius = max(3, half // 2)
    for name, x, y in layers.found_tokens:
        u, v = view.pixel(x, y)
        cv2.circle(image, (u, v), radius, FOUND_COLOUR, -1, cv2.LINE_AA)
        text(image, (u + half + 3, v - half - 3), str(name), FOUND_COLOUR)
    scale_bar(image, view)
    return image


def panel_text(panel, words, y, scale, thickness):
    """A line of the panel; a long one shrinks rather than running off the edge."""
    width = cv2.getTextSize(words, FONT, scale, thickness)[0][0]
    scale *= min(1.0, (panel.shape[1] - 24.0) / max(1, width))
    cv2.putText(panel, words, (12, y), FONT, scale, BLACK, thickness, cv2.LINE_AA)


def draw_panel(height, layers, title, figures):
    """Legend, then the title and the key figures, one per line."""
    panel = np.full((height, PANEL_WIDTH, 3), 245, dtype=np.uint8)
    y = 30
    panel_text(panel, title, y, 0.65, 2)
    y += 30
    entries = [('line', path_colour(i), label) for i, (label, _) in enumerate(layers.trajectories)]
    entries += [('square', TRUE_COLOUR, 'true token (name)'), ('disc', FOUND_COLOUR, 'found token (name)')]
    entries += [('dash', tour_colour(i), layers.trajectories[i][0].replace('true path', 'tour'))
                for i, _ in layers.tours]
    if layers.bumps:
        entries.append(('cross', BUMP_COLOUR, 'bump'))
    for kind, colour, label in entries:
        centre = (32, y - 5)
        if kind == 'line':
            cv2.line(panel, (14, y - 5), (50, y - 5), colour, 3, cv2.LINE_AA)
        elif kind == 'dash':
            dashed_line(panel, (14, y - 5), (50, y - 5), colour, dash=7)
        elif kind == 'square':
            cv2.rectangle(panel, (centre[0] - 7, centre[1] - 7), (centre[0] + 7, centre[1] + 7), colour, 2)
        elif kind == 'disc':
            cv2.circle(panel, centre, 5, colour, -1, cv2.LINE_AA)
        else:
            cv2.drawMarker(panel, centre, colour, cv2.MARKER_TILTED_CROSS, 12, 2)
        cv2.putText(panel, label, (62, y), FONT, 0.5, BLACK, 1, cv2.LINE_AA)
        y += 24
    y += 12
    for line in figures:
        panel_text(panel, line, y, 0.47, 1)
        y += 21
    return panel


def draw_report(grid, layers, title, figures):
    """The report image (BGR): grid (map_files OccupancyMap), layers (Layers), title and figure lines."""
    view = MapView(grid, layers.points())
    image = draw_map_layers(view, layers)
    needed = 80 + 24 * (3 + len(layers.trajectories) + len(layers.tours)) + 21 * len(figures)
    if image.shape[0] < needed:  # a tiny map still gets a readable panel
        image = np.vstack([image, np.full((needed - image.shape[0], image.shape[1], 3), 245, np.uint8)])
    return np.hstack([image, draw_panel(image.shape[0], layers, title, figures)])
