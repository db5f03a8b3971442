#!/usr/bin/env python3
"""Rostest: a team's phase 2 in the simulator, judged by its truth (issue 19).

The simulator's team (~robots, its robots list) stands at its starts in ~world, or in the map
world ~map. This test copies the token file (~tokens) and starts token_inspector's
robot_phase2.launch for every robot on the copy, so the schedulers share the tokens by
~coordination (claims; central with team_planner.launch) and each robot's local costmap has
the others in it. Checks: every robot prints Finished; every token visited exactly once by
the team, each with the true robot standing on it; each robot visits some; no contact with
a wall or another robot; every token found in the shared token file; no node's callback
raised (rospy logs it and the node runs on without what the callback does).
"""
import os
import shutil
import sys
import tempfile
import unittest

import rospkg
import rospy
import rostest
from geometry_msgs.msg import PointStamped, PoseStamped
from rosgraph_msgs.msg import Log
from std_msgs.msg import String

import roslaunch
from current_pos.conversions import planar_from_pose
from labyrinth_sim.world_loaders import load_world
from map_files.token_file import read_tokens
from token_mission import sim_runs

TIME_LIMIT = 300.0          # sim s for the whole phase
TRACEBACK = "Traceback (most recent call last)"
STALL = 1.0                 # s of one wheel stall (stall(name)), renewed every half second as it goes on


class TeamPhase2(unittest.TestCase):
    def setUp(self):
        self.robots = rospy.get_param("~robots")
        self.names = [robot["name"] for robot in self.robots]
        self.workdir = tempfile.mkdtemp(prefix="team_phase2_")
        self.token_files = self.copy_token_files()
        launch_folder = os.path.join(rospkg.RosPack().get_path("token_inspector"), "launch")
        team = "[%s]" % ", ".join(self.names)
        coordination = rospy.get_param("~coordination", "claims")
        launches = dict((name, [(os.path.join(launch_folder, "robot_phase2.launch"), [
            "robot:=" + name, "token_file:=" + self.token_files[name], "team:=" + team,
            "coordination:=" + coordination, "team_claims:=" + self.team_claims(), "shutdown_when_finished:=true"])])
            for name in self.names)
        if coordination == "central":
            launches["team"] = [(os.path.join(launch_folder, "team_planner.launch"),
                                 ["token_file:=" + self.token_files[self.names[0]], "team:=" + team])]
        self.faults = dict((name, rospy.Publisher("/sim/%s/fault" % name, String, queue_size=1))
                           for name in self.names)
        # One launch per robot, so that one robot's nodes can be stopped alone.
        uuid = roslaunch.rlutil.get_or_generate_uuid(None, False)
        self.launches = dict((name, roslaunch.parent.ROSLaunchParent(uuid, files)) for name, files in launches.items())

    def copy_token_files(self):
        """{robot: its token file}: one copy of ~tokens for the whole team."""
        copy = os.path.join(self.workdir, "token_positions.json")
        shutil.copyfile(rospy.get_param("~tokens"), copy)
        return dict((name, copy) for name in self.names)

    def true_tokens(self):
        """The world's tokens: ~world's, or those of the map world ~map with its token file ~tokens."""
        if rospy.has_param("~world"):
            return load_world(rospy.get_param("~world")).tokens
        return load_world(rospy.get_param("~map"), tokens_path=rospy.get_param("~tokens")).tokens

    def team_claims(self):
        return "/team/claims"

    def during(self, now, records):
        """Called every half second of the run with each robot's sim_runs.RunRecord."""

    def stall(self, name):
        """Robot name's wheels ignore its commands for STALL s (the simulator's wheel_stall fault)."""
        self.faults[name].publish("{kind: wheel_stall, duration: %g}" % STALL)

    def finishing(self):
        """The robots that must print Finished."""
        return self.names

    def tearDown(self):
        for launch in self.launches.values():
            launch.shutdown()
        shutil.rmtree(self.workdir, ignore_errors=True)

    def test_team_phase2(self):
        records = dict((name, sim_runs.RunRecord()) for name in self.names)
        bumps = dict((name, []) for name in self.names)
        for name in self.names:
            rospy.Subscriber("/sim/%s/true_pose" % name, PoseStamped, lambda m, r=records[name]: r.add_truth(
                m.header.stamp.to_sec(), planar_from_pose(m.pose)))
            rospy.Subscriber("/sim/%s/bump" % name, PointStamped,
                             lambda m, b=bumps[name]: b.append((m.header.stamp.to_sec(), m.point.x, m.point.y)))
        raised = []     # (node, first line) of rospy's report of an exception in a node's callback

        def on_log(m):
            if TRACEBACK in m.msg:
                raised.append((m.name, m.msg.split("\n")[0]))
            robot = m.name.strip("/").split("/")[0]
            if m.name.endswith("/inspector") and robot in records:
                records[robot].add_log(m.header.stamp.to_sec(), m.msg)
        rospy.Subscriber("/rosout", Log, on_log, queue_size=200)
        for launch in self.launches.values():
            launch.start()
        deadline = rospy.get_time() + TIME_LIMIT
        while rospy.get_time() < deadline and not rospy.is_shutdown() and not all(
                records[name].finished is not None for name in self.finishing()):
            self.during(rospy.get_time(), records)
            rospy.sleep(0.5)

        positions = dict((token.name, token) for token in self.true_tokens())
        visits = dict((name, [token for _, token in record.visited]) for name, record in records.items())
        print("visits %s; bumps %s; last true poses %s" % (
            visits, dict((name, len(b)) for name, b in bumps.items()),
            dict((name, tuple(round(v, 2) for v in record.truth[-1][1])) for name, record in records.items()
                 if record.truth)))
        for name, record in records.items():
            if name in self.finishing():
                self.assertIsNotNone(record.finished, "%s printed no Finished" % name)
            self.assertTrue(visits[name], "%s visited no token" % name)
            self.assertEqual(record.unstood_tokens(positions), [], "%s reported a token it was not on: %s"
                             % (name, record.describe_visits(positions)))
            self.assertEqual(bumps[name], [], "%s touched a wall or a robot" % name)
        self.assertEqual(sorted(set(raised)), [], "a node's callback raised")
        every_visit = sorted(token for tokens in visits.values() for token in tokens)
        self.assertEqual(every_visit, sorted(positions), "each token exactly once")
        for path in set(self.token_files.values()):
            self.assertEqual([t.name for t in read_tokens(path) if not t.found], [])


if __name__ == "__main__":
    rospy.init_node("check_team_phase2")
    rostest.rosrun("token_mission", "team_phase2", TeamPhase2, sys.argv)
