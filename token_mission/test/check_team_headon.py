#!/usr/bin/env python3
"""Rostest: two robots of a team meet head-on in a corridor one robot wide (team_headon.test).

tb3_0 starts in the west room of the world headon and its only token lies in the east room,
tb3_1 the other way round: each robot has its own token file (~token_files), and the corridor
is the only way. Until both have localized, this test holds both tokens with claims of its own
(made at time 0, they go before any robot's), so the robot that localizes first waits for its
token, standing; once both have, it releases them and the two drive into the corridor from its
two ends. (It stalled the first robot's wheels before: at 0185b07 in CI tb3_1 stood 22.6 s so,
its first move_base try failed for no progress, it wall-followed for 12 s, and tb3_0 was
through the corridor before it came.) Checks, beyond team_phase2's (each prints Finished, each
token visited once by the robot on it, no contact with a wall or each other): one robot gave way.
"""
import os
import shutil
import sys

import rospy
import rostest
from rosgraph_msgs.msg import Log
from std_msgs.msg import String

from check_team_phase2 import TeamPhase2
from labyrinth_sim.world_loaders import load_world
from map_files.token_file import read_tokens
from token_inspector.msg import TokenClaim
from token_inspector.teammates import PLACED

CLAIMS = "/team/claims"


class TeamHeadOn(TeamPhase2):
    def copy_token_files(self):
        copies = {}
        for name, path in rospy.get_param("~token_files").items():
            copies[name] = os.path.join(self.workdir, os.path.basename(path))
            shutil.copyfile(path, copies[name])
        return copies

    def team_claims(self):
        return CLAIMS

    def true_tokens(self):
        """The world's tokens that are in the robots' token files."""
        return [token for token in load_world(rospy.get_param("~world")).tokens if token.name in self.tokens]

    def setUp(self):
        super(TeamHeadOn, self).setUp()
        self.phases, self.gave_way = {}, []
        self.claims, self.held = rospy.Publisher(CLAIMS, TokenClaim, queue_size=10), True
        self.tokens = sorted(token.name for path in self.token_files.values() for token in read_tokens(path))
        for name in self.names:
            rospy.Subscriber("/%s/inspector/phase" % name, String,
                             lambda msg, name=name: self.phases.__setitem__(name, msg.data))
        rospy.Subscriber("/rosout", Log, lambda msg: "giving way to" in msg.msg and self.gave_way.append(
            (msg.name, msg.msg)), queue_size=200)

    def during(self, now, records):
        if not self.held:
            return      # released once: the holders fall silent
        self.held = any(self.phases.get(name) not in PLACED for name in self.names)
        for token in self.tokens:
            # One holder per token (a robot holds one claim), repeated within the claims' lapse.
            claim = TokenClaim(robot="test_hold_%d" % token, token=token,
                               state=TokenClaim.APPROACHING if self.held else TokenClaim.RELEASED)
            claim.header.stamp = rospy.Time(0)
            self.claims.publish(claim)

    def test_team_phase2(self):
        super(TeamHeadOn, self).test_team_phase2()
        print("gave way: %s" % self.gave_way)
        self.assertTrue(self.gave_way, "neither robot gave way")


if __name__ == "__main__":
    rospy.init_node("check_team_headon")
    rostest.rosrun("token_mission", "team_headon", TeamHeadOn, sys.argv)
