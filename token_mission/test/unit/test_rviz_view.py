import os

import numpy as np
import pytest

from token_mission.rviz_view import (colour_count, content_share, parse_colour, read_displays,
                                     topic_problems)

CONFIG = """
Visualization Manager:
  Displays:
    - Class: rviz/Grid
      Name: Grid
      Enabled: true
    - Class: rviz/Path
      Name: plan
      Enabled: true
      Topic: /move_base/GlobalPlanner/plan
      Color: 25; 255; 0
    - Class: rviz/Group
      Name: off group
      Enabled: false
      Displays:
        - Class: rviz/MarkerArray
          Name: tokens
          Enabled: true
          Marker Topic: /tokens
    - Class: rviz/Image
      Name: camera
      Enabled: true
      Image Topic: /image_viewer/annotated
"""


def test_displays_with_topics_colours_and_groups():
    displays = {display.name: display for display in read_displays(CONFIG)}
    assert displays['plan'].cls == 'rviz/Path'
    assert displays['plan'].topic == '/move_base/GlobalPlanner/plan'
    assert displays['plan'].colour == (25, 255, 0)
    assert displays['camera'].topic == '/image_viewer/annotated'
    assert displays['tokens'].topic == '/tokens'
    assert not displays['tokens'].enabled   # its group is off
    assert displays['Grid'].topic is None


def test_topic_problems_name_missing_and_mistyped_topics():
    displays = read_displays(CONFIG)
    assert topic_problems(displays, {'/move_base/GlobalPlanner/plan': 'nav_msgs/Path',
                                     '/image_viewer/annotated': 'sensor_msgs/Image'}) == []
    problems = topic_problems(displays, {'/move_base/GlobalPlanner/plan': 'nav_msgs/Odometry'})
    assert len(problems) == 2
    assert 'plan' in problems[0] and 'nav_msgs/Odometry' in problems[0]
    assert 'nothing publishes /image_viewer/annotated' in problems[1]


def test_parse_colour():
    assert parse_colour('255; 25; 0') == (255, 25, 0)
    with pytest.raises(ValueError):
        parse_colour('255; 25')


def test_content_and_colour_count():
    view = np.full((10, 10, 3), 40, dtype=np.uint8)
    assert content_share(view) == (1, 0.0)
    view[0, :5] = (250, 30, 5)
    view[1, :3] = (230, 25, 25)
    colours, content = content_share(view)
    assert colours == 3 and content == pytest.approx(0.08)
    assert colour_count(view, (255, 25, 0), 12) == 5
    assert colour_count(view, (229, 25, 25), 12) == 3


@pytest.mark.parametrize('config', ['token_inspector/rviz/phase2.rviz', 'token_detector/rviz/phase1.rviz',
                                    'labyrinth_sim/rviz/simulation.rviz'])
def test_shipped_configs_read(config):
    root = os.path.join(os.path.dirname(__file__), '..', '..', '..')
    with open(os.path.join(root, config)) as text:
        displays = read_displays(text.read())
    assert any(display.topic for display in displays)


def test_phase2_view_has_every_layer_of_issue_7():
    # The topics as the phase 2 nodes publish them (rostopic list of launch/sim_phase2.launch: the
    # real move_base's GlobalPlanner plans on its own topic).
    wanted = {('rviz/Map', '/map'), ('rviz/LaserScan', '/scan'), ('rviz/PoseArray', '/particlecloud'),
              ('rviz/PoseWithCovariance', '/amcl_pose'), ('rviz/Path', '/move_base/GlobalPlanner/plan'),
              ('rviz/MarkerArray', '/inspector/tokens')}
    root = os.path.join(os.path.dirname(__file__), '..', '..', '..')
    with open(os.path.join(root, 'token_inspector', 'rviz', 'phase2.rviz')) as text:
        displays = read_displays(text.read())
    shown = {(display.cls, display.topic) for display in displays if display.enabled}
    assert wanted - shown == set()
    pose = next(display for display in displays if display.cls == 'rviz/PoseWithCovariance')
    assert pose.settings['Covariance']['Value'] is True
