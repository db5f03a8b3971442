"""sim_runs: a phase 2 run judged from the truth, the inspector's log and the map."""
import math
import os

import numpy as np
import pytest
import yaml

from grid_navigation.planar import compose, inverse
from labyrinth_sim.world import Token
from labyrinth_sim.world_loaders import load_world
from labyrinth_sim.world_map import world_occupancy_map
from map_files.map_io import centred_origin
from token_mission import sim_runs
from token_mission.sim_runs import MapDisplacement, RunRecord, true_tokens_in_map

SMALL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "labyrinth_sim",
                     "worlds", "small.yaml")


def driving_record():
    """A robot driving along x at 0.2 m/s, true poses every 0.1 s for 10 s."""
    record = RunRecord()
    for i in range(101):
        record.add_truth(0.1 * i, (0.02 * i, 0.0, 0.0))
    return record


def test_the_estimate_is_judged_at_its_own_stamp_not_at_the_log_line():
    record = driving_record()
    # Estimated at t = 4 s (true x = 0.8), logged a second later (true x = 1.0).
    record.add_log(5.0, "inspector: localized at (0.810, 0.000, 0.000) at t=4.000 s after 4.0 s "
                        "(variances x 0.0010, y 0.0010, yaw 0.0010)")
    assert record.localized[0] == 4.0
    error, yaw_error = record.localization_error()
    assert error == pytest.approx(0.01)
    assert yaw_error == pytest.approx(0.0)


def test_only_the_first_localization_counts_and_visits_and_finished_are_read():
    record = driving_record()
    record.add_log(2.0, "inspector: localized at (0.400, 0.000, 0.100) at t=2.000 s after 2.0 s")
    record.add_log(3.0, "inspector: localized at (9.000, 9.000, 0.000) at t=3.000 s after 3.0 s")
    record.add_log(6.0, "inspector: on token 4 (base at t=5.950 s)")
    record.add_log(6.1, "inspector: token 4 visited")
    record.add_log(9.0, "Finished")
    assert record.localized == (2.0, (0.4, 0.0, 0.1))
    assert record.localization_error()[1] == pytest.approx(0.1)
    assert record.on_token == [(5.95, 4)] and record.visited == [(6.1, 4)]
    assert record.finished == 9.0
    assert record.driven(2.0, 9.0) == pytest.approx(1.4)


def test_tokens_given_up_and_a_stop_without_them_are_read():
    record = RunRecord()
    record.add_log(70.0, "inspector: token 10 not reached in 60 s; trying the others first")
    record.add_log(200.0, "inspector: token 10 not reached in 60 s; the scheduler gave it up")
    assert record.given_up == [10] and record.stopped is None
    record.add_log(200.1, "inspector: stopped without tokens 10: the robot could not reach them (a wall moved?)")
    assert record.stopped == 200.1 and record.finished is None


def test_found_tokens_are_judged_against_the_nearest_true_token_in_the_map_frame():
    class World(object):
        tokens = [Token(0, 2.0, 1.0), Token(1, 1.0, 3.0, yaw=0.5)]
    # The map frame sits at world (1, 1) facing +y: world (2, 1) is map (0, -1), world (1, 3) map (2, 0).
    tokens = true_tokens_in_map(World(), (1.0, 1.0, math.pi / 2), [(5, 1.97, 0.02), (6, 0.01, -1.03)])
    assert sorted(tokens) == [5, 6]
    assert (tokens[5].x, tokens[5].y) == pytest.approx((2.0, 0.0))
    assert tokens[5].yaw == pytest.approx(0.5 - math.pi / 2)
    assert (tokens[6].x, tokens[6].y) == pytest.approx((0.0, -1.0))


def test_a_sighting_between_two_truth_samples_counts_by_the_sample_after_it():
    # 7token_round run 8 (seed 100): the Pixy saw token 16's edge at 24.84 s; the truth sample
    # at 24.83 s shows the Pixy's view just short of the edge, the one at 24.87 s on it.
    token = Token(16, 0.0, 0.0, 0.10, 0.0)
    record = RunRecord()
    record.add_truth(24.83, (-0.165, 0.0, 0.0))
    record.add_truth(24.87, (-0.155, 0.0, 0.0))
    record.add_log(24.86, "inspector: on token 16 (pixy at t=24.840 s)")
    assert record.unstood_tokens({16: token}) == []
    record.add_log(26.0, "inspector: on token 16 (pixy at t=26.000 s)")   # no truth on it then
    assert record.unstood_tokens({16: token}) == [16]


