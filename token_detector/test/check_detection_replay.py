#!/usr/bin/env python3
"""Replay of a drive over a token: the detectors and the image_viewer node against the truth.

detection_replay.test plays fixtures/detection_drive.bag (made by
make_detection_bag.py) with `rosbag play --pause` into the image_viewer
node (headless) and this checker. Before un-pausing the player, the checker
sends the viewer one raw Gazebo-style frame and waits for its annotated
reply, so the viewer is known to be up and listening.

Then it checks, with the truth in fixtures/detection_drive.json:
- the replayed Pixy messages still carry the driver quirk, and
  PixycamDetector on them says "on token" exactly while the Pixy is over it;
- RaspicamDetector on the replayed frames puts every wholly visible token
  within 3 cm of its true position, and finds nothing that is not a token;
- the viewer annotated the replayed frames: drawings exactly where the
  detector finds red, the unchanged frame elsewhere, no output for the
  corrupt frame, and the raw frame converted from RGB.
"""
import json
import math
import os
import threading
import time
import unittest

import cv2
import numpy as np
import rosbag
import rosgraph
import rospkg
import rospy
import rostest
from sensor_msgs.msg import CompressedImage, Image
from std_srvs.srv import SetBool

from pixy_msgs.msg import PixyData
from token_detector.pixy_detector import PixycamDetector, block_offset, blocks_of
from token_detector.raspicam_detector import (GroundProjection, RaspicamDetector, decode_jpeg,
                                              colour_blobs, colour_mask)

PACKAGE_DIR = rospkg.RosPack().get_path("token_detector")
FIXTURE = os.path.join(PACKAGE_DIR, "test", "fixtures", "detection_drive")
GRID_CSV = os.path.join(PACKAGE_DIR, "config", "camera_grid_410x308.csv")
VIEWER = "/image_viewer"
PLAYER_PAUSE = "/player/pause_playback"
CAMERA_TOLERANCE = 0.03    # m, a wholly visible token's detected floor position
NOT_A_TOKEN = 0.10         # m, a detection this far from every token is a false one
PIXY_MARGIN = 0.01         # m, block centres round to whole Pixy pixels (~0.3 mm) and more
PROBE_STAMP = rospy.Time(1000)   # the raw probe frame's stamp, far from the bag's
DETECTION_BGR = (0, 255, 0)      # image_viewer's colour of a detection marker
MARKER_REACH = 7                 # px, half the marker's size and its line width
WAIT = 60.0                # s; only bounds a hang, nothing is asserted about time


def to_world(pose, point):
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return x + c * point[0] - s * point[1], y + s * point[0] + c * point[1]


def bgr_of(msg):
    """BGR array of a bgr8 sensor_msgs/Image."""
    return np.frombuffer(bytes(msg.data), dtype=np.uint8).reshape(msg.height, msg.width, 3)


def marker_pixels(image):
    """(N, 2) x, y of the pixels in the detection marker colour."""
    return np.argwhere(np.all(image == DETECTION_BGR, axis=2))[:, ::-1]


def on_blobs(pixels, blobs, reach=MARKER_REACH):
    """Whether every pixel lies within reach of the bounding box of some blob."""
    boxes = [cv2.boundingRect(blob.reshape(-1, 1, 2)) for blob in blobs]
    return all(any(x - reach <= u < x + w + reach and y - reach <= v < y + h + reach
                   for x, y, w, h in boxes) for u, v in pixels)


def wait_for(condition, timeout=WAIT):
    deadline = time.time() + timeout
    while not condition() and time.time() < deadline and not rospy.is_shutdown():
        time.sleep(0.05)
    return condition()


