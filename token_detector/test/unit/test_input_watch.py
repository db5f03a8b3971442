import pytest

from token_detector.input_watch import InputWatch, RobotInputs


def test_a_silent_needed_input_blinds_the_robot_until_it_is_back():
    watch = InputWatch({"scan": 1.0}, {"camera": 2.0})
    assert watch.check(0.0) == (None, None, None), "inputs never heard are waited for, not missing"
    watch.heard("scan", 0.0)
    watch.heard("camera", 0.0)
    assert watch.check(1.0).blind is None
    verdict = watch.check(1.5)
    assert verdict.blind == "scan: nothing usable for 1.5 s" and verdict.resumed is None
    assert watch.check(2.5).degraded == "camera: nothing usable for 2.5 s"
    watch.heard("scan", 4.0)
    assert watch.check(4.0) == (None, "camera: nothing usable for 4.0 s", pytest.approx(2.5))
    assert watch.check(4.1).resumed is None, "resumed is said once"


def test_an_unusable_message_blinds_at_once():
    watch = InputWatch({"scan": 1.0})
    watch.heard("scan", 0.0)
    watch.heard("scan", 0.2, usable=False)
    assert watch.check(0.2).blind == "scan: nothing usable for 0.2 s"
    watch.heard("scan", 0.4)
    assert watch.check(0.4).blind is None


def test_a_scan_of_no_returns_is_unusable():
    inputs = RobotInputs(min_scan_returns=10)
    assert inputs.heard_scan(0.0, [1.0] * 10 + [0.0] * 350, 0.12, 3.5)
    assert not inputs.heard_scan(0.2, [0.0] * 360, 0.12, 3.5)
    assert not inputs.heard_scan(0.4, [1.0] * 9 + [0.0] * 351, 0.12, 3.5)
    assert inputs.check(0.4).blind.startswith("scan")
    inputs.heard("pose_tf", 0.8)
    assert inputs.check(1.0).blind == "scan: nothing usable for 1.0 s"
