"""RevisitSighting's GoalClient over the move_base action, and the goal message both phases send (ROS I/O only)."""

import logging

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

from current_pos.conversions import fill_pose
from token_detector.behaviours import GOAL_ACTIVE, GOAL_FAILED, GOAL_REACHED, SlamCostmap

WAITING = (GoalStatus.PENDING, GoalStatus.ACTIVE)


class ActionlibSendRaceFilter(logging.Filter):
    """Drops actionlib's false alarm about a goal that is being sent.

    SimpleActionClient.send_goal stores the new goal's handle only after
    the goal went out. When the server's status, with the goal ACTIVE,
    arrives before that, the client logs this error and drops the
    transition (ros/actionlib#206, still so in Noetic's 1.14). Measured here
    once in about ten goals. MoveBaseGoals does not need the ACTIVE
    transition: it polls the state, which the next status message sets.
    """
    MESSAGE = "Got a transition callback on a goal handle that we're not tracking"

    def filter(self, record):
        return record.getMessage() != self.MESSAGE


def move_base_goal(pose, frame_id, stamp):
    """move_base_msgs/MoveBaseGoal to the planar pose (x, y, yaw) in frame_id."""
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id, goal.target_pose.header.stamp = frame_id, stamp
    fill_pose(goal.target_pose.pose, pose)
    return goal


class MoveBaseGoals(object):
    """Goals in frame_id for the move_base action server at name."""

    def __init__(self, name='move_base', frame_id='map'):
        self.frame_id = frame_id
        self.client = actionlib.SimpleActionClient(name, MoveBaseAction)
        logging.getLogger('rosout').addFilter(ActionlibSendRaceFilter())
        self.connected = False
        self.sent = False
        self.costmap_of = SlamCostmap().of

    def available(self):
        if not self.connected:
            # A short look each step: phase 1 goes on by wall following until move_base is up.
            self.connected = self.client.wait_for_server(rospy.Duration(0.01))
            if self.connected:
                rospy.loginfo('token_detector: %s is up, the search drives to the camera\'s sightings with it',
                              rospy.resolve_name('move_base'))
            else:
                rospy.loginfo_throttle(30.0, 'token_detector: no %s action server yet: searching by wall '
                                             'following meanwhile', rospy.resolve_name('move_base'))
        return self.connected

    def send(self, pose, percepts):
        self.client.send_goal(move_base_goal(pose, self.frame_id, rospy.Time.now()))
        self.sent = True

    def drive(self, percepts):
        return None     # move_base drives

    def state(self):
        status = self.client.get_state()
        if status in WAITING:
            return GOAL_ACTIVE
        return GOAL_REACHED if status == GoalStatus.SUCCEEDED else GOAL_FAILED

    def cancel(self):
        if self.sent:
            self.client.cancel_goal()
            self.sent = False
