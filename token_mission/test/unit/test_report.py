import json
import math
import os

import cv2
import numpy as np
import pytest

from map_files.map_io import OCCUPIED, UNKNOWN, OccupancyMap, save_map
from map_files.token_file import Token, write_tokens
from token_mission.recording import Run, read_recording, write_recording
from token_mission.report import ReportError, make_report
from token_mission.report_drawing import (FOUND_COLOUR, PATH_COLOURS, TRUE_COLOUR, WALL_GREY, Layers, MapView,
                                          draw_report, tour_colour)

RESOLUTION = 0.05
# The robot starts at (0.5, 0.5) of the world facing +y, so the map frame is that pose.
START = (0.5, 0.5, math.pi / 2)
WORLDS_DIR = os.path.join(os.path.dirname(__file__), "no_worlds_here")


def room_map():
    """A 2 x 2 m room in the map frame (x forward from the start, y to its left), unknown outside."""
    data = np.full((60, 60), UNKNOWN, dtype=np.int8)  # 3 x 3 m, origin (-1, -1.5)
    data[10:50, 10:50] = 0
    data[10:50, 10] = data[10:50, 49] = data[10, 10:50] = data[49, 10:50] = OCCUPIED
    return OccupancyMap(data, RESOLUTION, (-1.0, -1.5, 0.0))


def phase1_run():
    # START faces world +y: world (0.5, 0.5 + d) is map (d, 0), world (0.5 - d, 0.5) map (0, d).
    # Drives 1 m along world +y (map +x), then 0.5 m along world -x (map +y).
    trajectory = [[0.2 * i, 0.5, 0.5 + 0.04 * i, math.pi / 2] for i in range(26)]
    trajectory += [[5.2 + 0.2 * i, 0.5 - 0.04 * i, 1.5, math.pi] for i in range(1, 13)]
    return Run(start=START, end_time=90.0, trajectory=trajectory,
               true_tokens=[{"name": 0, "x": 0.5, "y": 1.3}, {"name": 1, "x": 0.1, "y": 1.5}],
               bumps=[[6.0, 0.3, 1.5]],
               phases={"/token_detector/phase": [[0.0, "mapping"], [30.0, "searching"], [80.0, "done"]]})


def write_inputs(folder, runs):
    save_map(os.path.join(str(folder), "saved-map"), room_map())
    # True token 0 is at map (0.8, 0.0): found 2 cm off; token 1 (1.0, 0.4) found 4 cm off.
    write_tokens(os.path.join(str(folder), "token_positions.json"),
                 [Token(0, 0.82, 0.0, 0.0, False), Token(1, 1.0, 0.44, 1.5, False)])
    write_recording(os.path.join(str(folder), "recording.json"), runs)


def test_report_scores_phase_1_and_writes_every_file(tmp_path):
    write_inputs(tmp_path, {"phase1": phase1_run()})
    report = make_report(str(tmp_path), WORLDS_DIR)
    stored = json.loads((tmp_path / "report.json").read_text())
    assert stored == json.loads(json.dumps(report))
    phase1 = stored["phase1"]
    assert phase1["tokens_found"] == 2 and phase1["tokens_true"] == 2
    assert phase1["duplicates"] == 0 and phase1["false_tokens"] == 0
    assert phase1["error_median"] == pytest.approx(0.03)
    assert phase1["error_max"] == pytest.approx(0.04)
    assert phase1["distance"] == pytest.approx(1.48)
    assert phase1["bumps"] == 1
    assert phase1["sim_time"] == 80.0 and phase1["stopped_by_itself"]
    assert phase1["phase_times"] == {"mapping": 30.0, "searching": 50.0}
    assert stored["start_source"] == "first recorded true pose"
    assert "phase2" not in stored
    summary = (tmp_path / "summary.txt").read_text()
    assert "tokens 2/2 found" in summary and "error median 3.0 cm, max 4.0 cm" in summary


def colour_near(image, pixel, colour, radius=3):
    u, v = pixel
    patch = image[v - radius:v + radius + 1, u - radius:u + radius + 1].reshape(-1, 3)
    return bool(np.any(np.all(patch == colour, axis=1)))