def test_a_visit_is_judged_at_its_evidence_not_at_its_late_log_line():
    # Turning on the spot at 2 rad/s with the Pixy's view on the token at 10 s, logged 0.75 s
    # later (a busy machine): by then the view had swung off the token.
    token = Token(3, 0.0, 0.0, 0.10, 0.0)
    record = RunRecord()
    for i in range(31):
        record.add_truth(10.0 + i / 30.0, (-0.09, 0.0, 2.0 * i / 30.0))
    assert sim_runs.on_token_by_truth(record.true_pose_at(10.0), token)
    assert not sim_runs.on_token_by_truth(record.true_pose_at(10.75), token)
    record.add_log(10.75, "inspector: on token 3 (pixy at t=10.000 s)")
    assert record.unstood_tokens({3: token}) == []
    # Held through empty messages, the sighting's stamp may trail the last true view by 0.1 s.
    record.add_log(10.85, "inspector: on token 3 (pixy at t=10.100 s)")
    assert record.unstood_tokens({3: token}) == []
    record.add_log(10.9, "inspector: on token 3 (pixy at t=10.750 s)")
    assert record.unstood_tokens({3: token}) == [3]


def test_map_displacement_is_nil_on_a_true_map_and_finds_a_map_built_off_its_frame():
    world = load_world(SMALL)
    frame = world.start    # phase 1's map frame
    truth = compose(inverse(frame), world.start)   # the start pose, in the map frame
    exact = MapDisplacement(world, world_occupancy_map(world, 0.05, frame), frame)
    assert np.hypot(*exact.at(truth)[:2]) < 0.01
    # A map whose walls SLAM put 3 cm off: built in a frame 3 cm from the one it claims.
    built = compose(frame, (0.02, -0.0224, 0.0))
    off = MapDisplacement(world, world_occupancy_map(world, 0.05, built), frame)
    dx, dy, _ = off.at(truth)
    expected = np.subtract(compose(inverse(built), compose(frame, truth))[:2], truth[:2])
    assert np.hypot(dx - expected[0], dy - expected[1]) < 0.01
    assert np.hypot(dx, dy) > 0.02


def test_the_displacement_scores_with_phase_2s_amcl_sensor_model():
    amcl_yaml = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "token_inspector",
                             "param", "amcl.yaml")
    with open(amcl_yaml) as f:
        amcl = yaml.safe_load(f)
    assert (amcl["laser_z_hit"], amcl["laser_z_rand"], amcl["laser_sigma_hit"]) == (
        sim_runs.AMCL_Z_HIT, sim_runs.AMCL_Z_RAND, sim_runs.AMCL_SIGMA_HIT)


def test_a_map_written_as_gmapping_writes_it_is_nil_displaced_only_as_amcl_reads_it():
    world = load_world(SMALL)
    frame = world.start
    truth = compose(inverse(frame), world.start)
    grid = world_occupancy_map(world, 0.05, frame)
    grid.origin = centred_origin(grid.origin, grid.resolution)   # the file gmapping would write
    as_amcl = MapDisplacement(world, sim_runs.map_as_localized(grid), frame)
    assert np.hypot(*as_amcl.at(truth)[:2]) < 0.01
    # Read with the origin at the cell's corner, the walls lie half a cell (3.5 cm) off.
    as_corner = MapDisplacement(world, grid, frame)
    assert np.hypot(*as_corner.at(truth)[:2]) == pytest.approx(0.5 * math.hypot(0.05, 0.05), abs=0.01)


def test_an_estimate_is_judged_against_the_map_when_given_its_displacement():
    class Displacement(object):
        def at(self, pose):
            return (0.03, 0.0, 0.0)
    record = driving_record()
    record.add_log(5.0, "inspector: localized at (0.830, 0.000, 0.000) at t=4.000 s after 4.0 s")
    assert record.localization_error()[0] == pytest.approx(0.03)
    assert record.localization_error(Displacement())[0] == pytest.approx(0.0)


def test_the_record_knows_when_the_scheduler_has_heard_of_the_last_visit():
    record = RunRecord()
    assert not record.heading_for_next()
    record.add_log(1.0, "inspector: next token 4 at (1.00, 2.00)")
    assert record.heading_for_next()
    record.add_log(9.0, "inspector: token 4 visited (1 so far)")
    assert not record.heading_for_next(), "the visit is reported with the next request"
    record.add_log(9.1, "inspector: next token 2 at (0.50, 2.00)")
    assert record.heading_for_next() and record.goals == [(1.0, 4), (9.1, 2)]
