"""detect_from_bag on the drive fixture, run as the command a user runs.

The fixture (test/fixtures/detection_drive.bag, from token_mission's make_detection_bag.py)
drives over token 0 of the small world; its JSON holds the true poses.
"""

import json
import math
import os
import subprocess
import sys

import pytest

try:
    import rosbags.rosbag1  # noqa: F401  (only whether it imports)
except ImportError as error:
    pytest.skip("detect_from_bag needs the rosbags library (pip install rosbags==0.9.23): %s"
                % error, allow_module_level=True)

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE = os.path.join(HERE, "..", "..")
COMMAND = os.path.join(PACKAGE, "scripts", "detect_from_bag")
FIXTURE = os.path.join(PACKAGE, "test", "fixtures", "detection_drive")
CAMERA_TOLERANCE = 0.03   # m
NOT_A_TOKEN = 0.10        # m


def run(*args):
    return subprocess.run([sys.executable, COMMAND] + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True, timeout=120)


@pytest.fixture(scope="module")
def truth():
    with open(FIXTURE + ".json") as stream:
        return json.load(stream)


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("detect") / "result.json")
    done = run(FIXTURE + ".bag", "--out", out)
    assert done.returncode == 0, done.stderr
    with open(out) as stream:
        return json.load(stream), done


def to_world(pose, x, y):
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return pose[0] + c * x - s * y, pose[1] + s * x + c * y


def test_camera_detections_lie_on_the_true_tokens(result, truth):
    data, done = result
    frames = dict((round(f["stamp"], 3), f) for f in truth["camera"])
    found = {}
    for detection in data["camera"]:
        frame = frames[round(detection["stamp"], 3)]
        point = to_world(frame["pose"], detection["x"], detection["y"])
        errors = [math.hypot(t["x"] - point[0], t["y"] - point[1]) for t in truth["tokens"]]
        assert min(errors) < NOT_A_TOKEN, detection
        found.setdefault(round(detection["stamp"], 3), []).append(errors)
    whole = [f for f in truth["camera"] if f["in_view"]]
    assert len(whole) >= 15
    for frame in whole:
        errors = found.get(round(frame["stamp"], 3), [])
        for name in frame["in_view"]:
            assert errors and min(e[name] for e in errors) < CAMERA_TOLERANCE, frame["stamp"]


def test_corrupt_frame_is_counted_and_skipped(result, truth):
    data, done = result
    assert data["frames"] == len(truth["camera"]) + len(truth["corrupt_camera_stamps"])
    assert data["corrupt_frames"] == len(truth["corrupt_camera_stamps"]) == 1
    assert "corrupt frame at %.3f s" % truth["corrupt_camera_stamps"][0] in done.stderr


def test_pixy_goes_on_over_the_token_and_off_after_it(result, truth):
    data, _ = result
    assert [t["on_token"] for t in data["pixy"]] == [True, False]
    seen = [m["stamp"] for m in truth["pixy"] if m["under"] and not m["empty"]]
    on, off = data["pixy"][0]["stamp"], data["pixy"][1]["stamp"]
    assert on == pytest.approx(seen[0], abs=1e-6)
    # Off only once five empty messages (0.1 s at 50 Hz) followed the last block.
    assert seen[-1] < off <= seen[-1] + 0.1 + 1e-6


def test_every_nth_frame_and_printed_lines(result, truth):
    data, _ = result
    done = run(FIXTURE + ".bag", "--every", "2")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    camera = [line.split() for line in lines if line.startswith("camera ")]
    pixy = [line.split() for line in lines if line.startswith("pixy ")]
    assert len(camera) + len(pixy) == len(lines)
    assert [p[2] for p in pixy] == ["on", "off"]   # the Pixy still reads every message
    # The 1st, 3rd, 5th, ... frame in bag order, the corrupt one included.
    frames = sorted([f["stamp"] for f in truth["camera"]] + truth["corrupt_camera_stamps"])
    kept = set(round(stamp, 3) for stamp in frames[::2])
    expected = [d for d in data["camera"] if round(d["stamp"], 3) in kept]
    assert len(camera) == len(expected) > 0
    for line, detection in zip(camera, expected):
        values = [float(value) for value in line[1:]]
        assert values == pytest.approx([detection[key] for key in ("stamp", "x", "y", "distance",
                                                                   "angle")], abs=6e-4)
    assert "%d frames" % len(kept) in done.stderr


def write_bad_bags(directory):
    with open(FIXTURE + ".bag", "rb") as stream:
        good = stream.read()
    bags = {"truncated": good[:len(good) // 2], "not a bag": b"hello\n", "empty": b""}
    paths = {}
    for name, content in bags.items():
        paths[name] = str(directory / (name.replace(" ", "_") + ".bag"))
        with open(paths[name], "wb") as stream:
            stream.write(content)
    return paths


@pytest.mark.parametrize("case", ["missing", "truncated", "not a bag", "empty", "no topics",
                                  "wrong type"])
def test_bad_input_is_one_error_line(case, tmp_path):
    bag = FIXTURE + ".bag"
    args = []
    if case == "missing":
        bag = str(tmp_path / "missing.bag")
    elif case == "no topics":
        args = ["--camera-topic", "/nothing", "--pixy-topic", "/nothing_either"]
    elif case == "wrong type":
        args = ["--pixy-topic", "/raspicam_node/image/compressed"]
    else:
        bag = write_bad_bags(tmp_path)[case]
    done = run(bag, *args)
    assert done.returncode != 0
    assert "Traceback" not in done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("detect_from_bag: error: "), done.stderr
    assert done.stdout == ""

