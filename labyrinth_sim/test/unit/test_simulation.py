import collections
import os

import pytest

from labyrinth_sim.simulation import SENSOR_RATES, TICK, Simulation
from labyrinth_sim.world import WorldError
from labyrinth_sim.world_loaders import load_world, resolve_world

HERE = os.path.dirname(os.path.abspath(__file__))
GRID_CSV = os.path.join(HERE, '..', '..', '..', 'token_detector', 'config', 'camera_grid_410x308.csv')
SMALL = os.path.join(HERE, '..', '..', 'worlds', 'small.yaml')


@pytest.fixture(scope='module')
def world():
    return load_world(SMALL)


def test_every_sensor_keeps_its_rate_on_the_tick(world):
    sim = Simulation(world, GRID_CSV, sensors=('odom', 'truth', 'scan', 'pixy'))
    stamps = collections.defaultdict(list)
    for _ in range(int(round(10.0 / TICK))):
        for reading in sim.step():
            stamps[reading.kind].append(reading.stamp)
    for kind, got in stamps.items():
        assert len(got) == pytest.approx(10.0 * SENSOR_RATES[kind], abs=1), kind
        gaps = [b - a for a, b in zip(got, got[1:])]
        # Readings come at tick times: never two in a tick, never more than a tick late.
        assert min(gaps) >= TICK - 1e-9, kind
        assert max(gaps) <= 1.0 / SENSOR_RATES[kind] + TICK + 1e-9, kind
    assert 'camera' not in stamps


def test_rates_replace_a_sensors_rate_and_refuse_unknown_ones(world):
    sim = Simulation(world, GRID_CSV, sensors=('camera', 'scan'), rates={'camera': 5})
    kinds = [reading.kind for _ in range(int(round(2.0 / TICK))) for reading in sim.step()]
    assert kinds.count('camera') == pytest.approx(2.0 * 5, abs=1)
    assert kinds.count('scan') == pytest.approx(2.0 * SENSOR_RATES['scan'], abs=1)
    for rates in ({'sonar': 5}, {'camera': 0}, {'camera': 'fast'}, [5]):
        with pytest.raises(ValueError):
            Simulation(world, GRID_CSV, rates=rates)


def test_readings_carry_their_data(world):
    sim = Simulation(world, GRID_CSV)
    readings = dict((r.kind, r) for _ in range(30) for r in sim.step())
    assert readings['camera'].data[:2] == b'\xff\xd8'  # a JPEG
    assert len(readings['scan'].data) == 360
    odom_pose, odom_twist = readings['odom'].data
    # The robot stands at its start; only the gyro's bias and noise turn its heading.
    assert odom_pose[:2] == pytest.approx((0.0, 0.0))
    assert abs(odom_pose[2]) < 1e-3
    assert readings['truth'].data == pytest.approx(world.start)


def test_teleport_refuses_walls_and_stops_the_robot(world):
    sim = Simulation(world, GRID_CSV, sensors=('truth',))
    assert not sim.teleport((1.0, 0.7, 0.0))  # inside the dividing wall piece
    sim.command(0.2, 0.0)
    for _ in range(50):
        sim.step()
    assert sim.robot.linear > 0.1
    assert sim.teleport((1.5, 1.5, 0.0))
    for _ in range(10):
        sim.step()
    assert sim.robot.pose == pytest.approx((1.5, 1.5, 0.0))
    assert sim.robot.odom_pose[0] > 0.05, 'odometry must not notice a kidnapping'


def test_unknown_sensor_is_an_error(world):
    with pytest.raises(ValueError, match='lidar'):
        Simulation(world, GRID_CSV, sensors=('lidar',))


def test_resolve_world_takes_names_paths_and_random_seeds():
    worlds = os.path.join(HERE, '..', '..', 'worlds')
    assert resolve_world('small', worlds).name == 'small'
    assert resolve_world(SMALL, worlds).name == 'small'
    first, again = resolve_world('random:3', worlds), resolve_world('random:3', worlds)
    assert len(first.segments) and (first.segments == again.segments).all()
    with pytest.raises(WorldError, match='random:SEED'):
        resolve_world('random:x', worlds)
    with pytest.raises(WorldError, match='nowhere.yaml'):
        resolve_world('nowhere', worlds)
