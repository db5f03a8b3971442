"""Loading worlds from YAML, map_server maps and Gazebo SDF, and every bad input."""

import json
import math
import os
import shutil

import numpy as np
import pytest

from labyrinth_sim.world import WorldError, box_corners
from labyrinth_sim.world_loaders import (load_map_world, load_sdf_world, load_world,
                                         load_yaml_world, save_world_yaml)

HERE = os.path.dirname(os.path.abspath(__file__))
WORLDS = os.path.join(HERE, "..", "..", "worlds")
SDF_WORLD = os.path.join(HERE, "data", "nested_poses.world")
LAB_MAPS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "maps", "lab")

ROOM = """
walls:
  - {from: [0, 0], to: [2, 0], thickness: 0.05}
  - {from: [2, 0], to: [2, 2]}
  - {from: [2, 2], to: [0, 2]}
  - {x: 0.0, y: 1.0, w: 0.05, h: 2.05}
tokens:
  - {name: 4, x: 1.0, y: 1.0}
start: {x: 0.5, y: 0.5, yaw: 0.3}
"""


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def aabb(box):
    corners = box_corners(box)
    return tuple(np.concatenate([corners.min(axis=0), corners.max(axis=0)]))


# --- project YAML ------------------------------------------------------------

@pytest.mark.parametrize("name,tokens", [("small", 3), ("lab", 13), ("loop", 6), ("island", 7)])
def test_shipped_worlds_load(name, tokens):
    world = load_world(os.path.join(WORLDS, name + ".yaml"))
    assert world.name == name
    assert len(world.tokens) == tokens
    assert world.wall_height == pytest.approx(0.20)


def test_lab_world_is_lab_sized():
    xmin, ymin, xmax, ymax = load_world(os.path.join(WORLDS, "lab.yaml")).bounds
    assert 5.5 < xmax - xmin < 6.5 and 7.5 < ymax - ymin < 8.5


def test_yaml_world_boxes_and_segment_walls(tmp_path):
    world = load_yaml_world(write(tmp_path, "room.yaml", ROOM))
    assert world.name == "room"
    assert world.start == (0.5, 0.5, 0.3)
    assert [(t.name, t.x, t.y, t.size) for t in world.tokens] == [(4, 1.0, 1.0, 0.10)]
    # A segment wall is a box with square caps: thickness/2 past both ends.
    assert aabb(world.boxes[0]) == pytest.approx((-0.025, -0.025, 2.025, 0.025))
    assert aabb(world.boxes[1]) == pytest.approx((1.975, -0.025, 2.025, 2.025))
    # The room is closed: the inside is free, the walls and beyond are solid.
    assert world.is_solid(np.array([1.0, 0.0, 1.0, 3.0]), np.array([1.0, 1.0, 2.0, 1.0])).tolist() \
        == [False, True, True, True]
    assert world.bounds == pytest.approx((-0.025, -0.025, 2.025, 2.025))


def test_saved_yaml_world_loads_back_the_same(tmp_path):
    world = load_world(os.path.join(WORLDS, "island.yaml"))
    path = str(tmp_path / "copy.yaml")
    save_world_yaml(world, path)
    copy = load_world(path)
    assert np.allclose(copy.boxes, world.boxes, atol=1e-4)
    assert [(t.name, t.x, t.y) for t in copy.tokens] == [(t.name, t.x, t.y) for t in world.tokens]


