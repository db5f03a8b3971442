#!/usr/bin/env python3
"""Rostest: phase 2 from a random kidnapped start, judged by the simulator's truth.

Teleports the robot, then starts scheduler_server (on a temporary copy of
the token file) and the inspector. Kills the nodes ``~restart`` names
(space-separated: scheduler_server, inspector, amcl, move_base, pathfinder) after the
second visited token, once the inspector drives to the next, and starts
them again as roslaunch's respawn would: the same node under the same name,
its parameters still on the server (a restarted inspector localizes anew;
amcl starts from the pose it last saved there). Checks: the localized estimate within
5 cm of the truth, every token reported visited exactly once with the true
robot standing on it, Finished logged, no bump, no error logged by the
inspector. ``~seed`` picks the start pose (-1: a new one every run; the
seed is printed to repeat a failure), unless ``~start`` gives it ([x, y,
yaw] in the world). With ``~max_press`` (s), wall contacts are allowed as long
as none lasts longer (a start wedged against a wall), else none is. With
``~localize_for`` (s) only the start of the localization is judged: in that
time no press longer than ``~max_press`` and the robot away from its start.
``~restart`` none kills nothing. ``~blocked`` names tokens a wall the map
lacks shuts off (with ``~give_up_time`` for the inspector): those must be
given up, the others visited, and the inspector must stop without Finished,
saying which it could not reach.
"""
import math
import os
import random
import shutil
import sys
import tempfile
import unittest

import numpy as np
import rosparam
import rospkg
import rospy
import rostest
from geometry_msgs.msg import PointStamped, Pose2D, PoseStamped
from rosgraph_msgs.msg import Log

import roslaunch
import rosnode
from current_pos.conversions import planar_from_pose
from labyrinth_sim.world_loaders import load_world
from map_files.token_file import read_tokens
from token_mission import sim_runs
from token_mission.evaluation import longest_press

TIME_LIMIT = 400.0          # sim s for the whole phase
LEFT_START = 0.3            # m from its start the robot must get while it localizes
RESTART_AFTER = 2           # visited tokens before the node is killed
RESTART_DELAY = 3.0         # s on the way to the next token before the kill
POSITION_TOLERANCE = 0.05   # m, localized estimate vs truth


