"""Pixy CMUcam5 colour-blob camera at the front of the Burger, looking down.

The lens looks straight down from PIXY_HEIGHT above the floor, so the floor
maps to the Pixy image by a pure scale: the field of view is a rectangle on
the floor, 2 h tan(75/2 deg) across the robot by 2 h tan(47/2 deg) along it.
Mounted on a bracket at the front bumper (the Burger's plate ends about 4 cm
ahead of base_footprint), 4.5 cm up and centred 9 cm ahead, it sees a patch
of about 6.9 x 3.9 cm: smaller than a 10 cm token, so a token shows up only
when the robot drives onto it.

Image axes as the real Pixy reports them (320 x 200, origin top-left), with
the top of the image towards the robot's front and x growing to its right.

The real driver publishes roughly every third message without blocks even
while a token is in view. The model draws that per message from the caller's
seeded generator with probability 1/3, independently, so consumers cannot
rely on a fixed pattern.
"""

import math
from collections import namedtuple

import numpy as np

# The CMUcam5's image and field of view (its datasheet), and the mount on the Burger. The
# detector states its own: the model is the hardware it is tested against, not a copy of
# what it assumes (token_mission's test_pixy_detector_on_model checks the two agree).
IMAGE_WIDTH = 320
IMAGE_HEIGHT = 200
FOV_ACROSS = math.radians(75.0)
FOV_ALONG = math.radians(47.0)
PIXY_FORWARD = 0.09   # m ahead of base_footprint, centre of the view
PIXY_HEIGHT = 0.045   # m above the floor
RED_SIGNATURE = 1     # the signature the tokens' red is taught as

EMPTY_MESSAGE_PROBABILITY = 1.0 / 3.0

PixyBlock = namedtuple("PixyBlock", "signature x y width height angle")
PixyBlock.__doc__ = """One colour blob: centre x, y and size in Pixy pixels."""


def clip_polygon(points, axis, limit, keep_below):
    """Sutherland-Hodgman: part of a polygon on one side of x[axis] = limit."""
    clipped = []
    count = len(points)
    for i in range(count):
        current, following = points[i], points[(i + 1) % count]
        current_in = (current[axis] <= limit) == keep_below
        following_in = (following[axis] <= limit) == keep_below
        if current_in:
            clipped.append(current)
        if current_in != following_in:
            t = (limit - current[axis]) / (following[axis] - current[axis])
            clipped.append(current + t * (following - current))
    return clipped


def polygon_area(points):
    """Area of a simple polygon (shoelace formula)."""
    if len(points) < 3:
        return 0.0
    xy = np.asarray(points)
    x, y = xy[:, 0], xy[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def rectangle_corners(x, y, half_length, half_width, yaw):
    """Corners (4, 2) of a rectangle centred at x, y, its length along yaw."""
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])
    local *= [half_length, half_width]
    return np.array([x, y]) + local @ np.array([[c, s], [-s, c]])


class PixyModel(object):
    """Blocks the Pixy reports for red tokens under the front of the robot."""

    def __init__(self, forward=PIXY_FORWARD, height=PIXY_HEIGHT,
                 empty_probability=EMPTY_MESSAGE_PROBABILITY, jitter_px=0.0):
        self.forward = float(forward)
        self.half_across = height * math.tan(FOV_ACROSS / 2.0)
        self.half_along = height * math.tan(FOV_ALONG / 2.0)
        self.reach = math.hypot(self.half_along, self.half_across)   # view centre to a corner
        self.empty_probability = float(empty_probability)
        self.jitter_px = float(jitter_px)

    def field_of_view(self, pose):
        """World corners (4, 2) of the floor patch the Pixy sees."""
        x, y, yaw = pose
        return rectangle_corners(x + math.cos(yaw) * self.forward,
                                 y + math.sin(yaw) * self.forward,
                                 self.half_along, self.half_across, yaw)

    def to_image(self, pose, points_world):
        """Pixy image coordinates (N, 2) of floor points (N, 2)."""
        x, y, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        offset = np.asarray(points_world, dtype=float) - [x, y]
        along = c * offset[:, 0] + s * offset[:, 1] - self.forward
        across = -s * offset[:, 0] + c * offset[:, 1]
        u = IMAGE_WIDTH / 2.0 * (1.0 - across / self.half_across)
        v = IMAGE_HEIGHT / 2.0 * (1.0 - along / self.half_along)
        return np.column_stack([u, v])

    def observe(self, pose, tokens, rng=None):
        """Blocks for the tokens overlapping the view, largest first.

        rng draws the centre jitter when jitter_px > 0.
        """
        x, y, yaw = pose
        centre_x = x + math.cos(yaw) * self.forward
        centre_y = y + math.sin(yaw) * self.forward
        blocks = []
        for token in tokens:
            half = token.size / 2.0
            # Clipping every token's square at the Pixy's 50 Hz was the simulator's largest cost.
            if math.hypot(token.x - centre_x, token.y - centre_y) > self.reach + half * math.sqrt(2.0):
                continue
            corners = self.to_image(pose, rectangle_corners(
                token.x, token.y, half, half, token.yaw))
            visible = list(corners)
            for axis, limit in ((0, IMAGE_WIDTH), (1, IMAGE_HEIGHT)):
                visible = clip_polygon(visible, axis, 0.0, keep_below=False)
                visible = clip_polygon(visible, axis, limit, keep_below=True)
            area = polygon_area(visible)
            if area <= 0.0:
                continue
            low = np.min(visible, axis=0)
            high = np.max(visible, axis=0)
            centre = (low + high) / 2.0
            if self.jitter_px > 0.0 and rng is not None:
                centre = centre + rng.normal(0.0, self.jitter_px, 2)
            size = np.maximum(np.ceil(high - low), 1.0)
            blocks.append((area, PixyBlock(
                RED_SIGNATURE,
                int(np.clip(round(centre[0]), 0, IMAGE_WIDTH - 1)),
                int(np.clip(round(centre[1]), 0, IMAGE_HEIGHT - 1)),
                int(size[0]), int(size[1]), 0.0)))
        blocks.sort(key=lambda pair: -pair[0])
        return [block for _, block in blocks]

    def message_is_empty(self, rng):
        """Whether the driver's next message carries no blocks regardless."""
        return rng.random() < self.empty_probability

    def read(self, pose, tokens, rng):
        """Blocks of the next message; [] for an empty one (zero stamp)."""
        if self.message_is_empty(rng):
            return []
        return self.observe(pose, tokens, rng)
