"""Log-odds grid: ray cells, per-scan majority updates, growth, published values."""
import numpy as np

from scan_matching_slam.occupancy_grid import FREE, OCCUPIED, UNKNOWN, LogOddsGrid, ray_cells


def test_ray_cells_visit_one_cell_per_step_and_leave_out_the_end():
    rows, cols, rays = ray_cells((0, 0), np.array([[0, 4], [3, 3], [-2, 0]]))
    cells = list(zip(rows.tolist(), cols.tolist()))
    assert cells == [(0, 0), (0, 1), (0, 2), (0, 3),
                     (0, 0), (1, 1), (2, 2),
                     (0, 0), (-1, 0)]
    assert rays.tolist() == [0, 0, 0, 0, 1, 1, 1, 2, 2]


def test_a_wall_seen_twice_is_occupied_and_the_way_to_it_free():
    grid = LogOddsGrid(0.1, (0.0, 0.0, 2.0, 1.0))
    hits = np.array([[1.55, 0.55], [1.55, 0.45]])
    for _ in range(4):
        grid.integrate((0.05, 0.55), hits)
    data = grid.occupancy()
    rows, cols = grid.cells(hits[:, 0], hits[:, 1])
    assert (data[rows, cols] == OCCUPIED).all()
    assert (data[5, 0:15] == FREE).all()
    assert data[9, 19] == UNKNOWN
    assert grid.log_odds.max() <= grid.clamp[1]


def test_a_free_end_marks_free_space_but_no_obstacle():
    grid = LogOddsGrid(0.1, (0.0, 0.0, 2.0, 1.0))
    for _ in range(4):
        grid.integrate((0.05, 0.55), np.zeros((0, 2)), free_ends=np.array([[1.55, 0.55]]))
    assert (grid.occupancy()[5, 0:16] == FREE).all()


def test_one_short_return_among_passing_beams_does_not_mark_a_cell():
    grid = LogOddsGrid(0.1, (0.0, 0.0, 2.0, 1.0))
    # Three beams pass cell (5, 10) on their way to the wall, one ends in it.
    hits = np.array([[1.55, 0.55], [1.55, 0.55], [1.55, 0.55], [1.05, 0.55]])
    grid.integrate((0.05, 0.55), hits)
    assert grid.log_odds[5, 10] < 0.0 and grid.log_odds[5, 15] > 0.0


def test_grid_grows_in_whole_steps_and_keeps_its_cells():
    grid = LogOddsGrid(0.05, (0.0, 0.0, 1.0, 1.0))
    grid.integrate((0.5, 0.5), np.array([[0.52, 0.52]]))
    before = grid.log_odds.copy()
    grid.integrate((0.9, 0.9), np.array([[-0.3, 1.7]]))   # a ray clear of cell (10, 10)
    assert grid.origin[0] < -0.3 and grid.origin[1] == 0.0
    assert grid.shape[0] * 0.05 >= 1.7
    shift = int(round(-grid.origin[0] / 0.05))
    assert grid.log_odds[10, 10 + shift] == before[10, 10]


def test_stray_far_hits_in_front_of_a_wall_do_not_thicken_it():
    # Seen from 1.5 m away (sigma 5 cm, 5 cm cells), every other scan a
    # short return ends one cell in front of the wall while a beam crosses
    # that cell: at full weight those scans' hits outvote the others'
    # misses and the cell turns occupied; weighted by the chance that the
    # return lies in its cell, it leans free and the wall stays put.
    sigmas = np.full(2, 0.05)
    for hit_sigmas, occupied_in_front in ((None, True), (sigmas, False)):
        grid = LogOddsGrid(0.05, (0.0, 0.0, 2.0, 1.0))
        for scan in range(8):
            front = [1.475, 0.525] if scan % 2 else [1.525, 0.525]
            grid.integrate((0.025, 0.525), np.array([[1.525, 0.525], front]), hit_sigmas=hit_sigmas)
        assert (grid.log_odds[10, 29] > 0.0) == occupied_in_front
        assert (grid.occupancy()[10, 29] == OCCUPIED) == occupied_in_front
        assert grid.occupancy()[10, 30] == OCCUPIED


def test_beams_grazing_a_wall_or_from_its_back_leave_it_but_those_that_saw_it_clear_it():
    grid = LogOddsGrid(0.1, (0.0, 0.0, 2.0, 1.2))
    wall = np.array([[x, 0.52] for x in np.arange(0.75, 1.3, 0.1)])   # cells (5, 7..12), seen from below
    for _ in range(4):
        grid.integrate((1.0, 0.05), wall)
    assert (grid.occupancy()[5, 7:13] == OCCUPIED).all()
    # A scan a few degrees off, taken along the wall: its beams cross the wall's cells
    # at a glance; and beams from the wall's far side (a pose error across a thin wall).
    glancing = np.array([[1.95, 0.6 + 0.01 * k] for k in range(8)])
    behind = np.array([[x, 0.15] for x in np.arange(0.75, 1.3, 0.1)])
    for _ in range(20):
        grid.integrate((0.05, 0.45), glancing)
        grid.integrate((1.0, 1.15), behind)
    assert (grid.occupancy()[5, 7:13] == OCCUPIED).all()
    # Beams that travel as those that saw the wall, and pass where it was: it is gone.
    beyond = np.array([[x, 1.15] for x in np.arange(0.45, 1.6, 0.05)])
    for _ in range(20):
        grid.integrate((1.0, 0.05), beyond)
    assert (grid.occupancy()[5, 7:13] == FREE).all()