class Replay(object):
    """Everything the checker received, collected from the callbacks."""

    def __init__(self, truth):
        self.truth = truth
        self.lock = threading.Lock()
        self.camera = []       # (stamp in s, JPEG bytes), in arrival order
        self.pixy = []         # PixyData messages, in arrival order
        self.annotated = {}    # stamp in s -> sensor_msgs/Image from the viewer
        self.camera_sub = rospy.Subscriber(truth["camera_topic"], CompressedImage, self.on_camera,
                                           queue_size=100, buff_size=2 ** 24)
        self.pixy_sub = rospy.Subscriber(truth["pixy_topic"], PixyData, self.on_pixy,
                                         queue_size=1000)
        rospy.Subscriber(VIEWER + "/annotated", Image, self.on_annotated, queue_size=100,
                         buff_size=2 ** 24)
        self.probe_pub = rospy.Publisher("/camera/rgb/image_raw", Image, queue_size=1)

    def on_camera(self, msg):
        with self.lock:
            self.camera.append((msg.header.stamp.to_sec(), bytes(msg.data)))

    def on_pixy(self, msg):
        with self.lock:
            self.pixy.append(msg)

    def on_annotated(self, msg):
        with self.lock:
            self.annotated[round(msg.header.stamp.to_sec(), 3)] = msg

    def probe(self, rgb):
        """Send the raw frame until the viewer answers with its annotated copy."""
        msg = Image(height=rgb.shape[0], width=rgb.shape[1], encoding="rgb8", step=rgb.shape[1] * 3,
                    data=rgb.tobytes())
        msg.header.stamp = PROBE_STAMP

        def answered():
            if round(PROBE_STAMP.to_sec(), 3) in self.annotated:
                return True
            self.probe_pub.publish(msg)
            time.sleep(0.5)
            return False
        return wait_for(answered)

    def play(self):
        """Un-pause the player once the viewer and this checker listen to it."""
        camera = self.truth["camera_topic"]

        def listening():
            _, subscribers, _ = rosgraph.Master(rospy.get_name()).getSystemState()
            viewer = any(topic == camera and VIEWER in nodes for topic, nodes in subscribers)
            return (viewer and self.camera_sub.get_num_connections() > 0
                    and self.pixy_sub.get_num_connections() > 0)
        if not wait_for(listening):
            return False
        rospy.wait_for_service(PLAYER_PAUSE, WAIT)
        rospy.ServiceProxy(PLAYER_PAUSE, SetBool)(False)
        frames = len(self.truth["camera"]) + len(self.truth["corrupt_camera_stamps"])
        last = round(self.truth["camera"][-1]["stamp"], 3)
        return wait_for(lambda: len(self.camera) >= frames and len(self.pixy) >= len(self.truth["pixy"])
                        and last in self.annotated)


def first_frame_with_token(truth):
    """RGB image of the first recorded frame that shows a token whole, read from the bag."""
    wanted = next(frame["stamp"] for frame in truth["camera"] if frame["in_view"])
    with rosbag.Bag(FIXTURE + ".bag") as bag:
        for _, msg, _ in bag.read_messages(topics=[truth["camera_topic"]]):
            if abs(msg.header.stamp.to_sec() - wanted) < 1e-3:
                return cv2.cvtColor(decode_jpeg(msg.data), cv2.COLOR_BGR2RGB)
    raise AssertionError("the fixture bag lacks the frame at %.3f s" % wanted)


class DetectionReplayTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(FIXTURE + ".json") as stream:
            cls.truth = json.load(stream)
        cls.tokens = cls.truth["tokens"]
        cls.camera_detector = RaspicamDetector(GroundProjection.from_grid_csv(GRID_CSV),
                                               **rospy.get_param("~raspicam", {}))
        cls.pixy_params = rospy.get_param("~pixy", {})
        cls.replay = Replay(cls.truth)
        cls.probe_rgb = first_frame_with_token(cls.truth)
        cls.probe_answered = cls.replay.probe(cls.probe_rgb)
        cls.played = cls.probe_answered and cls.replay.play()

    def setUp(self):
        self.assertTrue(self.probe_answered, "image_viewer never answered the raw probe frame")
        self.assertTrue(self.played, "the replay did not complete: %d camera, %d pixy messages, "
                        "%d annotated frames" % (len(self.replay.camera), len(self.replay.pixy),
                                                 len(self.replay.annotated)))

    def nearest_token(self, point):
        return min(self.tokens, key=lambda t: math.hypot(t["x"] - point[0], t["y"] - point[1]))

    def frames(self):
        """(truth entry, decoded frame) of every replayed camera frame that is a whole JPEG."""
        by_stamp = dict((round(frame["stamp"], 3), frame) for frame in self.truth["camera"])
        for stamp, jpeg in self.replay.camera:
            if round(stamp, 3) in by_stamp:
                yield by_stamp[round(stamp, 3)], decode_jpeg(jpeg)

    def test_pixy_replay_keeps_the_driver_quirk(self):
        truth = self.truth["pixy"]
        self.assertEqual(len(self.replay.pixy), len(truth))
        for msg, expected in zip(self.replay.pixy, truth):
            self.assertEqual(len(msg.blocks) == 0, expected["empty"] or not expected["under"])
            if msg.blocks:
                self.assertAlmostEqual(msg.header.stamp.to_sec(), expected["stamp"], places=6)
            else:
                self.assertEqual(msg.header.stamp, rospy.Time(0))
        # The fixture is only a test of the debounce if empties come while over the token.
        self.assertGreaterEqual(sum(1 for e in truth if e["under"] and e["empty"]), 5)

    def test_pixy_on_token_exactly_over_the_token(self):
        detector = PixycamDetector(**self.pixy_params)
        truth = self.truth["pixy"]
        states, seen = [], []
        for index, (msg, expected) in enumerate(zip(self.replay.pixy, truth)):
            states.append(detector.update(blocks_of(msg)))
            if detector.last_block is None:
                continue
            seen.append(index)
            # The block's floor point lies on the token the Pixy is over.
            x, y = to_world(expected["pose"], block_offset(detector.last_block))
            token = self.nearest_token((x, y))
            self.assertIn(token["name"], expected["under"])
            half = token["size"] / 2.0 + PIXY_MARGIN
            self.assertLessEqual(max(abs(x - token["x"]), abs(y - token["y"])), half)
        self.assertTrue(seen, "the Pixy never saw the token")
        # On token all the way across, through the empty messages...
        self.assertTrue(all(states[seen[0]:seen[-1] + 1]))
        # ...and only while the token was under the Pixy in the last empty_limit messages.
        for index, on_token in enumerate(states):
            recent = truth[max(0, index - detector.empty_limit + 1):index + 1]
            if on_token:
                self.assertTrue(any(entry["under"] for entry in recent), "on token at %d" % index)
        self.assertEqual([a != b for a, b in zip(states, states[1:])].count(True), 2,
                         "expected one on and one off transition")
        self.assertFalse(states[-1])

    def test_camera_detections_match_the_true_tokens(self):
        checked = 0
        for frame, image in self.frames():
            self.assertIsNotNone(image, "frame %.2f s no longer decodes" % frame["stamp"])
            found = [to_world(frame["pose"], (d.x, d.y)) for d in self.camera_detector.detect(image)]
            for point in found:
                token = self.nearest_token(point)
                self.assertLess(math.hypot(token["x"] - point[0], token["y"] - point[1]),
                                NOT_A_TOKEN, "frame %.2f s: detection at %s" % (frame["stamp"], point))
            for token in self.tokens:
                if token["name"] not in frame["in_view"]:
                    continue
                errors = [math.hypot(token["x"] - x, token["y"] - y) for x, y in found]
                self.assertTrue(errors, "frame %.2f s misses token %d" % (frame["stamp"], token["name"]))
                self.assertLess(min(errors), CAMERA_TOLERANCE, "frame %.2f s" % frame["stamp"])
                checked += 1
        self.assertGreaterEqual(checked, 15)

    def test_corrupt_frame_is_replayed_and_refused(self):
        corrupt = [round(s, 3) for s in self.truth["corrupt_camera_stamps"]]
        jpegs = [jpeg for stamp, jpeg in self.replay.camera if round(stamp, 3) in corrupt]
        self.assertEqual(len(jpegs), len(corrupt))
        for jpeg in jpegs:
            self.assertIsNone(self.camera_detector.detect_jpeg(jpeg))
        for stamp in corrupt:
            self.assertNotIn(stamp, self.replay.annotated)

    def test_viewer_annotates_the_replayed_frames(self):
        annotated = with_markers = 0
        for frame, image in self.frames():
            msg = self.replay.annotated.get(round(frame["stamp"], 3))
            if msg is None:
                continue   # the viewer keeps only the newest frame when it falls behind
            annotated += 1
            self.assertEqual((msg.encoding, msg.width, msg.height, msg.step), ("bgr8", 410, 308, 1230))
            drawn = bgr_of(msg)
            detector = self.camera_detector
            blobs = colour_blobs(colour_mask(image, detector.ranges, detector.kernel_size), detector.min_area)
            if not blobs:
                self.assertTrue(np.array_equal(drawn, image), "frame %.2f s changed" % frame["stamp"])
            markers = marker_pixels(drawn)
            # A detection's marker sits on its red blob, and only detections get one.
            self.assertEqual(len(markers) > 0, bool(detector.detect(image)))
            self.assertTrue(on_blobs(markers, blobs), "frame %.2f s: marker off the token" % frame["stamp"])
            with_markers += len(markers) > 0
        self.assertGreaterEqual(annotated, len(self.truth["camera"]) // 2)
        self.assertGreater(with_markers, 0)

    def test_viewer_converts_raw_rgb_frames(self):
        msg = self.replay.annotated[round(PROBE_STAMP.to_sec(), 3)]
        drawn = bgr_of(msg)
        expected = cv2.cvtColor(self.probe_rgb, cv2.COLOR_RGB2BGR)
        self.assertEqual(drawn.shape, expected.shape)
        # Only the drawings differ; an RGB frame taken for BGR would differ almost everywhere.
        changed = np.any(drawn != expected, axis=2).mean()
        self.assertGreater(changed, 0.0)
        self.assertLess(changed, 0.05)
        self.assertGreater(len(marker_pixels(drawn)), 0)


if __name__ == "__main__":
    rospy.init_node("check_detection_replay")
    rostest.rosrun("token_detector", "detection_replay", DetectionReplayTest)
