# token_detector parameters: token_detector.launch loads them into the node's
# private namespace (offline tools read them with token_detector.mission.load_params).
# num_tokens, skip_roundtrip, output_dir and debug are the launch file's arguments.
# Distances in metres from the LiDAR unless said otherwise, speeds in m/s and
# rad/s. The values are the code's defaults; the seed's thresholds are marked (seed).

control_rate: 10.0          # Hz of the behaviour arbitration
# Started again under the same roscore (respawned, restarted by hand), take over the tokens and
# the round trip of the detector before (token_detector.mission_note); false: start anew.
resume: true
# s to stand still after the first map: the SLAM's first scans, from the start
# pose whose heading it knows exactly, set the map's direction.
settle_time: 2.0

wall_following:
  wall_distance: 0.20       # preferred distance to the left wall (phase 2 uses more)
  detection_distance: 0.30  # (seed) a wall nearer than this is "the wall"
  max_speed: 0.13           # (seed) forward speed along a free wall
  stop_distance: 0.19       # front range at which forward speed reaches zero
  slow_distance: 0.40       # front range below which the robot slows down
  k_distance: 5.0           # rad/s per m of wall distance error
  k_bearing: 1.6            # rad/s per rad of the wall's bearing off abeam
  k_front: 2.0              # rad/s of right turn with the front at stop_distance
  # Forward speed also falls from max_speed at slow_free_ahead to zero at
  # min_free_ahead of straight run left before the footprint (plus 2 cm)
  # meets a LiDAR return: wall ends outside the 30 degree front cone.
  min_free_ahead: 0.02
  slow_free_ahead: 0.20

roundtrip:
  start_radius: 0.20        # (seed) back within this of the first wall contact = done
  leave_radius: 0.25        # (seed) must first get farther than this from it
  heading_tolerance: 1.5708 # rad; facing the other way is not the same pose

token_pass:
  pass_distance: 0.05       # Pixy view this far past the last sighting = crossing over

step_onto_token:
  speed: 0.0314             # (seed) 0.22 / 7, slow and steady over the token
  stop_distance: 0.19       # no stepping on with a wall this near ahead
  min_free_ahead: 0.02      # ... nor with less straight run than this for the footprint
  duplicate_distance: 0.20  # (seed) a token within this of a registered one is known
  pixy_forward: 0.09        # Pixy view centre ahead of base_footprint

move_towards_token:
  duplicate_distance: 0.20  # (seed)
  k_bearing: 1.2            # rad/s per rad of bearing to the token
  k_wall: 4.0               # rad/s per m a wall ahead-left/right is nearer than wall_clearance
  wall_clearance: 0.22      # keep walls ahead-left/right at least this far
  memory_distance: 0.35     # keep a target that left the image while this near the Pixy
  pixy_forward: 0.09
  # Give a target up when the Pixy's view has not got min_progress nearer to
  # it for give_up_steps control steps (4 s at 10 Hz), and ignore it until the
  # robot has driven give_up_distance further (the wall follower's turn).
  give_up_steps: 40
  min_progress: 0.05
  give_up_distance: 1.0

pixy:
  empty_limit: 5            # (seed) this many empty messages in a row end "on token"
  signature: 1              # colour signature the token was trained as

raspicam:
  kernel_size: 5            # (seed) px, morphology open/close
  min_area: 30.0            # px^2, smaller blobs are noise
  max_distance: 1.0         # m; detections farther away are ignored
  # (seed) HSV bounds, OpenCV hue 0-180, both ends of the red hue range
  ranges: [[[0, 50, 100], [15, 255, 255]], [[165, 50, 100], [180, 255, 255]]]

# Beyond the seed: camera detections are remembered in the map frame in both
# phases, and the search drives to each place a token was seen instead of a
# second wall-following round trip. enabled: false searches as the seed did.
sightings:
  merge_distance: 0.20      # detections this near one another are one token
  min_detections: 3         # camera frames before a sighting counts
  max_attempts: 2           # drives that may end without a token before it is dropped

revisit_sighting:
  enabled: true
  snap_radius: 0.3          # m; a sighting next to a wall moves this far at most to a reachable goal
  # A drive is given up when its way left along the corridors has not shrunk by
  # progress_distance in progress_time (as the inspector's move_base tries).
  progress_time: 30.0       # s
  progress_distance: 0.5    # m

# What drives to the sightings: in_process, grid_navigation's planner and local
# controller in this node, on the SLAM map; move_base, the move_base action (a
# move_base beside the SLAM, as in phase 2; without one, the search follows walls).
# in_process is the default: measured on the lab world, see the README.
search_driver: in_process
in_process_navigator:
  resume_after: 0.5         # s of other behaviours after which the goal is planned afresh
  max_speed: 0.22           # m/s, the Burger's (move_base's speed in phase 2)
  # The navigator runs in this node's control loop: fewer rollouts than
  # move_base's 12 x 15 and rarer replans keep a step short (see in_process_goals).
  vx_samples: 6
  vth_samples: 9
  planner_period: 10.0      # s between replans (and whenever the robot strays from the plan)

# Stuck (token_detector.unstick): in contact a wall is nearer than the LiDAR's 12 cm minimum range
# and drops out of the scan. Told over the last window s to drive min_distance m or turn min_turn
# rad, and the pose made less than max_share of both: back off back_distance at back_speed against
# the way it pressed (if it only turned: the roomier straight way, then the other), else turn
# turn_back at turn_speed against its turn, each for at most max_time s; stuck again within
# retry_distance of the last back-off, the next way, and farther (see unstick.Unstick).
unstick:
  window: 3.0
  min_distance: 0.05
  min_turn: 0.5
  max_share: 0.2
  back_distance: 0.08
  back_speed: 0.05
  turn_back: 0.5
  turn_speed: 0.5
  max_time: 4.0
  retry_distance: 0.3

# Carried off (token_detector.kidnap_watch): the robot stands still for good once, for hold s, no scan
# had min_share of its returns within tolerance + range_share * range (m) of the returns of the last
# scan that did, each scan placed by the odometry of its time; returns beyond max_range (m) are left
# out, scans with fewer than min_beams within it too. Beyond the seed; enabled: false turns it off.
kidnap_watch:
  min_share: 0.6
  hold: 1.0
  tolerance: 0.03
  range_share: 0.06
  max_range: 2.0
  min_beams: 30

# Inputs (token_detector.input_watch): the robot stands still while scan or pose_tf has not come
# for their timeout (s), or while the scans have fewer than min_scan_returns returns (the LDS-01
# stopped), and drives on when they are back; camera and Pixy silences are only reported.
input_watch:
  scan_timeout: 1.0
  pose_timeout: 0.5
  camera_timeout: 2.0
  pixy_timeout: 1.0
  min_scan_returns: 10
