"""tools/setup.sh on the robot's machines (Ubuntu 20.04, Noetic), read in a dry run.

The dry run prints every command instead of running it, so the Ubuntu path can be checked
here on Debian: what each role installs, fetches, patches and builds, and where.
"""
import os
import subprocess
import xml.etree.ElementTree as ElementTree

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture(scope='module')
def catkin_ws(tmp_path_factory):
    """A catkin workspace as the README has the user make it: ~/catkin_ws/src/token_mission."""
    ws = tmp_path_factory.mktemp('home') / 'catkin_ws'
    (ws / 'src').mkdir(parents=True)
    os.symlink(ROOT, str(ws / 'src' / 'token_mission'))
    return ws


def dry_run(catkin_ws, role):
    script = catkin_ws / 'src' / 'token_mission' / 'tools' / 'setup.sh'
    result = subprocess.run(['bash', str(script), '--dry-run', '--system', 'ubuntu-20.04', '--role', role],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                            env=dict(os.environ, TOKEN_UPSTREAM='/nonexistent'))
    assert result.returncode == 0, result.stdout
    return [line[2:] for line in result.stdout.splitlines() if line.startswith('+ ')]


def command(commands, start):
    found = [c for c in commands if c.startswith(start)]
    assert found, '%r not among:\n%s' % (start, '\n'.join(commands))
    return found[0]


def rosdep_paths(commands):
    words = command(commands, 'rosdep install').split()
    return words[words.index('--from-paths') + 1:words.index('--ignore-src')]


def declared(package_dir):
    root = ElementTree.parse(os.path.join(package_dir, 'package.xml')).getroot()
    return {e.text for e in root if e.tag.endswith('depend')}


@pytest.mark.parametrize('role', ['remote', 'robot'])
def test_rosdep_knows_noetic_although_it_is_end_of_life(catkin_ws, role):
    commands = dry_run(catkin_ws, role)
    assert 'rosdep update --include-eol-distros' in commands
    assert command(commands, 'as_root rosdep init')
    assert '--rosdistro noetic' in command(commands, 'rosdep install')


@pytest.mark.parametrize('role', ['remote', 'robot'])
def test_builds_the_catkin_workspace_the_readme_creates(catkin_ws, role):
    commands = dry_run(catkin_ws, role)
    assert command(commands, 'catkin_make').startswith('catkin_make -C %s ' % catkin_ws)


def test_env_sources_that_workspace_and_sets_the_models(catkin_ws):
    devel = catkin_ws / 'devel'
    devel.mkdir(exist_ok=True)
    (devel / 'setup.bash').write_text('export SOURCED_WORKSPACE=%s\n' % catkin_ws)
    env_sh = catkin_ws / 'src' / 'token_mission' / 'tools' / 'env.sh'
    out = subprocess.check_output(
        ['bash', '-c', 'unset TURTLEBOT3_MODEL LDS_MODEL; source %s; '
                       'echo "$SOURCED_WORKSPACE $TURTLEBOT3_MODEL $LDS_MODEL"' % env_sh],
        universal_newlines=True)
    assert out.split() == [str(catkin_ws), 'burger', 'LDS-01']


def test_remote_pc_installs_the_navigation_its_launch_files_start(catkin_ws):
    paths = rosdep_paths(dry_run(catkin_ws, 'remote'))
    names = {os.path.basename(p) for p in paths}
    assert {'token_detector', 'token_inspector', 'current_pos', 'pixy_msgs'} <= names
    # The robot's drivers need the Raspberry Pi's libraries; the remote PC does not run them.
    assert 'token_bringup' not in names
    # custom_slam.launch starts gmapping through turtlebot3_slam (which does not depend on it).
    assert {'gmapping', 'turtlebot3_slam', 'turtlebot3_bringup'} <= declared(os.path.join(ROOT, 'token_detector'))
    # custom_navigation.launch: map_server, amcl and move_base with the planners the params name.
    assert {'map_server', 'amcl', 'move_base', 'dwa_local_planner', 'global_planner', 'turtlebot3_navigation',
            'turtlebot3_bringup'} <= declared(os.path.join(ROOT, 'token_inspector'))


def test_robot_fetches_patches_and_builds_its_drivers(catkin_ws):
    commands = dry_run(catkin_ws, 'robot')
    src = catkin_ws / 'src'
    for name in ('hls_lfcd_lds_driver', 'raspicam_node', 'pixy_ros'):
        assert any(c.startswith('git clone') and c.endswith(' %s' % (src / name)) for c in commands), name
    assert 'touch %s' % (src / 'pixy_ros' / 'pixy_msgs' / 'CATKIN_IGNORE') in commands
    assert command(commands, 'patch -p1 -d %s' % (src / 'pixy_ros')).endswith('token_bringup/patches/pixy_node.patch')
    assert 'UbiquityRobotics/rosdep/master/raspberry-pi.yaml' in command(commands, 'as_root sh -c echo "yaml')
    paths = rosdep_paths(commands)
    assert str(src / 'raspicam_node') in paths and str(src / 'pixy_ros') in paths
    assert os.path.join(ROOT, 'token_bringup') in [os.path.realpath(p) for p in paths]
    assert {'turtlebot3_bringup', 'hls_lfcd_lds_driver', 'raspicam_node', 'pixy_node'} <= declared(
        os.path.join(ROOT, 'token_bringup'))
    assert command(commands, 'as_root install -m 644 %s' % (src / 'pixy_ros')).endswith('/etc/udev/rules.d/pixy.rules')
    assert command(commands, 'as_root install -m 644 /opt/ros/noetic/share/turtlebot3_bringup/99-turtlebot3-cdc.rules')
    assert 'as_root udevadm control --reload-rules' in commands
    assert '--only-pkg-with-deps token_bringup' in command(commands, 'catkin_make')


def test_debian_refuses_the_robot_roles():
    result = subprocess.run(['bash', os.path.join(ROOT, 'tools', 'setup.sh'), '--dry-run', '--system', 'debian-12',
                             '--role', 'robot'], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    assert result.returncode == 2
