"""Every robot and remote-PC launch file resolves with the upstream packages installed.

roslaunch loads each file as the user starts it (includes, $(find), $(env), the xacro
command that makes the Burger's robot_description) and every node it would start must
name an executable that exists. Needs the workspace built on the underlay and sourced
(tools/env.sh). Only what cannot exist on this machine may be missing, listed below.
"""
import os

import pytest
import roslaunch.config
import roslaunch.core
import roslib.packages

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Node types that cannot be had on Debian 12 / x86, with the reason.
MISSING_HERE = {
    ('raspicam_node', 'raspicam_node'): "needs the Raspberry Pi's camera libraries (libraspberrypi, MMAL)",
    ('rosserial_python', 'serial_node.py'): 'the serial link to the OpenCR board: neither Debian nor '
                                            'shared/upstream has rosserial',
}

ROBOT = [('launch/robot_bringup.launch', []), ('token_bringup/launch/camera.launch', [])]
REMOTE = [
    ('launch/remote_phase1.launch', ['num_tokens:=3']),
    ('launch/remote_phase1.launch', ['num_tokens:=3', 'search_driver:=move_base']),
    ('launch/remote_phase2.launch', []),
    ('token_detector/launch/custom_slam.launch', []),
    ('token_detector/launch/token_detector.launch', ['num_tokens:=3']),
    ('token_detector/launch/image_viewer.launch', []),
    ('token_inspector/launch/custom_navigation.launch', []),
    ('token_inspector/launch/move_base.launch', []),
    ('token_inspector/launch/find_path.launch', []),
    ('token_inspector/launch/scheduler.launch', []),
    ('token_inspector/launch/token_inspector.launch', []),
    ('current_pos/launch/launch_transformer.launch', []),
]


@pytest.fixture(autouse=True)
def turtlebot3_environment(monkeypatch):
    monkeypatch.setenv('TURTLEBOT3_MODEL', 'burger')
    monkeypatch.setenv('LDS_MODEL', 'LDS-01')


def nodes_of(path, args):
    try:
        config = roslaunch.config.load_config_default([(os.path.join(ROOT, path), args)], None)
    except roslaunch.core.RLException as error:
        pytest.fail('%s does not load: %s' % (path, error))
    return config.nodes


@pytest.mark.parametrize('path, args', ROBOT + REMOTE, ids=[p for p, _ in ROBOT + REMOTE])
def test_every_node_resolves(path, args):
    nodes = nodes_of(path, args)
    assert nodes, '%s starts no node' % path
    unresolved = ['%s/%s' % (n.package, n.type) for n in nodes
                  if (n.package, n.type) not in MISSING_HERE and not roslib.packages.find_node(n.package, n.type)]
    assert not unresolved, '%s: no executable for %s' % (path, ', '.join(unresolved))


def test_the_robot_starts_its_drivers():
    started = {(n.package, n.type) for n in nodes_of(*ROBOT[0])}
    assert {('hls_lfcd_lds_driver', 'hlds_laser_publisher'), ('pixy_node', 'pixy_node'),
            ('raspicam_node', 'raspicam_node'), ('rosserial_python', 'serial_node.py')} <= started


def test_the_remote_pc_starts_the_real_navigation():
    phase1 = {(n.package, n.type) for n in nodes_of(*REMOTE[0])}
    phase2 = {(n.package, n.type) for n in nodes_of(*REMOTE[2])}
    assert ('gmapping', 'slam_gmapping') in phase1
    phase1_move_base = {(n.package, n.type) for n in nodes_of(*REMOTE[1])}
    assert {('gmapping', 'slam_gmapping'), ('move_base', 'move_base')} <= phase1_move_base
    assert {('map_server', 'map_server'), ('amcl', 'amcl'), ('move_base', 'move_base')} <= phase2


def test_phase_1_in_the_simulator_can_drive_with_the_phase_2_move_base():
    args = ['num_tokens:=3', 'output_dir:=/tmp/unused', 'search_driver:=move_base']
    nodes = {(n.package, n.type) for n in nodes_of('launch/sim_phase1.launch', args)}
    assert {('gmapping', 'slam_gmapping'), ('move_base', 'move_base')} <= nodes
    phase1 = params_of('launch/sim_phase1.launch', args)
    assert phase1['/token_detector/search_driver'] == 'move_base'
    assert phase1['/move_base/DWAPlannerROS/forward_point_distance'] == 0.1   # phase 2's parameters
    # ...but its costmaps stop between goals: the mapping round trip has none, and gmapping needs the CPU.
    assert phase1['/move_base/shutdown_costmaps'] is True
    assert params_of('token_inspector/launch/custom_navigation.launch', [])['/move_base/shutdown_costmaps'] is False
    # By default the search drives in the detector, and no move_base runs in phase 1.
    default = nodes_of('launch/sim_phase1.launch', args[:2])
    assert not {n.type for n in default} & {'move_base'}


def test_the_camera_runs_as_the_seed_set_it_up():
    camera, = [n for n in nodes_of(*ROBOT[1]) if n.type == 'raspicam_node']
    config = roslaunch.config.load_config_default([os.path.join(ROOT, ROBOT[1][0])], None)
    params = {k.rsplit('/', 1)[1]: p.value for k, p in config.params.items() if k.startswith('/raspicam_node/')}
    assert (params['width'], params['height'], params['saturation'], params['awb_mode']) == (410, 308, 70, 'incandescent')
    assert params['camera_info_url'] == 'package://raspicam_node/camera_info/camerav2_410x308.yaml'
    assert camera.name == 'raspicam_node'   # images on /raspicam_node/image/compressed


def params_of(path, args):
    return {name: param.value for name, param in
            roslaunch.config.load_config_default([(os.path.join(ROOT, path), args)], None).params.items()}


def test_our_navigation_parameters_lie_over_turtlebot3s():
    slam = params_of('token_detector/launch/custom_slam.launch', ['open_rviz:=false'])
    assert slam['/turtlebot3_slam_gmapping/delta'] == 0.02                 # the seed's, TurtleBot3: 0.05
    assert slam['/turtlebot3_slam_gmapping/particles'] == 30               # gmapping's, TurtleBot3: 100
    assert slam['/turtlebot3_slam_gmapping/temporalUpdate'] == 0.5         # TurtleBot3's own
    nav = params_of('token_inspector/launch/custom_navigation.launch', ['open_rviz:=false'])
    assert nav['/amcl/odom_model_type'] == 'diff-corrected'                # TurtleBot3: diff
    assert nav['/amcl/laser_sigma_hit'] == 0.1                             # TurtleBot3: 0.2
    assert nav['/move_base/base_global_planner'] == 'global_planner/GlobalPlanner'
    assert nav['/move_base/base_local_planner'] == 'dwa_local_planner/DWAPlannerROS'
    assert (nav['/move_base/global_costmap/inflation_radius'], nav['/move_base/global_costmap/cost_scaling_factor'],
            nav['/move_base/local_costmap/inflation_radius'], nav['/move_base/local_costmap/cost_scaling_factor']) == (
        0.5, 20.0, 1.0, 40.0)                      # the seed's costmaps, but the global scaling (seed: 80)
    assert nav['/move_base/local_costmap/static_map'] is True                # TurtleBot3: false
    assert nav['/move_base/DWAPlannerROS/forward_point_distance'] == 0.1   # TurtleBot3: 0.325
