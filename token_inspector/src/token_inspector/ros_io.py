"""The inspector's ROS I/O that is not a decision: inputs, services, the move_base action, tf, markers.

The inspector node wires topics to the plain-Python modules of this
package; what it says to other nodes goes through here, so that the node
reads as the mission's steps.
"""
import functools
import re
import threading

import actionlib
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from current_pos.msg import PoseTF
from geometry_msgs.msg import PoseWithCovarianceStamped, Twist
from move_base_msgs.msg import MoveBaseAction
from nav_msgs.msg import OccupancyGrid, Path
from pixy_msgs.msg import PixyData
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String, UInt32
from std_srvs.srv import Empty
from token_inspector.msg import GivingWay, TokenClaim
from token_inspector.srv import GimmeGoal, SkipToken, TeamGoal, TeamGoalResponse
from visualization_msgs.msg import Marker, MarkerArray

from current_pos.conversions import marker, occupancy_map_from_msg, planar_from_pose, planar_from_transform
from map_files.token_file import write_tokens
from token_detector.move_base_goals import move_base_goal
from token_detector.input_watch import RobotInputs
from token_detector.percepts import percepts_from_scan
from token_detector.pixy_detector import blocks_of
from token_detector.ros_io import standing_blind
from token_inspector import approach
from token_inspector.estimate_judge import SCANS_KEPT, Scan
from token_inspector.geodesic import GeodesicMap
from token_inspector.give_way import GiveWay, Mate, refuge
from token_inspector.localizer import estimate_from_covariance
from grid_navigation.scan_agreement import ScanAgreement
from token_inspector.team_claims import WAIT, TeamClaims, TeamSchedule
from token_inspector.teammates import DONE, PLACED, robot_names, still_on_the_way

NOTHING_FOUND = -1     # GimmeGoal id for "no token" (request) and "all found" (answer)
SERVICE_RETRY = 2.0    # s between attempts to reach a missing service
# s a move_base plan counts after it came: move_base plans at 5 Hz while it drives, and not in its
# recoveries; a robot that seemed to have none would give way to one it blocks.
PLAN_AGE = 3.0
LOG_PERIOD = 10.0      # s between repeated waiting messages
WAIT_PERIOD = 0.2      # s between looks at the team while the scheduler's answer is pending
CLEAR_WAIT = 5.0       # s to wait for move_base's clear_costmaps service
FAREWELL = 1.0         # s the last messages get to leave before the node exits
MATE_SILENCE = 10.0    # s without a team mate's pose before a finished robot stops giving way to it
VISITED_NAMESPACE = "visited"   # marker namespace of the visited tokens (mission_recorder reads it)
POSE_TF, FEEDBACK = "pose_tf", "feedback"   # the visit evidence's pose sources
DRIVE_SCAN_LAG = 0.5   # s a drive scan may lag the scan before the wall followers drive on the scan alone


def scan_from_msg(msg):
    """The estimate judge's Scan of a sensor_msgs/LaserScan."""
    return Scan(msg.header.stamp.to_sec(), msg.header.frame_id, msg.ranges, msg.angle_min,
                msg.angle_increment, msg.range_min, msg.range_max)


