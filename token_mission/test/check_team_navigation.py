#!/usr/bin/env python3
"""Two robots, each with its own amcl and move_base in its namespace, on one map (team_navigation.test).

Sends each robot's move_base (``/NAME/move_base``) the goal ``~goals`` gives
it (map frame, which is the simulator's world on a map_server world) and
checks that both goals succeed with the true robot there, without a bump:
the namespaced scans, odometry, frames and cmd_vel of labyrinth_sim's team
reach the right navigation stack.
"""
import math
import unittest

import actionlib
import rospy
import rostest
from geometry_msgs.msg import PointStamped, PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

from current_pos.conversions import planar_from_pose
from labyrinth_sim.topic_recorder import Recorder

GOAL_TIME = 150.0   # sim s for both goals
ON_GOAL = 0.06      # m, true base_footprint from the goal


class TeamNavigation(unittest.TestCase):
    def test_each_robot_reaches_its_goal(self):
        goals = rospy.get_param("~goals")
        truth = dict((name, Recorder("/sim/%s/true_pose" % name, PoseStamped)) for name in goals)
        bumps = dict((name, Recorder("/sim/%s/bump" % name, PointStamped)) for name in goals)
        clients = {}
        for name, (x, y) in sorted(goals.items()):
            client = actionlib.SimpleActionClient("/%s/move_base" % name, MoveBaseAction)
            self.assertTrue(client.wait_for_server(rospy.Duration(60.0)), "no move_base of %s" % name)
            goal = MoveBaseGoal()
            goal.target_pose.header.frame_id, goal.target_pose.header.stamp = "map", rospy.Time.now()
            goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = x, y
            goal.target_pose.pose.orientation.w = 1.0
            client.send_goal(goal)
            clients[name] = client
        for name, client in clients.items():
            self.assertTrue(client.wait_for_result(rospy.Duration(GOAL_TIME)), "%s: no result" % name)
            self.assertEqual(client.get_state(), actionlib.GoalStatus.SUCCEEDED, name)
            x, y, _ = planar_from_pose(truth[name].wait_for(lambda m: True).pose)
            off = math.hypot(x - goals[name][0], y - goals[name][1])
            print("%s: at (%.3f, %.3f), %.3f m from its goal, %d bump messages" % (name, x, y, off,
                                                                                  len(bumps[name].messages)))
            self.assertLess(off, ON_GOAL, name)
            self.assertEqual(bumps[name].messages, [], name)


if __name__ == "__main__":
    rospy.init_node("check_team_navigation")
    rostest.rosrun("token_mission", "team_navigation", TeamNavigation)
