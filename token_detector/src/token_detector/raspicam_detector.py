"""Red tokens in the forward Raspberry Pi camera image, and where they lie.

Pipeline per frame: JPEG decode -> HSV -> red mask over both ends of the hue
circle -> morphological open (drops speckles) and close (fills holes) ->
outer contours above a minimum area -> floor position of each blob.

The floor position comes from a plane homography (pixel -> floor point in
base_footprint) fitted by least squares to the real calibration grid. The
grid's points clamped to the image border (u = 0 or u = width) are where the
grid left the picture, not where the point was, so the fit leaves them out.
A blob's floor position is the area centroid of its contour projected onto
the floor: the image centroid is pulled to the far side (perspective shrinks
the far half of a flat token), the bottom-centre is its near edge.
"""

import math
import os

import cv2
import numpy as np
import rospkg

from token_detector.percepts import Detection

IMAGE_WIDTH = 410
IMAGE_HEIGHT = 308

# The seed's HSV bounds (OpenCV hue 0-180): red wraps round hue 0.
RED_RANGES = (((0, 50, 100), (15, 255, 255)),
              ((165, 50, 100), (180, 255, 255)))
MORPHOLOGY_KERNEL = 5     # px, square, seed value
MIN_AREA = 30.0           # px^2; a 10 cm token 1 m ahead still covers ~200 px^2
MAX_DISTANCE = 1.0        # m; the grid reaches 0.8 m, a little extrapolation is fine

JPEG_START = b"\xff\xd8"
JPEG_END = b"\xff\xd9"


def decode_jpeg(data):
    """BGR image of JPEG bytes, or None when the data is not a whole JPEG.

    A truncated frame would decode with a grey lower part, so frames
    without the end-of-image marker are refused too. Never raises.
    """
    try:
        data = bytes(data)
        if not (data.startswith(JPEG_START) and data.rstrip(b"\x00").endswith(JPEG_END)):
            return None
        image = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_COLOR)
    except (TypeError, ValueError, cv2.error):
        return None
    if image is None or image.ndim != 3 or image.shape[2] != 3:
        return None
    return image


def colour_mask(image, ranges=RED_RANGES, kernel_size=MORPHOLOGY_KERNEL):
    """uint8 mask (255: the pixel's HSV lies in one of ranges, red by default) of a BGR image, opened then closed."""
    hsv = cv2.cvtColor(image, cv2.COLOR_BGR2HSV)
    mask = np.zeros(hsv.shape[:2], dtype=np.uint8)
    for low, high in ranges:
        mask |= cv2.inRange(hsv, np.array(low, dtype=np.uint8), np.array(high, dtype=np.uint8))
    kernel = cv2.getStructuringElement(cv2.MORPH_RECT, (kernel_size, kernel_size))
    mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, kernel)
    return cv2.morphologyEx(mask, cv2.MORPH_CLOSE, kernel)


def colour_blobs(mask, min_area=MIN_AREA):
    """Outer contours ((N, 2) int pixel arrays) of mask blobs of at least min_area."""
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    return [contour.reshape(-1, 2) for contour in contours if cv2.contourArea(contour) >= min_area]


def shipped_grid():
    """Path of the real robot's calibration grid that token_detector ships (every camera user's default)."""
    return os.path.join(rospkg.RosPack().get_path("token_detector"), "config", "camera_grid_410x308.csv")


def load_grid(path):
    """Pixels (N, 2) and floor points (N, 2) of a calibration grid CSV."""
    try:
        grid = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except (IOError, OSError, ValueError) as error:
        raise ValueError("%s: cannot read the camera grid: %s" % (path, error))
    if grid.shape[1] != 4 or len(grid) < 4:
        raise ValueError("%s: need at least 4 rows of pixel_u,pixel_v,ground_x_m,ground_y_m"
                         % path)
    return grid[:, 0:2], grid[:, 2:4]


def polygon_centroid(points):
    """Area centroid of a simple polygon (N, 2); the vertex mean if degenerate."""
    x, y = points[:, 0], points[:, 1]
    x_next, y_next = np.roll(x, -1), np.roll(y, -1)
    cross = x * y_next - x_next * y
    area = cross.sum() / 2.0
    if abs(area) < 1e-12:
        return points.mean(axis=0)
    return np.array([((x + x_next) * cross).sum(), ((y + y_next) * cross).sum()]) / (6.0 * area)


class GroundProjection(object):
    """Plane homography from image pixels to floor points in the robot frame."""

    def __init__(self, homography):
        self.homography = np.asarray(homography, dtype=float)

    @classmethod
    def fit(cls, pixels, ground, width=IMAGE_WIDTH):
        """Least-squares homography on the grid points not clamped to the border."""
        pixels = np.asarray(pixels, dtype=float)
        ground = np.asarray(ground, dtype=float)
        inside = (pixels[:, 0] > 0.0) & (pixels[:, 0] < width - 1)
        homography, _ = cv2.findHomography(pixels[inside], ground[inside], 0)
        if homography is None:
            raise ValueError("the camera grid points do not determine a homography")
        # Scale so the homogeneous coordinate is positive below the horizon
        # (where the grid is): a non-positive one marks pixels above it.
        centre = homography @ np.append(pixels[inside].mean(axis=0), 1.0)
        return cls(homography * np.sign(centre[2]))

    @classmethod
    def from_grid_csv(cls, path, width=IMAGE_WIDTH):
        return cls.fit(*load_grid(path), width=width)

    def to_ground(self, pixels):
        """Floor points (N, 2) of pixels (N, 2); NaN above the horizon."""
        pixels = np.atleast_2d(np.asarray(pixels, dtype=float))
        homogeneous = np.column_stack([pixels, np.ones(len(pixels))]) @ self.homography.T
        scale = homogeneous[:, 2:3]
        with np.errstate(divide="ignore", invalid="ignore"):
            ground = homogeneous[:, 0:2] / scale
        ground[scale[:, 0] <= 1e-12] = np.nan
        return ground

    def errors(self, pixels, ground):
        """Floor distance (m) between each projected pixel and its true floor point."""
        return np.hypot(*(self.to_ground(pixels) - np.asarray(ground, dtype=float)).T)


class RaspicamDetector(object):
    """Detections (percepts.Detection, nearest first) of red tokens in a frame."""

    def __init__(self, projection, ranges=RED_RANGES, kernel_size=MORPHOLOGY_KERNEL,
                 min_area=MIN_AREA, max_distance=MAX_DISTANCE):
        self.projection = projection
        self.ranges = ranges
        self.kernel_size = int(kernel_size)
        self.min_area = float(min_area)
        self.max_distance = float(max_distance)

    def detect(self, image):
        """Detections in a BGR image."""
        detections = []
        for contour in colour_blobs(colour_mask(image, self.ranges, self.kernel_size), self.min_area):
            floor = self.projection.to_ground(contour)
            if np.isnan(floor).any():
                continue
            x, y = polygon_centroid(floor)
            distance = math.hypot(x, y)
            if distance <= self.max_distance:
                detections.append(Detection(float(x), float(y), distance, math.atan2(y, x)))
        return sorted(detections, key=lambda detection: detection.distance)

    def detect_jpeg(self, data):
        """Detections in JPEG bytes; None for a corrupt frame (the caller warns)."""
        image = decode_jpeg(data)
        return None if image is None else self.detect(image)