class Senses(object):
    """The inspector's inputs, handed to the modules that judge them.

    ``scan`` and ``amcl_pose`` go to the estimate judge (every scan, not just
    the latest: the gate checks amcl's estimate against the very scan amcl
    used, and one dropped under load would leave that estimate unchecked);
    ``pose_tf`` and the Pixy on ``my_pixy/block_data`` to the visit
    evidence; each ``map`` becomes the judge's scan agreement and the free
    space the approach points are taken from. The wall followers drive on the
    private ``~drive_scan`` topic while it is fresh (a team robot's scan with its
    team mates in it), else on ``scan``. ``tokens_left`` is the scheduler's count of
    tokens still to visit (None before it came); ``withdrawn`` the latest (token, time)
    its ``goal_withdrawn`` said the team took from this robot. A token_detector.input_watch.RobotInputs
    of the input_watch parameters hears of every scan, pose and Pixy
    message; a scan it finds unusable goes nowhere else.
    """

    def __init__(self, judge, evidence, pixy, input_watch, agreement_tolerance, robot_radius, snap_radius):
        self.judge, self.evidence, self.pixy = judge, evidence, pixy
        self.inputs = RobotInputs(**input_watch)
        self.agreement_tolerance = agreement_tolerance
        self.robot_radius, self.snap_radius = robot_radius, snap_radius
        self.scan = None
        self.drive_scan = None
        self.free_space = None     # GeodesicMap of the latest map: where the robot's centre may go
        self.tokens_left = None
        self.withdrawn = None
        rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=SCANS_KEPT)
        drive_scan = rospy.get_param("~drive_scan", "")   # a team robot's: its team mates in it
        if drive_scan:
            rospy.Subscriber(drive_scan, LaserScan, self.on_drive_scan, queue_size=1)
        rospy.Subscriber("amcl_pose", PoseWithCovarianceStamped, self.on_amcl_pose, queue_size=10)
        rospy.Subscriber("pose_tf", PoseTF, self.on_pose, queue_size=1)
        rospy.Subscriber("my_pixy/block_data", PixyData, self.on_pixy, queue_size=50)
        rospy.Subscriber("map", OccupancyGrid, self.on_map, queue_size=1)
        rospy.Subscriber("tokens_left", UInt32, self.on_tokens_left, queue_size=1)
        rospy.Subscriber("goal_withdrawn", TokenClaim, self.on_withdrawn, queue_size=5)

    def on_tokens_left(self, msg):
        self.tokens_left = msg.data

    def on_withdrawn(self, msg):
        self.withdrawn = (msg.token, msg.header.stamp.to_sec())

    def withdrawn_since(self, name, since):
        """Has the team taken token name from this robot at time since or later?"""
        return self.withdrawn is not None and self.withdrawn[0] == name and self.withdrawn[1] >= since

    def wait_for_scan(self):
        while self.scan is None and not rospy.is_shutdown():
            rospy.loginfo_throttle(LOG_PERIOD, "inspector: waiting for %s" % rospy.resolve_name("scan"))
            rospy.sleep(0.2)

    def percepts(self):
        """The wall follower's Percepts of the latest scan, or of the latest drive scan (the team
        mates in it) when that is no older than DRIVE_SCAN_LAG behind it."""
        scan, drive = self.scan, self.drive_scan
        if drive is not None and (scan.header.stamp - drive.header.stamp).to_sec() <= DRIVE_SCAN_LAG:
            scan = drive
        return percepts_from_scan(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_min,
                                  scan.range_max, pose=self.evidence.pose(POSE_TF), time=rospy.get_time())

    def blind(self):
        """True while an input the robot drives on is missing (logged)."""
        return standing_blind(self.inputs, "inspector")

    def on_scan(self, msg):
        if not self.inputs.heard_scan(rospy.get_time(), msg.ranges, msg.range_min, msg.range_max):
            return
        self.scan = msg
        self.log_verdict(self.judge.on_scan(scan_from_msg(msg)))

    def on_drive_scan(self, msg):
        self.drive_scan = msg

    def on_amcl_pose(self, msg):
        self.log_verdict(self.judge.on_estimate(estimate_from_covariance(
            msg.header.stamp.to_sec(), planar_from_pose(msg.pose.pose), msg.pose.covariance)))

    @staticmethod
    def log_verdict(why):
        if why is not None:
            rospy.loginfo_throttle(LOG_PERIOD, "inspector: %s; driving on" % why)

    def on_pose(self, msg):
        self.inputs.heard("pose_tf", rospy.get_time())
        pose = (msg.mapPose.x, msg.mapPose.y, msg.mapPose.angle)
        self.evidence.add_pose(POSE_TF, msg.header.stamp.to_sec(), pose)

    def on_pixy(self, msg):
        self.inputs.heard("pixy", rospy.get_time())
        self.pixy.update(blocks_of(msg))
        if self.pixy.last_block is not None:
            self.evidence.add_sighting(msg.header.stamp.to_sec())

    def on_map(self, msg):
        try:
            grid = occupancy_map_from_msg(msg)
        except ValueError as error:
            rospy.logerr("inspector: unreadable map: the gate cannot check amcl's estimate, so it "
                         "cannot pass (~min_scan_agreement 0 turns that check off): %s", error)
            return
        self.judge.scan_agreement = ScanAgreement.from_map(grid, self.agreement_tolerance)
        try:
            self.free_space = GeodesicMap(grid.data, grid.resolution, grid.origin, self.robot_radius,
                                          self.snap_radius)
        except ValueError as error:
            rospy.logwarn("inspector: map ignored, goals go to move_base as they are: %s", error)


