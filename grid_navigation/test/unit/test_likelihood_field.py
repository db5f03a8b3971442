"""Likelihood field: distances, scores and the beams it accepts."""
import math

import numpy as np

from grid_navigation.likelihood_field import LikelihoodField, usable_beams


def wall_field(**options):
    """A 2 x 2 m map at 5 cm with one wall column at x in [1.0, 1.05)."""
    occupied = np.zeros((40, 40), dtype=bool)
    occupied[:, 20] = True
    return LikelihoodField(occupied, 0.05, (0.0, 0.0, 0.0), **options)


def test_distance_is_measured_from_the_wall_face():
    field = wall_field()
    row = 10
    assert field.distance[row, 20] == 0.0
    # The centre of the cell just left of the wall is half a cell from its face.
    assert math.isclose(field.distance[row, 19], 0.025)
    # Three cells further left: 3 cell widths from centre to centre, minus half a cell.
    assert math.isclose(field.distance[row, 16], 0.175)


def test_distance_is_capped_at_max_dist():
    field = wall_field(max_dist=0.3)
    assert field.distance.max() == 0.3


def test_beam_ending_on_the_wall_scores_higher_than_one_in_the_open():
    field = wall_field(sigma_hit=0.1)
    pose = np.array([[0.5, 1.0, 0.0]])
    hit, short = field.log_likelihoods(pose, np.array([0.5, 0.2]), np.zeros(2))[0]
    assert hit > short
    assert math.isclose(hit, math.log(0.95 + 0.05 / 3.5), rel_tol=1e-9)


def test_end_points_off_the_map_score_only_the_random_part():
    field = wall_field()
    pose = np.array([[0.5, 1.0, math.pi]])
    score = field.log_likelihoods(pose, np.array([3.0]), np.zeros(1))[0, 0]
    assert score == field.log_random == math.log(0.05 / 3.5)


def test_beam_angle_adds_to_the_pose_yaw():
    field = wall_field()
    ahead = field.log_likelihoods(np.array([[0.5, 1.0, 0.0]]), np.array([0.5]), np.zeros(1))
    turned = field.log_likelihoods(np.array([[0.5, 1.0, -math.pi / 2]]), np.array([0.5]),
                                   np.array([math.pi / 2]))
    assert ahead[0, 0] == turned[0, 0]


def test_usable_beams_skip_zero_nan_inf_and_out_of_range_readings():
    ranges = np.array([0.0, np.nan, np.inf, -np.inf, 0.05, 3.5, 1.0, 2.0], dtype=np.float32)
    angles = np.arange(8) * 0.1
    kept_ranges, kept_angles = usable_beams(ranges, angles, 0.12, 3.5, 60)
    assert kept_ranges.tolist() == [1.0, 2.0]
    assert np.allclose(kept_angles, [0.6, 0.7])


def test_usable_beams_spread_max_beams_over_the_valid_ones():
    ranges = np.where(np.arange(360) % 2 == 0, 1.0, 0.0)
    angles = np.radians(np.arange(360.0))
    kept_ranges, kept_angles = usable_beams(ranges, angles, 0.12, 3.5, 30)
    assert len(kept_ranges) == 30
    assert kept_angles[0] == 0.0 and math.isclose(kept_angles[-1], math.radians(358))
    assert np.all(kept_ranges == 1.0)


def test_a_scan_without_valid_beams_gives_no_beams():
    kept_ranges, _ = usable_beams(np.zeros(360), np.zeros(360), 0.12, 3.5, 60)
    assert len(kept_ranges) == 0
