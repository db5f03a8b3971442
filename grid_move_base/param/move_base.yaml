# move_base-like parameters of grid_move_base (the same defaults are in the code).
base_frame: base_footprint
global_frame: map
odom_frame: odom             # the pose is the latest map -> odom composed with the latest odom -> base
controller_frequency: 10.0    # Hz
planner_frequency: 0.5        # Hz of periodic replanning
controller_patience: 3.0      # s blocked before replanning around the scan, then recoveries
oscillation_timeout: 10.0     # s without moving oscillation_distance counts as blocked
oscillation_distance: 0.1     # m
goal_timeout: 300.0           # s; 0 disables
xy_goal_tolerance: 0.05       # m
yaw_goal_tolerance: 0.17      # rad (~10 deg)
max_vel_x: 0.22               # m/s, Burger
max_vel_theta: 2.84           # rad/s, Burger
acc_lim_x: 2.5                # m/s^2
acc_lim_theta: 3.2            # rad/s^2
robot_radius: 0.105           # m, footprint circle...
footprint_offset: -0.032      # m ...centred this far ahead of base_footprint (behind: negative)
safety_margin: 0.03           # m the controller keeps between the footprint and scan points
global_costmap:
  inflation_radius: 0.5
  cost_scaling_factor: 80.0
local_costmap:
  inflation_radius: 1.0
  cost_scaling_factor: 40.0
GridPlanner:
  cost_factor: 3.0            # how much inflation cost lengthens an A* step
  path_clearance: 0.02        # m beyond robot_radius the plan keeps round wall ends (the controller keeps its own margin from the scan)