def order_handlers(goals, out, relocalize):
    """How the inspector carries out approach's orders (VISITED and UNREACHED end its drive): goals
    a MoveBaseClient, out the Outputs, relocalize() localizing again."""
    def log(write):
        return lambda text: write("inspector: " + text)
    return {approach.END_GOAL: goals.cancel, approach.RELOCALIZE: relocalize, approach.SEND_GOAL: goals.send,
            approach.COMMAND: out.command, approach.INFO: log(rospy.loginfo), approach.WARN: log(rospy.logwarn),
            approach.DEBUG: log(rospy.logdebug)}


class Mates(object):
    """What a robot of ``team`` hears of each other robot NAME: its last map pose (x, y, yaw) from
    ``/NAME/pose_tf`` and its inspector's phase from ``/NAME/inspector/phase``. A pose stays while
    its robot is silent: a robot whose nodes stopped still stands there."""

    def __init__(self, team):
        me = rospy.get_param("~robot", rospy.get_namespace().strip("/"))
        self.me = me
        self.names = sorted(name for name in robot_names(team) if name != me)
        self.poses, self.phases, self.heard = {}, {}, {}
        for name in self.names:
            rospy.Subscriber("/%s/pose_tf" % name, PoseTF, self.on_pose, callback_args=name, queue_size=1)
            rospy.Subscriber("/%s/inspector/phase" % name, String, self.on_phase, callback_args=name, queue_size=1)

    def on_pose(self, msg, name):
        self.poses[name] = (msg.mapPose.x, msg.mapPose.y, msg.mapPose.angle)
        self.heard[name] = rospy.get_time()

    def on_phase(self, msg, name):
        self.phases[name] = msg.data

    def placed(self, name):
        """Has mate name a pose, and its inspector localized it (teammates.PLACED)?"""
        return name in self.poses and self.phases.get(name) in PLACED


