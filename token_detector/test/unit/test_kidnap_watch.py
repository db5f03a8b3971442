"""KidnapWatch on hand-made scans: a robot driving along a 3 x 1 m corridor, or carried into a wider room."""
import math

import numpy as np
import pytest

from token_detector.kidnap_watch import KidnapWatch
from token_detector.percepts import BASE_SCAN, Percepts

CORRIDOR = (-0.45, 0.45, -0.95, 1.95)     # faces of the walls in the odometry frame: bottom, top, left, right
ROOM = (-1.2, 0.3, -2.0, 1.75)            # where the robot was put down, walls in its own frame at the old pose
RATE = 5.0                                # Hz, the LDS-01


def returns(pose, walls, count=360):
    """The LiDAR's returns in base_footprint, the robot at pose (x, y, yaw) among box walls."""
    x, y, yaw = pose
    sx, sy = x + math.cos(yaw) * BASE_SCAN[0], y + math.sin(yaw) * BASE_SCAN[0]
    bottom, top, left, right = walls
    points = []
    for beam in np.linspace(0.0, 2.0 * math.pi, count, endpoint=False):
        a = yaw + beam
        c, s = math.cos(a), math.sin(a)
        hits = [(w - sy) / s for w in (bottom, top) if abs(s) > 1e-9 and (w - sy) / s > 0]
        hits += [(w - sx) / c for w in (left, right) if abs(c) > 1e-9 and (w - sx) / c > 0]
        r = min(hits)
        if 0.12 <= r <= 3.5:
            points.append((BASE_SCAN[0] + r * math.cos(beam), BASE_SCAN[1] + r * math.sin(beam)))
    return np.array(points)


def placed(t, pose, walls):
    return Percepts(placed_scan=(t, returns(pose, walls), pose), time=t)


def drive(watch, seconds, walls_at=lambda t: CORRIDOR, start=0.0):
    """Drive to and fro along the corridor at up to 0.2 m/s turning at 0.5 rad/s, the scans of walls_at(t);
    the first True's time."""
    for step in range(int(seconds * RATE)):
        t = start + step / RATE
        pose = (0.5 + math.sin(0.2 * t), 0.1, 0.5 * t)
        if watch.observe(placed(t, pose, walls_at(t))):
            return t
    return None


def test_a_robot_driving_along_its_walls_is_never_carried_off():
    watch = KidnapWatch()
    assert drive(watch, 30.0) is None
    assert watch.lowest > 0.9 and watch.longest == 0.0
    assert "fitted each other by" in watch.closest()


def test_a_robot_put_down_elsewhere_is_carried_off_after_hold():
    watch = KidnapWatch(hold=1.0)
    carried_at = drive(watch, 10.0, lambda t: CORRIDOR if t < 4.0 else ROOM)
    assert carried_at == pytest.approx(5.0)
    assert watch.reference[0] == pytest.approx(3.8), "the last scan before the kidnap stays the reference"
    assert "for 1.0 s no scan fitted the last one that did (taken at 3.8 s)" in watch.verdict()


def test_one_odd_scan_is_ridden_out():
    watch = KidnapWatch(hold=0.5)
    assert drive(watch, 30.0, lambda t: ROOM if round(t * RATE) % 7 == 3 else CORRIDOR) is None
    assert watch.lowest < 0.5 and watch.longest == 0.0


def test_each_scan_counts_once_and_scans_with_few_returns_not_at_all():
    watch = KidnapWatch(hold=0.2)
    assert drive(watch, 2.0) is None
    room = returns((0.0, 0.1, 0.0), ROOM)
    for _ in range(10):     # the control loop sees the same newest scan again and again
        assert not watch.observe(Percepts(placed_scan=(2.0, room, (0.0, 0.1, 0.0)), time=2.0))
    few = KidnapWatch(hold=0.2, min_beams=400)   # more than a scan has: the scans count for nothing
    assert drive(few, 10.0, lambda t: CORRIDOR if t < 4.0 else ROOM) is None and few.lowest is None
    assert few.closest() == "no scans were watched against each other"


def test_a_clock_that_runs_backwards_starts_the_watch_afresh():
    watch = KidnapWatch(hold=0.2)
    assert drive(watch, 4.0) is None
    assert drive(watch, 4.0, lambda t: ROOM, start=0.0) is None, "the room's scans are another run's"
    assert watch.longest == 0.0


def test_no_placed_scan_no_verdict_and_switched_off_never():
    watch = KidnapWatch(hold=0.2)
    for step in range(20):
        assert not watch.observe(Percepts(obstacles=returns((0.0, 0.1, 0.0), ROOM), time=step / RATE))
    assert watch.lowest is None
    assert drive(KidnapWatch(enabled=False), 10.0, lambda t: CORRIDOR if t < 4.0 else ROOM) is None


@pytest.mark.parametrize("arguments", [{"min_share": 0.0}, {"min_share": 1.0}, {"hold": 0.0}])
def test_bad_parameters_are_refused(arguments):
    with pytest.raises(ValueError):
        KidnapWatch(**arguments)
