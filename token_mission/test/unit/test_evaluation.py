import math
import os

import numpy as np
import pytest
import rospkg

from labyrinth_sim.world import World
from labyrinth_sim.world_loaders import load_world
from labyrinth_sim.world_map import world_occupancy_map
from token_mission import sim_runs
from token_mission.evaluation import (Point, closest_to_walls, count_bumps, longest_press, lost_walls, path_length,
                                      phase_durations, run_metrics, score_tokens, split_at_jumps, stopped_by_itself,
                                      team_metrics, to_map_frame)
from token_mission.recording import Run

IDENTITY = (0.0, 0.0, 0.0)
TRUE = [Point(0, 1.0, 0.0), Point(1, 2.0, 0.0), Point(2, 2.0, 1.0)]


def test_world_points_move_into_the_start_pose_frame():
    # Start at (1, 2) facing +y: a point 1 m ahead of the robot is (1, 0) in the map.
    moved = to_map_frame((1.0, 2.0, math.pi / 2), [Point(7, 1.0, 3.0), Point(8, 0.0, 2.0)])
    assert moved[0].name == 7
    assert moved[0].x == pytest.approx(1.0) and moved[0].y == pytest.approx(0.0)
    assert moved[1].x == pytest.approx(0.0) and moved[1].y == pytest.approx(1.0)


def test_perfect_finds_score_every_token_without_error():
    score = score_tokens([Point(5, 2.0, 1.0), Point(6, 1.0, 0.0), Point(7, 2.0, 0.0)], TRUE)
    assert [(m.true_name, m.found_name) for m in score.matches] == [(0, 6), (1, 7), (2, 5)]
    assert score.missed == [] and score.duplicates == [] and score.false == []
    assert score.error_max == pytest.approx(0.0)


def test_errors_are_distances_to_the_matched_true_token():
    score = score_tokens([Point(0, 1.03, 0.04), Point(1, 2.0, 0.01), Point(2, 2.1, 1.0)], TRUE)
    assert score.errors == pytest.approx([0.05, 0.01, 0.1])
    assert score.error_median == pytest.approx(0.05)
    assert score.error_max == pytest.approx(0.1)


def test_two_finds_of_one_token_keep_the_nearer_and_count_a_duplicate():
    # 0.21 m apart (the registry lets them through) but both closest to true token 0.
    score = score_tokens([Point(0, 1.12, 0.0), Point(1, 0.91, 0.0)], TRUE)
    assert [(m.true_name, m.found_name) for m in score.matches] == [(0, 1)]
    assert score.error_max == pytest.approx(0.09)
    assert score.duplicates == [0]
    assert score.missed == [1, 2]


def test_finds_closer_than_the_registry_tolerance_are_duplicates():
    # Each near its own true token yet only 0.18 m from each other.
    true = [Point(0, 0.0, 0.0), Point(1, 0.30, 0.0)]
    score = score_tokens([Point(0, 0.06, 0.0), Point(1, 0.24, 0.0)], true)
    assert len(score.matches) == 2
    assert score.duplicates == [1]


def test_a_find_far_from_every_true_token_is_false():
    score = score_tokens([Point(0, 1.0, 0.0), Point(1, 1.5, 0.5)], TRUE)
    assert score.false == [1]
    assert score.as_dict()["false_tokens"] == 1
    assert score.as_dict()["tokens_found"] == 1


def test_nothing_found_has_no_errors():
    score = score_tokens([], TRUE)
    assert score.missed == [0, 1, 2]
    assert score.error_median is None and score.error_max is None


def test_path_length_skips_teleports():
    path = [(0, 0), (0.1, 0), (0.2, 0), (3.0, 3.0), (3.0, 3.1)]
    assert [len(piece) for piece in split_at_jumps(path)] == [3, 2]
    assert path_length(path) == pytest.approx(0.3)


def test_phase_durations_last_until_the_next_change():
    events = [(1.0, "mapping"), (61.0, "searching"), (100.0, "done")]
    assert phase_durations(events, 100.0) == {"mapping": 60.0, "searching": 39.0, "done": 0.0}
    assert stopped_by_itself(events)
    assert not stopped_by_itself(events[:2])
    assert not stopped_by_itself([])


