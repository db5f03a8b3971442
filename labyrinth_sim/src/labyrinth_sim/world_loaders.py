"""Load a World from one of three sources, chosen by file extension.

``load_world(path)`` dispatches:

- ``*.yaml`` / ``*.yml`` with a ``walls`` key: the project's YAML world;
- ``*.yaml`` / ``*.yml`` with an ``image`` key: a map_server map;
- ``*.world`` / ``*.sdf``: a Gazebo SDF world.

Every loader returns a validated World and reports any problem as a
WorldError naming the file, never as a bare traceback.

Project YAML world schema (lengths in metres, angles in radians)::

    name: lab                  # optional, defaults to the file's stem
    wall_height: 0.20          # optional
    walls:                     # required, a list; each item is either
      - {x: 1.0, y: 0.0, w: 2.0, h: 0.05, yaw: 0.0}   # a box: centre, size
                                                      # along its own x (w)
                                                      # and y (h); yaw optional
      - {from: [0, 0], to: [0, 2], thickness: 0.05}   # a straight wall piece
                                                      # of that thickness (optional,
                                                      # default 0.05) with square caps:
                                                      # it reaches thickness/2 past
                                                      # both ends, so pieces meeting
                                                      # at a corner close it
    tokens:                    # optional
      - {name: 0, x: 0.5, y: 0.5}                     # optional size, yaw
    start: {x: 0.3, y: 0.3, yaw: 0.0}                 # required

map_server map: occupied and unknown cells are solid, placed as gmapping made
the map (its origin the centre of cell (0, 0), map_io.corner_of_centred_origin):
the lab maps and phase 1's are gmapping's, and amcl reads them so. Tokens come from
``token_positions.json`` next to the map YAML unless ``tokens_path`` is
given (a missing default token file means no tokens). The start pose is
``start`` if given, else ``World.most_open_pose()``: the free cell farthest
from any solid cell, yaw 0.

Gazebo SDF world: every box collision of a link becomes a wall, placed by
composing model pose, link pose and collision pose in 3D (nested models
compose too) and projecting onto the floor. A ``<state>`` block overrides
declared poses: a model's state pose replaces its world pose, a link's
state pose (Gazebo stores those in the world frame) replaces the link's
world pose. Models whose name starts with ``Token`` become tokens, named
by their trailing number (or by their order if they have none). A model
whose name starts with ``turtlebot3`` gives the start pose; else
``start`` or ``World.most_open_pose()``. Boxes lying flat on the floor
(top at most 5 mm high) are floor tiles, not walls. ``<include>`` elements
are not resolved.
"""

import math
import os
import re
import xml.etree.ElementTree as ET

import numpy as np
import yaml

from labyrinth_sim.generator import generate_labyrinth
from labyrinth_sim.world import TOKEN_SIZE, Token, World, WorldError
from map_files.map_io import MapError, corner_of_centred_origin, load_map
from map_files.token_file import TokenFileError, read_tokens

DEFAULT_WALL_THICKNESS = 0.05
FLOOR_TILE_TOP = 0.005


RANDOM_ROWS, RANDOM_COLS = 6, 8  # pieces of a random:SEED labyrinth, about the lab's size
RANDOM_OPTIONS = ("islands", "rooms", "angled")
RANDOM_ROOMS = 2


def resolve_world(name, worlds_dir):
    """The World a user names: a path, a shipped world (worlds_dir/NAME.yaml) or random:SEED[:OPTION...].

    Options of a generated labyrinth: islands (one wall piece standing free), rooms (two
    rooms of 2 x 2 or 2 x 3 pieces), angled (those rooms with a 45-degree wall across a corner).
    """
    if name.startswith("random:"):
        parts = name.split(":")
        options = set(parts[2:])
        try:
            seed = int(parts[1])
            if not options <= set(RANDOM_OPTIONS):
                raise ValueError(name)
        except (IndexError, ValueError):
            raise WorldError("%s: expected random:SEED with options from %s, e.g. random:3:rooms:angled"
                             % (name, ", ".join(RANDOM_OPTIONS)))
        return generate_labyrinth(seed, RANDOM_ROWS, RANDOM_COLS, islands="islands" in options,
                                  rooms=RANDOM_ROOMS if options & {"rooms", "angled"} else 0,
                                  angled="angled" in options)
    if os.sep not in name and not os.path.splitext(name)[1]:
        name = os.path.join(worlds_dir, name + ".yaml")
    return load_world(name)


