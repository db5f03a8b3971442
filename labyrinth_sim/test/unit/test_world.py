"""World geometry: union boundaries of boxes, grid segments, point queries."""
import math

import numpy as np
import pytest

from labyrinth_sim.world import (Token, World, WorldError, boxes_to_segments,
                                 grid_to_segments)


def total_length(segments):
    return np.hypot(segments[:, 2] - segments[:, 0], segments[:, 3] - segments[:, 1]).sum()


def test_single_box_boundary_is_counter_clockwise():
    segments = boxes_to_segments([(0.0, 0.0, 2.0, 1.0, 0.0)])
    assert segments.tolist() == [[-1, -0.5, 1, -0.5], [1, -0.5, 1, 0.5],
                                 [1, 0.5, -1, 0.5], [-1, 0.5, -1, -0.5]]


def test_overlapping_boxes_leave_no_hidden_edges():
    # An L of two 1 x 0.1 boxes overlapping in a 0.1 x 0.1 corner square:
    # the union's perimeter is 2 * (1 + 1) = 4 m, not the 4.4 m of both boxes.
    boxes = [(0.5, 0.05, 1.0, 0.1, 0.0), (0.05, 0.5, 0.1, 1.0, 0.0)]
    segments = boxes_to_segments(boxes)
    assert total_length(segments) == pytest.approx(4.0)
    # No boundary segment runs through the inside of either box.
    world = World.from_boxes("l", boxes)
    middles = (segments[:, :2] + segments[:, 2:]) / 2.0
    normals = np.stack([-(segments[:, 3] - segments[:, 1]), segments[:, 2] - segments[:, 0]], axis=1)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    # Solid on the left, free on the right of every segment.
    assert world.is_solid(*(middles + 0.005 * normals).T).all()
    assert not world.is_solid(*(middles - 0.005 * normals).T).any()


@pytest.mark.parametrize("boxes,perimeter,count", [
    ([(0.5, 0.5, 1, 1, 0), (1.5, 0.5, 1, 1, 0)], 6.0, 6),   # face to face: shared face vanishes
    ([(0.5, 0.5, 1, 1, 0), (0.5, 0.5, 1, 1, 0)], 4.0, 4),   # identical: outline kept once
])
def test_touching_and_coincident_boxes(boxes, perimeter, count):
    segments = boxes_to_segments(boxes)
    assert len(segments) == count
    assert total_length(segments) == pytest.approx(perimeter)


def test_rotated_box_is_solid_where_expected():
    world = World.from_boxes("r", [(1.0, 1.0, 1.0, 0.2, np.pi / 4)])
    along = np.array([0.4, -0.4]) / np.sqrt(2)
    assert world.is_solid(np.array([1.0, 1.0 + along[0]]), np.array([1.0, 1.0 + along[0]])).all()
    # 0.2 m across the box's axis is outside its 0.1 m half-width.
    assert not world.is_solid(np.array([1.0 + 0.14]), np.array([1.0 - 0.14]))[0]


def test_grid_segments_merge_collinear_edges():
    solid = np.zeros((4, 5), dtype=bool)
    solid[1, 1:4] = True   # one 3-cell bar
    segments = grid_to_segments(solid)
    # The bar's 4 sides plus the 4 sides of the grid border: 8 segments.
    assert len(segments) == 8
    assert total_length(segments) == pytest.approx(2 * (3 + 1) + 2 * (5 + 4))


def test_is_solid_is_vectorised_and_outside_is_solid():
    world = World.from_boxes("b", [(0.0, 0.0, 1.0, 1.0, 0.0), (3.0, 0.0, 1.0, 1.0, 0.0)])
    xs = np.array([[0.0, 1.5], [3.0, 10.0]])
    ys = np.zeros((2, 2))
    assert world.is_solid(xs, ys).tolist() == [[True, False], [True, True]]


def test_distance_to_walls_and_footprint():
    world = World.from_boxes("w", [(0.0, 0.0, 0.1, 2.0, 0.0), (2.0, 0.0, 0.1, 2.0, 0.0)])
    assert world.distance_to_walls(np.array([1.0]), np.array([0.0]))[0] == pytest.approx(0.95)
    # The body ends 0.102 m behind base_footprint and 0.038 m ahead of it.
    x_contact = 0.05 + 0.102
    assert not world.footprint_collides(x_contact + 0.002, 0.0, 0.0)
    assert world.footprint_collides(x_contact - 0.002, 0.0, 0.0)
    # Turned around, the same base_footprint position is 6.4 cm further from the wall.
    assert not world.footprint_collides(x_contact - 0.062, 0.0, np.pi)
    assert world.footprint_collides(x_contact - 0.066, 0.0, np.pi)


def test_footprint_is_the_burgers_body_and_wheels_not_a_circle():
    room = [(0.0, -1.0, 2.0, 0.02, 0.0), (0.0, 2.0, 2.0, 0.02, 0.0),
            (-1.0, 0.5, 0.02, 3.0, 0.0), (1.0, 0.5, 0.02, 3.0, 0.0)]
    world = World.from_boxes("tip", room + [(0.0, 1.0, 0.1, 1.0, 0.0)])   # x -0.05..0.05, y 0.5..1.5
    # Facing the wall's end: the body ends 3.8 cm ahead of the axle. A circle around the
    # body's centre holding the wheels would touch the end from 7.3 cm away.
    assert not world.footprint_collides(0.0, 0.5 - 0.045, math.pi / 2)
    assert world.footprint_collides(0.0, 0.5 - 0.035, math.pi / 2)
    # Beside the wall, facing along it: the wheels reach 8.9 cm to the side.
    assert world.footprint_collides(0.05 + 0.085, 1.0, math.pi / 2)
    assert not world.footprint_collides(0.05 + 0.093, 1.0, math.pi / 2)
    # Backing onto the wall's end: the body reaches 10.2 cm behind the axle.
    assert world.footprint_collides(0.0, 0.5 - 0.098, -math.pi / 2)
    assert not world.footprint_collides(0.0, 0.5 - 0.106, -math.pi / 2)


def test_validate_accepts_token_exactly_at_limits():
    world = World.from_boxes("w", [(0.0, 0.0, 0.1, 2.0, 0.0), (2.0, 0.0, 0.1, 2.0, 0.0)],
                             [Token(0, 0.2 + 1e-9, 0.0), Token(1, 0.2, 0.2 + 1e-9)], (1.0, 0.0, 0.0))
    world.validate("w")


def test_validate_needs_a_start_pose():
    world = World.from_boxes("w", [(0.0, 0.0, 0.1, 2.0, 0.0)])
    with pytest.raises(WorldError, match="w: no start pose"):
        world.validate("w")


def test_most_open_pose_is_in_the_middle_of_a_room():
    boxes = [(1.0, 0.0, 2.1, 0.1, 0.0), (1.0, 2.0, 2.1, 0.1, 0.0),
             (0.0, 1.0, 0.1, 2.1, 0.0), (2.0, 1.0, 0.1, 2.1, 0.0)]
    x, y, yaw = World.from_boxes("room", boxes).most_open_pose()
    # base_footprint sits 0.032 m ahead of the footprint centre.
    assert (x - 0.032, y, yaw) == pytest.approx((1.0, 1.0, 0.0), abs=0.011)
