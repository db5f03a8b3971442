"""Each node's parameter file and the defaults in its code say the same.

A node reads its private parameters with the seed's values as defaults, and
its launch file loads param/NODE.yaml over them. Where both name a value
they must agree, or a node started without the launch file (rosrun, a
rostest) runs on other values than the launch file shows; and every key of
the file must be one the node reads, or a misspelt key is silently ignored.
Sections (a mapping of keyword arguments, as token_detector's
wall_following) are the library's to check: an unknown keyword stops the
node at start.
"""
import ast
import os

import pytest
import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

NODES = [  # (node script, the parameter file its launch file loads)
    ("current_pos/scripts/robot2map_conversion", "current_pos/param/robot2map_conversion.yaml"),
    ("token_detector/scripts/token_detector", "token_detector/param/token_detector.yaml"),
    # The wall followers' ~drive_scan is read by the ros_io helper the inspector calls.
    (("token_inspector/scripts/inspector", "token_inspector/src/token_inspector/ros_io.py"),
     "token_inspector/param/inspector.yaml"),
    ("token_inspector/scripts/pathfinder", "token_inspector/param/pathfinder.yaml"),
    ("token_inspector/scripts/teammate_scan", "token_inspector/param/teammate_scan.yaml"),
    ("token_inspector/scripts/team_planner", "token_inspector/param/team_planner.yaml"),
    # The team's claims are read by a ros_io helper the scheduler calls.
    (("token_inspector/scripts/scheduler_server", "token_inspector/src/token_inspector/ros_io.py"),
     "token_inspector/param/scheduler.yaml"),
]
NOT_A_LITERAL = object()


def private_params(script):
    """{name: default} of every ``get_param("~name", default)`` in script (NOT_A_LITERAL, None when absent)."""
    with open(os.path.join(ROOT, script)) as source:
        tree = ast.parse(source.read())
    found = {}
    for call in ast.walk(tree):
        if not (isinstance(call, ast.Call) and call.args and isinstance(call.args[0], ast.Constant)):
            continue
        name = call.args[0].value
        if not (isinstance(name, str) and name.startswith("~")):
            continue
        try:
            default = ast.literal_eval(call.args[1]) if len(call.args) > 1 else None
        except ValueError:
            default = NOT_A_LITERAL
        found[name[1:]] = default
    return found


@pytest.mark.parametrize("script, params", NODES)
def test_the_parameter_file_holds_only_what_the_node_reads_with_its_defaults(script, params):
    read = {}
    for source in ((script,) if isinstance(script, str) else script):
        read.update(private_params(source))
    with open(os.path.join(ROOT, params)) as stream:
        values = yaml.safe_load(stream) or {}
    unread = sorted(name for name, value in values.items() if name not in read and not isinstance(value, dict))
    assert not unread, "%s sets parameters %s reads nowhere" % (params, script)
    differ = dict((name, (value, read[name])) for name, value in values.items()
                  if not isinstance(value, dict) and read[name] is not NOT_A_LITERAL and read[name] != value)
    assert not differ, "%s and the defaults in %s disagree (file, code): %s" % (params, script, differ)


def test_defaults_are_read_from_the_get_param_calls(tmp_path):
    script = tmp_path / "node"
    script.write_text('import rospy\nrate = rospy.get_param("~control_rate", 10.0)\n'
                      'frame = rospy.get_param("~frame_id", FRAME)\n')
    assert private_params(str(script)) == {"control_rate": 10.0, "frame_id": NOT_A_LITERAL}