def load_world(path, start=None, tokens_path=None):
    """Load a validated World from a project YAML, map_server YAML or SDF file.

    start: a base_footprint pose (x, y, yaw) replacing the source's own.
    tokens_path: the token file of a map world (default: next to the map).
    """
    ext = os.path.splitext(path)[1].lower()
    if ext in (".world", ".sdf"):
        loader = load_sdf_world
    elif ext in (".yaml", ".yml"):
        content = _read_yaml(path)
        is_map = isinstance(content, dict) and "image" in content
        if is_map:
            return load_map_world(path, tokens_path, start)
        loader = load_yaml_world
    else:
        raise WorldError("%s: unknown world format '%s' (use .yaml, .world or .sdf)" % (path, ext))
    if tokens_path is not None:
        raise WorldError("%s: a token file only goes with a map world" % path)
    return loader(path, start)


def _read_yaml(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except IOError as e:
        raise WorldError("%s: cannot read file: %s" % (path, e.strerror))
    except yaml.YAMLError as e:
        raise WorldError("%s: malformed YAML: %s" % (path, e))


def _stem(path):
    return os.path.splitext(os.path.basename(path))[0]


def _finite(value, what):
    """value as a float, or WorldError naming what it should have been."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise WorldError("%s must be a finite number, got %r" % (what, value))
    return float(value)


def _number(item, key, where, default=None):
    """item[key] as a float; a missing key uses default unless it is None."""
    if key not in item:
        if default is None:
            raise WorldError("%s: missing key '%s'" % (where, key))
        return float(default)
    return _finite(item[key], "%s: '%s'" % (where, key))


def _point(item, key, where):
    value = item.get(key)
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise WorldError("%s: '%s' must be [x, y], got %r" % (where, key, value))
    return np.array([_finite(v, "%s: '%s' coordinate" % (where, key)) for v in value])


def _yaml_wall(item, where):
    """A YAML wall item as a box (cx, cy, w, h, yaw)."""
    if not isinstance(item, dict):
        raise WorldError("%s: must be a mapping, got %r" % (where, item))
    if "from" in item or "to" in item:
        a, b = _point(item, "from", where), _point(item, "to", where)
        thickness = _number(item, "thickness", where, DEFAULT_WALL_THICKNESS)
        length = float(np.hypot(*(b - a)))
        if length <= 0.0 or thickness <= 0.0:
            raise WorldError("%s: wall has zero length or thickness" % where)
        centre = (a + b) / 2.0
        yaw = math.atan2(b[1] - a[1], b[0] - a[0])
        return (centre[0], centre[1], length + thickness, thickness, yaw)
    box = tuple(_number(item, k, where) for k in ("x", "y", "w", "h")) + (
        _number(item, "yaw", where, 0.0),)
    if box[2] <= 0.0 or box[3] <= 0.0:
        raise WorldError("%s: box size must be positive" % where)
    return box


def _yaml_token(item, where):
    if not isinstance(item, dict):
        raise WorldError("%s: must be a mapping, got %r" % (where, item))
    name = item.get("name")
    if isinstance(name, bool) or not isinstance(name, int):
        raise WorldError("%s: 'name' must be an integer, got %r" % (where, name))
    return Token(name, _number(item, "x", where), _number(item, "y", where),
                 _number(item, "size", where, TOKEN_SIZE), _number(item, "yaw", where, 0.0))


def load_yaml_world(path, start=None):
    """Load the project's YAML world (schema in the module docstring)."""
    content = _read_yaml(path)
    if not isinstance(content, dict):
        raise WorldError("%s: a world must be a YAML mapping" % path)
    walls = content.get("walls")
    if not isinstance(walls, list):
        raise WorldError("%s: 'walls' must be a list" % path)
    boxes = [_yaml_wall(w, "%s: wall %d" % (path, i)) for i, w in enumerate(walls)]
    tokens = content.get("tokens") or []
    if not isinstance(tokens, list):
        raise WorldError("%s: 'tokens' must be a list" % path)
    tokens = [_yaml_token(t, "%s: token entry %d" % (path, i)) for i, t in enumerate(tokens)]
    declared = content.get("start")
    if not isinstance(declared, dict):
        raise WorldError("%s: 'start' must be a mapping {x, y, yaw}" % path)
    if start is None:
        start = tuple(_number(declared, k, "%s: start" % path, d)
                      for k, d in (("x", None), ("y", None), ("yaw", 0.0)))
    name = content.get("name", _stem(path))
    wall_height = _number(content, "wall_height", path, 0.20)
    world = World.from_boxes(str(name), boxes, tokens, start, wall_height)
    world.validate(path)
    return world


def load_tokens_json(path):
    """Tokens from a token file: [{"name", "found", "map_position": {x, y, angle}}].

    ``angle`` is the robot's yaw when it saw the token, not the token's own
    orientation, so it is not used.
    """
    try:
        entries = read_tokens(path)
    except TokenFileError as error:
        raise WorldError(str(error))
    return [Token(entry.name, entry.x, entry.y) for entry in entries]


def load_map_world(path, tokens_path=None, start=None):
    """Load a map_server map plus its token file (see the module docstring)."""
    try:
        grid = load_map(path)
    except MapError as e:
        raise WorldError(str(e))
    if tokens_path is None:
        default = os.path.join(os.path.dirname(os.path.abspath(path)), "token_positions.json")
        tokens = load_tokens_json(default) if os.path.exists(default) else []
    else:
        tokens = load_tokens_json(tokens_path)
    # Unknown cells are solid: the robot never saw them, so it cannot count
    # on driving there.
    world = World.from_grid(_stem(path), grid.data != 0, grid.resolution,
                            corner_of_centred_origin(grid.origin, grid.resolution), tokens)
    world.start = tuple(start) if start is not None else world.most_open_pose()
    world.validate(path, recorded_tokens=True)
    return world


# --- Gazebo SDF --------------------------------------------------------------

def _pose_matrix(text, where):
    """4x4 transform from an SDF pose string 'x y z roll pitch yaw'."""
    try:
        values = [float(v) for v in (text or "").split()]
    except ValueError:
        values = []
    if len(values) != 6 or not all(math.isfinite(v) for v in values):
        raise WorldError("%s: pose must be six numbers, got %r" % (where, text))
    x, y, z, roll, pitch, yaw = values
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    # SDF uses fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
    matrix = np.eye(4)
    matrix[:3, :3] = [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                      [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                      [-sp, cp * sr, cp * cr]]
    matrix[:3, 3] = (x, y, z)
    return matrix


def _local_pose(element, where):
    pose = element.find("pose")
    return np.eye(4) if pose is None else _pose_matrix(pose.text, where)


def _box_on_floor(transform, size):
    """Floor footprint (cx, cy, w, h, yaw) and top height of a posed box."""
    rotation = transform[:3, :3]
    # The box axis closest to vertical is its height; the other two span the floor.
    up = int(np.argmax(np.abs(rotation[2, :])))
    across = [k for k in range(3) if k != up]
    yaw = math.atan2(rotation[1, across[0]], rotation[0, across[0]])
    half_extent = 0.5 * np.abs(rotation[2, :]).dot(size)
    top = transform[2, 3] + half_extent
    return (transform[0, 3], transform[1, 3], size[across[0]], size[across[1]], yaw), top


def _state_poses(world_element, where):
    """World poses that a <state> block sets: {model path: T}, {link path: T}."""
    models, links = {}, {}

    def visit(model, prefix):
        name = prefix + model.get("name", "")
        if model.find("pose") is not None:
            models[name] = _local_pose(model, "%s: state of model '%s'" % (where, name))
        for link in model.findall("link"):
            if link.find("pose") is not None:
                links[name + "::" + link.get("name", "")] = _local_pose(
                    link, "%s: state of link '%s'" % (where, link.get("name")))
        for nested in model.findall("model"):
            visit(nested, name + "::")

    for state in world_element.findall("state"):
        for model in state.findall("model"):
            visit(model, "")
    return models, links


def _box_size(collision, where):
    """The size of a box collision as a numpy array, or None if not a box."""
    size = collision.find("geometry/box/size")
    if size is None:
        return None
    try:
        values = np.array([float(v) for v in (size.text or "").split()])
    except ValueError:
        values = np.zeros(0)
    if values.shape != (3,) or not np.all(values > 0):
        raise WorldError("%s: box size must be three positive numbers" % where)
    return values


class _SdfScene(object):
    """What the models of an SDF world contribute: walls, tokens, robot pose."""

    def __init__(self, path, state_models, state_links):
        self.path = path
        self.state_models = state_models
        self.state_links = state_links
        self.boxes = []
        self.tokens = []
        self.robot_poses = []

    def add_model(self, model, parent, prefix=""):
        name = prefix + model.get("name", "")
        where = "%s: model '%s'" % (self.path, name)
        pose = self.state_models.get(name)
        if pose is None:
            pose = parent.dot(_local_pose(model, where))
        if name.startswith("Token"):
            self.add_token(model, name, pose, where)
        elif name.startswith("turtlebot3"):
            self.robot_poses.append((pose[0, 3], pose[1, 3], math.atan2(pose[1, 0], pose[0, 0])))
        else:
            for link in model.findall("link"):
                self.add_link(link, name, pose)
            for nested in model.findall("model"):
                self.add_model(nested, pose, name + "::")

    def add_link(self, link, model_name, model_pose):
        name = model_name + "::" + link.get("name", "")
        where = "%s: link '%s'" % (self.path, name)
        pose = self.state_links.get(name)
        if pose is None:
            pose = model_pose.dot(_local_pose(link, where))
        for collision in link.findall("collision"):
            collision_where = "%s: collision '%s'" % (where, collision.get("name"))
            size = _box_size(collision, collision_where)
            if size is None:
                continue
            box, top = _box_on_floor(pose.dot(_local_pose(collision, collision_where)), size)
            if top > FLOOR_TILE_TOP:
                self.boxes.append(box)

    def add_token(self, model, name, pose, where):
        number = re.search(r"(\d+)$", name)
        size = TOKEN_SIZE
        for collision in model.findall("link/collision"):
            box_size = _box_size(collision, where)
            if box_size is not None:
                size = float(max(box_size[:2]))
        self.tokens.append(Token(int(number.group(1)) if number else len(self.tokens),
                                 pose[0, 3], pose[1, 3], size,
                                 math.atan2(pose[1, 0], pose[0, 0])))


def load_sdf_world(path, start=None):
    """Load a Gazebo SDF world (see the module docstring)."""
    try:
        root = ET.parse(path).getroot()
    except IOError as e:
        raise WorldError("%s: cannot read file: %s" % (path, e.strerror))
    except ET.ParseError as e:
        raise WorldError("%s: malformed XML: %s" % (path, e))
    world_element = root if root.tag == "world" else root.find("world")
    if world_element is None:
        raise WorldError("%s: no <world> element" % path)
    scene = _SdfScene(path, *_state_poses(world_element, path))
    for model in world_element.findall("model"):
        scene.add_model(model, np.eye(4))
    if not scene.boxes:
        raise WorldError("%s: the world has no box walls" % path)
    world = World.from_boxes(_stem(path), scene.boxes, scene.tokens)
    if start is not None:
        world.start = tuple(start)
    elif scene.robot_poses:
        world.start = scene.robot_poses[0]
    else:
        world.start = world.most_open_pose()
    world.validate(path)
    return world


def save_world_yaml(world, path, comment=None):
    """Write a box-walled World (e.g. a generated one) as a project YAML world."""
    if world.boxes is None:
        raise WorldError("%s: only worlds made of boxes can be saved as YAML" % path)
    lines = ["# %s" % line for line in (comment or "").splitlines()]
    lines += ["name: %s" % world.name, "wall_height: %g" % world.wall_height, "walls:"]
    lines += ["  - {x: %.4f, y: %.4f, w: %.4f, h: %.4f, yaw: %.4f}" % tuple(b) for b in world.boxes]
    lines.append("tokens:")
    lines += ["  - {name: %d, x: %.4f, y: %.4f, yaw: %.4f}" % (t.name, t.x, t.y, t.yaw)
              for t in world.tokens]
    lines.append("start: {x: %.4f, y: %.4f, yaw: %.4f}" % tuple(world.start))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
