#!/usr/bin/env python3
"""Rostest: a robot of a team switched off mid-tour has its tokens visited by the others
(team_killed_robot.test, ~coordination claims or central; ~kill robot: all its nodes, inspector:
its inspector alone, its scheduler and navigation left running).

In the world headon (two rooms and a corridor between them, two tokens in each room, each
0.85 m or more from the corridor's mouth) tb3_0 starts in the west room and tb3_1 in the east
room, on one token file. tb3_0 stands (the simulator stalls its wheels) from its localization
until tb3_1 has visited a token, so that tb3_1 always has a next one (measured: tb3_0 took
the east room's other token while tb3_1 went to its first). ``KILL_DELAY`` s after tb3_1's
scheduler named its next token following its first visit, once tb3_1 stands in the east room
off the corridor's mouth, its nodes are stopped for good and it stands there, on or beside
the token it visited (a robot switched off where the others can pass it: measured, one
killed 0.55 m from the mouth on its way kept the other out of the room). Checks, beyond
team_phase2's for the robots left (each prints Finished): tb3_1 was killed, and every token
is visited once by the team, the one tb3_1 was driving to by another. With its inspector
alone killed, tb3_1's scheduler lives on and must not keep claiming that token.
"""
import math
import sys

import rosnode
import rospy
import rostest
from geometry_msgs.msg import Twist

from check_team_phase2 import TeamPhase2

KILLED = "tb3_1"
KILL_DELAY = 0.5                # s on the way to its next token
EAST_ROOM_X = 4.2               # m: tb3_1 is killed east of this
MOUTH, MOUTH_CLEARANCE = (4.0, 0.75), 0.7   # and this far from the corridor's east mouth


class TeamKilledRobot(TeamPhase2):
    def setUp(self):
        super(TeamKilledRobot, self).setUp()
        self.kill_at = self.killed_at = None

    def finishing(self):
        return [name for name in self.names if name != KILLED]

    def during(self, now, records):
        record = records[KILLED]
        if not record.visited:
            for name in self.names:
                if name != KILLED and records[name].localized is not None:
                    self.stall(name)
        if self.kill_at is None and record.visited and record.heading_for_next():
            self.kill_at = now + KILL_DELAY
        if self.killed_at is not None or self.kill_at is None or now < self.kill_at or not record.truth:
            return
        x, y, _ = record.truth[-1][1]
        if x > EAST_ROOM_X and math.hypot(x - MOUTH[0], y - MOUTH[1]) > MOUTH_CLEARANCE:
            if rospy.get_param("~kill", "robot") == "inspector":
                _, failed = rosnode.kill_nodes(["/%s/inspector" % KILLED])
                self.assertEqual(failed, [], "could not kill %s's inspector" % KILLED)
            else:
                self.launches[KILLED].shutdown()
            rospy.Publisher("/%s/cmd_vel" % KILLED, Twist, queue_size=1, latch=True).publish(Twist())
            self.killed_at = now
            print("killed %s at %.1f s at (%.2f, %.2f) after its visits %s" % (KILLED, now, x, y, record.visited))

    def test_team_phase2(self):
        super(TeamKilledRobot, self).test_team_phase2()
        self.assertIsNotNone(self.killed_at, "%s was never killed" % KILLED)


if __name__ == "__main__":
    rospy.init_node("check_team_killed_robot")
    rostest.rosrun("token_mission", "team_killed_robot", TeamKilledRobot, sys.argv)
