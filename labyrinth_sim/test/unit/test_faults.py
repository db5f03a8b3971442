import collections
import os

import numpy as np
import pytest

from labyrinth_sim.faults import FaultSchedule, parse_fault, parse_faults
from labyrinth_sim.simulation import TICK, Simulation
from labyrinth_sim.team import team_from_params
from labyrinth_sim.world_loaders import load_world

HERE = os.path.dirname(os.path.abspath(__file__))
GRID_CSV = os.path.join(HERE, '..', '..', '..', 'token_detector', 'config', 'camera_grid_410x308.csv')
WORLDS = os.path.join(HERE, '..', '..', 'worlds')
MAP = os.path.join(HERE, '..', '..', '..', 'maps', 'lab', '5token_full', 'saved-map.yaml')


@pytest.fixture(scope='module')
def world():
    return load_world(os.path.join(WORLDS, 'small.yaml'))


def run(sim, seconds, command=None):
    """Readings by kind over seconds of simulation: {kind: [(arrival, Reading)]}."""
    got = collections.defaultdict(list)
    for _ in range(int(round(seconds / TICK))):
        if command is not None:
            sim.command(*command)
        for reading in sim.step():
            got[reading.kind].append((sim.time, reading))
    return got


def test_a_fault_is_checked_when_it_is_given():
    fault = parse_fault({'kind': 'lidar_dropout', 'duration': 2, 'fraction': 0.5}, now=7.0)
    assert (fault.start, fault.end, fault.params) == (7.0, 9.0, {'fraction': 0.5})
    assert parse_fault({'kind': 'tf_delay', 'start': 3, 'duration': 1}, 0.0).params == {'delay': 0.5}
    for spec, complaint in [({'kind': 'lidar_sleepy', 'duration': 1}, 'unknown fault kind'),
                            ({'kind': 'lidar_silent'}, 'duration must be a number'),
                            ({'kind': 'lidar_silent', 'duration': -1}, 'must be positive'),
                            ({'kind': 'lidar_silent', 'duration': 1, 'delay': 2}, 'takes no parameters'),
                            ({'kind': 'odom_slip', 'duration': 1, 'fraction': 1.5}, 'must lie in'),
                            ({'kind': 'kidnap', 'pose': [1, 2]}, 'list of 3 numbers'),
                            ({'kind': 'wall_moved'}, 'list of 5 numbers'),
                            ('lidar_silent', 'a fault is a mapping')]:
        with pytest.raises(ValueError, match=complaint):
            parse_fault(spec, 0.0)
    with pytest.raises(ValueError, match='fault 2: unknown'):
        parse_faults([{'kind': 'pixy_silent', 'duration': 1}, {'kind': 'x'}], 0.0)


def test_the_schedule_knows_what_is_active_and_hands_out_one_off_faults_once():
    schedule = FaultSchedule(parse_faults([{'kind': 'camera_silent', 'start': 1, 'duration': 2},
                                           {'kind': 'kidnap', 'start': 5, 'pose': [1, 1, 0]}], 0.0))
    assert not schedule.silenced('camera', 0.5)
    assert schedule.silenced('camera', 1.0) and schedule.silenced('camera', 2.9)
    assert not schedule.silenced('camera', 3.0) and not schedule.silenced('scan', 2.0)
    assert schedule.due(4.9) == []
    assert [f.kind for f in schedule.due(5.0)] == ['kidnap']
    assert schedule.due(6.0) == []


def test_silenced_sensors_publish_nothing_and_come_back(world):
    sim = Simulation(world, GRID_CSV, sensors=('scan', 'pixy', 'camera'), faults=parse_faults(
        [{'kind': 'lidar_silent', 'start': 1, 'duration': 2}, {'kind': 'pixy_silent', 'start': 0, 'duration': 1},
         {'kind': 'camera_silent', 'start': 2, 'duration': 1}], 0.0))
    got = run(sim, 4.0)
    scans = [r.stamp for _, r in got['scan']]
    assert not [t for t in scans if 1.0 <= t < 3.0]
    assert [t for t in scans if t >= 3.0] and [t for t in scans if t < 1.0]
    assert min(r.stamp for _, r in got['pixy']) >= 1.0
    assert not [r for _, r in got['camera'] if 2.0 <= r.stamp < 3.0]


def test_blank_and_holed_scans(world):
    sim = Simulation(world, GRID_CSV, sensors=('scan',), noise=False, faults=parse_faults(
        [{'kind': 'lidar_zero', 'start': 1, 'duration': 1},
         {'kind': 'lidar_dropout', 'start': 2, 'duration': 1, 'fraction': 0.5}], 0.0))
    scans = [(r.stamp, r.data) for _, r in run(sim, 3.0)['scan']]
    returns = lambda start, end: [np.count_nonzero(d) for t, d in scans if start <= t < end]  # noqa: E731
    clean = returns(0.0, 1.0)
    assert min(clean) > 300
    assert returns(1.0, 2.0) == [0] * 5
    assert all(0.3 * clean[0] < n < 0.7 * clean[0] for n in returns(2.0, 3.0))