def test_report_picture_shows_map_tokens_and_paths_where_they_are(tmp_path):
    write_inputs(tmp_path, {"phase1": phase1_run()})
    make_report(str(tmp_path), WORLDS_DIR)
    image = cv2.imread(str(tmp_path / "report.png"))
    # Everything drawn lies in the known room, so the picture is cropped to the room.
    view = MapView(room_map(), [])
    assert image.shape[1] > view.cols * view.scale  # map area plus the side panel
    assert colour_near(image, view.pixel(0.82, 0.0), FOUND_COLOUR)
    assert colour_near(image, view.pixel(0.4, 0.0), PATH_COLOURS[0])       # on the way out
    assert colour_near(image, view.pixel(1.0, 0.3), PATH_COLOURS[0])       # after the turn
    assert colour_near(image, view.pixel(-0.475, 0.0), WALL_GREY)           # the room's back wall
    # The true token's square outline runs half a token side around its centre.
    u, v = view.pixel(1.0, 0.4)
    half = int(round(view.metres(0.05)))
    assert colour_near(image, (u - half, v), TRUE_COLOUR, radius=1)


def test_phase_2_adds_its_path_and_tour(tmp_path):
    # Phase 2 in the saved map itself: teleported from its first pose to map (0.5, 0.6), then two visits.
    phase2 = Run(world_is_map=True, end_time=60.0,
                 trajectory=[[0.0, 0.0, 0.0, 0.0]] + [[1.0 + 2.0 * i, 0.5 + 0.02 * i, 0.6, 0.0] for i in range(20)],
                 phases={"/inspector/phase": [[0.0, "localizing"], [20.0, "touring"], [55.0, "finished"]]},
                 tour=[{"name": 1, "x": 1.0, "y": 0.44, "t": 30.0}, {"name": 0, "x": 0.82, "y": 0.0, "t": 50.0}])
    write_inputs(tmp_path, {"phase1": phase1_run(), "phase2": phase2})
    report = make_report(str(tmp_path), WORLDS_DIR)
    assert report["phase2"]["tour"] == [1, 0]
    assert report["phase2"]["distance"] == pytest.approx(0.38)  # the teleport does not count
    assert report["phase2"]["stopped_by_itself"]
    assert report["phase2"]["phase_times"] == {"localizing": 20.0, "touring": 35.0}
    # Touring from t = 20 s at map (0.7, 0.6) to the end at (0.88, 0.6): 0.18 m driven. The best
    # tour from (0.7, 0.6) goes to token 1 (1.0, 0.44), then token 0 (0.82, 0.0), in the open room.
    best = math.hypot(0.3, 0.16) + math.hypot(0.18, 0.44)
    assert report["phase2"]["tour_driven"] == pytest.approx(0.18)
    assert report["phase2"]["tour_optimum"] == pytest.approx(best, rel=0.05)
    assert report["phase2"]["tour_ratio"] == pytest.approx(0.18 / best, rel=0.05)
    image = cv2.imread(str(tmp_path / "report.png"))
    view = MapView(room_map(), [])
    assert colour_near(image, view.pixel(0.7, 0.6), PATH_COLOURS[1])
    # The tour starts where the robot was kidnapped to, not at its first recorded pose.
    assert colour_near(image, view.pixel(0.5, 0.6), tour_colour(1), radius=2)
    assert not colour_near(image, view.pixel(0.0, 0.0), PATH_COLOURS[1])
    assert "tour 1 0" in (tmp_path / "summary.txt").read_text()


