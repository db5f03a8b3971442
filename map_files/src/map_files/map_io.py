"""Read and write occupancy maps in the map_server file format.

A map is two files: ``NAME.yaml`` with the metadata and an image (here a
PGM) with one pixel per cell.  The YAML keys are those map_server requires:

    image: NAME.pgm            # relative to the YAML file's folder
    resolution: 0.05           # metres per cell
    origin: [x, y, yaw]        # pose of the lower-left cell (see below)
    negate: 0
    occupied_thresh: 0.65
    free_thresh: 0.196
    mode: trinary              # optional: trinary (default), scale or raw

Loading follows map_server: a pixel's occupancy probability is
``p = (255 - value) / 255`` (``p = value / 255`` when ``negate``); cells with
``p > occupied_thresh`` are occupied (100), ``p < free_thresh`` free (0), and
the rest unknown (-1) in trinary mode or scaled to 1..99 in scale mode.

Saving follows map_saver: trinary pixels (254 free, 0 occupied, 205
unknown) in a binary P5 PGM, the image's top row being the grid's last row.

The grid is stored as in nav_msgs/OccupancyGrid: ``data[row, col]`` with row
0 at the bottom (smallest y).

Where the origin lies in the lower-left cell, the ROS nodes disagree:
map_server's readers (costmap_2d, rviz) take it as the cell's lower-left
corner, as ``OccupancyMap`` does; slam_gmapping writes, and amcl reads, the
cell's centre (GMapping's ``map2world`` of cell (0, 0), amcl's ``MAP_WXGX``).
The robot's maps are gmapping's, so code that must see a map as amcl does
(the simulator building the walls gmapping saw, the localization gate's scan
check) reads it through ``corner_of_centred_origin``.
"""

import math
import os

import numpy as np
import yaml

from map_files.atomic_file import write_atomically

OCCUPIED = 100
FREE = 0
UNKNOWN = -1

# map_saver's fixed output thresholds (percent) and pixel values.
SAVER_OCCUPIED_PERCENT = 65
SAVER_FREE_PERCENT = 25
PIXEL_FREE = 254
PIXEL_OCCUPIED = 0
PIXEL_UNKNOWN = 205


def corner_of_centred_origin(origin, resolution):
    """Lower-left corner (x, y, yaw) of cell (0, 0) of a map whose origin is that cell's centre."""
    x, y, yaw = origin
    half = 0.5 * resolution
    c, s = math.cos(yaw), math.sin(yaw)
    return (x - half * (c - s), y - half * (s + c), yaw)


def centred_origin(corner, resolution):
    """The origin gmapping would write for a map whose cell (0, 0) has this lower-left corner."""
    x, y, yaw = corner
    half = 0.5 * resolution
    c, s = math.cos(yaw), math.sin(yaw)
    return (x + half * (c - s), y + half * (s + c), yaw)


class MapError(Exception):
    """A map file is missing or malformed; the message names file and problem."""


class OccupancyMap(object):
    """An occupancy grid with its placement in the world.

    data: int8 array (rows, cols), row 0 at the bottom; 100 occupied,
          0 free, -1 unknown (1..99 possible in scale mode).
    resolution: metres per cell.
    origin: (x, y, yaw) of the lower-left corner of cell (0, 0) (a gmapping
        map's file gives that cell's centre: corner_of_centred_origin).
    """

    def __init__(self, data, resolution, origin=(0.0, 0.0, 0.0)):
        self.data = np.asarray(data, dtype=np.int8)
        if self.data.ndim != 2:
            raise ValueError("map data must be a 2D grid")
        self.resolution = float(resolution)
        self.origin = tuple(float(v) for v in origin)

    @property
    def height(self):
        return self.data.shape[0]

    @property
    def width(self):
        return self.data.shape[1]


def read_pgm(path):
    """Return the pixels of a P5 (binary) or P2 (ASCII) PGM as a uint8 array.

    Rows are in file order (row 0 = top of the image). Grey values are
    rescaled to 0..255 when the file's maxval is not 255.
    """
    try:
        with open(path, "rb") as f:
            content = f.read()
    except IOError as e:
        raise MapError("%s: cannot read image: %s" % (path, e.strerror))
    magic = content[:2]
    if magic not in (b"P5", b"P2"):
        raise MapError("%s: not a PGM image (expected P5 or P2 header)" % path)

    # Header: magic, width, height, maxval, separated by whitespace, with
    # '#' comments allowed; for P5 exactly one whitespace byte follows maxval.
    fields = []
    pos = 2
    while len(fields) < 3:
        while pos < len(content) and content[pos:pos + 1].isspace():
            pos += 1
        if content[pos:pos + 1] == b"#":
            end = content.find(b"\n", pos)
            pos = len(content) if end < 0 else end + 1
            continue
        start = pos
        while pos < len(content) and not content[pos:pos + 1].isspace():
            pos += 1
        if start == pos:
            raise MapError("%s: truncated PGM header" % path)
        fields.append(content[start:pos])
    try:
        width, height, maxval = (int(v) for v in fields)
    except ValueError:
        raise MapError("%s: malformed PGM header" % path)
    if width <= 0 or height <= 0 or not 0 < maxval < 65536:
        raise MapError("%s: invalid PGM size or maxval" % path)

    count = width * height
    if magic == b"P5":
        body = content[pos + 1:]
        dtype = np.dtype(">u2") if maxval > 255 else np.dtype(np.uint8)
        if len(body) < count * dtype.itemsize:
            raise MapError("%s: PGM pixel data is truncated" % path)
        pixels = np.frombuffer(body, dtype=dtype, count=count)
    else:
        try:
            pixels = np.array(content[pos:].split()[:count], dtype=np.int64)
        except ValueError:
            raise MapError("%s: malformed ASCII PGM pixel data" % path)
        if pixels.size < count:
            raise MapError("%s: PGM pixel data is truncated" % path)
    pixels = pixels.reshape(height, width).astype(np.int64)
    if maxval != 255:
        pixels = np.rint(pixels * (255.0 / maxval))
    return np.clip(pixels, 0, 255).astype(np.uint8)