def test_run_metrics_of_a_recorded_phase_1():
    # Start at (1, 1) facing +x: the true token at (2, 1) is (1, 0) in the map.
    run = Run(start=(1.0, 1.0, 0.0), end_time=130.0,
              trajectory=[[0.0, 1.0, 1.0, 0.0], [1.0, 1.2, 1.0, 0.0], [2.0, 1.2, 1.25, 0.0]],
              true_tokens=[{"name": 0, "x": 2.0, "y": 1.0}], bumps=[[50.0, 1.1, 1.0]],
              phases={"/token_detector/phase": [[0.5, "mapping"], [40.0, "searching"], [120.0, "done"]]})
    metrics = run_metrics(run, (1.0, 1.0, 0.0), [Point(0, 1.02, 0.0)])
    assert metrics["sim_time"] == 120.0
    assert metrics["stopped_by_itself"]
    assert metrics["phase_times"] == {"mapping": 39.5, "searching": 80.0}
    assert metrics["distance"] == pytest.approx(0.45)
    assert metrics["bumps"] == 1
    assert metrics["tokens_found"] == 1 and metrics["tokens_true"] == 1
    assert metrics["error_max"] == pytest.approx(0.02)


def test_the_closest_approach_is_the_footprint_gap_to_the_nearest_wall():
    # A wall face at x = 1.0; the Burger's body ends 3.8 cm ahead of base_footprint, 10.2 cm behind.
    world = World.from_boxes("wall", [(1.05, 0.0, 0.1, 2.0, 0.0)], start=(0.0, 0.0, 0.0))
    facing_it = [[0.0, 0.5, 0.0, 0.0], [1.0, 0.8, 0.0, 0.0]]
    assert closest_to_walls(world, facing_it) == pytest.approx(1.0 - 0.8 - 0.038)
    backing_onto_it = [[0.0, 0.8, 0.0, math.pi]]
    assert closest_to_walls(world, backing_onto_it) == pytest.approx(1.0 - 0.8 - 0.102)
    # Turned 45 degrees, the front of a wheel (3.3 cm ahead, 8.9 cm out) comes closest.
    corner = (0.033 + 0.089) * math.cos(math.pi / 4)
    turned = [[0.0, 0.8, 0.0, math.pi / 4]]
    assert closest_to_walls(world, turned) == pytest.approx(1.0 - 0.8 - corner, abs=1e-3)
    assert closest_to_walls(world, []) is None


def test_a_run_that_did_not_finish_counts_until_its_last_update():
    run = Run(end_time=300.0, phases={"/token_detector/phase": [[0.0, "mapping"], [100.0, "searching"]]})
    metrics = run_metrics(run)
    assert not metrics["stopped_by_itself"]
    assert metrics["last_phase"] == "searching"
    assert metrics["sim_time"] == 300.0
    assert metrics["phase_times"] == {"mapping": 100.0, "searching": 200.0}
    assert "tokens_found" not in metrics


def test_a_long_wall_contact_is_one_bump():
    # Stuck against a wall for 3 s (a contact message every 10 ms step), later touching it once more.
    stamps = [100.0 + 0.01 * i for i in range(300)] + [250.0]
    assert count_bumps(stamps) == 2
    assert count_bumps([]) == 0


def test_the_longest_press_is_the_longest_run_of_contact_ticks():
    stamps = [10.0 + 0.01 * i for i in range(101)] + [20.0, 20.1, 20.2] + [30.0 + 0.01 * i for i in range(301)]
    assert longest_press(stamps) == pytest.approx(3.0)
    assert longest_press(stamps[:101]) == pytest.approx(1.0)
    assert longest_press([5.0]) == 0.0 and longest_press([]) == 0.0


