#!/usr/bin/env python3
"""Runs phase 1 in the simulator with the recorder and checks issue 5's acceptance for one world.

~world, ~num_tokens, ~speed, ~timeout (sim s), ~output_dir, ~faults (the
simulator's, labyrinth_sim.faults). The run goes on a private ROS master
(token_mission.sim_run); this node only judges it, from the recording and the
token file, with the report's own figures (the report is left in ~output_dir
for a person to look at). While a fault blinds the LiDAR, the robot must
stand still from BLIND_REACTION s after the fault's start to its end.
"""
import math
import os
import unittest

import rospkg
import rospy
import rostest

from labyrinth_sim.faults import parse_faults
from token_mission.recording import read_recording
from token_mission.report import make_report
from token_mission.sim_run import RECORDING, run_phase1

ERROR_MEDIAN = 0.03  # m, issue 5's acceptance
ERROR_MAX = 0.08
BLIND_KINDS = ('lidar_silent', 'lidar_zero')
# s from a blinding fault's start until the robot stands: the input watch's scan timeout (1 s),
# one control step and the Burger's braking.
BLIND_REACTION = 1.5
STANDSTILL = 0.01   # m the robot may creep while it stands blind (the trajectory is sampled at 5 Hz)


def travel_between(trajectory, start, end):
    """Distance the true pose covered between sim times start and end."""
    poses = [(x, y) for t, x, y, _ in trajectory if start <= t <= end]
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(poses, poses[1:]))


class Phase1Acceptance(unittest.TestCase):
    def test_phase1_finds_every_token_accurately_and_stops(self):
        world = rospy.get_param('~world')
        output_dir = rospy.get_param('~output_dir')
        faults = rospy.get_param('~faults', [])
        result = run_phase1(world, rospy.get_param('~num_tokens'), output_dir, rospy.get_param('~speed', 8.0),
                            rospy.get_param('~timeout', 600.0), faults=faults)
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
        trajectory = read_recording(os.path.join(output_dir, RECORDING))['phase1'].trajectory
        for fault in parse_faults(faults, 0.0):
            if fault.kind in BLIND_KINDS:
                crept = travel_between(trajectory, fault.start + BLIND_REACTION, fault.end)
                rospy.loginfo('phase1 %s: moved %.3f m while blind (%s)', world, crept, fault.describe())
                self.assertLess(crept, STANDSTILL, 'the robot drove blind during %s' % fault.describe())


if __name__ == '__main__':
    rospy.init_node('check_phase1')
    rostest.rosrun('token_mission', 'phase1_acceptance', Phase1Acceptance)