def test_a_teams_phase_2_has_each_robots_path_and_tour_and_the_team_figures(tmp_path):
    # tb3_0 drives along y = 0.6 and visits token 1 at 35 s, tb3_1 along y = -0.2 and visits token 0 at 30 s.
    def part(y, token, done):
        return Run(world_is_map=True, end_time=done, trajectory=[[2.0 * i, 0.3 + 0.03 * i, y, 0.0] for i in range(20)],
                   phases={"/inspector/phase": [[0.0, "localizing"], [10.0, "touring"], [done, "done"]]},
                   tour=[token])
    write_inputs(tmp_path, {"phase1": phase1_run(),
                            "phase2/tb3_0": part(0.6, {"name": 1, "x": 1.0, "y": 0.44, "t": 35.0}, 40.0),
                            "phase2/tb3_1": part(-0.2, {"name": 0, "x": 0.82, "y": 0.0, "t": 30.0}, 38.0)})
    report = make_report(str(tmp_path), WORLDS_DIR)
    assert report["runs"] == ["phase1", "phase2/tb3_0", "phase2/tb3_1"]
    assert report["phase2/tb3_0"]["tour"] == [1] and report["phase2/tb3_1"]["tour"] == [0]
    assert report["team"]["tokens_visited"] == 2 and report["team"]["visited_twice"] == 0
    assert report["team"]["makespan"] == 35.0 and report["team"]["done"] == 40.0
    assert report["team"]["distance"] == pytest.approx(2 * 0.57)
    image = cv2.imread(str(tmp_path / "report.png"))
    view = MapView(room_map(), [])
    assert colour_near(image, view.pixel(0.45, 0.6), PATH_COLOURS[1])
    assert colour_near(image, view.pixel(0.45, -0.2), PATH_COLOURS[2])
    assert not colour_near(image, view.pixel(0.45, -0.2), PATH_COLOURS[1])
    summary = (tmp_path / "summary.txt").read_text()
    assert "Phase 2, tb3_1" in summary and "Team of 2" in summary and "makespan 35 s (every robot done 40 s)" in summary


def test_a_phase_2_that_did_not_finish_has_no_tour_figures(tmp_path):
    phase2 = Run(world_is_map=True, end_time=60.0, trajectory=[[1.0 + 0.2 * i, 0.5, 0.6, 0.0] for i in range(20)],
                 phases={"/inspector/phase": [[0.0, "localizing"], [20.0, "touring"]]})
    write_inputs(tmp_path, {"phase1": phase1_run(), "phase2": phase2})
    assert "tour_ratio" not in make_report(str(tmp_path), WORLDS_DIR)["phase2"]


def test_drawing_with_nothing_but_a_map_still_has_a_legend():
    grid = OccupancyMap(np.zeros((4, 4), dtype=np.int8), RESOLUTION)
    image = draw_report(grid, Layers(), "empty", ["line %d" % i for i in range(12)])
    assert image.shape[0] >= 80 + 21 * 12
    assert np.any(np.all(image == TRUE_COLOUR, axis=2))  # the legend's square


@pytest.mark.parametrize("broken, expected", [
    ("recording.json", "recording.json: cannot read"),
    ("token_positions.json", "token_positions.json: cannot read"),
    ("saved-map.yaml", "saved-map.yaml: cannot read"),
])
def test_missing_inputs_are_named(tmp_path, broken, expected):
    write_inputs(tmp_path, {"phase1": phase1_run()})
    os.remove(str(tmp_path / broken))
    with pytest.raises(ReportError, match=expected):
        make_report(str(tmp_path), WORLDS_DIR)


def test_malformed_recordings_are_named(tmp_path):
    write_inputs(tmp_path, {"phase1": phase1_run()})
    (tmp_path / "recording.json").write_text('{"format": 1, "runs": {"phase1": {"trajectory": [[0, 1]]}}}')
    with pytest.raises(ReportError, match=r"recording.json: runs.phase1.trajectory\[0\] must be a list of 4"):
        make_report(str(tmp_path), WORLDS_DIR)
    (tmp_path / "recording.json").write_text('{"format": 1, "runs": {}}')
    with pytest.raises(ReportError, match="no phase1 run"):
        make_report(str(tmp_path), WORLDS_DIR)
    (tmp_path / "recording.json").write_text('[1, 2')
    with pytest.raises(ReportError, match="not valid JSON"):
        make_report(str(tmp_path), WORLDS_DIR)


def test_an_unknown_world_is_named(tmp_path):
    write_inputs(tmp_path, {"phase1": phase1_run()})
    with pytest.raises(ReportError, match="world nowhere"):
        make_report(str(tmp_path), WORLDS_DIR, "nowhere")


def test_recording_round_trip(tmp_path):
    path = str(tmp_path / "recording.json")
    write_recording(path, {"phase1": phase1_run()})
    run = read_recording(path)["phase1"]
    assert run.start == pytest.approx(START)
    assert run.to_json() == json.loads(json.dumps(phase1_run().to_json()))