@pytest.mark.parametrize("text,message", [
    ("walls: [\n", "malformed YAML"),
    ("- 1\n- 2\n", "must be a YAML mapping"),
    ("start: {x: 0, y: 0}\n", "'walls' must be a list"),
    (ROOM.replace("start: {x: 0.5, y: 0.5, yaw: 0.3}", ""), "'start' must be a mapping"),
    (ROOM.replace("{x: 0.5, y: 0.5, yaw: 0.3}", "{x: 0.5, yaw: 0.3}"), "start: missing key 'y'"),
    (ROOM.replace("w: 0.05, h: 2.05", "w: 0.05"), "wall 3: missing key 'h'"),
    (ROOM.replace("w: 0.05, h: 2.05", "w: wide, h: 2.05"), "wall 3: 'w' must be a finite number"),
    (ROOM.replace("w: 0.05, h: 2.05", "w: -1, h: 2.05"), "box size must be positive"),
    (ROOM.replace("to: [2, 2]", "to: [2]"), "'to' must be \\[x, y\\]"),
    (ROOM.replace("to: [2, 2]", "to: [2, 0]"), "zero length"),
    (ROOM.replace("{name: 4,", "{name: four,"), "token entry 0: 'name' must be an integer"),
    (ROOM.replace("tokens:\n", "tokens: 3\n").replace("  - {name: 4, x: 1.0, y: 1.0}\n", ""),
     "'tokens' must be a list"),
    ("walls: []\nstart: {x: 0, y: 0}\n", "has no walls"),
    (ROOM.replace("x: 1.0, y: 1.0}", "x: 2.0, y: 1.0}"), "token 4 at \\(2.00, 1.00\\) lies inside a wall"),
    (ROOM.replace("x: 1.0, y: 1.0}", "x: 1.0, y: 0.15}"), "token 4 at \\(1.00, 0.15\\) is 0.125 m from a wall"),
    (ROOM.replace("x: 1.0, y: 1.0}", "x: 1.0, y: 1.0}\n  - {name: 5, x: 1.1, y: 1.1}"),
     "tokens 4 and 5 are 0.141 m apart"),
    (ROOM.replace("x: 1.0, y: 1.0}", "x: 1.0, y: 1.0}\n  - {name: 4, x: 1.5, y: 1.5}"),
     "token name 4 is used twice"),
    (ROOM.replace("{x: 0.5, y: 0.5, yaw: 0.3}", "{x: 0.1, y: 1.0, yaw: 0.0}"),
     "start pose \\(0.10, 1.00, 0.00\\): the robot footprint overlaps a wall"),
    (ROOM.replace("{x: 0.5, y: 0.5, yaw: 0.3}", "{x: 5.0, y: 5.0, yaw: 0.0}"),
     "footprint overlaps a wall"),
])
def test_bad_yaml_worlds(tmp_path, text, message):
    path = write(tmp_path, "bad.yaml", text)
    with pytest.raises(WorldError, match="bad.yaml: " + ".*" + message):
        load_world(path)


def test_missing_world_file(tmp_path):
    with pytest.raises(WorldError, match="nowhere.yaml: cannot read file"):
        load_world(str(tmp_path / "nowhere.yaml"))
    with pytest.raises(WorldError, match="nowhere.world: cannot read file"):
        load_world(str(tmp_path / "nowhere.world"))


def test_start_override_and_misplaced_token_file(tmp_path):
    path = write(tmp_path, "room.yaml", ROOM)
    assert load_world(path, start=(1.5, 1.5, 2.0)).start == (1.5, 1.5, 2.0)
    assert load_world(SDF_WORLD, start=(1.0, 1.0, 0.0)).start == (1.0, 1.0, 0.0)
    with pytest.raises(WorldError, match="room.yaml: start pose \\(0.05"):
        load_world(path, start=(0.05, 1.0, 0.0))
    with pytest.raises(WorldError, match="room.yaml: a token file only goes with a map world"):
        load_world(path, tokens_path=path)


def test_unknown_extension(tmp_path):
    with pytest.raises(WorldError, match="unknown world format '.txt'"):
        load_world(write(tmp_path, "world.txt", ROOM))


# --- map_server map + token file ---------------------------------------------

@pytest.mark.parametrize("name,count", [("5token_full", 5), ("7token_round", 7)])
def test_real_lab_map_worlds(name, count):
    world = load_world(os.path.join(LAB_MAPS, name, "saved-map.yaml"))
    assert len(world.tokens) == count
    assert all(not world.footprint_collides(t.x, t.y, 0.0) for t in world.tokens)
    # Unknown cells count as solid: the far corner of the 20 x 20 m map is unknown.
    assert world.is_solid(np.array([9.9]), np.array([9.9]))[0]
    # The chosen start is clear of walls by a comfortable margin.
    x, y, yaw = world.start
    assert yaw == 0.0
    assert world.distance_to_walls(np.array([x - 0.032]), np.array([y]))[0] > 0.3


def test_map_world_token_file_and_start_given(tmp_path):
    folder = os.path.join(LAB_MAPS, "5token_full")
    tokens = write(tmp_path, "tokens.json", json.dumps(
        [{"name": 9, "found": True, "map_position": {"x": 0.43, "y": 0.44, "angle": 0.5}}]))
    world = load_map_world(os.path.join(folder, "saved-map.yaml"), tokens_path=tokens,
                           start=(0.4, 0.2, 1.0))
    # "angle" is the robot's yaw at capture, not the token's orientation.
    assert [(t.name, t.x, t.y, t.yaw) for t in world.tokens] == [(9, 0.43, 0.44, 0.0)]
    assert world.start == (0.4, 0.2, 1.0)


