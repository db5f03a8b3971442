#!/usr/bin/env python3
"""Two robots in one simulator, through its ROS interface (team.test).

test_room.yaml with tb3_0 at (1.0, 1.5) facing +x and tb3_1 at (2.0, 1.5)
facing it: each robot's topics sit in its namespace with its frame prefix,
its LiDAR sees the wall behind the other robot, and driven head-on the two
stop at contact, each reporting bumps on its own sim/NAME/bump.
"""
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PointStamped, PoseStamped, Twist, Vector3
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

from labyrinth_sim.lidar import accuracy_bound
from labyrinth_sim.topic_recorder import Recorder
from labyrinth_sim.world import footprints_overlap
from current_pos.conversions import planar_from_pose

NAMES = ('tb3_0', 'tb3_1')
INNER_HIGH = 2.975   # the room's inner wall face at x = 3
MOUNT_BACK = 0.032   # base_scan behind base_footprint


class Team(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.truth = dict((n, Recorder('/sim/%s/true_pose' % n, PoseStamped)) for n in NAMES)
        cls.bump = dict((n, Recorder('/sim/%s/bump' % n, PointStamped)) for n in NAMES)
        cls.scan = dict((n, Recorder('/%s/scan' % n, LaserScan)) for n in NAMES)
        cls.odom = dict((n, Recorder('/%s/odom' % n, Odometry)) for n in NAMES)
        cls.cmd = dict((n, rospy.Publisher('/%s/cmd_vel' % n, Twist, queue_size=1)) for n in NAMES)
        cls.tf = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.tf)
        for name in NAMES:
            assert cls.truth[name].wait_for(lambda m: True, 30.0), 'no ground truth of %s' % name

    def test_1_each_robot_has_its_names_and_frames(self):
        for name in NAMES:
            scan = self.scan[name].wait_for(lambda m: True)
            odom = self.odom[name].wait_for(lambda m: True)
            self.assertEqual(scan.header.frame_id, name + '/base_scan')
            self.assertEqual((odom.header.frame_id, odom.child_frame_id), (name + '/odom', name + '/base_footprint'))
            for parent, child in (('odom', 'base_footprint'), ('base_footprint', 'base_scan'),
                                  ('base_footprint', 'raspicam')):
                self.tf.lookup_transform(name + '/' + parent, name + '/' + child, rospy.Time(0), rospy.Duration(10.0))

    def test_1_the_lidar_sees_the_wall_behind_the_other_robot(self):
        scan = self.scan['tb3_0'].wait_for(lambda m: True)
        x = planar_from_pose(self.truth['tb3_0'].wait_for(lambda m: True).pose)[0]
        expected = INNER_HIGH - (x - MOUNT_BACK)   # the other robot stands 1 m ahead, half way
        self.assertAlmostEqual(scan.ranges[0], expected, delta=float(accuracy_bound(np.array([expected]))[0]) + 1e-3)

    def test_2_head_on_robots_stop_at_contact(self):
        rate = rospy.Rate(20.0)
        end = rospy.Time.now() + rospy.Duration(6.0)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            for publisher in self.cmd.values():
                publisher.publish(Twist(linear=Vector3(x=0.2)))
            rate.sleep()
        for name in NAMES:
            self.assertTrue(self.bump[name].messages, '%s reported no bump' % name)
        a, b = (planar_from_pose(self.truth[n].wait_for(lambda m: True).pose) for n in NAMES)
        self.assertFalse(footprints_overlap(a, b), 'the robots overlap: %s %s' % (a, b))
        self.assertAlmostEqual(b[0] - a[0], 0.076, delta=0.01)


if __name__ == '__main__':
    rospy.init_node('check_team')
    rostest.rosrun('labyrinth_sim', 'team', Team)
