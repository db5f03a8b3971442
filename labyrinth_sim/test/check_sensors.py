#!/usr/bin/env python3
"""The simulator's sensors against the truth, through its ROS interface.

Runs in test_room.yaml: a 3 x 3 m room (inner wall faces at 0.025 and 2.975 m)
with a 2 cm token at (2.2, 1.5) and a 10 cm token at (0.8, 1.5).
"""
import math
import unittest

import cv2
import numpy as np
import rospy
import rostest
from geometry_msgs.msg import PointStamped, Pose2D, PoseStamped, Twist, Vector3
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CompressedImage, LaserScan

from grid_navigation.planar import normalize_angle, yaw_from_quaternion
from labyrinth_sim.lidar import MOUNT_X, accuracy_bound
from labyrinth_sim.pixy import PixyModel
from labyrinth_sim.topic_recorder import Recorder
from pixy_msgs.msg import PixyData
from token_detector.raspicam_detector import shipped_grid

TOKEN = (2.2, 1.5)
TOKEN_SIZE = 0.02  # small, so its projected centroid is its centre's projection to < 1 px
BIG_TOKEN = (0.8, 1.5)  # 10 cm: seen from the grid points on the image border
COMMAND_RATE = 20.0     # Hz of the test's /cmd_vel
INNER_LOW, INNER_HIGH = 0.025, 2.975  # inner wall faces of the room


def planar(pose):
    q = pose.orientation
    return (pose.position.x, pose.position.y, yaw_from_quaternion(q.x, q.y, q.z, q.w))


def red_blob(jpeg):
    """Centroid (u, v) of the red pixels and whether they touch the left/right, top/bottom border."""
    image = cv2.imdecode(np.frombuffer(jpeg, np.uint8), cv2.IMREAD_COLOR)
    hsv = cv2.cvtColor(image, cv2.COLOR_BGR2HSV)
    mask = cv2.inRange(hsv, (0, 100, 100), (10, 255, 255)) | cv2.inRange(hsv, (170, 100, 100), (180, 255, 255))
    v, u = np.nonzero(mask)
    if not len(u):
        return None
    height, width = mask.shape
    return (u.mean(), v.mean()), (u.min() == 0 or u.max() == width - 1, v.min() == 0 or v.max() == height - 1)


