# move_base parameters of both phases (phase 1's search drives with move_base too), loaded over
# turtlebot3_navigation's (costmap_common, global/local costmap, move_base and DWA parameters
# of the Burger). (seed) marks the seed's values.
base_global_planner: global_planner/GlobalPlanner   # (seed)
# (seed) the global costmap keeps paths off the walls with steep costs close to them; the
# local one sees a broad band around them, so DWA slows down before a wall, yet plans in
# the labyrinth's narrowest corridors.
# Beyond the seed, three changes for turning round a wall end, where DWA shuttled or spun for
# minutes (phase 2 on phase 1's gmapping map of the lab world). Measured with the robot put at
# two such wall ends, amcl started on its pose, one goal round the end, two tries each
# (succeeded of 4): TurtleBot3's and the seed's parameters 0; global cost_scaling_factor 20
# alone 2; with the map in the local costmap too 2; with forward_point_distance 0.1 as well 4
# (in 35-50 s).
# - The seed's global cost_scaling_factor 80 drops the cost to nothing 5 cm from a wall, and the
#   footprint's inscribed radius is its front edge (2.5 cm), so GlobalPlanner led the plan 2 cm
#   past a wall end, where the Burger (18 cm wide) cannot go. 20 is still steep at the walls
#   (187 at 5 cm) and keeps the plan about 20 cm off a wall end. A disc of the Burger's 0.105 m
#   as the global robot (542c91c, reverted) kept a plan off a wall end it squeezed round, but
#   widens the band of every scanned obstacle too: a team mate, and the walls of a bent
#   gmapping map, which lie up to 0.19 m from the mapped ones.
# - The local costmap takes the map's walls too: from scans alone a thin wall seen at a glancing
#   angle has gaps, and DWA's distances to the path and its goal leak through them.
# - DWA scores a point forward_point_distance ahead of each trajectory (TurtleBot3: 0.325 m);
#   facing a 5 cm wall that point lies beyond it, on the far side where the path goes on.
# - transform_tolerance (TurtleBot3: 0.5 s): how old the robot's pose in tf may be. The odometry
#   from a robot whose clock lags the remote PC's looks that much older (the seed's "Costmap2DROS
#   transform timeout"; its fix is to synchronise the clocks with NTP); with 0.5 s move_base never
#   started on a 0.5 s lag (tf_delay fault, phase2_tf_delay.test). 1.0 s lets it drive on a lag
#   below about 0.9 s and still stops it on a robot whose tf has stopped.
global_costmap:
  transform_tolerance: 1.0       # TurtleBot3: 0.5
  inflation_radius: 0.5          # (seed)
  cost_scaling_factor: 20.0      # (seed: 80)
  footprint: [[-0.087, -0.057], [-0.087, 0.057], [0.025, 0.092], [0.025, -0.092]]   # (seed)
local_costmap:
  transform_tolerance: 1.0       # TurtleBot3: 0.5
  inflation_radius: 1.0          # (seed)
  cost_scaling_factor: 40.0      # (seed)
  footprint: [[-0.087, -0.057], [-0.087, 0.057], [0.025, 0.092], [0.025, -0.092]]   # (seed)
  static_map: true               # TurtleBot3: false
DWAPlannerROS:
  forward_point_distance: 0.1    # TurtleBot3: 0.325
  # move_base's goal is the token; it must not stop before the inspector's base check
  # (inspector.yaml token_extent 0.03) counts the robot on it (TurtleBot3: 0.05).
  xy_goal_tolerance: 0.025
