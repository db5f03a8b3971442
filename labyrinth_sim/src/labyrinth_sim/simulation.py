"""The robot and its sensors on one simulated clock.

``Simulation.step()`` advances the world by one tick and returns the
readings that fell due during it, each stamped with the simulation time.
Every sensor keeps its own period on an ideal schedule (the next reading is
due one period after the previous one was due, not after it was read), so
30 Hz odometry stays 30 Hz on a 100 Hz tick.

Faults (labyrinth_sim.faults) act inside the step: a silenced sensor's
readings are not returned, a delayed one's come late, stalled wheels take no
command.
"""

import collections

import numpy as np

from labyrinth_sim.camera_model import CameraModel
from labyrinth_sim.camera_render import CameraRenderer, encode_jpeg
from labyrinth_sim.faults import FaultSchedule
from labyrinth_sim.lidar import Lidar
from labyrinth_sim.pixy import PixyModel
from labyrinth_sim.robot import OdometryDrift, Robot

TICK = 0.01  # s; 100 Hz physics and /clock
SENSOR_RATES = {   # Hz, as the real drivers publish
    'odom': 30.0,     # turtlebot3_core
    'truth': 30.0,    # ground truth, for tests and benchmarks only
    'scan': 5.0,      # LDS-01
    'camera': 10.0,   # raspicam_node at 410x308
    'pixy': 50.0,     # pixy_node
}
ALL_SENSORS = ('odom', 'truth', 'scan', 'camera', 'pixy')
CAMERA_NOISE_STD = 2.0  # grey levels; mild sensor noise when noise is on
JPEG_QUALITY = 80


class Reading(object):
    """One sensor reading: kind (a SENSOR_RATES key or 'bump'), stamp, data.

    data by kind: odom -> (odom_pose, odom_twist); truth and bump -> true
    pose (x, y, yaw); scan -> float32 ranges; camera -> JPEG bytes;
    pixy -> list of PixyBlock ([] is an empty message).
    """

    __slots__ = ('kind', 'stamp', 'data')

    def __init__(self, kind, stamp, data):
        self.kind, self.stamp, self.data = kind, stamp, data

    def __repr__(self):
        return 'Reading(%s, %.3f)' % (self.kind, self.stamp)


