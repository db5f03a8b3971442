"""The token_detector node's ROS I/O that is not a decision: its inputs, its outputs, its files.

The node wires these to token_detector.mission.TokenMission, which decides.
"""
import os
import sys
import tempfile
import threading
from collections import deque

import rospy
from geometry_msgs.msg import Twist, Vector3
from nav_msgs.msg import OccupancyGrid
from rospy.numpy_msg import numpy_msg
from sensor_msgs.msg import CompressedImage, LaserScan
from std_msgs.msg import String
from visualization_msgs.msg import Marker, MarkerArray

from current_pos.conversions import marker, occupancy_map_from_msg, planar_from_pose
from current_pos.msg import PoseTF
from grid_navigation.planar import compose
from map_files.map_io import MapError, save_map
from map_files.token_file import TokenFileError
from token_detector.mission_note import MissionNote
from pixy_msgs.msg import PixyData
from token_detector.percepts import percepts_from_scan, scan_returns
from token_detector.pixy_detector import block_offset, blocks_of
from token_detector.pose_history import PoseHistory, newest_placed

STALE_CAMERA = 0.5  # s; older detections no longer describe what is ahead
UNPLACED_KEPT = 100  # Pixy blocks (50 Hz) awaiting their pose: two seconds' worth
FRAMES_KEPT = 20    # camera frames (10 Hz) awaiting their pose: two seconds' worth
SCANS_KEPT = 10     # scans (5 Hz) awaiting their pose: two seconds' worth
TOKEN_NAMESPACE = 'token'   # marker namespace of the registered tokens (mission_recorder reads it)


def fatal(message, *args):
    rospy.logfatal('token_detector: ' + message, *args)
    sys.exit(1)


def standing_blind(inputs, node):
    """Look at inputs (an input_watch.InputWatch) now and log what it finds; True while the robot must stand."""
    verdict = inputs.check(rospy.get_time())
    if verdict.blind is not None:
        rospy.logwarn_throttle(5.0, '%s: %s; standing still until it is back' % (node, verdict.blind))
    if verdict.degraded is not None:
        rospy.logwarn_throttle(30.0, '%s: %s; driving on without it' % (node, verdict.degraded))
    if verdict.resumed is not None:
        rospy.loginfo('%s: inputs back after %.1f s; driving on', node, verdict.resumed)
    return verdict.blind is not None


def writable_directory(path):
    """path, created if needed, once a file could be written there; else the node stops with the reason."""
    try:
        if not os.path.isdir(path):
            os.makedirs(path)
        with tempfile.NamedTemporaryFile(dir=path):
            pass
    except (IOError, OSError) as error:
        fatal('cannot write to the output directory %s: %s', path, error)
    return path