class TeamWay(object):
    """What give_way.GiveWay judges, for a robot of ``~team``: each team mate's pose and phase
    (Mates), move_base plan (``/NAME/`` + ``~plan_topic``) and whom it gives way to
    (``/NAME/inspector/giving_way``), this robot's own plan, its pose and free space from senses.
    A plan counts for PLAN_AGE after it came. ``way`` is what approach.TokenApproach.step takes;
    it says on ``~giving_way`` whom this robot gives way to whenever that changes."""

    def __init__(self, senses, team, give_way):
        self.mates = Mates(team)
        self.rule = GiveWay(self.mates.me, **give_way) if self.mates.names else None
        self.senses = senses
        self.plans, self.giving_way = {}, {}
        self.said = None
        self.publisher = rospy.Publisher("~giving_way", GivingWay, queue_size=1, latch=True)
        topic = rospy.get_param("~plan_topic", "move_base/GlobalPlanner/plan")
        rospy.Subscriber(topic, Path, self.on_plan, callback_args=self.mates.me, queue_size=1)
        for name in self.mates.names:
            rospy.Subscriber("/%s/%s" % (name, topic), Path, self.on_plan, callback_args=name, queue_size=1)
            rospy.Subscriber("/%s/inspector/giving_way" % name, GivingWay, self.on_giving_way, queue_size=5)

    def on_plan(self, msg, name):
        self.plans[name] = (rospy.get_time(), [(p.pose.position.x, p.pose.position.y) for p in msg.poses])

    def on_giving_way(self, msg):
        self.giving_way[msg.robot] = (msg.mate, msg.header.stamp.to_sec()) if msg.mate else None

    def say(self, now):
        mate = self.rule.mate
        if mate != self.said:
            self.said = mate
            message = GivingWay(robot=self.rule.me, mate=mate or "")
            message.header.stamp = rospy.Time.from_sec(self.rule.since if mate else now)
            self.publisher.publish(message)

    def plan(self, name, now):
        heard, points = self.plans.get(name, (-PLAN_AGE, []))
        return points if now - heard <= PLAN_AGE else []

    def way(self, now):
        """(answer, refuge, team mate, how the latest giving way ended) of the rule at time now, None
        for a robot alone or without a pose."""
        pose = self.senses.evidence.pose(POSE_TF)
        if self.rule is None or pose is None:
            return None
        mates = [Mate(name, self.mates.poses[name][:2], self.plan(name, now), self.giving_way.get(name))
                 for name in self.mates.names if self.mates.placed(name)]
        answer = self.rule.step(now, pose[:2], self.plan(self.rule.me, now), mates,
                                lambda mate: self.refuge(pose, mate))
        self.say(now)
        return answer, self.rule.refuge, self.rule.mate, self.rule.ended

    def linger(self, stand_by, rate):
        """Once this robot has finished: stand_by(True) (approach.Standby's giving way) every rate
        tick while a team mate is still on its way, then stand_by(False)."""
        while not rospy.is_shutdown() and still_on_the_way(self.mates.names, self.mates.phases, self.mates.heard,
                                                           rospy.get_time(), MATE_SILENCE):
            stand_by(True)
            rate.sleep()
        stand_by(False)

    def refuge(self, pose, mate):
        space = self.senses.free_space
        start = None if space is None else space.space.open_point(pose[0], pose[1], space.snap_radius)
        if start is None:
            return None
        try:
            return refuge(space.free, space.resolution, space.origin, start, mate, self.rule.clearance)
        except ValueError as error:     # the robot's cell is not free after all: it stands
            rospy.logwarn("inspector: no refuge from %s: %s", mate.name, error)
            return None


def call_when_available(name, service_class, before_try=lambda: None, **request):
    """Call a service, waiting for it and retrying while it is missing or failing.

    before_try() runs before each attempt (the inspector stops the robot there).
    """
    proxy = rospy.ServiceProxy(name, service_class)
    while not rospy.is_shutdown():
        before_try()
        try:
            proxy.wait_for_service(SERVICE_RETRY)
            return proxy(**request)
        except (rospy.ROSException, rospy.ServiceException) as error:
            rospy.logwarn_throttle(LOG_PERIOD, "inspector: %s: %s; retrying" % (rospy.resolve_name(name), error))
            rospy.sleep(SERVICE_RETRY)
    raise rospy.ROSInterruptException("shutdown while waiting for %s" % name)


class Schedule(object):
    """The scheduler's tokens, (name, (x, y)) one at a time, until it answers that none is left.

    Asking for the next reports the one before as found, unless it was
    ``skip``-ped (reported unreachable). A scheduler that goes away mid-tour
    is waited for and asked again with the same report: it keeps the found
    flags in its token file, so a restarted one resumes without revisiting.
    before_try as in call_when_available. given_up: the tokens the scheduler
    gave up, in that order. waiting(pending), for a team robot (whose
    scheduler answers only when a token is free): the call runs aside, and
    waiting(True) is called every WAIT_PERIOD until the answer came, then
    waiting(False).
    """

    def __init__(self, before_try, waiting=None):
        self.before_try = before_try
        self.waiting = waiting
        self.given_up = []
        self._report = NOTHING_FOUND

    def _ask(self):
        call = functools.partial(call_when_available, "give_goals_service", GimmeGoal, self.before_try,
                                 id_found=self._report)
        if self.waiting is None:
            return call()
        answers = []
        asking = threading.Thread(target=lambda: answers.append(call()))
        asking.daemon = True    # a shutdown ends the call with the node
        asking.start()
        while asking.is_alive() and not rospy.is_shutdown():
            self.waiting(True)
            asking.join(WAIT_PERIOD)
        self.waiting(False)
        if not answers:
            raise rospy.ROSInterruptException("shutdown while waiting for the scheduler")
        return answers[0]

    def __iter__(self):
        while True:
            answer = self._ask()
            if answer.id == NOTHING_FOUND:
                return
            self._report = answer.id
            yield answer.id, (answer.x, answer.y)

    def withdrawn(self):
        """The token asked for last went to a team mate: the next request reports nothing."""
        self._report = NOTHING_FOUND

    def skip(self, name, tried):
        """Report token name, tried for ``tried`` s, unreachable instead of found."""
        self._report = NOTHING_FOUND
        given_up = call_when_available("skip_token_service", SkipToken, self.before_try, id_skipped=name).given_up
        rospy.logwarn("inspector: token %d not reached in %.0f s; %s", name, tried,
                      "the scheduler gave it up" if given_up else "trying the others first")
        if given_up:
            self.given_up.append(name)


