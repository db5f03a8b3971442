#!/usr/bin/env python3
"""Replays a bag of /odom + tf with rosbag play and checks every PoseTF.

The bag holds odometry at 30 Hz along a curved path, tf odom -> base_footprint
at the same stamps, and tf map -> odom from 1 s on, with a jump (a SLAM
correction) at 5 s. Every PoseTF must equal map_T_odom(t) * odom_T_base(t) to
1 mm and 0.001 rad, and the jump must show in the first message after it.
"""
import math
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import rosbag
import rospy
import rostest
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry
from tf2_msgs.msg import TFMessage

from current_pos.msg import PoseTF
from grid_navigation.planar import compose, normalize_angle, quaternion_from_yaw

START = 1000.0          # bag start time, s (non-zero, like a real clock)
DURATION = 10.0         # s
RATE = 30.0             # Hz, odometry rate of the TurtleBot3
MAP_FROM = 1.0          # s after START: first map -> odom
JUMP_AT = 5.0           # s after START: map -> odom jumps
MAP_TO_ODOM_BEFORE = (0.50, -0.30, 0.40)
MAP_TO_ODOM_AFTER = (0.62, -0.21, 0.47)


def odom_to_base(t):
    return (0.1 * t, 0.2 * math.sin(0.5 * t), normalize_angle(0.3 * t))


def map_to_odom(t):
    return MAP_TO_ODOM_BEFORE if t < JUMP_AT else MAP_TO_ODOM_AFTER


def transform(stamp, parent, child, pose):
    msg = TransformStamped()
    msg.header.stamp, msg.header.frame_id, msg.child_frame_id = stamp, parent, child
    msg.transform.translation.x, msg.transform.translation.y = pose[0], pose[1]
    r = msg.transform.rotation
    r.x, r.y, r.z, r.w = quaternion_from_yaw(pose[2])
    return msg


def odometry(stamp, pose):
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id, msg.child_frame_id = stamp, 'odom', 'base_footprint'
    msg.pose.pose.position.x, msg.pose.pose.position.y = pose[0], pose[1]
    q = msg.pose.pose.orientation
    q.x, q.y, q.z, q.w = quaternion_from_yaw(pose[2])
    return msg


def write_bag(path):
    with rosbag.Bag(path, 'w') as bag:
        for i in range(int(DURATION * RATE)):
            t = i / RATE
            stamp = rospy.Time.from_sec(START + t)
            transforms = [transform(stamp, 'odom', 'base_footprint', odom_to_base(t))]
            if t >= MAP_FROM:
                transforms.append(transform(stamp, 'map', 'odom', map_to_odom(t)))
            # tf goes first, as the robot's drivers publish it before odometry.
            bag.write('/tf', TFMessage(transforms), stamp)
            bag.write('/odom', odometry(stamp, odom_to_base(t)), stamp + rospy.Duration(0.001))


class BagReplay(unittest.TestCase):
    def setUp(self):
        self.received = []
        self.lock = threading.Lock()
        rospy.Subscriber('pose_tf', PoseTF, self.on_pose, queue_size=1000)
        self.workdir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.workdir)

    def on_pose(self, msg):
        with self.lock:
            self.received.append(msg)

    def test_every_pose_matches_the_trajectory(self):
        bag_path = os.path.join(self.workdir, 'odom_tf.bag')
        write_bag(bag_path)
        rospy.wait_for_service('/robot2map_conversion/get_loggers', timeout=30)
        subprocess.check_call(['rosbag', 'play', '--clock', '--quiet', bag_path])
        time.sleep(1.0)  # wall time: the sim clock stopped with the bag; let callbacks drain

        with self.lock:
            received = list(self.received)
        expected_count = int((DURATION - MAP_FROM) * RATE)
        self.assertGreaterEqual(len(received), 0.95 * expected_count,
                                'only %d of %d poses published' % (len(received), expected_count))
        for msg in received:
            t = msg.header.stamp.to_sec() - START
            # Odometry that arrives with the first map -> odom may use it; nothing earlier can.
            self.assertGreaterEqual(t, MAP_FROM - 1.0 / RATE - 1e-6, 'published before any map -> odom')
            self.assertEqual(msg.header.frame_id, 'map')
            x, y, yaw = compose(map_to_odom(t), odom_to_base(t))
            where = 'at t=%.3f' % t
            self.assertAlmostEqual(msg.mapPose.x, x, delta=1e-3, msg=where)
            self.assertAlmostEqual(msg.mapPose.y, y, delta=1e-3, msg=where)
            self.assertLess(abs(normalize_angle(msg.mapPose.angle - yaw)), 1e-3, where)
            ox, oy, _ = odom_to_base(t)
            self.assertAlmostEqual(msg.originalPose.position.x, ox, delta=1e-9, msg=where)
            self.assertAlmostEqual(msg.originalPose.position.y, oy, delta=1e-9, msg=where)

        first_after_jump = min((m for m in received if m.header.stamp.to_sec() - START >= JUMP_AT),
                               key=lambda m: m.header.stamp)
        self.assertLess(first_after_jump.header.stamp.to_sec() - START, JUMP_AT + 1.0 / RATE + 1e-6,
                        'the first message after the jump is missing')
        jumped = compose(MAP_TO_ODOM_AFTER, odom_to_base(first_after_jump.header.stamp.to_sec() - START))
        self.assertAlmostEqual(first_after_jump.mapPose.x, jumped[0], delta=1e-3)
        self.assertAlmostEqual(first_after_jump.mapPose.y, jumped[1], delta=1e-3)


if __name__ == '__main__':
    rospy.init_node('check_bag_replay')
    rostest.rosrun('current_pos', 'bag_replay', BagReplay)
