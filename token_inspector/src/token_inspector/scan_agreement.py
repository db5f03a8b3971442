"""Does the scan fit the map where amcl puts the robot?

amcl's covariance says how tightly its particles cluster, not whether the
cluster is in the right place. In a labyrinth of similar corridors the
cloud can collapse onto a look-alike place (phase 1's lab map, start
(4.57, 6.87, -2.50): 1.1 m off, variances 0.002, 0.001, 0.004). There the
first scans fit about as well as at the true place, but a few metres on the
two places differ: measured on that run, the share of beams ending on a wall
of the map fell from 0.97 to 0.72 at the wrong estimate, while at the truth
it stayed above 0.8.

The agreement is that share: the fraction of a scan's beams with a real
return whose end point, seen from the sensor pose, lies within
``tolerance`` of an occupied cell's face. It uses the whole scan, not amcl's
few beams, and a hard tolerance, not amcl's wide Gaussian (sigma_hit 0.2 m),
so that a wall 30 cm off counts as a miss.
"""

import numpy as np

from grid_navigation.likelihood_field import LikelihoodField, occupied_cells, usable_beams
from map_files.map_io import corner_of_centred_origin


class ScanAgreement(object):
    """Share of beams ending on a wall, over one occupancy grid.

    occupied: bool grid (rows, cols), row 0 at the bottom; resolution (m per
    cell) and origin (x, y, yaw of cell (0, 0)'s corner) as in a map_server
    map. tolerance: m between a beam's end point and the nearest wall face.
    """

    def __init__(self, occupied, resolution, origin=(0.0, 0.0, 0.0), tolerance=0.05):
        if tolerance <= 0.0:
            raise ValueError("the agreement tolerance must be positive, got %r" % tolerance)
        self.field = LikelihoodField(occupied, resolution, origin, max_dist=2.0 * tolerance)
        # The last entry scores end points off the map: never on a wall.
        self.on_wall = np.append(self.field.distance.ravel() <= tolerance, False)

    @classmethod
    def from_map(cls, grid, tolerance=0.05):
        """From a map_io.OccupancyMap (of a map message: current_pos.conversions), read as
        amcl reads it: the scan is scored where amcl's estimate puts it."""
        return cls(occupied_cells(grid.data), grid.resolution, corner_of_centred_origin(grid.origin, grid.resolution),
                   tolerance)

    def fraction(self, sensor_pose, ranges, angles, range_min, range_max):
        """Share (0..1) of the beams with a return that end on a wall; None if none returned.

        sensor_pose: (x, y, yaw) of the sensor in the map's frame; angles in
        the sensor's frame. Readings outside [range_min, range_max), NaN and
        inf carry no wall and are left out.
        """
        ranges, angles = usable_beams(ranges, angles, range_min, range_max, max_beams=0)
        if len(ranges) == 0:
            return None
        x, y, yaw = sensor_pose
        theta = yaw + angles
        xs = x + ranges * np.cos(theta)
        ys = y + ranges * np.sin(theta)
        return float(np.mean(self.on_wall[self.field.cell_indices(xs, ys)]))
