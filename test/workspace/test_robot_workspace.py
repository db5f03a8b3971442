"""A robot workspace: layers 1 and 2 alone build, all their Python loads and their unit tests pass without the rest.

On the robot's remote PC the simulator and the evaluation may be left out (CATKIN_IGNORE).
Here a workspace of the other packages only is built on the underlay (or /opt/ros/noetic)
and, with its setup sourced instead of this workspace's, every module of layers 1 and 2 and
every module their node scripts import is imported: a use of layer 3 or 4 fails.
"""
import ast
import os
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "unit"))
from test_layers import LAYERS, ROOT, python_files  # noqa: E402

ROBOT_PACKAGES = sorted(name for name, layer in LAYERS.items() if layer <= 2)
UNDERLAYS = (os.path.join(ROOT, ".ws", "underlay", "devel", "setup.bash"), "/opt/ros/noetic/setup.bash")


def modules_to_import():
    """The robot packages' own modules and everything their scripts import at the top."""
    names = set()
    for package in ROBOT_PACKAGES:
        for path, is_test in python_files(package):
            if is_test:
                continue
            relative = os.path.relpath(path, os.path.join(ROOT, package, "src"))
            if not relative.startswith(".."):
                names.add(relative[:-len(".py")].replace(os.sep, ".").replace(".__init__", ""))
                continue
            with open(path) as script:
                for node in ast.parse(script.read(), path).body:
                    if isinstance(node, ast.Import):
                        names.update(alias.name for alias in node.names)
                    elif isinstance(node, ast.ImportFrom) and node.level == 0:
                        names.add(node.module)
    return sorted(names)


def run_in(workspace, command, arguments=()):
    """bash -c command in workspace, arguments as its $0, $1, ..., with /usr/bin and /bin alone on PATH
    (the system interpreter, no venv); the completed run, output and errors together in stdout."""
    return subprocess.run(["bash", "-c", command] + list(arguments), cwd=str(workspace), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True,
                          env={"HOME": os.environ.get("HOME", "/tmp"), "PATH": "/usr/bin:/bin"})


@pytest.fixture(scope="module")
def robot_workspace(tmp_path_factory):
    workspace = tmp_path_factory.mktemp("robot_ws")
    os.mkdir(str(workspace / "src"))
    for package in ROBOT_PACKAGES:
        os.symlink(os.path.join(ROOT, package), str(workspace / "src" / package))
    underlay = next((path for path in UNDERLAYS if os.path.isfile(path)), None)
    source = "source %s && " % underlay if underlay else ""
    build = run_in(workspace, source + "catkin_make -DCATKIN_ENABLE_TESTING=OFF -DPYTHON_EXECUTABLE=/usr/bin/python3")
    assert build.returncode == 0, build.stdout[-3000:]
    return source, workspace


def test_layers_one_and_two_build_and_load_alone(robot_workspace):
    source, workspace = robot_workspace
    script = "import importlib, sys\nfor name in sys.argv[1:]:\n    importlib.import_module(name)\n"
    run = run_in(workspace, source + 'source devel/setup.bash && /usr/bin/python3 -c "$0" "$@"',
                 [script] + modules_to_import())
    assert run.returncode == 0, run.stdout[-3000:]


def test_the_robot_packages_unit_tests_pass_in_the_robot_workspace(robot_workspace):
    source, workspace = robot_workspace
    tests = [os.path.join(ROOT, package, "test", "unit") for package in ROBOT_PACKAGES
             if os.path.isdir(os.path.join(ROOT, package, "test", "unit"))]
    pytest = 'source devel/setup.bash && /usr/bin/python3 -m pytest -q -p no:cacheprovider "$@"'
    run = run_in(workspace, source + pytest, ["pytest"] + tests)
    assert run.returncode == 0, run.stdout[-3000:]
