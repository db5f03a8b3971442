"""The workspace's four layers (ARCHITECTURE.md), checked on every import and launch file.

1. interfaces and libraries, 2. the robot, 3. the simulator, 4. evaluation. A
package may use its own layer and the ones below, never one above, and it
declares in package.xml every package (its own, ROS's, the system's) it imports or
launches, so that a robot
workspace without layers 3 and 4 (CATKIN_IGNORE) has all it needs.
"""
import ast
import os
import re
import xml.etree.ElementTree as ElementTree

import pytest
import rospkg

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

LAYERS = {
    "pixy_msgs": 1, "current_pos": 1, "grid_navigation": 1, "map_files": 1,
    "token_detector": 2, "token_inspector": 2, "token_bringup": 2,
    "labyrinth_sim": 3,
    "token_mission": 4,
}
# Libraries that run anywhere Python and numpy do: no ROS import.
ROS_FREE = ("grid_navigation", "map_files")
# Python modules that come from a rosdep key of another name.
SYSTEM_MODULES = {
    "numpy": "python3-numpy", "scipy": "python3-scipy", "cv2": "python3-opencv",
    "yaml": "python3-yaml", "rospkg": "python3-rospkg", "pytest": "python3-pytest",
}
ROS_PACKAGES = set(rospkg.RosPack().list())
RUN_TAGS = ("depend", "exec_depend", "build_export_depend")
TEST_TAGS = RUN_TAGS + ("test_depend",)


def packages():
    return sorted(name for name in os.listdir(ROOT)
                  if os.path.isfile(os.path.join(ROOT, name, "package.xml")))


def declared(package, tags):
    manifest = ElementTree.parse(os.path.join(ROOT, package, "package.xml")).getroot()
    return {element.text.strip() for tag in tags for element in manifest.iter(tag)}


def python_files(package):
    """(path, is_test) of the package's Python sources and Python scripts."""
    for folder, _, names in os.walk(os.path.join(ROOT, package)):
        for name in names:
            path = os.path.join(folder, name)
            if not name.endswith(".py"):
                if "/scripts/" not in path + "/" and "/nodes/" not in path + "/":
                    continue
                with open(path, "rb") as script:
                    if b"python" not in script.readline():
                        continue
            yield path, "/test/" in os.path.relpath(path, ROOT).replace(os.sep, "/") + "/"


def imported_modules(path):
    with open(path) as source:
        tree = ast.parse(source.read(), path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name.split(".")[0]
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            yield node.module.split(".")[0]


def launched_packages(package):
    """Packages a package's launch and test files start or find."""
    pattern = re.compile(r'\$\(find ([a-z0-9_]+)\)|\bpkg="([a-z0-9_]+)"')
    for folder, _, names in os.walk(os.path.join(ROOT, package)):
        for name in names:
            if name.endswith((".launch", ".test")):
                path = os.path.join(folder, name)
                with open(path) as launch:
                    for match in pattern.finditer(launch.read()):
                        yield path, match.group(1) or match.group(2), name.endswith(".test")


def uses(package):
    """(path, used package or rosdep key, only in tests) of everything the package needs."""
    for path, is_test in python_files(package):
        for module in imported_modules(path):
            if module in LAYERS or module in SYSTEM_MODULES or module in ROS_PACKAGES:
                yield path, SYSTEM_MODULES.get(module, module), is_test
    for path, used, is_test in launched_packages(package):
        yield path, used, is_test


def test_every_package_has_a_layer():
    assert packages() == sorted(LAYERS)


@pytest.mark.parametrize("package", sorted(LAYERS))
def test_no_package_uses_a_layer_above_its_own(package):
    upward = sorted({"%s uses %s (layer %d)" % (os.path.relpath(path, ROOT), used, LAYERS[used])
                     for path, used, _ in uses(package)
                     if used in LAYERS and LAYERS[used] > LAYERS[package]})
    upward += sorted("package.xml declares %s (layer %d)" % (other, LAYERS[other])
                     for other in declared(package, TEST_TAGS) if LAYERS.get(other, 0) > LAYERS[package])
    assert upward == [], "layer %d package %s" % (LAYERS[package], package)


@pytest.mark.parametrize("package", sorted(LAYERS))
def test_every_workspace_package_and_python_module_used_is_declared(package):
    run, test = declared(package, RUN_TAGS), declared(package, TEST_TAGS)
    missing = sorted({"%s needs %s" % (os.path.relpath(path, ROOT), used)
                      for path, used, is_test in uses(package)
                      if used != package and used not in (test if is_test else run)})
    assert missing == []


@pytest.mark.parametrize("package", ROS_FREE)
def test_the_plain_libraries_import_nothing_of_ros(package):
    ros = sorted({"%s imports %s" % (os.path.relpath(path, ROOT), used)
                  for path, used, is_test in uses(package)
                  if not is_test and used in ROS_PACKAGES and used not in LAYERS})
    assert ros == []
