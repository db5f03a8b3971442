#!/usr/bin/env python3
"""Runs phase 1 in the simulator with the recorder and checks issue 5's acceptance for one world.

~world, ~num_tokens, ~speed, ~timeout (sim s), ~output_dir. The run goes on a
private ROS master (token_mission.sim_run); this node only judges it, from the
recording and the token file, with the report's own figures (the report is
left in ~output_dir for a person to look at).
"""
import os
import unittest

import rospkg
import rospy
import rostest

from token_mission.report import make_report
from token_mission.sim_run import run_phase1

ERROR_MEDIAN = 0.03  # m, issue 5's acceptance
ERROR_MAX = 0.08


class Phase1Acceptance(unittest.TestCase):
    def test_phase1_finds_every_token_accurately_and_stops(self):
        world = rospy.get_param('~world')
        output_dir = rospy.get_param('~output_dir')
        result = run_phase1(world, rospy.get_param('~num_tokens'), output_dir, rospy.get_param('~speed', 8.0),
                            rospy.get_param('~timeout', 600.0))
        self.assertTrue(result.stopped_by_itself, 'phase 1 did not stop by itself; log %s' % result.log_path)
        self.assertEqual(result.returncode, 0, 'roslaunch failed; log %s' % result.log_path)
        worlds_dir = os.path.join(rospkg.RosPack().get_path('labyrinth_sim'), 'worlds')
        m = make_report(output_dir, worlds_dir, world)['phase1']
        rospy.loginfo('phase1 %s: %d/%d found, %d duplicates, %d false, error median %s max %s, %d bumps, '
                      'report %s', world, m['tokens_found'], m['tokens_true'], m['duplicates'], m['false_tokens'],
                      m['error_median'], m['error_max'], m['bumps'], os.path.join(output_dir, 'report.png'))
        self.assertEqual(m['tokens_true'], rospy.get_param('~num_tokens'))
        self.assertEqual(m['missed'], [], 'true tokens not found')
        self.assertEqual(m['duplicate_names'], [], 'duplicate tokens registered')
        self.assertEqual(m['false_names'], [], 'false tokens registered')
        self.assertLessEqual(m['error_median'], ERROR_MEDIAN, 'position error median %.1f cm > %.0f cm'
                             % (100 * m['error_median'], 100 * ERROR_MEDIAN))
        self.assertLessEqual(m['error_max'], ERROR_MAX, 'position error max %.1f cm > %.0f cm'
                             % (100 * m['error_max'], 100 * ERROR_MAX))
        self.assertEqual(m['bumps'], 0, 'the robot touched a wall')


if __name__ == '__main__':
    rospy.init_node('check_phase1')
    rostest.rosrun('token_mission', 'phase1_acceptance', Phase1Acceptance)
