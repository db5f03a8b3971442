"""PoseHistory: poses by time, interpolated."""

import math

import pytest

from token_detector.pose_history import PoseHistory, newest_placed


def test_poses_between_stamps_are_interpolated():
    history = PoseHistory()
    assert history.at(1.0) is None
    history.add(1.0, (0.0, 0.0, 3.0))
    history.add(1.1, (0.1, 0.2, -3.0))       # turned across +-pi
    x, y, yaw = history.at(1.05)
    assert (x, y) == (pytest.approx(0.05), pytest.approx(0.1))
    assert abs(abs(yaw) - math.pi) < 1e-9
    assert history.at(0.5) == (0.0, 0.0, 3.0) and history.at(2.0) == (0.1, 0.2, -3.0)


def test_only_the_span_is_kept_and_a_clock_jump_back_starts_afresh():
    history = PoseHistory(span=1.0)
    for k in range(30):
        history.add(0.1 * k, (0.1 * k, 0.0, 0.0))
    assert history.stamps[0] >= 2.9 - 1.0 - 1e-9
    history.add(0.0, (5.0, 0.0, 0.0))
    assert history.stamps == [0.0] and history.at(3.0) == (5.0, 0.0, 0.0)


def test_the_pose_stamped_nearest_from_either_source():
    history = PoseHistory(span=1.0)
    assert history.near(5.0) is None
    history.add(4.0, "odometry at 4.0")
    history.add(4.95, "feedback at 4.95")   # a fresh source
    history.add(4.1, "odometry at 4.1")     # a late one, out of order
    assert history.near(5.0) == (4.95, "feedback at 4.95")
    assert history.near(4.06) == (4.1, "odometry at 4.1")
    history.add(5.5, "feedback at 5.5")      # poses more than a span older than the newest go
    assert history.near(3.0) == (4.95, "feedback at 4.95")


def test_the_newest_stamp_tells_which_readings_the_history_covers():
    history = PoseHistory()
    assert history.newest() is None
    history.add(2.0, (0.0, 0.0, 0.0))
    history.add(1.5, (0.0, 0.0, 0.0))
    assert history.newest() == 2.0


def test_a_frame_waits_for_the_pose_of_its_time():
    history = PoseHistory()
    assert newest_placed([(1.0, "frame at 1.0")], history, 0.5) is None
    history.add(1.0, (0.0, 0.0, 0.0))
    history.add(1.2, (0.2, 0.0, 0.0))
    frames = [(1.1, "frame at 1.1"), (1.3, "frame at 1.3")]    # odometry lags: 1.3 has no pose yet
    reading, pose = newest_placed(frames, history, 0.5)
    assert reading == "frame at 1.1" and pose[0] == pytest.approx(0.1)
    history.add(1.4, (0.4, 0.0, 0.0))
    reading, pose = newest_placed(frames, history, 0.5)
    assert reading == "frame at 1.3" and pose[0] == pytest.approx(0.3)
    history.add(1.9, (0.4, 0.0, 0.0))           # the camera went silent: its last frame goes stale
    assert newest_placed(frames, history, 0.5) is None