def test_map_world_warns_of_recorded_tokens_near_walls(tmp_path):
    # Positions a robot recorded sit closer to walls than the 15 cm rule: a warning, not a refusal.
    folder = os.path.join(LAB_MAPS, "5token_full")
    world = load_map_world(os.path.join(folder, "saved-map.yaml"))
    x, y = world.start[0], world.start[1]
    xs = x + np.arange(0.0, 3.0, 0.01)   # along +x from the start, into the first wall
    ys = np.full_like(xs, y)
    near = (xs[np.argmax(world.distance_to_walls(xs, ys) < 0.10)], y)
    inside = (xs[np.argmax(world.is_solid(xs, ys))], y)
    near_file = write(tmp_path, "near.json", json.dumps(
        [{"name": 0, "found": False, "map_position": {"x": near[0], "y": near[1], "angle": 0.0}}]))
    world = load_map_world(os.path.join(folder, "saved-map.yaml"), tokens_path=near_file)
    assert len(world.tokens) == 1
    assert len(world.warnings) == 1 and "token 0" in world.warnings[0] and "from a wall" in world.warnings[0]
    inside_file = write(tmp_path, "inside.json", json.dumps(
        [{"name": 0, "found": False, "map_position": {"x": inside[0], "y": inside[1], "angle": 0.0}}]))
    with pytest.raises(WorldError, match="lies inside a wall"):
        load_map_world(os.path.join(folder, "saved-map.yaml"), tokens_path=inside_file)


def test_map_world_without_token_file(tmp_path):
    folder = os.path.join(LAB_MAPS, "5token_full")
    for name in ("saved-map.yaml", "saved-map.pgm"):
        shutil.copy(os.path.join(folder, name), str(tmp_path))
    world = load_world(str(tmp_path / "saved-map.yaml"))
    assert world.tokens == []


