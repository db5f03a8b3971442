# pathfinder parameters (the same defaults are in the code).
robot_radius: 0.105   # m: the robot's centre keeps this (plus half a cell) from walls, as grid_navigation's costmap
snap_radius: 0.25     # m: a point closer to a wall is measured from the nearest free cell within this distance
frame_id: map         # frame of the poses sent to make_plan
