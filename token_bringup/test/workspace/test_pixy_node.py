"""pixy_node, built from the pinned pixy_ros as the robot builds it, speaks our pixy_msgs.

The robot's workspace builds jeskesen/pixy_ros's pixy_node against this repository's
pixy_msgs (the driver's own is ignored). This test does the same in a fresh workspace on
top of the sourced one: the pinned source from .rosinstall (offline tarball or clone),
token_bringup's patch, catkin_make; then it reads the md5sums that the built node and the
headers it compiled against carry. Needs the workspace built and sourced (tools/env.sh).
"""
import os
import subprocess

import pytest
import rospkg

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
SOURCES = os.path.join(ROOT, 'tools', 'sources.sh')
PIXY_DATA_MD5 = b'ef2e0586b5303fe53a804dd89384f7c8'
PIXY_BLOCK_MD5 = b'65437e5a4b3ebcdfa9a72d34e33d6dad'


@pytest.fixture(scope='module')
def pixy_ws(tmp_path_factory):
    ws = tmp_path_factory.mktemp('pixy_ws')
    src = ws / 'src'

    def sh(*args):
        result = subprocess.run(args, cwd=str(ws), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                universal_newlines=True)
        assert result.returncode == 0, '%s failed:\n%s' % (' '.join(args), result.stdout[-4000:])

    sh('bash', SOURCES, 'fetch', os.path.join(ROOT, '.rosinstall'), str(src), 'pixy_ros')
    sh('bash', SOURCES, 'prepare-pixy-ros', str(src / 'pixy_ros'))
    sh('catkin_make', '-C', str(ws), '--only-pkg-with-deps', 'pixy_node', '-DPYTHON_EXECUTABLE=/usr/bin/python3',
       '-DCATKIN_ENABLE_TESTING=OFF')
    return ws


def test_the_drivers_own_messages_are_ignored(pixy_ws):
    assert (pixy_ws / 'src' / 'pixy_ros' / 'pixy_msgs' / 'CATKIN_IGNORE').exists()
    assert not (pixy_ws / 'devel' / 'include' / 'pixy_msgs').exists()
    assert os.path.realpath(rospkg.RosPack().get_path('pixy_msgs')) == os.path.join(ROOT, 'pixy_msgs')


def test_the_node_publishes_the_drivers_md5sum(pixy_ws):
    node = pixy_ws / 'devel' / 'lib' / 'pixy_node' / 'pixy_node'
    assert os.access(str(node), os.X_OK)
    # ros::message_traits::MD5Sum<PixyData> is compiled in: what the node advertises.
    binary = node.read_bytes()
    assert PIXY_DATA_MD5 in binary


def test_the_headers_it_compiled_against_carry_the_drivers_md5sums(pixy_ws):
    # The first devel space on the prefix path with pixy_msgs headers: what catkin_make used.
    prefixes = [p for p in os.environ['CMAKE_PREFIX_PATH'].split(':')
                if os.path.isfile(os.path.join(p, 'include', 'pixy_msgs', 'PixyData.h'))]
    assert prefixes, 'no pixy_msgs headers on CMAKE_PREFIX_PATH: build and source the workspace'
    for name, md5 in (('PixyData.h', PIXY_DATA_MD5), ('PixyBlock.h', PIXY_BLOCK_MD5)):
        with open(os.path.join(prefixes[0], 'include', 'pixy_msgs', name), 'rb') as stream:
            assert md5 in stream.read(), name
