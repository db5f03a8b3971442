"""Fast synthetic images of the labyrinth for the forward Raspberry Pi camera.

The scene is 2.5D: a flat floor with flat tokens on it and vertical walls of
one height. That allows a ray caster with almost all work done once:

- per pixel, at construction: its ray in the robot frame, the horizontal
  azimuth of that ray, its slope (rise per metre of horizontal travel) and
  the horizontal range at which it meets the floor;
- per frame: one 2D ray per azimuth bin against the wall segments. A pixel
  shows a wall when the wall along its azimuth is nearer than its floor hit
  and the ray is still below the wall top there; otherwise it shows the floor
  (or the dark background for rays that never come down).

With all walls of one height and the camera below their top (0.15 m against
0.20 m on the Burger), the first wall along an azimuth is the only one a
pixel can see. A camera above the wall top would see over the first wall onto
the floor; a second wall behind it is then not drawn.

Other robots of a team show only as their markers: an upright coloured
cylinder about each body's centre (MARKER_*), cast per azimuth bin as the
walls are, in front of whatever wall or floor lies behind it.
"""

import cv2
import numpy as np

from labyrinth_sim.raycast import SegmentCaster

BACKGROUND_BGR = (28, 28, 32)
FLOOR_BGR = (168, 188, 200)      # light grey-beige lab floor
TOKEN_BGR = (42, 36, 205)        # red paper, hue ~0 in OpenCV's 0-180 scale
WALL_BGR = (236, 240, 242)       # white paper-covered wall pieces
WALL_SHADES = 32                 # wall brightness levels by incidence angle
WALL_MIN_SHADE = 0.78            # a wall seen edge-on, relative to head-on

BACKGROUND, FLOOR, TOKEN, WALL_FIRST = 0, 1, 2, 3

NOISE_BANK_FRAMES = 2

# The coloured sleeve a team robot wears round its upper plates, for the others' cameras.
MARKER_RADIUS = 0.06     # m, inside the Burger's 7 cm half width
MARKER_BOTTOM = 0.09     # m above the floor
MARKER_TOP = 0.19        # m, the Burger's top plate


def encode_jpeg(image, quality=80):
    """JPEG bytes of a BGR image, as raspicam_node publishes them."""
    ok, data = cv2.imencode(".jpg", image,
                            [int(cv2.IMWRITE_JPEG_QUALITY), int(quality)])
    if not ok:
        raise RuntimeError("JPEG encoding failed")
    return data.tobytes()


