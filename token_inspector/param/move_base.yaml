# move_base parameters of phase 2, loaded over turtlebot3_navigation's (costmap_common,
# global/local costmap, move_base and DWA parameters of the Burger). (seed) marks the seed's values.
base_global_planner: global_planner/GlobalPlanner   # (seed)
# (seed) the global costmap keeps paths off the walls with steep costs close to them; the
# local one sees a broad band around them, so DWA slows down before a wall, yet plans in
# the labyrinth's narrowest corridors.
global_costmap:
  inflation_radius: 0.5          # (seed)
  cost_scaling_factor: 80.0      # (seed)
  footprint: [[-0.087, -0.057], [-0.087, 0.057], [0.025, 0.092], [0.025, -0.092]]   # (seed)
local_costmap:
  inflation_radius: 1.0          # (seed)
  cost_scaling_factor: 40.0      # (seed)
  footprint: [[-0.087, -0.057], [-0.087, 0.057], [0.025, 0.092], [0.025, -0.092]]   # (seed)
# move_base's goal is the token; it must not stop before the inspector's base check
# (inspector.yaml token_extent 0.03) counts the robot on it (TurtleBot3: 0.05).
DWAPlannerROS:
  xy_goal_tolerance: 0.025