class Senses(object):
    """The node's inputs: ``scan``, ``pose_tf``, the Raspberry Pi camera, the Pixy and the SLAM ``map``.

    camera: a RaspicamDetector; pixy: a PixycamDetector (fed every message:
    its debounce needs the empty ones too); inputs: an input_watch.RobotInputs,
    told of every message.
    """

    def __init__(self, camera, pixy, inputs):
        self.camera, self.pixy, self.inputs = camera, pixy, inputs
        self.scan = self.map_pose = self.map_msg = self.map = None
        self.poses = PoseHistory()
        self.odometry = PoseHistory()   # pose_tf's odometry poses: the kidnap watch's, which gmapping does not move
        self.pixy_points = []
        self.unplaced = deque(maxlen=UNPLACED_KEPT)  # (stamp, block offset) of Pixy blocks awaiting their pose
        self.frames = deque(maxlen=FRAMES_KEPT)     # (stamp, detections) of the camera's frames
        self.scans = deque(maxlen=SCANS_KEPT)       # (stamp, scan) for the kidnap watch
        self.lock = threading.Lock()    # unplaced, pixy_points and frames: the callbacks' and the loop's threads
        rospy.Subscriber('scan', LaserScan, self.on_scan, queue_size=1)
        rospy.Subscriber('pose_tf', PoseTF, self.on_pose, queue_size=1)
        rospy.Subscriber('raspicam_node/image/compressed', CompressedImage, self.on_image, queue_size=1,
                         buff_size=2 ** 20)
        rospy.Subscriber('my_pixy/block_data', PixyData, self.on_pixy, queue_size=50)
        # gmapping sends its whole 1000 x 1000 map every update: numpy_msg reads the cells as one
        # array, where the tuple of a plain message took 57 ms to read and convert.
        rospy.Subscriber('map', numpy_msg(OccupancyGrid), self.on_map, queue_size=1)

    def on_scan(self, msg):
        if self.inputs.heard_scan(rospy.get_time(), msg.ranges, msg.range_min, msg.range_max):
            self.scan = msg
            with self.lock:
                self.scans.append((msg.header.stamp.to_sec(), msg))

    def ready(self):
        """May the robot drive? Not before the first scan and map, nor while a needed input is missing."""
        if self.scan is None or self.map_msg is None:
            rospy.loginfo_throttle(10.0, 'token_detector: waiting for %s and the first map on %s',
                                   rospy.resolve_name('scan'), rospy.resolve_name('map'))
            return False
        return not standing_blind(self.inputs, 'token_detector')

    def on_pose(self, msg):
        self.inputs.heard('pose_tf', rospy.get_time())
        self.map_pose = (msg.mapPose.x, msg.mapPose.y, msg.mapPose.angle)
        self.poses.add(msg.header.stamp.to_sec(), self.map_pose)
        self.odometry.add(msg.header.stamp.to_sec(), planar_from_pose(msg.originalPose))
        self.place_pixy_blocks()

    def on_map(self, msg):
        self.map_msg = msg
        self.map = None     # converted when the control loop needs it

    def on_image(self, msg):
        detections = self.camera.detect_jpeg(bytes(msg.data))
        if detections is None:
            rospy.logwarn_throttle(5.0, 'token_detector: skipping a corrupt camera frame (%d bytes)', len(msg.data))
            return
        self.inputs.heard('camera', rospy.get_time())
        with self.lock:
            self.frames.append((msg.header.stamp.to_sec(), detections))

    def on_pixy(self, msg):
        self.inputs.heard('pixy', rospy.get_time())
        self.pixy.update(blocks_of(msg))
        last = self.pixy.last_block
        if last is not None:    # the driver stamps every message with blocks
            with self.lock:
                self.unplaced.append((msg.header.stamp.to_sec(), block_offset(last)))
        self.place_pixy_blocks()

    def place_pixy_blocks(self):
        """Put each Pixy block where the robot was when the Pixy saw it, once that pose has come.

        Odometry may come after the Pixy (a robot clock lagging the remote PC's, tf_delay in the
        simulator): placed with the newest pose instead, blocks landed up to 11 cm off, and phase 1
        registered false tokens.
        """
        newest = self.poses.newest()
        with self.lock:
            while self.unplaced and newest is not None and self.unplaced[0][0] <= newest:
                stamp, (x, y) = self.unplaced.popleft()
                self.pixy_points.append(compose(self.poses.at(stamp), (x, y, 0.0))[:2])

    def current_map(self):
        """The latest SLAM map as an OccupancyMap, converted once per message; None before the first."""
        if self.map is None and self.map_msg is not None:
            self.map = occupancy_map_from_msg(self.map_msg)
        return self.map

    def percepts(self):
        """Percepts of the latest scan, the camera's fresh detections and the Pixy's points since the last call.

        The detections are the newest frame's that the robot's pose of its time has come for, with
        that pose: placed with the newest pose while the odometry came 0.5 s late, camera sightings
        lay up to 11 cm off, and phase 1 found 2 of 3 tokens in 600 s on one seed of three.
        """
        now = rospy.Time.now()
        scan = self.scan
        # Where the robot was when the scan was taken, as move_base looks it up in tf; the pose at
        # the callback was up to 11.5 cm and 0.36 rad off at 4x, which put walls that far off.
        scan_pose = self.poses.at(scan.header.stamp.to_sec())
        with self.lock:
            pixy_points, self.pixy_points = self.pixy_points, []
            frame = newest_placed(self.frames, self.poses, STALE_CAMERA)
            placed = newest_placed(self.scans, self.odometry, STALE_CAMERA)
        detections, camera_pose = frame or ([], None)
        if placed is not None:
            msg, pose = placed
            placed = (msg.header.stamp.to_sec(),
                      scan_returns(msg.ranges, msg.angle_min, msg.angle_increment, msg.range_min, msg.range_max), pose)
        return percepts_from_scan(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_min,
                                  scan.range_max, pose=self.map_pose, detections=detections, camera_pose=camera_pose,
                                  on_token=self.pixy.on_token, pixy_points=pixy_points, scan_pose=scan_pose,
                                  placed_scan=placed,
                                  map=self.current_map(), time=now.to_sec())