def _required(meta, key, yaml_path):
    if key not in meta:
        raise MapError("%s: missing key '%s'" % (yaml_path, key))
    return meta[key]


def _number(value, key, yaml_path):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise MapError("%s: '%s' must be a number, got %r" % (yaml_path, key, value))
    return float(value)


def load_map(yaml_path):
    """Load a map_server map (YAML + image) into an OccupancyMap."""
    try:
        with open(yaml_path) as f:
            meta = yaml.safe_load(f)
    except IOError as e:
        raise MapError("%s: cannot read map yaml: %s" % (yaml_path, e.strerror))
    except yaml.YAMLError as e:
        raise MapError("%s: malformed YAML: %s" % (yaml_path, e))
    if not isinstance(meta, dict):
        raise MapError("%s: map yaml must be a mapping" % yaml_path)

    image = _required(meta, "image", yaml_path)
    if not isinstance(image, str) or not image:
        raise MapError("%s: 'image' must be a file name" % yaml_path)
    resolution = _number(_required(meta, "resolution", yaml_path), "resolution", yaml_path)
    if resolution <= 0.0:
        raise MapError("%s: 'resolution' must be positive" % yaml_path)
    origin = _required(meta, "origin", yaml_path)
    if not isinstance(origin, (list, tuple)) or len(origin) != 3:
        raise MapError("%s: 'origin' must be [x, y, yaw]" % yaml_path)
    origin = [_number(v, "origin", yaml_path) for v in origin]
    negate = _required(meta, "negate", yaml_path)
    if negate not in (0, 1, True, False):
        raise MapError("%s: 'negate' must be 0 or 1" % yaml_path)
    occupied_thresh = _number(_required(meta, "occupied_thresh", yaml_path),
                              "occupied_thresh", yaml_path)
    free_thresh = _number(_required(meta, "free_thresh", yaml_path), "free_thresh", yaml_path)
    if not 0.0 <= free_thresh < occupied_thresh <= 1.0:
        raise MapError("%s: invalid thresholds: need 0 <= free_thresh (%g) < "
                       "occupied_thresh (%g) <= 1" % (yaml_path, free_thresh, occupied_thresh))
    mode = meta.get("mode", "trinary")
    if mode not in ("trinary", "scale", "raw"):
        raise MapError("%s: unknown mode %r" % (yaml_path, mode))

    image_path = image
    if not os.path.isabs(image_path):
        image_path = os.path.join(os.path.dirname(os.path.abspath(yaml_path)), image)
    if not os.path.isfile(image_path):
        raise MapError("%s: image file '%s' not found" % (yaml_path, image_path))
    pixels = read_pgm(image_path).astype(np.float64)
    if negate:
        pixels = 255.0 - pixels

    if mode == "raw":
        data = pixels.astype(np.int16)
    else:
        occupancy = (255.0 - pixels) / 255.0
        data = np.full(pixels.shape, UNKNOWN, dtype=np.int16)
        if mode == "scale":
            between = (occupancy >= free_thresh) & (occupancy <= occupied_thresh)
            ratio = (occupancy - free_thresh) / (occupied_thresh - free_thresh)
            data[between] = (1 + 98 * ratio[between]).astype(np.int16)
        data[occupancy > occupied_thresh] = OCCUPIED
        data[occupancy < free_thresh] = FREE
    # The image's top row is the map's last row (largest y).
    return OccupancyMap(data[::-1].astype(np.int8), resolution, origin)


def check_saver_thresholds(occupied_percent, free_percent):
    """Raise MapError unless 0 <= free < occupied <= 100, as map_saver demands."""
    if not 0 <= free_percent < occupied_percent <= 100:
        raise MapError("invalid thresholds: need 0 <= free (%g) < occupied (%g) <= 100"
                       % (free_percent, occupied_percent))


def save_map(path_without_ext, grid, occupied_percent=SAVER_OCCUPIED_PERCENT,
             free_percent=SAVER_FREE_PERCENT):
    """Write grid (an OccupancyMap) as PATH.yaml + PATH.pgm, like map_saver.

    Cells of 0..free_percent become free pixels, occupied_percent..100
    occupied ones, the rest unknown (map_saver's --free and --occ). The YAML
    names the image by its base name, so the pair can be moved; like
    map_saver it always states map_server's default thresholds.
    Returns the path of the YAML file.
    """
    check_saver_thresholds(occupied_percent, free_percent)
    data = np.asarray(grid.data)
    height, width = data.shape
    pixels = np.full(data.shape, PIXEL_UNKNOWN, dtype=np.uint8)
    pixels[(data >= 0) & (data <= free_percent)] = PIXEL_FREE
    pixels[data >= occupied_percent] = PIXEL_OCCUPIED
    header = "P5\n# CREATOR: map_saver.cpp %.3f m/pix\n%d %d\n255\n" % (
        grid.resolution, width, height)
    pgm_path = path_without_ext + ".pgm"
    write_atomically(pgm_path, header.encode("ascii") + pixels[::-1].tobytes())

    x, y, yaw = grid.origin
    meta = ("image: %s\nresolution: %f\norigin: [%f, %f, %f]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n\n") % (
        os.path.basename(pgm_path), grid.resolution, x, y, yaw)
    yaml_path = path_without_ext + ".yaml"
    write_atomically(yaml_path, meta.encode("ascii"))
    return yaml_path