def path_length_client(proxy, x, y, name):
    """The pathfinder's answer as schedule.Scheduler expects it: a length or ValueError."""
    try:
        return proxy(id_token=name, x=x, y=y).path_length
    except rospy.ServiceException as error:
        # rospy wraps the server's message as "... responded with an error:
        # b'service cannot process request: MESSAGE'": keep MESSAGE.
        match = re.search(r"cannot process request: (.*?)'?$", str(error))
        raise ValueError(match.group(1) if match else str(error))


def save_found(path, tokens):
    """The scheduler's found flags into its token file; an error is logged, the tour goes on."""
    try:
        write_tokens(path, tokens)
    except (IOError, OSError) as error:
        rospy.logerr("scheduler_server: cannot save the found tokens to %s (%s): "
                     "a restarted scheduler would visit them again", path, error)


def team_schedule(scheduler, node):
    """scheduler in a team (team_claims.TeamSchedule) when the private ~team_claims names a
    TokenClaim topic, else None: claims published there and heard from there, the held claim
    and the visits repeated every ~claim_period s, the tokens shared by ~coordination (for
    central, from the ~team_planner service; a goal the planner takes for another robot is
    said on ``goal_withdrawn``, a TokenClaim, to the inspector). ~robot (the namespace) names
    this robot."""
    topic = rospy.get_param("~team_claims", "")
    if not topic:
        return None
    robot = rospy.get_param("~robot", rospy.get_namespace().strip("/") or rospy.get_name())
    period = rospy.get_param("~claim_period", 1.0)
    coordination = rospy.get_param("~coordination", "claims")
    rospy.loginfo("%s: robot %s of a team, sharing the tokens by %s on %s", node, robot, coordination,
                  rospy.resolve_name(topic))
    publisher = rospy.Publisher(topic, TokenClaim, queue_size=50)

    def say(token, state, since):
        publisher.publish(token_claim(robot, token, state, since))
    # The inspector is running while its (latched) phase publisher is connected: a killed node's
    # connection drops, and a restarted one connects again.
    inspector = rospy.Subscriber(rospy.get_param("~inspector_phase", "inspector/phase"), String, lambda _: None)
    withdrawn = rospy.Publisher("goal_withdrawn", TokenClaim, queue_size=5)

    def withdraw(token):
        rospy.loginfo("%s: the team planner has given token %d to a team mate", node, token)
        withdrawn.publish(token_claim(robot, token, TokenClaim.WITHDRAWN, rospy.get_time()))
    team = TeamSchedule(scheduler, TeamClaims(robot, rospy.get_param("~claim_lapse", 10.0)), say, rospy.get_time,
                        rospy.sleep, settle=rospy.get_param("~claim_settle", 1.0), wait=period,
                        running=lambda: not rospy.is_shutdown(), coordination=coordination,
                        assign=functools.partial(planner_client, rospy.get_param("~team_planner", "/team/next_goal"),
                                                 robot, node),
                        inspector_alive=lambda: inspector.get_num_connections() > 0, withdrawn=withdraw)
    rospy.Subscriber(topic, TokenClaim, lambda claim: team.hear(claim.robot, claim.token, claim.state,
                                                                claim.header.stamp.to_sec()), queue_size=50)
    rospy.Timer(rospy.Duration(period), lambda _: team.repeat())
    return team