def test_delayed_odometry_arrives_late_in_order_with_its_own_stamps(world):
    sim = Simulation(world, GRID_CSV, sensors=('odom',), faults=parse_faults(
        [{'kind': 'tf_delay', 'start': 1, 'duration': 2, 'delay': 0.5}], 0.0))
    got = run(sim, 5.0)['odom']
    lateness = [(arrival, arrival - r.stamp) for arrival, r in got]
    assert all(late < 1e-9 for arrival, late in lateness if arrival < 1.0)
    assert all(abs(late - 0.5) < TICK + 1e-9 for arrival, late in lateness if 1.6 <= arrival < 3.0)
    assert all(late < 1e-9 for arrival, late in lateness if arrival > 3.6)
    stamps = [r.stamp for _, r in got]
    assert stamps == sorted(stamps) and len(stamps) == pytest.approx(150, abs=1)


def test_stalled_wheels_stop_the_robot_and_slipping_ones_fool_the_odometry(world):
    forward = (0.2, 0.0)
    stalled = Simulation(world, GRID_CSV, sensors=(), noise=False, faults=parse_faults(
        [{'kind': 'wheel_stall', 'start': 0.5, 'duration': 1}], 0.0))
    travel = lambda a, b: np.hypot(a[0] - b[0], a[1] - b[1])  # noqa: E731
    run(stalled, 1.0, forward)
    stopped = stalled.robot.pose
    run(stalled, 0.5, forward)
    assert travel(stalled.robot.pose, stopped) < 0.01, 'stalled wheels must not drive the robot'
    run(stalled, 1.0, forward)
    assert travel(stalled.robot.pose, stopped) > 0.1, 'the robot drives again after the stall'

    slipping = Simulation(world, GRID_CSV, sensors=(), noise=False, faults=parse_faults(
        [{'kind': 'odom_slip', 'start': 0, 'duration': 10, 'fraction': 0.25}], 0.0))
    start = slipping.robot.pose
    run(slipping, 1.0, forward)
    moved = travel(slipping.robot.pose, start)
    odom = np.hypot(*slipping.robot.odom_pose[:2])
    assert moved == pytest.approx(0.75 * odom, rel=0.02)


def test_kidnap_and_a_moved_wall(world):
    sim = Simulation(world, GRID_CSV, sensors=('scan',), noise=False, faults=parse_faults(
        [{'kind': 'kidnap', 'start': 0.5, 'pose': [1.5, 1.5, 0.0]},
         {'kind': 'wall_moved', 'start': 1.0, 'box': [1.9, 1.5, 0.1, 0.6, 0.0]},
         {'kind': 'wall_moved', 'start': 1.5, 'box': [1.5, 1.5, 0.1, 0.1, 0.0]}], 0.0))
    got = run(sim, 2.0)['scan']
    ahead = [(r.stamp, float(r.data[0])) for _, r in got]
    before = [d for t, d in ahead if 0.5 < t < 1.0]
    after = [d for t, d in ahead if t > 1.0 + TICK]
    assert sim.robot.pose == pytest.approx((1.5, 1.5, 0.0))
    # The new wall's face is 0.35 m ahead of base_footprint, 0.382 m from the LiDAR behind it.
    assert all(d > 0.5 for d in before) and after and all(abs(d - 0.382) < 0.01 for d in after)
    assert sim.world.footprint_collides(1.85, 1.5, 0.0) and not sim.world.footprint_collides(1.8, 1.5, 0.0)
    assert [(f.kind, done) for f, done in sim.happened] == [('kidnap', True), ('wall_moved', True),
                                                             ('wall_moved', False)]


def test_a_grid_world_gets_the_moved_wall_as_cells():
    world = load_world(MAP)
    x, y = world.start[:2]
    box = (x + 0.4, y, 0.1, 0.1, 0.3)
    assert not world.is_solid(np.array([x + 0.4]), np.array([y]))[0]
    moved = world.with_box(box)
    assert moved.is_solid(np.array([x + 0.4]), np.array([y]))[0]
    assert len(moved.segments) > len(world.segments) and moved.tokens == world.tokens


def test_the_node_parameters_make_the_simulation():
    params = {'world': 'small', 'sensors': ['odom'], 'faults': [{'kind': 'pixy_silent', 'start': 2, 'duration': 3}]}
    team = team_from_params(lambda name, default: params.get(name, default), WORLDS, GRID_CSV)
    assert team.names == ['']
    sim = team.members[0]
    assert list(sim.next_due) == ['odom'] and sim.faults.silenced('pixy', 4.0)
    params['faults'] = [{'kind': 'pixy_silent'}]
    with pytest.raises(ValueError, match='fault 1: pixy_silent duration'):
        team_from_params(lambda name, default: params.get(name, default), WORLDS, GRID_CSV)