def test_map_world_segments_match_cells(tmp_path):
    # A 4 x 3 free room inside one ring of occupied cells; the origin (-1, -2) is the centre of
    # cell (0, 0), as gmapping writes maps, so the cells' corners lie at -1.25 + 0.5 k, -2.25 + 0.5 k.
    pixels = np.zeros((5, 6), dtype=np.uint8)
    pixels[1:4, 1:5] = 254
    (tmp_path / "m.pgm").write_bytes(b"P5 6 5 255\n" + pixels.tobytes())
    write(tmp_path, "m.yaml", "image: m.pgm\nresolution: 0.5\norigin: [-1.0, -2.0, 0.0]\n"
                              "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    world = load_map_world(str(tmp_path / "m.yaml"), start=(0.5, -0.5, 0.0))
    # Merged collinear edges: exactly the four sides of the free room, walked
    # clockwise around it so that the solid cells are on the left.
    assert sorted(map(tuple, world.segments.tolist())) == sorted([
        (-0.75, -0.25, 1.25, -0.25), (1.25, -0.25, 1.25, -1.75), (1.25, -1.75, -0.75, -1.75),
        (-0.75, -1.75, -0.75, -0.25)])
    assert world.is_solid(np.array([0.5, -1.0, 0.5, -0.6]), np.array([-0.75, -0.75, -0.1, -1.6])).tolist() \
        == [False, True, True, False]


@pytest.mark.parametrize("content,message", [
    ("not json", "tokens.json: not valid JSON"),
    ('{"name": 1}', "tokens.json: expected a JSON list of tokens"),
    ('[{"name": 1}]', "tokens.json: token 0 has no 'map_position'"),
    ('[{"name": "a", "map_position": {"x": 0.4, "y": 0.4}}]', "tokens.json: token 0: name must be an integer"),
    ('[{"name": 1, "map_position": {"x": 0.4}}]', "tokens.json: token 0: map_position needs x and y"),
    ('[{"name": 1, "map_position": {"x": 0.4, "y": 0.4}}, {"name": 1, "map_position": {"x": 0.9, "y": 0.9}}]',
     "tokens.json: duplicate token names"),
    ('[{"name": 1, "map_position": {"x": -9.0, "y": 0.4}}]', "token 1 at \\(-9.00, 0.40\\) lies inside a wall"),
])
def test_bad_token_files(tmp_path, content, message):
    tokens = write(tmp_path, "tokens.json", content)
    with pytest.raises(WorldError, match=message):
        load_map_world(os.path.join(LAB_MAPS, "5token_full", "saved-map.yaml"), tokens_path=tokens)


def test_missing_token_file_given_explicitly(tmp_path):
    with pytest.raises(WorldError, match="none.json: cannot read"):
        load_map_world(os.path.join(LAB_MAPS, "5token_full", "saved-map.yaml"),
                       tokens_path=str(tmp_path / "none.json"))


def test_bad_map_yaml_becomes_world_error(tmp_path):
    path = write(tmp_path, "m.yaml", "image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    with pytest.raises(WorldError, match="m.yaml: image file .*gone.pgm' not found"):
        load_world(path)


def test_start_in_wall_of_map_world():
    with pytest.raises(WorldError, match="footprint overlaps a wall"):
        load_map_world(os.path.join(LAB_MAPS, "5token_full", "saved-map.yaml"), start=(9.0, 9.0, 0.0))


# --- Gazebo SDF --------------------------------------------------------------

def test_sdf_walls_compose_model_link_collision_and_state_poses():
    world = load_sdf_world(SDF_WORLD)
    expected = [
        (0.0, 2.45, 2.0, 2.55),      # rotated: model yaw + link offset + collision yaw
        (2.95, -2.0, 3.05, 2.0),     # moved by the state's model pose
        (-1.05, -2.0, -0.95, 2.0),   # link pose from the state block (world frame)
        (0.5, -1.55, 1.5, -1.45),    # rolled about x: stands on its 0.2 m side
        (0.0, -2.05, 2.0, -1.95),    # nested model inside a model
    ]
    found = sorted(aabb(box) for box in world.boxes)
    assert len(found) == len(expected)   # ground plane and floor tile are not walls
    for got, want in zip(found, sorted(expected)):
        assert got == pytest.approx(want, abs=1e-9)
    # The rotated wall's centre line runs from (0, 2.5) to (2, 2.5).
    assert world.boxes[0][:2] == pytest.approx((1.0, 2.5))
    assert abs(math.sin(world.boxes[0][4])) == pytest.approx(0.0, abs=1e-9)


def test_sdf_tokens_and_start():
    world = load_sdf_world(SDF_WORLD)
    tokens = sorted((t.name, round(t.x, 6), round(t.y, 6), round(t.yaw, 6)) for t in world.tokens)
    assert tokens == [(3, 0.4, 0.0, 0.3), (7, 1.5, 0.8, 0.0)]   # Token_3 moved by the state
    assert world.start == pytest.approx((0.5, 1.2, 1.0))


def test_sdf_without_walls(tmp_path):
    path = write(tmp_path, "empty.world", """<sdf version="1.6"><world name="w">
        <model name="ground_plane"><link name="l"><collision name="c"><geometry><plane>
        <normal>0 0 1</normal></plane></geometry></collision></link></model>
        <model name="Token1"><pose>0 0 0 0 0 0</pose></model></world></sdf>""")
    with pytest.raises(WorldError, match="empty.world: the world has no box walls"):
        load_world(path)


@pytest.mark.parametrize("text,message", [
    ("<sdf><world name='w'><model name='m'>", "malformed XML"),
    ("<sdf><model name='m'/></sdf>", "no <world> element"),
    ("<sdf><world name='w'><model name='m'><pose>1 2 three 0 0 0</pose></model></world></sdf>",
     "model 'm': pose must be six numbers"),
    ("<sdf><world name='w'><model name='m'><link name='l'><collision name='c'><geometry><box>"
     "<size>1 1</size></box></geometry></collision></link></model></world></sdf>",
     "link 'm::l': collision 'c': box size must be three positive numbers"),
])
def test_bad_sdf_worlds(tmp_path, text, message):
    path = write(tmp_path, "bad.sdf", text)
    with pytest.raises(WorldError, match="bad.sdf: " + message):
        load_world(path)


def test_sdf_token_inside_wall(tmp_path):
    text = open(SDF_WORLD).read().replace("<pose>1.5 0.8 0 0 0 0</pose>", "<pose>3.0 0.5 0 0 0 0</pose>")
    path = write(tmp_path, "t.world", text)
    with pytest.raises(WorldError, match="t.world: token 7 at \\(3.00, 0.50\\) lies inside a wall"):
        load_world(path)
