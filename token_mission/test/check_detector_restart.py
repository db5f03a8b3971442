#!/usr/bin/env python3
"""Rostest: token_detector killed in phase 1 after its first token and started again takes over.

The launch file runs the simulator, gmapping and current_pos; this node starts
token_detector itself (its parameter file, ~num_tokens, a temporary output
folder), kills it once it has registered its first token and starts it again.
Checks: the second detector starts searching at once (its latched ~phase;
its first log lines go out before anyone listens to it), the phase ends with
every true token registered once within ERROR_MAX in the map frame, and the
token file holds the first detector's token as it was.
"""
import os
import shutil
import sys
import tempfile
import unittest

import rosparam
import rospkg
import rospy
import rostest
from rosgraph_msgs.msg import Log
from std_msgs.msg import String

import roslaunch
from labyrinth_sim.world_loaders import resolve_world
from map_files.token_file import read_tokens
from token_mission.evaluation import Point, score_tokens, to_map_frame

TIME_LIMIT = 600.0   # sim s for phase 1
ERROR_MAX = 0.08     # m, issue 5's acceptance


class DetectorRestart(unittest.TestCase):
    def setUp(self):
        self.world = rospy.get_param("~world")
        self.num_tokens = rospy.get_param("~num_tokens")
        self.output = tempfile.mkdtemp(prefix="detector_restart_")
        self.launch = roslaunch.scriptapi.ROSLaunch()
        self.launch.start()
        self.logs, self.phases = [], []
        rospy.Subscriber("/rosout", Log, lambda m: m.name == "/token_detector" and self.logs.append(m.msg),
                         queue_size=100)
        rospy.Subscriber("/token_detector/phase", String, lambda m: self.phases.append(m.data), queue_size=10)

    def tearDown(self):
        self.launch.stop()
        shutil.rmtree(self.output, ignore_errors=True)

    def start_detector(self):
        share = rospkg.RosPack().get_path("token_detector")
        for params, namespace in rosparam.load_file(os.path.join(share, "param", "token_detector.yaml"),
                                                    default_namespace="/token_detector"):
            rosparam.upload_params(namespace, params)
        for name, value in (("num_tokens", self.num_tokens), ("output_dir", self.output),
                            ("shutdown_when_finished", True)):
            rospy.set_param("/token_detector/" + name, value)
        return self.launch.launch(roslaunch.core.Node("token_detector", "token_detector", name="token_detector",
                                                      output="screen"))

    def wait_for(self, text, deadline):
        while not any(text in line for line in self.logs) and rospy.get_time() < deadline:
            rospy.sleep(0.2)
        return any(text in line for line in self.logs)

    def test_a_restarted_detector_takes_over(self):
        deadline = rospy.get_time() + TIME_LIMIT
        detector = self.start_detector()
        self.assertTrue(self.wait_for("token 0 at", deadline), "no first token")
        detector.stop()
        token_file = os.path.join(self.output, "token_positions.json")
        before = read_tokens(token_file)
        rospy.sleep(2.0)
        seen = len(self.phases)
        self.start_detector()
        self.assertTrue(self.wait_for("all %d tokens found" % self.num_tokens, deadline), "phase 1 did not end")
        print("phases: %s before the restart, %s after" % (self.phases[:seen], self.phases[seen:]))
        self.assertEqual(self.phases[seen:seen + 1], ["searching"], "the new detector did not take over")
        after = read_tokens(token_file)
        self.assertEqual(after[:len(before)], before, "the tokens of the first detector changed")
        found = [Point(t.name, t.x, t.y) for t in after]
        world = resolve_world(self.world, os.path.join(rospkg.RosPack().get_path("labyrinth_sim"), "worlds"))
        true = to_map_frame(world.start, [Point(t.name, t.x, t.y) for t in world.tokens])
        score = score_tokens(found, true).as_dict()
        print("after the restart: %s" % score)
        self.assertEqual(score["missed"], [], "true tokens not found")
        self.assertEqual(score["duplicate_names"], [], "tokens registered twice")
        self.assertEqual(score["false_names"], [], "false tokens")
        self.assertLessEqual(score["error_max"], ERROR_MAX)


if __name__ == "__main__":
    rospy.init_node("check_detector_restart")
    rostest.rosrun("token_mission", "detector_restart", DetectorRestart, sys.argv)
