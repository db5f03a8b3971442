"""The message and service contract of ARCHITECTURE.md, field by field.

Other people's nodes and the real drivers speak these types, so a renamed
field or a changed type is a break even when everything here still builds.
"""
import pytest

from current_pos.msg import PoseInMap, PoseTF
from pixy_msgs.msg import PixyBlock, PixyData, Servo
from token_inspector.srv import GimmeGoal, GimmePath, GimmePathLength


def fields(msg_class):
    return list(zip(msg_class.__slots__, msg_class._slot_types))


def test_pixy_data_is_what_the_pixy_ros_driver_publishes():
    # jeskesen/pixy_ros master (the driver the seed names): a different md5 and pixy_node's
    # subscribers refuse each other's connections.
    assert PixyData._md5sum == 'ef2e0586b5303fe53a804dd89384f7c8'
    assert fields(PixyData) == [('header', 'std_msgs/Header'), ('blocks', 'pixy_msgs/PixyBlock[]')]


def test_pixy_block():
    assert PixyBlock._md5sum == '65437e5a4b3ebcdfa9a72d34e33d6dad'
    assert fields(PixyBlock) == [
        ('type', 'uint16'), ('signature', 'uint16'), ('roi', 'sensor_msgs/RegionOfInterest'),
        ('angle', 'float32')]
    # The driver's own spelling.
    assert (PixyBlock.NORMAL_SIGNITURE, PixyBlock.COLOR_CODE) == (0, 1)
    assert not hasattr(PixyBlock, 'NORMAL_SIGNATURE')


def test_pixy_servo():
    # pixy_node.cpp includes pixy_msgs/Servo.h: without it the driver does not build.
    assert fields(Servo) == [('channel', 'uint8'), ('position', 'uint16')]


def test_pose_in_map():
    assert fields(PoseInMap) == [('x', 'float32'), ('y', 'float32'), ('angle', 'float32')]


def test_pose_tf():
    assert fields(PoseTF) == [('header', 'std_msgs/Header'), ('mapPose', 'current_pos/PoseInMap'),
                              ('originalPose', 'geometry_msgs/Pose')]


@pytest.mark.parametrize('service, request_fields, response_fields', [
    (GimmeGoal, [('id_found', 'int64')], [('id', 'int64'), ('x', 'float64'), ('y', 'float64')]),
    (GimmePath, [('id_token', 'float64'), ('x', 'float64'), ('y', 'float64')], [('path', 'nav_msgs/Path')]),
    (GimmePathLength, [('id_token', 'int64'), ('x', 'float64'), ('y', 'float64')],
     [('path_length', 'float64')]),
])
def test_services(service, request_fields, response_fields):
    assert fields(service._request_class) == request_fields
    assert fields(service._response_class) == response_fields
