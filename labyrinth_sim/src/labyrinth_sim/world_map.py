"""A simulator world as the occupancy map a perfect mapper would have saved.

Tests and benchmarks of phase 2's nodes need the map of a world without
mapping it first. A cell is occupied when any part of a wall overlaps it
(sampled on a supersample grid inside the cell): a mapper marks every cell
a wall surface passes through, and thin walls never fall between cell centres.
The world's free space for a round robot is the benchmarks' reference for
shortest paths.
"""
import math

import numpy as np
from scipy import ndimage

from grid_navigation.planar import compose, inverse
from map_files.map_io import OccupancyMap

OCCUPIED, FREE = 100, 0


def world_occupancy_map(world, resolution=0.05, frame=(0.0, 0.0, 0.0), supersample=5, min_solid=None):
    """map_io.OccupancyMap of the world; frame is the map frame's pose in the world.

    frame=world.start gives phase 1's map frame (the robot's start pose).
    min_solid: the fraction of a cell's samples that must be solid for it to
    be occupied; None: any. 0.5 marks the cells a wall mostly covers (never
    thinner than the wall: a one-cell wall covers half of two cells at worst),
    for planners measured against the true walls.
    """
    x0, y0, x1, y1 = world.bounds
    cols = int(math.ceil((x1 - x0) / resolution))
    rows = int(math.ceil((y1 - y0) / resolution))
    offsets = (np.arange(supersample) + 0.5) / supersample * resolution
    xs = x0 + (np.arange(cols) * resolution)[:, None] + offsets[None, :]
    ys = y0 + (np.arange(rows) * resolution)[:, None] + offsets[None, :]
    gx, gy = np.meshgrid(xs.ravel(), ys.ravel())
    samples = world.is_solid(gx, gy).reshape(rows, supersample, cols, supersample)
    solid = samples.any(axis=(1, 3)) if min_solid is None else samples.mean(axis=(1, 3)) >= min_solid
    data = np.where(solid, OCCUPIED, FREE).astype(np.int8)
    return OccupancyMap(data, resolution, compose(inverse(tuple(frame)), (x0, y0, 0.0)))


def world_free_space(world, radius, resolution):
    """(free grid, origin) of the points at least radius from the world's walls."""
    x_min, y_min, x_max, y_max = world.bounds
    cols = int(math.ceil((x_max - x_min) / resolution))
    rows = int(math.ceil((y_max - y_min) / resolution))
    gx, gy = np.meshgrid(x_min + (np.arange(cols) + 0.5) * resolution,
                         y_min + (np.arange(rows) + 0.5) * resolution)
    open_space = ~world.is_solid(gx, gy)
    clearance = ndimage.distance_transform_edt(open_space) * resolution
    return clearance >= radius, (x_min, y_min)
