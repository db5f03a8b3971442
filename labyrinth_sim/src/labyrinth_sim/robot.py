"""TurtleBot3 Burger differential drive, wall contact and odometry.

Kinematics: two wheels of radius 0.033 m, 0.160 m apart; base_footprint
lies midway between them on the floor.

Command handling, as on the real robot:
- limits 0.22 m/s and 2.84 rad/s (the Burger's maximum speeds);
- NaN reads as 0, anything else (inf included) is clamped to the limits;
- a command older than 0.5 s stops the robot (the OpenCR firmware stops
  the motors when cmd_vel has been silent for 500 ms);
- speeds ramp towards the command with 2.5 m/s^2 and 3.2 rad/s^2, the
  acceleration limits (acc_lim_x, acc_lim_theta) that the TurtleBot3
  navigation setup gives the Burger's DWA local planner (also that
  planner's defaults): a planner tuned for the real robot then sees the
  response it expects, full linear speed in about 0.1 s.

Contact: the footprint (world.BURGER_BOXES, the body and wheels) never overlaps a wall, nor
another robot's footprint when the robot has company (``others``). A
motion that would overlap is cut at contact (found by bisection), the
robot's speeds drop to zero and the step reports a bump.

Odometry is built as the Burger's OpenCR firmware builds it: the distance
from the wheel encoders, the heading from the IMU (turtlebot3_core's
calcOdometry takes theta from the IMU's orientation; the wheels' difference
is not used). The encoders report each wheel's true travel times a fixed
per-wheel scale error (tyre radius differences), plus gaussian noise whose
variance grows with the distance that wheel rolled; the gyro, the true
rotation times a fixed scale error plus a fixed residual bias and angle
random walk. Both errors are independent of the step size. The odometry
pose therefore drifts away from the true pose as the real one does: in
distance with the metres rolled, in heading with time and turning.
"""

import math

import numpy as np

from labyrinth_sim.world import footprints_overlap

MAX_LINEAR = 0.22        # m/s
MAX_ANGULAR = 2.84       # rad/s
LINEAR_ACCEL = 2.5       # m/s^2
ANGULAR_ACCEL = 3.2      # rad/s^2
COMMAND_TIMEOUT = 0.5    # s
WHEEL_RADIUS = 0.033     # m
WHEEL_SEPARATION = 0.160  # m
MAX_SUBSTEP = 0.01       # s; moves at most 2.2 mm per collision check
CONTACT_BISECTIONS = 10  # resolves contact to 1/1024 of a substep


def clamp_command(value, limit):
    """A finite command within +-limit; NaN becomes 0."""
    value = float(value)
    if math.isnan(value):
        return 0.0
    return max(-limit, min(limit, value))


def approach(current, target, max_change):
    """Move current towards target by at most max_change."""
    return current + max(-max_change, min(max_change, target - current))