class Sensors(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.truth = Recorder('/sim/true_pose', PoseStamped)
        cls.odom = Recorder('/odom', Odometry)
        cls.scan = Recorder('/scan', LaserScan)
        cls.image = Recorder('/raspicam_node/image/compressed', CompressedImage)
        cls.pixy = Recorder('/my_pixy/block_data', PixyData)
        cls.bump = Recorder('/sim/bump', PointStamped)
        cls.teleport_pub = rospy.Publisher('/sim/teleport', Pose2D, queue_size=1, latch=True)
        cls.cmd_pub = rospy.Publisher('/cmd_vel', Twist, queue_size=1)
        assert cls.truth.wait_for(lambda m: True, 30.0), 'the simulator publishes no ground truth'

    def teleport(self, x, y, yaw):
        """Move the robot; return the first truth message at the new pose."""
        self.teleport_pub.publish(Pose2D(x=x, y=y, theta=yaw))
        at_pose = self.truth.wait_for(lambda m: abs(m.pose.position.x - x) < 1e-6 and abs(m.pose.position.y - y) < 1e-6)
        self.assertIsNotNone(at_pose, 'teleport to (%.3f, %.3f) did not happen' % (x, y))
        return at_pose

    def after(self, recorder, stamp):
        msg = recorder.wait_for(lambda m: m.header.stamp > stamp)
        self.assertIsNotNone(msg, 'no %s after %.2f' % (type(recorder).__name__, stamp.to_sec()))
        return msg

    def drive(self, linear, angular, duration):
        """Publish a command at 20 Hz sim time for duration sim seconds; return the sim
        seconds from the first command to one period after the last (when the next one is due)."""
        rate = rospy.Rate(COMMAND_RATE)
        first = rospy.Time.now()
        end = first + rospy.Duration(duration)
        last = first
        while rospy.Time.now() < end and not rospy.is_shutdown():
            last = rospy.Time.now()
            self.cmd_pub.publish(Twist(linear=Vector3(x=linear), angular=Vector3(z=angular)))
            rate.sleep()
        return (last - first).to_sec() + 1.0 / COMMAND_RATE

    def test_scan_ranges_match_the_walls(self):
        for x, y, yaw in [(0.5, 0.5, 0.0), (1.2, 2.1, 0.7), (2.4, 0.8, -2.0)]:
            stamp = self.teleport(x, y, yaw).header.stamp
            scan = self.after(self.scan, stamp)
            self.assertEqual(len(scan.ranges), 360)
            self.assertEqual(scan.header.frame_id, 'base_scan')
            sx, sy = x + MOUNT_X * math.cos(yaw), y + MOUNT_X * math.sin(yaw)
            for i, measured in enumerate(scan.ranges):
                a = yaw + scan.angle_min + i * scan.angle_increment
                c, s = math.cos(a), math.sin(a)
                # Distance to the first inner face the beam meets.
                candidates = [(INNER_HIGH - sx) / c if c > 1e-9 else math.inf,
                              (INNER_LOW - sx) / c if c < -1e-9 else math.inf,
                              (INNER_HIGH - sy) / s if s > 1e-9 else math.inf,
                              (INNER_LOW - sy) / s if s < -1e-9 else math.inf]
                expected = min(candidates)
                bound = float(accuracy_bound(np.array([expected]))[0])
                if expected - bound > scan.range_max:
                    self.assertEqual(measured, 0.0, 'beam %d beyond range should read 0.0' % i)
                    continue
                if measured == 0.0 and expected + bound > scan.range_max:
                    continue  # noise carried a beam near the range limit past it: no return
                self.assertLessEqual(abs(measured - expected), bound + 1e-3,
                                     'beam %d at (%.2f, %.2f, %.2f): %.3f vs %.3f' % (i, x, y, yaw, measured, expected))

    def test_token_at_each_calibration_point_appears_at_its_pixel(self):
        grid_csv = shipped_grid()
        grid = np.loadtxt(grid_csv, delimiter=',', skiprows=1)
        errors = []
        for u, v, gx, gy in grid:
            on_border = u in (0, 410) or v in (0, 308)
            # Look along +x at the small token, along -x at the big one: the other stays behind.
            (tx, ty), yaw = (BIG_TOKEN, math.pi) if on_border else (TOKEN, 0.0)
            c, s = math.cos(yaw), math.sin(yaw)
            # Robot placed so that the token lies at (gx, gy) in the robot frame.
            x, y = tx - (c * gx - s * gy), ty - (s * gx + c * gy)
            stamp = self.teleport(x, y, yaw).header.stamp
            blob = red_blob(self.after(self.image, stamp).data)
            self.assertIsNotNone(blob, 'token at grid point (%.3f, %.3f) not seen' % (gx, gy))
            (cu, cv), (cut_u, cut_v) = blob
            # A blob cut by the image border has its centroid pulled inwards across that
            # border; only the coordinate along the border is still a measurement.
            errors.append(math.hypot(0.0 if cut_u else cu - u, 0.0 if cut_v else cv - v))
        rospy.loginfo('grid token pixel error: median %.2f px, max %.2f px', np.median(errors), max(errors))
        self.assertLessEqual(max(errors), 3.0)

    def test_pixy_sees_the_token_exactly_while_it_is_under_it(self):
        model = PixyModel()
        # Drive slowly along +x across the token, from 30 cm before it to 30 cm past it.
        start = self.teleport(TOKEN[0] - 0.3 - model.forward, TOKEN[1], 0.0).header.stamp
        first_message = len(self.pixy.messages)
        self.drive(0.05, 0.0, 12.0)
        truths = [m for m in self.truth.messages if m.header.stamp >= start]
        times = np.array([m.header.stamp.to_sec() for m in truths])
        view_x = np.array([m.pose.position.x for m in truths]) + model.forward
        reach = TOKEN_SIZE / 2 + model.half_along  # view centre to token centre when they touch
        messages = self.pixy.messages[first_message:]
        with_blocks = [m for m in messages if m.blocks]

        for msg in with_blocks:
            offset = abs(np.interp(msg.header.stamp.to_sec(), times, view_x) - TOKEN[0])
            self.assertLess(offset, reach + 0.005, 'pixy block while no token was under it')
        under = times[np.abs(view_x - TOKEN[0]) < reach - 0.005]
        self.assertGreater(len(under), 20, 'the robot never drove over the token')
        seen = [m for m in with_blocks if under[0] <= m.header.stamp.to_sec() <= under[-1]]
        expected = (under[-1] - under[0]) * 50.0
        # The driver's quirk: about one message in three is empty even over a token.
        self.assertGreater(len(seen), 0.45 * expected)
        self.assertLess(len(seen), 0.85 * expected)
        self.assertTrue(all(m.header.stamp.is_zero() for m in messages if not m.blocks),
                        'an empty pixy message carries a stamp')

    def test_odometry_follows_commands_within_the_drift_model(self):
        first = self.teleport(0.6, 1.5, 0.0)
        odom_start = self.after(self.odom, first.header.stamp)
        commanded = self.drive(0.2, 0.0, 5.0)
        self.drive(0.0, 1.0, 2.0)
        self.drive(0.0, 0.0, 1.0)
        last_truth = self.truth.messages[-1]
        odom_end = self.after(self.odom, last_truth.header.stamp)
        true_end = planar(self.after(self.truth, odom_end.header.stamp - rospy.Duration(0.001)).pose)
        driven = math.hypot(true_end[0] - 0.6, true_end[1] - 1.5)
        # Accelerating to 0.2 m/s and braking (2.5 m/s^2) cost 8 mm each way at most.
        self.assertAlmostEqual(driven, 0.2 * commanded, delta=0.01,
                               msg='the robot did not follow %.2f s at 0.2 m/s' % commanded)
        o0, o1 = planar(odom_start.pose.pose), planar(odom_end.pose.pose)
        odom_driven = math.hypot(o1[0] - o0[0], o1[1] - o0[1])
        turned_truth = normalize_angle(true_end[2] - 0.0)
        turned_odom = normalize_angle(o1[2] - o0[2])
        # Drift model: 0.5 % wheel scale errors plus noise; a few mm and a degree or two here.
        self.assertLess(abs(odom_driven - driven), 0.03)
        self.assertLess(abs(turned_odom - turned_truth), math.radians(5))
        self.assertGreater(abs(turned_truth), 1.5, 'the robot did not turn')

    def test_driving_into_a_wall_never_crosses_it(self):
        bumps_before = len(self.bump.messages)
        for x, y, yaw in [(2.5, 1.5, 0.0), (1.5, 0.5, -1.2), (0.5, 2.5, 2.4)]:
            self.teleport(x, y, yaw)
            self.drive(0.22, 0.0, 5.0)
            for truth in self.truth.messages[-150:]:
                # The Burger's body ends 3.8 cm ahead of base_footprint (labyrinth_sim.world).
                px, py, _ = planar(truth.pose)
                self.assertTrue(INNER_LOW + 0.035 < px < INNER_HIGH - 0.035 and INNER_LOW + 0.035 < py < INNER_HIGH - 0.035,
                                'base_footprint at (%.3f, %.3f) is inside a wall' % (px, py))
        self.assertGreaterEqual(len(self.bump.messages) - bumps_before, 3, 'wall contact was not reported')

    def test_nan_and_huge_commands_are_clamped(self):
        start = self.teleport(1.5, 1.5, 0.0).header.stamp
        self.cmd_pub.publish(Twist(linear=Vector3(x=float('nan')), angular=Vector3(z=1e9)))
        self.drive(1e9, float('nan'), 1.0)
        self.drive(0.0, 1e9, 1.0)
        truths = [m for m in self.truth.messages if m.header.stamp > start]
        for msg in self.odom.messages[-60:]:
            self.assertTrue(all(math.isfinite(v) for v in planar(msg.pose.pose)))
        # True speeds between ground-truth samples (exact motion; odometry carries wheel noise).
        speeds, turn_rates = [], []
        for a, b in zip(truths, truths[1:]):
            dt = (b.header.stamp - a.header.stamp).to_sec()
            (ax, ay, ayaw), (bx, by, byaw) = planar(a.pose), planar(b.pose)
            speeds.append(math.hypot(bx - ax, by - ay) / dt)
            turn_rates.append(abs(normalize_angle(byaw - ayaw)) / dt)
        self.assertLessEqual(max(speeds), 0.22 + 1e-6)
        self.assertLessEqual(max(turn_rates), 2.84 + 1e-6)
        self.assertGreater(max(speeds), 0.2, 'a huge forward command did not drive at full speed')
        self.assertGreater(max(turn_rates), 2.7, 'a huge turn command did not turn at full rate')


if __name__ == '__main__':
    rospy.init_node('check_sensors')
    rostest.rosrun('labyrinth_sim', 'sensors', Sensors)