class Phase2(unittest.TestCase):
    def setUp(self):
        self.map = rospy.get_param("~map")
        self.tokens = rospy.get_param("~tokens")
        seed = rospy.get_param("~seed", -1)
        self.seed = seed if seed >= 0 else random.randrange(1 << 30)
        self.workdir = tempfile.mkdtemp(prefix="phase2_")
        self.token_copy = os.path.join(self.workdir, "token_positions.json")
        shutil.copyfile(self.tokens, self.token_copy)
        self.launch = roslaunch.scriptapi.ROSLaunch()
        self.launch.start()

    def tearDown(self):
        self.launch.stop()
        shutil.rmtree(self.workdir, ignore_errors=True)

    def start_scheduler(self):
        rospy.set_param("/scheduler_server/token_file", self.token_copy)
        return self.launch.launch(roslaunch.core.Node("token_inspector", "scheduler_server",
                                                      name="scheduler_server", output="screen"))

    def start_inspector(self):
        share = rospkg.RosPack().get_path("token_inspector")
        for params, namespace in rosparam.load_file(os.path.join(share, "param", "inspector.yaml"),
                                                    default_namespace="/inspector"):
            rosparam.upload_params(namespace, params)
        rospy.set_param("/inspector/shutdown_when_finished", True)
        if rospy.has_param("~give_up_time"):
            rospy.set_param("/inspector/give_up_time", rospy.get_param("~give_up_time"))
        return self.launch.launch(roslaunch.core.Node("token_inspector", "inspector", name="inspector",
                                                      output="screen"))

    def start_node(self, package, name):
        return self.launch.launch(roslaunch.core.Node(package, name, name=name, output="screen"))

    def test_phase2(self):
        world = load_world(self.map, tokens_path=self.tokens)
        distances = sim_runs.map_distances(self.map, self.tokens)
        start = tuple(rospy.get_param("~start", ())) or sim_runs.random_start(
            world, sim_runs.reaches_all(distances), np.random.default_rng(self.seed))
        print("start seed %d: pose (%.3f, %.3f, %.3f)" % ((self.seed,) + start))
        record = sim_runs.RunRecord()
        rospy.Subscriber("/sim/true_pose", PoseStamped,
                         lambda m: record.add_truth(m.header.stamp.to_sec(), planar_from_pose(m.pose)))
        rospy.Subscriber("/rosout", Log, lambda m: m.name == "/inspector" and record.add_log(
            m.header.stamp.to_sec(), m.msg), queue_size=100)
        errors = []
        rospy.Subscriber("/rosout", Log, lambda m: m.name == "/inspector" and m.level >= Log.ERROR
                         and errors.append(m.msg), queue_size=100)

        contacts = []

        def bumped(msg):
            record.bumps += 1
            contacts.append(msg.header.stamp.to_sec())
        rospy.Subscriber("/sim/bump", PointStamped, bumped)

        teleport = rospy.Publisher("/sim/teleport", Pose2D, queue_size=1, latch=True)
        while teleport.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        teleport.publish(Pose2D(x=start[0], y=start[1], theta=start[2]))
        deadline = rospy.get_time() + 30.0
        while rospy.get_time() < deadline and not (
                record.truth and abs(record.truth[-1][1][0] - start[0]) < 0.01
                and abs(record.truth[-1][1][1] - start[1]) < 0.01):
            rospy.sleep(0.05)
        record.bumps = 0   # contacts before the teleport are not the mission's
        del contacts[:]

        starts = {"scheduler_server": self.start_scheduler, "inspector": self.start_inspector,
                  "amcl": lambda: self.start_node("amcl", "amcl"),
                  "move_base": lambda: self.start_node("move_base", "move_base"),
                  "pathfinder": lambda: None}   # find_path.launch respawns it
        restart = [name for name in rospy.get_param("~restart", "scheduler_server").split() if name != "none"]
        self.assertTrue(set(restart) <= set(starts), "~restart: unknown node in %s" % restart)
        for name in ("scheduler_server", "inspector"):
            starts[name]()
        localize_for = rospy.get_param("~localize_for", None)
        if localize_for is not None:
            rospy.sleep(localize_for)
            farthest = max(math.hypot(x - start[0], y - start[1]) for _, (x, y, _) in record.truth)
            print("in %.0f s: longest press %.1f s, %d contact steps, %.2f m from the start at most"
                  % (localize_for, longest_press(contacts), len(contacts), farthest))
            self.assertLessEqual(longest_press(contacts), rospy.get_param("~max_press"), "pressed on a wall")
            self.assertGreater(farthest, LEFT_START, "the robot never left its start")
            return
        restarted, kill_at = False, None
        deadline = rospy.get_time() + TIME_LIMIT
        while (record.finished is None and record.stopped is None and rospy.get_time() < deadline
               and not rospy.is_shutdown()):
            if restart and kill_at is None and len(record.visited) >= RESTART_AFTER \
                    and record.heading_for_next():
                kill_at = rospy.get_time() + RESTART_DELAY
            if not restarted and kill_at is not None and rospy.get_time() >= kill_at:
                _, failed = rosnode.kill_nodes(["/" + name for name in restart])
                self.assertEqual(failed, [], "could not kill %s" % failed)
                print("killed %s at %.1f s" % (" and ".join(restart), rospy.get_time()))
                rospy.sleep(2.0)
                for name in restart:
                    starts[name]()
                restarted = True
            rospy.sleep(0.1)

        positions = {token.name: token for token in world.tokens}
        self.assertIsNotNone(record.localized, "the inspector never localized (seed %d)" % self.seed)
        error, yaw_error = record.localization_error()
        print("localized after %.1f s, error %.3f m, %.1f deg; visited %s; bumps %d"
              % (record.localized[0] - record.started, error, np.degrees(yaw_error),
                 [name for _, name in record.visited], record.bumps))
        self.assertLess(error, POSITION_TOLERANCE, "seed %d" % self.seed)
        self.assertTrue(restarted or not restart,
                        "the tour ended before the %s restart (seed %d)" % (" and ".join(restart), self.seed))
        blocked = sorted(rospy.get_param("~blocked", []))
        if blocked:
            self.assertIsNotNone(record.stopped, "no stop without the blocked tokens (seed %d)" % self.seed)
            self.assertEqual(sorted(record.given_up), blocked, "given up (seed %d)" % self.seed)
            self.assertTrue(any(e.startswith(sim_runs.STOPPED) for e in errors), errors)
        else:
            self.assertIsNotNone(record.finished, "no Finished (seed %d)" % self.seed)
        names = [name for _, name in record.visited]
        self.assertEqual(sorted(names), sorted(set(positions) - set(blocked)),
                         "each token exactly once (seed %d)" % self.seed)
        self.assertEqual(record.unstood_tokens(positions), [],
                         "reported on a token the robot was not on (seed %d): %s"
                         % (self.seed, record.describe_visits(positions)))
        self.assertEqual(sorted(t.name for t in read_tokens(self.token_copy) if not t.found), blocked)
        max_press = rospy.get_param("~max_press", None)
        if max_press is None:
            self.assertEqual(record.bumps, 0, "wall bumps (seed %d)" % self.seed)
        else:
            print("longest press on a wall %.1f s (%d contact steps)" % (longest_press(contacts), len(contacts)))
            self.assertLessEqual(longest_press(contacts), max_press, "pressed on a wall (seed %d)" % self.seed)
        self.assertEqual([e for e in errors if not e.startswith(sim_runs.STOPPED)], [],
                         "the inspector logged errors (seed %d)" % self.seed)


if __name__ == "__main__":
    rospy.init_node("check_phase2")
    rostest.rosrun("token_inspector", "phase2_lab", Phase2, sys.argv)