class CameraRenderer(object):
    """Renders BGR uint8 images of a world for a robot pose.

    lighting: 0 (off) to 1 (strong) random global gain and soft linear
        gradient, drawn once from the seed (the lab lights do not flicker).
    noise_std: standard deviation of gaussian pixel noise (grey levels).
    vignetting: fraction of brightness lost in the image corners.
    max_range: walls and tokens beyond this distance (m) may be left out;
        the floor still shows.
    """

    def __init__(self, camera, lighting=0.0, noise_std=0.0, vignetting=0.15,
                 seed=0, max_range=6.0, bins_per_pixel=1.5):
        self.camera = camera
        self.max_range = float(max_range)
        self.shape = (camera.height, camera.width)
        self._rng = np.random.default_rng(seed)
        self._prepare_rays(camera.pixel_rays(), bins_per_pixel)
        self._palette = self._make_palette()
        self._gain = self._make_gain(lighting, vignetting)
        self._noise = self._make_noise_bank(noise_std)
        self._world = self._caster = self._edges = None
        self._marker_labels = {}   # BGR colour -> its label, appended to the palette when first drawn

    def _prepare_rays(self, rays, bins_per_pixel):
        rays = rays.reshape(-1, 3)
        horizontal = np.hypot(rays[:, 0], rays[:, 1])
        self._slope = rays[:, 2] / horizontal
        self._camera_xy = self.camera.position[0:2]
        self._camera_z = self.camera.position[2]
        descending = self._slope < 0.0
        self._floor_range = np.full(len(rays), np.inf)
        self._floor_range[descending] = (self._camera_z
                                         / -self._slope[descending])
        self._base_labels = np.where(descending, FLOOR,
                                     BACKGROUND).astype(np.uint8)

        azimuth = np.arctan2(rays[:, 1], rays[:, 0])
        step = 1.0 / (self.camera.focal_px * bins_per_pixel)
        self._bin_step = step
        self._bin_azimuths = np.arange(azimuth.min(), azimuth.max() + step,
                                       step)
        self._pixel_bin = np.rint((azimuth - azimuth.min())
                                  / step).astype(np.intp)

        # Floor points in the robot frame, sorted by forward distance so a
        # token only tests the pixels in its own x band.
        near = self._floor_range <= self.max_range
        pixel_index = np.flatnonzero(near)
        unit = rays[near, 0:2] / horizontal[near, None]
        floor_xy = self._camera_xy + unit * self._floor_range[near, None]
        order = np.argsort(floor_xy[:, 0], kind="stable")
        self._floor_xy = floor_xy[order]
        self._floor_pixel = pixel_index[order]

    @staticmethod
    def _make_palette():
        palette = np.zeros((WALL_FIRST + WALL_SHADES, 3), dtype=np.uint8)
        palette[BACKGROUND] = BACKGROUND_BGR
        palette[FLOOR] = FLOOR_BGR
        palette[TOKEN] = TOKEN_BGR
        shades = np.linspace(WALL_MIN_SHADE, 1.0, WALL_SHADES)
        palette[WALL_FIRST:] = np.rint(np.outer(shades, WALL_BGR))
        return palette

    def _make_gain(self, lighting, vignetting):
        height, width = self.shape
        v, u = np.mgrid[0:height, 0:width].astype(np.float32)
        # Normalised so the image corners are at radius 1.
        x = (u - (width - 1) / 2.0) / ((width - 1) / 2.0)
        y = (v - (height - 1) / 2.0) / ((height - 1) / 2.0)
        gain = 1.0 - vignetting * (x * x + y * y) / 2.0
        if lighting > 0.0:
            level = 1.0 + lighting * self._rng.uniform(-0.25, 0.15)
            direction = self._rng.uniform(0.0, 2.0 * np.pi)
            ramp = lighting * self._rng.uniform(0.0, 0.15)
            gain *= level * (1.0 + ramp * (np.cos(direction) * x
                                           + np.sin(direction) * y) / 1.414)
        if np.allclose(gain, 1.0):
            return None
        return np.repeat(gain[:, :, None], 3, axis=2).astype(np.float32)

    def _make_noise_bank(self, noise_std):
        # Drawing fresh gaussian noise costs more than the whole render, so
        # each frame takes a random window of a pre-drawn bank.
        if noise_std <= 0.0:
            return None
        size = NOISE_BANK_FRAMES * self.shape[0] * self.shape[1] * 3
        return (noise_std * self._rng.standard_normal(size)).astype(np.float32)

    def render(self, world, pose, markers=()):
        """Image (height, width, 3) uint8 BGR of world seen from pose.

        markers: (x, y, (b, g, r)) of the other robots' marker centres in the world.
        """
        x, y, yaw = pose
        c, s = np.cos(yaw), np.sin(yaw)
        rotation = np.array([[c, -s], [s, c]])
        camera_world = np.array([x, y]) + rotation @ self._camera_xy

        labels = self._base_labels.copy()
        self._draw_tokens(labels, world.tokens, pose)
        walls = self._draw_walls(labels, world, camera_world, yaw)
        for marker in markers:
            self._draw_marker(labels, marker, camera_world, yaw, walls)
        image = np.take(self._palette, labels, axis=0).reshape(self.shape
                                                               + (3,))
        return self._apply_lighting_and_noise(image)

    def _draw_tokens(self, labels, tokens, pose):
        x, y, yaw = pose
        c, s = np.cos(yaw), np.sin(yaw)
        floor_x = self._floor_xy[:, 0]
        for token in tokens:
            dx, dy = token.x - x, token.y - y
            centre = (c * dx + s * dy, -s * dx + c * dy)
            half = token.size / 2.0
            reach = half * np.sqrt(2.0)
            if np.hypot(*centre) > self.max_range + reach:
                continue
            first, last = np.searchsorted(
                floor_x, [centre[0] - reach, centre[0] + reach])
            if first == last:
                continue
            offset = self._floor_xy[first:last] - centre
            relative_yaw = token.yaw - yaw
            cr, sr = np.cos(relative_yaw), np.sin(relative_yaw)
            along = cr * offset[:, 0] + sr * offset[:, 1]
            across = -sr * offset[:, 0] + cr * offset[:, 1]
            inside = (np.abs(along) <= half) & (np.abs(across) <= half)
            labels[self._floor_pixel[first:last][inside]] = TOKEN

    def _draw_walls(self, labels, world, camera_world, yaw):
        if self._world is not world:
            # The walls stay put while a world is rendered: prepare them once.
            self._world, self._caster = world, SegmentCaster(world.segments)
            segments = np.asarray(world.segments, dtype=float).reshape(-1, 4)
            self._edges = segments[:, 2:4] - segments[:, 0:2]
        ranges, hits = self._caster.cast(camera_world[0], camera_world[1], yaw + self._bin_azimuths[0],
                                         self._bin_step, len(self._bin_azimuths), self.max_range)
        # Walls facing the camera look brighter: shade by |cos| of the incidence angle.
        incidence = np.ones(len(ranges))
        seen = hits >= 0
        edge = self._edges[hits[seen]]
        theta = yaw + self._bin_azimuths[seen]
        incidence[seen] = (np.abs(np.cos(theta) * edge[:, 1] - np.sin(theta) * edge[:, 0])
                           / np.maximum(np.hypot(edge[:, 0], edge[:, 1]), 1e-12))
        wall_range = ranges[self._pixel_bin]
        hit_height = self._camera_z + wall_range * self._slope
        is_wall = ((wall_range < self._floor_range)
                   & (hit_height <= world.wall_height))
        shade = np.rint(incidence * (WALL_SHADES - 1)).astype(np.uint8)
        wall_labels = WALL_FIRST + shade
        labels[is_wall] = wall_labels[self._pixel_bin[is_wall]]
        return wall_range, is_wall

    def _draw_marker(self, labels, marker, camera_world, yaw, walls):
        """One marker cylinder: the pixels whose ray meets it before any wall or the floor.

        walls: _draw_walls' (range along each pixel's azimuth, pixels showing a wall).
        """
        wall_range, is_wall = walls
        mx, my, colour = marker
        centre = np.array([mx, my]) - camera_world
        if np.hypot(*centre) > self.max_range + MARKER_RADIUS:
            return
        theta = yaw + self._bin_azimuths
        along = np.cos(theta) * centre[0] + np.sin(theta) * centre[1]
        across_sq = centre @ centre - along ** 2
        with np.errstate(invalid="ignore"):
            bin_range = np.where(across_sq <= MARKER_RADIUS ** 2,
                                 along - np.sqrt(MARKER_RADIUS ** 2 - across_sq), np.inf)
        bin_range[bin_range <= 0.0] = np.inf   # behind the camera, or the camera inside the marker
        marker_range = bin_range[self._pixel_bin]
        height = self._camera_z + marker_range * self._slope
        seen = (~(is_wall & (wall_range <= marker_range)) & (marker_range < self._floor_range)
                & (height >= MARKER_BOTTOM) & (height <= MARKER_TOP))
        labels[seen] = self._marker_label(tuple(int(v) for v in colour))

    def _marker_label(self, colour):
        if colour not in self._marker_labels:
            self._marker_labels[colour] = len(self._palette)
            self._palette = np.vstack([self._palette, np.array([colour], dtype=np.uint8)])
        return self._marker_labels[colour]

    def _apply_lighting_and_noise(self, image):
        if self._gain is None and self._noise is None:
            return image
        # OpenCV arithmetic saturates to uint8 and is several times faster
        # than the numpy equivalent.
        if self._noise is None:
            return cv2.multiply(image, self._gain, dtype=cv2.CV_8U)
        start = self._rng.integers(0, len(self._noise) - image.size + 1)
        noise = self._noise[start:start + image.size].reshape(image.shape)
        if self._gain is not None:
            image = cv2.multiply(image, self._gain, dtype=cv2.CV_32F)
        return cv2.add(image, noise, dtype=cv2.CV_8U)