def token_claim(robot, token, state, since):
    """The TokenClaim of robot's word state on token, stamped since (s)."""
    claim = TokenClaim(robot=robot, token=token, state=state)
    claim.header.stamp = rospy.Time.from_sec(since)
    return claim


def planner_client(service, robot, node, id_found):
    """The team planner's answer as team_claims.TeamSchedule expects it: a token name, WAIT or None.
    A planner that does not answer (not started yet, restarting) is waited for."""
    try:
        answer = rospy.ServiceProxy(service, TeamGoal)(robot=robot, id_found=id_found)
    except (rospy.ServiceException, rospy.ROSException) as error:
        rospy.logwarn_throttle(10.0, "%s: the team planner %s does not answer (%s); asking again"
                               % (node, rospy.resolve_name(service), error))
        return WAIT
    if answer.id == TeamGoalResponse.NONE_LEFT:
        return None
    return WAIT if answer.id == TeamGoalResponse.WAIT else answer.id


def clear_costmaps():
    """Make move_base forget the obstacles its costmaps marked from scans before localization.

    While amcl was wrong, its scans were laid into the global costmap at wrong places: walls
    across open corridors, which no later scan clears because the robot never looks there
    again (measured: on a gmapping map of the lab world, every plan to the first token
    failed for 490 s, through all of move_base's recoveries, which clear only far from the
    robot).
    """
    proxy = rospy.ServiceProxy("move_base/clear_costmaps", Empty)
    try:
        proxy.wait_for_service(CLEAR_WAIT)
        proxy()
    except (rospy.ROSException, rospy.ServiceException) as error:
        rospy.logwarn("inspector: could not clear move_base's costmaps (%s): obstacles marked "
                      "while amcl was lost stay until scans clear them", error)
        return
    rospy.loginfo("inspector: cleared move_base's costmaps of what was marked before localization")


class SensorMounts(object):
    """(x, y, yaw) of a sensor frame on the base, looked up once: the LiDAR does not move."""

    def __init__(self, base_frame):
        self.base_frame = base_frame
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.mounts = {}

    def __call__(self, frame):
        """The mount of frame, None while tf does not know it yet."""
        if frame not in self.mounts:
            try:
                transform = self.buffer.lookup_transform(self.base_frame, frame, rospy.Time(0))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                    tf2_ros.ExtrapolationException) as error:
                rospy.logwarn_throttle(LOG_PERIOD, "inspector: no %s -> %s transform yet: %s"
                                       % (self.base_frame, frame, error))
                return None
            self.mounts[frame] = planar_from_transform(transform)
        return self.mounts[frame]


