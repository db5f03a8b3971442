"""The map as amcl reads it: amcl's grid lies half a cell off map_server's.

map_server (and gmapping, costmap_2d, rviz) put cell (i, j) of an
OccupancyGrid at origin + resolution * (i, j) to origin + resolution *
(i + 1, j + 1): its centre is half a cell up and right of its index times
the resolution. amcl (navigation's amcl/map/map.h, MAP_GXWX and MAP_WXGX,
unchanged on noetic-devel) centres cell i on origin + resolution * i, so
every wall it matches the scan against lies half a cell down and left of
the wall the map shows, and so does every estimate it makes: measured in
the simulator on the lab map 5token_full, amcl's sure estimates were off the
truth by (-1.0, -3.0) cm on average, more than half of the 4 cm median
error. Handing amcl the same map with its origin moved half a cell up and
right puts amcl's cells where map_server's are.

amcl ignores the origin's yaw (a map with a turned origin is read as if it
were not turned), so the shift is along the map frame's axes.
"""


def amcl_origin(origin_xy, resolution):
    """(x, y) of the origin to give amcl for a map at origin_xy with that resolution (m)."""
    return origin_xy[0] + 0.5 * resolution, origin_xy[1] + 0.5 * resolution