class Simulation(object):
    def __init__(self, world, camera_grid_csv, seed=0, noise=True, sensors=ALL_SENSORS,
                 lighting=0.0, odom_scale_std=0.005, odom_noise_std=0.002, faults=(), start=None, others=None,
                 markers=None, rates=None):
        """noise=False makes every sensor and the odometry exact; the odom_* figures are
        robot.OdometryDrift's (wheel scale error, noise per square root of metre); faults:
        labyrinth_sim.faults.Fault to inject (more with ``faults.add``); start: the robot's
        pose (default the world's start); others: robot.Robot's, the other robots of a team;
        markers: a callable giving the other robots' markers for the camera (CameraRenderer.render's);
        rates: sensor -> Hz replacing SENSOR_RATES' (a team's cameras at a lower rate)."""
        try:
            rates = dict((kind, float(rate)) for kind, rate in (rates or {}).items())
        except (AttributeError, TypeError, ValueError):
            raise ValueError('rates: a map of sensor to Hz, got %r' % (rates,))
        unknown = (set(sensors) | set(rates)) - set(ALL_SENSORS)
        if unknown:
            raise ValueError('unknown sensors %s (known: %s)' % (sorted(unknown), ', '.join(ALL_SENSORS)))
        if not all(rate > 0.0 for rate in rates.values()):
            raise ValueError('sensor rates must be positive, got %s' % rates)
        self.rates = dict(SENSOR_RATES, **rates)
        self.world = world
        drift = OdometryDrift(odom_scale_std, odom_noise_std, seed) if noise else OdometryDrift.perfect()
        self.robot = Robot(world, pose=start, drift=drift, others=others)
        self.markers = markers or (lambda: ())
        self.lidar = Lidar(world, noise=noise, seed=seed)
        self.camera_model = CameraModel.from_grid_csv(camera_grid_csv)
        self.camera = None
        if 'camera' in sensors:
            self.camera = CameraRenderer(self.camera_model, lighting=lighting,
                                         noise_std=CAMERA_NOISE_STD if noise else 0.0, seed=seed)
        self.pixy = PixyModel()
        self.rng = np.random.RandomState(seed)
        self.next_due = dict((kind, 0.0) for kind in sensors)
        self.faults = FaultSchedule(faults)
        self.late = collections.deque()   # (release time, Reading) of delayed odometry
        self.happened = []   # one-off faults carried out: (Fault, True if it could be)

    @property
    def time(self):
        return self.robot.time

    def command(self, linear, angular):
        self.robot.command(linear, angular)

    def teleport(self, pose):
        """Lift the robot to pose (it stops) without odometry noticing; False if in a wall or on a robot."""
        if self.robot.collides(pose):
            return False
        self.robot.command(0.0, 0.0)
        self.robot.linear = self.robot.angular = 0.0
        self.robot.pose = tuple(pose)
        return True

    def add_wall(self, box):
        """A wall box (cx, cy, w, h, yaw) stands in the world from now on; False if it would bury the robot."""
        world = self.world.with_box(box)
        if world.footprint_collides(*self.robot.pose):
            return False
        self.world = self.robot.world = world
        self.lidar.set_world(world)
        return True

    def step(self):
        """Advance one tick; return the readings due in it."""
        faults, now = self.faults, self.robot.time
        for fault in faults.due(now):
            if fault.kind == 'kidnap':
                self.happened.append((fault, self.teleport(fault.params['pose'])))
            else:
                self.happened.append((fault, self.add_wall(fault.params['box'])))
        if faults.active('wheel_stall', now):
            self.robot.command(0.0, 0.0)
        slip = faults.active('odom_slip', now)
        self.robot.slip = slip.params['fraction'] if slip else 0.0
        bumped = self.robot.step(TICK)
        now = self.robot.time
        readings = [Reading('bump', now, self.robot.pose)] if bumped else []
        # Half a tick of slack: the clock is a float sum of ticks.
        for kind, due in self.next_due.items():
            if due <= now + TICK / 2:
                if not faults.silenced(kind, now):
                    readings.append(Reading(kind, now, self.read(kind)))
                self.next_due[kind] = due + 1.0 / self.rates[kind]
        return self._delay_odometry(readings, now)

    def _delay_odometry(self, readings, now):
        delay = self.faults.active('tf_delay', now)
        if not delay and not self.late:
            return readings
        for reading in [r for r in readings if r.kind == 'odom']:
            # In order: once the delay ends, what is queued still goes first.
            release = max(now + (delay.params['delay'] if delay else 0.0), self.late[-1][0] if self.late else now)
            self.late.append((release, reading))
            readings.remove(reading)
        while self.late and self.late[0][0] <= now + TICK / 2:
            readings.append(self.late.popleft()[1])
        return readings

    def read(self, kind):
        pose = self.robot.pose
        if kind == 'odom':
            return self.robot.odom_pose, self.robot.odom_twist
        if kind == 'truth':
            return pose
        if kind == 'scan':
            return self._faulty_scan(self.lidar.scan(pose))
        if kind == 'camera':
            return encode_jpeg(self.camera.render(self.world, pose, self.markers()), JPEG_QUALITY)
        return self.pixy.read(pose, self.world.tokens, self.rng)

    def _faulty_scan(self, ranges):
        now = self.robot.time
        if self.faults.active('lidar_zero', now):
            ranges[:] = 0.0
        dropout = self.faults.active('lidar_dropout', now)
        if dropout:
            ranges[self.rng.random_sample(len(ranges)) < dropout.params['fraction']] = 0.0
        return ranges