def test_a_teams_bumps_are_told_apart_into_robot_contacts_and_wall_bumps():
    # tb3_0 drives along x into tb3_1, who stands at x = 1.0 until t = 8, then drives off; at t = 9
    # 0.45 m from tb3_0 it bumps a wall.
    still = [[0.2 * i, 1.0 + 0.05 * max(0, i - 40), 0.0, 0.0] for i in range(60)]
    driving = [[0.2 * i, 0.2 + 0.02 * min(i, 30), 0.0, 0.0] for i in range(60)]    # stops at x = 0.8
    phases = {"/inspector/phase": [[0.0, "touring"], [11.0, "done"]]}
    members = {"tb3_0": Run(trajectory=driving, bumps=[[6.0, 0.8, 0.0], [6.01, 0.8, 0.0]], phases=phases,
                            tour=[{"name": 4, "x": 0.0, "y": 0.0, "t": 7.0}]),
               "tb3_1": Run(trajectory=still, bumps=[[9.0, 1.0, 0.0]], phases=phases,
                            tour=[{"name": 4, "x": 0.0, "y": 0.0, "t": 5.0},
                                  {"name": 5, "x": 1.0, "y": 0.0, "t": 10.0}])}
    figures = team_metrics(members, [4, 5])
    assert figures["robot_contacts"] == 1 and figures["wall_bumps"] == 1
    assert figures["tokens_visited"] == 2 and figures["visited_twice"] == 1
    assert figures["visits"] == {"tb3_0": [4], "tb3_1": [4, 5]}
    assert figures["makespan"] == 10.0 and figures["done"] == 11.0
    assert figures["distance"] == pytest.approx(0.6 + 0.95)


def test_the_makespan_ends_with_the_last_tokens_first_visit_and_done_with_the_last_robot():
    done = Run(phases={"/inspector/phase": [[0.0, "touring"], [11.0, "done"]]},
               tour=[{"name": 1, "x": 0.0, "y": 0.0, "t": 4.0}, {"name": 2, "x": 1.0, "y": 0.0, "t": 9.0}])
    localizing = Run(phases={"/inspector/phase": [[0.0, "localizing"]]})
    figures = team_metrics({"tb3_0": done, "tb3_1": localizing}, [1, 2])
    assert figures["makespan"] == 9.0 and figures["done"] is None
    assert team_metrics({"tb3_0": done, "tb3_1": localizing}, [1, 2, 3])["makespan"] is None


def test_a_map_of_the_world_loses_no_wall_and_a_cut_one_is_found():
    world = load_world(os.path.join(rospkg.RosPack().get_path('labyrinth_sim'), 'worlds', 'small.yaml'))
    grid = world_occupancy_map(world, 0.05)     # the world frame is the map frame
    assert lost_walls(world, grid.data, grid.origin, grid.resolution, IDENTITY) == []
    # A 40 cm band of the map made free: every wall across it is lost there, but for the
    # cell at each side that still has a wall cell beside it.
    cut = grid.data.copy()
    left = int((0.5 - grid.origin[0]) / grid.resolution)
    cut[:, left:left + 8] = 0
    lost = lost_walls(world, cut, grid.origin, grid.resolution, IDENTITY)
    assert lost
    for length, (x, _) in lost:
        assert 0.25 <= length <= 0.35 and 0.5 <= x <= 0.9


def test_walls_are_looked_for_where_the_map_put_them():
    world = load_world(os.path.join(rospkg.RosPack().get_path('labyrinth_sim'), 'worlds', 'small.yaml'))
    # The map's walls 6 cm off the world's, as where SLAM drifted: three cells at 2 cm.
    built = (0.06, 0.0, 0.0)
    grid = world_occupancy_map(world, 0.02, built)
    corner = grid.origin
    rigid = lost_walls(world, grid.data, corner[:2], grid.resolution, IDENTITY)
    assert sum(length for length, _ in rigid) > 1.0
    field = sim_runs.DisplacementField(sim_runs.MapDisplacement(world, grid, IDENTITY), world)
    assert field(np.array([1.0]), np.array([1.0]))[0][0] == pytest.approx(-0.06, abs=0.015)
    assert lost_walls(world, grid.data, corner[:2], grid.resolution, IDENTITY, displacement=field) == []
