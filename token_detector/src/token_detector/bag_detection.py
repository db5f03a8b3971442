"""Token detections in a recorded ROS 1 bag, read with the pure-Python rosbags library.

detect_from_bag's work, apart from its command line: the bag's camera and
Pixy connections checked against the message definitions this workspace
decodes with, and RaspicamDetector and PixycamDetector run over them.
"""

import os
import struct
import sys

try:
    from rosbags.rosbag1 import Reader, ReaderError
    from rosbags.serde import SerdeError
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore
except ImportError as error:   # reported by detect_in_bag as one line, not at import
    ROSBAGS_MISSING = error
else:
    ROSBAGS_MISSING = None

from token_detector.mission import read_sections
from token_detector.pixy_detector import blocks_of
from token_detector.raspicam_detector import decode_jpeg

COMPRESSED_IMAGE = "sensor_msgs/msg/CompressedImage"
PIXY_DATA = "pixy_msgs/msg/PixyData"


class BagError(Exception):
    """A problem with the input that ends the run with one line."""


def pixy_typestore(msg_dir):
    """A ROS 1 Noetic typestore that knows PixyBlock and PixyData from pixy_msgs' msg_dir."""
    typestore = get_typestore(Stores.ROS1_NOETIC)
    types = {}
    for name in ("PixyBlock", "PixyData"):
        path = os.path.join(msg_dir, name + ".msg")
        try:
            with open(path) as stream:
                types.update(get_types_from_msg(stream.read(), "pixy_msgs/msg/" + name))
        except (IOError, OSError) as error:
            raise BagError("%s: cannot read the message definition: %s" % (path, error.strerror))
    typestore.register(types)
    return typestore


def detector_params(path):
    """The raspicam and pixy sections of a parameter YAML ({} each without --params)."""
    if path is None:
        return {}, {}
    try:
        sections = read_sections(path, ("raspicam", "pixy"))
    except ValueError as error:
        raise BagError(str(error))
    return sections["raspicam"], sections["pixy"]


def seconds(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def topic_connections(reader, typestore, topic, msgtype):
    """The bag's connections of topic; BagError if they carry another type or definition."""
    connections = [c for c in reader.connections if c.topic == topic]
    # The md5 of the definition we decode with; a bag written with another one would
    # decode into garbage.
    _, md5 = typestore.generate_msgdef(msgtype)
    for connection in connections:
        if connection.msgtype != msgtype:
            raise BagError("%s: %s carries %s, expected %s"
                           % (reader.path, topic, connection.msgtype, msgtype))
        if connection.digest != md5:
            raise BagError("%s: %s has %s with md5 %s, expected %s"
                           % (reader.path, topic, msgtype, connection.digest, md5))
    return connections


def detect(reader, typestore, args, camera, pixy):
    """Camera detections and Pixy transitions of an open bag, as plain dicts.

    args: camera_topic, pixy_topic and every (use every Nth camera frame).
    """
    camera_connections = topic_connections(reader, typestore, args.camera_topic, COMPRESSED_IMAGE)
    pixy_connections = topic_connections(reader, typestore, args.pixy_topic, PIXY_DATA)
    if not camera_connections and not pixy_connections:
        topics = ", ".join(sorted(set(c.topic for c in reader.connections))) or "none"
        raise BagError("%s: neither %s nor %s is in the bag (topics: %s)"
                       % (reader.path, args.camera_topic, args.pixy_topic, topics))
    for topic, connections in ((args.camera_topic, camera_connections),
                               (args.pixy_topic, pixy_connections)):
        if not connections:
            print("detect_from_bag: note: no %s in %s" % (topic, reader.path), file=sys.stderr)
    result = {"camera": [], "pixy": [], "frames": 0, "corrupt_frames": 0}
    camera_ids = set(c.id for c in camera_connections)
    frame_index = 0
    for connection, timestamp, raw in reader.messages(camera_connections + pixy_connections):
        msg = typestore.deserialize_ros1(raw, connection.msgtype)
        if connection.id in camera_ids:
            frame_index += 1
            if (frame_index - 1) % args.every:
                continue
            result["frames"] += 1
            image = decode_jpeg(msg.data)
            if image is None:
                result["corrupt_frames"] += 1
                print("detect_from_bag: skipping a corrupt frame at %.3f s" % seconds(msg.header.stamp),
                      file=sys.stderr)
                continue
            for d in camera.detect(image):
                result["camera"].append({"stamp": seconds(msg.header.stamp), "x": d.x, "y": d.y,
                                         "distance": d.distance, "angle": d.angle})
        else:
            was_on = pixy.on_token
            if pixy.update(blocks_of(msg)) != was_on:
                result["pixy"].append({"stamp": timestamp * 1e-9, "on_token": pixy.on_token})
    return result


def detect_in_bag(path, pixy_msg_dir, args, camera, pixy):
    """detect() on the bag at path; BagError for a bag rosbags cannot read."""
    if ROSBAGS_MISSING is not None:
        raise BagError("cannot import rosbags (%s): pip install rosbags==0.9.23" % ROSBAGS_MISSING)
    typestore = pixy_typestore(pixy_msg_dir)
    try:
        with Reader(path) as reader:
            return detect(reader, typestore, args, camera, pixy)
    except (ReaderError, SerdeError) as error:
        raise BagError("%s: not a readable ROS 1 bag: %s" % (path, error))
    except (AssertionError, IndexError, KeyError, ValueError, struct.error) as error:
        # rosbags' record parsing and deserialization trip over these on a damaged bag.
        raise BagError("%s: damaged bag: %s" % (path, error or type(error).__name__))