class Outputs(object):
    """``cmd_vel``, the node's ``~phase`` and its ``~tokens`` in rviz, the saved map and the mission note."""

    def __init__(self, output_dir, map_name):
        self.map_base = os.path.join(output_dir, map_name)
        self.note = MissionNote(output_dir, rospy.get_param('/run_id', None))
        self.cmd_pub = rospy.Publisher('cmd_vel', Twist, queue_size=1)
        self.marker_pub = rospy.Publisher('~tokens', MarkerArray, queue_size=1, latch=True)
        # The mission's phase (mapping, searching, done), for progress displays and recorders.
        self.phase_pub = rospy.Publisher('~phase', String, queue_size=1, latch=True)

    def command(self, linear, angular):
        self.cmd_pub.publish(Twist(linear=Vector3(x=linear), angular=Vector3(z=angular)))

    def stop(self):
        self.cmd_pub.publish(Twist())

    def phase(self, name):
        self.phase_pub.publish(String(name))

    def tokens(self, tokens, sightings):
        """Registered tokens (red, numbered) and camera sightings still to visit (yellow)."""
        markers = MarkerArray(markers=[Marker(action=Marker.DELETEALL)])
        now = rospy.Time.now()
        for index, sighting in enumerate(sightings):
            markers.markers.append(marker('sighting', index, Marker.SPHERE, (sighting.x, sighting.y, 0.0),
                                          (0.06, 0.06, 0.06), (1.0, 0.85, 0.0, 0.8), 'map', now))
        for token in tokens:
            markers.markers.append(marker(TOKEN_NAMESPACE, token.name, Marker.CYLINDER, (token.x, token.y, 0.0),
                                          (0.10, 0.10, 0.01), (1.0, 0.0, 0.0, 0.9), 'map', now))
            label = marker('label', token.name, Marker.TEXT_VIEW_FACING, (token.x, token.y, 0.0),
                           (0.0, 0.0, 0.12), (1.0, 1.0, 1.0, 1.0), 'map', now, z=0.15)
            label.text = str(token.name)
            markers.markers.append(label)
        self.marker_pub.publish(markers)

    def take_over(self, registry, allowed, skip_roundtrip):
        """Take over registry's token file if an earlier detector of this mission left it (and allowed).

        Returns whether to skip the round trip: asked to, or that mission's is done. The note says
        so from now on."""
        done = self.note.previous() if allowed else None
        if done is not None:
            try:
                registry.take_over()
            except TokenFileError as error:
                fatal('cannot take over the tokens of this mission: %s (resume:=false starts anew)', error)
            rospy.loginfo('token_detector: taking over this mission from the detector before: %d tokens '
                          'registered, %s', len(registry), 'searching' if done else 'mapping again')
        self.note.write(skip_roundtrip or bool(done))
        return skip_roundtrip or bool(done)

    def end_mission(self):
        """This mission cannot be taken over by a detector started after this one (token_detector.mission_note)."""
        self.note.end()

    def save_map(self, grid):
        """Save grid (an OccupancyMap, or None before the first map) in map_server's format.

        Saved after the round trip: the note says so from now on."""
        self.note.write(True)
        if grid is None:
            rospy.logerr('token_detector: no map received on %s yet, nothing saved', rospy.resolve_name('map'))
            return
        try:
            path = save_map(self.map_base, grid)
        except (MapError, IOError, OSError) as error:
            rospy.logerr('token_detector: could not save the map: %s', error)
            return
        rospy.loginfo('token_detector: map saved to %s', path)
