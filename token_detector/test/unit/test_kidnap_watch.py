"""KidnapWatch on a hand-made map: a 3 x 1 m corridor and a robot in it, or carried into a wider room."""
import math

import numpy as np
import pytest

from map_files.map_io import OccupancyMap
from token_detector.kidnap_watch import KidnapWatch
from token_detector.percepts import BASE_SCAN, Percepts

RESOLUTION = 0.05
CORRIDOR = (-0.45, 0.45, -0.95, 1.95)     # faces of the map's walls: bottom, top, left, right
ROOM = (-1.5, 1.5, -3.0, 3.0)             # where the robot was put down: its walls lie beyond the corridor's


def corridor_map(unknown_beyond=None):
    """The corridor's occupancy values (walls one cell thick), origin (-1, -0.5); the cells from
    x = unknown_beyond on not mapped yet."""
    data = np.zeros((20, 60), dtype=np.int8)
    data[0, :] = data[-1, :] = data[:, 0] = data[:, -1] = 100
    if unknown_beyond is not None:
        data[:, int(round((unknown_beyond + 1.0) / RESOLUTION)):] = -1
    return OccupancyMap(data, RESOLUTION, (-0.975, -0.475, 0.0))


def returns(x, y, walls, count=180):
    """The LiDAR's returns in base_footprint, the robot at (x, y) heading 0 among box walls."""
    sx, sy = x + BASE_SCAN[0], y + BASE_SCAN[1]
    bottom, top, left, right = walls
    points = []
    for a in np.linspace(-math.pi, math.pi, count, endpoint=False):
        c, s = math.cos(a), math.sin(a)
        hits = [(w - sy) / s for w in (bottom, top) if abs(s) > 1e-9 and (w - sy) / s > 0]
        hits += [(w - sx) / c for w in (left, right) if abs(c) > 1e-9 and (w - sx) / c > 0]
        r = min(hits)
        if r < 3.5:
            points.append((BASE_SCAN[0] + r * c, BASE_SCAN[1] + r * s))
    return np.array(points)


def watch_for(seconds, watch, grid, walls, pose=(0.3, 0.1, 0.0), rate=5.0):
    """Observe rate scans a second for seconds; the time of the first True, or None."""
    obstacles = returns(pose[0], pose[1], walls)
    for step in range(int(seconds * rate)):
        t = step / rate
        if watch.observe(Percepts(placed_scan=(obstacles, pose), map=grid, time=t)):
            return t
    return None


def test_scans_that_fit_the_map_never_raise_it():
    watch = KidnapWatch()
    assert watch_for(30.0, watch, corridor_map(), CORRIDOR) is None
    assert watch.lowest == pytest.approx(1.0)
    assert "by 100% at the least" in watch.closest()


def test_a_robot_put_down_in_a_wider_room_is_carried_off_after_hold():
    watch = KidnapWatch(hold=5.0)
    # Its beams run through the corridor's walls where gmapping still has it.
    assert watch_for(30.0, watch, corridor_map(), ROOM) == pytest.approx(5.0)
    assert watch.median() < 0.5
    assert "for 5 s only %.0f%%" % (100 * watch.median()) in watch.verdict()


def test_beams_into_the_part_not_mapped_yet_are_no_miss():
    # The corridor's far end not mapped: the beams beyond it end in no known cell and cross no wall.
    grid = corridor_map(unknown_beyond=1.0)
    ahead = returns(0.3, 0.1, (CORRIDOR[0], CORRIDOR[1], CORRIDOR[2], 3.0))
    watch = KidnapWatch()
    for step in range(100):
        assert not watch.observe(Percepts(placed_scan=(ahead, (0.3, 0.1, 0.0)), map=grid,
                                                    time=0.2 * step))
    assert watch.lowest == pytest.approx(1.0)


def test_a_few_bad_scans_among_good_ones_are_outvoted():
    good, bad = returns(0.3, 0.1, CORRIDOR), returns(0.3, 0.1, ROOM)
    watch, grid = KidnapWatch(), corridor_map()
    for step in range(150):
        obstacles = bad if step % 3 == 0 else good
        assert not watch.observe(Percepts(placed_scan=(obstacles, (0.3, 0.1, 0.0)), map=grid,
                                                    time=0.2 * step))


def test_no_map_or_placed_scan_no_verdict_and_switched_off_never():
    room = returns(0.3, 0.1, ROOM)
    watch = KidnapWatch(hold=1.0)
    for step in range(20):
        assert not watch.observe(Percepts(obstacles=room, scan_pose=(0.3, 0.1, 0.0), map=corridor_map(),
                                                    time=0.2 * step))
        assert not watch.observe(Percepts(placed_scan=(room, (0.3, 0.1, 0.0)), map=None, time=0.2 * step))
    assert watch.median() is None and watch.closest() == "no scan was watched against the map"
    assert watch_for(30.0, KidnapWatch(enabled=False), corridor_map(), ROOM) is None


@pytest.mark.parametrize("arguments", [{"min_agreement": 0.0}, {"min_agreement": 1.0}, {"hold": 0.0}])
def test_bad_parameters_are_refused(arguments):
    with pytest.raises(ValueError):
        KidnapWatch(**arguments)
