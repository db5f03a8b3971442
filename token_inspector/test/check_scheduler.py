#!/usr/bin/env python3
"""scheduler_server and pathfinder on a real lab map with a fake pose_tf.

GimmeGoal hands out the tokens in the order of the shortest tour (checked
against brute force over the pathfinder's own lengths), a killed and
restarted scheduler resumes without revisiting a token or handing out one
it gave up as unreachable, a token in a wall
is skipped, unknown ids get an error while serving goes on, and bad token
files end the node with one clear message and exit status 1.
"""
import itertools
import json
import os
import shutil
import signal
import subprocess
import tempfile
import unittest

import numpy as np
import rospy
import rostest
from current_pos.msg import PoseTF
from nav_msgs.msg import Path
from nav_msgs.srv import GetPlan, GetPlanResponse
from token_inspector.srv import GimmeGoal, GimmePath, GimmePathLength, SkipToken

from map_files.map_io import load_map

HERE = os.path.dirname(os.path.abspath(__file__))
LAB = os.path.join(HERE, "..", "..", "maps", "lab", "7token_round")
START = (0.0, -1.0)
WALL_TOKEN = 99
TIMEOUT = 30.0


def start_node(name, log_folder, *params, log_name=None):
    """A token_inspector node in the background, its output appended to a log file there (LOG_NAME.log)."""
    with open(os.path.join(log_folder, (log_name or name) + ".log"), "a") as log:
        return subprocess.Popen(["rosrun", "token_inspector", name] + list(params),
                                stdout=log, stderr=subprocess.STDOUT)


def run_node(name, *params):
    """(exit status, output) of a node run to its end."""
    done = subprocess.run(["rosrun", "token_inspector", name] + list(params),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=TIMEOUT, universal_newlines=True)
    return done.returncode, done.stdout


def stop(process):
    """Ctrl-C a node; its exit status."""
    process.send_signal(signal.SIGINT)
    try:
        return process.wait(TIMEOUT)
    except subprocess.TimeoutExpired:
        process.kill()
        return process.wait()


def lab_tokens():
    """The lab map's token file entries and {name: (x, y)}."""
    with open(os.path.join(LAB, "token_positions.json")) as stream:
        tokens = json.load(stream)
    return tokens, {t["name"]: (t["map_position"]["x"], t["map_position"]["y"]) for t in tokens}


def occupied_point_near(grid, x, y):
    """Centre of the occupied cell nearest to (x, y)."""
    rows, cols = np.nonzero(grid.data == 100)
    xs = grid.origin[0] + (cols + 0.5) * grid.resolution
    ys = grid.origin[1] + (rows + 0.5) * grid.resolution
    i = int(np.argmin(np.hypot(xs - x, ys - y)))
    return float(xs[i]), float(ys[i])


class FakePose(object):
    """Publishes topic (PoseTF) at 20 Hz, at whatever pose the test puts the robot."""

    def __init__(self, topic="pose_tf", start=START):
        self.pose = start
        self.pub = rospy.Publisher(topic, PoseTF, queue_size=1)
        rospy.Timer(rospy.Duration(0.05), self.publish)

    def publish(self, _):
        msg = PoseTF()
        msg.header.stamp = rospy.Time.now()
        msg.header.frame_id = "map"
        msg.mapPose.x, msg.mapPose.y = self.pose
        self.pub.publish(msg)

    def move(self, pose):
        self.pose = pose
        rospy.sleep(0.3)   # a few messages: the scheduler has the new pose