def wrap_angle(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def integrate_pose(pose, distance, rotation):
    """Pose after moving distance along an arc turning by rotation."""
    x, y, yaw = pose
    # Heading at the arc's midpoint gives the exact chord direction.
    mid = yaw + 0.5 * rotation
    if abs(rotation) > 1e-9:
        chord = distance * math.sin(0.5 * rotation) / (0.5 * rotation)
    else:
        chord = distance
    return (x + chord * math.cos(mid), y + chord * math.sin(mid), wrap_angle(yaw + rotation))


class OdometryDrift(object):
    """Errors of the encoders (distance) and of the IMU's gyro (heading).

    scale_std: standard deviation of each wheel's scale error (drawn once).
    noise_std: metres of noise per sqrt(metre) rolled, per wheel.
    gyro_scale_std: standard deviation of the gyro's scale error (drawn once).
    gyro_bias_std: standard deviation of the gyro's bias left after the
        firmware's start-up calibration, rad/s (drawn once).
    gyro_noise_std: angle random walk, rad per sqrt(second).
    The defaults: 0.5 % wheel scale and 2 mm/sqrt(m); the MPU-9250's noise
    density (0.01 deg/s/sqrt(Hz)) for the random walk and for the residual
    bias, and 1 % gyro scale error (the datasheet allows 3 %).
    """

    def __init__(self, scale_std=0.005, noise_std=0.002, seed=0, gyro_scale_std=0.01,
                 gyro_bias_std=1.75e-4, gyro_noise_std=1.75e-4):
        self.rng = np.random.RandomState(seed)
        self.left_scale = 1.0 + self.rng.normal(0.0, scale_std)
        self.right_scale = 1.0 + self.rng.normal(0.0, scale_std)
        self.noise_std = float(noise_std)
        self.gyro_scale = 1.0 + self.rng.normal(0.0, gyro_scale_std)
        self.gyro_bias = self.rng.normal(0.0, gyro_bias_std)
        self.gyro_noise_std = float(gyro_noise_std)

    @classmethod
    def perfect(cls):
        return cls(scale_std=0.0, noise_std=0.0, gyro_scale_std=0.0, gyro_bias_std=0.0, gyro_noise_std=0.0)

    def measure(self, left, right):
        """Encoder readings for true wheel travels left, right (metres)."""
        measured_left = left * self.left_scale
        measured_right = right * self.right_scale
        if self.noise_std > 0.0:
            measured_left += self.rng.normal(0.0, self.noise_std * math.sqrt(abs(left)))
            measured_right += self.rng.normal(0.0, self.noise_std * math.sqrt(abs(right)))
        return measured_left, measured_right

    def turn(self, rotation, dt):
        """The IMU's heading change for a true rotation (rad) during dt seconds."""
        measured = rotation * self.gyro_scale + self.gyro_bias * dt
        if self.gyro_noise_std > 0.0:
            measured += self.rng.normal(0.0, self.gyro_noise_std * math.sqrt(dt))
        return measured


class Robot(object):
    """A Burger in a World, advanced by ``step(dt)`` in simulation time.

    Attributes: ``pose`` (true x, y, yaw), ``linear``/``angular`` (true
    speeds), ``odom_pose`` and ``odom_twist`` (what odometry reports),
    ``time`` (seconds of simulation time), ``bumps`` (steps that bumped),
    ``slip`` (the share of the wheels' travel the robot does not make: wheels
    spinning on a smooth floor or against a wall).
    """

    def __init__(self, world, pose=None, drift=None, others=None):
        """others: a callable giving the other robots' true poses now (none without it)."""
        self.world = world
        self.others = others or (lambda: ())
        self.pose = tuple(world.start if pose is None else pose)
        if world.footprint_collides(*self.pose):
            raise ValueError("robot pose %r overlaps a wall" % (self.pose,))
        self.drift = OdometryDrift() if drift is None else drift
        self.linear = 0.0
        self.angular = 0.0
        self.odom_pose = (0.0, 0.0, 0.0)   # odom frame starts at the start pose
        self.odom_twist = (0.0, 0.0)
        self.time = 0.0
        self.bumps = 0
        self.slip = 0.0
        self._target = (0.0, 0.0)
        self._command_time = -math.inf

    def command(self, linear, angular):
        """Take a cmd_vel command (m/s, rad/s), valid for COMMAND_TIMEOUT."""
        self._target = (clamp_command(linear, MAX_LINEAR), clamp_command(angular, MAX_ANGULAR))
        self._command_time = self.time

    def step(self, dt):
        """Advance dt seconds; return True if the robot bumped into a wall."""
        if not dt > 0.0:
            return False
        bumped = False
        substeps = int(math.ceil(dt / MAX_SUBSTEP))
        h = dt / substeps
        odom_distance = odom_rotation = 0.0
        for _ in range(substeps):
            self.time += h
            target = self._target
            if self.time - self._command_time > COMMAND_TIMEOUT:
                target = (0.0, 0.0)
            self.linear = approach(self.linear, target[0], LINEAR_ACCEL * h)
            self.angular = approach(self.angular, target[1], ANGULAR_ACCEL * h)
            distance, rotation = self.linear * h, self.angular * h
            fraction = self._move(distance * (1.0 - self.slip), rotation)
            if fraction < 1.0:
                bumped = True
                self.linear = self.angular = 0.0
            # The wheels turned only as far as the robot moved.
            left, right = self.drift.measure(
                fraction * (distance - rotation * WHEEL_SEPARATION / 2.0),
                fraction * (distance + rotation * WHEEL_SEPARATION / 2.0))
            measured_distance = 0.5 * (left + right)
            measured_rotation = self.drift.turn(fraction * rotation, h)
            self.odom_pose = integrate_pose(self.odom_pose, measured_distance, measured_rotation)
            odom_distance += measured_distance
            odom_rotation += measured_rotation
        self.odom_twist = (odom_distance / dt, odom_rotation / dt)
        self.bumps += bumped
        return bumped

    def collides(self, pose, others=None):
        """Would the robot at pose overlap a wall or another robot (others: their poses, default now's)?"""
        others = self.others() if others is None else others
        return self.world.footprint_collides(*pose) or any(footprints_overlap(pose, other) for other in others)

    def _move(self, distance, rotation):
        """Move along the arc as far as the walls and the other robots allow; return the fraction done."""
        start = self.pose
        others = self.others()
        candidate = integrate_pose(start, distance, rotation)
        if not self.collides(candidate, others):
            self.pose = candidate
            return 1.0
        free, blocked = 0.0, 1.0
        for _ in range(CONTACT_BISECTIONS):
            middle = 0.5 * (free + blocked)
            if self.collides(integrate_pose(start, middle * distance, middle * rotation), others):
                blocked = middle
            else:
                free = middle
        self.pose = integrate_pose(start, free * distance, free * rotation)
        return free
