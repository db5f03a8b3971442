import math

import pytest

from token_inspector.amcl_map import amcl_origin


def amcl_grid(origin, resolution, size):
    """amcl's cell of a coordinate and centre of a cell, as navigation's amcl/map/map.h
    (MAP_GXWX, MAP_WXGX) has them, for amcl_node's convertMap, which puts map->origin_x in
    the grid's middle and copies the cells index for index."""
    middle = origin + (size // 2) * resolution
    return (lambda x: math.floor((x - middle) / resolution + 0.5) + size // 2,
            lambda cell: middle + (cell - size // 2) * resolution)


@pytest.mark.parametrize("origin, resolution, size", [(-10.0, 0.05, 384), (-10.0, 0.05, 385),
                                                      (0.3, 0.025, 992), (-1.234, 0.1, 61)])
def test_amcl_puts_map_server_cells_where_they_are_from_the_moved_origin(origin, resolution, size):
    _, centre_as_given = amcl_grid(origin, resolution, size)
    cell_of, centre = amcl_grid(amcl_origin((origin, origin), resolution)[0], resolution, size)
    for cell in (0, 1, size // 2, size - 1):
        expected = origin + (cell + 0.5) * resolution   # map_server's, gmapping's and rviz's
        assert centre_as_given(cell) == pytest.approx(expected - 0.5 * resolution)   # why the move
        assert centre(cell) == pytest.approx(expected)
        for inside in (-0.45, 0.0, 0.45):
            assert cell_of(expected + inside * resolution) == cell
