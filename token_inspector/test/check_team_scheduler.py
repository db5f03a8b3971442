#!/usr/bin/env python3
"""Two robots' scheduler_servers on one token file, sharing the tokens by claims.

Each runs in its robot's namespace (tb3_0, tb3_1) with a fake pose_tf there,
a fake inspector's phase (a scheduler claims nothing while no inspector
publishes it) and one pathfinder for both. The robots ask for goals at the same time, each
goes to its token and asks again: every token is handed out once, both work,
the token file ends with every token found, and each scheduler's tokens_left counts
down to 0 (its own visits and the other's). Then a robot is killed on its
way (no word from it any more): once its claim lapses, the other robot's
scheduler hands that token out.
"""
import json
import os
import shutil
import signal
import tempfile
import threading
import unittest

import rospy
import rostest
from nav_msgs.srv import GetPlan
from std_msgs.msg import String, UInt32
from token_inspector.srv import GimmeGoal

from check_scheduler import TIMEOUT, FakePose, SchedulerAndPathfinder, lab_tokens, start_node, stop

ROBOTS = ("tb3_0", "tb3_1")
LAPSE = 3.0


class TeamScheduler(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("check_team_scheduler")
        cls.folder = tempfile.mkdtemp(prefix="token_inspector_team_")
        cls.tokens, cls.positions = lab_tokens()
        cls.token_file = cls.fresh_token_file()
        rospy.Service("move_base/make_plan", GetPlan, SchedulerAndPathfinder.straight_plan)
        cls.pathfinder = start_node("pathfinder", cls.folder, "_token_file:=" + cls.token_file)
        rospy.wait_for_service("provide_path_length_service", TIMEOUT)
        # One at each end of the labyrinth's tokens.
        names = sorted(cls.positions, key=lambda name: cls.positions[name][0])
        cls.poses = dict((robot, FakePose("/%s/pose_tf" % robot, cls.positions[name]))
                         for robot, name in zip(ROBOTS, (names[0], names[-1])))
        cls.schedulers = {}
        cls.inspectors = dict((robot, rospy.Publisher("/%s/inspector/phase" % robot, String, queue_size=1, latch=True))
                              for robot in ROBOTS)
        for phase in cls.inspectors.values():
            phase.publish("touring")

    @classmethod
    def fresh_token_file(cls):
        path = os.path.join(cls.folder, "token_positions.json")
        with open(path, "w") as stream:
            json.dump(cls.tokens, stream)
        return path

    @classmethod
    def tearDownClass(cls):
        for process in list(cls.schedulers.values()) + [cls.pathfinder]:
            if process.poll() is None:
                stop(process)
        for name in ("pathfinder",) + ROBOTS:
            with open(os.path.join(cls.folder, name + ".log")) as log:
                print("---- %s output ----\n%s" % (name, log.read()))
        shutil.rmtree(cls.folder)

    def start_team(self):
        for robot in ROBOTS:
            self.schedulers[robot] = start_node(
                "scheduler_server", self.folder, "__ns:=" + robot, "__name:=scheduler_server",
                "_token_file:=" + self.token_file, "_team_claims:=/team/claims", "_claim_lapse:=%g" % LAPSE,
                "provide_path_length_service:=/provide_path_length_service", log_name=robot)
        for robot in ROBOTS:
            rospy.wait_for_service("/%s/give_goals_service" % robot, TIMEOUT)
        return dict((robot, rospy.ServiceProxy("/%s/give_goals_service" % robot, GimmeGoal)) for robot in ROBOTS)

    def tour(self, give_goal, robot, visits, stop_before=None):
        """The robot's tour: ask, go there, report it found, until the scheduler says none is left."""
        found = -1
        while True:
            goal = give_goal[robot](found)
            if goal.id == -1 or goal.id == stop_before:
                return goal.id
            visits.append((robot, goal.id))
            self.poses[robot].move(self.positions[goal.id])
            found = goal.id

    def found_in_file(self):
        with open(self.token_file) as stream:
            return sorted(t["name"] for t in json.load(stream) if t["found"])

    def test_1_two_robots_share_the_tour(self):
        counts = dict((robot, []) for robot in ROBOTS)
        for robot in ROBOTS:
            rospy.Subscriber("/%s/tokens_left" % robot, UInt32, lambda msg, heard: heard.append(msg.data),
                             callback_args=counts[robot])
        give_goal = self.start_team()
        visits = []
        threads = [threading.Thread(target=self.tour, args=(give_goal, robot, visits)) for robot in ROBOTS]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join(120.0)
        self.assertFalse(any(thread.is_alive() for thread in threads))
        handed_out = [name for _, name in visits]
        self.assertEqual(sorted(handed_out), sorted(self.positions), "every token once: %s" % visits)
        self.assertEqual(set(robot for robot, _ in visits), set(ROBOTS), "both robots work: %s" % visits)
        rospy.sleep(2.0)    # the last visit's word reaches the other scheduler, which saves and counts it too
        self.assertEqual(self.found_in_file(), sorted(self.positions))
        for robot, heard in counts.items():
            self.assertEqual((heard[:1], heard[-1:]), ([len(self.positions)], [0]), "%s: %s" % (robot, heard))
            self.assertEqual(heard, sorted(heard, reverse=True), robot)

    def test_2_a_killed_robots_token_goes_to_the_other(self):
        for robot in ROBOTS:
            stop(self.schedulers[robot])
        type(self).token_file = self.fresh_token_file()
        give_goal = self.start_team()
        held = give_goal["tb3_1"](-1).id
        visits, last = [], []
        thread = threading.Thread(target=lambda: last.append(self.tour(give_goal, "tb3_0", visits, stop_before=held)))
        thread.start()
        others = sorted(set(self.positions) - {held})
        deadline = rospy.get_time() + 60.0
        while sorted(name for _, name in visits) != others and rospy.get_time() < deadline:
            rospy.sleep(0.2)
        self.assertEqual(sorted(name for _, name in visits), others)
        rospy.sleep(LAPSE + 1.0)
        self.assertEqual(last, [], "token %d handed out while tb3_1 still held it" % held)
        self.schedulers["tb3_1"].send_signal(signal.SIGKILL)    # no release, no more heartbeats
        self.schedulers["tb3_1"].wait()
        thread.join(LAPSE + 5.0)
        self.assertEqual(last, [held], "tb3_1's token not taken over after its claim lapsed")

if __name__ == "__main__":
    rostest.rosrun("token_inspector", "team_scheduler", TeamScheduler)
