"""ScanAgreement on a hand-made corridor: beams ending on its walls, or beside them."""
import math

import numpy as np
import pytest

from grid_navigation.scan_agreement import ScanAgreement
from map_files.map_io import OccupancyMap

RESOLUTION = 0.05


def corridor():
    """Occupancy values of a 3 m x 1 m box (walls one cell thick), origin (-1, -0.5)."""
    data = np.zeros((20, 60), dtype=np.int8)
    data[0, :] = data[-1, :] = data[:, 0] = data[:, -1] = 100
    return data


def scan_from(x, y, walls=(-0.45, 0.45, -0.95, 1.95), count=72):
    """Exact ranges from (x, y), heading 0, to the faces of the box's walls."""
    angles = np.linspace(-math.pi, math.pi, count, endpoint=False)
    bottom, top, left, right = walls
    ranges = []
    for a in angles:
        c, s = math.cos(a), math.sin(a)
        hits = [(w - y) / s for w in (bottom, top) if abs(s) > 1e-9 and (w - y) / s > 0]
        hits += [(w - x) / c for w in (left, right) if abs(c) > 1e-9 and (w - x) / c > 0]
        ranges.append(min(hits))
    return np.array(ranges), angles


def agreement():
    return ScanAgreement(corridor() >= 65, RESOLUTION, (-1.0, -0.5, 0.0), tolerance=0.05)


def test_every_beam_ends_on_a_wall_from_the_true_pose():
    ranges, angles = scan_from(0.3, 0.1)
    assert agreement().fraction((0.3, 0.1, 0.0), ranges, angles, 0.12, 3.5) == 1.0


def test_a_pose_across_the_corridor_leaves_the_side_walls_missed():
    ranges, angles = scan_from(0.3, 0.1)
    share = agreement().fraction((0.3, -0.15, 0.0), ranges, angles, 0.12, 3.5)
    assert share < 0.5


def test_a_turned_pose_misses_most_beams():
    ranges, angles = scan_from(0.3, 0.1)
    assert agreement().fraction((0.3, 0.1, 0.3), ranges, angles, 0.12, 3.5) < 0.5


def test_readings_without_a_return_are_left_out():
    ranges, angles = scan_from(0.3, 0.1)
    ranges[::2] = [0.0, np.inf, np.nan, 3.5] * (len(ranges) // 8)
    assert agreement().fraction((0.3, 0.1, 0.0), ranges, angles, 0.12, 3.5) == 1.0
    assert agreement().fraction((0.3, 0.1, 0.0), np.zeros(4), np.zeros(4), 0.12, 3.5) is None


def test_beams_cut_short_by_what_the_map_lacks_are_left_out_of_the_unblocked_share():
    # Beams in front of the robot end 0.3 m ahead, on a box the map does not have.
    ranges, angles = scan_from(0.3, 0.1)
    ahead = np.abs(angles) < 0.5
    ranges[ahead] = 0.3 / np.cos(angles[ahead])
    share = agreement().fraction((0.3, 0.1, 0.0), ranges, angles, 0.12, 3.5)
    unblocked = agreement().unblocked_fraction((0.3, 0.1, 0.0), ranges, angles, 0.12, 3.5)
    assert share < 0.9 and unblocked == 1.0
    # From a pose across the corridor the misses cross its walls.
    ranges, angles = scan_from(0.3, 0.1)
    assert agreement().unblocked_fraction((0.3, -0.15, 0.0), ranges, angles, 0.12, 3.5) < 0.6
    assert agreement().unblocked_fraction((0.3, 0.1, 0.0), np.zeros(4), np.zeros(4), 0.12, 3.5) is None


def test_end_points_off_the_map_do_not_fit():
    ranges, angles = scan_from(0.3, 0.1, walls=(-0.45, 0.45, -0.95, 2.5))
    share = agreement().fraction((0.3, 0.1, 0.0), ranges, angles, 0.12, 3.5)
    assert 0.0 < share < 1.0


def test_from_map_reads_the_map_as_amcl_does_its_origin_the_centre_of_cell_0():
    # The corridor's cell (0, 0) has its corner at (-1, -0.5), so gmapping writes its centre.
    grid = OccupancyMap(corridor(), RESOLUTION, (-0.975, -0.475, 0.0))
    # Beams ending 1 cm into the walls, judged with a 1 cm tolerance: a half-cell shift shows.
    ranges, angles = scan_from(0.3, 0.1, walls=(-0.46, 0.46, -0.96, 1.96))
    as_amcl = ScanAgreement.from_map(grid, tolerance=0.01)
    as_corner = ScanAgreement(corridor() >= 65, RESOLUTION, (-0.975, -0.475, 0.0), tolerance=0.01)
    assert as_amcl.fraction((0.3, 0.1, 0.0), ranges, angles, 0.12, 3.5) == 1.0
    assert as_corner.fraction((0.3, 0.1, 0.0), ranges, angles, 0.12, 3.5) < 0.8


def test_tolerance_must_be_positive():
    with pytest.raises(ValueError):
        ScanAgreement(corridor() >= 65, RESOLUTION, tolerance=0.0)


def test_from_map_keeps_the_known_part_and_scores_as_the_whole_grid():
    ranges, angles = scan_from(0.3, 0.1, walls=(-0.46, 0.46, -0.96, 1.96))
    far, _ = scan_from(0.3, 0.1, walls=(-1.5, 1.5, -3.0, 3.0))
    padded = np.full((60, 100), -1, dtype=np.int8)
    padded[20:40, 30:90] = corridor()
    # Cell (20, 30) of the padded grid is the corridor's cell (0, 0): corner (-1, -0.5).
    cropped = ScanAgreement.from_map(OccupancyMap(padded, RESOLUTION, (-2.475, -1.475, 0.0)))
    whole = ScanAgreement(padded >= 65, RESOLUTION, (-2.5, -1.5, 0.0))
    for scan in (ranges, far):
        for pose in ((0.3, 0.1, 0.0), (0.5, -0.2, 0.7)):
            assert (cropped.unblocked_fraction(pose, scan, angles, 0.12, 3.5)
                    == whole.unblocked_fraction(pose, scan, angles, 0.12, 3.5))
    assert cropped.field.shape[0] < padded.shape[0] and cropped.field.shape[1] < padded.shape[1]
