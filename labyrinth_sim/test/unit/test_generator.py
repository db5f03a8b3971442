"""Generated labyrinths obey the lab rules for many seeds."""

import numpy as np
import pytest
from scipy import ndimage

from labyrinth_sim.generator import WALL_THICKNESS, generate_labyrinth
from labyrinth_sim.world import TOKEN_SPACING, TOKEN_WALL_CLEARANCE, box_corners

SEEDS = range(12)


def wall_components(world):
    """Groups of wall boxes that touch each other (axis-aligned boxes)."""
    extents = [np.concatenate([box_corners(b).min(axis=0), box_corners(b).max(axis=0)])
               for b in world.boxes]
    parent = list(range(len(extents)))

    def root(i):
        while parent[i] != i:
            i = parent[i]
        return i

    for i, a in enumerate(extents):
        for j, b in enumerate(extents[:i]):
            if a[0] <= b[2] + 1e-9 and b[0] <= a[2] + 1e-9 and a[1] <= b[3] + 1e-9 and b[1] <= a[3] + 1e-9:
                parent[root(i)] = root(j)
    return len(set(root(i) for i in range(len(extents))))


@pytest.mark.parametrize("seed", SEEDS)
def test_corridors_are_at_least_one_piece_wide(seed):
    piece = 0.6
    world = generate_labyrinth(seed, 6, 7, piece=piece)
    # Walls only lie on grid lines, so every cell centre is half a corridor
    # from the nearest wall face, and the corridor is piece - thickness wide.
    rows, cols = np.mgrid[0:6, 0:7]
    clearance = world.distance_to_walls((cols.ravel() + 0.5) * piece, (rows.ravel() + 0.5) * piece)
    assert clearance.min() == pytest.approx((piece - WALL_THICKNESS) / 2.0)
    for cx, cy, w, h, yaw in world.boxes:
        assert yaw == 0.0 and min(w, h) == pytest.approx(WALL_THICKNESS)
        line = cy if w > h else cx
        assert line / piece == pytest.approx(round(line / piece))


@pytest.mark.parametrize("seed", SEEDS)
def test_tokens_keep_spacing_and_clearance(seed):
    world = generate_labyrinth(seed, 6, 7, tokens=12)
    xs = np.array([t.x for t in world.tokens])
    ys = np.array([t.y for t in world.tokens])
    assert len(xs) == 12 and sorted(t.name for t in world.tokens) == list(range(12))
    assert world.distance_to_walls(xs, ys).min() >= TOKEN_WALL_CLEARANCE
    gaps = np.hypot(xs[:, None] - xs, ys[:, None] - ys) + np.eye(len(xs)) * 10
    assert gaps.min() >= TOKEN_SPACING
    assert not world.footprint_collides(*world.start)


@pytest.mark.parametrize("seed", SEEDS)
def test_islands_only_when_asked(seed):
    assert wall_components(generate_labyrinth(seed, 6, 7)) == 1
    assert wall_components(generate_labyrinth(seed, 6, 7, islands=True)) >= 2


def test_every_cell_is_reachable():
    world = generate_labyrinth(5, 6, 7, islands=True, loop_fraction=0.3)
    # Flood fill the free raster from the start; every cell centre is reached.
    from scipy import ndimage
    xs, ys = np.meshgrid(np.arange(0.005, 4.2, 0.01), np.arange(0.005, 3.6, 0.01))
    labels, _ = ndimage.label(~world.is_solid(xs, ys))
    start = labels[int(0.3 / 0.01), int(0.3 / 0.01)]
    centres = labels[(np.arange(6)[:, None] * 60 + 30), (np.arange(7)[None, :] * 60 + 30)]
    assert start > 0 and (centres == start).all()


