# Frames (REP-105) and how long to wait for the map -> base transform at an odom stamp.
map_frame: map
base_frame: base_footprint
transform_timeout: 0.0  # s; never wait: past the latest map -> odom, compose it with the odometry
stale_transform: 1.0    # s; a latest map -> odom older than this gets a warning