class MoveBaseClient(object):
    """Goals for the move_base action, its feedback and result handed to a runners.MoveBaseRunner.

    Every goal gets a number: the callbacks of a goal that was ``retire``d
    or replaced are stale and dropped, so that a cancelled goal's result
    does not count as a failure of the next. lock guards the runner (the
    node's control loop holds it while it steps the runner); each feedback
    pose goes to the visit evidence (visit.Evidence) as source FEEDBACK,
    which a new goal clears.

    Each goal has its own handle (actionlib.ActionClient), not the one
    state that SimpleActionClient shares between its goals: there a done
    callback waiting for lock while the control loop sends the next goal
    marks the new goal done, so that its own result is never handed on
    (measured: actionlib's "Received comm state ACTIVE when in simple state
    DONE" in phase2_tf_delay.test, while each step also asked move_base's
    make_plan, 51d9dc1).
    """

    def __init__(self, runner, lock, evidence, frame_id="map"):
        self.runner = runner
        self.lock = lock
        self.evidence = evidence
        self.frame_id = frame_id
        self.client = actionlib.ActionClient("move_base", MoveBaseAction)
        # Held: actionlib follows a goal only while its handle lives.
        self.handle = None
        self.seq = 0
        # move_base drives on to a goal whose client has gone: a stopped inspector's robot would
        # go and stand on the token it was after, where no team mate can visit it.
        rospy.on_shutdown(self.cancel)

    def wait_for_server(self):
        while not self.client.wait_for_server(rospy.Duration(SERVICE_RETRY)):
            rospy.loginfo_throttle(LOG_PERIOD, "inspector: waiting for the move_base action server")

    def send(self, target):
        """Send a goal to the map (x, y) target."""
        with self.lock:
            self.seq += 1
            seq = self.seq
            self.evidence.forget(FEEDBACK)
            self.runner.sent(rospy.get_time())
        self.handle = self.client.send_goal(
            move_base_goal((target[0], target[1], 0.0), self.frame_id, rospy.Time.now()),
            transition_cb=functools.partial(self._on_transition, seq),
            feedback_cb=functools.partial(self._on_feedback, seq))

    def retire(self):
        """The current goal's callbacks are stale from now on (the caller holds lock)."""
        self.seq += 1

    def cancel(self):
        handle = self.handle
        if handle is not None and handle.get_comm_state() != actionlib.CommState.DONE:
            handle.cancel()

    def _on_feedback(self, seq, _handle, feedback):
        pose = planar_from_pose(feedback.base_position.pose)
        stamp = feedback.base_position.header.stamp.to_sec()
        with self.lock:
            if seq == self.seq:
                self.evidence.add_pose(FEEDBACK, stamp, pose)
                self.runner.on_feedback(pose, stamp)

    def _on_transition(self, seq, handle):
        if handle.get_comm_state() != actionlib.CommState.DONE:
            return
        succeeded = handle.get_goal_status() == GoalStatus.SUCCEEDED
        with self.lock:
            if seq == self.seq:
                self.runner.on_result(succeeded, rospy.get_time())


class Outputs(object):
    """What the inspector says besides goals: ``cmd_vel``, its ``~phase``, its ``~tokens`` in rviz."""

    def __init__(self, frame_id, exit_when_finished):
        self.frame_id = frame_id
        self.exit_when_finished = exit_when_finished
        self.cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        # The mission's phase (localizing, touring, done), for progress displays and recorders.
        self.phase_pub = rospy.Publisher("~phase", String, queue_size=1, latch=True)
        self.marker_pub = rospy.Publisher("~tokens", MarkerArray, queue_size=1, latch=True)

    def command(self, linear, angular):
        twist = Twist()
        twist.linear.x, twist.angular.z = linear, angular
        self.cmd_pub.publish(twist)

    def stop(self):
        self.cmd_pub.publish(Twist())

    def phase(self, name):
        self.phase_pub.publish(String(name))

    def tokens(self, visited, goal=None):
        """Visited tokens green (namespace visited, in visiting order), the goal red.

        visited: [(name, (x, y))]; goal: (name, (x, y)) or None.
        """
        # Each message is the whole picture: the DELETEALL first clears an old goal.
        markers = MarkerArray(markers=[Marker(action=Marker.DELETEALL)])
        points = [(name, xy, (0.1, 0.8, 0.1), VISITED_NAMESPACE) for name, xy in visited]
        if goal is not None:
            points.append((goal[0], goal[1], (0.9, 0.1, 0.1), "goal"))
        for name, (x, y), (r, g, b), namespace in points:
            markers.markers.append(marker(namespace, name, Marker.CUBE, (x, y, 0.0), (0.10, 0.10, 0.01),
                                          (r, g, b, 1.0), self.frame_id, rospy.Time.now()))
        self.marker_pub.publish(markers)

    def finished(self, given_up=(), linger=None):
        """No token left: stand still, say Finished (all visited) or which were given up, run
        linger() if given (a team robot: TeamWay.linger); exit when exit_when_finished, else stay
        until Ctrl-C."""
        self.stop()
        self.phase(DONE)
        if given_up:
            rospy.logerr("inspector: stopped without tokens %s: the robot could not reach them (a wall moved?)",
                         ", ".join(map(str, given_up)))
        else:
            rospy.loginfo("Finished")
            print("Finished", flush=True)
        if linger is not None:
            linger()
        if self.exit_when_finished:
            rospy.sleep(FAREWELL)   # publishing is asynchronous: "done" gets time to reach the subscribers
        else:
            rospy.spin()