def test_same_seed_same_labyrinth_and_seeds_differ():
    a, b = generate_labyrinth(3, 5, 5), generate_labyrinth(3, 5, 5)
    assert np.array_equal(a.boxes, b.boxes)
    assert [(t.x, t.y) for t in a.tokens] == [(t.x, t.y) for t in b.tokens]
    assert not np.array_equal(a.boxes, generate_labyrinth(4, 5, 5).boxes)


def test_loops_add_routes():
    # A perfect maze of R x C cells has R*C - 1 openings; loops add more.
    perfect = generate_labyrinth(1, 5, 5, loop_fraction=0.0)
    loopy = generate_labyrinth(1, 5, 5, loop_fraction=0.3)

    def wall_length(world):
        return sum(max(b[2], b[3]) - WALL_THICKNESS for b in world.boxes)

    # Perfect: every one of the 2 * 5 * 6 = 60 pieces except the 24 openings stands.
    assert wall_length(perfect) == pytest.approx((60 - 24) * 0.6)
    assert wall_length(loopy) < wall_length(perfect) - 0.6


def test_impossible_requests_raise():
    with pytest.raises(ValueError, match="tokens do not fit"):
        generate_labyrinth(0, 2, 2, tokens=4)
    with pytest.raises(ValueError, match="too small for an island"):
        generate_labyrinth(0, 1, 3, islands=True)
    with pytest.raises(ValueError, match="too small for the token clearance"):
        generate_labyrinth(0, 3, 3, piece=0.3)


def largest_clearance(world):
    """The largest distance from a free point of the floor to a wall (m)."""
    x0, y0, x1, y1 = world.bounds
    xs, ys = np.meshgrid(np.arange(x0, x1, 0.02), np.arange(y0, y1, 0.02))
    xs, ys = xs.ravel(), ys.ravel()
    free = ~world.is_solid(xs, ys)
    return world.distance_to_walls(xs[free], ys[free]).max()


@pytest.mark.parametrize("seed", SEEDS)
def test_rooms_are_wider_than_a_corridor(seed):
    rooms = generate_labyrinth(seed, 6, 8, rooms=2)
    # A corridor's middle is half a piece from its walls; a room's middle a whole piece.
    assert largest_clearance(rooms) > 0.5
    assert wall_components(rooms) == 1


@pytest.mark.parametrize("seed", SEEDS)
def test_angled_walls_stand_at_45_degrees_and_keep_the_lab_rules(seed):
    world = generate_labyrinth(seed, 6, 8, rooms=2, angled=True)   # validate() ran: the rules hold
    angles = [b[4] for b in world.boxes if abs(np.sin(2.0 * b[4])) > 0.99]
    assert 1 <= len(angles) <= 2
    # The triangle behind each panel is closed off: no free path leads there from the start.
    step = 0.01
    x0, y0, x1, y1 = world.bounds
    xs, ys = np.meshgrid(np.arange(x0, x1, step), np.arange(y0, y1, step))
    free = ~world.is_solid(xs.ravel(), ys.ravel()).reshape(xs.shape)
    regions, _ = ndimage.label(free)

    def region(x, y):
        return regions[int(round((y - y0) / step)), int(round((x - x0) / step))]

    for cx, cy, w, h, yaw in world.boxes:
        if abs(np.sin(2.0 * yaw)) > 0.99:
            # The corner lies a quarter piece behind the panel's middle, square to it.
            normal = np.array([-np.sin(yaw), np.cos(yaw)])
            inside = [region(*([cx, cy] + side * 0.15 * normal)) for side in (1, -1)]
            assert region(*world.start[:2]) in inside and inside[0] != inside[1]
    assert world.distance_to_walls(np.array([t.x for t in world.tokens]),
                                   np.array([t.y for t in world.tokens])).min() >= TOKEN_WALL_CLEARANCE


def test_options_leave_the_plain_labyrinths_as_they_were():
    assert np.array_equal(generate_labyrinth(3, 6, 8).boxes, generate_labyrinth(3, 6, 8, rooms=0).boxes)
