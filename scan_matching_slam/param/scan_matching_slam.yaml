# scan_matching_slam: gmapping's parameter names where gmapping has one.
base_frame: base_footprint
odom_frame: odom
map_frame: map
map_update_interval: 1.0   # s between /map publications
delta: 0.05                # m per cell
maxUrange: 3.5             # m, beams used for mapping and matching: all, see slam.py
maxRange: 3.5              # m, the LDS-01's longest return
xmin: -10.0                # initial map extent (m); the map grows as needed
ymin: -10.0
xmax: 10.0
ymax: 10.0
linearUpdate: 0.05         # m of travel before the next scan is processed
angularUpdate: 0.05        # rad of rotation before the next scan is processed
transform_publish_period: 0.05   # s between map -> odom broadcasts
# Not in gmapping: the labyrinth's walls run along two perpendicular directions,
# so every scan measures the heading modulo a quarter turn (slam.py, wall_heading.py).
orthogonal_walls: true
