"""Several robots in one world: footprint overlap, contact between robots, scans that do not see them."""
import math
import os

import numpy as np
import pytest

from labyrinth_sim.simulation import TICK, Simulation
from labyrinth_sim.team import MARKER_RGB, Team
from labyrinth_sim.world import World, footprints_overlap

HERE = os.path.dirname(os.path.abspath(__file__))
GRID_CSV = os.path.join(HERE, '..', '..', '..', 'token_detector', 'config', 'camera_grid_410x308.csv')
SENSORS = ('odom', 'truth', 'scan')


def room(size=3.0, thickness=0.1):
    half, t = size / 2.0, thickness
    return World.from_boxes('room', [
        (half, -t / 2, size + 2 * t, t, 0.0), (half, size + t / 2, size + 2 * t, t, 0.0),
        (-t / 2, half, t, size, 0.0), (size + t / 2, half, t, size, 0.0)], start=(half, half, 0.0))


@pytest.mark.parametrize('b, touching', [
    ((0.0, 0.0, 0.0), True),                     # the same place
    ((0.0, 0.17, 0.0), True),                    # side by side, the wheels (0.089 m out) overlap
    ((0.0, 0.185, 0.0), False),
    ((0.075, 0.0, math.pi), True),               # head-on: the fronts, 3.8 cm ahead of the axles, meet at 0.076
    ((0.078, 0.0, math.pi), False),
    ((-0.03, 0.0, math.pi / 2), True),           # turned across
    ((1.0, 1.0, 0.3), False),
])
def test_footprints_overlap(b, touching):
    assert footprints_overlap((0.0, 0.0, 0.0), b) == touching
    assert footprints_overlap(b, (0.0, 0.0, 0.0)) == touching


def test_head_on_robots_stop_at_contact_and_both_report_bumps():
    team = Team(room(), GRID_CSV, ['tb3_0', 'tb3_1'], [(0.8, 1.5, 0.0), (2.2, 1.5, math.pi)], sensors=SENSORS)
    bumps = {'tb3_0': 0, 'tb3_1': 0}
    for _ in range(int(round(6.0 / TICK))):
        for member in team.members:
            member.command(0.2, 0.0)
        for name, readings in team.step():
            bumps[name] += sum(1 for r in readings if r.kind == 'bump')
    a, b = (member.robot.pose for member in team.members)
    assert not footprints_overlap(a, b)
    assert b[0] - a[0] == pytest.approx(2 * 0.038, abs=0.005)   # front to front
    assert bumps['tb3_0'] > 0 and bumps['tb3_1'] > 0
    assert team.time == pytest.approx(6.0, abs=TICK)


def test_the_lidar_does_not_see_the_other_robot():
    world = room()
    alone = Simulation(world, GRID_CSV, noise=False, sensors=SENSORS, start=(1.0, 1.5, 0.0))
    team = Team(world, GRID_CSV, ['a', 'b'], [(1.0, 1.5, 0.0), (1.5, 1.5, 0.0)], noise=False, sensors=SENSORS)
    scan = [r.data for r in alone.step() if r.kind == 'scan'][0]
    team_scan = [r.data for r in dict(team.step())['a'] if r.kind == 'scan'][0]
    assert np.array_equal(scan, team_scan)
    assert scan[0] == pytest.approx(2.0 + 0.032, abs=0.02)   # the wall 2 m ahead (base_scan 3.2 cm back), not the robot


def test_a_teleport_onto_another_robot_is_refused():
    team = Team(room(), GRID_CSV, ['a', 'b'], [(1.0, 1.5, 0.0), (2.0, 1.5, 0.0)], sensors=SENSORS)
    assert not team.members[0].teleport((2.05, 1.5, 0.0))
    assert team.members[0].teleport((1.5, 1.0, 0.0))


@pytest.mark.parametrize('names, starts', [
    (['a', 'b'], [(1.0, 1.5, 0.0), (1.05, 1.5, 0.0)]),   # overlapping
    (['a', 'a'], [(1.0, 1.5, 0.0), (2.0, 1.5, 0.0)]),    # one name twice
    (['a'], [(1.0, 1.5, 0.0), (2.0, 1.5, 0.0)]),         # a start without a robot
])
def test_bad_teams_are_refused(names, starts):
    with pytest.raises(ValueError):
        Team(room(), GRID_CSV, names, starts, sensors=SENSORS)


def marker_pixels(image, rgb):
    """Pixels of the marker colour (the simulated lens darkens the edges by up to 15 %)."""
    r, g, b = rgb
    return np.all(np.abs(image.astype(int) - (b, g, r)) <= 30, axis=2)


def test_a_camera_sees_the_other_robots_marker_and_not_its_own():
    team = Team(room(), GRID_CSV, ['a', 'b'], [(1.0, 1.5, 0.0), (1.5, 1.5, math.pi)], noise=False,
                sensors=('camera',))
    a = team.members[0]
    assert [r.kind for r in dict(team.step())['a']] == ['camera']
    image = a.camera.render(a.world, a.robot.pose, a.markers())
    marker_b = marker_pixels(image, MARKER_RGB[1])
    assert marker_b.sum() > 500 and not marker_pixels(image, MARKER_RGB[0]).any()
    columns = np.nonzero(marker_b.any(axis=0))[0]
    assert abs(columns.mean() - image.shape[1] / 2.0) < 20   # straight ahead
    assert marker_b[:image.shape[0] // 3].any()               # above the floor the camera looks at
    team.members[1].teleport((2.5, 2.5, 0.0))                 # out of a's view
    assert not marker_pixels(a.camera.render(a.world, a.robot.pose, a.markers()), MARKER_RGB[1]).any()
