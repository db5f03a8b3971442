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

Something the map lacks (a moved wall, a person's feet, another robot) cuts
beams short: they end in the open, with no wall of the map on their way. A
wrong estimate's misses mostly cross the map's walls instead. The unblocked
share leaves the beams cut short out. Measured with token_mission's
bench_scan_agreement.py on the 7token_round lab map (150 noisy simulated
scans each, medians): at the truth, both shares 0.98 and 1.00 without a box,
and with a 15 x 5 cm box the map lacks 0.94-0.95 (p5 0.86-0.88) and still
1.00; the unblocked share 30 cm off 0.42-0.45, at a kidnapped estimate
0.29-0.36 (p95 0.61-0.74), 15 cm off 0.85-0.90, but with the yaw 0.15 rad
off 0.93-0.94: it tells a kidnap or a look-alike, not a small error amcl
corrects by itself.
"""

import numpy as np

from grid_navigation.costmap import bounding_box
from grid_navigation.likelihood_field import LikelihoodField, occupied_cells, usable_beams
from map_files.map_io import UNKNOWN, corner_of_centred_origin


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
        self.tolerance = float(tolerance)
        # The last entries score points off the map: never on a wall, nor a wall to cross.
        self.on_wall = np.append(self.field.distance.ravel() <= tolerance, False)
        self.occupied = np.append(np.asarray(occupied, dtype=bool).ravel(), False)

    @classmethod
    def from_map(cls, grid, tolerance=0.05):
        """From a map_io.OccupancyMap (of a map message: current_pos.conversions), read as
        amcl reads it: the scan is scored where amcl's estimate puts it.

        Only the known part's bounding box (and a margin) is kept: the rest scores as off the
        map, as unknown cells do. A gmapping map is mostly unknown: the lab world's full 992 x 992
        cells took 0.12 s to prepare here, their known part's 415 x 329 0.012 s."""
        data = np.asarray(grid.data)
        corner = corner_of_centred_origin(grid.origin, grid.resolution)
        # The margin keeps the cells within the field's reach of a wall at the box's edge.
        box = bounding_box(data != UNKNOWN, grid.resolution, corner, 2.0 * tolerance + grid.resolution)
        if box is not None:
            rows, cols, corner = box
            data = data[rows, cols]
        return cls(occupied_cells(data), grid.resolution, corner, tolerance)

    def fraction(self, sensor_pose, ranges, angles, range_min, range_max):
        """Share (0..1) of the beams with a return that end on a wall; None if none returned.

        sensor_pose: (x, y, yaw) of the sensor in the map's frame; angles in
        the sensor's frame. Readings outside [range_min, range_max), NaN and
        inf carry no wall and are left out.
        """
        on_wall, _ = self._beams(sensor_pose, ranges, angles, range_min, range_max, crossings=False)
        return float(np.mean(on_wall)) if len(on_wall) else None

    def unblocked_fraction(self, sensor_pose, ranges, angles, range_min, range_max):
        """fraction over the beams not cut short: a beam that misses the walls counts only when it
        crosses a wall of the map on its way. None if no beam is left."""
        on_wall, crossed = self._beams(sensor_pose, ranges, angles, range_min, range_max, crossings=True)
        counted = on_wall | crossed
        return float(np.sum(on_wall)) / np.sum(counted) if counted.any() else None

    def _beams(self, sensor_pose, ranges, angles, range_min, range_max, crossings):
        """Per usable beam: does it end on a wall; does it cross an occupied cell before its last
        ``tolerance`` (None unless crossings)."""
        ranges, angles = usable_beams(ranges, angles, range_min, range_max, max_beams=0)
        x, y, yaw = sensor_pose
        cos, sin = np.cos(yaw + angles), np.sin(yaw + angles)
        on_wall = self.on_wall[self.field.cell_indices(x + ranges * cos, y + ranges * sin)]
        if not crossings or len(ranges) == 0:
            return on_wall, None
        steps = np.arange(0.0, float(np.max(ranges)), 0.5 * self.field.resolution)
        along = steps[None, :] < (ranges - self.tolerance)[:, None]
        cells = self.field.cell_indices(x + steps[None, :] * cos[:, None], y + steps[None, :] * sin[:, None])
        return on_wall, np.any(self.occupied[cells] & along, axis=1)