class SchedulerAndPathfinder(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("check_scheduler")
        cls.folder = tempfile.mkdtemp(prefix="token_inspector_test_")
        tokens, cls.positions = lab_tokens()
        cls.names = [token["name"] for token in tokens]
        wall = occupied_point_near(load_map(os.path.join(LAB, "saved-map.yaml")), *cls.positions[16])
        tokens.append({"name": WALL_TOKEN, "found": False,
                       "map_position": {"x": wall[0], "y": wall[1], "angle": 0.0}})
        cls.token_file = os.path.join(cls.folder, "token_positions.json")
        with open(cls.token_file, "w") as stream:
            json.dump(tokens, stream)
        rospy.Service("move_base/make_plan", GetPlan, cls.straight_plan)
        cls.fake_pose = FakePose()
        cls.pathfinder = start_node("pathfinder", cls.folder, "_token_file:=" + cls.token_file)
        rospy.wait_for_service("provide_path_length_service", TIMEOUT)
        cls.path_length = rospy.ServiceProxy("provide_path_length_service", GimmePathLength)
        cls.scheduler = None
        cls.lengths = {}

    @classmethod
    def tearDownClass(cls):
        for process in (cls.scheduler, cls.pathfinder):
            if process is not None and process.poll() is None:
                stop(process)
        for name in ("pathfinder", "scheduler_server"):
            with open(os.path.join(cls.folder, name + ".log")) as log:
                print("---- %s output ----\n%s" % (name, log.read()))
        shutil.rmtree(cls.folder)

    @staticmethod
    def straight_plan(request):
        # A stand-in for move_base: the straight line, to see the pathfinder's wiring.
        plan = Path()
        plan.header.frame_id = request.start.header.frame_id
        plan.poses = [request.start, request.goal]
        return GetPlanResponse(plan=plan)

    def start_scheduler(self, token_file=None):
        type(self).scheduler = start_node("scheduler_server", self.folder,
                                          "_token_file:=" + (token_file or self.token_file))
        rospy.wait_for_service("give_goals_service", TIMEOUT)
        return rospy.ServiceProxy("give_goals_service", GimmeGoal)

    def restart_scheduler(self, token_file=None):
        self.assertEqual(stop(self.scheduler), 0, "scheduler_server does not end cleanly on Ctrl-C")
        # The service name lingers in the master until the new node takes it over.
        return self.start_scheduler(token_file)

    def length(self, start, name):
        # Brute force looks every leg up thousands of times: ask the pathfinder once.
        key = (start, name)
        if key not in self.lengths:
            self.lengths[key] = self.path_length(name, start[0], start[1]).path_length
        return self.lengths[key]

    def tour_length(self, order):
        total, position = 0.0, START
        for name in order:
            total += self.length(position, name)
            position = self.positions[name]
        return total

    def test_1_pathfinder(self):
        length = self.path_length(16, self.positions[13][0], self.positions[13][1]).path_length
        self.assertAlmostEqual(length, self.path_length(13, *self.positions[16]).path_length, places=6)
        self.assertGreater(length, np.hypot(*np.subtract(self.positions[16], self.positions[13])) - 0.03)
        for name, problem in ((WALL_TOKEN, "occupied"), (5, "unknown token id 5")):
            with self.assertRaises(rospy.ServiceException) as error:
                self.path_length(name, START[0], START[1])
            self.assertIn(problem, str(error.exception))
        path = rospy.ServiceProxy("provide_path_service", GimmePath)(11.0, START[0], START[1]).path
        self.assertEqual(len(path.poses), 2)
        self.assertAlmostEqual(path.poses[0].pose.position.x, START[0], places=6)
        self.assertAlmostEqual(path.poses[-1].pose.position.x, self.positions[11][0], places=6)

    def test_2_tour_with_restart_and_bad_ids(self):
        best = min(itertools.permutations(self.names), key=self.tour_length)
        give_goal = self.start_scheduler()
        visited, found = [], -1
        while True:
            if len(visited) == 3:
                give_goal = self.restart_scheduler()
                with open(self.token_file) as stream:
                    marked = [t["name"] for t in json.load(stream) if t["found"]]
                self.assertEqual(sorted(marked), sorted(visited[:2]))
            if len(visited) == 5:
                with self.assertRaises(rospy.ServiceException) as error:
                    give_goal(42)
                self.assertIn("unknown token id 42", str(error.exception))
            goal = give_goal(found)
            if goal.id == -1:
                break
            self.assertNotIn(goal.id, visited, "token %d handed out twice" % goal.id)
            self.assertEqual((goal.x, goal.y), self.positions[goal.id])
            visited.append(goal.id)
            self.fake_pose.move(self.positions[goal.id])
            found = goal.id
        self.assertEqual(sorted(visited), sorted(self.names))   # the wall token never comes
        self.assertAlmostEqual(self.tour_length(visited), self.tour_length(best), places=6)
        # Restarting a finished scheduler: nothing left to visit.
        self.assertEqual(self.restart_scheduler()(-1).id, -1)

    def test_3_bad_token_files(self):
        empty = os.path.join(self.folder, "empty.json")
        open(empty, "w").close()
        broken = os.path.join(self.folder, "broken.json")
        with open(broken, "w") as stream:
            stream.write('[{"name": 0, "map_position": {"x": 1.0}}]')
        missing = os.path.join(self.folder, "missing.json")
        for path, problem in ((missing, "cannot read"), (empty, "the file is empty"),
                              (broken, "token 0: map_position needs x and y")):
            for node in ("scheduler_server", "pathfinder"):
                status, output = run_node(node, "__name:=bad_" + node, "_token_file:=" + path)
                self.assertEqual(status, 1, output)
                self.assertIn("%s: %s" % (path, problem), output)
                self.assertNotIn("Traceback", output)

    def test_4_restart_keeps_given_up_tokens(self):
        token_file = os.path.join(self.folder, "skips.json")
        with open(token_file, "w") as stream:
            json.dump([{"name": name, "found": False, "map_position": {"x": x, "y": y, "angle": 0.0}}
                       for name, (x, y) in self.positions.items()], stream)
        self.fake_pose.move(START)
        give_goal = self.restart_scheduler(token_file)
        blocked = give_goal(-1).id
        skip = rospy.ServiceProxy("skip_token_service", SkipToken)
        self.assertEqual([skip(blocked).given_up for _ in range(2)], [False, True])   # ~max_skips 2
        give_goal = self.restart_scheduler(token_file)
        handed_out, found = [], -1
        while True:
            goal = give_goal(found)
            if goal.id == -1:
                break
            handed_out.append(goal.id)
            self.fake_pose.move(self.positions[goal.id])
            found = goal.id
        self.assertEqual(sorted(handed_out), sorted(set(self.names) - {blocked}))


if __name__ == "__main__":
    rostest.rosrun("token_inspector", "scheduler_and_pathfinder", SchedulerAndPathfinder)
