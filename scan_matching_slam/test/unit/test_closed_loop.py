"""Closed loop: a drifting Burger tours small.yaml while the SLAM maps it.

Acceptance (issue 4): corrected pose within 5 cm of the truth, and >= 95 %
of wall cells within 5 cm of a true wall, here on a dense 0.3 m tour that
sees every wall many times from afar.
"""
import os

import numpy as np
import pytest

from labyrinth_sim.robot import OdometryDrift
from labyrinth_sim.world_loaders import load_world
from scan_matching_slam.evaluation import lattice_tour, lidar_offset, lost_walls, run_closed_loop, wall_accuracy
from scan_matching_slam.slam import ScanMatchingSlam

SMALL = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..',
                     'labyrinth_sim', 'worlds', 'small.yaml')


@pytest.fixture(scope='module')
def world():
    return load_world(SMALL)


@pytest.fixture(scope='module')
def run(world):
    slam = ScanMatchingSlam(sensor_offset=lidar_offset())
    return run_closed_loop(world, lattice_tour(world, 0.3), slam, drift=OdometryDrift(seed=0))


def test_tour_covers_the_u_corridor_and_returns(world, run):
    route = lattice_tour(world, 0.3)
    xs = [x for x, _ in route]
    assert min(xs) < 0.5 and max(xs) > 1.5
    assert route[-1] == pytest.approx(world.start[:2])
    assert run.bumps == 0 and run.slam.processed_scans > 200


def test_map_walls_lie_on_true_walls(world, run):
    share, cells = wall_accuracy(world, run.slam.grid.occupancy(), run.slam.grid.origin,
                                 run.slam.grid.resolution)
    assert cells > 300
    assert share >= 0.95


def test_the_map_loses_no_wall_and_a_cut_one_is_found(world, run):
    grid = run.slam.grid
    assert lost_walls(world, grid.occupancy(), grid.origin, grid.resolution) == []
    # A 40 cm band of the map made free: every wall across it is lost there, but for the
    # cell at each side that still has a wall cell beside it.
    cut = grid.occupancy()
    left = int((0.5 - grid.origin[0]) / grid.resolution)
    cut[:, left:left + 8] = 0
    lost = lost_walls(world, cut, grid.origin, grid.resolution)
    assert lost
    for length, (x, _) in lost:
        assert 0.25 <= length <= 0.35 and 0.5 <= x <= 0.9


def test_corrected_pose_stays_within_5_cm(run):
    assert run.errors.max() < 0.05
